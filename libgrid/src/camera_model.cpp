#include "grid/camera_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace grid {
namespace {

// Camera frame: x along the optical axis, y to the image's left, z to its top. Positive tilt
// turns the optical axis down, positive pan to the left.
Eigen::Matrix3d robotRcamera(const PanTilt& head) {
  const double cp = std::cos(head.pan);
  const double sp = std::sin(head.pan);
  const double ct = std::cos(head.tilt);
  const double st = std::sin(head.tilt);
  Eigen::Matrix3d yaw;
  yaw << cp, -sp, 0.0, sp, cp, 0.0, 0.0, 0.0, 1.0;
  Eigen::Matrix3d pitch;
  pitch << ct, 0.0, st, 0.0, 1.0, 0.0, -st, 0.0, ct;
  return yaw * pitch;
}

}  // namespace

CameraModel::CameraModel(const CameraParameters& parameters)
    : params_(parameters),
      tanHalfHorizontal_(std::tan(0.5 * parameters.horizontalOpeningAngle)),
      tanHalfVertical_(std::tan(0.5 * parameters.verticalOpeningAngle)) {}

Eigen::Vector3d CameraModel::rayDirection(const PanTilt& head, double u, double v) const {
  const Eigen::Vector3d inCamera(1.0, -u * tanHalfHorizontal_, v * tanHalfVertical_);
  return (robotRcamera(head) * inCamera).normalized();
}

std::optional<Eigen::Vector2d> CameraModel::groundIntersection(const PanTilt& head, double u,
                                                               double v) const {
  const Eigen::Vector3d ray = rayDirection(head, u, v);
  if (ray.z() >= -1e-9) {
    return std::nullopt;
  }
  const double t = params_.height / -ray.z();
  return Eigen::Vector2d(t * ray.x(), t * ray.y());
}

Eigen::Vector2d CameraModel::groundPointClipped(const PanTilt& head, double u, double v,
                                                bool* clipped) const {
  const std::optional<Eigen::Vector2d> hit = groundIntersection(head, u, v);
  if (hit && hit->norm() <= params_.maxDistance) {
    if (clipped != nullptr) {
      *clipped = false;
    }
    return *hit;
  }
  if (clipped != nullptr) {
    *clipped = true;
  }
  const Eigen::Vector3d ray = rayDirection(head, u, v);
  Eigen::Vector2d horizontal(ray.x(), ray.y());
  if (horizontal.norm() < 1e-9) {
    horizontal = Eigen::Vector2d(std::cos(head.pan), std::sin(head.pan));
  }
  return horizontal.normalized() * params_.maxDistance;
}

FieldOfView CameraModel::fieldOfView(const PanTilt& head) const {
  FieldOfView fov;
  bool clipped = false;
  bool any = false;
  fov.corners[0] = groundPointClipped(head, -1.0, -1.0, &clipped);
  any = any || clipped;
  fov.corners[1] = groundPointClipped(head, 1.0, -1.0, &clipped);
  any = any || clipped;
  fov.corners[2] = groundPointClipped(head, 1.0, 1.0, &clipped);
  any = any || clipped;
  fov.corners[3] = groundPointClipped(head, -1.0, 1.0, &clipped);
  any = any || clipped;
  fov.upperClipped = any;
  return fov;
}

std::optional<Eigen::Vector2d> CameraModel::projectToImage(const PanTilt& head,
                                                           const Eigen::Vector3d& point) const {
  const Eigen::Vector3d relative = point - Eigen::Vector3d(0.0, 0.0, params_.height);
  const Eigen::Vector3d inCamera = robotRcamera(head).transpose() * relative;
  if (inCamera.x() <= 1e-9) {
    return std::nullopt;
  }
  return Eigen::Vector2d(-inCamera.y() / inCamera.x() / tanHalfHorizontal_,
                         inCamera.z() / inCamera.x() / tanHalfVertical_);
}

PanTilt CameraModel::clampToLimits(const PanTilt& head) const {
  return {std::clamp(head.pan, params_.minPan, params_.maxPan),
          std::clamp(head.tilt, params_.minTilt, params_.maxTilt)};
}

PanTilt CameraModel::lookAt(const Eigen::Vector2d& groundPoint) const {
  const double distance = groundPoint.norm();
  const PanTilt wanted{std::atan2(groundPoint.y(), groundPoint.x()),
                       std::atan2(params_.height, std::max(distance, 1e-6))};
  return clampToLimits(wanted);
}

Eigen::Vector2d CameraModel::groundStdDev(const Eigen::Vector2d& groundPoint, double panStdDev,
                                          double tiltStdDev) const {
  const double distance = std::max(groundPoint.norm(), 1e-6);
  const double depression = std::atan2(params_.height, distance);
  // Looking one deviation higher moves the point farther: the radial deviation grows
  // non-linearly with distance and is capped where the ray would leave the ground.
  const double raised = depression - std::abs(tiltStdDev);
  const double farther = raised > 1e-6 ? params_.height / std::tan(raised) : params_.maxDistance;
  const double radial = std::min(farther, params_.maxDistance + distance) - distance;
  const double lateral = distance * std::tan(std::min(std::abs(panStdDev), 1.5));
  return {std::max(radial, 0.0), lateral};
}

}  // namespace grid
