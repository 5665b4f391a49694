# Sourced by build.sh, sanitize.sh and fuzz.sh: compiles through ccache when it is installed
# (scripts/setup.sh installs it), so a CI run on a machine that built the same sources before —
# another clone, another branch — recompiles only what changed. Paths are hashed relative to the
# clone's root (CCACHE_BASEDIR), so clones at different paths share the cache. A cold cache costs
# a few per cent; the results are those of the compiler (ccache checks the preprocessed input,
# flags and compiler, and `CCACHE_DISABLE=1` turns it off).
ccache_args=()
if command -v ccache >/dev/null 2>&1 && [ -z "${CCACHE_DISABLE:-}" ]; then
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}"
  ccache_args=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
