#include "world/motion.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace world {
namespace {

constexpr double kHeadingGain = 3.0;     // 1/s: turn speed per rad of heading error
constexpr double kPositionGain = 1.5;    // 1/s: approach speed per m near a target
constexpr double kLookahead = 0.3;       // m: pursuit point ahead on a path
constexpr double kAlignDistance = 0.35;  // m: from here on the robot lines up behind the ball

double speedOr(double speed, const WalkLimits& limits) {
  return speed > 0.0 ? speed : limits.maxForwardSpeed;
}

Eigen::Vector2d unitOr(const Eigen::Vector2d& v, const Eigen::Vector2d& fallback) {
  const double n = v.norm();
  return n > 1e-9 ? Eigen::Vector2d(v / n) : fallback;
}

double angleOf(const Eigen::Vector2d& v) {
  return std::atan2(v.y(), v.x());
}

// Walks to a point and turns to a heading, slowing down near it.
Eigen::Vector3d walkToPose(const grid::Pose2& pose, const Eigen::Vector2d& target, double heading,
                           double speed, const WalkLimits& limits) {
  const Eigen::Vector2d offset = target - pose.position();
  const double distance = offset.norm();
  const double wanted = std::min(speed, kPositionGain * distance);
  return walkCommand(pose, unitOr(offset, Eigen::Vector2d::Zero()) * wanted, heading, limits);
}

class StandingMotion final : public Motion {
 public:
  MotionType type() const override { return MotionType::Standing; }
  MotionCommand update(const MotionContext& /*context*/) override { return {}; }
};

// 7.4, experiment 2: pure pursuit of a point kLookahead ahead on the rectangle.
class RectangleAroundBallMotion final : public Motion {
 public:
  RectangleAroundBallMotion(const Eigen::Vector2d& centre, const Eigen::Vector2d& size,
                            bool clockwise, double speed)
      : speed_(speed) {
    const Eigen::Vector2d h = 0.5 * size;
    corners_ = {centre + Eigen::Vector2d(-h.x(), -h.y()), centre + Eigen::Vector2d(h.x(), -h.y()),
                centre + Eigen::Vector2d(h.x(), h.y()), centre + Eigen::Vector2d(-h.x(), h.y())};
    if (clockwise) {
      std::reverse(corners_.begin(), corners_.end());
    }
    for (std::size_t i = 0; i < 4; ++i) {
      perimeter_ += (corners_[(i + 1) % 4] - corners_[i]).norm();
    }
  }
  MotionType type() const override { return MotionType::RectangleAroundBall; }

  MotionCommand update(const MotionContext& context) override {
    const Eigen::Vector2d p = context.pose.position();
    // Arc length of the nearest point of the rectangle.
    double bestDistance = std::numeric_limits<double>::infinity();
    double bestArc = 0.0;
    double arc = 0.0;
    for (std::size_t i = 0; i < 4; ++i) {
      const Eigen::Vector2d a = corners_[i];
      const Eigen::Vector2d edge = corners_[(i + 1) % 4] - a;
      const double length = edge.norm();
      const double t = std::clamp((p - a).dot(edge) / (length * length), 0.0, 1.0);
      const double d = (a + t * edge - p).norm();
      if (d < bestDistance) {
        bestDistance = d;
        bestArc = arc + t * length;
      }
      arc += length;
    }
    const Eigen::Vector2d carrot = pointAt(std::fmod(bestArc + kLookahead, perimeter_));
    const Eigen::Vector2d direction = unitOr(carrot - p, Eigen::Vector2d::UnitX());
    MotionCommand command;
    const double speed = speedOr(speed_, context.limits);
    command.velocity =
        walkCommand(context.pose, direction * speed, angleOf(direction), context.limits);
    return command;
  }

 private:
  Eigen::Vector2d pointAt(double arc) const {
    for (std::size_t i = 0; i < 4; ++i) {
      const Eigen::Vector2d edge = corners_[(i + 1) % 4] - corners_[i];
      const double length = edge.norm();
      if (arc <= length) {
        return corners_[i] + edge * (arc / length);
      }
      arc -= length;
    }
    return corners_[0];
  }

