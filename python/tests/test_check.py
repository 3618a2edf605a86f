"""check() and replay(): the reports of `stplan check -o` and `stplan
validate -o`, as dicts; the verdicts can fail."""
import json

import pytest

import stplan
from conftest import load_json, scenario_file

FIGURE4 = scenario_file("figure4")


@pytest.fixture(scope="module")
def planned(tmp_path_factory):
    folder = tmp_path_factory.mktemp("planned")
    s = stplan.Scenario.load(FIGURE4)
    p = stplan.plan(s)
    p.save(folder / "plan.json")
    return s, p, folder / "plan.json"


def test_check_report_is_the_clis(planned, run_cli, tmp_path):
    s, p, path = planned
    assert run_cli("check", FIGURE4, path, "-o", tmp_path / "check.json").returncode == 0
    report = stplan.check(s, p)
    assert report == load_json(tmp_path / "check.json")
    assert report.valid is True and report["collision_free"] is True and report.contacts == []
    assert isinstance(report, dict) and report.min_clearance > 0


def test_replay_report_is_the_clis(planned, run_cli, tmp_path):
    s, p, path = planned
    assert run_cli("validate", FIGURE4, path, "--dt", "0.002", "-o", tmp_path / "replay.json").returncode == 0
    report = stplan.replay(s, p, dt=0.002)
    assert report == load_json(tmp_path / "replay.json")
    assert report.valid and report["method"] == "box2d"
    with pytest.raises(AttributeError):
        report.no_such_field


def straight_through(s: stplan.Scenario) -> stplan.Plan:
    """The straight line from start to goal at full speed: through obstacle A."""
    d = s.to_dict()["robot"]
    t = max(abs(a - b) for a, b in zip(d["start"], d["goal"])) / d["vmax"]
    text = json.dumps({"format": "stplan-plan/1", "scenario": s.name, "status": "solved",
                       "trajectory": [[0.0, *d["start"]], [t, *d["goal"]]]})
    return stplan.Plan.from_json(text, s)


def test_a_colliding_plan_is_reported():
    s = stplan.Scenario.load(FIGURE4)
    p = straight_through(s)
    exact, box2d = stplan.check(s, p), stplan.replay(s, p)
    assert not exact.valid and not exact.collision_free and exact.contacts
    assert not box2d.valid and box2d.contacts
    assert exact.contacts[0]["obstacle"] == box2d.contacts[0]["obstacle"] == "B"


def test_bad_input():
    s = stplan.Scenario.load(FIGURE4)
    none = stplan.plan(stplan.Scenario.load(scenario_file("infeasible")))
    with pytest.raises(stplan.InputError, match="nothing to check") as e:
        stplan.check(s, none)
    assert e.value.path == "plan"
    with pytest.raises(stplan.InputError) as e:
        stplan.replay(s, stplan.plan(s), dt=0)
    assert e.value.path == "dt"
    s3 = stplan.Scenario.load(scenario_file("space3d"))
    with pytest.raises(stplan.InputError) as e:
        stplan.replay(s3, stplan.plan(s3))
    assert e.value.path == "workspace.min"
    with pytest.raises(stplan.InputError) as e:
        stplan.check(s3, stplan.plan(s))
    assert e.value.path == "plan"
    with pytest.raises(stplan.InputError) as e:
        stplan.Plan.from_json('{"format": "stplan-plan/1", "status": "solved", "trajectory": [[0, 1]]}', s)
    assert e.value.path == "trajectory[0]"
