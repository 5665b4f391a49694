"""The module and the `quadcert` command give the same numbers for the same file."""
import csv
import json
import math
import subprocess

import numpy as np

import quadcert


def _num(x):
    return math.nan if x is None else x


def test_simulate_equals_cli_csv_and_json(tmp_path, s2_path, quadcert_exe):
    out = tmp_path / "sim"
    subprocess.run([quadcert_exe, "simulate", s2_path, "--controller", "fdoacm", "--out", str(out)], check=True,
                   capture_output=True)
    res = quadcert.simulate(quadcert.load(s2_path), controller="fdoacm")
    with open(out / "trajectory.csv") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    assert set(header) == set(quadcert.COLUMNS) and len(header) == len(quadcert.COLUMNS)
    assert len(body) == len(res)
    # The CSV holds each value in its shortest round-trip form (reports/formats/csv_number.h): parsed back,
    # every cell must be the module's double, bit for bit (-0 is printed as 0).
    for j, name in enumerate(header):
        col = res[name]
        want = np.array([float(r[j]) for r in body])
        assert np.array_equal(col + 0.0, want), name
    with open(out / "summary.json") as f:
        summary = json.load(f)
    assert summary["simulation"]["ok"] == res.ok
    for key in ("t_end", "rhs_evals", "steps", "segments"):
        assert summary["simulation"][key] == res.status[key], key
    for ch in ("p", "q", "r"):
        for k, v in summary["metrics"][ch].items():
            a, b = _num(v), res.metrics[ch][k]
            assert (math.isnan(a) and math.isnan(b)) or a == b, (ch, k, a, b)


def test_certify_equals_cli_certificate_bit_for_bit(tmp_path, s2_path, quadcert_exe):
    out = tmp_path / "cert"
    p = subprocess.run([quadcert_exe, "certify", s2_path, "--samples", "2000", "--out", str(out)],
                       capture_output=True)
    assert p.returncode in (0, 1), p.stderr  # 1: not certified (a finding, not an error)
    with open(out / "certificate.json") as f:
        cli = json.load(f)
    cert = quadcert.certify(quadcert.load(s2_path), samples=2000)
    assert cert.certified == cli["certified"]
    assert (p.returncode == 0) == cert.certified
    assert len(cert.checks) == len(cli["checks"]) > 0
    for got, want in zip(cert.checks, cli["checks"]):
        for field in ("id", "channel", "form", "holds", "required", "vacuous", "ref", "note", "latex", "evidence"):
            assert getattr(got, field) == want[field], (got.id, field)
        for field in ("value", "margin"):
            a, b = getattr(got, field), want[field]
            if b is None:  # NaN/inf are written as null
                assert not math.isfinite(a), (got.id, field, a)
            else:
                # JSON carries the shortest round-trip form: parsing gives the very same double.
                assert a == b, (got.id, field, a, b)
        # the hint (its sentence) and the ratio to the simulation are the CLI's too
        assert got.hint == (want["hint"]["text"] if want["hint"] is not None else None), got.id
        r = want["ratio_to_simulation"]
        assert (r is None and not math.isfinite(got.ratio_to_simulation)) or got.ratio_to_simulation == r, got.id
    assert cert.policy == cli["policy"]


def test_zero_copy_view(s2_path):
    res = quadcert.simulate(quadcert.load(s2_path))
    assert res.data.dtype == np.float64 and res.data.shape == (len(res), len(quadcert.COLUMNS))
    assert not res.data.flags.owndata  # it views the C++ records
    col = res.phi
    assert np.shares_memory(col, res.data)
    assert res["t"][0] == 0.0 and res.t[-1] == 10.0
