// The static shortest-path bound against proved --exact K optima (Cbc: in
// test_exact, outside the sanitizer pass).
#include <gtest/gtest.h>

#include <optional>

#include "search/static_bound.h"
#include "planner/static_fields.h"
#include "stplan/planner/planner.h"

namespace stplan::planner {
namespace {

using internal::staticArrivalBound;
using test::staticField;

TEST(StaticBound, NeverAboveTheExactOptimum) {
  int proved = 0;
  for (std::uint64_t seed = 100; seed < 112; ++seed) {
    const double radius = seed % 3 == 0 ? 0.25 : 0.0;
    const Scenario sc = staticField(seed, 6, radius, seed % 2 ? SpeedNorm::kTwo : SpeedNorm::kInf);
    const Plan normal = plan(sc);
    if (normal.status != PlanStatus::kSolved) continue;
    PlannerOptions o;
    o.exact_segments = static_cast<int>(normal.trajectory.size()) - 1 + 2;
    o.time_limit_s = 10.0;
    const Plan best = plan(sc, o);
    if (best.status != PlanStatus::kSolved) continue;
    proved += best.stats.at("exact_proved") == 1.0;
    EXPECT_LE(best.stats.at("lower_bound"), best.arrivalTime() + 1e-9) << sc.name;
    if (const std::optional<double> b = staticArrivalBound(sc)) {
      EXPECT_LE(*b, best.arrivalTime() + 1e-9) << sc.name;
    }
  }
  EXPECT_GE(proved, 6);
}

}  // namespace
}  // namespace stplan::planner
