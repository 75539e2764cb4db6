#!/usr/bin/env bash
# Builds llum's libFuzzer targets in the sanitizer build of scripts/sanitize.sh (clang, ASan +
# UBSan, build-asan/: CI has built them there already), seeds each corpus from the project's
# test data and Debian's assimp-testmodels, and runs each target for SECONDS (default 60),
# FUZZ_JOBS of them at a time. Exits non-zero when a target finds a crash; the input that
# crashed is kept in build-asan/crashes/ (turn it into a regression test, then fix).
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(SceneParserFuzz ModelImportFuzz ObjRoundTripFuzz PngReadFuzz PlyRoundTripFuzz
  OwnReadersFuzz GlslReadFuzz CheckTextFuzz BatchWalkFuzz)

EXTRA_PACKAGES="clang libclang-rt-14-dev" scripts/setup.sh --deps-only
# The sanitizer build of scripts/sanitize.sh (CI built it, fuzzers included, in its stage).
source scripts/sanitizer-build.sh
FUZZ_DIR=$ASAN_DIR
configure_sanitizer_build
cmake --build "$FUZZ_DIR" -j "$(nproc)" --target "${targets[@]}"

models=/usr/share/assimp/models
seed() { # seed TARGET FILES...: copies the given files (<= 64 KiB) into the target's corpus
  local dir="$FUZZ_DIR/corpus/$1"; shift
  mkdir -p "$dir"
  for f in "$@"; do
    [ -f "$f" ] && [ "$(stat -c %s "$f")" -le 65536 ] && cp "$f" "$dir/" || true
  done
}
# ModelImportFuzz and OwnReadersFuzz take one byte that picks the extension, then the file.
seed_models() {
  local target=$1; shift
  local dir="$FUZZ_DIR/corpus/$target" i=0
  mkdir -p "$dir"
  local -A code=([obj]=0 [ply]=1 [stl]=2 [off]=3 [gltf]=4 [glb]=5 [3ds]=6)
  [ "$target" = OwnReadersFuzz ] && code=([ply]=0 [off]=1 [stl]=2)
  for f in "$@"; do
    [ -f "$f" ] && [ "$(stat -c %s "$f")" -le 65536 ] || continue
    local ext="${f##*.}"; ext="${ext,,}"
    [ -n "${code[$ext]:-}" ] || continue
    { printf "\\x$(printf %02x "${code[$ext]}")"; cat "$f"; } > "$dir/seed-$((i++))"
  done
}
shopt -s nullglob globstar
seed SceneParserFuzz tests/data/scenes/*.json
seed ObjRoundTripFuzz tests/data/*.obj tests/data/fuzz/*.obj $models/OBJ/*.obj
seed PlyRoundTripFuzz tests/data/*.obj tests/data/fuzz/*.obj $models/OBJ/*.obj
seed PngReadFuzz docs/images/*.png tests/data/fuzz-png/* $models/ReferenceImages/**/*.png
seed_models ModelImportFuzz tests/data/*.{obj,ply,stl,off} $models/{OBJ,PLY,STL,OFF,3DS}/*.* \
  $models/glTF2/**/*.{gltf,glb}
# GlslReadFuzz takes one byte for the stage (odd: vertex), then the text.
mkdir -p "$FUZZ_DIR/corpus/GlslReadFuzz"
i=0
for f in tests/data/check/*/student.* tests/data/trace/*/student.*; do
  case "$f" in *.vert) b='\x01' ;; *) b='\x00' ;; esac
  { printf "$b"; cat "$f"; } > "$FUZZ_DIR/corpus/GlslReadFuzz/seed-$((i++))"
done
seed_models OwnReadersFuzz tests/data/*.{ply,stl,off} $models/{PLY,STL,OFF}/*.*
seed CheckTextFuzz tests/data/check/*/student.frag tests/data/check/*/student.vert

mkdir -p "$FUZZ_DIR/crashes"
export LSAN_OPTIONS=suppressions=$PWD/fuzz/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:suppressions=$PWD/fuzz/ubsan.supp
# Assimp reads in a child process; one that loops is killed after this many seconds (below
# libFuzzer's -timeout, so a looping Assimp is an error, not a fuzzer timeout).
export LLUM_IMPORT_TIMEOUT=5
# CI's short runs take a fixed seed (1), so that a run repeats the last one's mutations and a
# red CI means a change, not the luck of the draw; FUZZ_SEED=0 lets libFuzzer pick one (what a
# long exploring run wants: a PngReadFuzz crash was found so).
FUZZ_SEED=${FUZZ_SEED:-1}
# FUZZ_JOBS targets at a time (default: one per core). Each target is one process on one
# core for its SECONDS, so a run of two at a time on two cores executes as many inputs per
# target as one at a time, in half the time.
FUZZ_JOBS=${FUZZ_JOBS:-$(nproc)}
fuzz_one() { # fuzz_one TARGET: runs it; its output in $FUZZ_DIR/TARGET.log
  local t=$1
  mkdir -p "$FUZZ_DIR/corpus/$t"
  "$FUZZ_DIR/fuzz/$t" "$FUZZ_DIR/corpus/$t" -max_total_time="$seconds" -timeout=120 \
    -seed="$FUZZ_SEED" -rss_limit_mb=4096 -max_len=65536 -print_final_stats=1 \
    -artifact_prefix="$FUZZ_DIR/crashes/$t-" > "$FUZZ_DIR/$t.log" 2>&1
}
declare -A pid_of
running=0
for t in "${targets[@]}"; do
  if [ "$running" -ge "$FUZZ_JOBS" ]; then
    wait -n || true
    running=$((running - 1))
  fi
  echo "== $t: ${seconds}s"
  fuzz_one "$t" &
  pid_of[$t]=$!
  running=$((running + 1))
done
status=0
for t in "${targets[@]}"; do
  if ! wait "${pid_of[$t]}"; then
    echo "fuzz.sh: $t found a crash; see $FUZZ_DIR/$t.log and $FUZZ_DIR/crashes/" >&2
    tail -40 "$FUZZ_DIR/$t.log" >&2
    status=1
  fi
  echo "$t:"
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$FUZZ_DIR/$t.log" | sed "s/^/  /" || true
done
exit $status
