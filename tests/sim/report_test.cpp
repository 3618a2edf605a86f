// The replay's stplan-validation/1 report and the JUnit XML writer.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "stplan/sim/junit.h"
#include "stplan/sim/replay.h"
#include "stplan/sim/report_json.h"
#include "test_util.h"

namespace stplan::test {
namespace {

TEST(ReplayReportJson, FollowsTheFormat) {
  const planner::Scenario sc = io::parseScenario(scenario2d(
      R"([{"id": "S", "shape": {"type": "box", "center": [5, 0], "half_extents": [1, 1]}}])", R"(, "radius": 0.25)"));
  const sim::ReplayReport r = sim::replayTrajectory(sc, traj({{0, 0, 0}, {10, 10, 0}}));
  const nlohmann::json j = nlohmann::json::parse(sim::replayReportToJson(sc, r));
  EXPECT_EQ(j["format"], "stplan-validation/1");
  EXPECT_EQ(j["scenario"], "t");
  EXPECT_EQ(j["method"], "box2d");
  EXPECT_EQ(j["collision_free"], false);
  ASSERT_EQ(j["contacts"].size(), 1u);
  EXPECT_EQ(j["contacts"][0]["obstacle"], "S");
  EXPECT_EQ(j["contacts"][0]["position"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["contacts"][0]["t"].get<double>(), r.contacts[0].t);
  EXPECT_EQ(j["contact_events"].size(), 2u);
  EXPECT_EQ(j["contact_events"][1]["type"], "end");
  EXPECT_DOUBLE_EQ(j["min_clearance"].get<double>(), r.min_clearance);
  EXPECT_EQ(j["speed_ok"], true);
  EXPECT_EQ(j["reaches_goal"], true);
  EXPECT_DOUBLE_EQ(j["dt"].get<double>(), 1e-3);
  EXPECT_EQ(j["steps"], r.steps);
  EXPECT_DOUBLE_EQ(j["skin"].get<double>(), sim::kPolygonSkin);
  EXPECT_DOUBLE_EQ(j["clearance_band"]["upper"].get<double>(), r.band.upper);

  const planner::Scenario empty = io::parseScenario(scenario2d("[]"));
  const nlohmann::json e =
      nlohmann::json::parse(sim::replayReportToJson(empty, sim::replayTrajectory(empty, traj({{0, 0, 0}, {10, 10, 0}}))));
  EXPECT_TRUE(e["min_clearance"].is_null());  // no obstacle at all
  EXPECT_EQ(e["collision_free"], true);
}

TEST(JUnit, CountsAndEscapes) {
  std::vector<sim::JUnitCase> cases(3);
  cases[0].name = "a";
  cases[1].name = "b<&>\"'";
  cases[1].failed = true;
  cases[1].failure_type = "collision";
  cases[1].failure_message = "contact with \"X\" & <Y>";
  cases[1].details = std::string("line\x01") + "\n";
  cases[2].name = "c";
  cases[2].details = "3D";
  const std::string x = sim::junitXml("suite", cases);
  EXPECT_EQ(x.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n", 0), 0u);
  EXPECT_NE(x.find("tests=\"3\" failures=\"1\" errors=\"0\""), std::string::npos);
  EXPECT_NE(x.find("name=\"b&lt;&amp;&gt;&quot;&apos;\""), std::string::npos);
  EXPECT_NE(x.find("message=\"contact with &quot;X&quot; &amp; &lt;Y&gt;\""), std::string::npos);
  EXPECT_EQ(x.find('\x01'), std::string::npos);
  EXPECT_NE(x.find("<system-out>3D</system-out>"), std::string::npos);
  EXPECT_EQ(sim::xmlEscape("a\tb"), "a\tb");
}

}  // namespace
}  // namespace stplan::test
