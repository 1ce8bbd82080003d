#!/usr/bin/env bash
# Configures and builds the libFuzzer targets with clang in their own directory (sourced by
# run-short.sh and run-long.sh) and writes their seed corpora to <build>/seeds/<target>. Only
# grid, gaze, team, dds and the fuzz targets are configured: every other part of services/ and
# tests/ goes on GRIDGAZE_SKIP_PARTS, so the clang build stays small.
# Environment: GRIDGAZE_FUZZ_BUILD_DIR (default build-fuzz/), GRIDGAZE_FUZZ_JOBS (default 2).
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${GRIDGAZE_FUZZ_BUILD_DIR:-$top/build-fuzz}"
jobs="${GRIDGAZE_FUZZ_JOBS:-2}"
if ! command -v clang >/dev/null || ! command -v clang++ >/dev/null; then
  echo "clang/clang++ not found: fuzzing skipped"
  exit 77
fi
# The targets, by the name of their corpus (<name>_fuzzer is the binary).
fuzz_targets=(share_decoder yaml_parameters sample_validation)
# libFuzzer options of one target. The YAML loader's inputs stay under 1 KiB: yaml-cpp allocates
# for every node, and under ASan 5 KiB inputs ran at ~650 executions/s; the loader handles each
# key alike, so longer texts add time, not code.
fuzz_options() {
  case "$1" in
    yaml_parameters) echo "-max_len=1024" ;;
  esac
}
# Environment of one target's run. yaml-cpp comes from Debian without frame pointers: ASan's fast
# unwinder then records a different junk stack for nearly every allocation inside it, its stack
# depot grows without end and the run slowed from 4000 to 500 executions/s within 15 minutes
# (perf: 30 % in StackDepot::Put). Two frames of allocation context keep the depot bounded; a
# report still shows the full stack of the faulting access.
fuzz_env() {
  case "$1" in
    yaml_parameters) echo "ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}malloc_context_size=2" ;;
    *) echo "GRIDGAZE_FUZZ_TARGET=$1" ;;
  esac
}
mkdir -p "$build"
# The normal and the sanitizer build may both run the short test at the same time.
exec 9>"$build/.lock"
flock 9
# services/dds holds the sample validation under test, services/pipeline the GazeFeed it converts
# (tests/dds and tests/pipeline come along, unbuilt).
skip="$(for d in "$top"/services/*/ "$top"/tests/*/; do
          n="$(basename "$d")"
          [ "$n" != fuzz ] && [ "$n" != dds ] && [ "$n" != pipeline ] && echo "$n"
        done | sort -u | paste -sd';')"
# -O1 with line tables: what libFuzzer's documentation recommends, and it compiles about twice
# as fast as -O2 -g; assertions stay on.
CC=clang CXX=clang++ cmake -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
  -DGRIDGAZE_FUZZ=ON -DGRIDGAZE_SANITIZE=OFF -DGRIDGAZE_BENCHMARKS=OFF \
  -DGRIDGAZE_SKIP_PARTS="$skip" >/dev/null
cmake --build "$build" -j "$jobs" --target share_fuzz_seeds fuzz_seeds \
  $(for t in "${fuzz_targets[@]}"; do echo "${t}_fuzzer"; done)
# Seeds: valid frames of realistic maps and a few refused ones (tests/fuzz/share_fuzz_seeds.hpp),
# the config/ parameter files and broken variants (yaml_fuzz_seeds.hpp), one valid sample of
# every incoming type (sample_fuzz_seeds.hpp).
for t in "${fuzz_targets[@]}"; do
  mkdir -p "$build/seeds/$t" "$build/corpus/$t"
done
"$build/bin/share_fuzz_seeds" "$build/seeds/share_decoder"
"$build/bin/fuzz_seeds" "$build/seeds" "$top/config"
# Built and seeded: the runs themselves may go side by side (long runs of two targets, one per
# core; short runs use scratch corpora), so the lock ends here rather than with the caller.
exec 9>&-
