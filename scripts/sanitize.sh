#!/usr/bin/env bash
# Builds the project (libraries, quadcert, tests; not the benchmarks) with AddressSanitizer +
# UndefinedBehaviorSanitizer (QUADCERT_SANITIZE=ON: -fsanitize=address,undefined
# -fno-sanitize-recover=undefined) in build-sanitize/ and runs the whole ctest suite under them
# (docs/ROBUSTNESS.md, "Sanitizers").
#   scripts/sanitize.sh [extra ctest args...]
# Any sanitizer report fails (exit status 86, distinct from every quadcert exit code): ASan/LSan halt on the first error, UBSan aborts on the first runtime
# error (no recovery), the test that triggered it fails, and the script additionally scans the
# whole ctest log for reports (a report in a child process whose exit status a test ignores still
# fails the script). Exits non-zero when configure, build or any test fails.
# Not run here (the Release suite of scripts/test.sh runs them): three tests that only repeat, end
# to end, pipelines whose every function already runs under the sanitizers in other tests —
#   Determinism.ReproduceIsByteIdenticalWithOneOrTwoJobs  (reproduce four times; reports.reproduce_run
#                                                          runs it once here),
#   Determinism.WorstCaseIsByteIdenticalWithOneOrTwoJobs  (WorstCaseCli.*OneAndThreeJobs covers the pool),
#   install.find_package_consumer                         (compiles a downstream project against the
#                                                          library that CertifyCli.* exercises),
#   OwnAirframe.*                                         (two whole certificates of the Crazyflie files;
#                                                          CertifyCli.* certifies under the sanitizers),
#   reports.reproduce_run, reports.browser                (the whole reproduce job on both cores, 640 s
#                                                          here, and Chromium on its report; Reproduce.*
#                                                          runs the same runs and claims, Report*.* the
#                                                          same report writers),
#   Determinism.CertifyIsByteIdentical                    (certify twice and compare bytes: a property of
#                                                          the Release binary; 410 s here),
#   TuneCli.UnreachableAcceptanceExits1WithTheClosestConstraint
#                                                          (the same failed-tune path as TuneCli.Infeasible*,
#                                                          which stays; 315 s here),
#   Margins.Scenario2DelayAndZohEdgesAreTheirFirstFailures
#                                                          (S2's delay and ZOH first-failure searches,
#                                                          ~1,600 simulations, 42 s in Release; the
#                                                          refinement runs in Bisection.Refinement*),
#   ReachCli.TheShippedScenario2FileIsProvedWithTheObserver
#                                                          (the whole tube of the shipped S2, 161 s here;
#                                                          the observer cells run in ReachObserver.*, the
#                                                          tube in ReachStudy.*, the command in ReachCli.*),
#   ReportCommands.CertifyRunShowsVerdictEvidenceAndTheCertifiedGains
#                                                          (a whole S2 certificate with its tube and its
#                                                          page, 103 s here; CertifyCli.*, ReachCli.Certify*
#                                                          and CertificateSection.* run the same code),
#   MarginsCli.ProvedSideOfScenario2WithAMemberOfItsClassNeverPassesTheSimulatedEdge,
#   MarginGateCli.ProvedEvidenceTakesTheTubesEdgeTheSameAsQuadcertMarginsProved
#                                                          (S2's proved margin edges, 12 and 6 tubes with the
#                                                          observer cells, 43 s and 54 s in Release; the same
#                                                          search runs in MarginProof.* on a loop without
#                                                          observer, the cells in ReachObserver.*),
#   ReachCli.Scenario2WithTable1sJumpsDeclaredAsStepsCoversItsOwnRun
#                                                          (S2's whole tube with Table 1's steps, three observer
#                                                          bounds, 22 s in Release; the restarts run in
#                                                          ReachStudy.DeclaredSteps* and ReachObserver.Stepped*).
# Together they took about 2,100 s of the 4,300 s of sanitized test time (CI must stay under 60 min). The benchmarks are not built:
# they are not tests, and the Release build compiles them with the same -Werror.
# Environment: QUADCERT_SANITIZE_BUILD (build dir), JOBS (parallelism, default 2), CXX (compiler;
# default the system c++, i.e. GCC 12 on Debian 12; clang++ works as well).
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${QUADCERT_SANITIZE_BUILD:-$root/build-sanitize}"
jobs="${JOBS:-2}"
mkdir -p "$build"
t0=$(date +%s)

