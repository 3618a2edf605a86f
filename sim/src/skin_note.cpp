#include "stplan/sim/skin_note.h"

#include <cmath>
#include <sstream>

namespace stplan::sim {

std::string skinNote(const ReplayReport& replay, const planner::CheckReport& exact) {
  if (replay.contacts.empty() || !exact.collision_free) return "";
  // The margin that keeps a plan above the band's upper edge, in whole cm.
  const double margin = std::ceil((replay.band.upper + 1e-9) * 100.0) / 100.0;
  std::ostringstream s;
  s << "within the skin: the exact check finds no collision (min clearance " << exact.min_clearance
    << " m); Box2D's polygons are " << kPolygonSkin << " m fatter, so the replay reports a contact below "
    << replay.band.upper << " m. A robot.safety_margin of " << margin
    << " m or more (the default of stplan generate and stress is 0.02 m) keeps plans clear of it";
  return s.str();
}

}  // namespace stplan::sim
