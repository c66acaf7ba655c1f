#!/usr/bin/env bash
# Sets everything up, then runs every test: the C++ unit tests (CTest) and the pytest suite,
# including the slow brute-force sweeps in their sampled form (ORTHOWATCH_SWEEP=full for the
# full run, see README). Arguments go to pytest. Without arguments the suite is split into one
# shard per core (at most ORTHOWATCH_TEST_JOBS; tests/support/shards.py), run side by side; each
# shard's report is printed when it ends, and the run fails if any shard fails.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export PATH="$PWD/.venv/bin:$PATH"

cmake -S . -B build/cpp -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/cpp
ctest --test-dir build/cpp --output-on-failure

jobs="${ORTHOWATCH_TEST_JOBS:-$(nproc)}"
if [ "$#" -gt 0 ] || [ "$jobs" -le 1 ]; then
  exec python -m pytest "$@"
fi
mkdir -p build/pytest
pids=()
for ((k = 0; k < jobs; k++)); do
  ORTHOWATCH_SHARD="$k/$jobs" python -m pytest -p no:cacheprovider \
    > "build/pytest/shard-$k.log" 2>&1 &
  pids+=("$!")
done
status=0
for ((k = 0; k < jobs; k++)); do
  wait "${pids[$k]}" || status=1
  echo "== pytest shard $k of $jobs"
  cat "build/pytest/shard-$k.log"
done
exit "$status"
