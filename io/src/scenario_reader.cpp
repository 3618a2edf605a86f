// stplan-scenario/1 reader: every field checked, every error names its path.
#include <cmath>
#include <set>

#include "json_reader.h"
#include "stplan/io/io.h"

namespace stplan::io {

using internal::Node;
using namespace stplan::planner;

namespace {

constexpr const char* kScenarioFormat = "stplan-scenario/1";

double positive(const Node& n, const char* what = "must be > 0") {
  const double v = n.number();
  if (!(v > 0.0)) n.fail(what);
  return v;
}

ConvexPolytope readShape(const Node& n, int dim, ShapeKind& kind) {
  n.expectObject({"type", "center", "half_extents", "vertices"});
  const std::string type = n.at("type").string();
  try {
    if (type == "box") {
      n.expectObject({"type", "center", "half_extents"});
      const VecX c = n.at("center").vec(dim);
      const Node h = n.at("half_extents");
      const VecX half = h.vec(dim);
      for (int i = 0; i < dim; ++i) {
        if (!(half[i] > 0.0)) h.at(static_cast<std::size_t>(i)).fail("must be > 0");
      }
      kind = ShapeKind::kBox;
      return ConvexPolytope::box(c, half);
    }
    if (type == "polygon" || type == "polytope") {
      n.expectObject({"type", "vertices"});
      const int need = type == "polygon" ? 2 : 3;
      if (dim != need) {
        n.at("type").fail("\"" + type + "\" needs a " + std::to_string(need) +
                          "D workspace, this one is " + std::to_string(dim) + "D");
      }
      const Node vs = n.at("vertices");
      const std::size_t count = vs.arraySize(need + 1, Limits::kMaxVertices);
      std::vector<VecX> vertices;
      for (std::size_t i = 0; i < count; ++i) vertices.push_back(vs.at(i).vec(dim));
      kind = type == "polygon" ? ShapeKind::kPolygon : ShapeKind::kPolytope;
      return type == "polygon" ? ConvexPolytope::polygon(vertices) : ConvexPolytope::hull(vertices);
    }
  } catch (const GeometryError& e) {
    // A box can only be degenerate through rounding (tiny extents far out).
    const std::string why = std::string(e.what()).substr(std::string(e.what()).find(':') + 2);
    if (n.has("vertices")) n.at("vertices").fail(why);
    n.fail("box is degenerate in floating point (" + why + "): half_extents too small for its center");
  }
  n.at("type").fail("must be \"box\", \"polygon\" or \"polytope\", not \"" + type + "\"");
}

std::vector<MotionPiece> readMotion(const Node& n, int dim) {
  const std::size_t count = n.arraySize(1);
  std::vector<MotionPiece> pieces;
  for (std::size_t k = 0; k < count; ++k) {
    const Node p = n.at(k);
    p.expectObject({"duration", "velocity"});
    MotionPiece piece;
    piece.velocity = p.at("velocity").vec(dim);
    if (p.has("duration")) {
      piece.duration = positive(p.at("duration"));
    } else if (k + 1 != count) {
      p.failAt("duration", "missing (only the last piece may last for ever)");
    }
    pieces.push_back(piece);
  }
  // Every position the obstacle reaches must be a finite number.
  VecX offset = VecX::Zero(dim);
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    if (!std::isfinite(pieces[k].duration)) break;
    offset += pieces[k].velocity * pieces[k].duration;
    if (!offset.allFinite() || offset.cwiseAbs().maxCoeff() > 1e15) {
      n.at(k).fail("the obstacle moves out of range (offset beyond 1e15 m)");
    }
  }
  return pieces;
}

}  // namespace

