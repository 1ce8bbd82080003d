#include "world/head.hpp"

#include <algorithm>
#include <cmath>

namespace world {
namespace {

double moveJoint(double current, double target, double gain, double maxSpeed, double dt) {
  const double error = target - current;
  const double wanted = std::clamp(gain * error * dt, -maxSpeed * dt, maxSpeed * dt);
  // Never past the target, whatever gain·dt is.
  return current + (std::abs(wanted) > std::abs(error) ? error : wanted);
}

}  // namespace

GazeCommand GazeCommand::headAngles(double pan, double tilt) {
  GazeCommand c;
  c.target = Target::HeadAngles;
  c.angles = {pan, tilt};
  return c;
}

GazeCommand GazeCommand::robotPoint(const Eigen::Vector2d& point) {
  GazeCommand c;
  c.target = Target::RobotPoint;
  c.point = point;
  return c;
}

GazeCommand GazeCommand::worldPoint(const Eigen::Vector2d& point) {
  GazeCommand c;
  c.target = Target::WorldPoint;
  c.point = point;
  return c;
}

HeadJoints::HeadJoints(const CameraRig& camera, const HeadParameters& parameters,
                       const PanTilt& initial)
    : camera_(camera), params_(parameters), angles_(camera.clampToLimits(initial)) {
  command_ = GazeCommand::headAngles(angles_.pan, angles_.tilt);
}

PanTilt HeadJoints::targetAngles(const grid::Pose2& estimatedWorldTrobot) const {
  switch (command_.target) {
    case GazeCommand::Target::HeadAngles:
      return camera_.clampToLimits(command_.angles);
    case GazeCommand::Target::RobotPoint:
      return camera_.lookAt(command_.point);
    case GazeCommand::Target::WorldPoint:
      return camera_.lookAt(estimatedWorldTrobot.transform().inverse() * command_.point);
  }
  return angles_;
}

void HeadJoints::step(double dt, const grid::Pose2& estimatedWorldTrobot) {
  const PanTilt target = targetAngles(estimatedWorldTrobot);
  const PanTilt before = angles_;
  angles_.pan = moveJoint(angles_.pan, target.pan, params_.positionGain, params_.maxPanSpeed, dt);
  angles_.tilt =
      moveJoint(angles_.tilt, target.tilt, params_.positionGain, params_.maxTiltSpeed, dt);
  velocity_ = {(angles_.pan - before.pan) / dt, (angles_.tilt - before.tilt) / dt};
}

}  // namespace world
