# Sourced by the build scripts: ccache (Debian's; setup.sh installs it) in front of the
# compilers, when it is there. It helps where the same source is compiled twice with the same
# flags: the CPU-only build's layers and tests (the full Release build compiled them already)
# and every build of a later CI run on the same machine (the cache is ~/.cache/ccache, not
# the clone). CCACHE_BASEDIR makes paths inside the clone relative, so build/ and build-cpu/,
# or two clones, share entries. Sets CCACHE_ARGS (cmake arguments, empty without ccache).
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
CCACHE_ARGS=()
if command -v ccache > /dev/null; then
  CCACHE_ARGS=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
