#!/usr/bin/env bash
# Quick start, step 1: installs what llum needs from Debian (only the packages that are
# missing), builds llum, and runs its main job on the built-in default scene: the scene
# rendered in the four shading modes, the PNGs' paths printed.
#
#   scripts/setup.sh [--no-demo] [--deps-only]
#
# Environment: BUILD_DIR (default build), LLUM_DEMO_OUT (default out/demo), EXTRA_PACKAGES
# (more Debian packages to install when missing: the fuzz and sanitizer scripts use it).
set -euo pipefail
cd "$(dirname "$0")/.."

demo=1
build=1
for arg in "$@"; do
  case "$arg" in
    --no-demo) demo=0 ;;
    --deps-only) build=0; demo=0 ;;
    *) echo "setup.sh: unknown option $arg" >&2; exit 2 ;;
  esac
done

PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libepoxy-dev libegl-dev libegl-mesa0 libgl1-mesa-dri
  libglm-dev libassimp-dev libtinyobjloader-dev libstb-dev libcli11-dev nlohmann-json3-dev zlib1g-dev libarchive-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  glmark2-data glmark2-x11 assimp-testmodels
  libglfw3-dev libimgui-dev xvfb xauth
  glslang-dev
  ccache
)
# shellcheck disable=SC2206
PACKAGES+=(${EXTRA_PACKAGES:-})

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup.sh: installing ${missing[*]}"
  if [ "$(id -u)" -eq 0 ]; then
    sudo=()
  elif command -v sudo >/dev/null; then
    sudo=(sudo)
  else
    echo "setup.sh: these packages are missing and neither root nor sudo is available: ${missing[*]}" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update -q
  "${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

[ "$build" -eq 1 ] || exit 0

BUILD_DIR=${BUILD_DIR:-build}
source scripts/ccache.sh
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release "${CCACHE_ARGS[@]}"
cmake --build "$BUILD_DIR" -j "$(nproc)"

if [ "$demo" -eq 1 ]; then
  "$BUILD_DIR/llum" demo --out "${LLUM_DEMO_OUT:-out/demo}"
fi
