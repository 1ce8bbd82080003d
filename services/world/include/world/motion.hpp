// Scripted motions of the simulated robots (issue 3): standing; walking a rectangle around the
// ball (7.4, experiment 2); approaching the ball on a curve and kicking it (figure 4.6); a goalie
// clearing its goal area; a random walk that avoids collisions. A motion turns the situation
// into an omnidirectional walk command; the World applies the walk limits and integrates it.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string_view>

#include "grid/field_geometry.hpp"
#include "grid/frames.hpp"
#include "world/objects.hpp"
#include "world/random.hpp"

namespace world {

// Walking speeds of a 2010 KidSize robot (the DD2010 walked at about 0.3 m/s).
struct WalkLimits {
  double maxForwardSpeed = 0.25;   // m/s
  double maxBackwardSpeed = 0.12;  // m/s
  double maxSidewaysSpeed = 0.12;  // m/s
  double maxTurnSpeed = 1.0;       // rad/s
};

// An axis-aligned region of the field (world frame, m).
struct Region {
  Eigen::Vector2d min = Eigen::Vector2d::Zero();
  Eigen::Vector2d max = Eigen::Vector2d::Zero();
  bool contains(const Eigen::Vector2d& p) const {
    return p.x() >= min.x() && p.y() >= min.y() && p.x() <= max.x() && p.y() <= max.y();
  }
};

enum class MotionType : std::uint8_t {
  Standing,
  RectangleAroundBall,
  CurveApproach,
  Goalie,
  RandomWalk,
};
std::string_view toString(MotionType type);

// Which goal a goalie defends: own is the goal at x < 0 (FieldGeometry's goal-own).
enum class GoalSide : std::uint8_t { Own, Opponent };

// All motions' parameters in one description (the scenario's `motion:` entry); each motion
// reads its own. speed 0 means the walk limit.
struct MotionSpec {
  MotionType type = MotionType::Standing;
  double speed = 0.0;  // m/s
  // rectangle-around-ball: rectangle of this size centred on `centre` (default: where the
  // ball lies at the start), walked counter-clockwise unless `clockwise`.
  Eigen::Vector2d rectangleSize{2.0, 1.6};
  std::optional<Eigen::Vector2d> centre;
  bool clockwise = false;
  // curve-approach (and a goalie's clearing): where kicks go (default: the centre of the goal
  // the robot's team does not defend, see `goal`; a goalie kicks away from its goal), how hard,
  // how far behind the ball the robot lines up (default: just within kicking reach), the pause
  // after a kick, and whether it approaches again afterwards.
  std::optional<Eigen::Vector2d> kickTarget;  // default: centre of the goal not defended
  double kickSpeed = 2.5;                     // m/s
  std::optional<double> behindDistance;       // m, centre of robot to centre of ball
  double pauseAfterKick = 2.0;                // s
  bool repeat = true;
  // goalie: the goal it defends (for curve-approach: the goal its team defends) and how far
  // around the goal area it clears the ball.
  GoalSide goal = GoalSide::Own;
  double clearMargin = 0.4;  // m
  // random-walk: where it picks its targets (default: the field less 0.3 m) and the clearance
  // it keeps to other objects.
  std::optional<Region> region;
  double clearance = 0.25;  // m
};

// What a motion may look at (ground truth: the motions are the script, not robots' behaviour).
struct MotionContext {
  double time = 0.0;  // s, before the step
  double dt = 0.0;    // s
  grid::Pose2 pose;   // worldTrobot
  int self = -1;      // own WorldObject id
  double radius = 0.0;
  Eigen::Vector2d ball = Eigen::Vector2d::Zero();
  Eigen::Vector2d ballVelocity = Eigen::Vector2d::Zero();
  double ballRadius = 0.0;
  double kickReach = 0.0;  // m beyond touching the ball within which a kick reaches it
  std::span<const WorldObject> objects;
  const grid::FieldGeometry* field = nullptr;
  WalkLimits limits;
  Random* rng = nullptr;
};

struct MotionCommand {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // robot frame: forward, left, turn
  bool kick = false;
  Eigen::Vector2d kickVelocity = Eigen::Vector2d::Zero();  // world frame, m/s
};

class Motion {
 public:
  virtual ~Motion() = default;
  virtual MotionType type() const = 0;
  virtual MotionCommand update(const MotionContext& context) = 0;
};

// `initialBall` fixes the rectangle's default centre.
std::unique_ptr<Motion> makeMotion(const MotionSpec& spec, const grid::FieldGeometry& field,
                                   const Eigen::Vector2d& initialBall);

// Robot-frame walk command that moves with world velocity `worldVelocity` while turning
// towards `heading`, scaled into the walk limits (direction kept).
Eigen::Vector3d walkCommand(const grid::Pose2& pose, const Eigen::Vector2d& worldVelocity,
                            double heading, const WalkLimits& limits);
// The same command clamped into the limits (what the World applies to any motion's output).
Eigen::Vector3d clampToLimits(const Eigen::Vector3d& command, const WalkLimits& limits);

}  // namespace world
