// Runs a head behaviour on the simulated world with the mapping pipeline in the loop (thesis 7.4,
// 7.5): world → percepts → ObstacleMapModeling → ActiveGazeControl → head command → world, and
// samples what 7.4 measures every 500 ms: the ball model's validity, the share of the soccer
// field observed and of the robot's front (a 120° cone of 1 m) observed, where a cell counts as
// observed while its ObstacleGridMap value differs from the default 0.5 (7.4). It also records
// the head's direction every frame for the staring measure of 7.5.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "gaze/active_gaze_control.hpp"
#include "grid/obstacle_map_modeling.hpp"
#include "world/scenario.hpp"
#include "world/world.hpp"

namespace gaze::test {

struct Coverage {
  double ballValidity = 0.0;   // [0, 1]
  double fieldObserved = 0.0;  // [0, 1]
  double frontObserved = 0.0;  // [0, 1]
};

struct RunResult {
  Coverage mean;  // over the 500 ms samples
  int samples = 0;
  std::vector<double> pan;   // head pan of every frame (rad), for the staring measure
  int targets = 0;           // targets active gaze chose
  double activeShare = 0.0;  // share of frames that ran active gaze (not a fallback)
};

inline world::GazeCommand toWorld(const HeadCommand& c) {
  switch (c.kind) {
    case HeadCommand::Kind::Angles:
      return world::GazeCommand::headAngles(c.angles.pan, c.angles.tilt);
    case HeadCommand::Kind::RobotPoint:
      return world::GazeCommand::robotPoint(c.point);
    case HeadCommand::Kind::WorldPoint:
      return world::GazeCommand::worldPoint(c.point);
  }
  return world::GazeCommand::headAngles(c.angles.pan, c.angles.tilt);
}

// Share of cells observed: every cell of the field, and the cells within 1 m and ±60° of the
// robot's true pose (the cone 7.4 names).
inline Coverage observed(const grid::ObstacleGridMap& map, const grid::FieldGeometry& field,
                         const grid::Pose2& truth) {
  const Eigen::Isometry2d robotTworld = truth.transform().inverse();
  int fieldCells = 0;
  int fieldSeen = 0;
  int frontCells = 0;
  int frontSeen = 0;
  for (int y = 0; y < map.sizeY(); ++y) {
    for (int x = 0; x < map.sizeX(); ++x) {
      const Eigen::Vector2d w = map.cellCentreToWorld({x, y});
      const bool seen = std::abs(map.cell(x, y).getValue() - grid::kUnknown) > 1e-6F;
      if (field.insideField(w)) {
        ++fieldCells;
        fieldSeen += seen ? 1 : 0;
      }
      const Eigen::Vector2d r = robotTworld * w;
      if (r.norm() <= 1.0 && std::abs(std::atan2(r.y(), r.x())) <= std::numbers::pi / 3.0) {
        ++frontCells;
        frontSeen += seen ? 1 : 0;
      }
    }
  }
  Coverage c;
  c.fieldObserved = fieldCells > 0 ? static_cast<double>(fieldSeen) / fieldCells : 0.0;
  c.frontObserved = frontCells > 0 ? static_cast<double>(frontSeen) / frontCells : 0.0;
  return c;
}

struct RunOptions {
  HeadBehavior behavior = HeadBehavior::ActiveGaze;
  GazeParameters parameters;
  double duration = 60.0;       // s
  double sampleInterval = 0.5;  // s (7.4)
  std::uint64_t seed = 0;       // 0: the scenario's
};

inline RunResult runScenario(const world::Scenario& scenario, const RunOptions& options) {
  world::World w =
      options.seed != 0 ? world::World(scenario, options.seed) : world::World(scenario);
  grid::ObstacleMapModeling modeling(w.field(), w.camera());
  ActiveGazeControl control(modeling.obstacleMap(), w.camera(), options.parameters);
  control.request(options.behavior);
  RunResult result;
  Coverage sum;
  double nextSample = options.sampleInterval;
  int active = 0;
  int frames = 0;
  while (w.time() < options.duration) {
    w.step();
    const world::RobotFrame& f = w.frame(0);
    if (f.perceived) {
      modeling.update(f.camera, f.state);
    } else {
      modeling.update(f.state);
    }
    modeling.updateBall(f.ballModel);
    GazeInput in;
    in.time = w.time();
    in.obstacles = &modeling.obstacleMap();
    in.staticObjects = &modeling.staticObjects();
    in.dynamicObjects = &modeling.dynamicObjects();
    in.robot = f.state;
    in.ball = f.ballModel;
    in.head = f.camera.head;
    const GazeDecision& d = control.update(in);
    w.setGazeCommand(0, toWorld(d.target.command));
    result.pan.push_back(f.camera.head.pan);
    active += d.behavior == HeadBehavior::ActiveGaze ? 1 : 0;
    ++frames;
    if (w.time() + 1e-9 >= nextSample) {
      Coverage c = observed(modeling.obstacleMap(), w.field(), f.truth.pose);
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
  result.targets = static_cast<int>(control.decision().targetCount);
  result.activeShare = frames > 0 ? static_cast<double>(active) / frames : 0.0;
  return result;
}

// The staring measure of 7.5: the largest share of frames in which the head pointed within
// ±10° of one direction (a 20° window slid over the pan range). 1 means the head never moved
// beyond 20°; a full sweep over the ±1.9 rad neck spends about 20/218 ≈ 0.1 in any window.
inline double staringShare(const std::vector<double>& pan,
                           double window = 20.0 * std::numbers::pi / 180.0) {
  if (pan.empty()) {
    return 0.0;
  }
  std::vector<double> sorted = pan;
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

// Entropy (bits) of the histogram of head pan in 10° bins: how evenly the gaze spreads over
// directions (0: one bin; log2(22) = 4.46 for the ±1.9 rad range spread evenly).
inline double panEntropy(const std::vector<double>& pan) {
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

}  // namespace gaze::test
