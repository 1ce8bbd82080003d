// HeadBehaviors: the fixed head motions of thesis 4.4 (baselines and fallbacks) and the
// FallbackRule that takes over from active gaze when localization or the ball is lost (6.3.1).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "gaze/gaze_parameters.hpp"
#include "grid/camera_model.hpp"
#include "grid/frames.hpp"
#include "grid/percepts.hpp"

namespace gaze {

enum class HeadBehavior : std::uint8_t {
  ActiveGaze,     // entropy-based (6.3), run by ActiveGazeControl
  LookStraight,   // straight ahead
  LookLateral,    // figure 4.5: the ball, then up to one side, the ball, the other side
  LookAround,     // figure 7.5a: the localization sweep over the whole neck range
  LookInFrontOf,  // an object (default: the ball) in the lower part of the image
  LookAt,         // a point in robot coordinates
  LookForBall,    // the last known ball position, then a search sweep
  BallTracking,   // 4.4: the ball at the image corners when distant, look_lateral when close
  LookAtBall,     // 7.4 experiment 2: the ball in the image centre
  Hold,           // keep the angles (the robot has fallen, 6.2.1)
};
const char* toString(HeadBehavior behavior);
std::optional<HeadBehavior> headBehaviorFromString(std::string_view name);

// What the head should do: angles, or a ground point in robot or world coordinates (a world
// point stays put while the robot walks; the head turns it into angles with the pose estimate).
struct HeadCommand {
  enum class Kind : std::uint8_t { Angles, RobotPoint, WorldPoint };
  Kind kind = Kind::Angles;
  grid::PanTilt angles;
  Eigen::Vector2d point = Eigen::Vector2d::Zero();

  static HeadCommand headAngles(const grid::PanTilt& angles) { return {Kind::Angles, angles, {}}; }
  static HeadCommand robotPoint(const Eigen::Vector2d& p) { return {Kind::RobotPoint, {}, p}; }
  static HeadCommand worldPoint(const Eigen::Vector2d& p) { return {Kind::WorldPoint, {}, p}; }
};

// A command in all three forms for the current pose: angles within the neck limits, and the
// ground point at the image centre (clipped at the camera's maximum distance) in both frames.
struct GazeTarget {
  HeadCommand command;
  grid::PanTilt angles;
  Eigen::Vector2d robot = Eigen::Vector2d::Zero();
  Eigen::Vector2d world = Eigen::Vector2d::Zero();
};
GazeTarget resolveTarget(const HeadCommand& command, const grid::CameraModel& camera,
                         const grid::Pose2& worldTrobot);

// Whether the head is at `target` within `tolerance` in pan and in tilt.
inline bool headReached(const grid::HeadState& head, const grid::PanTilt& target,
                        double tolerance) {
  return std::abs(grid::normalizeAngle(head.pan - target.pan)) <= tolerance &&
         std::abs(head.tilt - target.tilt) <= tolerance;
}

// The parameters of the fixed motions; they were "created by experimentation" (4.4), these
// are ours for the simulated DD2010 (camera 0.5 m high, 60° × 46°, ±1.9 rad pan).
struct HeadBehaviorParameters {
  double lookStraightDistance = 1.5;  // m: look_straight centres the ground this far ahead
  // look_around, the localization sweep: a rectangle in head angles, far row then near row.
  double sweepPan = 1.6;        // rad, ± (the corners)
  double sweepFarTilt = 0.12;   // rad: the horizon in the upper image, goals and poles in view
  double sweepNearTilt = 0.55;  // rad: the ground from 0.3 m to 1.3 m
  // Stepping from one waypoint to the next: when the head is within reachedAngle of it for
  // dwellTime, or after timeout.
  double reachedAngle = 0.06;  // rad
  double dwellTime = 0.2;      // s
  double timeout = 1.5;        // s
  // Ball tracking: distant ball at the image corners (figure 4.4), close ball with lateral
  // looks (figure 4.5).
  double ballCloseDistance = 1.2;  // m
  double cornerFraction = 0.7;     // of the half opening angles: the ball near, not at, a corner
  double lateralPan = 0.9;         // rad beside the ball
  double lateralTilt = 0.3;        // rad upwards
  double lateralDwell = 0.3;       // s at a lateral point (the look is "short", 4.4)
  double ballDwell = 1.2;          // s on the ball between lateral looks
  // look_in_front_of: the object at this normalised image row (−1 is the lower edge).
  double inFrontImageRow = -0.6;
  // look_for_ball: the last known position first, for this long.
  double lastKnownBallTime = 0.6;  // s
  double lookAtDistance = 1.0;     // m: look_at without a point looks this far ahead
};

struct HeadContext {
  double time = 0.0;
  grid::RobotState robot;
  grid::BallModel ball;
  grid::HeadState head;
};

// The fixed behaviours. Each is a cycle of waypoints (absolute angles or offsets from the ball's
// angles) stepped when the head has reached one (or it timed out); switching the behaviour
// restarts its cycle.
class HeadBehaviors {
 public:
  explicit HeadBehaviors(const grid::CameraModel& camera,
                         const HeadBehaviorParameters& parameters = {});

