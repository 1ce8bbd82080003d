// GazeStage: step 5 of one robot's frame (DESIGN.md; thesis 6.3) without DDS. The frame's
// ObstacleGridMap and the MappingStage's GazeFeed go in; the gaze decision and the head angles to
// command come out. The StaticMapObjectList is the field's own (table 2.1); the dynamic objects
// (teammates, opponents) and the team coverage come from the feed, so that one team fusion per
// robot (the MappingStage's) serves both stages.
#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "gaze/active_gaze_control.hpp"
#include "grid/map_object.hpp"
#include "grid/maps.hpp"
#include "grid/parameter_table.hpp"
#include "pipeline/gaze_feed.hpp"
#include "pipeline/pipeline_parameters.hpp"
#include "pipeline/stage_report.hpp"
#include "pipeline/time_base.hpp"

namespace pipeline {

// The frame's ObstacleGridMap as its geometry and cell values, exactly what
// gridgaze/obstacle_map carries (so that one process and the services give the gaze the same
// input, bit for bit with a FLOAT32 encoding), and the same frame's feed.
struct GazeInputs {
  grid::GridMapBase geometry;
  std::span<const float> obstacles;  // row-major, x fastest, one value per cell of `geometry`
  const GazeFeed* feed = nullptr;
  // When the feed arrived, s of the receiver's steady clock (TimeBase); NaN in one process.
  double arrival = std::numeric_limits<double>::quiet_NaN();
};

struct GazeOutputs {
  const gaze::GazeDecision* decision = nullptr;  // null when the inputs were refused
  grid::PanTilt head;           // the angles to command the head to (decision's target)
  bool clockRestarted = false;  // the time base went back: targets and marks started afresh
  std::span<const Rejection> rejections;
};

class GazeStage {
 public:
  GazeStage(const GazeStageParameters& parameters, RobotIdentity identity);
  GazeStage(const GazeStage&) = delete;
  GazeStage& operator=(const GazeStage&) = delete;

  GazeOutputs step(const GazeInputs& inputs);

  // The head behaviour to run (ActiveGaze by default; the fixed behaviours of 4.4 for baselines).
  void request(gaze::HeadBehavior behavior,
               const std::optional<Eigen::Vector2d>& point = std::nullopt);

  // Live parameters: table 6.2 and its extras; a change takes effect at the next step.
  std::vector<grid::ParameterTable*> parameterTables() { return {&table_}; }
  const gaze::GazeParameters& gazeParameters() const { return gaze_; }

  // The ObstacleGridMap of the last step (null before the first).
  const grid::ObstacleGridMap* obstacleMap() const { return obstacles_ ? &*obstacles_ : nullptr; }
  // The control, once the first map has fixed its geometry (null before).
  const gaze::ActiveGazeControl* control() const { return control_.get(); }
  const grid::DynamicMapObjectList& dynamicObjects() const { return dynamic_; }
  const grid::StaticMapObjectList& staticObjects() const { return static_; }

  std::vector<Statistic> statistics() const;

 private:
  void ensureMap(const grid::GridMapBase& geometry);
  void takeObjects(const GazeFeed& feed);

  GazeStageParameters params_;
  RobotIdentity id_;
  gaze::GazeParameters gaze_;  // live, bound to table_
  grid::ParameterTable table_;
  grid::StaticMapObjectList static_;
  grid::DynamicMapObjectList dynamic_;
  std::optional<grid::ObstacleGridMap> obstacles_;  // the input's values, in cells
  // Made for the geometry of the ObstacleGridMap it is given, made again when that changes (a
  // live map-resolution): the mapping decides the geometry, the gaze follows.
  std::unique_ptr<gaze::ActiveGazeControl> control_;
  gaze::HeadBehavior requested_ = gaze::HeadBehavior::ActiveGaze;
  std::optional<Eigen::Vector2d> requestedPoint_;
  std::shared_ptr<const grid::MapObjectDrawing> noDrawing_;
  std::shared_ptr<const grid::EntropyEstimator> gaussian_;
  Rejections rejections_;
  double lastTime_ = 0.0;
  TimeBase timeBase_{params_.clock};
  std::uint64_t clockRestarts_ = 0;
};

}  // namespace pipeline
