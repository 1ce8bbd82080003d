// The fixed head behaviours of 4.4 and the fallback rule of 6.3.1.
#include "gaze/head_behaviors.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gaze {
namespace {

const grid::CameraModel kCamera;

HeadContext context(double time, const grid::PanTilt& head, const Eigen::Vector2d& ball,
                    double validity = 1.0) {
  HeadContext c;
  c.time = time;
  c.head.pan = head.pan;
  c.head.tilt = head.tilt;
  c.ball.position = ball;
  c.ball.validity = validity;
  return c;
}

TEST(HeadBehaviors, ResolveGivesAllThreeForms) {
  // Robot at (1, 0) facing +y. A world point 2 m ahead: (1, 2) is robot (2, 0), looked at
  // with pan 0 and tilt atan(0.5/2) = 0.244979.
  const grid::Pose2 pose{1.0, 0.0, M_PI / 2};
  const GazeTarget t = resolveTarget(HeadCommand::worldPoint({1.0, 2.0}), kCamera, pose);
  EXPECT_NEAR(t.robot.x(), 2.0, 1e-9);
  EXPECT_NEAR(t.robot.y(), 0.0, 1e-9);
  EXPECT_NEAR(t.angles.pan, 0.0, 1e-9);
  EXPECT_NEAR(t.angles.tilt, 0.244979, 1e-6);
  // Angles back to the ground: tilt atan(0.5/2) looks 2 m ahead.
  const GazeTarget a =
      resolveTarget(HeadCommand::headAngles({0.0, std::atan(0.25)}), kCamera, pose);
  EXPECT_NEAR(a.world.x(), 1.0, 1e-9);
  EXPECT_NEAR(a.world.y(), 2.0, 1e-9);
}

TEST(HeadBehaviors, LookStraightAndLookAt) {
  HeadBehaviors b(kCamera);
  const HeadContext c = context(0.0, {}, {1.0, 0.0});
  // look_straight: the ground 1.5 m ahead, tilt atan(0.5/1.5) = 0.321751.
  const HeadCommand s = b.run(HeadBehavior::LookStraight, c);
  EXPECT_EQ(s.kind, HeadCommand::Kind::Angles);
  EXPECT_NEAR(s.angles.pan, 0.0, 1e-12);
  EXPECT_NEAR(s.angles.tilt, 0.321751, 1e-6);
  const HeadCommand at = b.run(HeadBehavior::LookAt, c, Eigen::Vector2d(0.5, 0.5));
  EXPECT_EQ(at.kind, HeadCommand::Kind::RobotPoint);
  EXPECT_EQ(at.point, Eigen::Vector2d(0.5, 0.5));
  const HeadCommand ball = b.run(HeadBehavior::LookAtBall, c);
  EXPECT_EQ(ball.kind, HeadCommand::Kind::WorldPoint);
  EXPECT_EQ(ball.point, Eigen::Vector2d(1.0, 0.0));
}

TEST(HeadBehaviors, LookInFrontOfPutsTheObjectInTheLowerImage) {
  HeadBehaviors b(kCamera);
  const Eigen::Vector2d object(1.5, 0.4);
  const HeadCommand cmd = b.run(HeadBehavior::LookInFrontOf, context(0.0, {}, {0, 0}), object);
  const auto image = kCamera.projectToImage(cmd.angles, Eigen::Vector3d(object.x(), object.y(), 0));
  ASSERT_TRUE(image);
  EXPECT_NEAR(image->y(), -0.6, 0.02);  // the row asked for; the pan keeps it centred
  EXPECT_NEAR(image->x(), 0.0, 0.02);
}

// Follows the behaviour with a perfect head for `seconds` and returns the waypoints visited.
std::vector<int> follow(HeadBehaviors& b, HeadBehavior behavior, const Eigen::Vector2d& ball,
                        double seconds, grid::PanTilt& head) {
  std::vector<int> visited;
  for (double t = 0.0; t < seconds; t += 1.0 / 30.0) {
    const HeadCommand cmd = b.run(behavior, context(t, head, ball));
    head = resolveTarget(cmd, kCamera, grid::Pose2{}).angles;
    if (visited.empty() || visited.back() != b.waypoint()) {
      visited.push_back(b.waypoint());
    }
  }
  return visited;
}

TEST(HeadBehaviors, LookAroundSweepsTheRectangle) {
  HeadBehaviors b(kCamera);
  grid::PanTilt head;
  // With a perfect head each corner is reached at once and held for the dwell time (0.2 s):
  // about 0.23 s per corner at 30 Hz, so 3 s pass all four corners several times, in order.
  const std::vector<int> visited =
      follow(b, HeadBehavior::LookAround, Eigen::Vector2d::Zero(), 3.0, head);
  ASSERT_GE(visited.size(), 8U);
  for (std::size_t i = 0; i < visited.size(); ++i) {
    EXPECT_EQ(visited[i], static_cast<int>(i % 4));
  }
  const HeadBehaviorParameters& p = b.parameters();
  const HeadCommand c =
      b.run(HeadBehavior::LookAround, context(10.0, head, Eigen::Vector2d::Zero()));
  EXPECT_NEAR(std::abs(c.angles.pan), p.sweepPan, 1e-12);
}

TEST(HeadBehaviors, AWaypointTimesOutWhenTheHeadNeverGetsThere) {
  HeadBehaviors b(kCamera);
  const grid::PanTilt stuck{0.0, 0.3};
  b.run(HeadBehavior::LookAround, context(0.0, stuck, Eigen::Vector2d::Zero()));
  EXPECT_EQ(b.waypoint(), 0);
  b.run(HeadBehavior::LookAround,
        context(1.6, stuck, Eigen::Vector2d::Zero()));  // timeout 1.5 s + dwell 0.2 s
  EXPECT_EQ(b.waypoint(), 0);
  b.run(HeadBehavior::LookAround, context(1.75, stuck, Eigen::Vector2d::Zero()));
  EXPECT_EQ(b.waypoint(), 1);
}

TEST(HeadBehaviors, BallTrackingCornersWhenDistantLateralWhenClose) {
  const HeadBehaviorParameters p;
  {
    HeadBehaviors b(kCamera);
    // Distant ball (2.5 m): the first waypoint puts the ball near an image corner.
    const Eigen::Vector2d ball(2.5, 0.3);
    const grid::PanTilt at = kCamera.lookAt(ball);
    const HeadCommand c = b.run(HeadBehavior::BallTracking, context(0.0, at, ball));
    EXPECT_NEAR(c.angles.pan - at.pan,
                0.5 * kCamera.parameters().horizontalOpeningAngle * p.cornerFraction, 1e-9);
    EXPECT_NEAR(c.angles.tilt - at.tilt,
                -0.5 * kCamera.parameters().verticalOpeningAngle * p.cornerFraction, 1e-9);
    const auto image = kCamera.projectToImage(c.angles, Eigen::Vector3d(ball.x(), ball.y(), 0));
    ASSERT_TRUE(image);
    EXPECT_GT(std::abs(image->x()), 0.5);
    EXPECT_LT(std::abs(image->x()), 1.0);
    EXPECT_GT(std::abs(image->y()), 0.5);
    EXPECT_LT(std::abs(image->y()), 1.0);
  }
  {
    HeadBehaviors b(kCamera);
    // Close ball (0.8 m): the ball first, held for ball-dwell, then up to one side.
    const Eigen::Vector2d ball(0.8, 0.0);
    grid::PanTilt head = kCamera.lookAt(ball);
    std::vector<grid::PanTilt> targets;
    for (double t = 0.0; t < 1.4; t += 1.0 / 30.0) {
      const HeadCommand c = b.run(HeadBehavior::BallTracking, context(t, head, ball));
      head = c.angles;
      targets.push_back(head);
    }
    const grid::PanTilt at = kCamera.lookAt(ball);
    EXPECT_NEAR(targets.front().pan, at.pan, 1e-9);
    EXPECT_NEAR(targets.back().pan, at.pan + p.lateralPan, 1e-9);  // after 1.2 s on the ball
    EXPECT_NEAR(targets.back().tilt, at.tilt - p.lateralTilt, 1e-9);
  }
}

TEST(HeadBehaviors, LookForBallStartsAtTheLastKnownPosition) {
  HeadBehaviors b(kCamera);
  const Eigen::Vector2d ball(1.0, 1.0);
  const HeadCommand c = b.run(HeadBehavior::LookForBall, context(0.0, {}, ball, 0.0));
  const grid::PanTilt at = kCamera.lookAt(ball);
  EXPECT_NEAR(c.angles.pan, at.pan, 1e-9);
  EXPECT_NEAR(c.angles.tilt, at.tilt, 1e-9);
  grid::PanTilt head;
  const std::vector<int> visited = follow(b, HeadBehavior::LookForBall, ball, 3.0, head);
  EXPECT_GE(visited.size(), 5U);  // on to the search sweep
}

TEST(HeadBehaviors, NamesRoundTrip) {
  for (const HeadBehavior b :
       {HeadBehavior::ActiveGaze, HeadBehavior::LookStraight, HeadBehavior::LookLateral,
        HeadBehavior::LookAround, HeadBehavior::LookInFrontOf, HeadBehavior::LookAt,
        HeadBehavior::LookForBall, HeadBehavior::BallTracking, HeadBehavior::LookAtBall,
        HeadBehavior::Hold}) {
    EXPECT_EQ(headBehaviorFromString(toString(b)), b);
  }
  EXPECT_FALSE(headBehaviorFromString("look_everywhere"));
}

TEST(FallbackRule, HysteresisAndPriorities) {
  FallbackRule rule;
  const FallbackThresholds t{0.3, 0.5, 0.1, 0.8};  // localization lost / back, ball lost / back
  grid::RobotState robot;
  grid::BallModel ball;
  ball.validity = 1.0;
  robot.localizationReliability = 0.45;
  EXPECT_EQ(rule.update(robot, ball, t), FallbackReason::None);
  robot.localizationReliability = 0.25;
  EXPECT_EQ(rule.update(robot, ball, t), FallbackReason::LocalizationLost);
  robot.localizationReliability = 0.45;  // above "lost", below "recovered": still lost
  EXPECT_EQ(rule.update(robot, ball, t), FallbackReason::LocalizationLost);
  robot.localizationReliability = 0.55;
  EXPECT_EQ(rule.update(robot, ball, t), FallbackReason::None);
  ball.validity = 0.05;
  EXPECT_EQ(rule.update(robot, ball, t), FallbackReason::BallLost);
  ball.validity = 0.5;
  EXPECT_EQ(rule.update(robot, ball, t), FallbackReason::BallLost);
  robot.localizationReliability = 0.1;  // both lost: localization first
  EXPECT_EQ(rule.update(robot, ball, t), FallbackReason::LocalizationLost);
  robot.localizationReliability = 0.9;
  ball.validity = 1.0;  // seen again
  EXPECT_EQ(rule.update(robot, ball, t), FallbackReason::None);
  robot.fallen = true;
  EXPECT_EQ(rule.update(robot, ball, t), FallbackReason::Fallen);
  EXPECT_EQ(FallbackRule::behaviorFor(FallbackReason::LocalizationLost), HeadBehavior::LookAround);
  EXPECT_EQ(FallbackRule::behaviorFor(FallbackReason::BallLost), HeadBehavior::LookForBall);
  EXPECT_EQ(FallbackRule::behaviorFor(FallbackReason::Fallen), HeadBehavior::Hold);
  // NaN reads as lost.
  robot.fallen = false;
  robot.localizationReliability = std::nan("");
  EXPECT_EQ(rule.update(robot, ball, t), FallbackReason::LocalizationLost);
}

}  // namespace
}  // namespace gaze
