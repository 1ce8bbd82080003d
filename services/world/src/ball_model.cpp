#include "world/ball_model.hpp"

#include <algorithm>
#include <cmath>

namespace world {

BallModelFilter::BallModelFilter(const BallModelParameters& parameters) : params_(parameters) {}

void BallModelFilter::predict(double dt) {
  if (dt <= 0.0) {
    return;
  }
  Eigen::Matrix4d f = Eigen::Matrix4d::Identity();
  f(0, 2) = dt;
  f(1, 3) = dt;
  const Eigen::Vector2d velocity = model_.velocity;
  const double speed = velocity.norm();
  model_.position += velocity * dt;
  if (speed > 0.0) {
    model_.velocity = velocity * (std::max(0.0, speed - params_.rollingDeceleration * dt) / speed);
  }
  // White acceleration: Q = σ²·[dt⁴/4, dt³/2; dt³/2, dt²] per axis.
  const double q = params_.accelerationStdDev * params_.accelerationStdDev;
  Eigen::Matrix4d noise = Eigen::Matrix4d::Zero();
  for (int axis = 0; axis < 2; ++axis) {
    noise(axis, axis) = q * dt * dt * dt * dt / 4.0;
    noise(axis, axis + 2) = noise(axis + 2, axis) = q * dt * dt * dt / 2.0;
    noise(axis + 2, axis + 2) = q * dt * dt;
  }
  covariance_ = f * covariance_ * f.transpose() + noise;
}

grid::BallModel BallModelFilter::update(double time, const std::optional<BallPercept>& percept,
                                        const grid::RobotState& robot) {
  const double dt = initialised_ ? time - model_.time : 0.0;
  if (initialised_) {
    predict(dt);
  }
  model_.time = time;
  model_.validity = std::max(0.0, model_.validity - dt / params_.validityDecayTime);
  if (percept) {
    const Eigen::Isometry2d worldTrobot = robot.pose.transform();
    const Eigen::Vector2d z = worldTrobot * percept->position;
    const Eigen::Matrix2d rotation = worldTrobot.rotation();
    // Pose uncertainty: position directly, heading as a lateral error growing with distance.
    const Eigen::Vector2d offset = rotation * percept->position;
    const Eigen::Vector2d lateral(-offset.y(), offset.x());
    const Eigen::Matrix2d r = rotation * percept->covariance * rotation.transpose() +
                              robot.covariance.topLeftCorner<2, 2>() +
                              robot.covariance(2, 2) * lateral * lateral.transpose();
    const Eigen::Vector2d innovation = z - model_.position;
    const Eigen::Matrix2d s = covariance_.topLeftCorner<2, 2>() + r;
    if (!initialised_ || innovation.dot(s.ldlt().solve(innovation)) > params_.resetDistance) {
      model_.position = z;
      model_.velocity.setZero();
      covariance_.setZero();
      covariance_.topLeftCorner<2, 2>() = r;
      covariance_.bottomRightCorner<2, 2>() = Eigen::Matrix2d::Identity();  // (1 m/s)²
      initialised_ = true;
    } else {
      const Eigen::Matrix<double, 4, 2> gain = covariance_.leftCols<2>() * s.inverse();
      Eigen::Vector4d state;
      state << model_.position, model_.velocity;
      state += gain * innovation;
      model_.position = state.head<2>();
      model_.velocity = state.tail<2>();
      covariance_ = (Eigen::Matrix4d::Identity() - gain * Eigen::Matrix<double, 2, 4>::Identity()) *
                    covariance_;
      covariance_ = 0.5 * (covariance_ + covariance_.transpose());
    }
    model_.validity = 1.0;
  }
  model_.covariance = covariance_.topLeftCorner<2, 2>();
  return model_;
}

}  // namespace world
