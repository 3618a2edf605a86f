"""Planning: plan() runs the C++ planner (the CLI's `stplan plan`) with the GIL
released, so threads plan in parallel; Ctrl-C raises KeyboardInterrupt."""
from __future__ import annotations

import math
import os
from typing import Any

import numpy as np

from . import _core
from ._errors import fail, reading
from ._native import NativeFile
from ._scenario import Scenario

OBJECTIVES = ("min_time", "fixed_time", "min_distance")


class Plan(NativeFile):
    """A stplan-plan/1 plan; to_json() and save() give the bytes `stplan plan -o` writes.

    ``status`` is "solved", "infeasible" or "failed" (a limit stopped the
    search); ``reason`` says why when not solved. ``trajectory`` holds rows
    t (s), x, y[, z] (m), linear between rows; the robot rests at the last row.
    """

    def __init__(self, native: _core.Plan, label: str = "") -> None:
        self._native = native
        #: The legend text of render() (a loaded plan: its file name without suffix).
        self.label = label

    @classmethod
    def load(cls, path: str | os.PathLike, scenario: Scenario | int) -> "Plan":
        """Reads a plan file of `scenario` (or of that dimension, 2 or 3)."""
        dim = scenario if isinstance(scenario, int) else scenario.dim
        with reading(path):
            return cls(_core.Plan.read(os.fspath(path), dim), os.path.splitext(os.path.basename(path))[0])

    @classmethod
    def from_json(cls, text: str, scenario: Scenario | int) -> "Plan":
        dim = scenario if isinstance(scenario, int) else scenario.dim
        return cls(_core.Plan.parse(text, dim))

    @property
    def status(self) -> str:
        return self._native.status

    @property
    def solved(self) -> bool:
        return self._native.status == "solved"

    @property
    def reason(self) -> str:
        """Why there is no plan ("" when solved)."""
        return self._native.reason

    @property
    def arrival_time(self) -> float:
        """Time of the last row, s (0 without a trajectory)."""
        return self._native.arrival_time

    @property
    def length(self) -> float:
        """Path length in space, m."""
        return self._native.length

    @property
    def trajectory(self) -> np.ndarray:
        """float64 array of shape (rows, 1 + dim): t (s), x, y[, z] (m); (0, 1 + dim) unless solved."""
        a = self._native.trajectory()
        a.flags.writeable = False
        return a

    @property
    def stats(self) -> dict[str, float]:
        """The planner's figures: plan_seconds (wall clock), nodes_expanded, lps_solved,
        cells_in_sequence, horizon (s), lower_bound (s), optimality_gap, ..."""
        return self._native.stats

    @property
    def scenario(self) -> Scenario | None:
        """The scenario this plan was made for, with plan()'s overrides (vmax, ...)
        applied: check and replay against it. None for a loaded plan."""
        s = self._native.effective
        return None if s is None else Scenario._wrap(s)

    @property
    def dim(self) -> int:
        return self._native.dim

    def __repr__(self) -> str:
        if self.solved:
            return (f"<stplan.Plan solved: arrival {self.arrival_time:g} s, length {self.length:g} m, "
                    f"{len(self.trajectory)} waypoints>")
        return f"<stplan.Plan {self.status}: {self.reason}>"


def _positive(name: str, value: float | None) -> None:
    if value is not None and not (math.isfinite(value) and value > 0):
        raise fail(name, f"must be > 0 and finite, not {value}")


def plan(scenario: Scenario, *, vmax: float | None = None, objective: str | None = None,
         final_time: float | None = None, speed_norm: str | int | float | None = None,
         time_limit: float = 10.0, node_limit: int = 200000, exact: int = 0) -> Plan:
    """Plans a collision-free trajectory, as `stplan plan` does.

    vmax (m/s), objective ("min_time", "fixed_time", "min_distance"),
    final_time (s, for fixed_time) and speed_norm ("inf" per axis or "2"
    Euclidean) override the scenario's. time_limit is the wall-clock budget
    (s) and node_limit the cell expansions; either stops the search with
    status "failed". exact=K > 0 finds the optimal K-segment min-time plan
    (MILP). No plan is a status, not an exception; bad options raise
    InputError. The GIL is released while planning; Ctrl-C raises
    KeyboardInterrupt.
    """
    _positive("vmax", vmax)
    _positive("final_time", final_time)
    _positive("time_limit", time_limit)
    if objective is not None and objective not in OBJECTIVES:
        raise fail("objective", f"must be \"min_time\", \"fixed_time\" or \"min_distance\", not {objective!r}")
    norm = None if speed_norm is None else {"inf": "inf", "2": "2", 2: "2", math.inf: "inf"}.get(speed_norm)
    if speed_norm is not None and norm is None:
        raise fail("speed_norm", f"must be \"inf\" or \"2\", not {speed_norm!r}")
    if int(node_limit) < 1:
        raise fail("node_limit", f"must be >= 1, not {node_limit}")
    if int(exact) < 0:
        raise fail("exact", f"must be >= 0 (0: the cell search), not {exact}")
    return Plan(_core.plan(scenario._native, vmax, objective, final_time, norm, float(time_limit),
                           int(node_limit), int(exact)), scenario.name or "plan")


def position_at(plan: Plan, t: Any) -> np.ndarray:
    """Positions (m) at times `t` (s; a number or an array of any shape):
    float64 of shape t.shape + (dim,), clamped to the first and last row."""
    return plan._native.positions_at(np.asarray(t, dtype=np.float64))
