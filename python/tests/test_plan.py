"""plan(): the same plans as `stplan plan`, NumPy views of them, options
checked, the GIL released so threads plan at once."""
import threading
import time

import numpy as np
import pytest

import stplan
from conftest import SCENARIOS, scenario_file, without_seconds

FIGURE4 = scenario_file("figure4")


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_plan_file_is_the_clis(path, run_cli, tmp_path):
    run_cli("plan", path, "-o", tmp_path / "cli.json")
    p = stplan.plan(stplan.Scenario.load(path))
    p.save(tmp_path / "py.json")
    cli_bytes = (tmp_path / "cli.json").read_text()
    assert without_seconds((tmp_path / "py.json").read_text()) == without_seconds(cli_bytes)
    assert without_seconds(p.to_json()) == without_seconds(cli_bytes)


@pytest.mark.parametrize("cli_args, kwargs", [
    (["--vmax", "0.5"], {"vmax": 0.5}),
    (["--speed-norm", "2"], {"speed_norm": "2"}),
    (["--objective", "fixed_time", "--final-time", "9"], {"objective": "fixed_time", "final_time": 9}),
    (["--objective", "min_distance"], {"objective": "min_distance"}),
    (["--exact", "2"], {"exact": 2}),
])
def test_overrides_are_the_clis(cli_args, kwargs, run_cli, tmp_path):
    run_cli("plan", FIGURE4, "-o", tmp_path / "cli.json", *cli_args)
    p = stplan.plan(stplan.Scenario.load(FIGURE4), **kwargs)
    assert without_seconds(p.to_json()) == without_seconds((tmp_path / "cli.json").read_text())
    assert stplan.check(p.scenario, p).valid


def test_plan_fields_and_arrays():
    p = stplan.plan(stplan.Scenario.load(FIGURE4), vmax=1.0)
    assert p.solved and p.status == "solved" and p.reason == ""
    tr = p.trajectory
    assert tr.dtype == np.float64 and tr.ndim == 2 and tr.shape[1] == 3 and tr.shape[0] >= 2
    assert not tr.flags.writeable
    assert p.arrival_time == tr[-1, 0]
    assert p.length == pytest.approx(np.sum(np.linalg.norm(np.diff(tr[:, 1:], axis=0), axis=1)))
    assert list(tr[0, 1:]) == [5, 0] and list(tr[-1, 1:]) == [0, 2]
    assert isinstance(p.stats, dict) and p.stats["nodes_expanded"] >= 1
    assert all(isinstance(v, float) for v in p.stats.values())
    assert p.scenario.to_dict()["robot"]["vmax"] == 1.0
    # position_at: rows at their own times, the middle of a segment, clamped ends, any shape of times.
    assert stplan.position_at(p, tr[1, 0]).shape == (2,)
    np.testing.assert_array_equal(stplan.position_at(p, tr[:, 0]), tr[:, 1:])
    mid = (tr[0] + tr[1]) / 2
    np.testing.assert_allclose(stplan.position_at(p, mid[0]), mid[1:], rtol=0, atol=1e-12)
    grid = stplan.position_at(p, np.linspace(0, 20, 12).reshape(3, 4))
    assert grid.shape == (3, 4, 2) and grid.dtype == np.float64
    np.testing.assert_array_equal(grid[-1, -1], tr[-1, 1:])
    np.testing.assert_array_equal(stplan.position_at(p, [-1.0]), tr[:1, 1:])


def test_3d_and_unsolved_shapes():
    p3 = stplan.plan(stplan.Scenario.load(scenario_file("space3d")))
    assert p3.solved and p3.trajectory.shape[1] == 4
    assert stplan.position_at(p3, [0.0, 1.0]).shape == (2, 3)
    none = stplan.plan(stplan.Scenario.load(scenario_file("infeasible")))
    assert none.status == "infeasible" and none.reason and not none.solved
    assert none.trajectory.shape == (0, 3) and none.trajectory.dtype == np.float64
    with pytest.raises(ValueError, match="no trajectory"):
        stplan.position_at(none, 1.0)


def test_loaded_plan_is_the_written_one(tmp_path):
    s = stplan.Scenario.load(FIGURE4)
    p = stplan.plan(s)
    p.save(tmp_path / "v15.json")
    q = stplan.Plan.load(tmp_path / "v15.json", s)
    assert q.label == "v15" and q.scenario is None
    assert q.to_json() == p.to_json()
    np.testing.assert_array_equal(q.trajectory, p.trajectory)


@pytest.mark.parametrize("kwargs, path", [
    ({"vmax": 0}, "vmax"), ({"vmax": float("nan")}, "vmax"), ({"time_limit": -1}, "time_limit"),
    ({"objective": "fastest"}, "objective"), ({"speed_norm": "1"}, "speed_norm"),
    ({"objective": "fixed_time"}, "final_time"), ({"node_limit": 0}, "node_limit"), ({"exact": -2}, "exact"),
])
def test_bad_options(kwargs, path):
    with pytest.raises(stplan.InputError) as e:
        stplan.plan(stplan.Scenario.load(FIGURE4), **kwargs)
    assert e.value.path == path


def test_two_threads_plan_the_same_plans():
    s = stplan.Scenario.load(FIGURE4)
    speeds = [1.5, 1.0, 0.5, 1.5, 1.0, 0.5]
    alone = {v: without_seconds(stplan.plan(s, vmax=v).to_json()) for v in set(speeds)}
    results = {}

    def worker(k):
        for i in range(k, len(speeds), 2):
            results[i] = without_seconds(stplan.plan(s, vmax=speeds[i]).to_json())

    threads = [threading.Thread(target=worker, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert [results[i] for i in range(len(speeds))] == [alone[v] for v in speeds]


def test_gil_is_released_while_planning():
    # A plan that runs for its whole 1.5 s budget in a thread; meanwhile this
    # thread keeps running Python, which it could not if plan() held the GIL.
    s = stplan.generate(5, 800, workspace=20.0, pieces=4)
    started, ticks = [], []
    worker = threading.Thread(target=lambda: (started.append(time.monotonic()),
                                              stplan.plan(s, time_limit=1.5, node_limit=10**9)))
    worker.start()
    while worker.is_alive():
        ticks.append(time.monotonic())
        time.sleep(0.001)
    end = time.monotonic()
    assert end - started[0] > 1.0, "the plan must last long enough to tell"
    inside = [t for t in ticks if started[0] + 0.3 < t < end - 0.3]
    assert len(inside) > 50, f"this thread ran {len(inside)} times while the plan ran"