gen=()
if command -v ninja >/dev/null && [ ! -f "$build/Makefile" ]; then gen=(-G Ninja); fi
echo "sanitize: configuring $build (ASan + UBSan)"
# -O1 -g1: reports with line numbers, a build that fits 2 cores, tests at usable speed.
# -DNDEBUG is kept off so that any assert() (the tests', third-party headers') is checked as well;
# the libraries' own invariants use QUADCERT_DEMAND (common/check.h), armed in every build.
# -Wno-maybe-uninitialized: "sanitizers tend to increase the rate of false positive warnings, most
# notably those around -Wmaybe-uninitialized" (GCC manual, Instrumentation Options); here GCC 12
# reports it inside libstdc++'s <regex>/<functional>. The Release build (scripts/build.sh) keeps
# that warning as an error for quadcert's code; every other warning stays an error here too.
source "$root/scripts/ccache_args.sh"
if ! cmake -S "$root" -B "$build" "${gen[@]}" "${ccache_args[@]}" -DCMAKE_BUILD_TYPE=Release \
     -DCMAKE_CXX_FLAGS_RELEASE="-O1 -g1 -Wno-maybe-uninitialized" \
     -DQUADCERT_SANITIZE=ON -DQUADCERT_WERROR=ON -DQUADCERT_BUILD_TESTS=ON -DQUADCERT_BUILD_BENCH=OFF \
     >"$build/configure.log" 2>&1; then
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
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:detect_stack_use_after_return=1:strict_init_order=1:check_initialization_order=1:halt_on_error=1:abort_on_error=0:exitcode=86}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1:exitcode=86}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$build/lsan.supp}"

echo "sanitize: building (-j$jobs), log in $build/build.log"
start=$(date +%s)
if ! cmake --build "$build" -j"$jobs" >"$build/build.log" 2>&1; then
  grep -E "error|Error" "$build/build.log" | head -40 >&2
  echo "sanitize: build failed (see $build/build.log)" >&2; exit 1
fi
built=$(( $(date +%s) - start ))
echo "sanitize: built in $built s; running the test suite"
# The install test configures a downstream project against the instrumented static libraries; it
# must link the sanitizer runtimes too (CMake takes LDFLAGS for a fresh build tree).
export LDFLAGS="${LDFLAGS:-} -fsanitize=address,undefined"
cd "$build" || exit 1
start=$(date +%s)
skip='^(Sweep\.FullCertificateColumnsAreThoseOfQuadcertCertify|SweepCli\.MpiRanksWriteTheLocalCsvByteForByte|SweepCli\.AKilledMpiRankLosesNoFinishedChunk|SweepMpi\.FewerChunksThanRanks|Determinism\.ReproduceIsByteIdenticalWithOneOrTwoJobs|Determinism\.WorstCaseIsByteIdenticalWithOneOrTwoJobs|install\.find_package_consumer|OwnAirframe\..*|TuneCli\.TunedFileCertifiesAndDoesNotDependOnJobs|reports\.reproduce_run|reports\.browser|Determinism\.CertifyIsByteIdentical|TuneCli\.UnreachableAcceptanceExits1WithTheClosestConstraint|Margins\.Scenario2DelayAndZohEdgesAreTheirFirstFailures|ReachCli\.TheShippedScenario2FileIsProvedWithTheObserver|ReportCommands\.CertifyRunShowsVerdictEvidenceAndTheCertifiedGains|MarginsCli\.ProvedSideOfScenario2WithAMemberOfItsClassNeverPassesTheSimulatedEdge|MarginGateCli\.ProvedEvidenceTakesTheTubesEdgeTheSameAsQuadcertMarginsProved|ReachCli\.Scenario2WithTable1sJumpsDeclaredAsStepsCoversItsOwnRun)$'
ctest --output-on-failure -j"$jobs" --timeout 1800 -E "$skip" "$@" 2>&1 | tee "$build/ctest.log"
rc=${PIPESTATUS[0]}
if grep -qE "ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:|SUMMARY: (Address|UndefinedBehavior|Leak)Sanitizer" \
     "$build/ctest.log"; then
  grep -nE "ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:" "$build/ctest.log" | head -20 >&2
  echo "sanitize: sanitizer reports found in $build/ctest.log" >&2
  rc=1
fi
echo "sanitize: build $built s, tests $(( $(date +%s) - start )) s, total $(( $(date +%s) - t0 )) s, exit $rc"
exit "$rc"
