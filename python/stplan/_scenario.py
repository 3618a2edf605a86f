"""Scenarios: loaded, built in code or from a dict, always validated by the
C++ stplan-scenario/1 reader (the CLI's), so errors carry the same JSON path.
Units: metres, seconds, m/s."""
from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from typing import Any, Sequence

from . import _core
from ._errors import reading
from ._native import NativeFile

Vector = Sequence[float]


def _plain(value: Any) -> Any:
    """NumPy arrays and scalars as lists and floats (for json.dumps)."""
    if hasattr(value, "tolist"):
        return value.tolist()
    raise TypeError(f"{type(value).__name__} is not a JSON value")


def _vec(v: Vector) -> list[float]:
    return [float(x) for x in v]


@dataclass
class Box:
    """An axis-aligned box: centre and half extents, m (2 or 3 numbers each)."""
    center: Vector
    half_extents: Vector

    def to_dict(self) -> dict:
        return {"type": "box", "center": _vec(self.center), "half_extents": _vec(self.half_extents)}


@dataclass
class Polygon:
    """A convex polygon (2D): its vertices, m, in any order (the hull is taken)."""
    vertices: Sequence[Vector]

    def to_dict(self) -> dict:
        return {"type": "polygon", "vertices": [_vec(v) for v in self.vertices]}


@dataclass
class Polytope:
    """A convex polytope (3D): the hull of its vertices, m."""
    vertices: Sequence[Vector]

    def to_dict(self) -> dict:
        return {"type": "polytope", "vertices": [_vec(v) for v in self.vertices]}


@dataclass
class Piece:
    """One motion piece: constant velocity (m/s) for `duration` s (None: for ever,
    only for the last piece; after a finite last piece the obstacle rests)."""
    velocity: Vector
    duration: float | None = None

    def to_dict(self) -> dict:
        d: dict = {"velocity": _vec(self.velocity)}
        if self.duration is not None:
            d["duration"] = float(self.duration)
        return d


@dataclass
class Obstacle:
    """A convex obstacle at its time-0 position with piecewise-constant velocity."""
    id: str
    shape: Box | Polygon | Polytope
    motion: Sequence[Piece] = ()

    def to_dict(self) -> dict:
        d: dict = {"id": self.id, "shape": self.shape.to_dict()}
        if self.motion:
            d["motion"] = [p.to_dict() for p in self.motion]
        return d


@dataclass
class Robot:
    """The robot: start and goal (m), speed limit vmax (m/s) in the "inf"
    (per axis) or "2" (Euclidean) norm, disc radius and planning clearance (m),
    start time (s)."""
    start: Vector
    goal: Vector
    vmax: float = 1.0
    speed_norm: str = "inf"
    radius: float = 0.0
    safety_margin: float = 0.0
    start_time: float = 0.0

    def to_dict(self) -> dict:
        return {"start": _vec(self.start), "goal": _vec(self.goal), "vmax": self.vmax,
                "speed_norm": self.speed_norm, "radius": self.radius,
                "safety_margin": self.safety_margin, "start_time": self.start_time}


@dataclass
class Workspace:
    """The axis-aligned workspace box, m; its dimension (2 or 3) is the scenario's."""
    min: Vector
    max: Vector

    def to_dict(self) -> dict:
        return {"min": _vec(self.min), "max": _vec(self.max)}


class Scenario(NativeFile):
    """A validated stplan-scenario/1 scenario; to_json() and save() give the C++ writer's text.

    Build one in code::

        Scenario(Workspace([0, 0], [5, 5]), Robot([5, 0], [0, 2], vmax=1.5),
                 [Obstacle("A", Box([1, 1], [0.5, 0.5]), [Piece([0, 0.25], 4.0), Piece([0, 0])])])

    or with :meth:`load`, :meth:`from_dict`, :meth:`from_json`. Bad input
    raises :class:`stplan.InputError` naming the JSON path, e.g.
    ``"obstacles[0].motion[0].duration: must be > 0"``.
    """

    def __init__(self, workspace: Workspace, robot: Robot, obstacles: Sequence[Obstacle] = (), *,
                 objective: str = "min_time", final_time: float | None = None,
                 horizon: float | None = None, name: str = "", description: str = "") -> None:
        d: dict = {"format": "stplan-scenario/1"}
        if name:
            d["name"] = name
        if description:
            d["description"] = description
        d["workspace"] = workspace.to_dict()
        if horizon is not None:
            d["horizon"] = horizon
        d["robot"] = robot.to_dict()
        d["objective"] = {"type": objective}
        if final_time is not None:
            d["objective"]["final_time"] = final_time
        d["obstacles"] = [o.to_dict() for o in obstacles]
        self._native = _core.Scenario.parse(json.dumps(d, default=_plain))

    @classmethod
    def _wrap(cls, native: _core.Scenario) -> "Scenario":
        s = cls.__new__(cls)
        s._native = native
        return s

    @classmethod
    def load(cls, path: str | os.PathLike) -> "Scenario":
        """Reads a stplan-scenario/1 file (InputError: "<file>: <json path>: <problem>")."""
        with reading(path):
            return cls._wrap(_core.Scenario.read(os.fspath(path)))

    @classmethod
    def from_json(cls, text: str) -> "Scenario":
        return cls._wrap(_core.Scenario.parse(text))

    @classmethod
    def from_dict(cls, d: dict) -> "Scenario":
        """From the JSON document as a dict (NumPy arrays allowed for vectors)."""
        return cls.from_json(json.dumps(d, default=_plain))

    def to_dict(self) -> dict:
        """The C++ reader's view of the scenario as a JSON dict (defaults filled in,
        boxes as centre and half extents, polygons by their hull's vertices)."""
        return json.loads(self.to_json())

    @property
    def name(self) -> str:
        return self._native.name

    @property
    def dim(self) -> int:
        """2 or 3."""
        return self._native.dim

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Scenario) and self.to_json() == other.to_json()

    def __repr__(self) -> str:
        d = self.to_dict()
        return f"<stplan.Scenario {self.name or '(unnamed)'!r}: {self.dim}D, {len(d['obstacles'])} obstacles>"
