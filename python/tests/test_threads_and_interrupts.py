"""The GIL is released during simulate/certify/worst_case, and Ctrl-C stops a long simulation,
a certification and the margins midway.

No speed is asserted (timed tests are not allowed; speed is in bench/): the GIL test checks that
Python code runs *while* the C++ call is under way, which is impossible if the call held the GIL."""
import _thread
import signal
import threading
import time

import pytest

import quadcert
from conftest import S2


def _long_cfg(horizon):
    cfg = quadcert.load(str(S2))
    cfg.simulation.output_dt = 0.1
    cfg.simulation.horizon = horizon
    return cfg


def _horizon_lasting(seconds):
    """A horizon (s of simulated time) whose run takes about `seconds` of wall time on this machine.

    The runs' speed differs several-fold between machines and loads (a fixed 300 s horizon took
    0.09 s on the CI machine and 0.6 s here), so the length is calibrated, not assumed: a 300 s
    run is timed and the horizon scaled, with a floor of 300 s."""
    cfg = _long_cfg(300.0)
    t0 = time.perf_counter()
    quadcert.simulate(cfg, check_signals_every=0)
    per_run = max(time.perf_counter() - t0, 1e-3)
    return max(300.0, 300.0 * seconds / per_run)


def _run_while_counting(fn):
    """Runs fn() in a thread; meanwhile the calling thread counts its own loop iterations."""
    done = threading.Event()
    started = threading.Event()
    out = {}

    def work():
        started.set()
        t0 = time.perf_counter()
        out["value"] = fn()
        out["seconds"] = time.perf_counter() - t0
        done.set()

    th = threading.Thread(target=work)
    th.start()
    started.wait()
    ticks = 0
    while not done.is_set():
        ticks += 1
        time.sleep(0.001)
    th.join()
    return out, ticks


def test_simulate_releases_the_gil():
    # check_signals_every=0: the run never takes the GIL back, so the main thread's ticks can only
    # come from the GIL being released. A 1 ms sleep loop ticks ~100 times per 0.1 s even on a
    # loaded machine; holding the GIL would leave at most a handful (before/after the call).
    cfg = _long_cfg(_horizon_lasting(0.5))
    out, ticks = _run_while_counting(lambda: quadcert.simulate(cfg, check_signals_every=0))
    assert out["value"].ok
    assert out["seconds"] > 0.1, "run too short for the test to mean anything"
    assert ticks >= 20, (ticks, out["seconds"])


def test_two_threads_simulate_at_the_same_time():
    """Each thread notes when its C++ run is under way (the main thread samples an 'inside' counter);
    with the GIL released both runs are seen inside simultaneously."""
    cfg = _long_cfg(_horizon_lasting(0.6))
    inside = [0]
    lock = threading.Lock()
    barrier = threading.Barrier(2)

    def work():
        barrier.wait()
        with lock:
            inside[0] += 1
        quadcert.simulate(cfg, check_signals_every=0)
        with lock:
            inside[0] -= 1

    ths = [threading.Thread(target=work) for _ in range(2)]
    for t in ths:
        t.start()
    both = 0
    while any(t.is_alive() for t in ths):
        with lock:
            if inside[0] == 2:
                both += 1
        time.sleep(0.001)
    for t in ths:
        t.join()
    # The main thread samples every ~1 ms and saw both calls under way at the same time, many times:
    # each run takes ~0.6 s, so overlapping runs give hundreds of samples. Were the GIL held, the
    # main thread could sample only in the moments between one call's return and its decrement
    # (a few GIL switch intervals of 5 ms), not 50 times.
    assert both >= 50, both


def test_results_of_parallel_threads_equal_serial():
    cfg = _long_cfg(20.0)
    serial = quadcert.simulate(cfg).data.copy()
    results = [None, None]

    def work(i):
        results[i] = quadcert.simulate(cfg).data

    ths = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in ths:
        t.start()
    for t in ths:
        t.join()
    import numpy as np
    assert all(np.array_equal(r, serial) for r in results)


@pytest.mark.parametrize("how", ["interrupt_main", "pthread_kill"])
def test_ctrl_c_stops_a_long_simulation(how):
    # 20000 s of simulated time takes ~40 s of CPU; the interrupt comes after 0.5 s.
    cfg = _long_cfg(20000.0)

    def fire():
        time.sleep(0.5)
        if how == "interrupt_main":
            _thread.interrupt_main()
        else:
            signal.pthread_kill(threading.main_thread().ident, signal.SIGINT)

    threading.Thread(target=fire, daemon=True).start()
    t0 = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        quadcert.simulate(cfg)
    elapsed = time.perf_counter() - t0
    # Stopped long before the end: a full run takes tens of seconds.
    assert elapsed < 10.0, elapsed
    # The module still works afterwards.
    assert quadcert.simulate(_long_cfg(1.0)).ok


def _interrupt_after(seconds):
    """Interrupts the main thread after `seconds`; returns a dict that gets the firing time."""
    fired = {}

    def fire():
        time.sleep(seconds)
        fired["t"] = time.perf_counter()
        _thread.interrupt_main()

    threading.Thread(target=fire, daemon=True).start()
    return fired


def test_ctrl_c_stops_certify_midway():
    """certify of Scenario 2 with 20,000 direct-check samples per check takes tens of seconds; the
    interrupt after 0.5 s stops it at its next interruption point (a simulation step, a prover box,
    a direct-check sample): KeyboardInterrupt within a few seconds, no certificate returned."""
    cfg = quadcert.load(str(S2))
    fired = _interrupt_after(0.5)
    got = None
    with pytest.raises(KeyboardInterrupt):
        got = quadcert.certify(cfg, samples=20000)
        time.sleep(60)  # not reached
    assert got is None
    assert time.perf_counter() - fired["t"] < 5.0
    # the module still works afterwards
    assert quadcert.simulate(_long_cfg(1.0)).ok


@pytest.mark.parametrize("jobs", [1, 2])
def test_ctrl_c_stops_margins_midway(jobs):
    """All 15 margins (hundreds of simulations, several seconds of CPU) interrupted after 0.3 s, in
    this process (jobs 1: at a simulation step) and with two worker processes (jobs 2: the wait
    asks every 50 ms and kills them)."""
    cfg = quadcert.load(str(S2))
    fired = _interrupt_after(0.3)
    with pytest.raises(KeyboardInterrupt):
        quadcert.margins(cfg, jobs=jobs)
        time.sleep(60)  # not reached
    assert time.perf_counter() - fired["t"] < 3.0
