// Observation coverage with a head behaviour in the loop (thesis 7.4, tables 7.6 and 7.7) and the
// inhibition-of-return comparison (7.5, figure 7.5): world → percepts → the deployed
// pipeline::RobotPipeline (MappingStage, then GazeStage with active gaze or a fixed head
// behaviour) → head angles → world, as the services chain it, sampling every 500 ms the
// ball model's validity, the share of the soccer field observed and of the robot's front (a 120°
// cone of 1 m) observed, where a cell counts as observed while its ObstacleGridMap value differs
// from the default 0.5 (7.4). It records the head's path for the staring measure, and can time
// every component of a frame (7.1, table 7.3, figure 7.1).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <span>
#include <vector>

#include "eval/map_audit.hpp"
#include "eval/octomap_comparison.hpp"
#include "gaze/active_gaze_control.hpp"
#include "grid/field_geometry.hpp"
#include "grid/mapping_parameters.hpp"
#include "grid/maps.hpp"
#include "world/scenario.hpp"
#include "world/world.hpp"

namespace eval {

struct Coverage {
  double ballValidity = 0.0;   // [0, 1]
  double fieldObserved = 0.0;  // [0, 1]
  double frontObserved = 0.0;  // [0, 1]
};

// Whether a cell counts as observed (7.4): its value differs from the default 0.5.
inline bool observedCell(float value) {
  return std::abs(value - grid::kUnknown) > 1e-6F;
}

// Share of cells observed: every cell of the field, and the cells within 1 m and ±60° of the
// robot's true pose (the cone 7.4 names). Ball validity is left 0.
template <grid::GridCell Cell>
Coverage observed(const grid::GridMap<Cell>& map, const grid::FieldGeometry& field,
                  const grid::Pose2& truth) {
  const Eigen::Isometry2d robotTworld = truth.transform().inverse();
  int fieldCells = 0;
  int fieldSeen = 0;
  int frontCells = 0;
  int frontSeen = 0;
  for (int y = 0; y < map.sizeY(); ++y) {
    for (int x = 0; x < map.sizeX(); ++x) {
      const Eigen::Vector2d w = map.cellCentreToWorld({x, y});
      const bool seen = observedCell(map.cell(x, y).getValue());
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

// One frame's time per component (ms), measured with a steady clock.
struct FrameTiming {
  double time = 0.0;       // s, world time of the frame
  double obstacle = 0.0;   // ObstacleGridMap: sensor model and aging (6.1.6, 6.2)
  double occupancy = 0.0;  // OccupancyGridMap composition (6.2)
  double gaze = 0.0;       // EntropyGridMap, particles, FOVE and the choice (6.3)
};

struct RunOptions {
  gaze::HeadBehavior behavior = gaze::HeadBehavior::ActiveGaze;
  gaze::GazeParameters parameters;
  grid::MappingParameters mapping;  // of the ObstacleMapModeling (table 6.1)
  double duration = 60.0;           // s
  double sampleInterval = 0.5;      // s (7.4)
  std::uint64_t seed = 0;           // 0: the scenario's
  std::size_t robot = 0;            // index of the robot that runs the behaviour
  bool timing = false;              // fill RunResult::timings
  bool recordRays = false;          // fill RunResult::rays
};

struct RunResult {
  Coverage mean;  // over the 500 ms samples
  int samples = 0;
  std::vector<double> pan;   // head pan of every frame (rad), for the staring measure
  std::vector<double> tilt;  // head tilt of every frame (rad)
  int targets = 0;           // targets active gaze chose
  double activeShare = 0.0;  // share of frames that ran active gaze (not a fallback)
  std::vector<FrameTiming> timings;
  std::vector<RayFrame> rays;  // the beams the sensor model drew, frame by frame
  // Missed obstacles in the OccupancyGridMap at the 500 ms samples, and the sensor model's
  // refusals of true base points (map_audit.hpp).
  MissedSummary missed;
  FilterAudit filters;
};

RunResult runScenario(const world::Scenario& scenario, const RunOptions& options);

// The staring measure of 7.5: the largest share of frames in which the head pointed within ±10°
// of one direction (a 20° window slid over the pan range). 1 means the head never moved beyond
// 20°; a full sweep over the ±1.9 rad neck spends about 20/218 ≈ 0.1 in any window.
double staringShare(std::span<const double> pan, double window = 20.0 * std::numbers::pi / 180.0);

// Entropy (bits) of the histogram of head pan in 10° bins: how evenly the gaze spreads over
// directions (0: one bin; log2(22) = 4.46 for the ±1.9 rad range spread evenly).
double panEntropy(std::span<const double> pan);

}  // namespace eval
