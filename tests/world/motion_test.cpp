// Scripted motions: the rectangle around the ball (7.4, experiment 2), the curve approach with a
// kick (figure 4.6), the goalie clearing its goal area, and the collision-avoiding random walk.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "test_helpers.hpp"

namespace world {
namespace {

double distanceToRectangle(const Eigen::Vector2d& p, const Eigen::Vector2d& half) {
  // Distance to the rectangle's outline centred at the origin.
  const Eigen::Vector2d q = p.cwiseAbs() - half;
  const double outside = q.cwiseMax(0.0).norm();
  const double inside = std::min(std::max(q.x(), q.y()), 0.0);
  return std::abs(outside + inside);
}

TEST(Motion, RectangleAroundTheBallGoesRoundAndStaysOnThePath) {
  Scenario s;
  s.ball.placement.position = Eigen::Vector2d::Zero();
  s.robots.push_back(test::robotAt("robot-1", -1.0, -0.8, 0.0));
  s.robots[0].motion.type = MotionType::RectangleAroundBall;
  s.robots[0].motion.rectangleSize = {2.0, 1.6};
  s.robots[0].perceive = false;
  World w(s);
  double worst = 0.0;
  double turned = 0.0;
  double previous = std::atan2(-0.8, -1.0);
  for (int i = 0; i < 30 * 40; ++i) {
    w.step();
    const Eigen::Vector2d p =
        w.objects()[static_cast<std::size_t>(w.robot(0).object)].footprint.centre;
    worst = std::max(worst, distanceToRectangle(p, {1.0, 0.8}));
    const double angle = std::atan2(p.y(), p.x());
    turned += grid::normalizeAngle(angle - previous);
    previous = angle;
  }
  // It cuts corners by less than the pursuit distance and never strays from the outline.
  EXPECT_LT(worst, 0.15);
  // Perimeter 7.2 m at 0.25 m/s is 28.8 s a lap: in 40 s more than one lap, counter-clockwise.
  EXPECT_GT(turned, 2.0 * M_PI);
  EXPECT_LT(turned, 2.0 * 2.0 * M_PI);
}

TEST(Motion, CurveApproachWalksACurveAndKicksTowardsTheGoal) {
  Scenario s;
  s.ball.placement.position = Eigen::Vector2d(0.5, 0.0);
  // Starting beside the ball and facing away from the goal it has to curve round the ball.
  s.robots.push_back(test::robotAt("robot-1", -0.5, 1.0, M_PI / 2.0));
  s.robots[0].motion.type = MotionType::CurveApproach;
  s.robots[0].motion.repeat = false;
  s.robots[0].perceive = false;
  World w(s);
  const Eigen::Vector2d start(-0.5, 1.0);
  double fastest = 0.0;
  Eigen::Vector2d kickDirection = Eigen::Vector2d::Zero();
  double largestHeadingChange = 0.0;
  for (int i = 0; i < 30 * 40 && fastest < 1.0; ++i) {
    w.step();
    const double speed = w.ball().velocity.norm();
    if (speed > fastest) {
      fastest = speed;
      kickDirection = w.ball().velocity.normalized();
    }
    largestHeadingChange =
        std::max(largestHeadingChange,
                 std::abs(grid::normalizeAngle(w.frame(0).truth.pose.theta - M_PI / 2.0)));
  }
  EXPECT_GT(fastest, 2.0);  // the 2.5 m/s kick
  // Towards the opponent goal's centre (3, 0) from about (0.5, 0).
  EXPECT_GT(kickDirection.x(), 0.99);
  EXPECT_GT(largestHeadingChange, 1.2);  // it turned by more than 70° on the way: a curve
}

TEST(Motion, GoalieClearsTheBallOutOfItsGoalArea) {
  Scenario s;
  s.ball.placement.position = Eigen::Vector2d(-2.6, 0.5);  // in the goal area (x < −2.4)
  s.robots.push_back(test::robotAt("goalie", -2.75, 0.0, 0.0));
  s.robots[0].motion.type = MotionType::Goalie;
  s.robots[0].perceive = false;
  World w(s);
  bool cleared = false;
  for (int i = 0; i < 30 * 30 && !cleared; ++i) {
    w.step();
    cleared = w.ball().velocity.norm() > 2.0;
  }
  ASSERT_TRUE(cleared);
  // Away from the goal's centre (−3, 0): along (0.4, 0.5) give or take the lining up.
  const Eigen::Vector2d direction = w.ball().velocity.normalized();
  EXPECT_GT(direction.dot(Eigen::Vector2d(0.4, 0.5).normalized()), 0.95);
  // Then it goes back to guard its goal line.
  for (int i = 0; i < 30 * 15; ++i) {
    w.step();
  }
  const grid::Pose2 p = w.frame(0).truth.pose;
  EXPECT_NEAR(p.x, -2.75, 0.1);
  EXPECT_LE(std::abs(p.y), 0.75 + 1e-9);
}

TEST(Motion, GoalieGuardsItsLineFacingTheBall) {
  Scenario s;
  s.ball.placement.position = Eigen::Vector2d(0.0, 1.0);  // far away, upfield and left
  s.robots.push_back(test::robotAt("goalie", 2.75, 0.0, M_PI));
  s.robots[0].motion.type = MotionType::Goalie;
  s.robots[0].motion.goal = GoalSide::Opponent;
  s.robots[0].perceive = false;
  World w(s);
  for (int i = 0; i < 30 * 10; ++i) {
    w.step();
  }
  const grid::Pose2 p = w.frame(0).truth.pose;
  // Guard point: x = 3 − 0.25, y = 0.5·ball.y = 0.5; facing the ball.
  EXPECT_NEAR(p.x, 2.75, 0.02);
  EXPECT_NEAR(p.y, 0.5, 0.02);
  EXPECT_NEAR(grid::normalizeAngle(p.theta - std::atan2(1.0 - 0.5, 0.0 - 2.75)), 0.0, 0.05);
}

TEST(Motion, RandomWalkAvoidsCollisions) {
  Scenario s;
  s.ball.placement.position = Eigen::Vector2d(-3.2, -2.4);
  for (int i = 0; i < 4; ++i) {
    RobotSpec r = test::robotAt("walker-" + std::to_string(i), -2.0 + 1.3 * i, 0.3 * i - 0.5, 0.0);
    r.id = i + 1;
    r.motion.type = MotionType::RandomWalk;
    r.motion.region = Region{{-2.0, -1.5}, {2.0, 1.5}};
    r.perceive = false;
    s.robots.push_back(r);
  }
  for (int i = 0; i < 4; ++i) {
    ObjectSpec o;
    o.kind = ObjectKind::Pole;
    o.name = "pole-" + std::to_string(i);
    o.placement.position = Eigen::Vector2d(-1.2 + 0.8 * i, 0.6 * (i % 2) - 0.3);
    o.radius = 0.1;
    s.objects.push_back(o);
  }
  World w(s, 17);
  double closest = std::numeric_limits<double>::infinity();
  double travelled = 0.0;
  std::vector<Eigen::Vector2d> last(4);
  for (std::size_t r = 0; r < 4; ++r) {
    last[r] = w.objects()[static_cast<std::size_t>(w.robot(r).object)].footprint.centre;
  }
  for (int step = 0; step < 30 * 90; ++step) {
    w.step();
    for (std::size_t r = 0; r < 4; ++r) {
      const WorldObject& me = w.objects()[static_cast<std::size_t>(w.robot(r).object)];
      travelled += (me.footprint.centre - last[r]).norm();
      last[r] = me.footprint.centre;
      for (const WorldObject& o : w.objects()) {
        if (o.id != me.id) {
          closest = std::min(closest, separation(me.footprint, o.footprint));
        }
      }
    }
  }
  EXPECT_GT(travelled, 4 * 90 * 0.25 * 0.5);  // they do walk, at least half their top speed
  EXPECT_GT(closest, 0.02) << "a random walker touched something";
}

}  // namespace
}  // namespace world
