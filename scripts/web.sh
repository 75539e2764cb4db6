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
# ccache in front of emscripten's clang (its own hook: em++ itself is a Python script), with the
# native builds' cache and base folder (scripts/ccache.sh), so a later run recompiles nothing.
source scripts/ccache.sh
command -v ccache > /dev/null && export EM_COMPILER_WRAPPER=ccache
WEB_BUILD_DIR=${WEB_BUILD_DIR:-build-web}
nice emcmake cmake -S . -B "$WEB_BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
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
