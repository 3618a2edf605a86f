#include "stplan/sim/report_json.h"

#include <nlohmann/json.hpp>

#include "stplan/io/validation_fields.h"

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
  io::writeValidationHead(j, scenario, "box2d", r);
  json contacts = json::array();
  for (const ContactEvent& e : r.contacts) contacts.push_back(event(e, false));
  j["contacts"] = contacts;
  json events = json::array();
  for (const ContactEvent& e : r.events) events.push_back(event(e, true));
  j["contact_events"] = events;
  io::writeValidationChecks(j, r);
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
