#!/usr/bin/env bash
# Installs Fullback's Debian packages (when missing) and builds it.
#   scripts/setup.sh [BUILD_DIR] [extra cmake args...]
# Environment: FULLBACK_BUILD_TYPE (Release), FULLBACK_WERROR (OFF), FULLBACK_JOBS (nproc),
# FULLBACK_BROWSER_TESTS (OFF; ON also installs scripts/debian-packages-browser.txt, the
# chromium the browser tests, ctest -L browser, render replays with).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build}"
shift || true

lists=("$here/scripts/debian-packages.txt")
[ "${FULLBACK_BROWSER_TESTS:-OFF}" = ON ] && lists+=("$here/scripts/debian-packages-browser.txt")
mapfile -t pkgs < <(cat "${lists[@]}" | grep -v '^\s*#' | sed '/^\s*$/d')
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${missing[@]}"
fi

cmake -S "$here" -B "$build" -G Ninja \
  -DCMAKE_BUILD_TYPE="${FULLBACK_BUILD_TYPE:-Release}" \
  -DFULLBACK_WERROR="${FULLBACK_WERROR:-OFF}" "$@"
cmake --build "$build" -j "${FULLBACK_JOBS:-$(nproc)}"
