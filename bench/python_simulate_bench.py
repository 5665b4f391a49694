#!/usr/bin/env python3
"""Overhead of calling simulate from Python (target: <= 5 % over the C++ run).

Times 100 runs of the 10-s Scenario-2 FDOACM loop through quadcert.simulate and compares them
with bench/simulate_bench.cc's BM_Scenario2Fdoacm/1/8 (the same loop: Table-1 disturbance,
dopri5 rtol 1e-8, atol 1e-10, 10,001 recorded rows), run by this script when --cpp-bench names
the built program. The loop of the file is set to the benchmark's settings (default integrator:
max_step 0), and the script checks that both take the same number of right-hand-side
evaluations, i.e. do the same computation. Reports the CPU time per run (process time: the
machine is shared, wall time would measure the neighbours), the minimum and the median of
`--repeats` batches.

  PYTHONPATH=build/python python3 bench/python_simulate_bench.py configs/paper_s2.yaml \
      --cpp-bench build/bench/simulate_bench
"""
import argparse
import json
import statistics
import subprocess
import sys
import time

import quadcert


def bench_python(cfg, runs, repeats, **kw):
    per_run = []
    evals = None
    for _ in range(repeats):
        t0 = time.process_time()
        for _ in range(runs):
            res = quadcert.simulate(cfg, "fdoacm", **kw)
        per_run.append((time.process_time() - t0) / runs)
        evals = res.status["rhs_evals"]
    return per_run, evals


def bench_cpp(exe, repeats):
    out = subprocess.run([exe, "--benchmark_filter=BM_Scenario2Fdoacm/1/8$", f"--benchmark_repetitions={repeats}",
                          "--benchmark_format=json"], check=True, capture_output=True, text=True).stdout
    runs = [b for b in json.loads(out)["benchmarks"] if b.get("run_type") == "iteration"]
    scale = {"ms": 1e-3, "us": 1e-6, "ns": 1e-9, "s": 1.0}
    cpu = [b["cpu_time"] * scale[b["time_unit"]] for b in runs]
    return cpu, int(runs[0]["rhs_evals"])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("config")
    ap.add_argument("--runs", type=int, default=100)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--cpp-bench", default=None, help="path of the built simulate_bench")
    a = ap.parse_args()
    cfg = quadcert.load(a.config)
    cfg.simulation.integrator.max_step = 0.0  # the benchmark's default IntegratorParams
    cfg.simulation.integrator.dt = 1e-4
    cfg.simulation.integrator.rtol = 1e-8
    cfg.simulation.integrator.atol = 1e-10
    cfg.simulation.output_dt = 1e-3
    rows = {}
    rows["python simulate (metrics off)"] = bench_python(cfg, a.runs, a.repeats, metrics=False)
    rows["python simulate (metrics off, no Ctrl-C checks)"] = bench_python(cfg, a.runs, a.repeats, metrics=False,
                                                                           check_signals_every=0)
    rows["python simulate (default: metrics on)"] = bench_python(cfg, a.runs, a.repeats)
    cpp = None
    if a.cpp_bench:
        cpp = bench_cpp(a.cpp_bench, a.repeats)
        rows["C++ BM_Scenario2Fdoacm/1/8"] = cpp
    print(f"{'':50s} {'min ms':>8s} {'median ms':>10s} {'rhs evals':>10s} {'overhead (min)':>15s}")
    for name, (t, evals) in rows.items():
        over = ""
        if cpp:
            over = f"{100 * (min(t) / min(cpp[0]) - 1):+.1f} %"
        print(f"{name:50s} {1e3 * min(t):8.3f} {1e3 * statistics.median(t):10.3f} {evals:10d} {over:>15s}")
    if cpp and any(ev != cpp[1] for _, ev in rows.values()):
        print("WARNING: rhs evaluations differ: not the same computation", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
