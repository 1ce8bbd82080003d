// The ball: rolling with friction (stops after v²/2a), kicks, bounces; ball percepts and the
// ball model whose validity decays while the ball is unseen.
#include "world/ball.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_helpers.hpp"

namespace world {
namespace {

const double kBallRadius = BallParameters{}.radius;

TEST(Ball, DefaultSizeIsTheOneBallDiameterOfTheField) {
  EXPECT_EQ(2.0 * kBallRadius, grid::kBallDiameter);
}

TEST(Ball, RollsWithFrictionAndStopsAfterVSquaredOverTwoA) {
  Ball ball(BallParameters{}, {{0.0, 0.0}, {0.0, 0.0}}, {3.7, 2.7});
  ball.kick({1.2, 0.0});
  const double dt = 1.0 / 30.0;
  // After 1 s at 0.6 m/s²: v = 0.6 m/s, s = 1.2 − 0.3 = 0.9 m.
  for (int i = 0; i < 30; ++i) {
    ball.step(dt, {});
  }
  EXPECT_NEAR(ball.state().velocity.x(), 0.6, 1e-9);
  EXPECT_NEAR(ball.state().position.x(), 0.9, 1e-9);
  // It stops after 1.2² / (2·0.6) = 1.2 m, 2 s after the kick.
  for (int i = 0; i < 60; ++i) {
    ball.step(dt, {});
  }
  EXPECT_EQ(ball.state().velocity.norm(), 0.0);
  EXPECT_NEAR(ball.state().position.x(), 1.2, 1e-9);
  EXPECT_NEAR(ball.state().position.y(), 0.0, 1e-12);
}

TEST(Ball, BouncesOffAPoleAndStaysOnTheCarpet) {
  std::vector<WorldObject> objects(1);
  objects[0].id = 0;
  objects[0].footprint = Footprint::circle({1.0, 0.0}, 0.05);
  objects[0].height = 0.6;
  Ball ball(BallParameters{}, {{0.0, 0.0}, {2.0, 0.0}}, {3.7, 2.7});
  for (int i = 0; i < 30; ++i) {
    ball.step(1.0 / 30.0, objects);
    EXPECT_GE((ball.state().position - Eigen::Vector2d(1.0, 0.0)).norm(),
              0.05 + kBallRadius - 1e-9);
  }
  EXPECT_LT(ball.state().velocity.x(), 0.0);  // head-on: thrown back
  Ball wall(BallParameters{}, {{3.0, 2.0}, {3.0, 3.0}}, {3.7, 2.7});
  for (int i = 0; i < 90; ++i) {
    wall.step(1.0 / 30.0, {});
    EXPECT_LE(std::abs(wall.state().position.x()), 3.7 - kBallRadius + 1e-12);
    EXPECT_LE(std::abs(wall.state().position.y()), 2.7 - kBallRadius + 1e-12);
  }
}

TEST(Ball, ScheduledKickMovesTheBallInTheWorld) {
  Scenario s = test::standingRobot(true);
  s.ball.placement.position = Eigen::Vector2d(0.0, -1.5);
  s.ball.kicks.push_back({0.5, {1.0, 0.0}});
  World w(s);
  for (int i = 0; i < 15; ++i) {
    w.step();
  }
  // Kicked in the step that reaches 0.5 s, then rolled for that step.
  EXPECT_NEAR(w.ball().velocity.x(), 1.0 - 0.6 / 30.0, 1e-9);
  EXPECT_NEAR(w.ball().position.x(), (1.0 - 0.5 * 0.6 / 30.0) / 30.0, 1e-9);
}

TEST(Ball, RefereePutsABallThatIsOutBackOntoTheField) {
  Scenario s = test::standingRobot(true);
  s.ball.placement.position = Eigen::Vector2d(2.0, 1.5);
  s.ball.velocity = Eigen::Vector2d(0.0, 1.5);  // rolls 1.875 m: over the touch line at 2 m
  World w(s);
  double outAt = -1.0;
  for (int i = 0; i < 30 * 6; ++i) {
    w.step();
    if (outAt < 0.0 && w.ball().position.y() > 2.0 + kBallRadius) {
      outAt = w.time();
    }
    if (outAt > 0.0 && w.time() < outAt + 2.0 - 1e-9) {
      EXPECT_GT(w.ball().position.y(), 2.0);  // the referee waits 2 s
    }
  }
  ASSERT_GT(outAt, 0.0);
  EXPECT_NEAR(w.ball().position.x(), 2.0, 1e-9);
  EXPECT_NEAR(w.ball().position.y(), 2.0 - 0.3, 1e-9);
  EXPECT_EQ(w.ball().velocity.norm(), 0.0);
}

TEST(BallModel, PerceptsSetValidityToOneAndItDecaysWhileUnseen) {
  Scenario s = test::standingRobot(false);
  s.ball.placement.position = Eigen::Vector2d(-0.8, 0.6);  // 1.2 m ahead of the robot
  s.robots[0].head = {0.0, std::atan2(0.5, 1.2)};
  World w(s, 8);
  int seen = 0;
  for (int i = 0; i < 30; ++i) {
    w.step();
    const RobotFrame& f = w.frame(0);
    if (f.ballPercept) {
      ++seen;
      EXPECT_EQ(f.ballModel.validity, 1.0);
      // Percept in the robot frame within a few σ of the truth (1.2, 0).
      const Eigen::Vector2d e = f.ballPercept->position - Eigen::Vector2d(1.2, 0.0);
      EXPECT_LT(e.dot(f.ballPercept->covariance.inverse() * e), 25.0);
    }
  }
  EXPECT_GT(seen, 20);  // detection probability 0.95
  // The world ball model through the estimated pose: within its covariance of the truth.
  const grid::BallModel& model = w.frame(0).ballModel;
  const Eigen::Vector2d e = model.position - w.ball().position;
  EXPECT_LT(e.norm(), 0.3);
  // Look away (up and to the side): the validity falls by 1/3 per second unseen.
  w.setGazeCommand(0, GazeCommand::headAngles(1.8, -0.2));
  double lastSeen = -1.0;
  for (int i = 0; i < 45; ++i) {
    w.step();
    if (w.frame(0).ballPercept) {
      lastSeen = w.time();
    }
  }
  ASSERT_GT(lastSeen, 0.0);
  EXPECT_NEAR(w.frame(0).ballModel.validity, std::max(0.0, 1.0 - (w.time() - lastSeen) / 3.0),
              1e-9);
  EXPECT_LT(w.frame(0).ballModel.validity, 0.75);
}

}  // namespace
}  // namespace world
