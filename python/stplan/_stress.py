"""Random fields: generate() is `stplan generate`, stress() is `stplan stress`
(plan, exact check and Box2D replay of many seeded fields on every core)."""
from __future__ import annotations

import json
import os
import tempfile
from typing import Sequence

from . import _core
from ._errors import fail
from ._scenario import Scenario


def _field(base: _core.FieldOptions, *, seed: int, obstacles: int | None, pieces: int | None,
           shapes: str | Sequence[str] | None, speed_ratio: float | None, size: tuple[float, float] | None,
           workspace: float | None, vmax: float | None, radius: float | None,
           safety_margin: float | None) -> _core.FieldOptions:
    """`base` with the given options replaced (None: keep base's)."""
    f = base
    f.seed = int(seed)
    if obstacles is not None:
        f.obstacles = int(obstacles)
    if pieces is not None:
        f.max_pieces = int(pieces)
    if shapes is not None:
        names = shapes.split(",") if isinstance(shapes, str) else list(shapes)
        if not names or not set(names) <= {"box", "polygon"}:
            raise fail("shapes", f"expected box, polygon or box,polygon (got {shapes!r})")
        f.boxes, f.polygons = "box" in names, "polygon" in names
    if size is not None:
        f.min_size, f.max_size = (float(s) for s in size)
    for name, value in (("speed_ratio", speed_ratio), ("workspace", workspace), ("vmax", vmax),
                        ("radius", radius), ("safety_margin", safety_margin)):
        if value is not None:
            setattr(f, name, float(value))
    return f


def generate(seed: int = 1, obstacles: int = 10, *, pieces: int | None = None,
             shapes: str | Sequence[str] | None = None, speed_ratio: float | None = None,
             size: tuple[float, float] | None = None, workspace: float | None = None,
             vmax: float | None = None, radius: float | None = None,
             safety_margin: float | None = None, output: str | os.PathLike | None = None) -> Scenario:
    """A seeded random 2D field, the scenario of `stplan generate` with the same
    options: 1..pieces motion pieces per obstacle (2), shapes "box" and/or
    "polygon" ("box"), obstacle speed up to speed_ratio times the robot's (1),
    obstacle diameters size = (min, max) m ((0.4, 1.6)), a workspace x workspace
    m square (10), robot vmax m/s (1), radius m (0) and safety_margin m (0.02:
    above Box2D's 0.01 m skin, as in stress runs). Written to `output` when given."""
    field = _field(_core.default_stress_field(), seed=seed, obstacles=obstacles, pieces=pieces, shapes=shapes,
                   speed_ratio=speed_ratio, size=size, workspace=workspace, vmax=vmax, radius=radius,
                   safety_margin=safety_margin)
    scenario = Scenario._wrap(_core.generate(field))
    if output is not None:
        scenario.save(output)
    return scenario


def stress(count: int = 100, obstacles: int | str | Sequence[int] = 20, *, seed: int = 1, jobs: int = 0,
           shard: str = "0/1", pieces: int | None = None, shapes: str | Sequence[str] | None = None,
           speed_ratio: float | None = None, size: tuple[float, float] | None = None,
           workspace: float | None = None, vmax: float | None = None, radius: float | None = None,
           safety_margin: float | None = None, time_limit: float = 10.0, node_limit: int = 200000,
           dt: float = 0.001, out_dir: str | os.PathLike | None = None, png: bool = True) -> dict:
    """`stplan stress`: `count` random fields (scenario k: seed + k, obstacle
    count obstacles[k % len]; obstacles may be 20, [5, 10, 20] or "3..20"),
    each planned (time_limit s, node_limit), checked exactly and replayed in
    Box2D (dt s) on `jobs` threads (0: every core). Returns summary.json as a
    dict. With `out_dir`, writes results.jsonl, summary.json, summary.png (png),
    report.html and failures/ there, as the CLI does. The generator options are
    generate()'s with the stress run's defaults (safety_margin 0.02 m). Ctrl-C
    stops the run (the finished part is written) and raises KeyboardInterrupt."""
    if int(jobs) < 0:
        raise fail("jobs", "must be >= 0 (0: every core)")
    if not isinstance(obstacles, str):
        obstacles = ",".join(str(int(n)) for n in ([obstacles] if isinstance(obstacles, int) else obstacles))
    field = _field(_core.default_stress_field(), seed=seed, obstacles=None, pieces=pieces, shapes=shapes,
                   speed_ratio=speed_ratio, size=size, workspace=workspace, vmax=vmax, radius=radius,
                   safety_margin=safety_margin)
    def run(folder: str, render_png: bool) -> dict:
        return json.loads(_core.stress(field, int(count), int(seed), obstacles, shard, float(time_limit),
                                       int(node_limit), float(dt), int(jobs), folder, render_png))
    if out_dir is not None:
        return run(os.fspath(out_dir), png)
    with tempfile.TemporaryDirectory(prefix="stplan-stress-") as folder:
        return run(folder, False)
