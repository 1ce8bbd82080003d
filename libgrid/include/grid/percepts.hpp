// The inputs of the mapping pipeline for one camera frame, as a robot's perception delivers
// them (thesis 5.2, 6.1.6): scanline obstacle percepts, the projected field of view, head
// angles with their deviations, the robot's pose with its localization reliability, and the
// ball model. The simulated world produces exactly these; on a robot its perception does.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "grid/frames.hpp"

namespace grid {

// Most scanlines one frame may carry: a real perceptor uses tens, and a malformed sample must
// not make a frame arbitrarily expensive (CameraSensorModel::validate, the DDS conversion).
inline constexpr std::size_t kMaxScanlines = 4096;

// Classes of 5.2: red = obstacle, orange = obstacle without a visible base point, green = free.
enum class PerceptClass : std::uint8_t { Obstacle = 0, Partial = 1, Free = 2 };

// One vertical scanline (robot frame, metres on the ground).
// - start: ground projection of the scanline's lower image end (where the ray begins).
// - point: Obstacle: the obstacle's base point; Free: projection of the upper image end
//   (clipped at the camera's maximum distance); Partial: equal to start (no distance known).
struct ScanlinePercept {
  PerceptClass kind = PerceptClass::Free;
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
};

// The four image corners projected onto the ground (robot frame), in the order lower-left,
// lower-right, upper-right, upper-left of the image. Upper corners that look above the horizon
// or beyond the maximum distance are clipped to it (`upperClipped`).
struct FieldOfView {
  // Eigen does not zero-initialise: the corners start at the robot so a default frame is finite.
  std::array<Eigen::Vector2d, 4> corners{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(),
                                         Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  bool upperClipped = false;
};

// Head joint angles (rad) as read with the image, their standard deviations (rad) and speeds.
// Pan is positive to the left, tilt positive looking down (below the horizontal).
struct HeadState {
  double pan = 0.0;
  double tilt = 0.0;
  double panStdDev = 0.0;
  double tiltStdDev = 0.0;
  double panVelocity = 0.0;
  double tiltVelocity = 0.0;
};

// Everything one image yields for mapping.
struct CameraFrame {
  double time = 0.0;  // source time of the image (s)
  HeadState head;
  FieldOfView fieldOfView;
  std::vector<ScanlinePercept> scanlines;
};

// Self-localization estimate (6.2.1 flags included).
struct RobotState {
  double time = 0.0;
  Pose2 pose;  // worldTrobot
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity() * 1e-4;
  double localizationReliability = 1.0;  // [0, 1]
  bool fallen = false;
  bool poseJumped = false;  // a jump of the self-localization was detected this frame
};

// Ball model in world coordinates with its validity in [0, 1] (decays while unseen).
struct BallModel {
  double time = 0.0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity() * 0.01;
  double validity = 0.0;
};

}  // namespace grid
