#!/usr/bin/env bash
# Set-up and build, then play the main job: a match on rcssserver when one is found,
# otherwise on the built-in simulator.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build}"
"$here/scripts/setup.sh" "$build"
if [ -x "$build/apps/fullback-match" ] || [ -x "$build/bin/fullback-match" ]; then
  exec "$here/scripts/play-match.sh" "$build"
fi
echo "demo: the match runner is not built yet; see README" >&2
exit 1
