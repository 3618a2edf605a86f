// The C++ side of bench/plan_overhead.py: plans SCENARIO RUNS times with
// planner::plan, as stplan.plan() does, and prints for each call its
// wall-clock time and the planner's own plan_seconds, in ms, one call a line.
#include <chrono>
#include <cstdlib>
#include <iostream>

#include "stplan/io/io.h"
#include "stplan/planner/planner.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: plan_overhead SCENARIO RUNS\n";
    return 1;
  }
  const stplan::planner::Scenario scenario = stplan::io::readScenarioFile(argv[1]);
  const int runs = std::atoi(argv[2]);
  for (int i = 0; i < runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const stplan::planner::Plan plan = stplan::planner::plan(scenario, {});
    const auto t1 = std::chrono::steady_clock::now();
    if (plan.status != stplan::planner::PlanStatus::kSolved) return 2;
    std::cout << std::chrono::duration<double, std::milli>(t1 - t0).count() << " "
              << plan.stats.at("plan_seconds") * 1e3 << "\n";
  }
  return 0;
}
