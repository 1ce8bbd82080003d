// The simulated robot's own camera (issue 15; thesis 4.2, 5.1-5.2, 6.1.6): a 3-D kinematic chain
// from the ground below the robot through the swaying torso, the neck's pan and tilt joints and
// the camera's offset and mounting error to a pinhole camera, and the projections the world
// needs with it. Deliberately not the mapper's grid::CameraModel: the world's errors must not be
// exactly those the mapper's sensor model assumes. With CameraParameters::idealised() the chain
// collapses to today's point camera on a pan/tilt neck and every extra error source is off.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>

#include "grid/percepts.hpp"

namespace world {

struct PanTilt {
  double pan = 0.0;   // rad, positive to the left
  double tilt = 0.0;  // rad, positive looking down
};

enum class CameraModelKind : std::uint8_t {
  Realistic,  // the chain with sway, offsets, mounting error, blur and detection errors
  Idealised,  // the point camera of before issue 15 (errors only those the mapper assumes)
};

// Torso sway while walking (pitch and roll oscillating with the gait phase).
struct Sway {
  double pitch = 0.0;  // rad, positive leaning forward (the camera looks further down)
  double roll = 0.0;   // rad, positive leaning to the right (about the robot's x axis)
};

// Every parameter of the world's camera; the scenario's `camera:` block (scenario.hpp). The
// realistic defaults are estimates for a DD2010-like KidSize robot (3.1.1) where the thesis gives
// no number; each comment says where the value comes from.
struct CameraParameters {
  CameraModelKind model = CameraModelKind::Realistic;

  // Intrinsics and neck limits: the same values as grid::CameraParameters' defaults (the
  // mapper's assumption; 60° × 46° USB webcam, optical centre 0.5 m high), restated here so the
  // world does not depend on the mapper's camera model.
  double height = 0.50;                    // m, optical centre at zero tilt, no sway
  double horizontalOpeningAngle = 1.0472;  // rad (60°)
  double verticalOpeningAngle = 0.8029;    // rad (46°)
  double maxDistance = 4.5;                // m, farthest ground point taken from an image
  double minPan = -1.9;                    // rad
  double maxPan = 1.9;                     // rad
  double minTilt = -0.2;                   // rad
  double maxTilt = 1.2;                    // rad

  // Kinematic chain. The webcam of the DD2010 sits in front of and above the tilt axis (a few
  // centimetres on the HR30 head bracket); the torso sways about the hip.
  double cameraForward = 0.04;  // m, optical centre ahead of the tilt axis
  double cameraUp = 0.03;       // m, optical centre above the tilt axis
  double hipHeight = 0.25;      // m, the torso's sway axis above the ground
  // Fixed per robot, drawn from the seed: roll, pitch and yaw of the camera in its bracket left
  // after calibration (a third of a degree, one servo step of the RX-28 is 0.29°).
  double mountingStdDev = 0.005;  // rad per axis

  // Walking sway: KidSize gaits of 2010 made about two steps a second; the torso rolls once per
  // step pair and pitches once per step, by one to two degrees, more when turning or kicking.
  double gaitFrequency = 1.0;        // Hz, step pairs per second (roll period)
  double swayRollAmplitude = 0.03;   // rad (1.7°)
  double swayPitchAmplitude = 0.02;  // rad (1.1°)
  double turnSwayGain = 1.0;         // amplitude × (1 + gain·|ω|/max-turn-speed)
  double kickSwayPitch = 0.08;       // rad (4.6°), peak extra pitch during a kick
  double kickDuration = 0.6;         // s of a kick motion

  // Image/joint skew: the joints are read head-noise.image-joint-offset after the exposure
  // (4.2). The perception does not know the offset of a frame, only its nominal value, and
  // reports σ = √(σ_servo² + (ω·Δ_nominal)² + σ_walk²) with the head-noise σ's: an estimate,
  // not the RMS of what the world injected.
  double nominalImageJointOffset = 0.030;  // s, the middle of head-noise's 20-40 ms

  // Motion blur (5.3, "camera blurring"): above this pan speed the exposure (about 10 ms for a
  // webcam indoors) smears vertical edges by ω·10 ms, so base points are missed more often and
  // found less precisely, both growing with the speed above the threshold.
  double blurSpeedThreshold = 1.5;    // rad/s
  double blurMissPerSpeed = 0.1;      // miss probability per rad/s above the threshold
  double blurStdDevPerSpeed = 0.004;  // rad of base-point σ per rad/s above the threshold

