#!/usr/bin/env bash
# Configures and builds the libFuzzer targets with clang in their own directory (sourced by
# run-short.sh and run-long.sh). Only grid, team and the fuzz targets are configured: every
# other part of services/ and tests/ goes on GRIDGAZE_SKIP_PARTS, so the clang build stays small.
# Environment: GRIDGAZE_FUZZ_BUILD_DIR (default build-fuzz/), GRIDGAZE_FUZZ_JOBS (default 2).
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${GRIDGAZE_FUZZ_BUILD_DIR:-$top/build-fuzz}"
jobs="${GRIDGAZE_FUZZ_JOBS:-2}"
if ! command -v clang >/dev/null || ! command -v clang++ >/dev/null; then
  echo "clang/clang++ not found: fuzzing skipped"
  exit 77
fi
mkdir -p "$build"
# The normal and the sanitizer build may both run the short test at the same time.
exec 9>"$build/.lock"
flock 9
skip="$(for d in "$top"/services/*/ "$top"/tests/*/; do
          n="$(basename "$d")"
          [ "$n" != fuzz ] && echo "$n"
        done | sort -u | paste -sd';')"
# -O1 with line tables: what libFuzzer's documentation recommends, and it compiles about twice
# as fast as -O2 -g; assertions stay on.
CC=clang CXX=clang++ cmake -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
  -DGRIDGAZE_FUZZ=ON -DGRIDGAZE_SANITIZE=OFF -DGRIDGAZE_SKIP_PARTS="$skip" >/dev/null
cmake --build "$build" --target share_decoder_fuzzer share_fuzz_seeds -j "$jobs"
# Seeds: valid frames of realistic maps and a few refused ones (tests/fuzz/share_fuzz_seeds.hpp).
mkdir -p "$build/seeds/share_decoder" "$build/corpus/share_decoder"
"$build/bin/share_fuzz_seeds" "$build/seeds/share_decoder"
