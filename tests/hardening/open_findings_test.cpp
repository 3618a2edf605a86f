// Hardening findings in code owned by others (planner/io). Each test states
// the behaviour the formats and README promise; they are DISABLED_ until the
// owner fixes the bug named in the comment, and then simply enabled.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>

#include "stplan/io/io.h"
#include "stplan/planner/checker.h"
#include "test_util.h"

namespace stplan::io {
namespace {

std::string withRobot(const std::string& robot_extra, const std::string& obstacles = "[]") {
  return test::scenario2d(obstacles, robot_extra);
}

std::string refusal(const std::string& text) {
  try {
    parseScenario(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Fixed bug (scenario_reader.cpp, speed_norm): a numeric speed_norm is read with
// get<int>(), so 2.5 is silently taken as "2" (Euclidean), and 1e300 is a
// float-to-int overflow (undefined behaviour; UBSan aborts in the fuzz
// build: tests/data/crashes/open/fuzz_scenario/speed_norm_1e300.json).
TEST(OpenFindings, NumericSpeedNormMustBeExactly2) {
  EXPECT_NO_THROW(parseScenario(withRobot(R"(, "speed_norm": 2)")));
  for (const char* bad : {"2.5", "1e300", "-1e300", "2.0000001"}) {
    const std::string why = refusal(withRobot(std::string(R"(, "speed_norm": )") + bad));
    EXPECT_NE(why.find("robot.speed_norm"), std::string::npos) << bad << " accepted or refused as: " << why;
  }
}

// Fixed bug (scenario_reader.cpp, readShape): a box whose polygon is degenerate
// after rounding (half extents tiny next to the centre) is refused as
// "obstacles[0].shape.vertices: missing" - a key boxes do not have.
TEST(OpenFindings, DegenerateBoxErrorNamesTheBox) {
  const std::string why = refusal(test::scenario2d(
      R"([{"shape": {"type": "box", "center": [1e20, 0], "half_extents": [1, 1]}}])"));
  EXPECT_NE(why.find("obstacles[0].shape"), std::string::npos) << why;
  EXPECT_EQ(why.find("vertices"), std::string::npos) << why;
}

// Fixed bug (reader/checker): finite velocities and durations whose product
// overflows (1e300 m/s for 1e300 s) are accepted, and the obstacle's offset
// becomes inf/NaN: the checker then reports a collision of depth inf at
// t = 5e248 s for a robot that never comes near it, and the planner calls
// the scenario infeasible. Either the reader refuses such motion (an offset
// that is not finite) or the checker judges it right; it must not lie.
TEST(OpenFindings, OverflowingMotionIsRefusedOrJudgedRight) {
  const std::string text = test::scenario2d(R"([{"shape": {"type": "box", "center": [15, 15], "half_extents": [1, 1]},
      "motion": [{"duration": 1e300, "velocity": [1e300, 1e300]}, {"velocity": [-1e300, 0]}]}])");
  planner::Scenario sc;
  try {
    sc = parseScenario(text);
  } catch (const InputError&) {
    SUCCEED();
    return;
  }
  const planner::CheckReport r = planner::checkTrajectory(sc, test::traj({{0, 0, 0}, {10, 10, 0}}));
  EXPECT_TRUE(r.valid) << (r.problems.empty() ? "" : r.problems[0]);
}

// Fixed bug (json_reader.cpp, parseJson): the element limits are checked after
// the whole document is built, so a file just under the 64 MiB limit made
// of empty rows ("[[],[],...]", 22 million) peaks at about 1.6 GB of memory
// and takes about 100 s before "trajectory: must have at most 1000000
// entries" (measured with `stplan check`). Promised: a clear error, never an
// out-of-memory kill. Here: the refusal must come within 1 GiB of address space.
TEST(OpenFindings, HugeArrayIsRefusedWithinBoundedMemory) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "ASan reserves address space; RLIMIT_AS cannot be used";
#endif
  std::string text = R"({"format": "stplan-plan/1", "status": "solved", "trajectory": [[])";
  text.reserve(Limits::kMaxFileBytes);
  while (text.size() + 8 < Limits::kMaxFileBytes) text += ",[]";
  text += "]}";
  const pid_t child = ::fork();
  if (child == 0) {
    const rlimit limit{1u << 30, 1u << 30};
    ::setrlimit(RLIMIT_AS, &limit);
    try {
      parsePlan(text, 2);
    } catch (const InputError&) {
      ::_exit(0);  // refused, as promised
    } catch (...) {
      ::_exit(2);  // std::bad_alloc: what an OOM kill would be without the limit
    }
    ::_exit(1);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "status " << status;
}

}  // namespace
}  // namespace stplan::io
