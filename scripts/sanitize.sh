#!/usr/bin/env bash
# The C++ unit tests, and a fast slice of pytest through an extension built the same way, under
# AddressSanitizer and UndefinedBehaviorSanitizer (issue 23). Any finding fails the run, apart
# from the one suppression in scripts/ubsan.supp: a vptr report inside CGAL's own code.
# Run by .ci/run after scripts/test.sh (which sets up .venv); alone: bash scripts/sanitize.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$PWD/.venv/bin:$PATH"

# Debug: assertions on. vptr stays recoverable so that its suppression can apply; every other
# check stops the program.
FLAGS="-fsanitize=address,undefined -fno-sanitize-recover=all -fsanitize-recover=vptr"
FLAGS="$FLAGS -fno-omit-frame-pointer -O1 -g -Wno-error=free-nonheap-object"
export UBSAN_OPTIONS="suppressions=$PWD/scripts/ubsan.supp:print_stacktrace=1:halt_on_error=1"

echo "== C++ unit tests under ASan and UBSan"
cmake -S . -B build/asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS="$FLAGS" >/dev/null
cmake --build build/asan
ASAN_OPTIONS="detect_leaks=1:abort_on_error=1" ctest --test-dir build/asan --output-on-failure

echo "== the extension under ASan and UBSan, and a slice of pytest through it"
rm -rf build/asan-python
python -m pip install -q --no-deps --target build/asan-python \
  -Ccmake.build-type=Debug -Ccmake.define.CMAKE_CXX_FLAGS="$FLAGS" \
  -Cbuild-dir=build/asan-wheel .
# Python itself is not instrumented: the runtime is preloaded, and leaks (Python's own, at exit)
# are not counted.
ASAN_OPTIONS="detect_leaks=0:abort_on_error=1" \
  LD_PRELOAD="$(g++ -print-file-name=libasan.so):$(g++ -print-file-name=libubsan.so)" \
  PYTHONPATH="$PWD/build/asan-python" \
  python -m pytest -q -p no:cacheprovider \
    tests/api/test_holes_input.py tests/api/test_threads.py tests/api/test_errors.py \
    tests/api/test_verify.py tests/solvers/test_covers.py tests/solvers/test_holes.py
