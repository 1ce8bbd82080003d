#include "world/camera_rig.hpp"

#include <algorithm>
#include <cmath>

namespace world {
namespace {

// Rotations written out (not Eigen::AngleAxis) so that the idealised chain gives exactly the
// matrices of the point camera before issue 15, bit for bit.
Eigen::Matrix3d aboutZ(double a) {
  const double c = std::cos(a);
  const double s = std::sin(a);
  Eigen::Matrix3d m;
  m << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return m;
}

Eigen::Matrix3d aboutY(double a) {
  const double c = std::cos(a);
  const double s = std::sin(a);
  Eigen::Matrix3d m;
  m << c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c;
  return m;
}

Eigen::Matrix3d aboutX(double a) {
  const double c = std::cos(a);
  const double s = std::sin(a);
  Eigen::Matrix3d m;
  m << 1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c;
  return m;
}

}  // namespace

CameraParameters CameraParameters::idealised() {
  CameraParameters p;
  p.model = CameraModelKind::Idealised;
  p.cameraForward = 0.0;
  p.cameraUp = 0.0;
  p.mountingStdDev = 0.0;
  p.swayRollAmplitude = 0.0;
  p.swayPitchAmplitude = 0.0;
  p.kickSwayPitch = 0.0;
  p.blurMissPerSpeed = 0.0;
  p.blurStdDevPerSpeed = 0.0;
  p.missRateNear = 0.0;
  p.missRateFar = 0.0;
  p.missRateHidden = 0.0;
  p.falsePositiveRate = 0.0;
  p.phantomRate = 0.0;
  p.ballObstacleRate = 0.0;
  p.goalPostObstacleRate = 1.0;
  return p;
}

CameraRig::CameraRig(const CameraParameters& parameters)
    : params_(parameters),
      tanHalfHorizontal_(std::tan(0.5 * parameters.horizontalOpeningAngle)),
      tanHalfVertical_(std::tan(0.5 * parameters.verticalOpeningAngle)) {}

Eigen::Isometry3d CameraRig::pose(const ChainState& state) const {
  // Neck: the tilt axis cameraUp below the optical centre's nominal height, pan then tilt.
  Eigen::Isometry3d neck = Eigen::Isometry3d::Identity();
  neck.translation() = Eigen::Vector3d(0.0, 0.0, params_.height - params_.cameraUp);
  neck.linear() = aboutZ(state.joints.pan) * aboutY(state.joints.tilt);
  Eigen::Isometry3d camera = neck;
  if (params_.cameraForward != 0.0 || params_.cameraUp != 0.0) {
    camera.translation() +=
        neck.linear() * Eigen::Vector3d(params_.cameraForward, 0.0, params_.cameraUp);
  }
  const Eigen::Vector3d& m = state.mounting;
  if (!m.isZero(0.0)) {
    camera.linear() = camera.linear() * (aboutZ(m.z()) * aboutY(m.y()) * aboutX(m.x()));
  }
  if (state.sway.pitch != 0.0 || state.sway.roll != 0.0) {
    // The torso turns about the hip: the whole upper body, neck and camera with it.
    Eigen::Isometry3d hip = Eigen::Isometry3d::Identity();
    hip.linear() = aboutY(state.sway.pitch) * aboutX(state.sway.roll);
    const Eigen::Vector3d axis(0.0, 0.0, params_.hipHeight);
    hip.translation() = axis - hip.linear() * axis;
    camera = hip * camera;
  }
  return camera;
}

Eigen::Vector3d CameraRig::rayDirection(const Eigen::Isometry3d& camera, double u, double v) const {
  const Eigen::Vector3d inCamera(1.0, -u * tanHalfHorizontal_, v * tanHalfVertical_);
  return (camera.linear() * inCamera).normalized();
}

std::optional<Eigen::Vector2d> CameraRig::groundIntersection(const Eigen::Isometry3d& camera,
                                                             double u, double v) const {
  const Eigen::Vector3d ray = rayDirection(camera, u, v);
  const Eigen::Vector3d& c = camera.translation();
  if (ray.z() >= -1e-9 || c.z() <= 0.0) {
    return std::nullopt;
  }
  const double t = c.z() / -ray.z();
  return Eigen::Vector2d(c.x() + t * ray.x(), c.y() + t * ray.y());
}

Eigen::Vector2d CameraRig::groundPointClipped(const Eigen::Isometry3d& camera, double u, double v,
                                              bool* clipped) const {
  const std::optional<Eigen::Vector2d> hit = groundIntersection(camera, u, v);
  if (hit && hit->norm() <= params_.maxDistance) {
    if (clipped != nullptr) {
      *clipped = false;
    }
    return *hit;
  }
  if (clipped != nullptr) {
    *clipped = true;
  }
  const Eigen::Vector3d ray = rayDirection(camera, u, v);
  Eigen::Vector2d horizontal(ray.x(), ray.y());
  if (horizontal.norm() < 1e-9) {
    const Eigen::Vector3d axis = camera.linear().col(0);
    horizontal = Eigen::Vector2d(axis.x(), axis.y());
    if (horizontal.norm() < 1e-9) {
      horizontal = Eigen::Vector2d::UnitX();
    }
  }
  return horizontal.normalized() * params_.maxDistance;
}

grid::FieldOfView CameraRig::fieldOfView(const Eigen::Isometry3d& camera) const {
  grid::FieldOfView fov;
  bool clipped = false;
  bool any = false;
  constexpr double kU[4] = {-1.0, 1.0, 1.0, -1.0};
  constexpr double kV[4] = {-1.0, -1.0, 1.0, 1.0};
  for (std::size_t i = 0; i < 4; ++i) {
    fov.corners[i] = groundPointClipped(camera, kU[i], kV[i], &clipped);
    any = any || clipped;
  }
  fov.upperClipped = any;
  return fov;
}

std::optional<Eigen::Vector2d> CameraRig::projectToImage(const Eigen::Isometry3d& camera,
                                                         const Eigen::Vector3d& point) const {
  const Eigen::Vector3d relative = point - camera.translation();
  const Eigen::Vector3d inCamera = camera.linear().transpose() * relative;
  if (inCamera.x() <= 1e-9) {
    return std::nullopt;
  }
  return Eigen::Vector2d(-inCamera.y() / inCamera.x() / tanHalfHorizontal_,
                         inCamera.z() / inCamera.x() / tanHalfVertical_);
}

double CameraRig::verticalSlope(double v) const {
  return (1.0 + v * v * tanHalfVertical_ * tanHalfVertical_) / tanHalfVertical_;
}

double CameraRig::horizontalSlope(double u) const {
  return (1.0 + u * u * tanHalfHorizontal_ * tanHalfHorizontal_) / tanHalfHorizontal_;
}

PanTilt CameraRig::clampToLimits(const PanTilt& head) const {
  return {std::clamp(head.pan, params_.minPan, params_.maxPan),
          std::clamp(head.tilt, params_.minTilt, params_.maxTilt)};
}

PanTilt CameraRig::lookAt(const Eigen::Vector2d& groundPoint) const {
  const double distance = groundPoint.norm();
  return clampToLimits({std::atan2(groundPoint.y(), groundPoint.x()),
                        std::atan2(params_.height, std::max(distance, 1e-6))});
}

Eigen::Vector2d CameraRig::groundStdDev(const Eigen::Vector2d& groundPoint, double panStdDev,
                                        double tiltStdDev) const {
  const double distance = std::max(groundPoint.norm(), 1e-6);
  const double depression = std::atan2(params_.height, distance);
  // One deviation higher moves the point farther (non-linearly), capped where the ray would
  // leave the ground; sideways the deviation grows linearly with distance.
  const double raised = depression - std::abs(tiltStdDev);
  const double farther = raised > 1e-6 ? params_.height / std::tan(raised) : params_.maxDistance;
  const double radial = std::min(farther, params_.maxDistance + distance) - distance;
  const double lateral = distance * std::tan(std::min(std::abs(panStdDev), 1.5));
  return {std::max(radial, 0.0), lateral};
}

}  // namespace world