  HeadBehaviorParameters& parameters() { return params_; }
  const HeadBehaviorParameters& parameters() const { return params_; }

  // One frame of a fixed behaviour (ActiveGaze is not one: it yields Hold's command). `point`:
  // the robot-frame point of look_at, the world-frame object of look_in_front_of (default: the
  // ball).
  HeadCommand run(HeadBehavior behavior, const HeadContext& context,
                  const std::optional<Eigen::Vector2d>& point = std::nullopt);
  void reset();
  // The waypoint the cycle is at (for tests).
  int waypoint() const { return index_; }

 private:
  struct Waypoint {
    grid::PanTilt angles;  // absolute, or an offset from the ball's angles
    bool relativeToBall = false;
    double dwell = 0.0;  // s
  };
  enum class Cycle : std::uint8_t { None, Sweep, Corners, Lateral, Search };
  HeadCommand cycle(Cycle which, const HeadContext& context, const grid::PanTilt& ballAngles);
  const std::vector<Waypoint>& waypoints(Cycle which) const;
  grid::PanTilt ballAngles(const HeadContext& context) const;
  void buildCycles();

  grid::CameraModel camera_;
  HeadBehaviorParameters params_;
  std::vector<Waypoint> sweep_;
  std::vector<Waypoint> corners_;
  std::vector<Waypoint> lateral_;
  std::vector<Waypoint> search_;
  HeadBehavior current_ = HeadBehavior::Hold;
  Cycle currentCycle_ = Cycle::None;
  int index_ = 0;
  double waypointSince_ = 0.0;
  std::optional<double> reachedSince_;
  bool started_ = false;
};

// Why a fallback runs instead of active gaze (6.3.1).
enum class FallbackReason : std::uint8_t { None, Fallen, LocalizationLost, BallLost };
const char* toString(FallbackReason reason);

// The fallback rule's hysteresis; a default-constructed one is from(GazeParameters{}).
struct FallbackThresholds {
  // Reliability below which look_around runs ...
  double localizationLost = GazeParameters{}.localizationLostReliability;
  // ... until it is back above this.
  double localizationRecovered = GazeParameters{}.localizationRecoveredReliability;
  // Ball validity below which look_for_ball runs ...
  double ballLost = GazeParameters{}.ballLostValidity;
  // ... until the ball is seen again.
  double ballRecovered = GazeParameters{}.ballRecoveredValidity;

  static FallbackThresholds from(const GazeParameters& p) {
    return {.localizationLost = p.localizationLostReliability,
            .localizationRecovered = p.localizationRecoveredReliability,
            .ballLost = p.ballLostValidity,
            .ballRecovered = p.ballRecoveredValidity};
  }
};

// 6.3.1: "a backup system for generating head motion commands has to be used until
// self-localization is reliable again. A similar problem occurs, when the tracking of the ball is
// lost." With hysteresis, and in this order: a fallen robot holds its head; lost localization
// comes before a lost ball, because the ball's world position and the map both rest on the pose,
// and look_around sees the field where the ball is most likely anyway.
class FallbackRule {
 public:
  FallbackReason update(const grid::RobotState& robot, const grid::BallModel& ball,
                        const FallbackThresholds& thresholds);
  FallbackReason reason() const { return reason_; }
  // The ball part of the rule alone (for the fixed ball behaviours, which fall back too).
  bool ballLost() const { return ballLost_; }
  void reset() {
    localizationLost_ = false;
    ballLost_ = false;
    reason_ = FallbackReason::None;
  }
  // The behaviour a reason runs (ActiveGaze for None).
  static HeadBehavior behaviorFor(FallbackReason reason);

 private:
  bool localizationLost_ = false;
  bool ballLost_ = false;
  FallbackReason reason_ = FallbackReason::None;
};

}  // namespace gaze
