// Big inputs through the executable: a city block map of 20,000 boxes (a
// 2 MB file, twice the old obstacle limit) loads, plans and checks in
// bounded memory.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <string>

#include "test_util.h"

namespace stplan {
namespace {

/// 200 x 100 blocks of 6 m, 4 m streets; the trip crosses a few blocks, and
/// the horizon matches it, so only the blocks within reach matter.
std::string cityMap() {
  std::string obstacles;
  obstacles.reserve(20000 * 90);
  for (int i = 0; i < 200; ++i) {
    for (int j = 0; j < 100; ++j) {
      obstacles += (obstacles.empty() ? "" : ",\n") + std::string(R"({"id": "b)") + std::to_string(i * 100 + j) +
                   R"(", "shape": {"type": "box", "center": [)" + std::to_string(5 + 10 * i) + ", " +
                   std::to_string(5 + 10 * j) + R"(], "half_extents": [3, 3]}})";
    }
  }
  return R"({"format": "stplan-scenario/1", "name": "city", "horizon": 20,
    "workspace": {"min": [0, 0], "max": [2000, 1000]},
    "robot": {"start": [0, 0], "goal": [60, 40], "vmax": 10, "safety_margin": 0.02},
    "obstacles": [)" + obstacles + "]}";
}

TEST(LimitsCli, TwentyThousandBoxesPlanInBoundedMemory) {
  const auto dir = test::tempDir("limits_city");
  const std::string map = (dir / "city.json").string(), plan = (dir / "city.plan.json").string();
  test::writeText(map, cityMap());
  const test::RunResult planned = test::runStplan("plan " + map + " -o " + plan);
  ASSERT_EQ(planned.status, 0) << planned.output;
  const test::RunResult checked = test::runStplan("check " + map + " " + plan);
  EXPECT_EQ(checked.status, 0) << checked.output;
  // Every stplan run above was a child of this test process (gtest runs
  // each test in its own process): the largest took less than 1 GiB.
  rusage usage{};
  ASSERT_EQ(::getrusage(RUSAGE_CHILDREN, &usage), 0);
  EXPECT_LT(usage.ru_maxrss, 1L << 20) << "kB";
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace stplan
