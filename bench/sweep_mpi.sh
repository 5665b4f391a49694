#!/usr/bin/env bash
# Sweep throughput, local vs MPI (issue 16; results in docs/PERFORMANCE.md):
#   bash bench/sweep_mpi.sh [BUILD_DIR] [POINTS]
# runs the same Scenario-2 sweep (controller.C1[0] over POINTS values, FDOACM, 10 s, metrics) on
# 1 local process, 2 local processes and `mpirun -np 2`, prints points/s of each and checks that
# the three sweep.csv files are byte-identical.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
n=${2:-2000}
q=$build/apps/quadcert
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
run() {  # label, command...
  local label=$1; shift
  local t0 t1
  t0=$(date +%s.%N)
  "$@" >"$out/$label.log" 2>&1 || { cat "$out/$label.log"; exit 1; }
  t1=$(date +%s.%N)
  awk -v n="$n" -v a="$t0" -v b="$t1" -v l="$label" 'BEGIN { printf "%-12s %8.2f s  %8.1f points/s\n", l, b - a, n / (b - a) }'
}
args=(sweep configs/paper_s2.yaml --param "controller.C1[0]=2:6:$n" --run fdoacm)
run local-1 "$q" "${args[@]}" --jobs 1 --out "$out/l1"
run local-2 "$q" "${args[@]}" --jobs 2 --out "$out/l2"
run mpi-2 mpirun --allow-run-as-root --oversubscribe -np 2 "$q" "${args[@]}" --out "$out/m2"
cmp "$out/l1/sweep.csv" "$out/l2/sweep.csv" && cmp "$out/l1/sweep.csv" "$out/m2/sweep.csv" && echo "sweep.csv identical (local 1, local 2, mpirun -np 2)"
