// An outer approximation of the positions the robot can reach, on a grid
// stepped in time: a proof of infeasibility when it empties (a robot that
// obstacles crush at the start, which the cell search could only prove by
// exhausting a cell graph of thousands of cells).
#pragma once

#include "search/budget.h"
#include "search/problem.h"

namespace stplan::planner::internal {

struct ReachResult {
  bool empties = false;  ///< no position is reachable from `time` on: no motion exists
  double time = 0.0;     ///< when it empties
};

/// Grid cells of side `spacing` (m) anchored at the start, time steps of
/// spacing / vmax (no axis moves farther in one step, whatever the norm):
/// each step grows the set by one cell per axis and drops the cells that
/// some piece's open interior holds entirely at the new time. Sound: a
/// cell is dropped only when no point of it is free, so the true reachable
/// set stays inside. Gives up (empties = false) after `max_work` cell and
/// piece updates, when the budget's time is up or when it is interrupted
/// (its node limit does not apply).
ReachResult reachableSetEmpties(const Problem& problem, double spacing, double vmax, long max_work,
                                const Budget& budget);

}  // namespace stplan::planner::internal
