// The fields of stplan-validation/1 (docs/formats.md) that every
// validation method writes, for the exact checker's report (report_io.cpp)
// and the Box2D replay's (sim/src/report_json.cpp). Templates over the JSON
// type (nlohmann::ordered_json) and the report (planner::CheckReport,
// sim::ReplayReport), which share these members.
#pragma once

#include <cmath>
#include <string>

#include "stplan/planner/scenario.h"

namespace stplan::io {

/// format, scenario, method and the verdict: what comes before the contacts.
template <class Json, class Report>
void writeValidationHead(Json& j, const planner::Scenario& scenario, const std::string& method, const Report& r) {
  j["format"] = "stplan-validation/1";
  j["scenario"] = scenario.name;
  j["method"] = method;
  j["valid"] = r.valid;
  j["collision_free"] = r.collision_free;
}

/// The clearance and the checks: what comes after the contacts.
template <class Json, class Report>
void writeValidationChecks(Json& j, const Report& r) {
  if (std::isfinite(r.min_clearance)) {
    j["min_clearance"] = r.min_clearance;
    j["min_clearance_t"] = r.min_clearance_t;
  } else {
    j["min_clearance"] = nullptr;  // no obstacle at all
    j["min_clearance_t"] = nullptr;
  }
  j["speed_ok"] = r.speed_ok;
  j["reaches_goal"] = r.reaches_goal;
  j["starts_at_start"] = r.starts_at_start;
  j["time_ok"] = r.time_ok;
  j["workspace_ok"] = r.workspace_ok;
  j["objective_ok"] = r.objective_ok;
  j["safe_at_goal"] = r.safe_at_goal;
  j["problems"] = r.problems;
}

}  // namespace stplan::io
