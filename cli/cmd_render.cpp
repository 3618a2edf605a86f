// stplan render SCENARIO [PLAN...] --times 0,1,2 [--size 800] -o DIR
//                                  [--video FILE.mp4 [--fps 30]] [--frames DIR]:
// headless pictures of a scenario and its plans (OSMesa). SIGINT/SIGTERM
// stop a motion between frames (exit 130/143): the frames written so far
// stay, an unfinished video is removed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <set>

#include "commands.h"
#include "frame_progress.h"
#include "option_checks.h"
#include "stop_signals.h"
#include "stplan/io/io.h"
#include "stplan/render/motion.h"
#include "stplan/render/plan_tracks.h"
#include "stplan/render/png.h"
#include "stplan/render/renderer.h"
#include "stplan/render/video.h"

namespace stplan::cli {
namespace {

constexpr int kMinSize = 16, kMaxSize = 4096;

std::string timeFileName(double t) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "t_%.3f.png", t);
  return buf;
}

}  // namespace

Action addRenderCommand(CLI::App& app) {
  struct Args {
    std::string scenario, output, video, frames;
    std::vector<std::string> plans;
    std::vector<double> times;
    int size = 800, fps = 30;
    std::optional<double> end;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand("render", "Draw a scenario and its plans as PNG frames or an H.264 video");
  sub->add_option("SCENARIO", args->scenario, "stplan-scenario/1 file")->required();
  sub->add_option("PLAN", args->plans, "stplan-plan/1 files, one robot each");
  sub->add_option("--times", args->times, "times to draw, s, e.g. 0,1,2 (one PNG each into -o DIR)")
      ->delimiter(',')
      ->check(nonNegativeNumber());
  sub->add_option("-o,--output", args->output, "folder for the --times PNGs");
  sub->add_option("--size", args->size, "frame width and height, px")
      ->capture_default_str()
      ->check(integerIn(kMinSize, kMaxSize));
  sub->add_option("--video", args->video, "write the motion as an H.264 .mp4 through ffmpeg");
  sub->add_option("--frames", args->frames, "write the motion as a PNG sequence into this folder");
  sub->add_option("--fps", args->fps, "frames per second of --video and --frames")
      ->capture_default_str()
      ->check(integerIn(1, 240));
  sub->add_option("--end", args->end, "end of --video and --frames, s (default: the latest arrival)")
      ->check(nonNegativeNumber());
  return [args] {
    // Every option is checked before anything is loaded or written.
    if (args->times.empty() && args->video.empty() && args->frames.empty()) {
      throw io::InputError("nothing to render: give --times with -o DIR, --video FILE or --frames DIR");
    }
    if (!args->times.empty() && args->output.empty()) throw io::InputError("-o: required with --times");
    if (args->times.empty() && !args->output.empty()) throw io::InputError("--times: required with -o");
    if (!args->video.empty() && args->size % 2) {
      throw io::InputError("--size: must be even for --video, not " + std::to_string(args->size));
    }
    std::set<std::string> names;
    for (double t : args->times) {
      if (!names.insert(timeFileName(t)).second) {
        throw io::InputError("--times: must not repeat a time, " + std::to_string(t) + " is given twice");
      }
    }
    if (!args->video.empty() && render::findProgram("ffmpeg").empty()) {
      throw io::InputError("--video: ffmpeg is not installed (not found on PATH); install it or use --frames DIR");
    }

    const planner::Scenario scenario = io::readScenarioFile(args->scenario);
    std::vector<render::RobotTrack> tracks;
    for (std::size_t i = 0; i < args->plans.size(); ++i) {
      const planner::Plan plan = io::readPlanFile(args->plans[i], scenario.dim());
      render::RobotTrack track;
      track.label = std::filesystem::path(args->plans[i]).stem().string();
      track.color = render::planColor(i);
      track.radius_m = scenario.robot.radius;
      if (plan.status == planner::PlanStatus::kSolved) {
        track.trajectory = plan.trajectory;
      } else {
        std::cout << "note: " << args->plans[i] << " is " << planner::toString(plan.status)
                  << ": no trajectory to draw\n";
      }
      tracks.push_back(std::move(track));
    }

    render::Renderer renderer;
    const render::Size size{args->size, args->size};
    render::FrameStyle style;
    style.legend = !tracks.empty();
    for (double t : args->times) {
      const std::string path = (std::filesystem::path(args->output) / timeFileName(t)).string();
      render::writePng(path, renderer.render(scenario, tracks, t, size, style));
      std::cout << "wrote " << path << " (" << render::timeLabel(t) << ")\n";
    }
    if (!args->video.empty() || !args->frames.empty()) {
      const double end = args->end ? *args->end : render::defaultMotionEnd(scenario, tracks);
      const std::vector<double> times = render::frameTimes(end, args->fps);
      FrameProgress progress(static_cast<long>(times.size()), args->video.empty() ? args->frames : args->video);
      StopSignals signals;
      long done = 0;
      // writeMotion polls this before each frame: the frames done so far.
      auto poll = [&] {
        progress.update(done++);
        return stopRequested();
      };
      const int n = render::writeMotion(
          times, [&](double t) { return render::renderMotionFrame(renderer, scenario, tracks, t, size); },
          args->video, args->frames, {.fps = args->fps}, poll);
      if (stopRequested()) {
        return reportStop("render", std::to_string(n) + " of " + std::to_string(times.size()) + " frames done" +
                                        (args->video.empty() ? "" : ", no video written"));
      }
      progress.finish(n);
      if (!args->video.empty()) std::cout << "wrote " << args->video << " (" << n << " frames, " << args->fps << " fps)\n";
      if (!args->frames.empty()) std::cout << "wrote " << n << " frames into " << args->frames << "\n";
    }
    return kExitOk;
  };
}

}  // namespace stplan::cli
