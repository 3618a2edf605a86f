"""stplan: motion planning among moving convex obstacles (Shih, Lee & Gruver
1990) from Python, on the C++ planner, exact checker, Box2D replay, OSMesa
renderer and stress runner. Units: metres, seconds, m/s.

    import stplan
    scenario = stplan.Scenario.load("scenarios/figure4.json")
    plan = stplan.plan(scenario, vmax=1.0)
    report = stplan.check(scenario, plan)
    frame = stplan.render(scenario, plan, t=2.0)   # (800, 800, 3) uint8
"""
from ._errors import InputError
from ._plan import Plan, plan, position_at
from ._render import executable, figure4, render, render_video, scenario_path
from ._report import Report, check, replay
from ._scenario import Box, Obstacle, Piece, Polygon, Polytope, Robot, Scenario, Workspace
from ._stress import generate, stress

__version__ = "0.1.0"

__all__ = [
    "Box", "InputError", "Obstacle", "Piece", "Plan", "Polygon", "Polytope", "Report", "Robot", "Scenario",
    "Workspace", "check", "executable", "figure4", "generate", "plan", "position_at", "render",
    "render_video", "replay", "scenario_path", "stress",
]
