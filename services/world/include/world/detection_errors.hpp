// The world camera's error sources beyond the mapper's sensor model (issue 15; thesis 4.2, 5.2,
// 5.3 "decision uncertainty"): walking sway of the torso, motion blur, missed obstacles, false
// obstacle points on the carpet (single ones and persistent spots), and the per-robot state they
// need. Rates and magnitudes are CameraParameters (camera_rig.hpp).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "world/camera_rig.hpp"
#include "world/random.hpp"

namespace world {

// A persistent false obstacle spot on the carpet (a shadow, a dark patch on a line).
struct PhantomSpot {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // world frame
  double until = 0.0;                                  // s, world time it disappears
};

// What a robot's camera keeps from frame to frame.
struct CameraState {
  Eigen::Vector3d mounting = Eigen::Vector3d::Zero();  // roll, pitch, yaw (rad), fixed
  double gaitPhase = 0.0;                              // step-pair cycles, advances while walking
  double kickStart = -1e9;                             // s, start of the last kick
  std::vector<PhantomSpot> phantoms;

  // Draws the mounting error and the initial gait phase of a robot.
  static CameraState draw(const CameraParameters& parameters, Random& rng);
};

// The torso's sway now: roll once and pitch twice per step pair, amplitudes raised by turning
// (`turnFraction` = |ω| / max-turn-speed), plus a half-sine pitch bump during a kick.
Sway gaitSway(const CameraParameters& parameters, const CameraState& state, bool walking,
              double turnFraction, double now);

// Probability that an obstacle scanline's segment is not found at this distance (m).
double missProbability(const CameraParameters& parameters, double distance, bool partlyHidden);
// Pan speed above the blur threshold (rad/s), 0 below it.
double blurExcess(const CameraParameters& parameters, double panSpeed);

// Where the ground line start + s·direction first comes within `radius` of `centre`, for
// s ∈ [0, length]; nothing when it does not.
std::optional<double> discEntry(const Eigen::Vector2d& start, const Eigen::Vector2d& direction,
                                double length, const Eigen::Vector2d& centre, double radius);

}  // namespace world
