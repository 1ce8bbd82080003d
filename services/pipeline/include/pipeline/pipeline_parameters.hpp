// The parameters of one robot's pipeline stages: one struct per stage (DESIGN.md), from which
// every option struct the stage uses is derived. Each default is stated once, where it belongs:
// table 6.1 in grid::MappingParameters, table 6.2 in gaze::GazeParameters, team sharing (8.1) in
// team::TeamParameters, the camera in grid::CameraParameters, the field (table 2.1) in
// grid::FieldDimensions, and here only what the stages themselves decide.
#pragma once

#include <cstdint>
#include <string>

#include "gaze/gaze_parameters.hpp"
#include "gaze/head_behaviors.hpp"
#include "grid/camera_model.hpp"
#include "grid/field_geometry.hpp"
#include "grid/mapping_parameters.hpp"
#include "team/team_parameters.hpp"

namespace pipeline {

// Who runs the pipeline: the team and the robot's number in it.
struct RobotIdentity {
  std::uint16_t team = 1;
  std::uint16_t robot = 1;
};

// How a stage tells a restarted time base from a late sample and from a sample it should not
// believe (TimeBase, time_base.hpp, states the rule).
struct ClockParameters {
  // A frame this much older than the last one is not a late sample but, when its successors
  // agree, a new clock (here: gridgaze-world restarted). 1 s is 30 frames, far beyond reordering.
  double restartThreshold = 1.0;  // s
  // A frame this much newer than the last one is not the next frame (a robot that stood still
  // sends frames anyway: its pose estimate runs at the camera rate).
  double maxStep = 1.0;  // s
  // A new time base is taken once this many frames agree on it, over at least confirmTime of
  // arrival without a frame of the old one: a restarted perception is followed within 0.3 s.
  int confirmFrames = 3;
  double confirmTime = 0.3;  // s of the receiver's clock
};

struct MappingStageParameters {
  grid::MappingParameters mapping;  // table 6.1 (config/mapping.yaml, section "mapping")
  team::TeamParameters team;        // 8.1 (config/team.yaml)
  grid::CameraParameters camera;    // the robot's own camera model (6.1.6)
  grid::FieldDimensions field;      // table 2.1
  // Share the own map and fuse the teammates' (8.1); off: a robot on its own (--no-team).
  bool shareWithTeam = true;
  // OccupancyGridMap composition and publication (6.2): 2 Hz is what tools and teammates' pictures
  // need; the gaze works from the ObstacleGridMap every frame.
  double occupancyRate = 2.0;  // Hz
  // Opponents are searched every this many frames: 10 Hz is plenty for robots walking at 0.3 m/s
  // and keeps the copy of the map with the shares drawn in off most frames.
  int opponentTrackingInterval = 3;  // frames
  // The team coverage follows the shares' age, so it is recomputed this often (and with each new
  // share): its weights change by less than 4 % in 100 ms at max-teammodel-age 3 s.
  double coverageRefreshInterval = 0.1;  // s
  ClockParameters clock;
};

struct GazeStageParameters {
  gaze::GazeParameters gaze;                // table 6.2 (config/gaze.yaml)
  gaze::HeadBehaviorParameters behaviours;  // the fixed head motions of 4.4
  grid::CameraParameters camera;            // the same camera the mapping models
  grid::FieldDimensions field;              // table 2.1: the StaticMapObjectList's landmarks
  // EntropyGridMap publication for tools (issue 18): at the OccupancyGridMap's 2 Hz, what a person
  // watching the view can follow; the gaze itself decides on the map every frame.
  double entropyRate = 2.0;  // Hz
  ClockParameters clock;
};

// Loads the shipped YAML files into the parameters (all or nothing per file; throws
// grid::ParameterError naming every bad key). An empty path keeps the defaults of that part.
MappingStageParameters loadMappingStageParameters(const std::string& mappingYaml,
                                                  const std::string& teamYaml);
GazeStageParameters loadGazeStageParameters(const std::string& gazeYaml);

}  // namespace pipeline
