# Sourced by scripts/sanitize.sh and scripts/fuzz.sh: the one sanitizer build both use
# (clang, ASan + UBSan, RelWithDebInfo, in $ASAN_DIR, default build-asan). It builds the
# whole suite and the libFuzzer targets; the layers the fuzzers feed (core, io, scene, glsl)
# carry libFuzzer's coverage instrumentation too. `configure_sanitizer_build` configures it.
# Its debug information names the sources relative to the clone (-fdebug-prefix-map), so
# that ccache can hand a clone in another folder the objects of an earlier one.
source scripts/ccache.sh
ASAN_DIR=${ASAN_DIR:-build-asan}
configure_sanitizer_build() {
  cmake -S . -B "$ASAN_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_COMPILER=clang++ -DLLUM_SANITIZE=address,undefined -DLLUM_BUILD_FUZZERS=ON \
    -DCMAKE_CXX_FLAGS="-fdebug-prefix-map=$PWD=." \
    "${CCACHE_ARGS[@]}" > "$ASAN_DIR.configure.log" 2>&1 ||
    { cat "$ASAN_DIR.configure.log"; return 1; }
}
