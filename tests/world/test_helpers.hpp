// Scenarios built in code for the world tests: one robot at a known pose with objects placed
// relative to it, and parameter sets with every noise switched off.
#pragma once

#include <string>

#include "world/scenario.hpp"
#include "world/world.hpp"

namespace world::test {

inline void silence(WorldParameters& p) {
  p.headNoise.imageJointOffsetMin = 0.0;
  p.headNoise.imageJointOffsetMax = 0.0;
  p.headNoise.panStdDev = 0.0;
  p.headNoise.tiltStdDev = 0.0;
  p.headNoise.walkingPanStdDev = 0.0;
  p.headNoise.walkingTiltStdDev = 0.0;
  p.obstaclePerceptor.basePointStdDev = 0.0;
  p.obstaclePerceptor.outlierRate = 0.0;
  p.ballPerceptor.pixelStdDev = 0.0;
  p.ballPerceptor.detectionProbability = 1.0;
}

inline RobotSpec robotAt(const std::string& name, double x, double y, double theta,
                         double pan = 0.0, double tilt = 0.45) {
  RobotSpec r;
  r.name = name;
  r.id = 1;
  r.placement.position = Eigen::Vector2d(x, y);
  r.placement.heading = theta;
  r.head = {pan, tilt};
  return r;
}

inline ObjectSpec poleRelative(const std::string& name, const std::string& robot, double dx,
                               double dy, double radius = 0.05, double height = 0.6) {
  ObjectSpec o;
  o.kind = ObjectKind::Pole;
  o.name = name;
  o.placement.position = Eigen::Vector2d(dx, dy);
  o.placement.relativeTo = robot;
  o.radius = radius;
  o.height = height;
  return o;
}

// A robot standing at (−2, 0.6) facing +x: the opponent goal is 5 m away, beyond the camera's
// 4.5 m, the field poles are out of view; the ball lies in a corner of the carpet. The camera is
// the idealised one (the point camera these tests were worked out for); tests of the realistic
// camera switch its error sources on one by one (camera_rig_test.cpp).
inline Scenario standingRobot(bool quiet) {
  Scenario s;
  s.parameters.camera = CameraParameters::idealised();
  s.name = "test";
  s.ball.placement.position = Eigen::Vector2d(-3.2, -2.4);
  s.robots.push_back(robotAt("robot-1", -2.0, 0.6, 0.0));
  if (quiet) {
    silence(s.parameters);
  }
  return s;
}

inline const WorldObject* objectNamed(const World& w, const std::string& name) {
  for (const WorldObject& o : w.objects()) {
    if (o.name == name) {
      return &o;
    }
  }
  return nullptr;
}

}  // namespace world::test
