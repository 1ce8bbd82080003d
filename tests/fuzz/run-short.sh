#!/usr/bin/env bash
# Short libFuzzer run of every fuzz target, the ctest test fuzz_short: builds the fuzzers with
# clang (fuzz-build.sh) and fuzzes GRIDGAZE_FUZZ_SECONDS in total (default 30, split evenly over
# the targets) from the seed corpora. Any crash, sanitizer report, broken invariant or timeout
# fails it; the input that did it is left in build-fuzz/ as crash-*, timeout-* or oom-*.
# Exit 77 (skipped) without clang. Arguments, when given, name the targets to run.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/fuzz-build.sh"
if [ $# -gt 0 ]; then
  fuzz_targets=("$@")
fi
total="${GRIDGAZE_FUZZ_SECONDS:-30}"
seconds=$(( (total + ${#fuzz_targets[@]} - 1) / ${#fuzz_targets[@]} ))
cd "$build"
for target in "${fuzz_targets[@]}"; do
  echo "== ${target}_fuzzer: ${seconds} s"
  # New inputs go to a scratch corpus, so every run starts from the same seeds.
  scratch="$(mktemp -d "$build/corpus/short.XXXXXX")"
  trap 'rm -rf "$scratch"' EXIT
  env $(fuzz_env "$target") "$build/bin/${target}_fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    $(fuzz_options "$target") -print_final_stats=1 "$scratch" "$build/seeds/$target"
  rm -rf "$scratch"
  trap - EXIT
done
