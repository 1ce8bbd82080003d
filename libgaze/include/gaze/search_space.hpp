// SearchSpace: the weight of a ground point as a gaze target from the search space and the
// movement costs relative to robot and head (thesis 6.3.2, equations 6.26-6.33).
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "gaze/body_exclusion.hpp"
#include "gaze/gaze_parameters.hpp"
#include "grid/frames.hpp"

namespace gaze {

// 6.29: ω(x, x_max) = 1 − min(1, x / x_max), x_max ≠ 0. Every caller passes x ≥ 0 (a distance
// or an absolute angle): for x < 0 the formula would exceed 1, which 6.27 as printed allows for
// points to the right of the robot; the absolute bearing is what "opening angle" means.
inline double omega(double x, double xMax) {
  return 1.0 - std::min(1.0, x / xMax);
}

// atan2 to within 1.2e-5 rad without a library call (8.1: "frequently used mathematical functions
// such as atan2 can be provided by tables"): Hastings' degree-9 polynomial on [0, 1] and the octant
// symmetries, written with selects so that a row of cells vectorises.
inline float fastAtan2(float y, float x) {
  const float ax = std::abs(x);
  const float ay = std::abs(y);
  const float big = std::max(ax, ay);
  const float small = std::min(ax, ay);
  const float a = small / std::max(big, 1e-30F);
  const float s = a * a;
  float r =
      a * (0.9998660F + s * (-0.3302995F + s * (0.1801410F + s * (-0.0851330F + s * 0.0208351F))));
  r = ay > ax ? 1.57079637F - r : r;
  r = x < 0.0F ? 3.14159274F - r : r;
  return y < 0.0F ? -r : r;
}

// The x_max of 6.26, 6.27, 6.30 and 6.31; a default-constructed one is from(GazeParameters{}).
struct SearchLimits {
  double maxDistance = GazeParameters{}.searchMaxViewpointDist;  // d_space (m)
  double openingAngle = GazeParameters{}.searchOpeningAngle;     // β_space (rad)
  double costMaxDistance = GazeParameters{}.costMaxTiltDist;     // d_cost (m)
  double costMaxAngle = GazeParameters{}.costMaxPanAngle;        // β_cost (rad)

  static SearchLimits from(const GazeParameters& p) {
    return {.maxDistance = p.searchMaxViewpointDist,
            .openingAngle = p.searchOpeningAngle,
            .costMaxDistance = p.costMaxTiltDist,
            .costMaxAngle = p.costMaxPanAngle};
  }
};

// The factors of 6.26-6.33 for one point, for tests and pictures.
struct CellWeights {
  double spaceDistance = 0.0;  // 6.26
  double spaceAngle = 0.0;     // 6.27
  double space = 0.0;          // 6.28
  double costDistance = 0.0;   // 6.30
  double costAngle = 0.0;      // 6.31
  double cost = 0.0;           // 6.32
  bool body = false;           // excluded by the body (8.1)
  double total = 0.0;          // 6.33 (0 when excluded)
};

// One frame's search space: the robot pose (worldTrobot) and the current focus c, the ground
// point at the image centre (robot frame), whose distance is ‖c‖ of 6.30 and whose bearing is
// β_c of 6.31 (the pan angle, as the camera turns about the vertical through the neck).
class SearchSpace {
 public:
  SearchSpace() = default;
  SearchSpace(const SearchLimits& limits, const grid::Pose2& worldTrobot,
              const Eigen::Vector2d& focusRobot, const BodyExclusion* body = nullptr);

  const SearchLimits& limits() const { return limits_; }
  const grid::Pose2& robotPose() const { return pose_; }
  const Eigen::Isometry2d& robotTworld() const { return robotTworld_; }
  const Eigen::Vector2d& focus() const { return focus_; }
  double focusDistance() const { return focusDistance_; }
  double focusBearing() const { return focusBearing_; }
  // No point farther from the robot than this has a weight above 0: min(d_space, ‖c‖ + d_cost).
  double outerRadius() const { return outerRadius_; }

  // 6.26-6.33 in double precision with std::atan2 (tests, candidates, pictures).
  CellWeights evaluate(const Eigen::Vector2d& robotPoint) const;
  double weight(const Eigen::Vector2d& robotPoint) const { return evaluate(robotPoint).total; }
  double weightWorld(const Eigen::Vector2d& worldPoint) const {
    return weight(robotTworld_ * worldPoint);
  }

  // The same weight for the EntropyGridMap pass: float, fastAtan2, reciprocals precomputed.
  // Agrees with weight() to 1e-4 (the tests check it). The body test is separate, so that it
  // runs only for cells that would move a particle.
  float weightFast(float rx, float ry) const {
    const float w = weightNoBody(rx, ry);
    return w > 0.0F && bodyExcluded(rx, ry) ? 0.0F : w;
  }
  float weightNoBody(float rx, float ry) const {
    return distanceFactor(std::sqrt(rx * rx + ry * ry)) * angleFactor(fastAtan2(ry, rx));
  }
  // w_d,space · w_d,cost (6.26, 6.30): the factors that depend on the distance only.
  float distanceFactor(float d) const {
    const float spaceD = 1.0F - std::min(1.0F, d * invMaxDistance_);
    const float costD = 1.0F - std::min(1.0F, std::abs(d - focusDistanceF_) * invCostDistance_);
    return spaceD * costD;
  }
  // w_β,space · w_β,cost (6.27, 6.31) of a bearing in [−π, π].
  float angleFactor(float bearing) const {
    const float spaceB = 1.0F - std::min(1.0F, std::abs(bearing) * invOpeningAngle_);
    float turn = bearing - focusBearingF_;  // both in [−π, π]: one wrap suffices (6.31 errata)
    turn = turn > kPiF ? turn - 2.0F * kPiF : (turn < -kPiF ? turn + 2.0F * kPiF : turn);
    const float costB = 1.0F - std::min(1.0F, std::abs(turn) * invCostAngle_);
    return spaceB * costB;
  }
  bool bodyExcluded(float rx, float ry) const {
    return bodyExcludedPolar(std::sqrt(rx * rx + ry * ry), fastAtan2(ry, rx));
  }
  bool bodyExcludedPolar(float distance, float bearing) const {
    return body_ != nullptr && body_->excludesGround(distance, bearing);
  }
  const BodyExclusion* body() const { return body_; }

 private:
  static constexpr float kPiF = std::numbers::pi_v<float>;

  SearchLimits limits_;
  grid::Pose2 pose_;
  Eigen::Isometry2d robotTworld_ = Eigen::Isometry2d::Identity();
  Eigen::Vector2d focus_ = Eigen::Vector2d::UnitX();
  double focusDistance_ = 1.0;
  double focusBearing_ = 0.0;
  double outerRadius_ = 0.0;
  const BodyExclusion* body_ = nullptr;
  float focusDistanceF_ = 1.0F;
  float focusBearingF_ = 0.0F;
  float invMaxDistance_ = 0.0F;
  float invOpeningAngle_ = 0.0F;
  float invCostDistance_ = 0.0F;
  float invCostAngle_ = 0.0F;
};

}  // namespace gaze
