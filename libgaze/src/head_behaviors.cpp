#include "gaze/head_behaviors.hpp"

#include <array>
#include <cmath>
#include <string>

namespace gaze {
namespace {

constexpr std::array<std::pair<HeadBehavior, const char*>, 10> kNames{{
    {HeadBehavior::ActiveGaze, "active_gaze"},
    {HeadBehavior::LookStraight, "look_straight"},
    {HeadBehavior::LookLateral, "look_lateral"},
    {HeadBehavior::LookAround, "look_around"},
    {HeadBehavior::LookInFrontOf, "look_in_front_of"},
    {HeadBehavior::LookAt, "look_at"},
    {HeadBehavior::LookForBall, "look_for_ball"},
    {HeadBehavior::BallTracking, "ball_tracking"},
    {HeadBehavior::LookAtBall, "look_at_ball"},
    {HeadBehavior::Hold, "hold"},
}};

}  // namespace

const char* toString(HeadBehavior behavior) {
  for (const auto& [b, name] : kNames) {
    if (b == behavior) {
      return name;
    }
  }
  return "unknown";
}

std::optional<HeadBehavior> headBehaviorFromString(std::string_view name) {
  for (const auto& [b, n] : kNames) {
    if (name == n) {
      return b;
    }
  }
  return std::nullopt;
}

const char* toString(FallbackReason reason) {
  switch (reason) {
    case FallbackReason::None:
      return "none";
    case FallbackReason::Fallen:
      return "fallen";
    case FallbackReason::LocalizationLost:
      return "localization-lost";
    case FallbackReason::BallLost:
      return "ball-lost";
  }
  return "unknown";
}

GazeTarget resolveTarget(const HeadCommand& command, const grid::CameraModel& camera,
                         const grid::Pose2& worldTrobot) {
  GazeTarget t;
  t.command = command;
  const Eigen::Isometry2d worldTrobotT = worldTrobot.transform();
  switch (command.kind) {
    case HeadCommand::Kind::Angles:
      t.angles = camera.clampToLimits(command.angles);
      t.robot = camera.groundPointClipped(t.angles, 0.0, 0.0);
      t.world = worldTrobotT * t.robot;
      break;
    case HeadCommand::Kind::RobotPoint:
      t.robot = command.point;
      t.world = worldTrobotT * t.robot;
      t.angles = camera.lookAt(t.robot);
      break;
    case HeadCommand::Kind::WorldPoint:
      t.world = command.point;
      t.robot = worldTrobotT.inverse() * t.world;
      t.angles = camera.lookAt(t.robot);
      break;
  }
  return t;
}

HeadBehaviors::HeadBehaviors(const grid::CameraModel& camera,
                             const HeadBehaviorParameters& parameters)
    : camera_(camera), params_(parameters) {
  buildCycles();
}

void HeadBehaviors::buildCycles() {
  const HeadBehaviorParameters& p = params_;
  const double dwell = p.dwellTime;
  // Figure 7.5a: along the far row from left to right, down, back along the near row, up.
  sweep_ = {{{p.sweepPan, p.sweepFarTilt}, false, dwell},
            {{-p.sweepPan, p.sweepFarTilt}, false, dwell},
            {{-p.sweepPan, p.sweepNearTilt}, false, dwell},
            {{p.sweepPan, p.sweepNearTilt}, false, dwell}};
  // Figure 4.4: a rectangle around the ball, which appears in each image corner in turn.
  const double h = 0.5 * camera_.parameters().horizontalOpeningAngle * p.cornerFraction;
  const double v = 0.5 * camera_.parameters().verticalOpeningAngle * p.cornerFraction;
  corners_ = {{{h, -v}, true, dwell},
              {{-h, -v}, true, dwell},
              {{-h, v}, true, dwell},
              {{h, v}, true, dwell}};
  // Figure 4.5: the ball, up to the left, the ball, up to the right ("tilt" up is negative).
  lateral_ = {{{0.0, 0.0}, true, p.ballDwell},
              {{p.lateralPan, -p.lateralTilt}, true, p.lateralDwell},
              {{0.0, 0.0}, true, p.ballDwell},
              {{-p.lateralPan, -p.lateralTilt}, true, p.lateralDwell}};
  // look_for_ball: the last known position, then near and far rows on both sides.
  search_ = {{{0.0, 0.0}, true, p.lastKnownBallTime},
             {{0.0, p.sweepNearTilt}, false, dwell},
             {{p.sweepPan, p.sweepNearTilt}, false, dwell},
             {{p.sweepPan, p.sweepFarTilt + 0.15}, false, dwell},
             {{-p.sweepPan, p.sweepFarTilt + 0.15}, false, dwell},
             {{-p.sweepPan, p.sweepNearTilt}, false, dwell}};
}

void HeadBehaviors::reset() {
  started_ = false;
  currentCycle_ = Cycle::None;
  index_ = 0;
  reachedSince_.reset();
  buildCycles();
}

grid::PanTilt HeadBehaviors::ballAngles(const HeadContext& context) const {
  const Eigen::Vector2d ball = context.robot.pose.transform().inverse() * context.ball.position;
  return camera_.lookAt(ball);
}

const std::vector<HeadBehaviors::Waypoint>& HeadBehaviors::waypoints(Cycle which) const {
  switch (which) {
    case Cycle::Corners:
      return corners_;
    case Cycle::Lateral:
      return lateral_;
    case Cycle::Search:
      return search_;
    case Cycle::None:
    case Cycle::Sweep:
      break;
  }
  return sweep_;
}

HeadCommand HeadBehaviors::cycle(Cycle which, const HeadContext& context,
                                 const grid::PanTilt& ball) {
  const std::vector<Waypoint>& waypoints = this->waypoints(which);
  if (currentCycle_ != which) {
    currentCycle_ = which;
    index_ = 0;
    waypointSince_ = context.time;
    reachedSince_.reset();
  }
  auto anglesOf = [&](const Waypoint& w) {
    const grid::PanTilt a = w.relativeToBall
                                ? grid::PanTilt{ball.pan + w.angles.pan, ball.tilt + w.angles.tilt}
                                : w.angles;
    return camera_.clampToLimits(a);
  };
  const Waypoint& w = waypoints[static_cast<std::size_t>(index_)];
  const grid::PanTilt target = anglesOf(w);
  if (headReached(context.head, target, params_.reachedAngle)) {
    if (!reachedSince_) {
      reachedSince_ = context.time;
    }
  }
  const bool dwelt = reachedSince_ && context.time - *reachedSince_ >= w.dwell;
  if (dwelt || context.time - waypointSince_ >= params_.timeout + w.dwell) {
    index_ = (index_ + 1) % static_cast<int>(waypoints.size());
    waypointSince_ = context.time;
    reachedSince_.reset();
    return HeadCommand::headAngles(anglesOf(waypoints[static_cast<std::size_t>(index_)]));
  }
  return HeadCommand::headAngles(target);
}

HeadCommand HeadBehaviors::run(HeadBehavior behavior, const HeadContext& context,
                               const std::optional<Eigen::Vector2d>& point) {
  if (!started_ || behavior != current_) {
    current_ = behavior;
    currentCycle_ = Cycle::None;
    started_ = true;
  }
  const double height = camera_.parameters().height;
  switch (behavior) {
    case HeadBehavior::LookStraight:
      return HeadCommand::headAngles(
          camera_.clampToLimits({0.0, std::atan2(height, params_.lookStraightDistance)}));
    case HeadBehavior::LookAround:
      return cycle(Cycle::Sweep, context, {});
    case HeadBehavior::LookLateral:
      return cycle(Cycle::Lateral, context,
                   context.ball.validity > 0.0
                       ? ballAngles(context)
                       : grid::PanTilt{0.0, std::atan2(height, params_.lookStraightDistance)});
    case HeadBehavior::BallTracking: {
      const Eigen::Vector2d ball = context.robot.pose.transform().inverse() * context.ball.position;
      const bool close = ball.norm() < params_.ballCloseDistance;
      return cycle(close ? Cycle::Lateral : Cycle::Corners, context, ballAngles(context));
    }
    case HeadBehavior::LookAtBall:
      return HeadCommand::worldPoint(context.ball.position);
    case HeadBehavior::LookForBall:
      return cycle(Cycle::Search, context, ballAngles(context));
    case HeadBehavior::LookInFrontOf: {
      const Eigen::Vector2d object = point.value_or(context.ball.position);
      const grid::PanTilt at = camera_.lookAt(context.robot.pose.transform().inverse() * object);
      // The object's ray lies |row|·tan(half vertical angle) below the optical axis.
      const double below = std::atan(std::abs(params_.inFrontImageRow) *
                                     std::tan(0.5 * camera_.parameters().verticalOpeningAngle));
      return HeadCommand::headAngles(camera_.clampToLimits({at.pan, at.tilt - below}));
    }
    case HeadBehavior::LookAt:
      return HeadCommand::robotPoint(point.value_or(Eigen::Vector2d(params_.lookAtDistance, 0.0)));
    case HeadBehavior::ActiveGaze:
    case HeadBehavior::Hold:
      break;
  }
  return HeadCommand::headAngles(camera_.clampToLimits({context.head.pan, context.head.tilt}));
}

FallbackReason FallbackRule::update(const grid::RobotState& robot, const grid::BallModel& ball,
                                    const FallbackThresholds& t) {
  const double reliability =
      std::isfinite(robot.localizationReliability) ? robot.localizationReliability : 0.0;
  const double validity = std::isfinite(ball.validity) ? ball.validity : 0.0;
  localizationLost_ =
      localizationLost_ ? reliability < t.localizationRecovered : reliability < t.localizationLost;
  ballLost_ = ballLost_ ? validity < t.ballRecovered : validity < t.ballLost;
  if (robot.fallen) {
    reason_ = FallbackReason::Fallen;
  } else if (localizationLost_) {
    reason_ = FallbackReason::LocalizationLost;
  } else if (ballLost_) {
    reason_ = FallbackReason::BallLost;
  } else {
    reason_ = FallbackReason::None;
  }
  return reason_;
}

HeadBehavior FallbackRule::behaviorFor(FallbackReason reason) {
  switch (reason) {
    case FallbackReason::None:
      return HeadBehavior::ActiveGaze;
    case FallbackReason::Fallen:
      return HeadBehavior::Hold;
    case FallbackReason::LocalizationLost:
      return HeadBehavior::LookAround;
    case FallbackReason::BallLost:
      return HeadBehavior::LookForBall;
  }
  return HeadBehavior::ActiveGaze;
}

}  // namespace gaze