  // Detection errors beyond figure 5.1a. Misses: a scanline's obstacle segment is not found
  // (colour classification fails on dark, distant or partly covered objects); the rate grows
  // linearly from near to far (at max-distance), plus a surcharge when the object is partly
  // hidden (a neighbouring scanline sees a nearer object) or cut by the image border.
  double missRateNear = 0.02;    // per obstacle scanline at 0 m
  double missRateFar = 0.20;     // per obstacle scanline at max-distance
  double missRateHidden = 0.15;  // added when partly hidden
  // False obstacle points on the carpet (field lines, shadows): per scanline with free ground.
  double falsePositiveRate = 0.01;
  // Persistent false spots (a shadow, a dark patch on a line) that stay a while at one place:
  // a new one appears with this probability per frame somewhere in view, lives some frames and
  // is reported by each scanline crossing it with the detection probability.
  double phantomRate = 0.05;      // per frame
  double phantomLifetime = 0.5;   // s
  double phantomRadius = 0.05;    // m
  double phantomDetection = 0.7;  // per crossing scanline and frame
  // Confusions: the ball seen as an obstacle; goal posts (yellow/blue, recognised as goal and
  // not as an obstacle by the colour table) now and then classified as obstacles. When not,
  // a goal post scanline ends free at the post's base.
  double ballObstacleRate = 0.05;     // per scanline crossing the ball
  double goalPostObstacleRate = 0.1;  // per scanline seeing a goal post (idealised: 1)

  // Today's point camera: no offsets, sway, mounting error, blur or extra detection errors,
  // head σ the RMS of the injected errors.
  static CameraParameters idealised();
};

// Per-robot state of the chain at one instant (what differs between the true and nominal chain).
struct ChainState {
  PanTilt joints;
  Sway sway;
  Eigen::Vector3d mounting = Eigen::Vector3d::Zero();  // roll, pitch, yaw (rad)
};

// Camera pose robotTcamera: camera frame x along the optical axis, y to the image's left, z to
// its top. Projections take normalised image coordinates u ∈ [−1, 1] (left → right), v ∈ [−1, 1]
// (bottom → top), points in the robot frame (on the ground below the robot's centre, z up).
class CameraRig {
 public:
  explicit CameraRig(const CameraParameters& parameters = {});

  const CameraParameters& parameters() const { return params_; }
  bool idealised() const { return params_.model == CameraModelKind::Idealised; }

  // The chain: ground → hip (sway pitch, roll) → neck (pan, tilt) → camera offset → mounting.
  Eigen::Isometry3d pose(const ChainState& state) const;
  // The perception's chain: measured joints, no sway, no mounting error.
  Eigen::Isometry3d nominalPose(const PanTilt& joints) const {
    ChainState state;  // (not {joints, {}, {}}: a value-initialised Eigen vector is not zeroed)
    state.joints = joints;
    return pose(state);
  }

  Eigen::Vector3d rayDirection(const Eigen::Isometry3d& camera, double u, double v) const;
  std::optional<Eigen::Vector2d> groundIntersection(const Eigen::Isometry3d& camera, double u,
                                                    double v) const;
  // Beyond maxDistance (from the robot's centre) or above the horizon: the point at maxDistance
  // in the ray's horizontal direction; `clipped` says so.
  Eigen::Vector2d groundPointClipped(const Eigen::Isometry3d& camera, double u, double v,
                                     bool* clipped = nullptr) const;
  grid::FieldOfView fieldOfView(const Eigen::Isometry3d& camera) const;
  std::optional<Eigen::Vector2d> projectToImage(const Eigen::Isometry3d& camera,
                                                const Eigen::Vector3d& point) const;
  // dv/dθ (vertical) and du/dθ (horizontal) at an image coordinate: turns an angle into image
  // units, (1 + (c·tan(φ/2))²) / tan(φ/2).
  double verticalSlope(double v) const;
  double horizontalSlope(double u) const;
  double tanHalfHorizontal() const { return tanHalfHorizontal_; }
  double tanHalfVertical() const { return tanHalfVertical_; }

  // The head control's aim (as before issue 15: the optical centre taken at `height`).
  PanTilt lookAt(const Eigen::Vector2d& groundPoint) const;
  PanTilt clampToLimits(const PanTilt& head) const;
  // Radial and lateral ground σ of a point from head-angle σ's (figure 6.4) for a camera at
  // `height` on the robot's centre: what a robot's perception would report with a percept.
  Eigen::Vector2d groundStdDev(const Eigen::Vector2d& groundPoint, double panStdDev,
                               double tiltStdDev) const;

 private:
  CameraParameters params_;
  double tanHalfHorizontal_;
  double tanHalfVertical_;
};

}  // namespace world
