#!/usr/bin/env bash
# llum in the browser (docs/web.md): installs what the page needs from Debian (emscripten,
# chromium; only the packages that are missing), builds the site into build-web/site/ (static
# files: index.html, page.js, page.css, llum.js, llum.wasm) and, with --test, runs the browser
# tests in headless Chromium against the native build (build/, built when missing).
#
#   scripts/web.sh [--test] [--serve [PORT]]
#
# --serve serves the site on http://127.0.0.1:PORT/ (default 8000) with Python's http.server.
# Environment: WEB_BUILD_DIR (default build-web), BUILD_DIR (the native build, default build).
set -euo pipefail
cd "$(dirname "$0")/.."

test=0
serve=0
port=8000
while [ $# -gt 0 ]; do
  case "$1" in
    --test) test=1 ;;
    --serve) serve=1; if [[ ${2:-} =~ ^[0-9]+$ ]]; then port=$2; shift; fi ;;
    *) echo "web.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done

# The page's header-only libraries are the native build's (glm, nlohmann-json, stb,
# tinyobjloader); setup.sh installs whatever of them and of these is missing.
extra="emscripten"
[ "$test" -eq 1 ] && extra="$extra chromium"
EXTRA_PACKAGES="$extra ${EXTRA_PACKAGES:-}" scripts/setup.sh --deps-only

# Emscripten's tools need Debian's node modules (acorn and the rest).
export NODE_PATH=/usr/share/nodejs${NODE_PATH:+:$NODE_PATH}

# The GLSL front end in the page (llum_glsl, `llum check`): glslang from Debian's own source
# package, pinned, built with emscripten once into a cache outside the clone and reused by
# every later run (and clone). The page's build downloads nothing: it links this folder.
GLSLANG_DEB_VERSION=12.0.0-2
GLSLANG_WASM=${LLUM_GLSLANG_WASM:-${XDG_CACHE_HOME:-$HOME/.cache}/llum/glslang-wasm-$GLSLANG_DEB_VERSION}
build_glslang_wasm() {
  local src
  work=$(mktemp -d "${TMPDIR:-/tmp}/llum-glslang.XXXXXX")
  chmod 755 "$work" # apt fetches as _apt
  trap 'rm -rf "$work"' EXIT # also when a step fails (set -e)
  # apt-get source needs a deb-src entry for bookworm; as root, add one when none is there.
  if ! apt-get source --print-uris glslang >/dev/null 2>&1; then
    if [ "$(id -u)" -ne 0 ]; then
      echo "web.sh: apt-get source glslang needs a deb-src entry (e.g. 'deb-src http://deb.debian.org/debian bookworm main'); add one as root" >&2
      return 1
    fi
    # deb822, signed by the archive's key as Debian's own entries are (a one-line .list entry
    # beside a .sources one with Signed-By makes apt refuse both).
    printf '%s\n' "Types: deb-src" "URIs: http://deb.debian.org/debian" "Suites: bookworm" \
      "Components: main" "Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg" \
      >/etc/apt/sources.list.d/llum-deb-src.sources
    apt-get update -q
  fi
  (cd "$work" && apt-get source -q --download-only "glslang=$GLSLANG_DEB_VERSION") || {
    echo "web.sh: apt-get source glslang=$GLSLANG_DEB_VERSION failed (the page is built against that version)" >&2
    return 1
  }
  local dsc="$work/glslang_$GLSLANG_DEB_VERSION.dsc"
  if [ ! -f "$dsc" ] || ! grep -qx "Version: $GLSLANG_DEB_VERSION" "$dsc"; then
    echo "web.sh: $dsc does not say Version: $GLSLANG_DEB_VERSION" >&2
    return 1
  fi
  dpkg-source -q -x "$dsc" "$work/src" >/dev/null
  src="$work/src"
  # Only the libraries llum_glsl links (no SPIR-V optimizer, no HLSL, no tools).
  nice emcmake cmake -S "$src" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DENABLE_GLSLANG_BINARIES=ON -DENABLE_SPVREMAPPER=OFF -DENABLE_OPT=OFF -DENABLE_CTEST=OFF \
    -DENABLE_HLSL=OFF -DBUILD_EXTERNAL=OFF -DSKIP_GLSLANG_INSTALL=ON >"$work/configure.log" 2>&1 ||
    { cat "$work/configure.log" >&2; return 1; }
  nice cmake --build "$work/build" -j "$(nproc)" --target glslang glslang-default-resource-limits \
    OGLCompiler >"$work/build.log" 2>&1 || { tail -30 "$work/build.log" >&2; return 1; }
  # The cache: lib/ (the static libraries), include/glslang (the source's headers, which
  # llum_glsl's Reader reaches into for the intermediate tree, and the generated build_info.h).
  local out="$work/out"
  mkdir -p "$out/lib" "$out/include"
  find "$work/build" -name '*.a' -exec cp {} "$out/lib/" \;
  (cd "$src" && find glslang -name '*.h' -exec cp --parents {} "$out/include/" \;)
  (cd "$work/build/include" && find glslang -name '*.h' -exec cp --parents {} "$out/include/" \;)
  echo "$GLSLANG_DEB_VERSION" >"$out/VERSION"
  mkdir -p "$(dirname "$GLSLANG_WASM")"
  rm -rf "$GLSLANG_WASM"
  mv "$out" "$GLSLANG_WASM"
}
if [ "$(cat "$GLSLANG_WASM/VERSION" 2>/dev/null)" != "$GLSLANG_DEB_VERSION" ]; then
  echo "web.sh: building glslang $GLSLANG_DEB_VERSION (Debian's source) with emscripten into $GLSLANG_WASM (once)"
  build_glslang_wasm
fi

# ccache in front of emscripten's clang (its own hook: em++ itself is a Python script), with the
# native builds' cache and base folder (scripts/ccache.sh), so a later run recompiles nothing.
source scripts/ccache.sh
command -v ccache > /dev/null && export EM_COMPILER_WRAPPER=ccache
WEB_BUILD_DIR=${WEB_BUILD_DIR:-build-web}
nice emcmake cmake -S . -B "$WEB_BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DLLUM_GLSLANG_WASM="$GLSLANG_WASM" >/dev/null
nice cmake --build "$WEB_BUILD_DIR" -j "$(nproc)"
echo "web.sh: the site is in $WEB_BUILD_DIR/site/ ($(du -k "$WEB_BUILD_DIR/site/llum.wasm" | cut -f1) KiB of wasm)"

if [ "$test" -eq 1 ]; then
  BUILD_DIR=${BUILD_DIR:-build}
  if [ ! -x "$BUILD_DIR/llum" ]; then
    cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release
    nice cmake --build "$BUILD_DIR" -j "$(nproc)" --target llum_cli
  fi
  # playwright-core only (no browser download): it drives Debian's chromium.
  (cd web && npm ci --no-audit --no-fund --loglevel=error)
  LLUM_BIN="$PWD/$BUILD_DIR/llum" LLUM_SITE="$PWD/$WEB_BUILD_DIR/site" \
    LLUM_WEB_OUT="$PWD/$WEB_BUILD_DIR/test-out" node --test web/tests/
fi

if [ "$serve" -eq 1 ]; then
  echo "web.sh: serving http://127.0.0.1:$port/ (Ctrl-C stops)"
  exec python3 -m http.server "$port" --bind 127.0.0.1 --directory "$WEB_BUILD_DIR/site"
fi
