"""Ctrl-C (SIGINT) during long C++ work raises KeyboardInterrupt soon, not
when the work's own budget runs out, and the process stays usable."""
import os
import signal
import threading
import time

import pytest

import stplan
from conftest import load_json, scenario_file, without_seconds

HARD = dict(seed=5, obstacles=800, workspace=20.0, pieces=4)  # plans for its whole budget (> 20 s)


@pytest.fixture(autouse=True)
def ctrl_c_raises():
    """SIGINT raises KeyboardInterrupt, as in an interactive python3, also when the
    test runner was started with SIGINT ignored (a background job of a script)."""
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, previous)


def interrupt_after(seconds: float) -> threading.Timer:
    timer = threading.Timer(seconds, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    return timer


def test_ctrl_c_stops_a_long_plan():
    s = stplan.generate(**HARD)
    before = stplan.plan(stplan.Scenario.load(scenario_file("figure4")))
    start = time.monotonic()
    interrupt_after(0.5)
    with pytest.raises(KeyboardInterrupt):
        stplan.plan(s, time_limit=60, node_limit=10**9)
    assert time.monotonic() - start < 10, "the plan ran on after Ctrl-C"
    # Usable afterwards: the same plan as before, and a further plan runs to its limit.
    after = stplan.plan(stplan.Scenario.load(scenario_file("figure4")))
    assert without_seconds(after.to_json()) == without_seconds(before.to_json())
    assert stplan.plan(s, time_limit=0.3, node_limit=10**9).status in ("failed", "solved")


def test_ctrl_c_stops_a_stress_run(tmp_path):
    start = time.monotonic()
    interrupt_after(1.0)
    with pytest.raises(KeyboardInterrupt):
        stplan.stress(2000, 20, jobs=2, out_dir=tmp_path, png=False)
    assert time.monotonic() - start < 30
    summary = load_json(tmp_path / "summary.json")  # the finished part is summarised
    assert summary["interrupted"] is True and summary["done"] < 2000
    assert stplan.stress(2, 3, jobs=1)["done"] == 2
