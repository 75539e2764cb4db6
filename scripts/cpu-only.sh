#!/usr/bin/env bash
# The CPU-only build (LLUM_WITH_GL=OFF: core, io, scene, soft, `llum render --backend cpu`)
# and its tests, with no EGL driver to be found: nothing in it may need OpenGL.
#
#   scripts/cpu-only.sh [ctest args...]      (BUILD_DIR default build-cpu)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh --deps-only
BUILD_DIR=${BUILD_DIR:-build-cpu}
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release -DLLUM_WITH_GL=OFF \
  -DLLUM_BUILD_BENCHMARKS=OFF
cmake --build "$BUILD_DIR" -j "$(nproc)"
if objdump -p "$BUILD_DIR/llum" | grep -E 'NEEDED.*(EGL|epoxy|GL)'; then
  echo "cpu-only.sh: the CPU-only llum links OpenGL" >&2
  exit 1
fi
__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl_vendor.json \
  ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)" "$@"
