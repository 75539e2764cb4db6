#!/usr/bin/env bash
# The CPU-only build (LLUM_WITH_GL=OFF: core, io, scene, soft, `llum render --backend cpu`)
# and its tests, with no EGL driver to be found: nothing in it may need OpenGL.
#
#   scripts/cpu-only.sh [--after-full] [ctest args...]      (BUILD_DIR default build-cpu)
#
# --after-full (CI, after scripts/test.sh): only what the full build did not check. The
# layers and every test binary but CliTest are the same sources compiled with the same flags
# (ccache hands the layers back from the full build), so they are not built or run again;
# what differs is the `llum` binary (no GL commands, no GL backend), so this builds it and
# runs the CLI tier (CliTest) against it, and checks that it links no OpenGL.
set -euo pipefail
cd "$(dirname "$0")/.."
after_full=0
if [ "${1:-}" = --after-full ]; then
  after_full=1
  shift
fi
scripts/setup.sh --deps-only
source scripts/ccache.sh
BUILD_DIR=${BUILD_DIR:-build-cpu}
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release -DLLUM_WITH_GL=OFF \
  -DLLUM_BUILD_BENCHMARKS=OFF "${CCACHE_ARGS[@]}"
if [ "$after_full" -eq 1 ]; then
  cmake --build "$BUILD_DIR" -j "$(nproc)" --target llum_cli llum_import CliTest
  set -- -R '^CliTest\.' "$@"
else
  cmake --build "$BUILD_DIR" -j "$(nproc)"
fi
if objdump -p "$BUILD_DIR/llum" | grep -E 'NEEDED.*(EGL|epoxy|GL)'; then
  echo "cpu-only.sh: the CPU-only llum links OpenGL" >&2
  exit 1
fi
__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl_vendor.json \
  scripts/ctest.sh --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)" "$@"
