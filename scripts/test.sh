#!/usr/bin/env bash
# Set-up, build and run the whole test suite (what CI runs).
#   scripts/test.sh [BUILD_DIR] [extra cmake args...]
# Environment: FULLBACK_CTEST_ARGS (extra ctest arguments, e.g. -LE "browser|python"), and
# those of setup.sh (FULLBACK_BROWSER_TESTS=ON also installs chromium for ctest -L browser).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build}"
"$here/scripts/setup.sh" "$@"
ctest --test-dir "$build" --output-on-failure -j "${FULLBACK_JOBS:-$(nproc)}" --timeout 600 ${FULLBACK_CTEST_ARGS:-}
