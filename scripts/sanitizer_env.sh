# Sourced by scripts/sanitize.sh and scripts/fuzz.sh: clang (Debian's clang and
# libclang-rt-14-dev, installed when missing), the sanitizer flags, the run-time options and
# the one build folder both use, build/asan.
# clang rather than gcc for one reason: its compile-time ignore list (cgal_vptr.ignorelist)
# keeps the vptr check out of CGAL's own headers, where gcc could only suppress the reports at
# run time, symbolising a stack for each, which made the fuzz target thirty times slower.
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
if ! command -v clang++ >/dev/null 2>&1 ||
   [ -z "$(ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a 2>/dev/null)" ]; then
  echo "sanitizers: apt-get install clang libclang-rt-14-dev"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq clang libclang-rt-14-dev >/dev/null
fi
export PATH="$PWD/.venv/bin:$PATH"
# -O0: the build is most of the cost and the tests are small. Debug keeps assertions on. Every
# report stops the program.
SANITIZE_FLAGS="-fsanitize=address,undefined -fno-sanitize-recover=all"
SANITIZE_FLAGS="$SANITIZE_FLAGS -fsanitize-ignorelist=$PWD/scripts/cgal_vptr.ignorelist"
SANITIZE_FLAGS="$SANITIZE_FLAGS -fno-omit-frame-pointer -O0 -g1"
export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

configure_sanitizer_build() {
  # A folder configured for another compiler (an older gcc build) starts again.
  if [ -f build/asan/CMakeCache.txt ] &&
     ! grep -q "^CMAKE_CXX_COMPILER:.*clang++" build/asan/CMakeCache.txt; then
    rm -rf build/asan
  fi
  cmake -S . -B build/asan -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug \
    -DCMAKE_CXX_FLAGS="$SANITIZE_FLAGS" -DORTHOWATCH_FUZZ=ON -DORTHOWATCH_FUZZ_MUTATIONS=0 \
    -DCGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE=TRUE >/dev/null
}
