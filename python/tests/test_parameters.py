"""Every bound parameter: load -> attribute -> simulate round trip, and validation on assignment.

For each parameter the same change is made twice: in the YAML text (then quadcert.loads) and as an
attribute of the loaded Config. Both configs must read back the new value and simulate to the
same trajectory bit for bit (np.array_equal), and — where the parameter enters the loop — a
trajectory different from the unchanged file's (so the attribute really reaches the C++ run)."""
import numpy as np
import pytest
import yaml

import quadcert
from conftest import S2

HORIZON = 1.0  # s: short runs keep the test fast; every parameter below acts within 1 s
# The file's loop does not saturate in the first second (max |u| = 0.19 N m < 0.5), so the
# auxiliary system (K1..K4, b1; driven by u1 - u) would stay at 0: the base of these tests lowers
# u_max to 0.1 N m so that every gain acts.
U_MAX = [0.1, 0.1, 0.1]

# (section, attribute, YAML path, new value, changes the fdoacm trajectory within 1 s)
CASES = [
    ("plant", "J", ("plant", "J"), [0.005, 0.0045, 0.007], True),
    ("plant", "u_max", ("plant", "u_max"), [0.08, 0.09, 0.12], True),
    ("plant", "cos_theta_min", ("plant", "cos_theta_min"), 1e-5, False),
    ("controller", "C1", ("controller", "C1"), [4.0, 4.0, 4.0], True),
    ("controller", "C2", ("controller", "C2"), [1.5, 1.2, 1.1], True),
    ("controller", "C3", ("controller", "C3"), [12.0, 14.0, 16.0], True),
    ("controller", "C4", ("controller", "C4"), [0.5, 0.8, 1.2], True),
    ("controller", "K1", ("controller", "K1"), [4.0, 6.0, 5.5], True),
    ("controller", "K2", ("controller", "K2"), [0.5, 1.5, 2.0], True),
    ("controller", "K3", ("controller", "K3"), [3.0, 2.5, 1.5], True),
    ("controller", "K4", ("controller", "K4"), [0.2, 0.05, 0.3], True),
    ("controller", "b1", ("controller", "b1"), [0.1, 0.02, 0.07], True),
    ("controller", "m", ("controller", "m"), 97, True),
    ("controller", "n", ("controller", "n"), 101, True),
    ("observer", "A1", ("observer", "A1"), [80.0, 90.0, 110.0], True),
    ("observer", "A2", ("observer", "A2"), [250.0, 320.0, 280.0], True),
    ("observer", "k", ("observer", "k"), [90.0, 110.0, 95.0], True),
    ("initial", "x1", ("initial", "x1"), [0.1, -0.05, 0.2], True),
    ("initial", "x2", ("initial", "x2"), [0.2, 0.1, -0.1], True),
    ("initial", "lambda1", ("initial", "lambda1"), [0.01, 0.02, -0.01], True),
    ("initial", "lambda2", ("initial", "lambda2"), [0.1, -0.1, 0.05], True),
    ("initial", "dhat", ("initial", "dhat"), [1.0, 0.5, -0.5], True),
    ("disturbance", "scale", ("disturbance", "scale"), 0.5, True),
    ("disturbance", "kind", ("disturbance", "kind"), "zero", True),
    ("simulation", "t0", ("simulation", "t0"), 0.5, True),
    ("simulation", "output_dt", ("simulation", "output_dt"), 0.002, True),
]
INTEGRATOR_CASES = [
    ("rtol", 1e-9, True),
    ("atol", 1e-11, True),
    ("dt", 2e-4, True),
    ("max_step", 0.005, True),
]


def _file_dict():
    d = yaml.safe_load(S2.read_text())
    d["simulation"]["horizon"] = HORIZON
    d["plant"]["u_max"] = U_MAX
    d.pop("worst_case", None)  # its `after: 2` s must lie inside the horizon (every section is validated)
    return d


def _loads(d):
    return quadcert.loads(yaml.safe_dump(d), source="<test>")


def _base():
    cfg = quadcert.load(str(S2))
    cfg.simulation.horizon = HORIZON
    cfg.plant.u_max = U_MAX
    return cfg


def _readback_equal(got, want):
    if isinstance(want, list):
        return np.array_equal(np.asarray(got), np.asarray(want, dtype=float))
    return got == want


BASELINE = None


def _baseline():
    global BASELINE
    if BASELINE is None:
        BASELINE = quadcert.simulate(_base(), "fdoacm").data.copy()
    return BASELINE


def test_baseline_is_the_file_itself():
    """An unchanged file and its loads() text simulate identically (the comparison is meaningful)."""
    assert np.array_equal(quadcert.simulate(_loads(_file_dict()), "fdoacm").data, _baseline())


@pytest.mark.parametrize("section,attr,ypath,value,changes", CASES, ids=[f"{c[0]}.{c[1]}" for c in CASES])
def test_round_trip(section, attr, ypath, value, changes):
    d = _file_dict()
    d[ypath[0]][ypath[1]] = value
    if ypath == ("disturbance", "kind"):  # a key of the old kind would be refused (issue 9)
        d["disturbance"] = {"kind": value, "scale": d["disturbance"].get("scale", 1.0)}
    from_file = _loads(d)
    via_attr = _base()
    setattr(getattr(via_attr, section), attr, value)
    assert _readback_equal(getattr(getattr(from_file, section), attr), value)
    assert _readback_equal(getattr(getattr(via_attr, section), attr), value)
    a = quadcert.simulate(from_file, "fdoacm").data
    b = quadcert.simulate(via_attr, "fdoacm").data
    assert np.array_equal(a, b)
    if changes:
        base = _baseline()
        assert a.shape != base.shape or not np.array_equal(a, base)


