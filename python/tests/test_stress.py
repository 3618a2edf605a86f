"""generate() and stress(): the CLI's scenarios and summaries."""
import json

import pytest

import stplan
from conftest import load_json


def test_generate_options_are_the_clis(run_cli):
    args = ["--seed", 11, "--obstacles", 6, "--pieces", 3, "--shapes", "polygon", "--speed-ratio", 0.5,
            "--size", 0.5, 1.0, "--workspace", 8, "--vmax", 2, "--radius", 0.1, "--safety-margin", 0.05]
    text = run_cli("generate", *args).stdout
    s = stplan.generate(11, 6, pieces=3, shapes="polygon", speed_ratio=0.5, size=(0.5, 1.0), workspace=8,
                        vmax=2, radius=0.1, safety_margin=0.05)
    assert s.to_json() == text
    assert stplan.generate(12, 6).to_json() != stplan.generate(11, 6).to_json()


@pytest.mark.parametrize("kwargs, path", [
    ({"pieces": 0}, "--pieces"), ({"shapes": "circle"}, "shapes"), ({"vmax": -1}, "--vmax"),
    ({"size": (2, 1)}, "--size"), ({"obstacles": 20000}, "--obstacles"),
])
def test_generate_bad_options(kwargs, path):
    args = {"seed": 1, "obstacles": 5, **kwargs}
    with pytest.raises(stplan.InputError) as e:
        stplan.generate(**args)
    assert e.value.path == path


def without_seconds(value):
    """The summary without its wall-clock "*_seconds" figures."""
    if isinstance(value, dict):
        return {k: without_seconds(v) for k, v in value.items() if not k.endswith("_seconds")}
    if isinstance(value, list):
        return [without_seconds(v) for v in value]
    return value


def comparable(summary: dict) -> str:
    return json.dumps(without_seconds(summary), sort_keys=True)


def test_stress_summary_is_the_clis(run_cli, tmp_path):
    run_cli("stress", "--count", 6, "--obstacles", "3,8", "--seed", 5, "--jobs", 2, "--no-png",
            "-o", tmp_path / "cli")
    summary = stplan.stress(6, [3, 8], seed=5, jobs=2, out_dir=tmp_path / "py", png=False)
    expected = load_json(tmp_path / "cli" / "summary.json")
    assert summary["done"] == 6 and summary["passed"] is True
    assert comparable(summary) == comparable(expected)
    assert comparable(load_json(tmp_path / "py" / "summary.json")) == comparable(expected)
    for name in ("results.jsonl", "report.html"):
        assert (tmp_path / "py" / name).is_file()
    # Without a folder: the same summary, nothing left behind.
    assert comparable(stplan.stress(6, "3,8", seed=5, jobs=1)) == comparable(expected)


def test_stress_png_and_bad_options(tmp_path):
    stplan.stress(2, 3, jobs=1, out_dir=tmp_path)
    assert (tmp_path / "summary.png").read_bytes()[:4] == b"\x89PNG"
    with pytest.raises(stplan.InputError) as e:
        stplan.stress(2, "3..x")
    assert e.value.path == "obstacles"
    with pytest.raises(stplan.InputError) as e:
        stplan.stress(2, 3, shard="2/2")
    assert e.value.path == "shard"
    with pytest.raises(stplan.InputError) as e:
        stplan.stress(0, 3)
    assert e.value.path == "--count"
