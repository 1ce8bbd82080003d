// ActiveGazeControl: the once-per-frame call of a gaze service — entropy map, particles, FOVE
// ranking, target switching and the fallback head behaviours (thesis 6.3, 4.4).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "gaze/body_exclusion.hpp"
#include "gaze/entropy_grid_map.hpp"
#include "gaze/field_of_view_entropy.hpp"
#include "gaze/gaze_parameters.hpp"
#include "gaze/head_behaviors.hpp"
#include "gaze/inhibition_of_return.hpp"
#include "gaze/particles.hpp"
#include "gaze/search_space.hpp"
#include "grid/camera_model.hpp"
#include "grid/map_object.hpp"
#include "grid/maps.hpp"
#include "grid/parameter_table.hpp"
#include "grid/percepts.hpp"

namespace gaze {

// One frame's input. The lists and the map may be null (left out); the map must have the
// geometry the control was made for.
struct GazeInput {
  double time = 0.0;  // s, source time of the data
  const grid::ObstacleGridMap* obstacles = nullptr;
  const grid::StaticMapObjectList* staticObjects = nullptr;
  const grid::DynamicMapObjectList* dynamicObjects = nullptr;
  grid::RobotState robot;
  grid::BallModel ball;
  grid::HeadState head;  // the head angles read with the image
  // Team-aware gaze: team::TeamCoverage::values() (p_team) for the obstacle map's cells, or empty.
  std::span<const float> teamCoverage;
};

// A particle as a gaze candidate: where, with which head angles, its cell's entropy and weight
// (6.33), and the FOVE of the view it would give (6.36).
struct GazeCandidate {
  Eigen::Vector2d world = Eigen::Vector2d::Zero();
  Eigen::Vector2d robot = Eigen::Vector2d::Zero();
  grid::PanTilt angles;
  float entropy = 0.0F;
  float weight = 0.0F;
  double fove = 0.0;
  ParticleOrigin origin = ParticleOrigin::Map;
  grid::Ellipse view;  // the approximated field of view (world frame)
};

struct GazeDecision {
  double time = 0.0;
  HeadBehavior requested = HeadBehavior::ActiveGaze;
  HeadBehavior behavior = HeadBehavior::ActiveGaze;  // what runs (after the fallback rule)
  FallbackReason fallback = FallbackReason::None;
  GazeTarget target;                      // the command and its three forms
  bool newTarget = false;                 // active gaze chose a new target in this frame
  std::uint32_t targetCount = 0;          // targets active gaze has chosen so far
  double targetSince = 0.0;               // s, when the current active target was chosen
  std::vector<GazeCandidate> candidates;  // ranked, best first; empty without an entropy map
  SearchSpace space;                      // this frame's search space (pictures)
  bool mapBuilt = false;
  std::string error;  // why the input was refused (the head then holds); empty when fine
};

class ActiveGazeControl {
 public:
  // `geometry`: the ObstacleGridMap's (usually FieldGeometry::carpetGrid(resolution)).
  ActiveGazeControl(const grid::GridMapBase& geometry, const grid::CameraModel& camera,
                    const GazeParameters& parameters = {},
                    const HeadBehaviorParameters& behaviors = {},
                    std::uint32_t seed = EntropyGridMap::kDefaultSeed);
  // The parameter table points into this object.
  ActiveGazeControl(const ActiveGazeControl&) = delete;
  ActiveGazeControl& operator=(const ActiveGazeControl&) = delete;

  // Live parameters (table 6.2 and extras); a change takes effect at the next update.
  GazeParameters& parameters() { return params_; }
  const GazeParameters& parameters() const { return params_; }
  grid::ParameterTable& parameterTable() { return table_; }

  // The head behaviour to run; ActiveGaze (the default) applies the fallback rule, and the ball
  // behaviours (ball_tracking, look_at_ball, look_lateral) its ball part, as the behaviour
  // control of 4.4 does. `point` is look_at's (robot frame) or look_in_front_of's (world frame).
  void request(HeadBehavior behavior, const std::optional<Eigen::Vector2d>& point = std::nullopt);

  // Once per frame. Target switching: active gaze keeps its target until the head has been
  // within target-reached-angle of its angles (pan and tilt) for target-dwell-time, or until
  // target-timeout; then (and on entering active gaze) it marks the old target for inhibition of
  // return and takes the best candidate of this frame. The map and candidates are rebuilt
  // every frame regardless, for pictures and for the team.
  const GazeDecision& update(const GazeInput& input);
  // Forgets everything tied to the clock (the current target and its timers, the inhibition
  // marks, the fallback rule's and the fixed behaviours' state) and keeps the parameters: for a
  // time base that restarted (the robot's perception process came back with a new clock).
  void restartClock();
  const GazeDecision& decision() const { return decision_; }

  const EntropyGridMap& entropyMap() const { return map_; }
  const InhibitionOfReturn& inhibition() const { return inhibition_; }
  const BodyExclusion& bodyExclusion() const { return body_; }
  const FieldOfViewEntropy& fieldOfViewEntropy() const { return fove_; }
  const grid::CameraModel& camera() const { return camera_; }
  HeadBehaviors& headBehaviors() { return behaviors_; }

 private:
  void syncParameters();
  // The steps of update(), in its order.
  // When time, pose or head angles are not finite: a decision that holds the head, and true.
  bool refuseNonFinite(const GazeInput& input);
  // The behaviour to run: the requested one, or the fallback (6.3.1) when its rule says so.
  HeadBehavior chooseBehavior(const GazeInput& input);
  // Whether active gaze takes a new target in this frame (target switching, 6.3.4).
  bool targetDue(const GazeInput& input);
  // Marks the target being left for inhibition of return and drops decayed marks.
  void updateInhibition(double time, bool newTargetDue);
  // 6.3.1/6.3.3 and the candidates of 6.3.4, unless switched off or refused.
  void buildEntropyMap(const GazeInput& input);
  // Why the input cannot be used for the map (empty when it can).
  std::string mapInputProblem(const GazeInput& input) const;
  void rankCandidates(const grid::Pose2& pose);
  // Takes the best candidate as the new target (when there is one).
  void switchTarget(double time);
  // Active gaze's command: the target, or the look_around sweep without a map; returns the
  // behaviour that ran.
  HeadBehavior resolveActiveGaze(const GazeInput& input);

  grid::CameraModel camera_;
  GazeParameters params_;
  grid::ParameterTable table_;
  EntropyGridMap map_;
  FieldOfViewEntropy fove_;
  InhibitionOfReturn inhibition_;
  BodyExclusion body_;
  HeadBehaviors behaviors_;
  FallbackRule fallback_;
  GazeDecision decision_;

  HeadBehavior requested_ = HeadBehavior::ActiveGaze;
  std::optional<Eigen::Vector2d> requestedPoint_;
  HeadBehavior lastBehavior_ = HeadBehavior::Hold;
  bool hasTarget_ = false;
  Eigen::Vector2d target_ = Eigen::Vector2d::Zero();  // world frame
  double targetSince_ = 0.0;
  std::optional<double> reachedSince_;
  // Body exclusion is rebuilt when its parameters change.
  bool bodyOn_ = false;
  double bodyPan_ = 0.0;
  double bodyTilt_ = 0.0;
};

}  // namespace gaze
