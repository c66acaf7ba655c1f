#!/usr/bin/env bash
# Sets everything up, then runs every test: the C++ unit tests (CTest) and the pytest suite,
# including the slow brute-force sweeps in their sampled form (ORTHOWATCH_SWEEP=full for the
# full run, see README).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export PATH="$PWD/.venv/bin:$PATH"

cmake -S . -B build/cpp -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/cpp
ctest --test-dir build/cpp --output-on-failure

python -m pytest "$@"
