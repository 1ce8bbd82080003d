// The robot's self-localization estimate in the simulated world (issue 3; used by 6.1.6 and
// 6.3, failures of 6.2.1): truth plus an error whose size follows a reliability that rises
// while landmarks are in view and decays otherwise; jumps to wrong poses and falls on top.
#pragma once

#include <Eigen/Core>

#include "grid/frames.hpp"
#include "grid/percepts.hpp"
#include "world/failures.hpp"
#include "world/random.hpp"

namespace world {

// Reliability r ∈ [0, 1]:
//   landmarks in view (n):  r ← r + (1 − r)(1 − exp(−riseRate·min(n, 3)·dt))
//   none in view:           r ← r·exp(−rate·dt), rate = decayRate standing, walkingDecayRate
//                           walking (odometry drifts)
// Error: e = σ(r) ⊙ ε, ε a unit-variance AR(1) process with correlation time
// errorCorrelationTime (a filter's estimate wanders, it does not jitter), σ linear in r from
// the min (r = 1) to the max (r = 0) deviations. The reported covariance is diag(σ²), so it is
// exactly the variance of the error injected. A jump adds an offset that the covariance does
// not know of (a wrong pose is not detectable, 6.2.1); only the jump itself is flagged.
struct LocalizationParameters {
  double initialReliability = 0.8;
  double riseRate = 1.5;               // 1/s per landmark in view
  double decayRate = 0.05;             // 1/s
  double walkingDecayRate = 0.2;       // 1/s
  double minPositionStdDev = 0.03;     // m
  double maxPositionStdDev = 0.5;      // m
  double minHeadingStdDev = 0.02;      // rad
  double maxHeadingStdDev = 0.35;      // rad
  double errorCorrelationTime = 1.0;   // s
  double jumpReliabilityLoss = 0.3;    // subtracted when the estimate jumps
  double fallReliabilityFactor = 0.5;  // applied when the robot falls
};

class SelfLocalization {
 public:
  // `failures` gives the size of pose jumps.
  SelfLocalization(const LocalizationParameters& parameters, const FailureParameters& failures,
                   Random& rng);

  // One frame: `landmarksInView` landmarks seen in this image.
  grid::RobotState update(double time, double dt, const grid::Pose2& truePose, int landmarksInView,
                          bool walking, const FailureEvents& events, Random& rng);

  double reliability() const { return reliability_; }
  // Standard deviations (x, y, θ) at the current reliability.
  Eigen::Vector3d stdDev() const;
  // Estimate − truth of the last update (x, y, θ), jump offset included.
  const Eigen::Vector3d& error() const { return error_; }

 private:
  LocalizationParameters params_;
  double jumpDistance_;
  double jumpAngle_;
  double reliability_;
  Eigen::Vector3d unitError_;  // ε
  Eigen::Vector3d jumpOffset_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d error_ = Eigen::Vector3d::Zero();
};

}  // namespace world
