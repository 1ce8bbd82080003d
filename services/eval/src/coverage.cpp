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

bool ballObservable(const world::Scenario& scenario, std::uint64_t seed) {
  const world::World w(scenario, seed);
  const world::RobotInfo& info = w.robot(0);
  const world::WorldObject& self = w.objects()[static_cast<std::size_t>(info.object)];
  const Eigen::Vector2d eye = self.footprint.centre;
  const Eigen::Vector2d ball = w.ball().position;
  const Eigen::Vector2d toBall = ball - eye;
  const double heading = scenario.robots.front().placement.heading;
  const double bearing =
      std::remainder(std::atan2(toBall.y(), toBall.x()) - heading, 2.0 * std::numbers::pi);
  if (std::abs(bearing) > std::numbers::pi / 2.0) {
    return false;
  }
  const double ballRadius = scenario.parameters.ball.radius;
  for (const world::WorldObject& o : w.objects()) {
    if (!o.obstacle || o.id == info.object || o.kind == world::ObjectKind::Robot) {
      continue;
    }
    // Closest approach of the line of sight to the footprint, sampled along it.
    for (int k = 1; k < 100; ++k) {
      const Eigen::Vector2d p = eye + toBall * (k / 100.0);
      if (o.footprint.contact(p).distance < ballRadius + 0.1) {
        return false;
      }
    }
  }
  return true;
}

std::vector<std::uint64_t> pickSeeds(const world::Scenario& scenario, int count,
                                     const std::function<bool(std::uint64_t)>& accept) {
  std::vector<std::uint64_t> seeds;
  std::uint64_t candidate = scenario.seed;
  std::uint64_t next = 1;
  // 1000 candidates are far more than any filter of ours refuses; the loop ends either way.
  for (int tries = 0; static_cast<int>(seeds.size()) < count && tries < 1000; ++tries) {
    const bool duplicate = std::find(seeds.begin(), seeds.end(), candidate) != seeds.end();
    if (!duplicate && (!accept || accept(candidate))) {
      seeds.push_back(candidate);
    }
    candidate = next++;
  }
  return seeds;
}

}  // namespace eval
