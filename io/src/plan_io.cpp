// stplan-plan/1 reader and writer.
#include <cmath>

#include "json_reader.h"
#include "stplan/io/io.h"

namespace stplan::io {

using internal::json;
using internal::ordered_json;
using internal::vecToJson;
using internal::Node;
using namespace stplan::planner;

namespace {

constexpr const char* kPlanFormat = "stplan-plan/1";

const char* objectiveName(ObjectiveType t) {
  switch (t) {
    case ObjectiveType::kMinTime: return "min_time";
    case ObjectiveType::kFixedTime: return "fixed_time";
    case ObjectiveType::kMinDistance: return "min_distance";
  }
  return "min_time";
}

ordered_json objectiveToJson(const Objective& objective) {
  ordered_json o = {{"type", objectiveName(objective.type)}};
  if (objective.final_time) o["final_time"] = *objective.final_time;
  return o;
}

}  // namespace

std::string scenarioToJson(const Scenario& sc) {
  ordered_json j;
  j["format"] = "stplan-scenario/1";
  if (!sc.name.empty()) j["name"] = sc.name;
  if (!sc.description.empty()) j["description"] = sc.description;
  j["workspace"] = {{"min", vecToJson(sc.workspace.min)}, {"max", vecToJson(sc.workspace.max)}};
  if (sc.horizon) j["horizon"] = *sc.horizon;
  const Robot& r = sc.robot;
  j["robot"] = {{"start", vecToJson(r.start)},
                {"goal", vecToJson(r.goal)},
                {"vmax", r.vmax},
                {"speed_norm", r.speed_norm == SpeedNorm::kInf ? "inf" : "2"},
                {"radius", r.radius},
                {"safety_margin", r.safety_margin},
                {"start_time", r.start_time}};
  j["objective"] = objectiveToJson(sc.objective);
  ordered_json obstacles = ordered_json::array();
  for (const Obstacle& o : sc.obstacles) {
    ordered_json shape;
    if (o.kind == ShapeKind::kBox) {
      const VecX lo = o.body.lower(), hi = o.body.upper();
      shape = {{"type", "box"}, {"center", vecToJson((lo + hi) / 2)}, {"half_extents", vecToJson((hi - lo) / 2)}};
    } else {
      ordered_json vs = ordered_json::array();
      for (const VecX& v : o.body.vertices()) vs.push_back(vecToJson(v));
      shape = {{"type", o.kind == ShapeKind::kPolygon ? "polygon" : "polytope"}, {"vertices", vs}};
    }
    ordered_json ob = {{"id", o.id}, {"shape", shape}};
    if (!o.motion.empty()) {
      ordered_json motion = ordered_json::array();
      for (const MotionPiece& p : o.motion) {
        ordered_json piece = {{"velocity", vecToJson(p.velocity)}};
        if (std::isfinite(p.duration)) piece["duration"] = p.duration;
        motion.push_back(piece);
      }
      ob["motion"] = motion;
    }
    obstacles.push_back(ob);
  }
  j["obstacles"] = obstacles;
  return internal::dumpCompact(j);
}

std::string planToJson(const Plan& plan) {
  ordered_json j;
  j["format"] = kPlanFormat;
  j["scenario"] = plan.scenario;
  j["status"] = toString(plan.status);
  j["objective"] = objectiveToJson(plan.objective);
  if (plan.status == PlanStatus::kSolved) {
    j["arrival_time"] = plan.arrivalTime();
    j["length"] = plan.length();
  } else {
    j["reason"] = plan.reason;
  }
  ordered_json rows = ordered_json::array();
  for (const Waypoint& w : plan.trajectory) {
    ordered_json row = ordered_json::array({w.t});
    for (int i = 0; i < w.x.size(); ++i) row.push_back(w.x[i]);
    rows.push_back(row);
  }
  j["trajectory"] = rows;
  ordered_json stats = ordered_json::object();
  for (const auto& [key, value] : plan.stats) stats[key] = value;
  j["stats"] = stats;
  return internal::dumpCompact(j);
}

Plan parsePlan(const std::string& text, int dim) {
  const json doc = internal::parseJson(text, "plan");
  const Node root(doc, "");
  if (!doc.is_object()) root.fail("must be an object");
  internal::expectFormat(root, kPlanFormat);
  Plan plan;
  if (root.has("scenario")) plan.scenario = root.at("scenario").string();
  const Node status = root.at("status");
  const std::string s = status.string();
  if (s == "solved") plan.status = PlanStatus::kSolved;
  else if (s == "infeasible") plan.status = PlanStatus::kInfeasible;
  else if (s == "failed") plan.status = PlanStatus::kFailed;
  else status.fail("must be \"solved\", \"infeasible\" or \"failed\", not \"" + s + "\"");
  if (root.has("reason")) plan.reason = root.at("reason").string();
  const Node rows = root.at("trajectory");
  const std::size_t n = rows.arraySize(plan.status == PlanStatus::kSolved ? 1 : 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Node row = rows.at(i);
    const VecX values = [&] {
      if (!row.value().is_array() || static_cast<int>(row.value().size()) != dim + 1) {
        row.fail("must be [t, x_1, ..., x_" + std::to_string(dim) + "] (" + std::to_string(dim + 1) +
                 " numbers)");
      }
      return row.vec(dim + 1);
    }();
    plan.trajectory.push_back(Waypoint{values[0], values.tail(dim)});
  }
  if (root.has("stats") && doc.at("stats").is_object()) {
    for (const auto& item : doc.at("stats").items()) {
      if (item.value().is_number()) plan.stats[item.key()] = item.value().get<double>();
    }
  }
  return plan;
}

Plan readPlanFile(const std::string& path, int dim) {
  const std::string text = readFile(path);  // its errors name the path already
  try {
    return parsePlan(text, dim);
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
}

}  // namespace stplan::io
