"""Pictures: render() draws one frame (OSMesa, headless) exactly as
`stplan render --times` does, render_video() the motion, figure4() the
paper's Figure 4 through the stplan program's figure4 command."""
from __future__ import annotations

import os
import pathlib
import shutil
import subprocess
from typing import Sequence

import numpy as np

from . import _core
from ._plan import Plan
from ._scenario import Scenario

_PACKAGE = pathlib.Path(__file__).resolve().parent


def _plans(plans: Plan | Sequence[Plan], labels: Sequence[str] | None) -> tuple[list, list[str]]:
    plans = [plans] if isinstance(plans, Plan) else list(plans)
    labels = [p.label for p in plans] if labels is None else [str(s) for s in labels]
    return [p._native for p in plans], labels


def render(scenario: Scenario, plans: Plan | Sequence[Plan] = (), t: float = 0.0, size: int = 800, *,
           labels: Sequence[str] | None = None) -> np.ndarray:
    """The scenario at time `t` (s) with the plans' robots, a `size` x `size` px
    frame as a uint8 array of shape (size, size, 3), RGB, top row first: the
    pixels of `stplan render SCENARIO PLAN... --times t --size size`. The
    legend names each robot by `labels` (default: each plan's label, a loaded
    plan's file name)."""
    natives, labels = _plans(plans, labels)
    return _core.render(scenario._native, natives, labels, float(t), int(size))


def render_video(scenario: Scenario, plans: Plan | Sequence[Plan] = (), path: str | os.PathLike | None = None, *,
                 frames_dir: str | os.PathLike | None = None, fps: int = 30, end: float | None = None,
                 size: int = 800, labels: Sequence[str] | None = None) -> int:
    """The motion from 0 to `end` s (default: the latest arrival) as an H.264
    .mp4 at `path` (needs ffmpeg) and/or PNG frames frame_00000.png, ... in
    `frames_dir`, as `stplan render --video/--frames`. Returns the number of
    frames. Ctrl-C raises KeyboardInterrupt (no video is left behind)."""
    natives, labels = _plans(plans, labels)
    return _core.render_video(scenario._native, natives, labels, os.fspath(path) if path else "",
                              os.fspath(frames_dir) if frames_dir else "", int(fps), end, int(size))


def executable() -> str:
    """The stplan program: $STPLAN_EXECUTABLE, the one inside the package, or on PATH."""
    for candidate in (os.environ.get("STPLAN_EXECUTABLE"), _PACKAGE / "bin" / "stplan", shutil.which("stplan")):
        if candidate and os.access(candidate, os.X_OK):
            return os.fspath(candidate)
    raise FileNotFoundError("the stplan program is not installed (set STPLAN_EXECUTABLE)")


def scenario_path(name: str) -> pathlib.Path:
    """A scenario shipped with the package, e.g. scenario_path("figure4")."""
    path = _PACKAGE / "scenarios" / f"{name}.json"
    if not path.is_file():
        shipped = sorted(p.stem for p in (_PACKAGE / "scenarios").glob("*.json"))
        raise FileNotFoundError(f"no shipped scenario {name!r} (there are: {', '.join(shipped)})")
    return path


def figure4(out_dir: str | os.PathLike = "out/figure4", *, scenario: str | os.PathLike | None = None,
            frames: bool = False, fps: int = 25) -> dict:
    """Reproduces Figure 4 of Shih, Lee & Gruver (1990) into `out_dir` with
    `stplan figure4`: plans for 1.5, 1.0 and 0.5 m/s, checks and replays each,
    writes figure4.png, panel_*.png, plan_*.json, check_*.json, replay_*.json
    and the motion (figure4.mp4, or PNG frames). Returns {"status": "valid",
    "no_plan" or "invalid", "figure": path, "table": the printed results}."""
    command = [executable(), "figure4", "-o", os.fspath(out_dir), "--fps", str(int(fps)),
               "--scenario", os.fspath(scenario if scenario is not None else scenario_path("figure4"))]
    if frames:
        command.append("--frames")
    done = subprocess.run(command, capture_output=True, text=True)
    statuses = {0: "valid", 2: "no_plan", 3: "invalid"}
    if done.returncode not in statuses:
        raise RuntimeError(f"stplan figure4 failed (exit {done.returncode}): {done.stderr.strip()}")
    return {"status": statuses[done.returncode], "figure": pathlib.Path(out_dir) / "figure4.png",
            "table": done.stdout}
