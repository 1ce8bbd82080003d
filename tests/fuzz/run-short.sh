#!/usr/bin/env bash
# Short libFuzzer run of the share decoder, the ctest test share_decoder_fuzz_short: builds the
# fuzzer with clang (fuzz-build.sh) and fuzzes for GRIDGAZE_FUZZ_SECONDS (default 20) from the
# seed corpus. Any crash, sanitizer report, broken invariant or timeout fails it; the input that
# did it is left in build-fuzz/ as crash-*, timeout-* or oom-*. Exit 77 (skipped) without clang.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/fuzz-build.sh"
seconds="${GRIDGAZE_FUZZ_SECONDS:-20}"
cd "$build"
# New inputs go to a scratch corpus, so every run starts from the same seeds.
scratch="$(mktemp -d "$build/corpus/short.XXXXXX")"
trap 'rm -rf "$scratch"' EXIT
"$build/bin/share_decoder_fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 "$scratch" "$build/seeds/share_decoder"
