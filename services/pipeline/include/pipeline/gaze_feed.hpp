// What the GazeStage needs from the MappingStage of the same frame besides the ObstacleGridMap
// (DESIGN.md: "the GazeStage reads what it needs from the MappingStage's outputs"): the pose
// estimate and head angles the frame was mapped with, the ball (predicted to the frame, 8.1),
// the objects of the DynamicMapObjectList that carry entropy (teammates, opponents; 6.3.1) and
// the team coverage. In one process it is handed over as it is; between the services it travels
// on gridgaze/gaze_feed beside gridgaze/obstacle_map.
#pragma once

#include <cstdint>
#include <vector>

#include "grid/map_object.hpp"
#include "grid/percepts.hpp"

namespace pipeline {

// An object of the robot's world model as the gaze sees it: its GUID (which also names its kind,
// grid::guidKind) and its model. The gaze gives it the entropy estimator of its kind.
struct MapObjectState {
  grid::Guid guid = 0;
  grid::MapObjectModel model;
};

// Where the feed's ball comes from: the robot's own ball model, or the team ball
// (team::TeamBall: the teammates' balls fused) because the own one was invalid.
enum class BallSource : std::uint8_t { Own, Team };

struct GazeFeed {
  double time = 0.0;       // s, the frame's source time (that of the ObstacleGridMap)
  grid::RobotState robot;  // the pose estimate the frame was mapped with
  grid::HeadState head;    // head angles read with the newest image
  grid::BallModel ball;    // the newest ball model, predicted to `time` when older
  BallSource ballSource = BallSource::Own;
  // Teammates and opponents, ordered by GUID (the DynamicMapObjectList's order).
  std::vector<MapObjectState> objects;
  // team::TeamCoverage::values() per cell of the ObstacleGridMap: the teammates' evidence as a
  // probability p_team in [0, 1] (0.5: none, or the own evidence has priority there), which the
  // gaze fuses with the own cell, H(σ(logit p_own + logit p_team)); empty while no teammate is
  // known or team-aware gaze is off.
  std::vector<float> teamCoverage;
};

// The kinds a GazeFeed carries objects of.
inline bool carriedToGaze(grid::MapObjectKind kind) {
  return kind == grid::MapObjectKind::Teammate || kind == grid::MapObjectKind::Opponent;
}

}  // namespace pipeline
