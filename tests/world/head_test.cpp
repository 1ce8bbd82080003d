// Head joints (limits, maximum speed, gaze targets) and the head readings of 4.2 / 6.1.6: the
// image/joint time offset turns pan speed into angle error, and the reported deviations grow
// with angular speed and walking, matching the errors injected.
#include "world/head.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_helpers.hpp"
#include "world/head_measurement.hpp"

namespace world {
namespace {

TEST(HeadJoints, MoveAtMostAtMaximumSpeedAndStopAtTheTarget) {
  const CameraRig camera;
  HeadJoints head(camera, HeadParameters{}, {0.0, 0.45});
  const double dt = 1.0 / 30.0;
  head.command(GazeCommand::headAngles(1.0, 0.45));
  head.step(dt, {});
  // Gain 15/s would ask for 15·1·dt = 0.5 rad; the pan speed limit allows 4·dt = 0.1333 rad.
  EXPECT_NEAR(head.angles().pan, 4.0 * dt, 1e-12);
  EXPECT_NEAR(head.velocity().pan, 4.0, 1e-9);
  for (int i = 0; i < 60; ++i) {
    head.step(dt, {});
    EXPECT_LE(head.angles().pan, 1.0 + 1e-12);
  }
  EXPECT_NEAR(head.angles().pan, 1.0, 1e-6);
  EXPECT_NEAR(head.velocity().pan, 0.0, 1e-4);
  // Beyond the neck's limits the command is clamped.
  head.command(GazeCommand::headAngles(3.0, 2.0));
  for (int i = 0; i < 120; ++i) {
    head.step(dt, {});
  }
  EXPECT_NEAR(head.angles().pan, camera.parameters().maxPan, 1e-9);
  EXPECT_NEAR(head.angles().tilt, camera.parameters().maxTilt, 1e-9);
}

TEST(HeadJoints, GroundTargetsInRobotAndWorldCoordinates) {
  const CameraRig camera;
  HeadJoints head(camera, HeadParameters{}, {0.0, 0.45});
  head.command(GazeCommand::robotPoint({1.0, 1.0}));
  // lookAt: pan atan2(1, 1) = π/4, tilt atan(0.5 / √2) = 0.339837.
  const PanTilt t = head.targetAngles({});
  EXPECT_NEAR(t.pan, M_PI / 4.0, 1e-12);
  EXPECT_NEAR(t.tilt, 0.339837, 1e-6);
  // A world point goes through the robot's pose estimate: at (1, 0) facing +y the world point
  // (1, 2) is 2 m straight ahead.
  head.command(GazeCommand::worldPoint({1.0, 2.0}));
  const PanTilt w = head.targetAngles({1.0, 0.0, M_PI / 2.0});
  EXPECT_NEAR(w.pan, 0.0, 1e-12);
  EXPECT_NEAR(w.tilt, std::atan2(0.5, 2.0), 1e-12);
}

TEST(HeadMeasurement, DeviationsGrowWithPanSpeedAndWalking) {
  const HeadMeasurement m;
  // E[Δ²] of Δ ~ U[20 ms, 40 ms] = (0.02² + 0.02·0.04 + 0.04²)/3 = 0.000933 s².
  EXPECT_NEAR(m.meanSquareOffset(), 0.00093333, 1e-8);
  const PanTilt still = m.stdDev({0.0, 0.0}, false);
  EXPECT_NEAR(still.pan, 0.005, 1e-12);
  EXPECT_NEAR(still.tilt, 0.004, 1e-12);
  // At 4 rad/s: √(0.005² + 0.000933·16) = 0.122304 rad.
  const PanTilt fast = m.stdDev({4.0, 0.0}, false);
  EXPECT_NEAR(fast.pan, 0.122304, 1e-6);
  EXPECT_NEAR(fast.tilt, 0.004, 1e-12);
  const PanTilt walking = m.stdDev({0.0, 0.0}, true);
  EXPECT_NEAR(walking.pan, std::hypot(0.005, 0.02), 1e-12);
  EXPECT_NEAR(walking.tilt, std::hypot(0.004, 0.03), 1e-12);
}

TEST(HeadMeasurement, ReportedDeviationIsTheRmsOfTheInjectedError) {
  const HeadMeasurement m;
  Random rng(9);
  for (const double speed : {0.0, 1.0, 4.0}) {
    double squares = 0.0;
    double mean = 0.0;
    const int n = 20000;
    double reported = 0.0;
    for (int i = 0; i < n; ++i) {
      const HeadReading r = m.read({0.2, 0.5}, {speed, 0.0}, false, 0.0, rng);
      squares += r.error.pan * r.error.pan;
      mean += r.error.pan;
      reported = r.state.panStdDev;
      EXPECT_DOUBLE_EQ(r.state.pan, 0.2 + r.error.pan);
    }
    EXPECT_NEAR(std::sqrt(squares / n), reported, 0.03 * reported);
    // The offset makes the error one-sided: its mean is ω·30 ms (the joints run ahead).
    EXPECT_NEAR(mean / n, speed * 0.030, 0.0005 + 0.01 * speed * 0.03);
  }
}

TEST(HeadMeasurement, FastPansRaiseTheDeviationsInTheCameraFrames) {
  Scenario s = test::standingRobot(false);
  World w(s, 4);
  const std::size_t r = 0;
  double stillSigma = 0.0;
  for (int i = 0; i < 10; ++i) {
    w.step();
    stillSigma = w.frame(r).camera.head.panStdDev;
  }
  EXPECT_NEAR(stillSigma, 0.005, 1e-12);
  // Sweep the head from side to side at full speed.
  double maxSigma = 0.0;
  double squares = 0.0;
  double sigmas = 0.0;
  int samples = 0;
  for (int i = 0; i < 300; ++i) {
    w.setGazeCommand(r, GazeCommand::headAngles((i / 30) % 2 == 0 ? 1.5 : -1.5, 0.45));
    w.step();
    const RobotFrame& f = w.frame(r);
    maxSigma = std::max(maxSigma, f.camera.head.panStdDev);
    EXPECT_DOUBLE_EQ(f.camera.head.pan, f.truth.head.pan + f.truth.headError.pan);
    if (std::abs(f.truth.headVelocity.pan) > 3.9) {
      squares += f.truth.headError.pan * f.truth.headError.pan;
      sigmas += f.camera.head.panStdDev * f.camera.head.panStdDev;
      ++samples;
    }
  }
  EXPECT_NEAR(maxSigma, 0.122304, 1e-6);
  ASSERT_GT(samples, 100);
  EXPECT_NEAR(std::sqrt(squares / samples), std::sqrt(sigmas / samples),
              0.12 * std::sqrt(sigmas / samples));
}

}  // namespace
}  // namespace world
