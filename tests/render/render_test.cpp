// Pixel tests of the renderer on small known scenes.
#include <gtest/gtest.h>

#include <cmath>

#include "stplan/render/png.h"
#include "stplan/render/renderer.h"
#include "test_util.h"

namespace stplan::test {
namespace {

using render::Image;
using render::Rgba;

// Workspace 0..10 m; obstacle A (box) rests, B (triangle) moves right at 1 m/s.
const char* kScene = R"({"format": "stplan-scenario/1", "name": "pixels",
  "workspace": {"min": [0, 0], "max": [10, 10]},
  "robot": {"start": [1, 1], "goal": [9, 1], "vmax": 1},
  "obstacles": [
    {"id": "A", "shape": {"type": "box", "center": [3, 7], "half_extents": [1.5, 1.5]}},
    {"id": "B", "shape": {"type": "polygon", "vertices": [[5, 2], [8, 2.5], [6, 5]]},
     "motion": [{"duration": 2, "velocity": [1, 0]}]}]})";

const Rgba kWhite{255, 255, 255, 255};
const Rgba kRobot{200, 20, 20, 255};

class RenderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { renderer_ = new render::Renderer(); }
  static void TearDownTestSuite() {
    delete renderer_;
    renderer_ = nullptr;
  }

  planner::Scenario scenario_ = io::parseScenario(kScene);
  std::vector<render::RobotTrack> robots() const {
    render::RobotTrack r;
    r.trajectory = traj({{0, 1, 1}, {8, 9, 1}});
    r.color = kRobot;
    return {r};
  }
  Rgba pixelAt(const Image& img, const render::PlotMapping& m, double x, double y) const {
    return img.at(static_cast<int>(std::floor(m.xPixel(x))), static_cast<int>(std::floor(m.yPixel(y))));
  }
  static render::Renderer* renderer_;
};
render::Renderer* RenderTest::renderer_ = nullptr;

TEST_F(RenderTest, ImageHasTheRequestedSizeAndIsOpaque) {
  const Image img = renderer_->render(scenario_, robots(), 0.0, {320, 240});
  EXPECT_EQ(img.width, 320);
  EXPECT_EQ(img.height, 240);
  EXPECT_EQ(img.pixels.size(), 320u * 240u * 4u);
  EXPECT_TRUE(img.opaque());
  EXPECT_THROW(renderer_->render(scenario_, robots(), 0.0, {8, 8}), std::invalid_argument);
  EXPECT_THROW(renderer_->render(scenario_, robots(), -1.0, {100, 100}), std::invalid_argument);
}

TEST_F(RenderTest, BackgroundObstacleAndRobotColours) {
  render::FrameStyle style;
  style.obstacle_labels = false;
  const render::Size size{400, 400};
  const Image img = renderer_->render(scenario_, robots(), 0.0, size, style);
  const render::PlotMapping m = renderer_->plotMapping(scenario_, size, style);
  // Empty workspace, away from the grid lines at whole metres.
  EXPECT_EQ(pixelAt(img, m, 8.5, 8.5), kWhite) << render::toHex(pixelAt(img, m, 8.5, 8.5));
  EXPECT_EQ(pixelAt(img, m, 0.5, 5.5), kWhite);
  // Obstacles in their own colours, and distinct.
  EXPECT_EQ(pixelAt(img, m, 3.1, 7.1), render::obstacleColor(0));
  EXPECT_EQ(pixelAt(img, m, 6.3, 3.1), render::obstacleColor(1));
  EXPECT_NE(render::obstacleColor(0), render::obstacleColor(1));
  // The robot's dot at its start.
  EXPECT_EQ(pixelAt(img, m, 1.0, 1.0), kRobot);
}

