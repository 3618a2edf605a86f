#include "stplan/stress/result.h"

#include <algorithm>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "flat_object.h"
#include "stplan/io/io.h"

namespace stplan::stress {

namespace {

// Ordered: a line reads seed, size and status first.
using json = nlohmann::ordered_json;

json optional(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

}  // namespace

const char* toString(Verdict v) {
  switch (v) {
    case Verdict::kNotRun: return "not_run";
    case Verdict::kValid: return "valid";
    case Verdict::kCollision: return "collision";
    case Verdict::kInvalid: return "invalid";
    case Verdict::kError: return "error";
  }
  return "?";
}

Verdict parseVerdict(const std::string& name, const std::string& where) {
  for (Verdict v : {Verdict::kNotRun, Verdict::kValid, Verdict::kCollision, Verdict::kInvalid, Verdict::kError}) {
    if (name == toString(v)) return v;
  }
  throw io::InputError(where + ": unknown verdict \"" + name + "\"");
}

const char* toString(FailureKind k) {
  switch (k) {
    case FailureKind::kNone: return "none";
    case FailureKind::kCollision: return "collision";
    case FailureKind::kDisagreement: return "disagreement";
    case FailureKind::kInvalid: return "invalid";
    case FailureKind::kError: return "error";
    case FailureKind::kNoPlan: return "no_plan";
  }
  return "?";
}

bool ScenarioResult::disagree() const {
  const auto ran = [](Verdict v) { return v != Verdict::kNotRun && v != Verdict::kError; };
  return ran(exact) && ran(replay) && exact != replay;
}

FailureKind ScenarioResult::failure() const {
  // Order matters: a disagreement is the most specific finding (one checker
  // saw a contact the other did not), then any contact, then the rest.
  if (disagree()) return FailureKind::kDisagreement;
  if (exact == Verdict::kCollision || replay == Verdict::kCollision) return FailureKind::kCollision;
  if (exact == Verdict::kError || replay == Verdict::kError) return FailureKind::kError;
  if (exact == Verdict::kInvalid || replay == Verdict::kInvalid) return FailureKind::kInvalid;
  if (status == planner::PlanStatus::kFailed) return FailureKind::kNoPlan;
  return FailureKind::kNone;
}

bool ScenarioResult::fatal() const {
  const FailureKind k = failure();
  return k != FailureKind::kNone && k != FailureKind::kNoPlan;
}

std::string failureFolder(const ScenarioResult& r) { return "failures/seed-" + std::to_string(r.seed); }

std::string resultToJsonLine(const ScenarioResult& r) {
  json j;
  j["index"] = r.index;
  j["seed"] = r.seed;
  j["obstacles"] = r.obstacles;
  j["status"] = planner::toString(r.status);
  j["arrival_time"] = optional(r.arrival_time);
  j["lower_bound"] = optional(r.lower_bound);
  j["gap"] = optional(r.gap);
  j["nodes_expanded"] = r.nodes_expanded;
  j["lps_solved"] = r.lps_solved;
  j["exact"] = toString(r.exact);
  j["replay"] = toString(r.replay);
  j["agree"] = !r.disagree();
  j["exact_min_clearance"] = optional(r.exact_min_clearance);
  j["replay_min_clearance"] = optional(r.replay_min_clearance);
  j["in_band"] = r.in_band;
  j["replay_steps"] = r.replay_steps;
  j["failure"] = r.failure() == FailureKind::kNone ? json(nullptr) : json(toString(r.failure()));
  j["reason"] = r.reason;
  j["problem"] = r.problem;
  j["plan_seconds"] = r.plan_seconds;
  j["check_seconds"] = r.check_seconds;
  j["replay_seconds"] = r.replay_seconds;
  // Replace: a planner reason or obstacle id is user text and may hold bad UTF-8.
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

ScenarioResult parseResultLine(const std::string& line, const std::string& where) {
  using internal::FlatValue;
  static const std::vector<std::string_view> kKeys{
      "index", "seed", "obstacles", "status", "arrival_time", "lower_bound", "gap", "nodes_expanded",
      "lps_solved", "exact", "replay", "exact_min_clearance", "replay_min_clearance", "in_band",
      "replay_steps", "reason", "problem", "plan_seconds", "check_seconds", "replay_seconds"};
  thread_local std::vector<FlatValue> values;
  const std::string error = internal::readFlatObject(line, kKeys, values);
  if (!error.empty()) throw io::InputError(where + ": " + error);
  auto field = [&](std::string_view key) -> const FlatValue& {
    const std::size_t i = static_cast<std::size_t>(std::find(kKeys.begin(), kKeys.end(), key) - kKeys.begin());
    if (values[i].kind == FlatValue::Kind::kMissing) throw io::InputError(where + ": " + std::string(key) + ": missing");
    return values[i];
  };
  auto number = [&](std::string_view key) -> double {
    const FlatValue& v = field(key);
    if (!v.isNumber()) throw io::InputError(where + ": " + std::string(key) + ": expected a number");
    return v.number;
  };
  auto integer = [&](std::string_view key) -> long long {
    const FlatValue& v = field(key);
    if (!v.isWhole()) throw io::InputError(where + ": " + std::string(key) + ": expected a whole number");
    return v.integer;
  };
  auto text = [&](std::string_view key) -> std::string {
    const FlatValue& v = field(key);
    if (v.kind != FlatValue::Kind::kString) throw io::InputError(where + ": " + std::string(key) + ": expected a string");
    return v.text;
  };
  auto maybe = [&](std::string_view key) -> std::optional<double> {
    if (field(key).kind == FlatValue::Kind::kNull) return std::nullopt;
    return number(key);
  };
  ScenarioResult r;
  r.index = static_cast<long>(integer("index"));
  if (r.index < 0) throw io::InputError(where + ": index: must be >= 0");
  const FlatValue& seed = field("seed");
  if (seed.kind != FlatValue::Kind::kUnsigned) throw io::InputError(where + ": seed: expected a whole number >= 0");
  r.seed = seed.unsigned_;
  r.obstacles = static_cast<int>(integer("obstacles"));
  const std::string status = text("status");
  if (status == "solved") r.status = planner::PlanStatus::kSolved;
  else if (status == "infeasible") r.status = planner::PlanStatus::kInfeasible;
  else if (status == "failed") r.status = planner::PlanStatus::kFailed;
  else throw io::InputError(where + ": status: expected solved, infeasible or failed");
  r.arrival_time = maybe("arrival_time");
  r.lower_bound = maybe("lower_bound");
  r.gap = maybe("gap");
  r.nodes_expanded = number("nodes_expanded");
  r.lps_solved = number("lps_solved");
  r.exact = parseVerdict(text("exact"), where + ": exact");
  r.replay = parseVerdict(text("replay"), where + ": replay");
  r.exact_min_clearance = maybe("exact_min_clearance");
  r.replay_min_clearance = maybe("replay_min_clearance");
  if (field("in_band").kind != FlatValue::Kind::kBool) throw io::InputError(where + ": in_band: expected true or false");
  r.in_band = field("in_band").boolean;
  r.replay_steps = static_cast<long>(integer("replay_steps"));
  r.reason = text("reason");
  r.problem = text("problem");
  r.plan_seconds = number("plan_seconds");
  r.check_seconds = number("check_seconds");
  r.replay_seconds = number("replay_seconds");
  return r;
}

}  // namespace stplan::stress
