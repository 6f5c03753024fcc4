#!/usr/bin/env bash
# Opt-in CI stage: installs Slurm (scripts/debian-packages-slurm.txt) when missing, builds what
# the test needs and runs the ctest label `slurm`: a 4-match series through a one-node Slurm
# cluster on this machine (scripts/slurm-local.sh) and the same series on the local backend.
# Here a missing Slurm is a failure, not a skip.
#   scripts/test-slurm.sh [BUILD_DIR]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build}"

mapfile -t pkgs < <(grep -v '^\s*#' "$here/scripts/debian-packages-slurm.txt" | sed '/^\s*$/d')
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "test-slurm: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  # The packages' service scripts want systemd; the cluster here is started by hand.
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE="${FULLBACK_BUILD_TYPE:-Release}"
fi
cmake --build "$build" -j "${FULLBACK_JOBS:-$(nproc)}" --target fullback-match fullback-match-task fullback-sim \
  fullback-player
FULLBACK_REQUIRE_SLURM=1 ctest --test-dir "$build" -L slurm --output-on-failure --timeout 900
