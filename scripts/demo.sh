#!/usr/bin/env bash
# Set-up and build, then play the main job: a 2x300-cycle match of two Fullback teams on
# rcssserver when one is found (PATH or $RCSSSERVER), otherwise on the built-in fullback-sim.
# Environment for scripts/play-match.sh (HALF, PORT, SYNCH, OUT, ...) is passed through.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build}"
"$here/scripts/setup.sh" "$build"
exec "$here/scripts/play-match.sh" "$build"
