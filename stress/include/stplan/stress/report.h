// The report of a stress run: summary.png (four charts rendered with the
// project's OSMesa renderer, from the summary alone) and report.html, which
// shows the picture, the figures and the failure list and needs nothing but
// the output folder (inline CSS, no script, no network, the picture by
// relative path). Both stay the same size for a million results.
#pragma once

#include <string>
#include <vector>

#include "stplan/render/image.h"
#include "stplan/render/renderer.h"
#include "stplan/stress/result.h"
#include "stplan/stress/summary.h"

namespace stplan::stress {

inline constexpr int kSummaryWidth = 1200;   ///< px
inline constexpr int kSummaryHeight = 960;   ///< px
/// Rows of report.html's failure table; the rest are counted (results.jsonl lists all).
inline constexpr std::size_t kReportFailureRows = 1000;

/// How far the clearance histogram reaches at least (SummaryBuilder): a few
/// times the safety margin and Box2D's skin, both marked in it.
double clearanceReach(const StressOptions& options);

/// Planning time vs obstacle count (p50, p90, max), outcome shares by
/// obstacle count, the optimality-gap histogram and the exact
/// min-clearance histogram (with the safety margin and Box2D's skin marked).
render::Image summaryImage(render::Renderer& renderer, const RunInfo& info, const Summary& summary);

/// The rows of report.html's failure table, from every result in scenario
/// order: the scenarios that fail the run first (collisions, disagreements,
/// invalid plans, errors), then planner limits; at most kReportFailureRows.
class FailureRows {
 public:
  void add(const ScenarioResult& result);
  std::vector<ScenarioResult> rows() const;

 private:
  std::vector<ScenarioResult> fatal_, limits_;
};

/// The report.html text; `with_png`: summary.png sits next to it.
/// `out_dir`: the output folder as given, for the command that runs it again.
std::string reportHtml(const RunInfo& info, const Summary& summary, const std::vector<ScenarioResult>& failure_rows,
                       bool with_png, const std::string& out_dir);

/// `text` with &, <, >, " and ' as HTML entities.
std::string htmlEscape(const std::string& text);

}  // namespace stplan::stress
