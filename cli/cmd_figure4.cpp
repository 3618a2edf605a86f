// stplan figure4 [-o out/figure4] [--scenario FILE]: the paper's main result.
// Plans scenarios/figure4.json for robot speeds 1.5, 1.0 and 0.5 m/s,
// validates each plan with the exact checker and the Box2D replay, and draws
// Figure 4 of Shih, Lee & Gruver (1990) with a video of the motion.
// SIGINT/SIGTERM stop it between units of work (exit 130/143); the files
// written by then are complete.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "commands.h"
#include "frame_progress.h"
#include "option_checks.h"
#include "stop_signals.h"
#include "stplan/io/io.h"
#include "stplan/planner/checker.h"
#include "stplan/planner/planner.h"
#include "stplan/figure4/figure.h"
#include "stplan/render/png.h"
#include "stplan/render/video.h"
#include "stplan/sim/replay.h"
#include "stplan/sim/report_json.h"
#include "stplan/sim/verification.h"

namespace stplan::cli {
namespace {

struct Run {
  double vmax = 0;
  double paper_duration_s = 0;
  planner::Scenario effective;  ///< the scenario with this speed limit
  planner::Plan plan;
  planner::CheckReport check;
  std::optional<sim::ReplayReport> replay;
};

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string speedTag(double v) { return "v" + fixed(v, 1); }

std::string pad(const std::string& s, std::size_t width) { return s.size() >= width ? s + " " : s + std::string(width - s.size(), ' '); }

void printTable(const std::vector<Run>& runs) {
  const std::size_t w[] = {11, 17, 8, 16, 16, 0};
  std::cout << pad("speed", w[0]) << pad("planned duration", w[1]) << pad("paper", w[2]) << pad("collision-free", w[3])
            << pad("min clearance", w[4]) << "Box2D replay\n";
  for (const Run& r : runs) {
    const bool solved = r.plan.status == planner::PlanStatus::kSolved;
    std::string replay = "-";
    if (r.replay) {
      replay = r.replay->collision_free ? "collision-free" : std::to_string(r.replay->contacts.size()) + " contact(s)";
      if (!r.replay->valid && r.replay->collision_free) replay += ", invalid";
      replay += " (min clearance " + fixed(r.replay->min_clearance, 3) + " m)";
    }
    std::cout << pad(fixed(r.vmax, 1) + " m/s", w[0])
              << pad(solved ? fixed(r.plan.arrivalTime(), 2) + " s" : planner::toString(r.plan.status), w[1])
              << pad(fixed(r.paper_duration_s, 0) + " s", w[2])
              << pad(solved ? (r.check.collision_free ? "yes" : "NO") : "-", w[3])
              << pad(solved ? fixed(r.check.min_clearance, 3) + " m" : "-", w[4]) << replay << "\n";
  }
}

std::string captionNotes(const std::vector<Run>& runs) {
  std::string durations, paper;
  bool all_valid = true;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string sep = i == 0 ? "" : i + 1 == runs.size() ? " and " : ", ";
    const bool solved = runs[i].plan.status == planner::PlanStatus::kSolved;
    durations += sep + (solved ? fixed(runs[i].plan.arrivalTime(), 1) + " s" : "no plan");
    paper += sep + fixed(runs[i].paper_duration_s, 0);
    all_valid = all_valid && solved && runs[i].check.valid && (!runs[i].replay || runs[i].replay->valid);
  }
  return "Reproduced by stplan: planned durations " + durations + " (paper: " + paper + " s); " +
         (all_valid ? "every plan is collision-free by the exact checker and the Box2D replay."
                    : "not every plan passed validation (see the reports).");
}

}  // namespace

