#!/usr/bin/env bash
# Quick start, step 2: builds llum (installing what is missing) and runs the whole test
# suite: unit tests (no GL), GL tests (a headless EGL context: Mesa llvmpipe without a GPU)
# and CLI tests. Extra arguments go to ctest (e.g. -E GLTest where there is no GL at all).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh --no-demo
BUILD_DIR=${BUILD_DIR:-build}
ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)" "$@"
