// stplan-validation/1 writer for the exact checker.
#include <cmath>

#include "json_reader.h"
#include "stplan/io/io.h"

namespace stplan::io {

using internal::json;
using internal::ordered_json;
using internal::vecToJson;
using namespace stplan::planner;

std::string checkReportToJson(const Scenario& scenario, const CheckReport& r) {
  ordered_json j;
  j["format"] = "stplan-validation/1";
  j["scenario"] = scenario.name;
  j["method"] = "exact";
  j["valid"] = r.valid;
  j["collision_free"] = r.collision_free;
  ordered_json contacts = ordered_json::array();
  for (const Contact& c : r.contacts) {
    contacts.push_back({{"t", c.t}, {"obstacle", c.id}, {"position", vecToJson(c.position)},
                        {"depth", c.depth}});
  }
  j["contacts"] = contacts;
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
  j["dt"] = 0.0;  // continuous time: no steps
  j["steps"] = r.intervals;
  return internal::dumpCompact(j);
}

}  // namespace stplan::io
