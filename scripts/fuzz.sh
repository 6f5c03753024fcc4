#!/usr/bin/env bash
# Bounded fuzzing of the protocol decoder with libFuzzer + ASan + UBSan.
#   scripts/fuzz.sh [BUILD_DIR] [SECONDS]
# Configures BUILD_DIR with clang and -DFULLBACK_FUZZ=ON, builds protocol_decode_fuzzer,
# seeds a corpus from the recorded datagrams in tests/data/protocol, fuzzes for SECONDS and
# exits non-zero if the fuzzer finds a crash, a sanitizer error or a timeout.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build-fuzz}"
seconds="${2:-60}"

CXX="${FULLBACK_FUZZ_CXX:-clang++}" cmake -S "$here" -B "$build" -G Ninja \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DFULLBACK_FUZZ=ON -DFULLBACK_BUILD_TESTS=OFF -DFULLBACK_BUILD_BENCH=OFF \
  -DFULLBACK_WERROR="${FULLBACK_WERROR:-OFF}"
cmake --build "$build" -j "${FULLBACK_JOBS:-2}" --target protocol_decode_fuzzer
fuzzer="$build/core/protocol/fuzz/protocol_decode_fuzzer"

# Seed corpus: one file per recorded server datagram ("recv" lines; "recvx" hex lines decoded).
corpus="$build/fuzz/corpus"
artifacts="$build/fuzz/artifacts"
mkdir -p "$corpus" "$artifacts"
if [ -z "$(ls -A "$corpus")" ]; then
  n=0
  for f in "$here"/tests/data/protocol/*.txt; do
    while IFS= read -r line; do
      case "$line" in
        "recv "*) printf '%s' "${line#recv }" > "$corpus/seed_$n"; n=$((n + 1)) ;;
        "recvx "*) hex="${line#recvx }"; printf '%b' "$(sed 's/../\\x&/g' <<< "$hex")" > "$corpus/seed_$n"; n=$((n + 1)) ;;
      esac
    done < "$f"
  done
  echo "fuzz.sh: seeded $n datagrams into $corpus"
fi

# Seeds first, then new inputs go to the corpus dir; a crash writes its input to $artifacts.
"$fuzzer" -max_total_time="$seconds" -max_len=8192 -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$artifacts/" "$corpus"
echo "fuzz.sh: no crash in ${seconds}s"
