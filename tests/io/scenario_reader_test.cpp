// Bad scenario input: one error naming the field, for each kind of mistake.
#include <gtest/gtest.h>

#include "stplan/io/io.h"
#include "test_util.h"

namespace stplan::io {
namespace {

std::string errorOf(const std::string& text) {
  try {
    parseScenario(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

std::string with(const std::string& robot, const std::string& obstacles = "[]",
                 const std::string& extra = "") {
  return R"({"format": "stplan-scenario/1", "workspace": {"min": [0, 0], "max": [5, 5]},
            "robot": )" + robot + R"(, "obstacles": )" + obstacles + extra + "}";
}

const std::string kRobot = R"({"start": [5, 0], "goal": [0, 2], "vmax": 1})";
const std::string kBox = R"({"shape": {"type": "box", "center": [2, 2], "half_extents": [0.5, 0.5]}})";

TEST(ScenarioReader, AcceptsTheFormatsExample) {
  const auto sc = parseScenario(with(R"({"start": [5, 0], "goal": [0, 2], "vmax": 1.5, "speed_norm": "inf",
      "radius": 0.0, "safety_margin": 0.02, "start_time": 0.0})",
      R"([{"id": "A", "shape": {"type": "box", "center": [1.5, 3.5], "half_extents": [0.5, 0.5]},
          "motion": [{"duration": 2.0, "velocity": [1.0, 0.0]}, {"duration": 3.0, "velocity": [0.0, -1.0]},
                     {"velocity": [0.0, 0.0]}]}])",
      R"(, "name": "figure4", "description": "d", "horizon": 40.0, "objective": {"type": "min_time"})"));
  EXPECT_EQ(sc.name, "figure4");
  EXPECT_EQ(sc.dim(), 2);
  ASSERT_EQ(sc.obstacles.size(), 1u);
  EXPECT_EQ(sc.obstacles[0].motion.size(), 3u);
  EXPECT_DOUBLE_EQ(sc.robot.safety_margin, 0.02);
  EXPECT_DOUBLE_EQ(*sc.horizon, 40.0);
}

TEST(ScenarioReader, InvalidJsonHasLineAndColumn) {
  const std::string e = errorOf("{\n  \"format\": \"stplan-scenario/1\",\n  \"workspace\": {,}\n}");
  EXPECT_NE(e.find("invalid JSON at line 3"), std::string::npos) << e;
  EXPECT_NE(e.find("column"), std::string::npos) << e;
}

TEST(ScenarioReader, UnknownKey) {
  EXPECT_EQ(errorOf(with(R"({"start": [5, 0], "goal": [0, 2], "vmax": 1, "colour": "red"})")).substr(0, 12),
            "robot.colour");
}

TEST(ScenarioReader, WrongType) {
  EXPECT_EQ(errorOf(with(R"({"start": [5, 0], "goal": [0, 2], "vmax": "fast"})")),
            "robot.vmax: must be a number, not a string");
}

TEST(ScenarioReader, WrongDimension) {
  EXPECT_EQ(errorOf(with(R"({"start": [5, 0, 1], "goal": [0, 2], "vmax": 1})")),
            "robot.start: must have 2 entries (the workspace dimension), has 3");
  EXPECT_EQ(errorOf(with(kRobot, R"([{"shape": {"type": "polytope", "vertices": [[0,0,0],[1,0,0],[0,1,0],[0,0,1]]}}])")),
            "obstacles[0].shape.type: \"polytope\" needs a 3D workspace, this one is 2D");
}

TEST(ScenarioReader, NonFiniteNumbers) {
  // JSON has no NaN; an overflowing literal is the way infinity arrives.
  const std::string overflow = errorOf(with(R"({"start": [5, 0], "goal": [0, 2], "vmax": 1e999})"));
  EXPECT_NE(overflow.find("1e999"), std::string::npos) << overflow;
  EXPECT_NE(overflow.find("finite"), std::string::npos) << overflow;
  EXPECT_NE(errorOf(with(R"({"start": [5, 0], "goal": [0, 2], "vmax": NaN})")).find("invalid JSON"), std::string::npos);
}

TEST(ScenarioReader, NonConvexAndDegeneratePolygons) {
  EXPECT_EQ(errorOf(with(kRobot, R"([{"shape": {"type": "polygon", "vertices": [[0,0],[2,1],[0,2],[1,1]]}}])")),
            "obstacles[0].shape.vertices: not convex");
  EXPECT_EQ(errorOf(with(kRobot, R"([{"shape": {"type": "polygon", "vertices": [[0,0],[1,1],[2,2]]}}])")),
            "obstacles[0].shape.vertices: zero area (degenerate)");
  EXPECT_EQ(errorOf(with(kRobot, R"([{"shape": {"type": "box", "center": [1,1], "half_extents": [0, 1]}}])")),
            "obstacles[0].shape.half_extents[0]: must be > 0");
}

TEST(ScenarioReader, DuplicateIds) {
  const std::string a = R"({"id": "A", "shape": {"type": "box", "center": [2, 2], "half_extents": [0.5, 0.5]}})";
  EXPECT_EQ(errorOf(with(kRobot, "[" + a + "," + a + "]")), "obstacles[1].id: duplicate id \"A\"");
}

