#!/usr/bin/env bash
# Builds the whole tree with AddressSanitizer + UndefinedBehaviorSanitizer (QUADCERT_SANITIZE=ON)
# in build-asan/ and runs the whole test suite under them (docs/ROBUSTNESS.md).
#   scripts/sanitize.sh [extra ctest args...]
# Any sanitizer report fails the test that triggered it (halt_on_error); the script exits
# non-zero when configure, build or any test fails, and ends with ctest's summary line.
# Environment: QUADCERT_ASAN_BUILD (build dir), JOBS (parallelism, default 2).
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${QUADCERT_ASAN_BUILD:-$root/build-asan}"
jobs="${JOBS:-2}"
mkdir -p "$build"

echo "sanitize: configuring $build (ASan + UBSan)"
# -O1 -g1: sanitizer reports with line numbers, a build that fits 2 cores, tests at usable speed
if ! cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -g1" \
     -DQUADCERT_SANITIZE=ON -DQUADCERT_BUILD_TESTS=ON -DQUADCERT_BUILD_BENCH=OFF >"$build/configure.log" 2>&1; then
  cat "$build/configure.log" >&2; echo "sanitize: configure failed" >&2; exit 1
fi

# Third-party libraries are not instrumented; their own leaks at exit are not ours.
cat >"$build/lsan.supp" <<'SUPP'
leak:libipopt
leak:libcoinmumps
leak:libdmumps
leak:libgfortran
leak:libopen-pal
leak:libmpi
leak:libhwloc
SUPP
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:detect_stack_use_after_return=1:strict_init_order=1:check_initialization_order=1:halt_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$build/lsan.supp}"

echo "sanitize: building (-j$jobs), log in $build/build.log"
start=$(date +%s)
if ! cmake --build "$build" -j"$jobs" >"$build/build.log" 2>&1; then
  grep -E "error|Error" "$build/build.log" | head -40 >&2
  echo "sanitize: build failed (see $build/build.log)" >&2; exit 1
fi
echo "sanitize: built in $(( $(date +%s) - start )) s; running the test suite"
cd "$build" || exit 1
ctest --output-on-failure -j"$jobs" --timeout 1800 "$@" 2>&1 | tee "$build/ctest.log"
rc=${PIPESTATUS[0]}
if grep -qE "ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:" "$build/ctest.log"; then
  echo "sanitize: sanitizer reports found in $build/ctest.log" >&2
  rc=1
fi
exit "$rc"
