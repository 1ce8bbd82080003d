// Self-localization reliability (rises with landmarks in view, decays otherwise), the error
// that follows it, and the failures of 6.2.1: jumps and falls.
#include <gtest/gtest.h>

#include <cmath>

#include "test_helpers.hpp"

namespace world {
namespace {

TEST(Localization, ReliabilityRisesWithLandmarksInView) {
  Scenario s = test::standingRobot(false);
  // At (−2, 0) facing +x the own penalty mark (0.8 m) and the kick-off point (2 m) are in the
  // image; poles (50° aside) and goal posts (5.05 m) are not.
  s.robots[0].placement.position = Eigen::Vector2d(-2.0, 0.0);
  s.parameters.localization.initialReliability = 0.2;
  World w(s);
  for (int i = 0; i < 30; ++i) {
    w.step();
    ASSERT_EQ(w.frame(0).landmarks.size(), 2U);
  }
  // Two landmarks: rate 2·1.5/s, so after 1 s r = 1 − 0.8·e⁻³ = 0.960171.
  EXPECT_NEAR(w.frame(0).state.localizationReliability, 1.0 - 0.8 * std::exp(-3.0), 1e-9);
  // σ = 0.03 + 0.47·(1 − r) m on x and y.
  const double sigma = 0.03 + 0.47 * 0.8 * std::exp(-3.0);
  EXPECT_NEAR(std::sqrt(w.frame(0).state.covariance(0, 0)), sigma, 1e-9);
  // The measured landmark positions are close to the truth (robot frame).
  const RobotFrame& f = w.frame(0);
  for (const LandmarkPercept& l : f.landmarks) {
    const Eigen::Vector2d truth = f.truth.pose.transform().inverse() *
                                  w.landmarks()[static_cast<std::size_t>(l.landmark)].position;
    EXPECT_LT((l.position - truth).norm(), 0.15);
  }
}

TEST(Localization, ReliabilityDecaysWithoutLandmarksAndTheErrorGrows) {
  Scenario s = test::standingRobot(false);
  s.robots[0].placement.heading = M_PI / 2.0;  // at (−2, 0.6) facing +y: no landmark in view
  World w(s);
  double previous = 0.8;
  for (int i = 0; i < 30; ++i) {
    w.step();
    ASSERT_TRUE(w.frame(0).landmarks.empty());
    EXPECT_LT(w.frame(0).state.localizationReliability, previous);
    previous = w.frame(0).state.localizationReliability;
  }
  EXPECT_NEAR(previous, 0.8 * std::exp(-0.05), 1e-9);  // standing: 0.05/s
}

TEST(Localization, ReportedCovarianceMatchesTheErrorInjected) {
  Scenario s = test::standingRobot(false);
  s.robots[0].placement.heading = M_PI / 2.0;
  s.parameters.localization.decayRate = 0.0;  // keep σ constant: r = 0.8
  s.parameters.obstaclePerceptor.scanlineCount = 1;
  World w(s, 21);
  double squares = 0.0;
  double headingSquares = 0.0;
  const int n = 9000;  // 300 s, some 150 correlation times
  for (int i = 0; i < n; ++i) {
    w.step();
    const RobotFrame& f = w.frame(0);
    squares += f.truth.poseError.x() * f.truth.poseError.x();
    headingSquares += f.truth.poseError.z() * f.truth.poseError.z();
    EXPECT_DOUBLE_EQ(f.state.pose.x, f.truth.pose.x + f.truth.poseError.x());
  }
  const double sigma = 0.03 + 0.47 * 0.2;
  EXPECT_NEAR(std::sqrt(squares / n), sigma, 0.2 * sigma);
  const double headingSigma = 0.02 + 0.33 * 0.2;
  EXPECT_NEAR(std::sqrt(headingSquares / n), headingSigma, 0.2 * headingSigma);
}

TEST(Localization, JumpsAreFlaggedAndMoveTheEstimate) {
  Scenario s = test::standingRobot(false);
  s.robots[0].failures.jumpTimes = {1.0};
  s.robots[0].failures.jumpDistance = 1.0;
  s.robots[0].failures.jumpDuration = 2.0;
  World w(s);
  std::vector<double> flagged;
  double errorDuringJump = 0.0;
  for (int i = 0; i < 120; ++i) {
    w.step();
    const RobotFrame& f = w.frame(0);
    if (f.state.poseJumped) {
      flagged.push_back(w.time());
    }
    if (std::abs(w.time() - 2.0) < 1e-9) {
      errorDuringJump = f.truth.poseError.head<2>().norm();
    }
  }
  ASSERT_EQ(flagged.size(), 2U);
  EXPECT_NEAR(flagged[0], 1.0, 1e-9);  // the step that reaches t = 1 s
  EXPECT_NEAR(flagged[1], 3.0, 1e-9);  // and the jump back 2 s later
  EXPECT_GT(errorDuringJump, 0.7);     // 1 m offset plus the ordinary error
  EXPECT_LT(w.frame(0).truth.poseError.head<2>().norm(), 0.5);
}

TEST(Localization, FallenRobotsProduceNoPerceptsAndDoNotWalk) {
  Scenario s = test::standingRobot(false);
  s.robots[0].motion.type = MotionType::RandomWalk;
  s.robots[0].failures.fallTimes = {1.0};
  s.robots[0].failures.fallDuration = 2.0;
  World w(s);
  grid::Pose2 whenFallen;
  for (int i = 0; i < 120; ++i) {
    w.step();
    const RobotFrame& f = w.frame(0);
    const bool lying = w.time() > 1.0 - 1e-9 && w.time() < 3.0 - 1e-9;
    EXPECT_EQ(f.state.fallen, lying) << "t = " << w.time();
    EXPECT_EQ(f.perceived, !lying);
    if (lying) {
      EXPECT_TRUE(f.camera.scanlines.empty());
      EXPECT_FALSE(f.ballPercept.has_value());
      if (std::abs(w.time() - 1.0) < 1e-9) {
        whenFallen = f.truth.pose;
      }
      EXPECT_EQ(f.truth.pose.x, whenFallen.x);
      EXPECT_EQ(f.truth.pose.y, whenFallen.y);
    } else {
      EXPECT_EQ(f.camera.scanlines.size(), 60U);
    }
  }
}

}  // namespace
}  // namespace world
