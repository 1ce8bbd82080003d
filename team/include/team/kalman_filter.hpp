// A constant-velocity Kalman filter on the ground plane (thesis 8.1: "MapObject ... extended to
// predict future states of each object based on a system model"), used for the ball and for
// opponents, and the confidence of a prediction that lets entropy grow with its covariance.
#pragma once

#include <Eigen/Core>

#include "grid/field_geometry.hpp"
#include "grid/map_object.hpp"
#include "grid/percepts.hpp"
#include "team/team_parameters.hpp"

namespace team {

// State (x, y, vx, vy) in the world frame. The process is white acceleration of standard
// deviation σa (the discrete white-noise-acceleration model): over dt,
// Q = σa²·[dt⁴/4·I, dt³/2·I; dt³/2·I, dt²·I]. Measurements are positions.
class ConstantVelocityKalmanFilter {
 public:
  using State = Eigen::Vector4d;
  using Covariance = Eigen::Matrix4d;

  explicit ConstantVelocityKalmanFilter(double accelerationStdDev = 0.5)
      : accelerationStdDev_(accelerationStdDev) {}

  // Starts at a measured position with unknown velocity: P = diag(R, σv²·I).
  void reset(double time, const Eigen::Vector2d& position,
             const Eigen::Matrix2d& positionCovariance, double velocityStdDev = 1.0);
  bool initialised() const { return initialised_; }

  // Predicts to `time` and corrects with a position measurement (covariance R). A measurement
  // older than the filter's time is ignored (false): DDS may deliver late, and a filter does not
  // run backwards. Non-finite input is ignored too.
  bool update(double time, const Eigen::Vector2d& position, const Eigen::Matrix2d& covariance);
  // Moves the filter itself forward to `time` (no-op for times not after its own).
  void predict(double time);

  struct Prediction {
    State state = State::Zero();
    Covariance covariance = Covariance::Identity();
    Eigen::Vector2d position() const { return state.head<2>(); }
    Eigen::Vector2d velocity() const { return state.tail<2>(); }
    Eigen::Matrix2d positionCovariance() const { return covariance.topLeftCorner<2, 2>(); }
  };
  // The state at `time` without changing the filter (for maps and entropy between updates).
  Prediction predicted(double time) const;

  double time() const { return time_; }
  const State& state() const { return state_; }
  const Covariance& covariance() const { return covariance_; }

  // F and Q of one step of dt seconds.
  static Eigen::Matrix4d transition(double dt);
  Covariance processNoise(double dt) const;

 private:
  double accelerationStdDev_;
  bool initialised_ = false;
  double time_ = 0.0;
  State state_ = State::Zero();
  Covariance covariance_ = Covariance::Identity();
};

// How sure a prediction is, for the map objects' confidence: sqrt(det R / det P) clamped to
// [0, 1], where P is the predicted position covariance and R that of a fresh measurement. It is
// 2^−ΔH with ΔH = ½·log2(det P / det R), the bits of differential entropy the prediction has
// gained since it was measured, so the Gaussian EntropyEstimator's 1 − confidence grows with the
// covariance: 0 right after an observation, towards 1 bit as the object is lost.
double predictionConfidence(const Eigen::Matrix2d& predicted, const Eigen::Matrix2d& measurement);

// The ball in the DynamicMapObjectList between observations: a constant-velocity filter fed
// with the ball model whenever it carries a new percept, read at the map's time.
class BallPredictor {
 public:
  explicit BallPredictor(double accelerationStdDev = TeamParameters{}.ballAccelerationStdDev)
      : filter_(accelerationStdDev) {}

  // A ball observation: position and its covariance at `time` (world frame).
  void observe(double time, const Eigen::Vector2d& position, const Eigen::Matrix2d& covariance);
  // The ball's MapObjectModel at `time`: predicted position, covariance for drawing and entropy,
  // confidence from predictionConfidence. Empty model (confidence 0) before the first percept.
  grid::MapObjectModel model(double time, double diameter = grid::kBallDiameter) const;
  // The same prediction as the grid::BallModel that ObstacleMapModeling::updateBall and the gaze
  // service's EntropySources take, with validity = the prediction's confidence.
  grid::BallModel ballModel(double time) const;
  const ConstantVelocityKalmanFilter& filter() const { return filter_; }

 private:
  ConstantVelocityKalmanFilter filter_;
  Eigen::Matrix2d lastMeasurement_ = Eigen::Matrix2d::Identity();
};

}  // namespace team
