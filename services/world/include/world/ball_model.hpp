// The robot's ball model (issue 3; the ball validity of 4.4 and 7.4, confidence of [32]): a
// Kalman filter on position and velocity in world coordinates, fed with ball percepts through
// the robot's own pose estimate. Its validity is 1 after a percept and decays while unseen.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "grid/percepts.hpp"
#include "world/ball_perceptor.hpp"

namespace world {

struct BallModelParameters {
  double validityDecayTime = 3.0;    // s from validity 1 to 0 without a percept (linear)
  double accelerationStdDev = 1.0;   // m/s², white acceleration of the process model
  double rollingDeceleration = 0.6;  // m/s², the ball's friction in the prediction
  double resetDistance = 13.8;       // χ²₂ (99.9 %): a percept farther than this restarts it
};

class BallModelFilter {
 public:
  explicit BallModelFilter(const BallModelParameters& parameters = {});

  // Predicts to `time` (the model's validity decays by the elapsed time) and, with a percept,
  // corrects. The percept (robot frame) goes to the world with the estimated pose, its
  // covariance widened by the pose's.
  grid::BallModel update(double time, const std::optional<BallPercept>& percept,
                         const grid::RobotState& robot);
  const grid::BallModel& model() const { return model_; }

 private:
  void predict(double dt);

  BallModelParameters params_;
  grid::BallModel model_;
  Eigen::Matrix4d covariance_ = Eigen::Matrix4d::Identity();
  bool initialised_ = false;
};

}  // namespace world
