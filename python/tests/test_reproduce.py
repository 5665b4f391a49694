"""quadcert.reproduce (studies::run_reproduce): the same files as `quadcert reproduce`, byte for byte
(JSON with measured durations removed, as tests/apps/determinism_test.cc does; index.html shows the
durations and is compared by its presence); bad options raise InputError; Ctrl-C stops it midway
and writes nothing."""
import _thread
import json
import pathlib
import subprocess
import threading
import time

import pytest

import quadcert
from conftest import SOURCE_DIR

# The measured durations (docs/ROBUSTNESS.md, "Determinism"); nothing else may differ.
TIMING = {"wall_s", "ipopt_wall_s", "random_wall_s", "simulation_s", "gradient_s", "gradient_cost_ratio"}


def _strip(j):
    if isinstance(j, dict):
        return {k: _strip(v) for k, v in j.items() if k not in TIMING}
    if isinstance(j, list):
        return [_strip(v) for v in j]
    return j


def _small_configs(dir: pathlib.Path) -> pathlib.Path:
    """The paper's three files with short horizons and a small direct check (the certificate's
    numbers are still every check's; only the sampling is smaller)."""
    out = dir / "configs"
    out.mkdir()
    for name, horizon in (("paper_s1.yaml", "1.0"), ("paper_s2.yaml", "3.0"), ("paper_fig3.yaml", "1.0")):
        text = (SOURCE_DIR / "configs" / name).read_text().replace("horizon: 10.0", "horizon: " + horizon)
        if name != "paper_fig3.yaml" and "\ncertify:" not in text:
            text += "\ncertify:\n  direct: {samples: 500, starts: 2, max_iter: 20}\n"
        (out / name).write_text(text)
    return out


def _snapshot(dir: pathlib.Path) -> dict:
    files = {}
    for f in sorted(p for p in dir.rglob("*") if p.is_file()):
        rel = str(f.relative_to(dir))
        if f.suffix == ".html":
            files[rel] = "present"
        elif f.suffix == ".json":
            files[rel] = json.dumps(_strip(json.loads(f.read_text())), sort_keys=True)
        else:
            files[rel] = f.read_bytes()
    return files


def test_reproduce_writes_the_clis_files(tmp_path, quadcert_exe):
    configs = _small_configs(tmp_path)
    lines = []
    run = quadcert.reproduce(str(tmp_path / "py"), configs=str(configs), jobs=1, worst_case="none", margins="none",
                             roa="none", progress=lines.append)
    subprocess.run([quadcert_exe, "reproduce", "--out", str(tmp_path / "cli"), "--configs", str(configs), "--jobs", "2",
                    "--worst-case", "none", "--margins", "none", "--roa", "none"], check=True, capture_output=True)
    py, cli = _snapshot(tmp_path / "py"), _snapshot(tmp_path / "cli")
    assert sorted(py) == sorted(cli)
    for name in py:
        assert py[name] == cli[name], name
    assert sorted(run["files"] + ["run.json"]) == sorted(py)  # the manifest is written with them
    manifest = json.loads((tmp_path / "py" / "run.json").read_text())
    assert manifest["command"] == "reproduce" and "index.html" in manifest["files"]
    assert run["summary"] == json.loads((tmp_path / "py" / "summary.json").read_text())
    assert run["claims_total"] == len(run["summary"]["claims"]) and 0 <= run["claims_hold"] <= run["claims_total"]
    assert [c["config"] for c in run["summary"]["certificates"]] == ["paper_s1", "paper_s2"]
    assert any("s2_fdoacm" in l for l in lines) and any("claims of the paper hold" in l for l in lines)


def test_reproduce_without_out_returns_the_names_and_writes_nothing(tmp_path):
    configs = _small_configs(tmp_path)
    run = quadcert.reproduce(configs=str(configs), worst_case="none", margins="none", roa="none")
    assert "index.html" in run["files"] and "full/s2_fdoacm.csv" in run["files"] and run["out"] is None
    assert sorted(p.name for p in tmp_path.iterdir()) == ["configs"]


@pytest.mark.parametrize("kw, field", [({"roa": "huge"}, "roa"), ({"worst_case": "all"}, "worst_case"),
                                       ({"margins": "quick"}, "margins"), ({"jobs": 0}, "jobs")])
def test_bad_options_raise_input_error_naming_the_field(tmp_path, kw, field):
    with pytest.raises(quadcert.InputError) as e:
        quadcert.reproduce(str(tmp_path / "out"), **kw)
    assert any(p.field == field for p in e.value.problems), e.value.problems
    assert not (tmp_path / "out").exists()


def test_ctrl_c_stops_reproduce_midway_and_writes_nothing(tmp_path):
    """The whole reproduce (margins, worst case, ROA: tens of seconds) interrupted after 1 s, with
    two worker processes: KeyboardInterrupt, the workers killed, no file in the output directory."""
    def fire():
        time.sleep(1.0)
        _thread.interrupt_main()

    threading.Thread(target=fire, daemon=True).start()
    t0 = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        quadcert.reproduce(str(tmp_path / "out"), jobs=2)
        time.sleep(120)  # not reached
    # Far below the full run's tens of seconds: the wait for the workers asks every 50 ms.
    assert time.perf_counter() - t0 < 20.0
    assert not any(p.is_file() for p in (tmp_path / "out").rglob("*"))
