"""Every exception type of the module, with its fields."""
import pytest

import quadcert


def test_input_error_carries_every_problem_with_line_and_column(s2_path):
    text = open(s2_path).read()
    text = text.replace("C1: [3.75, 3.75, 3.75]", "C1: [-3.75, 3.75, 3.75]")
    text = text.replace("A2: [300, 300, 300]", "A2: [300, 0, 300]")
    with pytest.raises(quadcert.InputError) as ei:
        quadcert.loads(text, source="edited.yaml")
    e = ei.value
    assert isinstance(e, ValueError)
    fields = {p.field: p for p in e.problems}
    assert "controller.C1[0]" in fields and "observer.A2[1]" in fields, e.problems
    c1 = fields["controller.C1[0]"]
    assert c1.value == "-3.75" and c1.rule
    want_line = 1 + next(i for i, l in enumerate(text.splitlines()) if "C1: [-3.75" in l)
    assert c1.line == want_line and c1.column > 0
    assert "controller.C1[0]" in str(e)


def test_missing_file_is_an_input_error():
    with pytest.raises(quadcert.InputError) as ei:
        quadcert.load("/nonexistent/file.yaml")
    assert ei.value.problems and ei.value.problems[0].rule


def test_unknown_controller_is_an_input_error(s2_path):
    with pytest.raises(quadcert.InputError) as ei:
        quadcert.simulate(quadcert.load(s2_path), controller="ndi")
    assert "fdoacm" in ei.value.problems[0].rule


def test_bad_output_dt_is_an_input_error(s2_path):
    with pytest.raises(quadcert.InputError) as ei:
        quadcert.simulate(quadcert.load(s2_path), output_dt=-1e-3)
    assert ei.value.problems[0].field == "output_dt"


def test_numerical_error_has_time_and_variable(s2_path):
    """θ(0) = 1.5 rad with the singularity guard at cos θ >= 0.1: the run stops at once."""
    cfg = quadcert.load(s2_path)
    cfg.plant.cos_theta_min = 0.1
    cfg.initial.x1 = [0.0, 1.5, 0.0]
    with pytest.raises(quadcert.NumericalError) as ei:
        quadcert.simulate(cfg)
    e = ei.value
    assert isinstance(e, RuntimeError)
    assert e.variable == "theta", (str(e), e.variable)
    assert 0.0 <= e.time < 1.0
    res = quadcert.simulate(cfg, raise_on_failure=False)
    assert not res.ok and res.variable == "theta" and res.t_end == e.time
