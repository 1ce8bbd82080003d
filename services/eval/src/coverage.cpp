#include "eval/coverage.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "eval/world_pipeline.hpp"
#include "pipeline/robot_pipeline.hpp"

namespace eval {

namespace {
using Clock = std::chrono::steady_clock;
double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}
}  // namespace

RunResult runScenario(const world::Scenario& scenario, const RunOptions& options) {
  world::World w =
      options.seed != 0 ? world::World(scenario, options.seed) : world::World(scenario);
  const std::size_t robot = options.robot;
  pipeline::MappingStageParameters mapping;
  mapping.mapping = options.mapping;
  mapping.shareWithTeam = false;
  pipeline::GazeStageParameters gaze;
  gaze.gaze = options.parameters;
  const world::RobotInfo& info = w.robot(robot);
  pipeline::RobotPipeline pipeline(
      mapping, gaze, {static_cast<std::uint16_t>(info.team), static_cast<std::uint16_t>(info.id)});
  pipeline.gaze().request(options.behavior);
  RunResult result;
  MissedObstacles missed(w, robot, options.mapping);
  Coverage sum;
  double nextSample = options.sampleInterval;
  int active = 0;
  int frames = 0;
  while (w.time() < options.duration) {
    w.step();
    const world::RobotFrame& f = w.frame(robot);
    FrameTiming timing;
    timing.time = w.time();
    // The chain of RobotPipeline::step, taken apart to time each stage (7.1).
    Clock::time_point start = Clock::now();
    pipeline::RobotStepOutputs out;
    out.mapping = pipeline.mapping().step(mappingInputsOf(f));
    if (options.timing) {
      timing.obstacle = millisecondsSince(start);
      start = Clock::now();
      // As ObstacleMapModeling composes it with every frame (6.2); the stage composes only when
      // the map is due, so the cost per frame is measured here.
      pipeline.mapping().composeOccupancyMap();
      timing.occupancy = millisecondsSince(start);
    }
    if (options.recordRays && out.mapping.frame.status == grid::FrameStatus::Updated) {
      RayFrame& rays = result.rays.emplace_back();
      rays.robot = f.state.pose.position();
      for (const grid::ScanlineDecision& s :
           pipeline.mapping().modeling().sensorModel().lastDecisions()) {
        if (s.beamDrawn) {
          rays.rays.push_back({s.beamStart, s.beamEnd, s.use == grid::PerceptUse::Obstacle});
        }
      }
    }
    start = Clock::now();
    if (const std::optional<pipeline::GazeInputs> in = pipeline::gazeInputsOf(out.mapping)) {
      out.gaze = pipeline.gaze().step(*in);
    }
    if (options.timing) {
      timing.gaze = millisecondsSince(start);
      result.timings.push_back(timing);
    }
    if (f.perceived && out.mapping.frame.status == grid::FrameStatus::Updated) {
      result.filters.add(pipeline.mapping().modeling().sensorModel().lastDecisions(),
                         f.truth.scanlines);
    }
    missed.frame(w);
    commandHead(w, robot, out);
    result.pan.push_back(f.camera.head.pan);
    result.tilt.push_back(f.camera.head.tilt);
    active += out.gaze && out.gaze->decision != nullptr &&
                      out.gaze->decision->behavior == gaze::HeadBehavior::ActiveGaze
                  ? 1
                  : 0;
    ++frames;
    if (w.time() + 1e-9 >= nextSample) {
      const Coverage c = observed(pipeline.mapping().obstacleMap(), w.field(), f.truth.pose);
      sum.ballValidity += f.ballModel.validity;
      sum.fieldObserved += c.fieldObserved;
      sum.frontObserved += c.frontObserved;
      missed.sample(pipeline.mapping().composeOccupancyMap(), w);
      ++result.samples;
      nextSample += options.sampleInterval;
    }
  }
  if (result.samples > 0) {
    result.mean.ballValidity = sum.ballValidity / result.samples;
    result.mean.fieldObserved = sum.fieldObserved / result.samples;
    result.mean.frontObserved = sum.frontObserved / result.samples;
  }
  const gaze::ActiveGazeControl* control = pipeline.gaze().control();
  result.targets = control != nullptr ? static_cast<int>(control->decision().targetCount) : 0;
  result.activeShare = frames > 0 ? static_cast<double>(active) / frames : 0.0;
  result.missed = missed.summary();
  return result;
}

double staringShare(std::span<const double> pan, double window) {
  if (pan.empty()) {
    return 0.0;
  }
  std::vector<double> sorted(pan.begin(), pan.end());
  std::sort(sorted.begin(), sorted.end());
  std::size_t best = 0;
  std::size_t j = 0;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    while (sorted[i] - sorted[j] > window) {
      ++j;
    }
    best = std::max(best, i - j + 1);
  }
  return static_cast<double>(best) / static_cast<double>(sorted.size());
}

double panEntropy(std::span<const double> pan) {
  constexpr double kBin = 10.0 * std::numbers::pi / 180.0;
  std::vector<int> bins(64, 0);
  for (const double p : pan) {
    const int b = std::clamp(static_cast<int>(std::floor((p + std::numbers::pi) / kBin)), 0, 63);
    ++bins[static_cast<std::size_t>(b)];
  }
  double h = 0.0;
  for (const int n : bins) {
    if (n > 0) {
      const double q = static_cast<double>(n) / static_cast<double>(pan.size());
      h -= q * std::log2(q);
    }
  }
  return h;
}

}  // namespace eval
