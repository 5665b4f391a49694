"""quadcert.sweep (studies::run_sweep): the CSV of `quadcert sweep` byte for byte, its rows parse to
the design's points, a Monte-Carlo probability comes with its interval, and bad parameters raise
InputError naming every one of them."""
import csv
import io
import json
import subprocess

import pytest

import quadcert
from conftest import S2


def _short(tmp_path):
    text = S2.read_text().replace("horizon: 10.0", "horizon: 3.0")
    p = tmp_path / "s2.yaml"
    p.write_text(text)
    return p


def test_sweep_equals_the_cli(tmp_path, quadcert_exe):
    path = _short(tmp_path)
    params = ["controller.C1[0]=2:6:3", "plant.J[2]=rel(±10%)"]
    r = quadcert.sweep(quadcert.load(str(path)), params, samples=3, what=["metrics", "spec"], jobs=2)
    cmd = [quadcert_exe, "sweep", str(path), "--samples", "3", "--what", "metrics,spec", "--out", str(tmp_path / "cli")]
    for p in params:
        cmd += ["--param", p]
    subprocess.run(cmd, check=True, capture_output=True)
    assert r["csv"] == (tmp_path / "cli" / "sweep.csv").read_text()
    rows = list(csv.DictReader(io.StringIO(r["csv"])))
    assert len(rows) == 9 and [float(x["controller.C1[0]"]) for x in rows[::3]] == [2.0, 4.0, 6.0]
    assert r["json"]["design"]["kind"] == "grid_monte_carlo"
    cli = json.loads((tmp_path / "cli" / "sweep.json").read_text())
    assert r["json"]["probabilities"] == cli["probabilities"]
    p = r["json"]["probabilities"][0]
    assert p["name"] == "spec_pass" and p["ci95"][0] <= p["p"] <= p["ci95"][1]


def test_bad_parameters_raise_input_error_with_every_problem(tmp_path):
    cfg = quadcert.load(str(_short(tmp_path)))
    with pytest.raises(quadcert.InputError) as e:
        quadcert.sweep(cfg, ["controller.C9=1:2:3", "plant.J[0]=uniform(2,1)"], what=["metrics", "speed"])
    text = "\n".join(str(p) for p in e.value.problems)
    assert "controller.C9" in text and "lo < hi" in text and "speed" in text
