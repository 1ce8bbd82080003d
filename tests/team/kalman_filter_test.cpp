// Constant-velocity Kalman filter and prediction confidence (8.1: prediction with a system model).
#include "team/kalman_filter.hpp"

#include <gtest/gtest.h>

#include <random>

#include "team/team_parameters.hpp"

namespace team {
namespace {

TEST(ConstantVelocityKalmanFilter, TransitionAndProcessNoiseOfOneStep) {
  const ConstantVelocityKalmanFilter filter(1.0);
  const Eigen::Matrix4d f = ConstantVelocityKalmanFilter::transition(0.5);
  EXPECT_DOUBLE_EQ(f(0, 2), 0.5);
  EXPECT_DOUBLE_EQ(f(1, 3), 0.5);
  EXPECT_DOUBLE_EQ(f(0, 1), 0.0);
  const Eigen::Matrix4d q = filter.processNoise(0.5);
  EXPECT_DOUBLE_EQ(q(0, 0), 0.015625);  // dt⁴/4
  EXPECT_DOUBLE_EQ(q(0, 2), 0.0625);    // dt³/2
  EXPECT_DOUBLE_EQ(q(2, 2), 0.25);      // dt²
  EXPECT_DOUBLE_EQ(q(0, 1), 0.0);
}

TEST(ConstantVelocityKalmanFilter, PredictAndUpdateByHand) {
  ConstantVelocityKalmanFilter filter(1.0);
  filter.reset(0.0, {0.0, 0.0}, Eigen::Matrix2d::Identity(), 1.0);  // P = I
  // Predicted to 0.5 s: P_xx = 1 + 0.25 + 0.015625, P_xv = 0.5 + 0.0625, P_vv = 1 + 0.25.
  const auto p = filter.predicted(0.5);
  EXPECT_DOUBLE_EQ(p.covariance(0, 0), 1.265625);
  EXPECT_DOUBLE_EQ(p.covariance(0, 2), 0.5625);
  EXPECT_DOUBLE_EQ(p.covariance(2, 2), 1.25);
  EXPECT_DOUBLE_EQ(filter.time(), 0.0);  // predicted() leaves the filter alone
  // Measured at (1, 0) with R = I: S = 2.265625, K = (1.265625, 0.5625)/S along x.
  ASSERT_TRUE(filter.update(0.5, {1.0, 0.0}, Eigen::Matrix2d::Identity()));
  EXPECT_NEAR(filter.state()(0), 1.265625 / 2.265625, 1e-12);  // 0.558621
  EXPECT_NEAR(filter.state()(2), 0.5625 / 2.265625, 1e-12);    // 0.248276
  EXPECT_NEAR(filter.state()(1), 0.0, 1e-12);
  EXPECT_NEAR(filter.covariance()(0, 0), 1.265625 / 2.265625, 1e-12);
  EXPECT_NEAR(filter.covariance()(0, 2), 0.5625 / 2.265625, 1e-12);
  EXPECT_NEAR(filter.covariance()(2, 2), 1.25 - 0.5625 * 0.5625 / 2.265625, 1e-12);  // 1.110345
  EXPECT_DOUBLE_EQ(filter.time(), 0.5);
}

TEST(ConstantVelocityKalmanFilter, IgnoresLateAndNonFiniteMeasurements) {
  ConstantVelocityKalmanFilter filter(1.0);
  EXPECT_TRUE(filter.update(1.0, {1.0, 1.0}, Eigen::Matrix2d::Identity() * 0.01));  // starts it
  EXPECT_FALSE(filter.update(0.5, {5.0, 5.0}, Eigen::Matrix2d::Identity() * 0.01));
  EXPECT_FALSE(filter.update(1.1, {std::nan(""), 5.0}, Eigen::Matrix2d::Identity() * 0.01));
  EXPECT_DOUBLE_EQ(filter.state()(0), 1.0);
  EXPECT_DOUBLE_EQ(filter.time(), 1.0);
}

TEST(PredictionConfidence, IsTheRatioOfTheOneSigmaAreas) {
  const Eigen::Matrix2d r = Eigen::Matrix2d::Identity() * 0.01;
  EXPECT_DOUBLE_EQ(predictionConfidence(r, r), 1.0);
  // det P = 0.04·0.01, det R = 0.01²: sqrt(1/4) = 0.5, i.e. one bit of entropy gained
  // (½·log2 4) and the Gaussian estimator's 1 − 0.5 = 0.5 bits at the object.
  EXPECT_DOUBLE_EQ(predictionConfidence(Eigen::Vector2d(0.04, 0.01).asDiagonal(), r), 0.5);
  EXPECT_DOUBLE_EQ(predictionConfidence(r * 0.5, r), 1.0);  // better than a measurement: 1
  EXPECT_DOUBLE_EQ(predictionConfidence(Eigen::Matrix2d::Zero(), r), 0.0);
}

// A ball rolling with the simulated world's friction (0.6 m/s², which the constant-velocity
// model does not know), seen at 30 Hz with 2 cm noise for 1 s, then predicted 0.3 s ahead, for
// 20 noise seeds. Tolerance 0.15 m per run: the unmodelled deceleration alone moves the ball
// ½·0.6·0.3² = 0.027 m off a constant-velocity path, the filter's velocity lags the decelerating
// ball by about a·τ with τ ≈ 0.3 s (0.18 m/s, 0.05 m over 0.3 s), and the velocity noise adds up
// to about 0.06 m (3σ). On average the error stays below 0.09 m, a third of what holding the
// last position would cost (the ball rolls 0.25 m in those 0.3 s).
TEST(BallPredictor, RollingBallPredictionStaysWithinTolerance) {
  const Eigen::Vector2d start(-1.0, 0.5);
  const Eigen::Vector2d v0(1.5, -0.3);
  const double a = 0.6;
  const Eigen::Vector2d along = v0.normalized();
  const auto truth = [&](double t) {
    const double speed = v0.norm();
    const double tStop = speed / a;
    const double s = t < tStop ? speed * t - 0.5 * a * t * t : 0.5 * speed * tStop;
    return Eigen::Vector2d(start + s * along);
  };
  const Eigen::Matrix2d r = Eigen::Matrix2d::Identity() * 0.02 * 0.02;
  double sum = 0.0;
  constexpr int kSeeds = 20;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    std::mt19937 rng(static_cast<unsigned>(seed));
    std::normal_distribution<double> noise(0.0, 0.02);
    BallPredictor ball(TeamParameters{}.ballAccelerationStdDev);
    double t = 0.0;
    for (int i = 0; i <= 30; ++i) {
      t = i / 30.0;
      ball.observe(t, truth(t) + Eigen::Vector2d(noise(rng), noise(rng)), r);
    }
    const grid::MapObjectModel now = ball.model(t);
    const grid::MapObjectModel later = ball.model(t + 0.3);
    const double error = (later.position - truth(t + 0.3)).norm();
    EXPECT_LT((now.position - truth(t)).norm(), 0.04) << seed;
    EXPECT_LT(error, 0.15) << seed;
    EXPECT_LT(error, (now.position - truth(t + 0.3)).norm()) << "worse than holding, " << seed;
    sum += error;
    // The prediction grows uncertain, so the ball's entropy (1 − confidence) grows.
    EXPECT_GT(later.covariance->trace(), now.covariance->trace());
    EXPECT_LT(later.confidence, now.confidence);
    EXPECT_DOUBLE_EQ(later.time, t);  // the data's source time is the last percept's
    const grid::BallModel asBallModel = ball.ballModel(t + 0.3);
    EXPECT_EQ(asBallModel.position, later.position);
    EXPECT_DOUBLE_EQ(asBallModel.validity, later.confidence);
    // The constant-velocity filter lags the decelerating ball by about a·τ.
    EXPECT_NEAR(asBallModel.velocity.norm(), v0.norm() - a * t, 0.25) << seed;
  }
  EXPECT_LT(sum / kSeeds, 0.09);
  ::testing::Test::RecordProperty("mean_prediction_error_m", std::to_string(sum / kSeeds));
  // Before any percept the model says nothing.
  EXPECT_DOUBLE_EQ(BallPredictor().model(1.0).confidence, 0.0);
}

TEST(BallPredictor, ConstantVelocityBallIsPredictedWithinThreeSigma) {
  BallPredictor ball(0.1);
  const Eigen::Matrix2d r = Eigen::Matrix2d::Identity() * 1e-4;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.01);
  const Eigen::Vector2d v(0.8, 0.4);
  for (int i = 0; i <= 30; ++i) {
    const double t = i / 30.0;
    ball.observe(t, t * v + Eigen::Vector2d(noise(rng), noise(rng)), r);
  }
  const grid::MapObjectModel later = ball.model(1.5);
  const Eigen::Vector2d error = later.position - 1.5 * v;
  EXPECT_LT(std::abs(error.x()), 3.0 * std::sqrt((*later.covariance)(0, 0)));
  EXPECT_LT(std::abs(error.y()), 3.0 * std::sqrt((*later.covariance)(1, 1)));
}

}  // namespace
}  // namespace team
