"""What planning through Python costs over the C++ call: plans SCENARIO
(default scenarios/figure4.json) with stplan.plan() and with planner::plan
in the C++ program plan_overhead, in alternating rounds, and prints the
medians and the overhead. Not a test (timings depend on the machine).

    PYTHONPATH=build/python /usr/bin/python3 python/bench/plan_overhead.py \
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
py_ms, cpp_ms = [], []
for _ in range(args.rounds):
    out = subprocess.run([args.program, args.scenario, str(args.runs)], check=True, capture_output=True, text=True)
    cpp_ms += [float(line) for line in out.stdout.split()]
    for _ in range(args.runs):
        t0 = time.perf_counter()
        plan = stplan.plan(scenario)
        py_ms.append((time.perf_counter() - t0) * 1e3)
        assert plan.solved
py, cpp = statistics.median(py_ms), statistics.median(cpp_ms)
print(f"{pathlib.Path(args.scenario).name}: {len(py_ms)} plans each side, {args.rounds} alternating rounds")
print(f"C++ planner::plan   median {cpp:.3f} ms")
print(f"Python stplan.plan  median {py:.3f} ms")
print(f"overhead            {100 * (py - cpp) / cpp:+.1f} %")
