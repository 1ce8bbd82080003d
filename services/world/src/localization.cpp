#include "world/localization.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace world {

SelfLocalization::SelfLocalization(const LocalizationParameters& parameters,
                                   const FailureParameters& failures, Random& rng)
    : params_(parameters),
      jumpDistance_(failures.jumpDistance),
      jumpAngle_(failures.jumpAngle),
      reliability_(std::clamp(parameters.initialReliability, 0.0, 1.0)),
      unitError_(rng.normal(), rng.normal(), rng.normal()) {}

Eigen::Vector3d SelfLocalization::stdDev() const {
  const double loss = 1.0 - reliability_;
  const double position =
      params_.minPositionStdDev + (params_.maxPositionStdDev - params_.minPositionStdDev) * loss;
  const double heading =
      params_.minHeadingStdDev + (params_.maxHeadingStdDev - params_.minHeadingStdDev) * loss;
  return {position, position, heading};
}

grid::RobotState SelfLocalization::update(double time, double dt, const grid::Pose2& truePose,
                                          int landmarksInView, bool walking,
                                          const FailureEvents& events, Random& rng) {
  if (landmarksInView > 0) {
    const double rate = params_.riseRate * std::min(landmarksInView, 3);
    reliability_ += (1.0 - reliability_) * (1.0 - std::exp(-rate * dt));
  } else {
    const double rate = walking ? params_.walkingDecayRate : params_.decayRate;
    reliability_ *= std::exp(-rate * dt);
  }
  if (events.fallStarts) {
    reliability_ *= params_.fallReliabilityFactor;
  }
  if (events.jumpStarts) {
    reliability_ -= params_.jumpReliabilityLoss;
    const double direction = rng.uniform(-std::numbers::pi, std::numbers::pi);
    jumpOffset_ = {jumpDistance_ * std::cos(direction), jumpDistance_ * std::sin(direction),
                   rng.uniform(-1.0, 1.0) * jumpAngle_};
  }
  if (events.jumpEnds) {
    jumpOffset_.setZero();
  }
  reliability_ = std::clamp(reliability_, 0.0, 1.0);

  const double a = std::exp(-dt / std::max(params_.errorCorrelationTime, 1e-6));
  const double b = std::sqrt(1.0 - a * a);
  for (int i = 0; i < 3; ++i) {
    unitError_[i] = a * unitError_[i] + b * rng.normal();
  }
  const Eigen::Vector3d sigma = stdDev();
  error_ = sigma.cwiseProduct(unitError_) + jumpOffset_;

  grid::RobotState state;
  state.time = time;
  state.pose = {truePose.x + error_.x(), truePose.y + error_.y(),
                grid::normalizeAngle(truePose.theta + error_.z())};
  state.covariance = sigma.cwiseAbs2().asDiagonal();
  state.localizationReliability = reliability_;
  state.fallen = events.fallen;
  state.poseJumped = events.jumpStarts || events.jumpEnds;
  return state;
}

}  // namespace world