TEST(ScenarioReader, StartOrGoalOutsideTheWorkspace) {
  EXPECT_EQ(errorOf(with(R"({"start": [6, 0], "goal": [0, 2], "vmax": 1})")), "robot.start: outside the workspace");
  EXPECT_EQ(errorOf(with(R"({"start": [5, 0], "goal": [0, -2], "vmax": 1})")), "robot.goal: outside the workspace");
}

TEST(ScenarioReader, SpeedRadiusAndObjective) {
  EXPECT_EQ(errorOf(with(R"({"start": [5, 0], "goal": [0, 2], "vmax": 0})")), "robot.vmax: must be > 0");
  EXPECT_EQ(errorOf(with(R"({"start": [5, 0], "goal": [0, 2], "vmax": -1})")), "robot.vmax: must be > 0");
  EXPECT_EQ(errorOf(with(R"({"start": [5, 0], "goal": [0, 2], "vmax": 1, "radius": -0.1})")),
            "robot.radius: must be >= 0");
  EXPECT_EQ(errorOf(with(kRobot, "[]", R"(, "objective": {"type": "fixed_time"})")),
            "objective.final_time: missing (required by type \"fixed_time\")");
  EXPECT_EQ(errorOf(with(kRobot, "[]", R"(, "objective": {"type": "fastest"})")).substr(0, 15), "objective.type:");
}

TEST(ScenarioReader, MotionPieces) {
  EXPECT_EQ(errorOf(with(kRobot, R"([{"shape": {"type": "box", "center": [2, 2], "half_extents": [0.5, 0.5]},
      "motion": [{"duration": 1, "velocity": [1, 0]}, {"duration": 0, "velocity": [0, 1]}]}])")),
            "obstacles[0].motion[1].duration: must be > 0");
  EXPECT_EQ(errorOf(with(kRobot, R"([{"shape": {"type": "box", "center": [2, 2], "half_extents": [0.5, 0.5]},
      "motion": [{"velocity": [1, 0]}, {"duration": 2, "velocity": [0, 1]}]}])")),
            "obstacles[0].motion[0].duration: missing (only the last piece may last for ever)");
  EXPECT_EQ(errorOf(with(kRobot, R"([{"shape": {"type": "box", "center": [2, 2], "half_extents": [0.5, 0.5]},
      "motion": [{"duration": 1, "velocity": [1]}]}])")),
            "obstacles[0].motion[0].velocity: must have 2 entries (the workspace dimension), has 1");
}

TEST(ScenarioReader, FormatAndMissingFields) {
  EXPECT_EQ(errorOf(R"({"format": "stplan-scenario/2"})"),
            "format: must be \"stplan-scenario/1\", not \"stplan-scenario/2\"");
  EXPECT_EQ(errorOf(R"({"format": "stplan-scenario/1", "workspace": {"min": [0, 0], "max": [5, 5]}})"),
            "robot: missing");
  EXPECT_EQ(errorOf("[1, 2]"), "(document): must be an object, not an array");
}

TEST(ScenarioReader, NestingLimit) {
  std::string deep = std::string(100, '[') + std::string(100, ']');
  EXPECT_NE(errorOf(deep).find("nested deeper"), std::string::npos);
}

TEST(ScenarioReader, DefaultIdsAndRoundTrip) {
  const auto sc = parseScenario(with(kRobot, "[" + kBox + "," + kBox + "]"));
  EXPECT_EQ(sc.obstacles[1].id, "1");
  const auto again = parseScenario(scenarioToJson(sc));
  EXPECT_EQ(again.obstacles.size(), 2u);
  EXPECT_EQ(scenarioToJson(again), scenarioToJson(sc));
}

}  // namespace
}  // namespace stplan::io

namespace stplan::io {
namespace {

// A key named twice in one object is refused with its path; nlohmann::json
// alone would keep the last value silently.
TEST(ScenarioReader, DuplicateKeys) {
  EXPECT_EQ(errorOf(with(R"({"start": [5, 0], "goal": [0, 2], "vmax": 1, "vmax": 2})")),
            "robot.vmax: duplicate key (named twice in one object)");
  EXPECT_EQ(errorOf(with(kRobot, "[" + kBox + R"(, {"shape": {"type": "box", "center": [1, 1], "center": [2, 2],
                                              "half_extents": [0.5, 0.5]}}])")),
            "obstacles[1].shape.center: duplicate key (named twice in one object)");
  EXPECT_EQ(errorOf(with(kRobot, "[]", R"(, "name": "a", "name": "b")")), "name: duplicate key (named twice in one object)");
  // The same key in two objects is no duplicate.
  EXPECT_EQ(errorOf(with(kRobot, "[" + kBox + "," + kBox + "]")), "(accepted)");
}

// Swapped arguments: a plan where the scenario belongs is named as a plan.
TEST(ScenarioReader, APlanIsNamedAsAPlan) {
  EXPECT_EQ(errorOf(R"({"format": "stplan-plan/1", "status": "solved", "trajectory": [[0, 0, 0]]})"),
            "format: this is a plan file (\"stplan-plan/1\"), not a scenario; the scenario comes first, then the "
            "plan (stplan check SCENARIO PLAN)");
}

}  // namespace
}  // namespace stplan::io