  std::array<Eigen::Vector2d, 4> corners_{};
  double perimeter_ = 0.0;
  double speed_;
};

// Figure 4.6: the robot walks a curve (a cubic Hermite from its pose to the pose behind the
// ball facing the kick target, re-planned every step, pursued kLookahead ahead), lines up and
// kicks; then it pauses and, when `repeat`, goes for the ball again. A robot that gets no
// closer to its line-up point for kGiveUp (the point lies in a goal or off the carpet) walks
// straight at the ball and kicks it the way it faces.
class CurveApproachMotion final : public Motion {
 public:
  CurveApproachMotion(const Eigen::Vector2d& kickTarget, const MotionSpec& spec)
      : target_(kickTarget), spec_(spec) {}
  MotionType type() const override { return MotionType::CurveApproach; }
  void setKickTarget(const Eigen::Vector2d& target) { target_ = target; }
  bool kicked() const { return kicked_; }
  void restart() {
    kicked_ = false;
    pausedUntil_ = -1.0;
    progressTime_ = -1.0;
  }

  MotionCommand update(const MotionContext& context) override {
    MotionCommand command;
    if (kicked_) {
      if (!spec_.repeat || context.time < pausedUntil_) {
        return command;
      }
      kicked_ = false;
      progressTime_ = -1.0;
    }
    const double behind = spec_.behindDistance.value_or(context.radius + context.ballRadius +
                                                        0.5 * context.kickReach);
    const Eigen::Vector2d kickDirection = unitOr(target_ - context.ball, Eigen::Vector2d::UnitX());
    const Eigen::Vector2d lineUp = context.ball - behind * kickDirection;
    const double kickHeading = angleOf(kickDirection);
    const Eigen::Vector2d p = context.pose.position();
    const double distance = (lineUp - p).norm();
    const double headingError = grid::normalizeAngle(kickHeading - context.pose.theta);
    const double speed = speedOr(spec_.speed, context.limits);
    if (progressTime_ < 0.0 || distance < bestDistance_ - 0.05) {
      bestDistance_ = distance;
      progressTime_ = context.time;
    }
    if (context.time - progressTime_ > kGiveUp) {
      return kickStraight(context, speed);
    }
    if (distance < 0.04 && std::abs(headingError) < 0.15) {
      return kick(context, kickDirection);
    }
    if (distance < kAlignDistance) {
      command.velocity = walkToPose(context.pose, lineUp, kickHeading, speed, context.limits);
      return command;
    }
    // Hermite curve p(λ) with tangents scaled by the distance; its start is the robot's pose.
    const Eigen::Vector2d m0 =
        distance * Eigen::Vector2d(std::cos(context.pose.theta), std::sin(context.pose.theta));
    const Eigen::Vector2d m1 = distance * kickDirection;
    const double l = std::min(1.0, kLookahead / distance);
    const double l2 = l * l;
    const double l3 = l2 * l;
    const Eigen::Vector2d carrot = (2 * l3 - 3 * l2 + 1) * p + (l3 - 2 * l2 + l) * m0 +
                                   (-2 * l3 + 3 * l2) * lineUp + (l3 - l2) * m1;
    const Eigen::Vector2d direction = unitOr(carrot - p, kickDirection);
    command.velocity =
        walkCommand(context.pose, direction * speed, angleOf(direction), context.limits);
    return command;
  }

 private:
  static constexpr double kGiveUp = 4.0;  // s without getting closer

  MotionCommand kick(const MotionContext& context, const Eigen::Vector2d& direction) {
    MotionCommand command;
    command.kick = true;
    command.kickVelocity = spec_.kickSpeed * direction;
    kicked_ = true;
    pausedUntil_ = context.time + spec_.pauseAfterKick;
    return command;
  }

  MotionCommand kickStraight(const MotionContext& context, double speed) {
    const Eigen::Vector2d toBall = context.ball - context.pose.position();
    const Eigen::Vector2d direction = unitOr(toBall, Eigen::Vector2d::UnitX());
    if (toBall.norm() <= context.radius + context.ballRadius + 0.8 * context.kickReach) {
      return kick(context, direction);
    }
    MotionCommand command;
    command.velocity =
        walkCommand(context.pose, direction * speed, angleOf(direction), context.limits);
    return command;
  }

