// report.html (report.h): one self-contained page, no script, no network.
#include <cstdio>
#include <sstream>

#include "stplan/stress/report.h"

namespace stplan::stress {

namespace {

const char* kCss = R"(
body { font-family: "DejaVu Sans", Helvetica, Arial, sans-serif; margin: 24px auto; max-width: 1240px;
       color: #1e1e1e; background: #fff; line-height: 1.4; }
h1 { font-size: 24px; margin: 0 0 6px 0; }
h2 { font-size: 19px; margin: 28px 0 8px 0; border-bottom: 1px solid #ddd; padding-bottom: 4px; }
.verdict { display: inline-block; padding: 4px 12px; border-radius: 4px; color: #fff; font-weight: bold; }
.pass { background: #3c9650; } .fail { background: #c8322d; } .warn { background: #e68728; }
table { border-collapse: collapse; margin: 6px 0; font-size: 14px; }
th, td { border: 1px solid #d6d6d6; padding: 4px 9px; text-align: right; vertical-align: top; }
th { background: #f2f2f2; } td.text, th.text { text-align: left; }
tr.fatal td { background: #fdecea; }
code, pre { font-family: "DejaVu Sans Mono", monospace; font-size: 13px; background: #f6f6f6; }
pre { padding: 8px; overflow-x: auto; white-space: pre-wrap; word-break: break-all; }
img { max-width: 100%; border: 1px solid #ddd; }
.grid { display: flex; flex-wrap: wrap; gap: 28px; }
.muted { color: #666; font-size: 13px; }
)";

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string percent(double f) { return fixed(100.0 * f, 1) + "%"; }

void row(std::ostringstream& h, const std::string& name, const std::string& value) {
  h << "<tr><th class=\"text\">" << htmlEscape(name) << "</th><td>" << value << "</td></tr>\n";
}

void percentileRows(std::ostringstream& h, const std::string& name, const Percentiles& p, double scale,
                    int decimals) {
  h << "<tr><td class=\"text\">" << htmlEscape(name) << "</td><td>" << p.count << "</td>";
  for (double v : {p.min, p.p50, p.p90, p.p99, p.max, p.mean}) h << "<td>" << fixed(v * scale, decimals) << "</td>";
  h << "</tr>\n";
}

void failureTable(std::ostringstream& h, const Summary& s, const std::vector<ScenarioResult>& rows) {
  h << "<h2 id=\"failures\">Failures (" << s.listed << ")</h2>\n";
  if (s.listed == 0) {
    h << "<p>None: every plan passed both checkers, and the planner never hit a limit.</p>\n";
    return;
  }
  h << "<p class=\"muted\">Each folder holds scenario.json, plan.json, check.json (exact checker), "
       "replay.json (Box2D) and command.sh, which reruns the case. <i>no_plan</i>: the planner hit its time or "
       "node limit (not a safety failure; it does not fail the run).</p>\n";
  if (static_cast<long>(rows.size()) < s.listed) {
    // Longer lists stay in results.jsonl and failures/; the page stays light.
    h << "<p class=\"muted\">" << rows.size() << " of " << s.listed << " shown: the " << s.fatal
      << " that fail the run first, then planner limits; results.jsonl lists all (\"failure\" is not null).</p>\n";
  }
  h << "<table><tr><th>index</th><th>seed</th><th>obstacles</th><th class=\"text\">kind</th><th "
       "class=\"text\">plan</th><th class=\"text\">exact</th><th class=\"text\">replay</th><th>exact clearance, "
       "m</th><th class=\"text\">first problem</th><th class=\"text\">files</th></tr>\n";
  for (const ScenarioResult& r : rows) {
    const std::string folder = failureFolder(r);
    const std::string problem = !r.problem.empty() ? r.problem : r.reason;
    h << "<tr" << (r.fatal() ? " class=\"fatal\"" : "") << "><td>" << r.index << "</td><td>" << r.seed
      << "</td><td>" << r.obstacles << "</td><td class=\"text\">" << toString(r.failure())
      << "</td><td class=\"text\">" << htmlEscape(planner::toString(r.status)) << "</td><td class=\"text\">" << toString(r.exact)
      << "</td><td class=\"text\">" << toString(r.replay) << "</td><td>"
      << (r.exact_min_clearance ? fixed(*r.exact_min_clearance, 6) : std::string("&ndash;"))
      << "</td><td class=\"text\">" << htmlEscape(problem) << "</td><td class=\"text\"><a href=\"" << folder
      << "/command.sh\">command.sh</a> <a href=\"" << folder << "/scenario.json\">scenario</a> <a href=\"" << folder
      << "/plan.json\">plan</a></td></tr>\n";
  }
  h << "</table>\n";
}

}  // namespace

void FailureRows::add(const ScenarioResult& r) {
  if (r.failure() == FailureKind::kNone) return;
  std::vector<ScenarioResult>& list = r.fatal() ? fatal_ : limits_;
  if (list.size() < kReportFailureRows) list.push_back(r);
}

std::vector<ScenarioResult> FailureRows::rows() const {
  std::vector<ScenarioResult> out = fatal_;
  for (std::size_t i = 0; i < limits_.size() && out.size() < kReportFailureRows; ++i) out.push_back(limits_[i]);
  return out;
}

std::string htmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string reportHtml(const RunInfo& info, const Summary& s, const std::vector<ScenarioResult>& failure_rows,
                       bool with_png, const std::string& out_dir) {
  const StressOptions& o = info.options;
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<title>stplan stress report</title>\n<style>" << kCss << "</style>\n</head>\n<body>\n"
    << "<h1>stplan stress report</h1>\n<p><span class=\"verdict " << (s.passed() ? "pass\">PASSED" : "fail\">FAILED")
    << "</span> ";
  if (info.interrupted) h << "<span class=\"verdict warn\">INTERRUPTED</span> ";
  h << s.done << " of " << info.expected << " scenarios finished (shard " << htmlEscape(info.shard) << "), "
    << percent(s.success_rate) << " solved, " << s.collisions << " collisions, " << s.disagreements
    << " disagreements between the exact checker and the Box2D replay.</p>\n";
  h << "<p class=\"muted\">This run again:</p>\n<pre>" << htmlEscape(runCommand(o, out_dir)) << "</pre>\n";
  if (with_png) {
    h << "<h2>Charts</h2>\n<img src=\"summary.png\" width=\"" << kSummaryWidth << "\" alt=\"planning time vs "
      << "obstacle count, success rate, optimality gap and minimum clearance histograms\">\n";
  }
  h << "<div class=\"grid\"><div>\n<h2>Outcome</h2>\n<table>\n";
  row(h, "scenarios finished", std::to_string(s.done) + " of " + std::to_string(info.expected));
  row(h, "solved", std::to_string(s.solved) + " (" + percent(s.success_rate) + ")");
  row(h, "infeasible", std::to_string(s.infeasible));
  row(h, "failed (planner limit)", std::to_string(s.failed));
  row(h, "collisions (either checker)", std::to_string(s.collisions));
  row(h, "collisions, exact checker", std::to_string(s.exact_collisions));
  row(h, "collisions, Box2D replay", std::to_string(s.replay_collisions));
  row(h, "disagreements", std::to_string(s.disagreements) + " (" + std::to_string(s.disagreements_in_band) +
                              " inside the clearance band)");
  row(h, "invalid (kinematics)", std::to_string(s.invalid));
  row(h, "checker errors", std::to_string(s.errors));
  row(h, "wall-clock", fixed(info.wall_seconds, 1) + " s");
  h << "</table>\n</div><div>\n<h2>By obstacle count</h2>\n<table>\n"
    << "<tr><th>obstacles</th><th>scenarios</th><th>solved</th><th>infeasible</th><th>failed</th><th>fatal</th>"
    << "<th>plan p50, ms</th><th>plan p90, ms</th><th>plan max, ms</th></tr>\n";
  for (const ObstacleGroup& g : s.by_obstacles) {
    h << "<tr><td>" << g.obstacles << "</td><td>" << g.count << "</td><td>" << percent(g.success_rate)
      << "</td><td>" << g.infeasible << "</td><td>" << g.failed << "</td><td>" << g.fatal << "</td><td>"
      << fixed(g.plan_seconds.p50 * 1e3, 1) << "</td><td>" << fixed(g.plan_seconds.p90 * 1e3, 1) << "</td><td>"
      << fixed(g.plan_seconds.max * 1e3, 1) << "</td></tr>\n";
  }
  h << "</table>\n</div></div>\n<h2>Distributions</h2>\n<table>\n<tr><th class=\"text\">figure</th><th>n</th>"
    << "<th>min</th><th>p50</th><th>p90</th><th>p99</th><th>max</th><th>mean</th></tr>\n";
  percentileRows(h, "planning time, ms", s.plan_seconds, 1e3, 1);
  percentileRows(h, "plan + check + replay, ms", s.scenario_seconds, 1e3, 1);
  percentileRows(h, "optimality gap, %", s.gap, 100, 2);
  percentileRows(h, "exact min clearance, m", s.exact_min_clearance, 1, 4);
  percentileRows(h, "replay min clearance, m", s.replay_min_clearance, 1, 4);
  percentileRows(h, "cells expanded", s.nodes_expanded, 1, 0);
  h << "</table>\n";
  failureTable(h, s, failure_rows);
  h << "<h2>Options</h2>\n<table>\n";
  row(h, "seeds", std::to_string(o.seed) + " .. " + std::to_string(o.seed + static_cast<std::uint64_t>(o.count) - 1));
  row(h, "obstacles (cycled per seed)", htmlEscape(obstacleListLabel(o.obstacles)));
  row(h, "motion pieces", "1 .. " + std::to_string(o.field.max_pieces));
  row(h, "obstacle speed / robot speed", "up to " + formatNumber(o.field.speed_ratio));
  row(h, "robot radius, safety margin", formatNumber(o.field.radius) + " m, " + formatNumber(o.field.safety_margin) + " m");
  row(h, "planning limits", formatNumber(o.time_limit_s) + " s, " + std::to_string(o.node_limit) + " cells");
  row(h, "replay step", formatNumber(o.dt) + " s");
  h << "</table>\n<p class=\"muted\">Files: <a href=\"summary.json\">summary.json</a>, "
    << "<a href=\"results.jsonl\">results.jsonl</a> (one line per scenario).</p>\n</body>\n</html>\n";
  return h.str();
}

}  // namespace stplan::stress