TEST_F(RenderTest, ObstaclesAndRobotsMoveWithTime) {
  render::FrameStyle style;
  style.obstacle_labels = false;
  const render::Size size{400, 400};
  const render::PlotMapping m = renderer_->plotMapping(scenario_, size, style);
  const Image img = renderer_->render(scenario_, robots(), 4.0, size, style);
  // B moved 2 m right in [0, 2] s and rests; its old left corner is empty.
  EXPECT_EQ(pixelAt(img, m, 8.3, 3.1), render::obstacleColor(1));
  EXPECT_EQ(pixelAt(img, m, 5.6, 2.6), kWhite);
  // The robot is at x = 5 at t = 4 and its trail runs back to the start.
  EXPECT_EQ(pixelAt(img, m, 5.0, 1.0), kRobot);
  const Rgba trail = pixelAt(img, m, 3.0, 1.0);  // a thin line: partly covered, so reddish
  EXPECT_TRUE(trail.r > 150 && trail.g < 150 && trail.b < 150) << render::toHex(trail);
  EXPECT_EQ(pixelAt(img, m, 7.0, 1.0), kWhite);
  EXPECT_EQ(pixelAt(img, m, 3.0, 1.3), kWhite);
}

int differingPixels(const Image& a, const Image& b, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) n += a.at(x, y) != b.at(x, y);
  }
  return n;
}

TEST_F(RenderTest, LabelsAndTitleAreDrawn) {
  render::FrameStyle plain;
  plain.obstacle_labels = false;
  plain.show_title = false;
  render::FrameStyle labelled;
  const render::Size size{400, 400};
  const Image a = renderer_->render(scenario_, robots(), 0.0, size, plain);
  const Image b = renderer_->render(scenario_, robots(), 0.0, size, labelled);
  // Label "A" at the centre of A (3, 7): pixels change only near it.
  const render::PlotMapping m = renderer_->plotMapping(scenario_, size, labelled);
  const int cx = static_cast<int>(m.xPixel(3)), cy = static_cast<int>(m.yPixel(7));
  const int near = differingPixels(a, b, cx - 12, cy - 12, cx + 12, cy + 12);
  EXPECT_GT(near, 10);
  EXPECT_LT(near, 24 * 24);
  // The title band ("t = 0.0 s") at the top.
  EXPECT_GT(differingPixels(a, b, 100, 0, 300, static_cast<int>(m.yPixel(10)) - 2), 60);
  // A different title draws different pixels.
  render::FrameStyle other = labelled;
  other.title = "t = 9.9 s";
  const Image c = renderer_->render(scenario_, robots(), 0.0, size, other);
  EXPECT_GT(differingPixels(b, c, 100, 0, 300, static_cast<int>(m.yPixel(10)) - 2), 20);
}

/// Pixels in the box that are none of the given exact colours: blends that
/// only partial coverage (anti-aliasing) produces.
int intermediatePixels(const Image& img, int x0, int y0, int x1, int y1, std::initializer_list<Rgba> exact) {
  int n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      bool plain = false;
      for (const Rgba& c : exact) plain = plain || img.at(x, y) == c;
      n += !plain;
    }
  }
  return n;
}

TEST_F(RenderTest, EdgesAreAntiAliased) {
  render::FrameStyle style;
  style.obstacle_labels = false;
  const render::Size size{400, 400};
  const render::PlotMapping m = renderer_->plotMapping(scenario_, size, style);
  // B's slanted edge from (8, 2.5) to (6, 5) crosses this box; nothing else
  // does (the grid lines at 400 px are every 2 m).
  const int x0 = static_cast<int>(m.xPixel(7.1)), x1 = static_cast<int>(m.xPixel(7.9));
  const int y0 = static_cast<int>(m.yPixel(3.6)), y1 = static_cast<int>(m.yPixel(2.7));
  const Rgba fill = render::obstacleColor(1);
  // The outline colour is not known here: count pixels that are neither
  // fill nor white and not the single darkest colour of the box.
  auto count = [&](const Image& img) {
    Rgba darkest = kWhite;
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        const Rgba c = img.at(x, y);
        if (c.r + c.g + c.b < darkest.r + darkest.g + darkest.b) darkest = c;
      }
    }
    return intermediatePixels(img, x0, y0, x1, y1, {kWhite, fill, darkest});
  };
  const Image smooth = renderer_->render(scenario_, robots(), 0.0, size, style);
  EXPECT_GE(renderer_->samples(), 2);
  EXPECT_GT(count(smooth), 20) << "MSAA produced no intermediate colours on a slanted edge";
  render::RendererOptions no_aa;
  no_aa.samples = 1;
  render::Renderer aliased(no_aa);
  EXPECT_EQ(aliased.samples(), 1);
  EXPECT_EQ(count(aliased.render(scenario_, robots(), 0.0, size, style)), 0);
}

