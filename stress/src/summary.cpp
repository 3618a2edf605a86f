#include "stplan/stress/summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include <nlohmann/json.hpp>

#include "stplan/io/io.h"

namespace stplan::stress {

namespace {

using json = nlohmann::ordered_json;

double rank(const std::vector<double>& sorted, double q) {
  const std::size_t n = sorted.size();
  const std::size_t r = static_cast<std::size_t>(std::ceil(q * static_cast<double>(n)));
  return sorted[std::clamp<std::size_t>(r, 1, n) - 1];
}

json toJson(const Percentiles& p) {
  return {{"count", p.count}, {"min", p.min}, {"p50", p.p50}, {"p90", p.p90}, {"p95", p.p95},
          {"p99", p.p99},     {"max", p.max}, {"mean", p.mean}};
}

const char* shapesLabel(const fields::FieldOptions& f) {
  if (f.boxes && f.polygons) return "box,polygon";
  return f.polygons ? "polygon" : "box";
}

json optionsToJson(const StressOptions& o) {
  const fields::FieldOptions& f = o.field;
  return {{"seed", o.seed},
          {"count", o.count},
          {"obstacles", o.obstacles},
          {"pieces", f.max_pieces},
          {"shapes", shapesLabel(f)},
          {"speed_ratio", f.speed_ratio},
          {"size", {f.min_size, f.max_size}},
          {"workspace", f.workspace},
          {"vmax", f.vmax},
          {"radius", f.radius},
          {"safety_margin", f.safety_margin},
          {"time_limit_s", o.time_limit_s},
          {"node_limit", o.node_limit},
          {"dt", o.dt}};
}

}  // namespace

Percentiles percentiles(std::vector<double> values) {
  Percentiles p;
  p.count = static_cast<long>(values.size());
  if (values.empty()) return p;
  double sum = 0;
  for (double v : values) sum += v;
  p.mean = sum / static_cast<double>(values.size());
  std::sort(values.begin(), values.end());
  p.min = values.front();
  p.max = values.back();
  p.p50 = rank(values, 0.50);
  p.p90 = rank(values, 0.90);
  p.p95 = rank(values, 0.95);
  p.p99 = rank(values, 0.99);
  return p;
}

Histogram histogram(const std::vector<double>& values, int bins, double cap) {
  Histogram h;
  if (values.empty()) return h;
  const auto [lo_it, hi_it] = std::minmax_element(values.begin(), values.end());
  const double lo = *lo_it, hi = cap > lo ? std::min(*hi_it, cap) : *hi_it;  // a cap below every value: none
  h.lo = lo;
  const int n = hi > lo ? std::max(1, bins) : 1;
  h.bin_width = hi > lo ? (hi - lo) / n : std::max(1e-6, std::abs(lo) * 0.1);
  h.counts.assign(n, 0);
  for (double v : values) {
    if (v > hi) {
      ++h.above;
      continue;
    }
    ++h.counts[std::clamp(static_cast<int>((v - h.lo) / h.bin_width), 0, n - 1)];
  }
  return h;
}

SummaryBuilder::SummaryBuilder(double clearance_reach_m) : clearance_reach_m_(clearance_reach_m) {}

void SummaryBuilder::add(const ScenarioResult& r) {
  Summary& s = s_;
  ++s.done;
  s.solved += r.status == planner::PlanStatus::kSolved;
  s.infeasible += r.status == planner::PlanStatus::kInfeasible;
  s.failed += r.status == planner::PlanStatus::kFailed;
  const bool exact_hit = r.exact == Verdict::kCollision, replay_hit = r.replay == Verdict::kCollision;
  s.exact_collisions += exact_hit;
  s.replay_collisions += replay_hit;
  s.collisions += exact_hit || replay_hit;
  if (r.disagree()) {
    ++s.disagreements;
    s.disagreements_in_band += r.in_band;
  }
  s.invalid += r.exact == Verdict::kInvalid || r.replay == Verdict::kInvalid;
  s.errors += r.exact == Verdict::kError || r.replay == Verdict::kError;
  s.fatal += r.fatal();
  s.listed += r.failure() != FailureKind::kNone;
  if (r.gap) gap_.push_back(*r.gap);
  if (r.exact_min_clearance) exact_clearance_.push_back(*r.exact_min_clearance);
  if (r.replay_min_clearance) replay_clearance_.push_back(*r.replay_min_clearance);
  nodes_.push_back(r.nodes_expanded);
  plan_s_.push_back(r.plan_seconds);
  scenario_s_.push_back(r.plan_seconds + r.check_seconds + r.replay_seconds);
  Group& g = groups_[r.obstacles];
  g.figures.obstacles = r.obstacles;
  ++g.figures.count;
  g.figures.solved += r.status == planner::PlanStatus::kSolved;
  g.figures.infeasible += r.status == planner::PlanStatus::kInfeasible;
  g.figures.failed += r.status == planner::PlanStatus::kFailed;
  g.figures.fatal += r.fatal();
  g.plan_seconds.push_back(r.plan_seconds);
}

Summary SummaryBuilder::finish() {
  Summary s = s_;
  if (s.done > 0) s.success_rate = static_cast<double>(s.solved) / static_cast<double>(s.done);
  std::vector<double> gaps;
  // A plan at the bound comes out a rounding error below it (-1e-16): zero.
  for (double g : gap_) gaps.push_back(std::max(0.0, g));
  s.gap_histogram = histogram(gaps, 20);
  s.gap = percentiles(std::move(gap_));
  if (!exact_clearance_.empty()) {
    // Most plans pass at the safety margin and a few far from everything:
    // the tail beyond the 90th percentile is counted, not drawn.
    std::vector<double> sorted = exact_clearance_;
    std::sort(sorted.begin(), sorted.end());
    const double p90 = sorted[static_cast<std::size_t>(0.9 * static_cast<double>(sorted.size() - 1))];
    s.clearance_histogram = histogram(exact_clearance_, 24, std::max(p90, clearance_reach_m_));
  }
  s.exact_min_clearance = percentiles(std::move(exact_clearance_));
  s.replay_min_clearance = percentiles(std::move(replay_clearance_));
  s.nodes_expanded = percentiles(std::move(nodes_));
  s.plan_seconds = percentiles(std::move(plan_s_));
  s.scenario_seconds = percentiles(std::move(scenario_s_));
  for (auto& [n, g] : groups_) {
    g.figures.success_rate = static_cast<double>(g.figures.solved) / static_cast<double>(g.figures.count);
    g.figures.plan_seconds = percentiles(std::move(g.plan_seconds));
    s.by_obstacles.push_back(g.figures);
  }
  return s;
}

Summary summarize(const std::vector<ScenarioResult>& unordered, double clearance_reach_m) {
  // Scenario order: sums (means) then do not depend on which thread or
  // shard finished first.
  std::vector<const ScenarioResult*> results;
  for (const ScenarioResult& r : unordered) results.push_back(&r);
  std::sort(results.begin(), results.end(), [](auto* a, auto* b) { return a->index < b->index; });
  SummaryBuilder builder(clearance_reach_m);
  for (const ScenarioResult* r : results) builder.add(*r);
  return builder.finish();
}

std::string summaryText(const RunInfo& info, const Summary& s) {
  char buf[512];
  std::string out;
  std::snprintf(buf, sizeof buf, "%ld of %ld scenarios (shard %s%s) in %.1f s: %.1f%% solved (%ld), %ld infeasible, %ld failed\n",
                s.done, info.expected, info.shard.c_str(), info.interrupted ? ", interrupted" : "", info.wall_seconds,
                100.0 * s.success_rate, s.solved, s.infeasible, s.failed);
  out += buf;
  std::snprintf(buf, sizeof buf, "%ld collisions (exact %ld, replay %ld), %ld disagreements (%ld in band), %ld invalid, %ld errors\n",
                s.collisions, s.exact_collisions, s.replay_collisions, s.disagreements, s.disagreements_in_band,
                s.invalid, s.errors);
  out += buf;
  std::snprintf(buf, sizeof buf, "planning time p50 %.1f ms, p90 %.1f ms, p99 %.1f ms, max %.1f ms; optimality gap p50 %.2f%%, p90 %.2f%%\n",
                s.plan_seconds.p50 * 1e3, s.plan_seconds.p90 * 1e3, s.plan_seconds.p99 * 1e3,
                s.plan_seconds.max * 1e3, 100 * s.gap.p50, 100 * s.gap.p90);
  out += buf;
  return out;
}

std::string summaryToJson(const RunInfo& info, const Summary& s) {
  json j;
  j["format"] = "stplan-stress-summary/1";
  j["passed"] = s.passed();
  j["interrupted"] = info.interrupted;
  j["shard"] = info.shard;
  j["expected"] = info.expected;
  j["done"] = s.done;
  j["solved"] = s.solved;
  j["infeasible"] = s.infeasible;
  j["failed"] = s.failed;
  j["success_rate"] = s.success_rate;
  j["collisions"] = s.collisions;
  j["exact_collisions"] = s.exact_collisions;
  j["replay_collisions"] = s.replay_collisions;
  j["disagreements"] = s.disagreements;
  j["disagreements_in_band"] = s.disagreements_in_band;
  j["invalid"] = s.invalid;
  j["errors"] = s.errors;
  j["fatal"] = s.fatal;
  j["failures_listed"] = s.listed;
  j["gap"] = toJson(s.gap);
  j["exact_min_clearance"] = toJson(s.exact_min_clearance);
  j["replay_min_clearance"] = toJson(s.replay_min_clearance);
  j["nodes_expanded"] = toJson(s.nodes_expanded);
  json groups = json::array();
  for (const ObstacleGroup& g : s.by_obstacles) {
    groups.push_back({{"obstacles", g.obstacles},
                      {"count", g.count},
                      {"solved", g.solved},
                      {"infeasible", g.infeasible},
                      {"failed", g.failed},
                      {"fatal", g.fatal},
                      {"success_rate", g.success_rate},
                      {"plan_seconds", toJson(g.plan_seconds)}});
  }
  j["by_obstacles"] = groups;
  j["options"] = optionsToJson(info.options);
  // Wall-clock figures last, each under a key ending in "_seconds".
  j["plan_seconds"] = toJson(s.plan_seconds);
  j["scenario_seconds"] = toJson(s.scenario_seconds);
  j["wall_seconds"] = info.wall_seconds;
  return j.dump(2) + "\n";
}

RunInfo parseRunInfo(const std::string& text, const std::string& where) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw io::InputError(where + ": not JSON (" + std::string(e.what()) + ")");
  }
  auto at = [&](const json& obj, const char* key, const std::string& path) -> const json& {
    if (!obj.is_object() || !obj.contains(key)) throw io::InputError(where + ": " + path + key + ": missing");
    return obj.at(key);
  };
  if (!j.is_object() || !j.contains("format") || j["format"] != "stplan-stress-summary/1") {
    throw io::InputError(where + ": format: expected \"stplan-stress-summary/1\"");
  }
  RunInfo info;
  try {
    info.shard = at(j, "shard", "").get<std::string>();
    info.expected = at(j, "expected", "").get<long>();
    info.interrupted = at(j, "interrupted", "").get<bool>();
    const json& o = at(j, "options", "");
    StressOptions& s = info.options;
    s.seed = at(o, "seed", "options.").get<std::uint64_t>();
    s.count = at(o, "count", "options.").get<long>();
    s.obstacles = at(o, "obstacles", "options.").get<std::vector<int>>();
    s.field.max_pieces = at(o, "pieces", "options.").get<int>();
    const std::string shapes = at(o, "shapes", "options.").get<std::string>();
    s.field.boxes = shapes.find("box") != std::string::npos;
    s.field.polygons = shapes.find("polygon") != std::string::npos;
    s.field.speed_ratio = at(o, "speed_ratio", "options.").get<double>();
    const auto size = at(o, "size", "options.").get<std::vector<double>>();
    if (size.size() != 2) throw io::InputError(where + ": options.size: expected [min, max]");
    s.field.min_size = size[0];
    s.field.max_size = size[1];
    s.field.workspace = at(o, "workspace", "options.").get<double>();
    s.field.vmax = at(o, "vmax", "options.").get<double>();
    s.field.radius = at(o, "radius", "options.").get<double>();
    s.field.safety_margin = at(o, "safety_margin", "options.").get<double>();
    s.time_limit_s = at(o, "time_limit_s", "options.").get<double>();
    s.node_limit = at(o, "node_limit", "options.").get<long>();
    s.dt = at(o, "dt", "options.").get<double>();
  } catch (const json::type_error& e) {
    throw io::InputError(where + ": wrong type of a field (" + std::string(e.what()) + ")");
  }
  info.wall_seconds = j.contains("wall_seconds") && j["wall_seconds"].is_number() ? j["wall_seconds"].get<double>() : 0.0;
  return info;
}

}  // namespace stplan::stress
