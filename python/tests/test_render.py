"""render() and render_video(): the pixels of `stplan render`."""
import numpy as np
import pytest
from PIL import Image

import stplan
from conftest import scenario_file

FIGURE4 = scenario_file("figure4")


def png_pixels(path) -> np.ndarray:
    return np.asarray(Image.open(path).convert("RGB"))


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    folder = tmp_path_factory.mktemp("scene")
    s = stplan.Scenario.load(FIGURE4)
    for v in (1.5, 0.5):
        stplan.plan(s, vmax=v).save(folder / f"v{v}.json")
    return s, [folder / "v1.5.json", folder / "v0.5.json"]


@pytest.mark.parametrize("t, size, n_plans", [(1.5, 200, 2), (0.0, 120, 0), (3.25, 96, 1)])
def test_frame_is_the_clis_png(scene, run_cli, tmp_path, t, size, n_plans):
    s, files = scene
    run_cli("render", FIGURE4, *files[:n_plans], "--times", t, "--size", size, "-o", tmp_path)
    expected = png_pixels(next(tmp_path.glob("t_*.png")))
    frame = stplan.render(s, [stplan.Plan.load(f, s) for f in files[:n_plans]], t=t, size=size)
    assert frame.dtype == np.uint8 and frame.shape == (size, size, 3)
    np.testing.assert_array_equal(frame, expected)


def test_labels_and_time_change_the_frame(scene):
    s, files = scene
    p = stplan.Plan.load(files[0], s)
    base = stplan.render(s, p, t=1.0, size=160)
    assert not np.array_equal(base, stplan.render(s, p, t=2.0, size=160))
    assert not np.array_equal(base, stplan.render(s, p, t=1.0, size=160, labels=["another name"]))


def test_video_frames_are_the_clis(scene, run_cli, tmp_path):
    s, files = scene
    run_cli("render", FIGURE4, files[0], "--frames", tmp_path / "cli", "--fps", 4, "--size", 64)
    n = stplan.render_video(s, stplan.Plan.load(files[0], s), frames_dir=tmp_path / "py", fps=4, size=64)
    cli = sorted((tmp_path / "cli").glob("frame_*.png"))
    assert n == len(cli) == len(list((tmp_path / "py").glob("frame_*.png"))) > 1
    for f in (cli[0], cli[-1]):
        assert (tmp_path / "py" / f.name).read_bytes() == f.read_bytes()


def test_video_file(scene, tmp_path):
    s, files = scene
    n = stplan.render_video(s, stplan.Plan.load(files[0], s), tmp_path / "motion.mp4", fps=5, size=64)
    data = (tmp_path / "motion.mp4").read_bytes()
    assert n > 1 and data[4:8] == b"ftyp"


@pytest.mark.parametrize("kwargs, path", [({"size": 8}, "size"), ({"t": -1.0}, "t")])
def test_bad_render_options(kwargs, path):
    with pytest.raises(stplan.InputError) as e:
        stplan.render(stplan.Scenario.load(FIGURE4), **kwargs)
    assert e.value.path == path


def test_bad_video_options(tmp_path):
    s = stplan.Scenario.load(FIGURE4)
    with pytest.raises(stplan.InputError) as e:
        stplan.render_video(s, path=tmp_path / "v.mp4", size=65)
    assert e.value.path == "size"
    with pytest.raises(stplan.InputError) as e:
        stplan.render_video(s)
    assert e.value.path == "path"


def test_figure4(tmp_path):
    result = stplan.figure4(tmp_path / "fig", frames=True, fps=2)
    assert result["status"] == "valid", result["table"]
    figure = png_pixels(result["figure"])
    assert figure.ndim == 3 and figure.shape[0] > 500
    for name in ("plan_v1.5.json", "check_v1.0.json", "replay_v0.5.json", "panel_h.png", "frames/frame_00000.png"):
        assert (tmp_path / "fig" / name).is_file(), name
    plan = stplan.Plan.load(tmp_path / "fig" / "plan_v1.5.json", 2)
    assert plan.solved and plan.arrival_time == pytest.approx(4.0, abs=0.05)