TEST_F(RenderTest, RenderingIsByteIdentical) {
  render::FrameStyle style;
  style.legend = true;
  const Image a = renderer_->render(scenario_, robots(), 2.5, {300, 300}, style);
  const Image b = renderer_->render(scenario_, robots(), 2.5, {300, 300}, style);
  EXPECT_EQ(a.pixels, b.pixels);
  render::Renderer fresh;
  const Image c = fresh.render(scenario_, robots(), 2.5, {300, 300}, style);
  EXPECT_EQ(a.pixels, c.pixels);
  EXPECT_EQ(render::encodePng(a), render::encodePng(c));
  // And a different time is a different picture.
  EXPECT_NE(a.pixels, renderer_->render(scenario_, robots(), 3.5, {300, 300}, style).pixels);
}

TEST_F(RenderTest, DiscRobotShowsItsExtent) {
  std::vector<render::RobotTrack> r = robots();
  r[0].radius_m = 0.8;
  render::FrameStyle style;
  const render::Size size{400, 400};
  const render::PlotMapping m = renderer_->plotMapping(scenario_, size, style);
  const Image img = renderer_->render(scenario_, r, 0.0, size, style);
  EXPECT_NE(pixelAt(img, m, 1.0, 1.6), kWhite);  // inside the disc, outside a point marker
  EXPECT_EQ(pixelAt(img, m, 1.0, 2.1), kWhite);
}

TEST_F(RenderTest, TimeLabels) {
  EXPECT_EQ(render::timeLabel(2.0), "t = 2.0 s");
  EXPECT_EQ(render::timeLabel(0.0), "t = 0.0 s");
  EXPECT_EQ(render::timeLabel(2.25), "t = 2.25 s");
  EXPECT_EQ(render::timeLabel(1.0 / 3.0), "t = 0.333 s");
}

TEST(Render3D, DepthTestingHidesTheFarBox) {
  // The camera looks from (+x, -y, +z); box 0 sits towards it, box 1 behind
  // and larger, drawn later: without depth testing it would paint over box 0.
  const char* json = R"({"format": "stplan-scenario/1", "name": "depth",
    "workspace": {"min": [0, 0, 0], "max": [10, 10, 10]},
    "robot": {"start": [1, 1, 1], "goal": [9, 9, 9], "vmax": 1},
    "obstacles": [
      {"id": "N", "shape": {"type": "box", "center": [5.95, 3.48, 5.88], "half_extents": [1, 1, 1]}},
      {"id": "F", "shape": {"type": "box", "center": [3.8, 6.9, 3.9], "half_extents": [1.6, 1.6, 1.6]}}]})";
  const planner::Scenario both = io::parseScenario(json);
  planner::Scenario alone = both;
  alone.obstacles.pop_back();
  render::Renderer r;
  render::FrameStyle style;
  style.obstacle_labels = false;
  auto blueish = [](const Image& img) {
    int n = 0;
    for (int y = 0; y < img.height; ++y) {
      for (int x = 0; x < img.width; ++x) n += img.at(x, y).b - img.at(x, y).r > 40;
    }
    return n;
  };
  auto orange = [](const Image& img) {
    int n = 0;
    for (int y = 0; y < img.height; ++y) {
      for (int x = 0; x < img.width; ++x) n += img.at(x, y).r - img.at(x, y).b > 80;
    }
    return n;
  };
  const Image a = r.render(alone, {}, 0.0, {300, 300}, style);
  const Image b = r.render(both, {}, 0.0, {300, 300}, style);
  ASSERT_GT(blueish(a), 500);
  EXPECT_GT(orange(b), 500);
  EXPECT_GE(blueish(b), blueish(a) * 97 / 100);
  EXPECT_EQ(b.pixels, r.render(both, {}, 0.0, {300, 300}, style).pixels);
  EXPECT_THROW(r.plotMapping(both, {300, 300}), std::invalid_argument);
}

}  // namespace
}  // namespace stplan::test
