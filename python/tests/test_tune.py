"""quadcert.tune (issue 14): bad settings raise InputError listing every problem; unreachable
acceptance returns not tuned with the closest constraint, as the command does."""
import pytest

import quadcert

from conftest import SOURCE_DIR


def _s2_with_tune(tmp_path, tune):
    text = (SOURCE_DIR / "configs" / "paper_s2.yaml").read_text().replace("horizon: 10.0", "horizon: 4.0")
    path = tmp_path / "s2.yaml"
    path.write_text(text + "\ntune:\n" + tune)
    return path


def test_bad_overrides_raise_input_error_with_every_problem(tmp_path):
    cfg = quadcert.load(str(_s2_with_tune(tmp_path, "  starts: 2\n")))
    with pytest.raises(quadcert.InputError) as e:
        quadcert.tune(cfg, objective="fastest", free=["controller.m", "observer.A9"])
    text = "\n".join(str(p) for p in e.value.problems)
    assert "tune.objective" in text and "tune.free[0]" in text and "tune.free[1]" in text


def test_unreachable_acceptance_is_not_tuned_and_names_the_closest(tmp_path):
    cfg = quadcert.load(str(_s2_with_tune(tmp_path, "  u_margin: 0.99\n  starts: 2\n  candidates: 1\n  backtracks: 1\n")))
    r = quadcert.tune(cfg, free=["controller.C1", "controller.C3"])
    assert not r["tuned"] and r["tuned_yaml"] is None
    assert r["json"]["status"] == "not_certifiable"
    assert "peak |u|/u_max" in r["json"]["closest"]
    assert [v["path"] for v in r["json"]["variables"]] == ["controller.C1", "controller.C3"]
