"""quadcert.margins and quadcert.roa: the numbers of `quadcert margins` / `quadcert roa` for the same
file (bit for bit where the CLI writes JSON doubles, which round-trip), and bad settings as InputError."""
import csv
import json
import math
import subprocess

import pytest
import yaml

import quadcert

SMALL_MARGINS = {"margins": ["disturbance", "torque_limit"], "scan_points": 4, "jobs": 2,
                 "resolution": {"disturbance": 0.1}}  # a first-failure grid on one margin
SMALL_ROA = {"samples": 40, "slice_samples": 16, "horizon": 3.0, "jobs": 2,
             "slices": [{"name": "roll", "x": "e_phi", "y": "p", "x_range": [-1, 1], "y_range": [-10, 10]}],
             "cells": {"nx": 6, "ny": 5, "tau": 0.1}}


def _with_section(tmp_path, s2_path, name, section):
    with open(s2_path) as f:
        data = yaml.safe_load(f)
    data[name] = section
    path = tmp_path / (name + ".yaml")
    with open(path, "w") as f:
        yaml.safe_dump(data, f, sort_keys=False)
    return str(path)


def test_margins_equal_the_cli(tmp_path, s2_path, quadcert_exe):
    path = _with_section(tmp_path, s2_path, "margins", SMALL_MARGINS)
    out = tmp_path / "m"
    subprocess.run([quadcert_exe, "margins", path, "--out", str(out)], check=True, capture_output=True)
    with open(out / "margins.json") as f:
        cli = json.load(f)
    r = quadcert.margins(quadcert.load(path))
    assert r["evidence"] == "simulated"
    assert r["simulations"] == cli["simulations"]
    assert [m["id"] for m in r["margins"]] == [m["id"] for m in cli["margins"]] == ["M.disturbance", "M.torque_limit"]
    for py_m, cli_m in zip(r["margins"], cli["margins"]):
        assert py_m["status"] == cli_m["status"]
        assert py_m["value"] == cli_m["value"]
        assert list(py_m["bracket"]) == cli_m["bracket"]
        assert py_m["simulations"] == cli_m["simulations"]
        # scans/<margin>.csv: every scan point, value and metric at 10 significant digits
        with open(out / cli_m["scan_csv"]) as f:
            rows = [r for r in csv.DictReader(f) if r["phase"] == "scan"]
        assert py_m["scan"].shape == (len(rows), 3)
        for (v, m, ok), row in zip(py_m["scan"].tolist(), rows):
            assert math.isclose(v, float(row["value"]), rel_tol=1e-9)
            assert m == pytest.approx(float(row["metric"]), rel=1e-9) or (math.isinf(m) and "inf" in row["metric"])
            assert ok == float(row["pass"])
        with open(out / cli_m["scan_csv"]) as f:
            fine = [r for r in csv.DictReader(f) if r["phase"] == "refinement"]
        assert py_m["refinement"].shape[0] == len(fine) == cli_m["refinement"]["simulations"]
        assert [v for v, _, _ in py_m["refinement"].tolist()] == [float(row["value"]) for row in fine]
        assert py_m["resolution"] == cli_m["refinement"]["resolution"]
    assert r["margins"][0]["resolution"] == 0.1 and len(r["margins"][0]["refinement"]) > 0
    # the override selects margins; jobs does not change the numbers
    one = quadcert.margins(quadcert.load(path), margins=["disturbance"], jobs=1)
    assert one["margins"][0]["value"] == r["margins"][0]["value"]


def test_margins_proved_side(tmp_path, s2_path):
    # proved=True (quadcert margins --proved): each margin gets its proved side; a margin the tube
    # cannot carry says why and runs no tube; without the flag "proved" is None
    path = _with_section(tmp_path, s2_path, "margins", {"margins": ["input_delay"], "scan_points": 4,
                                                       "resolution": {"input_delay": 0}})
    cfg = quadcert.load(path)
    r = quadcert.margins(cfg, proved=True)
    p = r["margins"][0]["proved"]
    assert p["status"] == "not_supported" and p["evidence"] == "undecided"
    assert "delay" in p["message"] and p["tubes"] == [] and math.isnan(p["edge"])
    assert quadcert.margins(cfg)["margins"][0]["proved"] is None
    # the proved side needs the file's reach: section
    with open(path) as f:
        data = yaml.safe_load(f)
    del data["reach"]
    bare = tmp_path / "no_reach.yaml"
    with open(bare, "w") as f:
        yaml.safe_dump(data, f, sort_keys=False)
    with pytest.raises(quadcert.InputError) as ei:
        quadcert.margins(quadcert.load(str(bare)), proved=True)
    assert any(q.field == "proved" and "reach" in q.rule for q in ei.value.problems)


def test_margins_bad_name_is_an_input_error(s2_path):
    with pytest.raises(quadcert.InputError) as ei:
        quadcert.margins(quadcert.load(s2_path), margins=["no_such_margin"])
    assert any(p.field.startswith("margins") for p in ei.value.problems)


def test_roa_equals_the_cli(tmp_path, s2_path, quadcert_exe):
    path = _with_section(tmp_path, s2_path, "roa", SMALL_ROA)
    out = tmp_path / "r"
    subprocess.run([quadcert_exe, "roa", path, "--out", str(out)], check=True, capture_output=True)
    with open(out / "roa.json") as f:
        cli = json.load(f)
    r = quadcert.roa(quadcert.load(path))
    assert r["json"]["evidence"] == "sampled"
    assert r["json"]["box"]["counts"] == cli["box"]["counts"]
    assert r["json"]["slices"][0]["cell_map"]["basin_area"] == cli["slices"][0]["cell_map"]["basin_area"]
    assert r["points"].shape == (40, 6)
    with open(out / "roa_samples.csv") as f:
        rows = list(csv.DictReader(f))
    assert r["classes"] == [row["class"] for row in rows]
    for p, row in zip(r["points"], rows):  # the CSV has 9 significant digits
        assert all(math.isclose(p[j], float(row[k]), rel_tol=1e-8, abs_tol=1e-12)
                   for j, k in enumerate(["e_phi", "e_theta", "e_psi", "p", "q", "r"]))
    conv = [c == "converged" for c in r["classes"]]
    assert all(math.isnan(t) != c for t, c in zip(r["t_converge"], conv))


def test_roa_bad_override_is_an_input_error(s2_path):
    with pytest.raises(quadcert.InputError) as ei:
        quadcert.roa(quadcert.load(s2_path), samples=0)
    assert any(p.field.startswith("roa") for p in ei.value.problems)
