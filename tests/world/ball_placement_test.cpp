// The ball's placement rule (issue 15, world::BallPlacementRule): experiment 1 draws its ball in
// front of the robot and outside every object's shadow by construction, for every seed, so that
// the evaluation uses its seeds as they come. Checked against the world's own occlusion model
// (OcclusionScene, the shadows the perceptor uses), not against the rule's line-of-sight test.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "test_helpers.hpp"
#include "world/occlusion.hpp"

namespace world {
namespace {

const std::filesystem::path kScenarios = GRIDGAZE_SCENARIO_DIR;

struct Seen {
  bool inFront = false;
  bool hidden = false;
};

// Where experiment 1's ball lies for `seed` as robot-1's camera sees it: in front (|bearing| ≤
// 90°) and whether any point of the ball's ground disc is in a shadow of the scene.
Seen ballAsSeen(const Scenario& scenario, std::uint64_t seed) {
  const World w(scenario, seed);
  const RobotInfo& info = w.robot(0);
  const grid::Pose2 pose = w.frame(0).truth.pose;
  const Eigen::Isometry2d robotTworld = pose.transform().inverse();
  OcclusionScene scene;
  scene.build(w.objects(), robotTworld, info.object, scenario.parameters.camera.height,
              scenario.parameters.camera.maxDistance + 10.0);
  const Eigen::Vector2d ball = robotTworld * w.ball().position;
  Seen s;
  s.inFront = std::abs(std::atan2(ball.y(), ball.x())) <= 0.5 * std::numbers::pi;
  // The ball's centre and its rim on the ground (radius 0.04 m), 16 points.
  const double r = scenario.parameters.ball.radius;
  s.hidden = scene.hidden(ball);
  for (int k = 0; k < 16; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 16.0;
    s.hidden = s.hidden || scene.hidden(ball + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return s;
}

// Every one of 200 seeds: in front and unhidden. Without the rule (placement: anywhere) the same
// scenario puts the ball behind the robot or in a shadow for some of them, so the rule is what
// holds it: the region's x from -2.7 m to the robot's -0.6 m is 39 % of the draws.
TEST(BallPlacement, ExperimentOneBallIsInFrontAndUnhiddenForEverySeed) {
  const Scenario ruled = loadScenario(kScenarios / "experiment-1.yaml");
  ASSERT_EQ(ruled.ball.rule.kind, BallPlacementRule::Kind::InFrontUnshadowed);
  Scenario free = ruled;
  free.ball.rule = BallPlacementRule{};
  int behindOrHidden = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const Seen s = ballAsSeen(ruled, seed);
    EXPECT_TRUE(s.inFront) << "seed " << seed;
    EXPECT_FALSE(s.hidden) << "seed " << seed;
    const Seen f = ballAsSeen(free, seed);
    behindOrHidden += !f.inFront || f.hidden ? 1 : 0;
  }
  // Binomial(200, 0.39): mean 78, σ 6.9; 50 is four σ below.
  EXPECT_GT(behindOrHidden, 50);
}

// The rule holds with a robot turned and an obstacle right in front of it: the ball is never in
// its shadow, and the draw still finds places (the pole hides a narrow wedge only).
TEST(BallPlacement, HoldsForATurnedRobotWithAPoleAhead) {
  Scenario s;
  s.name = "placement";
  s.robots.push_back(test::robotAt("robot-1", 0.5, 0.3, 2.0));
  s.objects.push_back(test::poleRelative("pole", "robot-1", 0.8, 0.0, 0.15, 0.6));
  s.ball.placement.randomRegion = Region{Eigen::Vector2d(-2.7, -1.8), Eigen::Vector2d(2.7, 1.8)};
  s.ball.rule.kind = BallPlacementRule::Kind::InFrontUnshadowed;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    const Seen seen = ballAsSeen(s, seed);
    EXPECT_TRUE(seen.inFront) << "seed " << seed;
    EXPECT_FALSE(seen.hidden) << "seed " << seed;
  }
}

std::string errorKey(const std::string& yaml) {
  try {
    parseScenario(yaml, "test.yaml");
  } catch (const ScenarioError& e) {
    return e.key();
  }
  return "<no error>";
}

TEST(BallPlacement, TheRuleIsReadAndItsMistakesNamed) {
  const Scenario s = parseScenario(R"(
ball: {random-region: [0, -1000, 2000, 1000], placement: in-front-unshadowed, seen-from: b,
       sight-margin: 250}
robots: [{name: a, pose: [0, 0, 0]}, {name: b, id: 2, pose: [-1000, 0, 0]}]
)");
  EXPECT_EQ(s.ball.rule.kind, BallPlacementRule::Kind::InFrontUnshadowed);
  EXPECT_EQ(s.ball.rule.seenFrom, "b");
  EXPECT_DOUBLE_EQ(s.ball.rule.sightMargin, 0.25);
  EXPECT_EQ(errorKey("ball: {random-region: [0, 0, 1, 1], placement: behind}\n"
                     "robots: [{name: a, pose: [0, 0, 0]}]"),
            "ball.placement");
  EXPECT_EQ(errorKey("ball: {position: [0, 0], placement: in-front-unshadowed}\n"
                     "robots: [{name: a, pose: [0, 0, 0]}]"),
            "ball.placement");
  EXPECT_EQ(errorKey("ball: {random-region: [0, 0, 1000, 1000], placement: in-front-unshadowed,"
                     " seen-from: c}\nrobots: [{name: a, pose: [0, 0, 0]}]"),
            "ball.seen-from");
  EXPECT_EQ(errorKey("ball: {random-region: [0, 0, 1000, 1000], seen-from: a}\n"
                     "robots: [{name: a, pose: [0, 0, 0]}]"),
            "ball.seen-from");
  EXPECT_EQ(errorKey("ball: {random-region: [0, 0, 1000, 1000], placement: in-front-unshadowed}"),
            "ball.placement");
}

}  // namespace
}  // namespace world
