// stplan-validation/1 writer for the exact checker.
#include "json_reader.h"
#include "stplan/io/io.h"
#include "stplan/io/validation_fields.h"

namespace stplan::io {

using internal::json;
using internal::ordered_json;
using internal::vecToJson;
using namespace stplan::planner;

std::string checkReportToJson(const Scenario& scenario, const CheckReport& r) {
  ordered_json j;
  writeValidationHead(j, scenario, "exact", r);
  ordered_json contacts = ordered_json::array();
  for (const Contact& c : r.contacts) {
    contacts.push_back({{"t", c.t}, {"obstacle", c.id}, {"position", vecToJson(c.position)},
                        {"depth", c.depth}});
  }
  j["contacts"] = contacts;
  writeValidationChecks(j, r);
  j["dt"] = 0.0;  // continuous time: no steps
  j["steps"] = r.intervals;
  return internal::dumpCompact(j);
}

}  // namespace stplan::io
