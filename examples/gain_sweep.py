#!/usr/bin/env python3
"""Monte-Carlo gain sweep over C1 (the paper's c1 of (14)) with the quadcert Python module.

For each C1 value on a grid, every channel gets C1 and the loop is simulated under Scenario 2's
disturbance with `--samples` random perturbations of the initial attitude (uniform in
±`--spread` rad about the file's x1(0), fixed seed). Writes to OUT_DIR:
  gain_sweep.csv          C1, sample, x1(0), IAE and settling time of each channel, peak |u|/u_max
  gain_sweep_iae.png      mean and range of the summed IAE against C1
  gain_sweep_phi.png      φ − φd of the nominal start for each C1
Headless (matplotlib's Agg backend). Usage:
  PYTHONPATH=build/python python3 examples/gain_sweep.py configs/paper_s2.yaml out/gain_sweep
"""
import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import quadcert  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("config")
    ap.add_argument("out_dir")
    ap.add_argument("--c1-min", type=float, default=2.0)
    ap.add_argument("--c1-max", type=float, default=6.0)
    ap.add_argument("--points", type=int, default=9)
    ap.add_argument("--samples", type=int, default=4, help="random initial attitudes per C1 (plus the nominal one)")
    ap.add_argument("--spread", type=float, default=0.1, help="half-width of the initial-attitude box, rad")
    ap.add_argument("--horizon", type=float, default=None, help="override simulation.horizon, s")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--controller", default="fdoacm")
    a = ap.parse_args(argv)
    os.makedirs(a.out_dir, exist_ok=True)

    base = quadcert.load(a.config)
    if a.horizon is not None:
        base.simulation.horizon = a.horizon
    x10 = np.array(base.initial.x1)
    rng = np.random.default_rng(a.seed)
    starts = [x10] + [x10 + rng.uniform(-a.spread, a.spread, 3) for _ in range(a.samples)]
    grid = np.linspace(a.c1_min, a.c1_max, a.points)

    rows, nominal = [], {}
    for c1 in grid:
        cfg = base.copy()
        try:
            cfg.controller.C1 = [c1, c1, c1]
        except quadcert.InputError as e:  # e.g. a C1 that breaks a gain rule: reported, skipped
            print(f"C1 = {c1:g}: {e}", file=sys.stderr)
            continue
        for k, x1 in enumerate(starts):
            cfg.initial.x1 = x1
            try:
                res = quadcert.simulate(cfg, controller=a.controller)
            except quadcert.NumericalError as e:
                print(f"C1 = {c1:g}, sample {k}: failed at t = {e.time} s ({e.variable})", file=sys.stderr)
                continue
            m = res.metrics
            rows.append({"C1": c1, "sample": k, "phi0": x1[0], "theta0": x1[1], "psi0": x1[2],
                         **{f"iae_{ch}": m[ch]["iae"] for ch in "pqr"},
                         **{f"settling_{ch}": m[ch]["settling_time"] for ch in "pqr"},
                         "peak_u_ratio": max(m[ch]["peak_u_ratio"] for ch in "pqr")})
            if k == 0:
                nominal[c1] = (res.t.copy(), (res.phi - res.phi_d).copy())

    if not rows:
        print("gain_sweep: no run succeeded", file=sys.stderr)
        return 3
    with open(os.path.join(a.out_dir, "gain_sweep.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)

    c1s = sorted({r["C1"] for r in rows})
    iae = {c: [r["iae_p"] + r["iae_q"] + r["iae_r"] for r in rows if r["C1"] == c] for c in c1s}
    fig, ax = plt.subplots(figsize=(6, 4))
    mean = [np.mean(iae[c]) for c in c1s]
    ax.fill_between(c1s, [min(iae[c]) for c in c1s], [max(iae[c]) for c in c1s], alpha=0.3, label="range over starts")
    ax.plot(c1s, mean, "o-", label="mean")
    ax.set_xlabel("C1 (1/s)")
    ax.set_ylabel("IAE summed over channels (rad s)")
    ax.set_title(f"{base.name}: {a.controller}, {len(starts)} starts per gain")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(a.out_dir, "gain_sweep_iae.png"), dpi=100)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(6, 4))
    for c1, (t, e) in sorted(nominal.items()):
        ax.plot(t, e, label=f"C1 = {c1:g}")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("phi - phi_d (rad)")
    ax.legend(fontsize="small")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out_dir, "gain_sweep_phi.png"), dpi=100)
    plt.close(fig)
    best = min(c1s, key=lambda c: np.mean(iae[c]))
    print(f"gain_sweep: {len(rows)} runs; lowest mean IAE at C1 = {best:g} "
          f"({np.mean(iae[best]):.4g} rad s); wrote {a.out_dir}/gain_sweep.csv, gain_sweep_iae.png, gain_sweep_phi.png")
    return 0 if all(math.isfinite(v) for v in mean) else 3


if __name__ == "__main__":
    sys.exit(main())
