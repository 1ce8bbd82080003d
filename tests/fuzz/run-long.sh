#!/usr/bin/env bash
# Long libFuzzer run: every fuzz target until GRIDGAZE_FUZZ_RUNS executions (default 10
# million), one process each, one after the other (one core), keeping what it finds in
# build-fuzz/corpus/<target> for the next run. Not part of ctest; run by hand or nightly:
#   tests/fuzz/run-long.sh 2>&1 | tee fuzz-long.log
#   tests/fuzz/run-long.sh yaml_parameters sample_validation   # only these targets
# Prints each target's final stats (stat::number_of_executed_units, average_exec_per_sec).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/fuzz-build.sh"
runs="${GRIDGAZE_FUZZ_RUNS:-10000000}"
cd "$build"
if [ $# -gt 0 ]; then
  fuzz_targets=("$@")
fi
for target in "${fuzz_targets[@]}"; do
  echo "== ${target}_fuzzer: $runs executions"
  env $(fuzz_env "$target") "$build/bin/${target}_fuzzer" -runs="$runs" -timeout=10 -rss_limit_mb=2048 \
    $(fuzz_options "$target") -print_final_stats=1 "$build/corpus/$target" "$build/seeds/$target"
done
