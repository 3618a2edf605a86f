"""What planning through Python costs over the C++ call: plans SCENARIO
(default scenarios/figure4.json) with stplan.plan() and with planner::plan
in the C++ program plan_overhead, in alternating rounds, and prints the
medians and the overhead. Not a test (timings depend on the machine).

On a busy machine the wall-clock medians of the two sides drift with the
load; the paired figure divides each call's wall time by the planner's own
plan_seconds of the same call, which the load affects alike, so it is the
steadier estimate of the overhead.

    PYTHONPATH=build/python /usr/bin/python3 python/bench/plan_overhead.py \\
        build/python/plan_overhead [--rounds 20 --runs 10 SCENARIO]"""
import argparse
import pathlib
import statistics
import subprocess
import time

import stplan

ROOT = pathlib.Path(__file__).resolve().parents[2]

parser = argparse.ArgumentParser()
parser.add_argument("program", help="the plan_overhead C++ program")
parser.add_argument("scenario", nargs="?", default=str(ROOT / "scenarios" / "figure4.json"))
parser.add_argument("--rounds", type=int, default=20)
parser.add_argument("--runs", type=int, default=10, help="plans per round and side")
args = parser.parse_args()

scenario = stplan.Scenario.load(args.scenario)
stplan.plan(scenario)  # warm up (first-touch allocations, imports)
py, cpp = [], []  # (wall ms, the planner's plan_seconds in ms) per call
for _ in range(args.rounds):
    out = subprocess.run([args.program, args.scenario, str(args.runs)], check=True, capture_output=True, text=True)
    cpp += [tuple(map(float, line.split())) for line in out.stdout.splitlines()]
    for _ in range(args.runs):
        t0 = time.perf_counter()
        plan = stplan.plan(scenario)
        wall = (time.perf_counter() - t0) * 1e3
        assert plan.solved
        py.append((wall, plan.stats["plan_seconds"] * 1e3))


def median_wall(calls):
    return statistics.median(w for w, _ in calls)


def median_ratio(calls):
    return statistics.median(w / p for w, p in calls)


print(f"{pathlib.Path(args.scenario).name}: {len(py)} plans each side, {args.rounds} alternating rounds")
print(f"C++ planner::plan   median {median_wall(cpp):.3f} ms   (wall / plan_seconds: {median_ratio(cpp):.4f})")
print(f"Python stplan.plan  median {median_wall(py):.3f} ms   (wall / plan_seconds: {median_ratio(py):.4f})")
print(f"overhead            {100 * (median_wall(py) / median_wall(cpp) - 1):+.1f} % (medians), "
      f"{100 * (median_ratio(py) / median_ratio(cpp) - 1):+.1f} % (paired)")
