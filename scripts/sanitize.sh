#!/usr/bin/env bash
# The C++ unit tests (with the fuzz corpus), and a fast slice of pytest through an extension
# built the same way, under AddressSanitizer and UndefinedBehaviorSanitizer (issue 23). Any
# report fails the run; the one class kept out, vptr inside CGAL's own headers, is kept out at
# compile time (scripts/cgal_vptr.ignorelist). Run by .ci/run after scripts/test.sh (which sets
# up .venv); alone: bash scripts/sanitize.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/sanitizer_env.sh

echo "== C++ unit tests under ASan and UBSan"
configure_sanitizer_build
cmake --build build/asan --target all
ctest --test-dir build/asan --output-on-failure

echo "== the extension under ASan and UBSan, and a slice of pytest through it"
# The slice: what reaches the bindings' edges (input conversion, holes, errors, other threads
# writing to the input) and both coverage tests. Left out, for time: the brute-force
# comparisons, which spend it in Python, and the timing tests, which a sanitized build fails
# by design (it runs 20 to 50 times slower).
SLICE=(tests/api/test_holes_input.py tests/api/test_errors.py tests/api/test_inputs.py
       tests/api/test_threads.py tests/api/test_verify.py tests/solvers/test_covers.py)
SKIP="not random_against_brute_force and not only_read"
rm -rf build/asan-python
python -m pip install -q --no-deps --target build/asan-python -Ccmake.build-type=Debug \
  -Ccmake.define.CMAKE_CXX_COMPILER=clang++ -Ccmake.define.CMAKE_CXX_FLAGS="$SANITIZE_FLAGS" \
  -Ccmake.define.CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE=TRUE -Cbuild-dir=build/asan-wheel .
# Python itself is not instrumented: clang's shared runtime is preloaded, and leaks (Python's
# own, at exit) are not counted.
ASAN_OPTIONS="abort_on_error=1:detect_leaks=0" \
  LD_PRELOAD="$(clang++ -print-file-name=libclang_rt.asan-x86_64.so)" \
  PYTHONPATH="$PWD/build/asan-python" \
  python -m pytest -q -p no:cacheprovider "${SLICE[@]}" -k "$SKIP"
