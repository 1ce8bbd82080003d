// Frames of thesis 2.3: world C_w (field centre, x towards the opponent goal), map C_m (carpet
// corner, cell (0, 0)), robot C_r. Transforms are Eigen Isometry2d named by frame order
// (worldTrobot maps robot coordinates into the world), so that products read right.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace grid {

// A planar pose: position (m) and heading β (rad) in some parent frame.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  Eigen::Vector2d position() const { return {x, y}; }
  // parentTchild for a child frame placed at this pose.
  Eigen::Isometry2d transform() const {
    Eigen::Isometry2d t = Eigen::Isometry2d::Identity();
    t.translate(Eigen::Vector2d(x, y));
    t.rotate(theta);
    return t;
  }
  static Pose2 fromTransform(const Eigen::Isometry2d& t) {
    const Eigen::Rotation2Dd r(t.rotation());
    return {t.translation().x(), t.translation().y(), r.angle()};
  }
  bool isFinite() const { return std::isfinite(x) && std::isfinite(y) && std::isfinite(theta); }
};

// Wraps an angle to [−π, π] (needed for 6.31, DESIGN.md errata).
inline double normalizeAngle(double angle) {
  return std::remainder(angle, 2.0 * std::numbers::pi);
}

}  // namespace grid
