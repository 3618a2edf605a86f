"""Validation: check() is the exact continuous-time checker (`stplan check`),
replay() the Box2D replay (`stplan validate`); both return the
stplan-validation/1 report."""
from __future__ import annotations

import json

from . import _core
from ._plan import Plan
from ._scenario import Scenario


class Report(dict):
    """The stplan-validation/1 report: a dict with the JSON's fields (valid,
    collision_free, min_clearance (m), min_clearance_t (s), contacts, problems,
    ...), also readable as attributes (report.valid)."""

    def __getattr__(self, name: str):
        try:
            return self[name]
        except KeyError:
            raise AttributeError(name) from None


def check(scenario: Scenario, plan: Plan) -> Report:
    """Decides exactly whether the solved `plan` is valid for `scenario` (use
    plan.scenario for a plan made with overrides). InputError for an unsolved plan."""
    return Report(json.loads(_core.check(scenario._native, plan._native)))


def replay(scenario: Scenario, plan: Plan, dt: float = 0.001) -> Report:
    """Replays the solved `plan` of a 2D `scenario` in Box2D with steps of at
    most `dt` s and reports every contact. Ctrl-C raises KeyboardInterrupt."""
    return Report(json.loads(_core.replay(scenario._native, plan._native, float(dt))))
