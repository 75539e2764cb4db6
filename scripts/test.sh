#!/usr/bin/env bash
# Quick start, step 2: builds llum (installing what is missing) and runs the whole test
# suite: unit tests (no GL), GL tests (a headless EGL context: Mesa llvmpipe without a GPU)
# and CLI tests. The tiers run apart: every *Test first with no EGL driver to be found (they
# must need no OpenGL at all), then every *GLTest. Extra arguments go to one ctest run
# instead (e.g. -E GLTest where there is no GL at all). Each run prints its time and its ten
# slowest tests.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh --no-demo
BUILD_DIR=${BUILD_DIR:-build}
if [ $# -gt 0 ]; then
  exec ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)" "$@"
fi
__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl_vendor.json \
  scripts/ctest.sh --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)" -E GLTest
scripts/ctest.sh --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)" -R GLTest
