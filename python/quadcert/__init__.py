"""quadcert: simulate and certify the gains of the quadrotor attitude controller (NDI + FDO + anti-saturation)
of Zhang, Li, Zhang, Appl. Sci. 2024, 14, 3639 — the C++ library's calls, from Python.

    cfg = quadcert.load("configs/paper_s2.yaml")
    cfg.controller.C1 = [4, 4, 4]          # validated at once (quadcert.InputError)
    res = quadcert.simulate(cfg, controller="fdoacm")
    res.t, res.phi, res.data, res.metrics["p"]["iae"]
    cert = quadcert.certify(cfg, samples=2000)
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import List, Optional

import numpy as np

from ._errors import InputError, NumericalError, Problem
from ._ulog import ULog, read_ulog
from . import _quadcert
from ._quadcert import (Config, DisturbanceParams, FacmGains, FdoParams, InitialState, IntegratorParams,
                        PlantParams, SimulationParams, load, loads)

__all__ = ["load", "loads", "simulate", "certify", "worst_case", "margins", "roa", "reproduce", "sweep", "tune", "Config", "SimulationResult", "Certificate",
           "Check", "InputError", "NumericalError", "Problem", "COLUMNS", "read_ulog", "ULog"]

#: The names of the columns of SimulationResult.data, in its (memory) order; each is a column name of
#: the CLI's trajectory.csv (reports/formats/trajectory_csv.cc), which orders them differently.
COLUMNS: List[str] = list(_quadcert.columns)
_INDEX = {name: i for i, name in enumerate(COLUMNS)}


class SimulationResult:
    """One run: ``data`` is an (N, 43) float64 array viewing the C++ records without a copy; every
    CSV column is an attribute (``res.phi``) or item (``res["u1_p"]``), a strided view of ``data``."""

    def __init__(self, d: dict):
        self.data: np.ndarray = d.pop("data")
        self.ok: bool = d["ok"]
        self.message: str = d["message"]
        self.variable: str = d["variable"]
        self.t_end: float = d["t_end"]
        self.metrics: Optional[dict] = d["metrics"]
        #: tracking | not_settled | lost_control (as summary.json's "control"); None without metrics
        self.control: Optional[dict] = d["control"]
        self.status = {k: d[k] for k in ("ok", "message", "t_end", "rhs_evals", "steps", "segments")}
        self.controller: str = d["controller"]
        self.label: str = d["label"]
        self.dhat: str = d["dhat"]

    columns = COLUMNS

    def __getitem__(self, name: str) -> np.ndarray:
        return self.data[:, _INDEX[name]]

    def __getattr__(self, name: str) -> np.ndarray:
        i = _INDEX.get(name)
        if i is None:
            raise AttributeError(name)
        return self.data[:, i]

    def __len__(self) -> int:
        return self.data.shape[0]


def simulate(cfg: Config, controller: str = "", output_dt: Optional[float] = None, check_signals_every: int = 100,
             raise_on_failure: bool = True, metrics: bool = True) -> SimulationResult:
    """Simulates one run of ``cfg`` (``controller``: ndi, facm, fdoacm, ccfntsm; "" = the first run).

    The GIL is released; Ctrl-C is checked every ``check_signals_every`` accepted integrator steps
    (0: never) and raises KeyboardInterrupt. A run that fails numerically raises NumericalError
    (with time and variable) unless ``raise_on_failure`` is False (then ``ok`` is False).
    ``metrics=False`` skips analysis::compute_metrics (``metrics`` is then None)."""
    d = _quadcert.simulate(cfg, controller, None if output_dt is None else float(output_dt),
                           int(check_signals_every), bool(metrics))
    res = SimulationResult(d)
    if not res.ok and raise_on_failure:
        raise NumericalError(res.message, res.t_end, res.variable)
    return res


@dataclass(frozen=True)
class Check:
    """One certificate row (proofs_numeric/certificate.h). value/margin are NaN when not computable."""

    id: str
    channel: str
    form: str
    value: float
    margin: float
    holds: bool
    required: bool
    vacuous: bool
    ref: str
    note: str
    latex: str
    #: proved | refuted | sampled | simulated (e.g. the margin rows M.*) | computed | not_applicable
    evidence: str = "computed"
    #: the row's value over the same quantity in the scenario's own simulation (NaN: none)
    ratio_to_simulation: float = float("nan")
    #: failing required rows: which parameter moves the margin, which way (None: no hint)
    hint: Optional[str] = None


@dataclass(frozen=True)
class Certificate:
    checks: List[Check]
    certified: bool
    failed_summary: str
    policy: List[str]

    def __iter__(self):
        return iter(self.checks)

    def __len__(self) -> int:
        return len(self.checks)


def certify(cfg: Config, samples: int = 0, require: Optional[List[str]] = None) -> Certificate:
    """proofs::certify(cfg, cfg.certify, opts): every check of Theorems 1–2 on the configured gains,
    plus the margin rows M.<margin> of margins.thresholds (as ``quadcert certify``; evidence simulated).

    ``samples`` overrides certify.direct.samples (0: the file's); ``require`` replaces the policy.
    The GIL is released. Ctrl-C stops it midway (at the next simulation step, prover box or
    direct-check sample) and no certificate is returned."""
    d = _quadcert.certify(cfg, int(samples), require)
    return Certificate([Check(**c) for c in d["checks"]], d["certified"], d["failed_summary"], list(d["policy"]))


def worst_case(cfg: Config, controller: str = "", *, starts: Optional[int] = None, screen: Optional[int] = None,
               max_iter: Optional[int] = None, jobs: Optional[int] = None, horizon: Optional[float] = None,
               seed: Optional[int] = None, progress=None) -> dict:
    """analysis::worst_case on the run ``controller`` with the file's worst_case: section
    (config::read_worst_case) and these overrides. Returns the main numbers as a dict. The GIL is
    released. Ctrl-C stops the search midway (at the next simulation step, or while it waits for its
    worker processes, jobs > 1, which are then killed). ``progress(line)`` receives the progress
    lines of this process (after the screening and after each start); an exception it raises stops
    the search too."""
    return _quadcert.worst_case(cfg, controller, starts, screen, max_iter, jobs, horizon, seed, progress)


def margins(cfg: Config, controller: str = "", *, margins: Optional[List[str]] = None,
            scan_points: Optional[int] = None, jobs: Optional[int] = None, proved: bool = False) -> dict:
    """analysis::compute_margins on the run ``controller`` with the file's margins: section
    (config::read_margins) and these overrides — the numbers of ``quadcert margins``' margins.json.
    Returns {"run", "nominal", "simulations", "evidence": "simulated", "margins": [{"id", "margin",
    "unit", "status", "value", "bracket", "tolerance", "simulations", "scan": (n, 3) array of
    (value, metric, pass), ..., "proved"}]}. ``proved=True`` (as ``quadcert margins --proved``, or
    margins.proved: true in the file) adds each margin's proved side from the reachable tube of the
    file's reach: section: "proved" = {"status", "edge", "not_proved", "evidence", "comparable",
    "class_note", "tubes", ...} (None without it). The GIL is released; Ctrl-C stops the run midway
    (at the next simulation step, or while it waits for its worker processes, which are then killed)."""
    return _quadcert.margins(cfg, controller, margins, scan_points, jobs, proved)


def roa(cfg: Config, controller: str = "", *, samples: Optional[int] = None, jobs: Optional[int] = None,
        seed: Optional[int] = None) -> dict:
    """The region-of-attraction study of ``quadcert roa`` (studies::run_roa) with the file's roa:
    section and these overrides. Returns {"json": roa.json as a dict, "points": (N, 6) array of the
    box samples (e_phi, e_theta, e_psi, p, q, r), "classes": their outcome per sample, "t_converge":
    (N,) array, NaN where not converged}. Evidence: sampled. The GIL is released; Ctrl-C stops the
    study midway."""
    return _quadcert.roa(cfg, controller, samples, jobs, seed)


def reproduce(out: Optional[str] = None, *, configs: Optional[str] = None, jobs: int = 1, worst_case: str = "config",
              margins: str = "config", roa: str = "quick", force: bool = False, progress=None) -> dict:
    """``quadcert reproduce`` as a call (studies::run_reproduce): the paper's Section 4 simulated, both
    gain sets certified, Scenario 2's worst case / margins / ROA (each "none" to skip; worst_case
    "quick", roa "config"), the claims of MODEL.md §7 and the HTML report. With ``out`` every file
    is written there, all or nothing — the same bytes as the command's, its run.json included (a
    directory holding another command's results is refused unless ``force``). ``configs``: the directory of
    paper_s1.yaml, paper_s2.yaml, paper_fig3.yaml (default: the installed or source tree's).
    Returns {"summary": summary.json as a dict, "files": the file names, "claims_hold",
    "claims_total", "wall_s", "out"}. The GIL is released; Ctrl-C stops it midway and writes
    nothing. ``progress(line)`` receives its progress lines."""
    return _quadcert.reproduce(out, configs, jobs, worst_case, margins, roa, force, progress)


def sweep(cfg: Config, params: Optional[List[str]] = None, *, samples: Optional[int] = None,
          what: Optional[List[str]] = None, run: Optional[str] = None, seed: Optional[int] = None,
          sampler: Optional[str] = None, jobs: Optional[int] = None, time_limit: Optional[float] = None) -> dict:
    """``quadcert sweep`` on the local cores (studies::run_sweep): ``params`` as --param ("PATH=SPEC";
    default: the file's sweep.params), the other settings likewise over the file's sweep: section.
    Returns {"csv": the text of sweep.csv, "json": sweep.json as a dict}; the CSV is the command's,
    byte for byte. Bad input raises InputError with every problem, before any point runs. The GIL
    is released; Ctrl-C stops it midway."""
    return _quadcert.sweep(cfg, params, samples, what, run, seed, sampler, jobs, time_limit)


def tune(cfg: Config, *, objective: Optional[str] = None, free: Optional[List[str]] = None,
         jobs: Optional[int] = None) -> dict:
    """``quadcert tune`` (studies::run_tune): the file's tune: section with ``objective`` ("margin",
    "residual", "ise"), ``free`` (gain paths) and ``jobs`` over it, validated as the command's flags
    are. Returns {"json": tune.json as a dict, "tuned": bool, "tuned_yaml": the tuned file's text
    (None when nothing certifiable was found; json["closest"] says what came closest)}. Bad input
    raises InputError with every problem. The GIL is released; Ctrl-C stops it midway."""
    return _quadcert.tune(cfg, objective, free, jobs)
