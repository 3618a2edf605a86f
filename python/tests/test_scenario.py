"""Scenario: files, dicts and code all go through the C++ reader, and come
back as its view; bad input raises InputError with the JSON path."""
import json
import math

import numpy as np
import pytest

import stplan
from conftest import SCENARIOS, assert_close, load_json


def subset(original, view, where="") -> None:
    """Every value of the file is in the reader's view (which adds defaults)."""
    if isinstance(original, dict):
        for k, v in original.items():
            assert k in view, f"{where}.{k} missing"
            subset(v, view[k], f"{where}.{k}")
    elif isinstance(original, list):
        assert len(original) == len(view), where
        for i, (a, b) in enumerate(zip(original, view)):
            subset(a, b, f"{where}[{i}]")
    elif isinstance(original, (int, float)) and not isinstance(original, bool):
        assert math.isclose(original, view, rel_tol=0, abs_tol=1e-12), where
    else:
        assert original == view, where


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_file_dict_file_round_trip(path, tmp_path):
    loaded = stplan.Scenario.load(path)
    from_dict = stplan.Scenario.from_dict(load_json(path))
    assert loaded.to_dict() == from_dict.to_dict()
    assert loaded == from_dict
    if '"vertices"' not in path.read_text():  # a polygon's or polytope's view lists its hull's vertices
        subset(load_json(path), loaded.to_dict())
    loaded.save(tmp_path / "again.json")
    assert (tmp_path / "again.json").read_text() == loaded.to_json()
    again = stplan.Scenario.load(tmp_path / "again.json")
    assert_close(again.to_dict(), loaded.to_dict())
    assert_close(stplan.Scenario.from_dict(again.to_dict()).to_dict(), again.to_dict())
    assert loaded.dim == len(load_json(path)["workspace"]["min"])


def test_view_is_the_cli_writers(run_cli, tmp_path):
    # `stplan generate` prints the C++ writer's text of its scenario: the same bytes.
    text = run_cli("generate", "--seed", 7, "--obstacles", 12, "--shapes", "box,polygon",
                   "--safety-margin", 0.02).stdout
    assert stplan.generate(7, 12, shapes="box,polygon").to_json() == text  # 0.02 m: the default
    s = stplan.generate(7, 12, shapes=["polygon", "box"], safety_margin=0.02, output=tmp_path / "g.json")
    assert (tmp_path / "g.json").read_text() == text
    # Read back, the reader's view is the written one (to rounding of the polygons' hulls).
    assert_close(stplan.Scenario.from_json(text).to_dict(), s.to_dict())
    assert_close(stplan.Scenario.load(tmp_path / "g.json").to_dict(), json.loads(text))


def build_2d(**robot) -> stplan.Scenario:
    return stplan.Scenario(
        stplan.Workspace([0, 0], [10, 10]),
        stplan.Robot([1, 1], [9, 9], vmax=2.0, **robot),
        [
            stplan.Obstacle("box", stplan.Box([5, 5], [1, 0.5]), [stplan.Piece([0.5, 0], 2.0), stplan.Piece([0, -0.5])]),
            stplan.Obstacle("tri", stplan.Polygon(np.array([[2, 6], [4, 6], [3, 8]]))),
        ],
        name="built", horizon=30.0)


def test_build_in_code():
    s = build_2d(radius=0.1)
    d = s.to_dict()
    assert (s.name, s.dim) == ("built", 2)
    assert d["robot"] == {"start": [1, 1], "goal": [9, 9], "vmax": 2.0, "speed_norm": "inf", "radius": 0.1,
                          "safety_margin": 0.0, "start_time": 0.0}
    assert d["obstacles"][0] == {"id": "box", "shape": {"type": "box", "center": [5, 5], "half_extents": [1, 0.5]},
                                 "motion": [{"velocity": [0.5, 0], "duration": 2.0}, {"velocity": [0, -0.5]}]}
    assert d["obstacles"][1]["shape"]["type"] == "polygon"
    assert sorted(map(tuple, d["obstacles"][1]["shape"]["vertices"])) == [(2, 6), (3, 8), (4, 6)]
    assert "motion" not in d["obstacles"][1]
    assert d["horizon"] == 30.0 and d["objective"] == {"type": "min_time"}
    assert stplan.plan(s).solved


def test_build_3d_polytope():
    cube = [[x, y, z] for x in (4, 6) for y in (4, 6) for z in (4, 6)]
    s = stplan.Scenario(stplan.Workspace([0, 0, 0], [10, 10, 10]), stplan.Robot([1, 1, 1], [9, 9, 9]),
                        [stplan.Obstacle("cube", stplan.Polytope(cube), [stplan.Piece([0, 0, 0.1])])],
                        objective="fixed_time", final_time=20.0)
    d = s.to_dict()
    assert s.dim == 3 and d["obstacles"][0]["shape"]["type"] == "polytope"
    assert sorted(map(tuple, d["obstacles"][0]["shape"]["vertices"])) == sorted(map(tuple, cube))
    assert d["objective"] == {"type": "fixed_time", "final_time": 20.0}


def bad_scenario() -> dict:
    d = load_json(SCENARIOS[0])
    d["obstacles"][0].setdefault("motion", [{"velocity": [0, 0]}])
    d["obstacles"][0]["motion"].insert(0, {"velocity": [0, 0], "duration": -1})
    return d


def test_error_carries_json_path_and_cli_message(run_cli, tmp_path):
    with pytest.raises(stplan.InputError) as e:
        stplan.Scenario.from_dict(bad_scenario())
    assert isinstance(e.value, ValueError)
    assert e.value.path == "obstacles[0].motion[0].duration"
    assert e.value.problem.startswith("must be")
    # The file's error is the CLI's message, file name first.
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(bad_scenario()))
    with pytest.raises(stplan.InputError) as f:
        stplan.Scenario.load(path)
    assert f.value.file == str(path) and f.value.path == "obstacles[0].motion[0].duration"
    cli = run_cli("plan", path, check=False)
    assert cli.returncode == 1 and cli.stderr.strip() == f"stplan: error: {f.value}"


@pytest.mark.parametrize("change, path", [
    (lambda d: d["robot"].update(vmax=0), "robot.vmax"),
    (lambda d: d["workspace"].update(max=[1]), "workspace.max"),
    (lambda d: d["obstacles"][0]["shape"].update(type="sphere"), "obstacles[0].shape.type"),
    (lambda d: d.pop("robot"), "robot"),
    (lambda d: d.update(unknown=1), "unknown"),
])
def test_errors_name_the_field(change, path):
    d = load_json(SCENARIOS[0])
    change(d)
    with pytest.raises(stplan.InputError) as e:
        stplan.Scenario.from_dict(d)
    assert e.value.path == path, str(e.value)


def test_built_scenario_is_validated():
    with pytest.raises(stplan.InputError, match=r"^obstacles\[0\]\.motion\[0\]\.duration: ") as e:
        stplan.Scenario(stplan.Workspace([0, 0], [5, 5]), stplan.Robot([1, 1], [4, 4]),
                        [stplan.Obstacle("a", stplan.Box([2, 2], [1, 1]), [stplan.Piece([1, 0], 0.0)])])
    assert e.value.path == "obstacles[0].motion[0].duration"


def test_missing_file():
    with pytest.raises(stplan.InputError) as e:
        stplan.Scenario.load("/nonexistent/x.json")
    assert e.value.file == "/nonexistent/x.json" and "cannot open" in str(e.value)
