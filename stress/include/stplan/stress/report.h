// The report of a stress run: summary.png (four charts rendered with the
// project's OSMesa renderer) and report.html, which shows the picture, the
// figures and the failure list and needs nothing but the output folder
// (inline CSS, no script, no network, the picture by relative path).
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

/// Planning time vs obstacle count (p50, p90, max), outcome shares by
/// obstacle count, the optimality-gap histogram and the exact
/// min-clearance histogram (with the safety margin and Box2D's skin marked).
render::Image summaryImage(render::Renderer& renderer, const RunInfo& info, const Summary& summary,
                           const std::vector<ScenarioResult>& results);

/// The report.html text; `with_png`: summary.png sits next to it.
std::string reportHtml(const RunInfo& info, const Summary& summary, const std::vector<ScenarioResult>& results,
                       bool with_png);

/// `text` with &, <, >, " and ' as HTML entities.
std::string htmlEscape(const std::string& text);

}  // namespace stplan::stress
