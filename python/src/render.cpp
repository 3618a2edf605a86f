// render(): one frame as a NumPy (H, W, 3) uint8 array, drawn exactly as
// `stplan render --times` draws its PNGs; render_video(): the motion as an
// H.264 video and/or PNG frames, as `stplan render --video/--frames`.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstring>

#include "bindings.h"
#include "interrupt.h"
#include "native.h"
#include "stplan/io/io.h"
#include "stplan/render/motion.h"
#include "stplan/render/plan_tracks.h"
#include "stplan/render/renderer.h"
#include "stplan/render/video.h"

namespace stplan::python {

namespace py = pybind11;

namespace {

constexpr int kMinSize = 16, kMaxSize = 4096;

/// One track per plan, as `stplan render` makes them (an unsolved plan draws nothing).
std::vector<render::RobotTrack> tracksOf(const planner::Scenario& scenario, const std::vector<const NativePlan*>& plans,
                                         const std::vector<std::string>& labels) {
  if (labels.size() != plans.size()) throw io::InputError("labels: need one per plan");
  std::vector<render::RobotTrack> tracks;
  for (std::size_t i = 0; i < plans.size(); ++i) {
    if (plans[i]->dim != scenario.dim()) throw io::InputError("plans[" + std::to_string(i) + "]: not of the scenario's dimension");
    render::RobotTrack track;
    track.label = labels[i];
    track.color = render::planColor(i);
    track.radius_m = scenario.robot.radius;
    if (plans[i]->plan.status == planner::PlanStatus::kSolved) track.trajectory = plans[i]->plan.trajectory;
    tracks.push_back(std::move(track));
  }
  return tracks;
}

void checkSize(int size) {
  if (size < kMinSize || size > kMaxSize) {
    throw io::InputError("size: must be between " + std::to_string(kMinSize) + " and " + std::to_string(kMaxSize) +
                         " px, not " + std::to_string(size));
  }
}

/// The RGB channels of an opaque frame (what the CLI's PNG holds).
py::array_t<std::uint8_t> rgbArray(const render::Image& image) {
  py::array_t<std::uint8_t> out({image.height, image.width, 3});
  std::uint8_t* dst = out.mutable_data();
  const std::size_t n = static_cast<std::size_t>(image.width) * image.height;
  for (std::size_t i = 0; i < n; ++i) std::memcpy(dst + 3 * i, image.pixels.data() + 4 * i, 3);
  return out;
}

py::array_t<std::uint8_t> renderFrame(const planner::Scenario& scenario, const std::vector<const NativePlan*>& plans,
                                      const std::vector<std::string>& labels, double t, int size) {
  checkSize(size);
  if (!std::isfinite(t) || t < 0) throw io::InputError("t: must be finite and >= 0, not " + std::to_string(t));
  const std::vector<render::RobotTrack> tracks = tracksOf(scenario, plans, labels);
  render::Image image;
  {
    py::gil_scoped_release release;
    render::Renderer renderer;
    render::FrameStyle style;
    style.legend = !tracks.empty();
    image = renderer.render(scenario, tracks, t, {size, size}, style);
  }
  return rgbArray(image);
}

int renderVideo(const planner::Scenario& scenario, const std::vector<const NativePlan*>& plans,
                const std::vector<std::string>& labels, const std::string& video, const std::string& frames, int fps,
                std::optional<double> end, int size) {
  if (video.empty() && frames.empty()) throw io::InputError("path: give a video file, a frames folder or both");
  checkSize(size);
  if (!video.empty() && size % 2) throw io::InputError("size: must be even for a video");
  if (fps < 1 || fps > 240) throw io::InputError("fps: must be between 1 and 240");
  if (end && (!std::isfinite(*end) || *end < 0)) throw io::InputError("end: must be >= 0");
  if (!video.empty() && render::findProgram("ffmpeg").empty()) {
    throw io::InputError("path: ffmpeg is not installed (not found on PATH); install it or give frames_dir");
  }
  const std::vector<render::RobotTrack> tracks = tracksOf(scenario, plans, labels);
  Interrupt interrupt;
  int n = 0;
  {
    py::gil_scoped_release release;
    render::Renderer renderer;
    const double until = end ? *end : render::defaultMotionEnd(scenario, tracks);
    n = render::writeMotion(
        render::frameTimes(until, fps),
        [&](double t) { return render::renderMotionFrame(renderer, scenario, tracks, t, {size, size}); }, video, frames,
        {.fps = fps}, interrupt.poller());
  }
  interrupt.rethrow();
  return n;
}

}  // namespace

void bindRender(py::module_& m) {
  m.def("render", &renderFrame, py::arg("scenario"), py::arg("plans"), py::arg("labels"), py::arg("t"), py::arg("size"));
  m.def("render_video", &renderVideo, py::arg("scenario"), py::arg("plans"), py::arg("labels"), py::arg("video"),
        py::arg("frames"), py::arg("fps"), py::arg("end"), py::arg("size"));
}

}  // namespace stplan::python
