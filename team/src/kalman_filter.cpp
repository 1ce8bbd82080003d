#include "team/kalman_filter.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace team {

Eigen::Matrix4d ConstantVelocityKalmanFilter::transition(double dt) {
  Eigen::Matrix4d f = Eigen::Matrix4d::Identity();
  f(0, 2) = dt;
  f(1, 3) = dt;
  return f;
}

ConstantVelocityKalmanFilter::Covariance ConstantVelocityKalmanFilter::processNoise(
    double dt) const {
  const double q = accelerationStdDev_ * accelerationStdDev_;
  const double dt2 = dt * dt;
  Covariance noise = Covariance::Zero();
  for (int i = 0; i < 2; ++i) {
    noise(i, i) = q * dt2 * dt2 / 4.0;
    noise(i, i + 2) = noise(i + 2, i) = q * dt2 * dt / 2.0;
    noise(i + 2, i + 2) = q * dt2;
  }
  return noise;
}

void ConstantVelocityKalmanFilter::reset(double time, const Eigen::Vector2d& position,
                                         const Eigen::Matrix2d& positionCovariance,
                                         double velocityStdDev) {
  time_ = time;
  state_ << position, 0.0, 0.0;
  covariance_ = Covariance::Zero();
  covariance_.topLeftCorner<2, 2>() = positionCovariance;
  covariance_.bottomRightCorner<2, 2>() =
      Eigen::Matrix2d::Identity() * velocityStdDev * velocityStdDev;
  initialised_ = true;
}

ConstantVelocityKalmanFilter::Prediction ConstantVelocityKalmanFilter::predicted(
    double time) const {
  const double dt = std::max(0.0, time - time_);
  const Eigen::Matrix4d f = transition(dt);
  return {f * state_, f * covariance_ * f.transpose() + processNoise(dt)};
}

void ConstantVelocityKalmanFilter::predict(double time) {
  if (!initialised_ || !(time > time_)) {
    return;
  }
  const Prediction p = predicted(time);
  state_ = p.state;
  covariance_ = p.covariance;
  time_ = time;
}

bool ConstantVelocityKalmanFilter::update(double time, const Eigen::Vector2d& position,
                                          const Eigen::Matrix2d& covariance) {
  if (!std::isfinite(time) || !position.allFinite() || !covariance.allFinite()) {
    return false;
  }
  if (!initialised_) {
    reset(time, position, covariance);
    return true;
  }
  if (time < time_) {
    return false;
  }
  predict(time);
  // H = [I 0]: the innovation covariance is P_pp + R, the gain P·Hᵀ·S⁻¹.
  const Eigen::Matrix2d s = covariance_.topLeftCorner<2, 2>() + covariance;
  if (!(s.determinant() > 0.0)) {
    return false;
  }
  const Eigen::Matrix<double, 4, 2> gain = covariance_.leftCols<2>() * s.inverse();
  state_ += gain * (position - state_.head<2>());
  // Joseph form, (I − KH)·P·(I − KH)ᵀ + K·R·Kᵀ: stays symmetric positive definite in floats.
  Eigen::Matrix4d ikh = Eigen::Matrix4d::Identity();
  ikh.leftCols<2>() -= gain;
  covariance_ = ikh * covariance_ * ikh.transpose() + gain * covariance * gain.transpose();
  return true;
}

double predictionConfidence(const Eigen::Matrix2d& predicted, const Eigen::Matrix2d& measurement) {
  const double p = predicted.determinant();
  const double r = measurement.determinant();
  if (!(p > 0.0) || !(r > 0.0)) {
    return 0.0;
  }
  return std::clamp(std::sqrt(r / p), 0.0, 1.0);
}

void BallPredictor::observe(double time, const Eigen::Vector2d& position,
                            const Eigen::Matrix2d& covariance) {
  if (filter_.update(time, position, covariance)) {
    lastMeasurement_ = covariance;
  }
}

grid::MapObjectModel BallPredictor::model(double time, double diameter) const {
  grid::MapObjectModel m;
  m.size = Eigen::Vector2d::Constant(diameter);
  // The source time of the data is that of the last percept (removeOlderThan ages by it).
  m.time = filter_.initialised() ? filter_.time() : time;
  if (!filter_.initialised()) {
    m.confidence = 0.0;
    return m;
  }
  const ConstantVelocityKalmanFilter::Prediction p = filter_.predicted(time);
  m.position = p.position();
  m.covariance = p.positionCovariance();
  m.confidence = predictionConfidence(p.positionCovariance(), lastMeasurement_);
  return m;
}

grid::BallModel BallPredictor::ballModel(double time) const {
  grid::BallModel b;
  b.time = filter_.initialised() ? filter_.time() : time;
  if (!filter_.initialised()) {
    b.validity = 0.0;
    return b;
  }
  const ConstantVelocityKalmanFilter::Prediction p = filter_.predicted(time);
  b.position = p.position();
  b.velocity = p.velocity();
  b.covariance = p.positionCovariance();
  b.validity = predictionConfidence(p.positionCovariance(), lastMeasurement_);
  return b;
}

}  // namespace team
