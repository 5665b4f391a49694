"""quadcert.worst_case: the same numbers as `quadcert worst-case`, GIL released, Ctrl-C between starts."""
import _thread
import json
import subprocess
import threading
import time

import pytest

import quadcert

SMALL = dict(starts=1, screen=2, max_iter=2, horizon=4.0)


def test_worst_case_equals_cli(tmp_path, s2_path, quadcert_exe):
    out = tmp_path / "wc"
    subprocess.run([quadcert_exe, "worst-case", s2_path, "--starts", "1", "--screen", "2", "--max-iter", "2",
                    "--horizon", "4", "--out", str(out)], check=True, capture_output=True)
    with open(out / "worst_case.json") as f:
        cli = json.load(f)
    lines = []
    r = quadcert.worst_case(quadcert.load(s2_path), progress=lines.append, **SMALL)
    assert r["ok"]
    assert r["objective"] == cli["objective"]
    assert r["confirmed"] == cli["confirmed"]
    assert any(l.startswith("worst-case: start 0") for l in lines), lines


def test_worst_case_bad_setting_is_an_input_error(s2_path):
    with pytest.raises(quadcert.InputError) as ei:
        quadcert.worst_case(quadcert.load(s2_path), starts=0)
    assert any(p.field.startswith("worst_case.") for p in ei.value.problems)


@pytest.mark.parametrize("jobs", [1, 2])
def test_ctrl_c_stops_a_worst_case_midway(s2_path, jobs):
    """8 starts of ~1 s each; the interrupt comes after 0.5 s. The search must stop before it has
    reported all 8 starts (deferring the interrupt to the end would report all of them) — with
    jobs 2 while it waits for its worker processes, which are killed."""
    lines = []
    t0 = time.perf_counter()

    def fire():
        time.sleep(0.5)
        _thread.interrupt_main()

    threading.Thread(target=fire, daemon=True).start()
    with pytest.raises(KeyboardInterrupt):
        quadcert.worst_case(quadcert.load(s2_path), starts=8, screen=8, max_iter=2, horizon=4.0, jobs=jobs,
                            progress=lines.append)
        time.sleep(60)  # not reached
    starts = [l for l in lines if l.startswith("worst-case: start")]
    assert len(starts) < 8, lines
    assert time.perf_counter() - t0 < 5.0
    # The module works afterwards.
    assert quadcert.worst_case(quadcert.load(s2_path), **SMALL)["ok"]


def test_progress_callback_exception_propagates(s2_path):
    def boom(line):
        raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        quadcert.worst_case(quadcert.load(s2_path), progress=boom, **SMALL)


def test_worst_case_releases_the_gil(s2_path):
    """A ~1-2 s search without progress callback: a Python thread keeps ticking meanwhile."""
    cfg = quadcert.load(s2_path)
    ticks = [0]
    stop = threading.Event()

    def ticker():
        while not stop.is_set():
            ticks[0] += 1
            time.sleep(0.001)

    th = threading.Thread(target=ticker)
    th.start()
    try:
        r = quadcert.worst_case(cfg, **SMALL)
    finally:
        stop.set()
        th.join()
    assert r["ok"]
    assert ticks[0] >= 100, ticks[0]  # holding the GIL would allow a handful (5 ms switch interval)
