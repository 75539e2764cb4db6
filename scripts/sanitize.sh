#!/usr/bin/env bash
# The whole test suite built with AddressSanitizer + UndefinedBehaviorSanitizer (clang, in
# build-asan/: the build scripts/fuzz.sh fuzzes in, its fuzzers built here too), then
# valgrind memcheck on the geometry and CPU renderer tests of the normal build.
#
# LeakSanitizer runs on every test that makes no OpenGL context (every *Test, run with no EGL
# driver to be found, as scripts/test.sh runs them), with suppressions limited to the Mesa
# driver's and LLVM's modules (tests/lsan.supp). The tests that make a context (the *GLTest
# ones, and CliTest, whose llum processes are built with ASan too and were never run with leak
# detection) run with it off: Mesa
# leaves two 56-byte blocks per process whose allocation stack ends in JIT-compiled code, with
# no module a suppression could name. Address and undefined-behaviour checks stay on there.
#
#   scripts/sanitize.sh [ctest args...]
set -euo pipefail
cd "$(dirname "$0")/.."
EXTRA_PACKAGES="valgrind clang libclang-rt-14-dev" scripts/setup.sh --deps-only
source scripts/sanitizer-build.sh
configure_sanitizer_build
cmake --build "$ASAN_DIR" -j "$(nproc)"
export LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# llum check's children compile the student's pair under ASan: more than its 30 s (CI, 2026-12-17).
export LLUM_CHECK_SETUP_TIMEOUT=300
# and the batch's budget per submission (docs/check.md, 15 s) likewise.
export LLUM_CHECK_BUDGET=300
LEAKS_OFF='GLTest|^CliTest\.'
__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl_vendor.json \
ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1 \
  scripts/ctest.sh --test-dir "$ASAN_DIR" --output-on-failure -j "$(nproc)" -E "$LEAKS_OFF" "$@"
__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl_vendor.json ASAN_OPTIONS=detect_leaks=0:strict_string_checks=1 \
  scripts/ctest.sh --test-dir "$ASAN_DIR" --output-on-failure -j "$(nproc)" -R '^CliTest\.' "$@"
# Not under ASan: CheckVariants.EveryPairOfMistakes... is some 180 shader compiles in Mesa (a
# minute and more under ASan on 2 cores) whose llum side, extendVariant and StudentRenderer,
# every other check test runs too; TraceGL.EveryPairMatches... is the same trace on 43 pairs
# (413 s under ASan at load 9, 2026-12-22: three links and six traces a pair) whose llum side
# the other TraceGL tests run on three pairs. The normal build runs both.
ASAN_OPTIONS=detect_leaks=0:strict_string_checks=1 \
  scripts/ctest.sh --test-dir "$ASAN_DIR" --output-on-failure -j "$(nproc)" -R GLTest \
  -E 'EveryPairOfMistakes|TraceGL.EveryPairMatches' "$@"

# valgrind memcheck on the geometry and CPU renderer tests of the normal build (no GL there:
# valgrind and llvmpipe's JIT do not mix well).
BUILD_DIR=${BUILD_DIR:-build}
for t in MeshTest SoftTest; do
  if [ -x "$BUILD_DIR/tests/$t" ] && command -v valgrind > /dev/null; then
    echo "== valgrind memcheck: $t"
    valgrind --quiet --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite \
      "$BUILD_DIR/tests/$t" --gtest_brief=1
  fi
done
