// Plans a scenario file and checks the plan: the README's library example.
#include <cstdio>

#include "stplan/io/io.h"
#include "stplan/planner/checker.h"
#include "stplan/planner/planner.h"

int main(int argc, char** argv) {
  if (argc != 2) return 1;
  const stplan::planner::Scenario sc = stplan::io::readScenarioFile(argv[1]);
  const stplan::planner::Plan plan = stplan::planner::plan(sc);
  if (plan.status != stplan::planner::PlanStatus::kSolved) return 2;
  const auto report = stplan::planner::checkTrajectory(sc, plan.trajectory);
  std::printf("arrival %.6f s, %s\n", plan.arrivalTime(), report.valid ? "valid" : "invalid");
  return report.valid ? 0 : 3;
}
