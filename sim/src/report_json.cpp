#include "stplan/sim/report_json.h"

#include <cmath>

#include <nlohmann/json.hpp>

namespace stplan::sim {

namespace {

// Ordered, so that a report reads format, scenario, verdict first.
using json = nlohmann::ordered_json;

json point(const planner::VecX& v) {
  json a = json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

json event(const ContactEvent& e, bool with_kind) {
  json j = {{"t", e.t}, {"obstacle", e.id}, {"position", point(e.position)}, {"source", toString(e.source)}};
  if (with_kind) j["type"] = e.begin ? "begin" : "end";
  return j;
}

}  // namespace

std::string replayReportToJson(const planner::Scenario& scenario, const ReplayReport& r) {
  json j;
  j["format"] = "stplan-validation/1";
  j["scenario"] = scenario.name;
  j["method"] = "box2d";
  j["valid"] = r.valid;
  j["collision_free"] = r.collision_free;
  json contacts = json::array();
  for (const ContactEvent& e : r.contacts) contacts.push_back(event(e, false));
  j["contacts"] = contacts;
  json events = json::array();
  for (const ContactEvent& e : r.events) events.push_back(event(e, true));
  j["contact_events"] = events;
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
  j["dt"] = r.dt;
  j["steps"] = r.steps;
  j["t_begin"] = r.t_begin;
  j["arrival_time"] = r.arrival_t;
  j["t_end"] = r.t_end;
  j["skin"] = kPolygonSkin;
  j["sensor_radius"] = r.sensor_radius;
  j["clearance_band"] = {{"lower", r.band.lower}, {"upper", r.band.upper},
                         {"contact_below", r.band.threshold}, {"slack", r.band.slack}};
  j["distance_queries"] = r.distance_queries;
  j["sweeps"] = r.sweeps;
  j["sweep_contacts"] = r.sweep_contacts;
  return j.dump(2) + "\n";
}

}  // namespace stplan::sim
