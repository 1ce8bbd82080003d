// Pinhole model of a KidSize robot's head camera on a pan/tilt neck: image rays, their ground
// intersections, the projected field of view (6.1.6), the ground standard deviation of a point
// from head-angle deviations (figure 6.4), and the angles that look at a ground point (6.3.4).
#pragma once

#include <Eigen/Core>
#include <optional>

#include "grid/percepts.hpp"

namespace grid {

// Defaults describe the DD2010 (HR30 base, webcam at 30 Hz, 3.1): camera 0.5 m above the
// ground, 60° × 46° opening angles of a typical USB webcam, neck limits of its servos.
struct CameraParameters {
  double height = 0.50;                    // m, optical centre above the ground
  double horizontalOpeningAngle = 1.0472;  // rad (60°)
  double verticalOpeningAngle = 0.8029;    // rad (46°)
  double maxDistance = 4.5;                // m, farthest ground point taken from an image
  double minPan = -1.9;                    // rad, right
  double maxPan = 1.9;                     // rad, left
  double minTilt = -0.2;                   // rad, looking slightly up
  double maxTilt = 1.2;                    // rad, looking down at the feet
};

struct PanTilt {
  double pan = 0.0;
  double tilt = 0.0;
};

class CameraModel {
 public:
  explicit CameraModel(const CameraParameters& parameters = {});

  const CameraParameters& parameters() const { return params_; }

  // Direction (robot frame, unit length) of the ray through normalised image coordinates
  // u ∈ [−1, 1] (left → right) and v ∈ [−1, 1] (bottom → top).
  Eigen::Vector3d rayDirection(const PanTilt& head, double u, double v) const;
  // Ground intersection of that ray, or nothing when it looks at or above the horizon.
  std::optional<Eigen::Vector2d> groundIntersection(const PanTilt& head, double u, double v) const;
  // As groundIntersection, but a ray above the horizon or beyond maxDistance is clipped to the
  // point at maxDistance in the ray's horizontal direction. `clipped` tells when that happened.
  Eigen::Vector2d groundPointClipped(const PanTilt& head, double u, double v,
                                     bool* clipped = nullptr) const;
  // The four image corners on the ground (FieldOfView order), clipped at maxDistance.
  FieldOfView fieldOfView(const PanTilt& head) const;
  // Normalised image coordinates of a point (robot frame, z up from the ground), or nothing when
  // it is behind the camera. The point is in the image when both coordinates lie in [−1, 1].
  std::optional<Eigen::Vector2d> projectToImage(const PanTilt& head,
                                                const Eigen::Vector3d& point) const;
  // Angles that put the image centre on a ground point (robot frame), within the neck limits.
  PanTilt lookAt(const Eigen::Vector2d& groundPoint) const;
  PanTilt clampToLimits(const PanTilt& head) const;
  // Standard deviations (radial, lateral) in metres on the ground of a point at this position
  // (robot frame) when the tilt and pan angles have the given deviations (6.1.6, figure 6.4):
  // the point is projected again with the angles moved by one deviation.
  Eigen::Vector2d groundStdDev(const Eigen::Vector2d& groundPoint, double panStdDev,
                               double tiltStdDev) const;

 private:
  CameraParameters params_;
  double tanHalfHorizontal_;
  double tanHalfVertical_;
};

}  // namespace grid
