// The plan and replay output of two seeded fields, pinned by a hash: the
// promise of the same bytes on every machine and with every compiler (no
// fused multiply-adds: -ffp-contract=off; no std distributions; the node
// limit, not the clock, bounds the search). A change of the planner or the
// replay that moves any number changes the hash: then check that the change
// is meant, and pin the new value printed below.
#include <gtest/gtest.h>

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "stplan/fields/generator.h"
#include "stplan/io/io.h"
#include "stplan/planner/planner.h"
#include "stplan/sim/replay.h"
#include "stplan/sim/report_json.h"

namespace stplan::test {
namespace {

// Drops every value under a key ending in "_seconds" (wall-clock figures).
void dropSeconds(nlohmann::json& j) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end();) {
      const std::string& k = it.key();
      if (k.size() >= 8 && k.compare(k.size() - 8, 8, "_seconds") == 0) {
        it = j.erase(it);
      } else {
        dropSeconds(*it);
        ++it;
      }
    }
  } else if (j.is_array()) {
    for (auto& v : j) dropSeconds(v);
  }
}

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string outputOf(std::uint64_t seed, int obstacles, bool polygons) {
  fields::FieldOptions f;
  f.seed = seed;
  f.obstacles = obstacles;
  f.polygons = polygons;
  f.speed_ratio = 2.0;
  f.max_pieces = 3;
  f.safety_margin = 0.02;
  const planner::Scenario sc = fields::generateField(f);
  planner::PlannerOptions o;
  o.time_limit_s = 1e6;  // the node limit decides, on every machine
  o.node_limit = 20000;
  const planner::Plan p = planner::plan(sc, o);
  EXPECT_EQ(p.status, planner::PlanStatus::kSolved) << p.reason;
  nlohmann::json plan = nlohmann::json::parse(io::planToJson(p));
  nlohmann::json replay = nlohmann::json::parse(sim::replayReportToJson(sc, sim::replayTrajectory(sc, p.trajectory)));
  dropSeconds(plan);
  dropSeconds(replay);
  return plan.dump() + "\n" + replay.dump();
}

TEST(PinnedOutput, TwoSeededFieldsPlanAndReplayToTheSameBytes) {
  const std::uint64_t boxes = fnv1a(outputOf(4242, 12, false));
  const std::uint64_t polygons = fnv1a(outputOf(4343, 16, true));
  EXPECT_EQ(boxes, 0xabce7f6ed00a9ef3ull) << std::hex << "boxes: 0x" << boxes;
  EXPECT_EQ(polygons, 0xc7cfd7cbab31d0a7ull) << std::hex << "polygons: 0x" << polygons;
}

}  // namespace
}  // namespace stplan::test