Scenario parseScenario(const std::string& text) {
  const internal::json doc = internal::parseJson(text, "scenario");
  const Node root(doc, "");
  // The format first: a plan given where the scenario belongs (swapped
  // arguments) is named as such, not as a list of unknown keys.
  if (!doc.is_object()) root.expectObject({});  // "must be an object, not ..."
  internal::expectFormat(root, kScenarioFormat);
  root.expectObject({"format", "name", "description", "workspace", "horizon", "robot",
                     "objective", "obstacles"});
  Scenario sc;
  if (root.has("name")) sc.name = root.at("name").string();
  if (root.has("description")) sc.description = root.at("description").string();

  const Node ws = root.at("workspace");
  ws.expectObject({"min", "max"});
  const Node ws_min = ws.at("min");
  const std::size_t dim = ws_min.arraySize(2, 3);
  sc.workspace.min = ws_min.vec(static_cast<int>(dim));
  sc.workspace.max = ws.at("max").vec(static_cast<int>(dim));
  for (std::size_t i = 0; i < dim; ++i) {
    if (!(sc.workspace.max[i] > sc.workspace.min[i])) {
      ws.at("max").at(i).fail("must be > workspace.min[" + std::to_string(i) + "]");
    }
  }
  const int d = static_cast<int>(dim);
  if (root.has("horizon")) sc.horizon = positive(root.at("horizon"));

  const Node rb = root.at("robot");
  rb.expectObject({"start", "goal", "vmax", "speed_norm", "radius", "safety_margin", "start_time"});
  Robot& robot = sc.robot;
  robot.start = rb.at("start").vec(d);
  robot.goal = rb.at("goal").vec(d);
  if (!sc.workspace.contains(robot.start)) rb.at("start").fail("outside the workspace");
  if (!sc.workspace.contains(robot.goal)) rb.at("goal").fail("outside the workspace");
  robot.vmax = positive(rb.at("vmax"));
  if (rb.has("speed_norm")) {
    const Node sn = rb.at("speed_norm");
    // The number 2 is taken for "2"; any other number is refused (not rounded).
    const bool two = sn.value().is_number() ? sn.number() == 2.0 : sn.string() == "2";
    if (two) robot.speed_norm = SpeedNorm::kTwo;
    else if (sn.value().is_string() && sn.string() == "inf") robot.speed_norm = SpeedNorm::kInf;
    else sn.fail("must be \"inf\" or \"2\", not " + sn.value().dump());
  }
  if (rb.has("radius")) {
    robot.radius = rb.at("radius").number();
    if (robot.radius < 0.0) rb.at("radius").fail("must be >= 0");
  }
  if (rb.has("safety_margin")) {
    robot.safety_margin = rb.at("safety_margin").number();
    if (robot.safety_margin < 0.0) rb.at("safety_margin").fail("must be >= 0");
  }
  if (rb.has("start_time")) {
    robot.start_time = rb.at("start_time").number();
    if (robot.start_time < 0.0) rb.at("start_time").fail("must be >= 0");
  }
  if (sc.horizon && *sc.horizon <= robot.start_time) {
    root.at("horizon").fail("must be > robot.start_time");
  }

  if (root.has("objective")) {
    const Node ob = root.at("objective");
    ob.expectObject({"type", "final_time"});
    const std::string type = ob.at("type").string();
    if (type == "min_time") sc.objective.type = ObjectiveType::kMinTime;
    else if (type == "fixed_time") sc.objective.type = ObjectiveType::kFixedTime;
    else if (type == "min_distance") sc.objective.type = ObjectiveType::kMinDistance;
    else ob.at("type").fail("must be \"min_time\", \"fixed_time\" or \"min_distance\", not \"" + type + "\"");
    if (ob.has("final_time")) {
      if (sc.objective.type != ObjectiveType::kFixedTime) {
        ob.at("final_time").fail("only allowed with type \"fixed_time\"");
      }
      const double t = ob.at("final_time").number();
      if (!(t > robot.start_time)) ob.at("final_time").fail("must be > robot.start_time");
      if (sc.horizon && t > *sc.horizon) ob.at("final_time").fail("must be <= horizon");
      sc.objective.final_time = t;
    } else if (sc.objective.type == ObjectiveType::kFixedTime) {
      ob.failAt("final_time", "missing (required by type \"fixed_time\")");
    }
  }

  if (root.has("obstacles")) {
    const Node obs = root.at("obstacles");
    const std::size_t count = obs.arraySize(0);
    std::set<std::string> ids;
    for (std::size_t j = 0; j < count; ++j) {
      const Node o = obs.at(j);
      o.expectObject({"id", "shape", "motion"});
      ShapeKind kind = ShapeKind::kBox;
      ConvexPolytope body = readShape(o.at("shape"), d, kind);
      Obstacle obstacle{std::to_string(j), kind, std::move(body), {}};
      if (o.has("id")) {
        obstacle.id = o.at("id").string();
        if (obstacle.id.empty()) o.at("id").fail("must not be empty");
      }
      if (!ids.insert(obstacle.id).second) o.at("id").fail("duplicate id \"" + obstacle.id + "\"");
      if (o.has("motion")) obstacle.motion = readMotion(o.at("motion"), d);
      sc.obstacles.push_back(std::move(obstacle));
    }
  }
  return sc;
}

Scenario readScenarioFile(const std::string& path) {
  const std::string text = readFile(path);  // its errors name the path already
  try {
    return parseScenario(text);
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
}

}  // namespace stplan::io
