// The robot's neck (issue 3; head motions of 4.4, gaze targets of 6.3): pan and tilt joints
// with the camera's limits and a maximum speed, driven towards a commanded gaze target given as
// head angles, as a ground point in robot coordinates, or as a ground point in the world.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "grid/frames.hpp"
#include "world/camera_rig.hpp"

namespace world {

struct GazeCommand {
  enum class Target : std::uint8_t { HeadAngles, RobotPoint, WorldPoint };
  Target target = Target::HeadAngles;
  PanTilt angles;                                   // HeadAngles (rad)
  Eigen::Vector2d point = Eigen::Vector2d::Zero();  // RobotPoint / WorldPoint (m)

  static GazeCommand headAngles(double pan, double tilt);
  static GazeCommand robotPoint(const Eigen::Vector2d& point);
  static GazeCommand worldPoint(const Eigen::Vector2d& point);
};

// Defaults: a Dynamixel RX-28 neck as on the DD2010 (3.1.1) turns at about 6 rad/s unloaded;
// head motions of KidSize robots are limited well below that to keep the image sharp. The
// position gain makes a small correction settle within about 0.2 s.
struct HeadParameters {
  double maxPanSpeed = 4.0;    // rad/s
  double maxTiltSpeed = 3.0;   // rad/s
  double positionGain = 15.0;  // 1/s: commanded speed per rad of remaining error
};

class HeadJoints {
 public:
  HeadJoints(const CameraRig& camera, const HeadParameters& parameters, const PanTilt& initial);

  void command(const GazeCommand& command) { command_ = command; }
  const GazeCommand& commanded() const { return command_; }
  // Moves the joints for dt towards the commanded angles, each at most at its maximum speed and
  // never past the target. A world target is turned into robot coordinates with the robot's own
  // pose estimate, as the head control on a robot has to.
  void step(double dt, const grid::Pose2& estimatedWorldTrobot);

  const PanTilt& angles() const { return angles_; }
  // Joint speeds of the last step (rad/s).
  const PanTilt& velocity() const { return velocity_; }
  // The angles the current command asks for (within the limits).
  PanTilt targetAngles(const grid::Pose2& estimatedWorldTrobot) const;

 private:
  CameraRig camera_;
  HeadParameters params_;
  PanTilt angles_;
  PanTilt velocity_;
  GazeCommand command_;
};

}  // namespace world