  Eigen::Vector2d target_;
  MotionSpec spec_;
  bool kicked_ = false;
  double pausedUntil_ = -1.0;
  double bestDistance_ = 0.0;
  double progressTime_ = -1.0;
};

// A goalie guards its goal line facing the ball and clears the ball out of the goal area (the
// KidSize field of table 2.1 has no separate penalty area) with `clearMargin` around it,
// kicking it away from the goal's centre.
class GoalieMotion final : public Motion {
 public:
  GoalieMotion(const MotionSpec& spec, const grid::FieldGeometry& field)
      : spec_(spec), clearing_(Eigen::Vector2d::Zero(), withoutRepeat(spec)) {
    const grid::FieldDimensions& d = field.dimensions();
    sign_ = spec.goal == GoalSide::Own ? -1.0 : 1.0;
    goalLineX_ = sign_ * 0.5 * d.fieldLength;
    home_ = {goalLineX_ - sign_ * 0.25, 0.0};
    const double depth = d.goalAreaLength + spec.clearMargin;
    const double halfWidth = 0.5 * d.goalAreaWidth + spec.clearMargin;
    zone_.min = {std::min(goalLineX_, goalLineX_ - sign_ * depth), -halfWidth};
    zone_.max = {std::max(goalLineX_, goalLineX_ - sign_ * depth), halfWidth};
    guardHalfWidth_ = 0.5 * d.goalWidth;
  }
  MotionType type() const override { return MotionType::Goalie; }

  MotionCommand update(const MotionContext& context) override {
    const bool ballInZone = zone_.contains(context.ball);
    if (clearing_.kicked() || (isClearing_ && !ballInZone)) {
      isClearing_ = false;
      clearing_.restart();
    }
    if (!isClearing_ && ballInZone && context.ballVelocity.norm() < 0.8) {
      isClearing_ = true;
    }
    if (isClearing_) {
      // Clear straight away from the goal's centre: the line-up point then lies on the field
      // side of the ball, clear of the posts.
      const Eigen::Vector2d away =
          unitOr(context.ball - Eigen::Vector2d(goalLineX_, 0.0), Eigen::Vector2d(-sign_, 0.0));
      clearing_.setKickTarget(context.ball + away);
      return clearing_.update(context);
    }
    const Eigen::Vector2d guard(
        home_.x(), std::clamp(0.5 * context.ball.y(), -guardHalfWidth_, guardHalfWidth_));
    MotionCommand command;
    command.velocity =
        walkToPose(context.pose, guard, angleOf(context.ball - context.pose.position()),
                   speedOr(spec_.speed, context.limits), context.limits);
    return command;
  }

 private:
  static MotionSpec withoutRepeat(MotionSpec spec) {
    spec.repeat = false;
    return spec;
  }

  MotionSpec spec_;
  CurveApproachMotion clearing_;
  bool isClearing_ = false;
  double sign_ = -1.0;
  double goalLineX_ = 0.0;
  Eigen::Vector2d home_ = Eigen::Vector2d::Zero();
  Region zone_;
  double guardHalfWidth_ = 0.75;
};

// Walks to random targets in its region, steering away from every object it comes within
// clearance + kAvoidRange of; a target it cannot reach within kGiveUp is replaced.
class RandomWalkMotion final : public Motion {
 public:
  RandomWalkMotion(const MotionSpec& spec, const grid::FieldGeometry& field) : spec_(spec) {
    if (spec.region) {
      region_ = *spec.region;
    } else {
      const grid::FieldDimensions& d = field.dimensions();
      region_.min = {-0.5 * d.fieldLength + 0.3, -0.5 * d.fieldWidth + 0.3};
      region_.max = {0.5 * d.fieldLength - 0.3, 0.5 * d.fieldWidth - 0.3};
    }
  }
  MotionType type() const override { return MotionType::RandomWalk; }

  MotionCommand update(const MotionContext& context) override {
    const Eigen::Vector2d p = context.pose.position();
    const double distance = hasTarget_ ? (target_ - p).norm() : 0.0;
    if (!hasTarget_ || distance < 0.15 || context.time - progressTime_ > kGiveUp) {
      pickTarget(context);
    } else if (distance < bestDistance_ - 0.05) {
      bestDistance_ = distance;
      progressTime_ = context.time;
    }
    const double speed = speedOr(spec_.speed, context.limits);
    Eigen::Vector2d wanted = unitOr(target_ - p, Eigen::Vector2d::Zero()) * speed;
    // Repulsion grows linearly as the gap closes below clearance + kAvoidRange.
    const double range = spec_.clearance + kAvoidRange;
    for (const WorldObject& o : context.objects) {
      if (o.id == context.self || !o.obstacle) {
        continue;
      }
      const Contact c = o.footprint.contact(p);
      const double gap = c.distance - context.radius;
      if (gap < range) {
        wanted += c.normal * (2.0 * speed * (range - gap) / range);
      }
    }
    MotionCommand command;
    if (wanted.norm() > 1e-6) {
      command.velocity =
          walkCommand(context.pose, wanted.normalized() * speed, angleOf(wanted), context.limits);
    }
    return command;
  }

