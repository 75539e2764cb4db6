#!/usr/bin/env bash
# The whole test suite built with AddressSanitizer + UndefinedBehaviorSanitizer (GCC), with
# LeakSanitizer suppressions limited to the Mesa driver's and LLVM's modules
# (tests/lsan.supp); then valgrind memcheck on the geometry tests of the normal build.
#
#   scripts/sanitize.sh [ctest args...]
set -euo pipefail
cd "$(dirname "$0")/.."
EXTRA_PACKAGES="valgrind" scripts/setup.sh --deps-only
ASAN_DIR=${ASAN_DIR:-build-asan}
cmake -S . -B "$ASAN_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DLLUM_SANITIZE=address,undefined > "$ASAN_DIR.configure.log" 2>&1 || { cat "$ASAN_DIR.configure.log"; exit 1; }
cmake --build "$ASAN_DIR" -j "$(nproc)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1
export LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir "$ASAN_DIR" --output-on-failure -j "$(nproc)" "$@"

# valgrind memcheck on the geometry tests (no GL: valgrind and llvmpipe's JIT don't mix well)
BUILD_DIR=${BUILD_DIR:-build}
if [ -x "$BUILD_DIR/tests/MeshTest" ] && command -v valgrind > /dev/null; then
  valgrind --quiet --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite \
    "$BUILD_DIR/tests/MeshTest" --gtest_brief=1
fi
