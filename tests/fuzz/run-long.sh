#!/usr/bin/env bash
# Long libFuzzer run: every fuzz target until at least GRIDGAZE_FUZZ_RUNS executions (default
# 10 million), keeping what it finds in build-fuzz/corpus/<target> for the next run. Not part of
# ctest; run by hand or nightly: tests/fuzz/run-long.sh
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/fuzz-build.sh"
runs="${GRIDGAZE_FUZZ_RUNS:-10000000}"
cd "$build"
for target in share_decoder; do
  echo "== ${target}_fuzzer: $runs executions"
  "$build/bin/${target}_fuzzer" -runs="$runs" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 "$build/corpus/$target" "$build/seeds/$target"
done