 private:
  static constexpr double kAvoidRange = 0.3;  // m
  static constexpr double kGiveUp = 6.0;      // s without progress

  void pickTarget(const MotionContext& context) {
    for (int attempt = 0; attempt < 32; ++attempt) {
      const Eigen::Vector2d candidate(context.rng->uniform(region_.min.x(), region_.max.x()),
                                      context.rng->uniform(region_.min.y(), region_.max.y()));
      const Footprint here = Footprint::circle(candidate, context.radius);
      bool free = true;
      for (const WorldObject& o : context.objects) {
        if (o.id != context.self && o.obstacle && separation(here, o.footprint) < spec_.clearance) {
          free = false;
          break;
        }
      }
      target_ = candidate;
      if (free) {
        break;
      }
    }
    hasTarget_ = true;
    bestDistance_ = (target_ - context.pose.position()).norm();
    progressTime_ = context.time;
  }

  MotionSpec spec_;
  Region region_;
  Eigen::Vector2d target_ = Eigen::Vector2d::Zero();
  bool hasTarget_ = false;
  double bestDistance_ = 0.0;
  double progressTime_ = 0.0;
};

Eigen::Vector2d defaultKickTarget(const grid::FieldGeometry& field, GoalSide defended) {
  const double x = 0.5 * field.dimensions().fieldLength;
  return {defended == GoalSide::Own ? x : -x, 0.0};
}

}  // namespace

std::string_view toString(MotionType type) {
  switch (type) {
    case MotionType::Standing:
      return "standing";
    case MotionType::RectangleAroundBall:
      return "rectangle-around-ball";
    case MotionType::CurveApproach:
      return "curve-approach";
    case MotionType::Goalie:
      return "goalie";
    case MotionType::RandomWalk:
      return "random-walk";
  }
  return "unknown";
}

Eigen::Vector3d clampToLimits(const Eigen::Vector3d& command, const WalkLimits& limits) {
  double scale = 1.0;
  const double forwardLimit = command.x() >= 0.0 ? limits.maxForwardSpeed : limits.maxBackwardSpeed;
  if (std::abs(command.x()) > forwardLimit) {
    scale = std::min(scale, forwardLimit / std::abs(command.x()));
  }
  if (std::abs(command.y()) > limits.maxSidewaysSpeed) {
    scale = std::min(scale, limits.maxSidewaysSpeed / std::abs(command.y()));
  }
  return {scale * command.x(), scale * command.y(),
          std::clamp(command.z(), -limits.maxTurnSpeed, limits.maxTurnSpeed)};
}

Eigen::Vector3d walkCommand(const grid::Pose2& pose, const Eigen::Vector2d& worldVelocity,
                            double heading, const WalkLimits& limits) {
  const Eigen::Vector2d local = Eigen::Rotation2Dd(-pose.theta) * worldVelocity;
  const double turn = kHeadingGain * grid::normalizeAngle(heading - pose.theta);
  return clampToLimits({local.x(), local.y(), turn}, limits);
}

std::unique_ptr<Motion> makeMotion(const MotionSpec& spec, const grid::FieldGeometry& field,
                                   const Eigen::Vector2d& initialBall) {
  switch (spec.type) {
    case MotionType::Standing:
      return std::make_unique<StandingMotion>();
    case MotionType::RectangleAroundBall:
      return std::make_unique<RectangleAroundBallMotion>(
          spec.centre.value_or(initialBall), spec.rectangleSize, spec.clockwise, spec.speed);
    case MotionType::CurveApproach:
      return std::make_unique<CurveApproachMotion>(
          spec.kickTarget.value_or(defaultKickTarget(field, spec.goal)), spec);
    case MotionType::Goalie:
      return std::make_unique<GoalieMotion>(spec, field);
    case MotionType::RandomWalk:
      return std::make_unique<RandomWalkMotion>(spec, field);
  }
  return std::make_unique<StandingMotion>();
}

}  // namespace world