@pytest.mark.parametrize("attr,value,changes", INTEGRATOR_CASES, ids=[c[0] for c in INTEGRATOR_CASES])
def test_round_trip_integrator(attr, value, changes):
    d = _file_dict()
    d["simulation"]["integrator"][attr] = value
    from_file = _loads(d)
    via_attr = _base()
    setattr(via_attr.simulation.integrator, attr, value)
    assert getattr(via_attr.simulation.integrator, attr) == value
    a = quadcert.simulate(from_file, "fdoacm").data
    assert np.array_equal(a, quadcert.simulate(via_attr, "fdoacm").data)
    if changes:
        assert not np.array_equal(a, _baseline())


def test_horizon_round_trip():
    cfg = _base()
    cfg.simulation.horizon = 0.5
    assert cfg.simulation.horizon == 0.5
    res = quadcert.simulate(cfg)
    assert res.t_end == 0.5 and res.t[-1] == 0.5


@pytest.mark.parametrize("section,attr,bad,field", [
    ("controller", "C1", [4, -1, 4], "controller.C1[1]"),
    ("plant", "J", [0.004, 0.0, 0.006], "plant.J[1]"),
    ("plant", "u_max", [float("nan"), 0.5, 0.5], "plant.u_max[0]"),
    ("observer", "A1", [100, 100, -3], "observer.A1[2]"),
    ("controller", "m", 98, "controller.m"),
    ("simulation", "horizon", -1.0, "simulation.horizon"),
    ("disturbance", "scale", float("inf"), "disturbance.scale"),
])
def test_bad_assignment_raises_at_once_and_changes_nothing(section, attr, bad, field):
    cfg = quadcert.load(str(S2))
    before = np.array(getattr(getattr(cfg, section), attr), copy=True)
    with pytest.raises(quadcert.InputError) as ei:
        setattr(getattr(cfg, section), attr, bad)
    assert isinstance(ei.value, ValueError)
    assert any(p.field == field for p in ei.value.problems), ei.value.problems
    assert np.array_equal(np.asarray(getattr(getattr(cfg, section), attr)), before)


def test_unknown_kind_is_an_input_error():
    cfg = quadcert.load(str(S2))
    with pytest.raises(quadcert.InputError) as ei:
        cfg.disturbance.kind = "gusts"
    assert ei.value.problems[0].field == "disturbance.kind"
    with pytest.raises(quadcert.InputError):
        cfg.simulation.integrator.kind = "euler"


def test_vectors_are_read_only_copies():
    """In-place edits would bypass validation, so NumPy refuses them."""
    cfg = quadcert.load(str(S2))
    with pytest.raises(ValueError):
        cfg.controller.C1[0] = -5.0
    assert cfg.controller.C1[0] == 3.75


def test_section_objects_refer_to_the_config():
    cfg = quadcert.load(str(S2))
    ctrl = cfg.controller
    ctrl.C1 = [4.5, 4.5, 4.5]
    assert cfg.controller.C1[0] == 4.5
    other = cfg.copy()
    other.controller.C1 = [5.0, 5.0, 5.0]
    assert cfg.controller.C1[0] == 4.5


def test_a_number_sets_all_three_channels_as_in_the_file():
    # the YAML file accepts `C1: 5` for [5, 5, 5]; the attribute does the same (issue 27: it raised
    # a raw TypeError), and what is neither a number nor three numbers is an InputError naming it
    cfg = quadcert.load(str(S2))
    cfg.controller.C1 = 5
    assert list(cfg.controller.C1) == [5.0, 5.0, 5.0]
    cfg.plant.u_max = 0.4
    assert list(cfg.plant.u_max) == [0.4, 0.4, 0.4]
    for bad in ("five", [1.0, 2.0], True, {"p": 1}):
        with pytest.raises(quadcert.InputError) as ei:
            cfg.controller.C1 = bad
        assert ei.value.problems[0].field == "controller.C1", ei.value.problems
        assert "must be a number or a list of 3 numbers" in ei.value.problems[0].rule
    assert list(cfg.controller.C1) == [5.0, 5.0, 5.0]


def test_plausibility_warnings_reach_python():
    import warnings
    text = S2.read_text().replace("u_max: [0.5, 0.5, 0.5]", "u_max: [1000, 0.5, 0.5]")
    assert text != S2.read_text(), "paper_s2.yaml no longer sets u_max: [0.5, 0.5, 0.5]"
    with pytest.warns(UserWarning, match=r"plant\.u_max\[0\] = 1000: outside"):
        cfg = quadcert.loads(text, "s2.yaml")
    assert any(w.startswith("plant.u_max[0] = 1000") for w in cfg.warnings)
    # the paper's file loads without one; an edit that makes it implausible is warned about when it runs
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        cfg = quadcert.load(str(S2))
    assert cfg.warnings == []
    cfg.plant.u_max = [0.5, 0.5, 1000]
    cfg.simulation.horizon = 0.1
    assert any(w.startswith("plant.u_max[2] = 1000") for w in cfg.warnings)
    with pytest.warns(UserWarning, match=r"plant\.u_max\[2\] = 1000"):
        quadcert.simulate(cfg)


def test_a_lost_control_is_stated():
    # issue 27: a disturbance torque above u_max tumbles the quad; the result says so
    cfg = quadcert.load(str(S2))
    cfg.simulation.horizon = 8.0
    assert quadcert.simulate(cfg).control["status"] == "tracking"
    cfg.plant.u_max = [0.01, 0.5, 0.5]  # J_x * 8 rad/s^2 = 0.032 N m > 0.01
    res = quadcert.simulate(cfg)
    assert res.control["status"] == "lost_control", res.control
    assert abs(res.control["final_error"][0]) > np.pi / 2
    assert "roll error" in res.control["message"]
