"""Builds a scenario in code, plans it, checks it exactly, replays it in
Box2D and shows it with matplotlib: the rendered frame and the x-t plot.

    /usr/bin/python3 examples/quickstart.py [OUT.png]

Without a display (MPLBACKEND=Agg, as in CI) it only writes OUT.png
(default: out/quickstart.png)."""
import os
import sys

import matplotlib
import matplotlib.pyplot as plt
import numpy as np

import stplan

# A 6 m x 4 m room; a point robot from the left to the right at 1 m/s per
# axis; a box that slides down across its way for 3 s, then rests, and a
# triangle that drifts up for ever.
scenario = stplan.Scenario(
    stplan.Workspace([0, 0], [6, 4]),
    stplan.Robot(start=[0.5, 2], goal=[5.5, 2], vmax=1.0, safety_margin=0.02),
    [
        stplan.Obstacle("door", stplan.Box(center=[3, 3.5], half_extents=[0.3, 0.5]),
                        [stplan.Piece(velocity=[0, -0.5], duration=3.0)]),
        stplan.Obstacle("tri", stplan.Polygon([[1.6, 0.2], [2.4, 0.2], [2.0, 0.9]]),
                        [stplan.Piece(velocity=[0, 0.2])]),
    ],
    name="quickstart")

plan = stplan.plan(scenario, time_limit=5)
print(plan)
if not plan.solved:
    sys.exit(f"no plan: {plan.reason}")
exact = stplan.check(scenario, plan)
box2d = stplan.replay(scenario, plan, dt=0.001)
print(f"exact checker: valid={exact.valid}, min clearance {exact.min_clearance:.3f} m at t = {exact.min_clearance_t:.2f} s")
print(f"Box2D replay:  valid={box2d.valid}, {len(box2d.contacts)} contacts, {box2d.steps} steps")

t_mid = plan.arrival_time / 2
frame = stplan.render(scenario, plan, t=t_mid, size=500)           # (500, 500, 3) uint8
times = np.linspace(0, plan.arrival_time, 200)
xy = stplan.position_at(plan, times)                              # (200, 2) m

fig, (left, right) = plt.subplots(1, 2, figsize=(11, 5))
left.imshow(frame)
left.set_axis_off()
left.set_title(f"t = {t_mid:.2f} s")
right.plot(times, xy[:, 0], label="x (m)")
right.plot(times, xy[:, 1], label="y (m)")
right.plot(plan.trajectory[:, 0], plan.trajectory[:, 1], "k.", label="waypoints (x)")
right.set_xlabel("t (s)")
right.set_title(f"arrival {plan.arrival_time:.2f} s, length {plan.length:.2f} m")
right.legend()
fig.tight_layout()
out = sys.argv[1] if len(sys.argv) > 1 else "out/quickstart.png"
os.makedirs(os.path.dirname(out) or ".", exist_ok=True)
fig.savefig(out, dpi=80)
print(f"wrote {out}")
if matplotlib.get_backend().lower() != "agg":
    plt.show()
if not (exact.valid and box2d.valid):
    sys.exit("the plan failed validation")
