#!/usr/bin/env bash
# libFuzzer on the fuzz target (tests/fuzz/fuzz_entry_points.cpp) under ASan and UBSan, from
# the corpus in tests/fuzz/corpus (layout and invariants: tests/fuzz/README.md).
#   bash scripts/fuzz.sh            # 60 seconds: what .ci/run does
#   bash scripts/fuzz.sh 3600       # a longer run
# New inputs go to build/fuzz/work, never into the repository. A crash, a broken invariant, a
# leak or an input running past 10 s stops the run with the input in build/fuzz/; add it to the
# corpus as tests/fuzz/corpus/found-<what>, so that CTest (fuzz_corpus) replays it from then on.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/sanitizer_env.sh
seconds="${1:-60}"

echo "== the fuzz target, with clang's libFuzzer, ASan and UBSan"
configure_sanitizer_build
cmake --build build/asan --target fuzz_entry_points
mkdir -p build/fuzz/work

echo "== fuzzing for $seconds s"
log=build/fuzz/last-run.log
if ! build/asan/cpp/tests/fuzz_entry_points -max_total_time="$seconds" -timeout=10 \
     -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix=build/fuzz/ \
     build/fuzz/work tests/fuzz/corpus > "$log" 2>&1; then
  tail -40 "$log"
  echo "fuzz: stopped on a find, in build/fuzz/ (crash-*, leak-*, timeout-* or oom-*)"
  exit 1
fi
grep -E "^(Done|stat::number_of_executed_units|stat::peak_rss_mb)" "$log"