Action addFigure4Command(CLI::App& app) {
  struct Args {
    std::string output = "out/figure4";
    std::string scenario = std::string(STPLAN_SOURCE_DIR) + "/scenarios/figure4.json";
    bool frames = false;
    int fps = 25, panel_px = 520, video_px = 640;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "figure4",
      "Reproduce Figure 4 of the paper: plan, validate, draw the figure and a video "
      "(exit 0 all valid, 2 a speed has no plan, 3 a plan failed validation)");
  sub->add_option("-o,--output", args->output, "output folder")->capture_default_str();
  sub->add_option("--scenario", args->scenario, "the Figure 4 scenario")->capture_default_str();
  sub->add_flag("--frames", args->frames, "write the motion as a PNG sequence instead of figure4.mp4");
  sub->add_option("--fps", args->fps, "frames per second of the motion")
      ->capture_default_str()
      ->check(integerIn(1, 240));
  sub->add_option("--panel-size", args->panel_px, "side of one figure panel, px")
      ->capture_default_str()
      ->check(integerIn(200, 2000));
  sub->add_option("--video-size", args->video_px, "side of a video frame, px (even)")
      ->capture_default_str()
      ->check(integerIn(64, 4096));
  return [args] {
    const auto start = std::chrono::steady_clock::now();
    if (args->video_px % 2) {
      throw io::InputError("--video-size: must be even (H.264), not " + std::to_string(args->video_px));
    }
    const planner::Scenario scenario = io::readScenarioFile(args->scenario);
    if (scenario.dim() != 2) throw io::InputError(args->scenario + ": Figure 4 is a 2D scenario");

    StopSignals signals;
    std::vector<Run> runs;
    for (auto [vmax, paper] : {std::pair{1.5, 4.0}, {1.0, 7.0}, {0.5, 14.0}}) {
      if (stopRequested()) break;
      Run r;
      r.vmax = vmax;
      r.paper_duration_s = paper;
      planner::PlannerOptions options;
      options.vmax = vmax;
      options.time_limit_s = 2.5;  // three plans and the drawing fit in the 10 s budget
      options.should_stop = stopRequested;
      r.plan = planner::plan(scenario, options);
      r.effective = planner::applyOverrides(scenario, options);
      if (r.plan.status == planner::PlanStatus::kSolved) {
        sim::VerifyOptions verify;
        verify.replay.should_stop = stopRequested;
        sim::Verification v = sim::verifyTrajectory(r.effective, r.plan.trajectory, verify);
        if (!v.replay_error.empty()) throw std::runtime_error("Box2D replay: " + v.replay_error);
        r.check = std::move(v.exact);
        r.replay = std::move(v.replay);
      }
      runs.push_back(std::move(r));
    }
    // A plan or replay cut short by the stop is no result: write nothing.
    if (stopRequested()) return reportStop("figure4", "no files written (it was still planning)");

    const auto planned = std::chrono::steady_clock::now();
    const std::filesystem::path dir(args->output);
    std::vector<figure4::Robot> robots;
    for (const Run& r : runs) {
      const std::string tag = speedTag(r.vmax);
      io::writeFileAtomic((dir / ("plan_" + tag + ".json")).string(), io::planToJson(r.plan));
      if (r.plan.status == planner::PlanStatus::kSolved) {
        io::writeFileAtomic((dir / ("check_" + tag + ".json")).string(), io::checkReportToJson(r.effective, r.check));
        io::writeFileAtomic((dir / ("replay_" + tag + ".json")).string(),
                            sim::replayReportToJson(r.effective, *r.replay));
      }
      robots.push_back({r.vmax, r.plan.trajectory});
    }

    render::Renderer renderer;
    const std::vector<render::RobotTrack> tracks = figure4::tracks(robots);
    figure4::Options options;
    options.panel_px = args->panel_px;
    options.notes = captionNotes(runs);
    const figure4::Images images = figure4::renderFigure(renderer, scenario, tracks, options);
    if (stopRequested()) return reportStop("figure4", "wrote the plans and reports, not the figure");
    for (std::size_t i = 0; i < images.panels.size(); ++i) {
      render::writePng((dir / ("panel_" + images.panel_names[i] + ".png")).string(), images.panels[i]);
    }
    render::writePng((dir / "figure4.png").string(), images.figure);

    const auto drawn = std::chrono::steady_clock::now();
    const bool video = !args->frames && !render::findProgram("ffmpeg").empty();
    const std::string video_path = video ? (dir / "figure4.mp4").string() : "";
    const std::string frames_dir = video ? "" : (dir / "frames").string();
    const double end = std::max(render::motionEndTime(tracks), 1.0);
    int n = 0;
    const std::vector<double> times = render::frameTimes(end, args->fps);
    FrameProgress progress(static_cast<long>(times.size()), video ? video_path : frames_dir);
    long done = 0;
    // writeMotion polls this before each frame: the frames done so far.
    auto poll = [&] {
      progress.update(done++);
      return stopRequested();
    };
    try {
      n = render::writeMotion(
          times,
          [&](double t) {
            return render::renderMotionFrame(renderer, scenario, tracks, t, {args->video_px, args->video_px});
          },
          video_path, frames_dir, {.fps = args->fps}, poll);
    } catch (const std::exception&) {
      // A SIGTERM sent to the whole process group ends ffmpeg too, which
      // then refuses frames: that is the stop.
      if (!stopRequested()) throw;
    }
    if (!stopRequested()) progress.finish(n);
    if (stopRequested()) {
      const std::string motion = video ? ", not figure4.mp4" : " and " + std::to_string(n) + " motion frames";
      return reportStop("figure4", "wrote the plans, reports and figure" + motion);
    }

    printTable(runs);
    std::cout << "\nwrote " << (dir / "figure4.png").string() << ", panel_a.png ... panel_"
              << images.panel_names.back() << ".png, the plans (plan_*.json), the reports (check_*.json, "
              << "replay_*.json) and ";
    if (video) {
      std::cout << video_path << " (" << n << " frames, " << args->fps << " fps)\n";
    } else {
      std::cout << n << " frames into " << frames_dir
                << (args->frames ? "\n" : " (ffmpeg is not installed, so no figure4.mp4)\n");
    }
    const auto now = std::chrono::steady_clock::now();
    auto seconds = [](auto a, auto b) { return fixed(std::chrono::duration<double>(b - a).count(), 1) + " s"; };
    std::cout << "done in " << seconds(start, now) << " (planning and validation " << seconds(start, planned)
              << ", figure " << seconds(planned, drawn) << ", motion " << seconds(drawn, now) << ")\n";

    if (stopRequested()) return reportStop("figure4", "every file was written");
    bool solved = true, valid = true;
    for (const Run& r : runs) {
      solved = solved && r.plan.status == planner::PlanStatus::kSolved;
      valid = valid && (r.plan.status != planner::PlanStatus::kSolved || (r.check.valid && r.replay->valid));
    }
    return !solved ? kExitNoPlan : !valid ? kExitInvalid : kExitOk;
  };
}

}  // namespace stplan::cli
