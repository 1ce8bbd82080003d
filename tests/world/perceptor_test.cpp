// The obstacle perceptor of 5.2 on the simulated world: field-of-view corners and scanline
// starts by hand, a pole's percepts within their noise, occlusion (figure 6.7), partial
// percepts (figure 5.1b), free percepts at the upper image end and outliers (figure 5.1a).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test_helpers.hpp"

namespace world {
namespace {

constexpr double kPi = std::numbers::pi;

std::size_t robotIndex(const World& w) {
  return *w.findRobot("robot-1");
}

// Camera of the libgrid hand test: 0.5 m high, 90° × 60° so tan(h/2) = 1, tan(v/2) = 0.57735.
Scenario handCameraScenario(double pan, double tilt) {
  Scenario s = test::standingRobot(true);
  s.parameters.camera.horizontalOpeningAngle = kPi / 2.0;
  s.parameters.camera.verticalOpeningAngle = kPi / 3.0;
  s.parameters.camera.maxDistance = 10.0;
  s.parameters.obstaclePerceptor.scanlineCount = 8;
  s.robots[0].placement.position = Eigen::Vector2d(-1.0, -1.0);
  s.robots[0].placement.heading = 0.7;
  s.robots[0].head = {pan, tilt};
  return s;
}

TEST(CameraFrame, FieldOfViewCornersAndScanlineStartsByHand) {
  World w(handCameraScenario(0.0, kPi / 4.0));
  w.step();
  const RobotFrame& f = w.frame(robotIndex(w));
  ASSERT_TRUE(f.perceived);
  EXPECT_DOUBLE_EQ(f.camera.head.pan, 0.0);
  EXPECT_DOUBLE_EQ(f.camera.head.tilt, kPi / 4.0);
  const grid::FieldOfView& fov = f.camera.fieldOfView;
  EXPECT_FALSE(fov.upperClipped);
  // Lower edge 75° down: 0.5 / tan 75° = 0.133975 m ahead, depth along the optical axis
  // 0.133975·cos 45° + 0.5·sin 45° = 0.448288 m, so the corners lie ±0.448288 m aside (robot
  // frame, whatever the robot's pose on the field).
  EXPECT_NEAR(fov.corners[0].x(), 0.133975, 1e-6);
  EXPECT_NEAR(fov.corners[0].y(), 0.448288, 1e-6);
  EXPECT_NEAR(fov.corners[1].y(), -0.448288, 1e-6);
  // Upper edge 15° down: 0.5 / tan 15° = 1.866025 m, depth 1.673033 m.
  EXPECT_NEAR(fov.corners[2].x(), 1.866025, 1e-6);
  EXPECT_NEAR(fov.corners[2].y(), -1.673033, 1e-6);
  EXPECT_NEAR(fov.corners[3].x(), 1.866025, 1e-6);
  EXPECT_NEAR(fov.corners[3].y(), 1.673033, 1e-6);
  // Scanline i sits at u = −1 + (2i + 1)/8; its start is on the lower edge, y = −u·0.448288.
  ASSERT_EQ(f.camera.scanlines.size(), 8U);
  for (std::size_t i = 0; i < 8; ++i) {
    const double u = -1.0 + (2.0 * static_cast<double>(i) + 1.0) / 8.0;
    EXPECT_NEAR(f.camera.scanlines[i].start.x(), 0.133975, 1e-6);
    EXPECT_NEAR(f.camera.scanlines[i].start.y(), -u * 0.448288, 1e-6);
    // Nothing within 1.9 m of this robot: free up to the upper edge, y = −u·1.673033.
    EXPECT_EQ(f.camera.scanlines[i].kind, grid::PerceptClass::Free);
    EXPECT_NEAR(f.camera.scanlines[i].point.x(), 1.866025, 1e-6);
    EXPECT_NEAR(f.camera.scanlines[i].point.y(), -u * 1.673033, 1e-6);
  }
}

TEST(CameraFrame, UpperCornersAboveTheHorizonAreClipped) {
  World w(handCameraScenario(kPi / 2.0, 0.0));
  w.step();
  const grid::FieldOfView& fov = w.frame(robotIndex(w)).camera.fieldOfView;
  EXPECT_TRUE(fov.upperClipped);
  EXPECT_NEAR(fov.corners[2].norm(), 10.0, 1e-9);
  EXPECT_NEAR(fov.corners[3].norm(), 10.0, 1e-9);
  // Looking left and level, the lower edge is 30° down: 0.866 m to the robot's left.
  EXPECT_NEAR(fov.corners[0].y(), 0.5 / std::tan(kPi / 6.0), 1e-9);
}

TEST(ObstaclePerceptor, PoleAtOnePointFiveMetresLandsWithinItsNoiseOfTheBase) {
  Scenario s = test::standingRobot(false);
  s.objects.push_back(test::poleRelative("pole", "robot-1", 1.5, 0.0));
  s.robots[0].head = {0.0, std::atan2(0.5, 1.5)};  // image centre on the pole's base
  World w(s, 11);
  const WorldObject* pole = test::objectNamed(w, "pole");
  ASSERT_NE(pole, nullptr);
  const std::size_t r = robotIndex(w);
  int hits = 0;
  double sumX = 0.0;
  int central = 0;
  for (int frame = 0; frame < 150; ++frame) {
    w.step();
    const RobotFrame& f = w.frame(r);
    int hitsThisFrame = 0;
    for (std::size_t i = 0; i < f.camera.scanlines.size(); ++i) {
      const ScanlineTruth& t = f.truth.scanlines[i];
      const grid::ScanlinePercept& p = f.camera.scanlines[i];
      if (t.object != pole->id) {
        continue;
      }
      ++hitsThisFrame;
      if (p.kind != grid::PerceptClass::Obstacle || t.outlier) {
        continue;
      }
      ++hits;
      // The true base point lies on the pole's rim, 1.45 m ahead give or take its curve.
      EXPECT_TRUE(t.onBase);
      EXPECT_NEAR((t.groundPoint - Eigen::Vector2d(1.5, 0.0)).norm(), 0.05, 1e-6);
      // The percept is within 4σ of it, σ from the reported head deviations (figure 6.4).
      const Eigen::Vector2d sigma =
          w.camera().groundStdDev(t.groundPoint, f.camera.head.panStdDev, f.camera.head.tiltStdDev);
      const Eigen::Vector2d radial = t.groundPoint.normalized();
      const Eigen::Vector2d error = p.point - t.groundPoint;
      EXPECT_LT(std::abs(error.dot(radial)), 4.0 * sigma.x() + 1e-3);
      EXPECT_LT(std::abs(error.x() * radial.y() - error.y() * radial.x()), 4.0 * sigma.y() + 1e-3);
      if (std::abs(t.groundPoint.y()) < 0.02) {
        sumX += p.point.x();
        ++central;
      }
    }
    // 60 scanlines over 60°: the pole's ±1.9° give three or four of them.
    EXPECT_GE(hitsThisFrame, 3);
    EXPECT_LE(hitsThisFrame, 5);
  }
  ASSERT_GT(central, 100);
  // Standing still: σ_tilt = √(0.004² + 0.002²) rad, at 1.45 m that is 0.5/sin²(18.97°)·σ
  // = 21 mm radially; the mean of the central percepts is within it of 1.45 m.
  const Eigen::Vector2d sigma =
      w.camera().groundStdDev({1.45, 0.0}, 0.005, std::hypot(0.004, 0.002));
  EXPECT_NEAR(sigma.x(), 0.021, 0.002);
  EXPECT_NEAR(sumX / central, 1.45, sigma.x());
  EXPECT_GT(hits, 0);
}

TEST(ObstaclePerceptor, PoleBehindAnotherPoleIsNotSeen) {
  // Figure 6.7's hidden pylon: the far pole (3 m) stands in the shadow of the near one
  // (1.5 m), whose ±1.9° cover its ±0.95°.
  for (const bool withNearPole : {true, false}) {
    Scenario s = test::standingRobot(false);
    if (withNearPole) {
      s.objects.push_back(test::poleRelative("near", "robot-1", 1.5, 0.0));
    }
    s.objects.push_back(test::poleRelative("far", "robot-1", 3.0, 0.0));
    s.robots[0].head = {0.0, std::atan2(0.5, 2.2)};
    World w(s, 5);
    const int far = test::objectNamed(w, "far")->id;
    const Eigen::Vector2d farBase(3.0, 0.0);  // robot frame
    int farSeen = 0;
    int nearSeen = 0;
    for (int frame = 0; frame < 60; ++frame) {
      w.step();
      const RobotFrame& f = w.frame(robotIndex(w));
      for (std::size_t i = 0; i < f.camera.scanlines.size(); ++i) {
        const grid::ScanlinePercept& p = f.camera.scanlines[i];
        if (f.truth.scanlines[i].object == far) {
          ++farSeen;
        } else if (f.truth.scanlines[i].object >= 0) {
          ++nearSeen;
        }
        if (withNearPole && p.kind == grid::PerceptClass::Obstacle &&
            !f.truth.scanlines[i].outlier) {
          EXPECT_GT((p.point - farBase).norm(), 0.4) << "a percept lands at the hidden pole";
        }
      }
    }
    if (withNearPole) {
      EXPECT_EQ(farSeen, 0);
      EXPECT_GT(nearSeen, 60);
    } else {
      EXPECT_GT(farSeen, 60);  // the control: alone, the far pole is seen
    }
  }
}

TEST(ObstaclePerceptor, ObstacleRightInFrontGivesPartialPercepts) {
  Scenario s = test::standingRobot(true);
  // A 0.1 m pole 0.45 m ahead: its near side (0.35 m) is below the image's lower edge, which
  // at tilt 0.45 rad looks 0.45 + 0.4015 rad down and meets the ground 0.44 m ahead. Its
  // shadow is 0.44·tan(asin(0.1/0.45)) = 0.100 m wide there.
  s.objects.push_back(test::poleRelative("front", "robot-1", 0.45, 0.0, 0.1, 0.6));
  World w(s);
  w.step();
  const RobotFrame& f = w.frame(robotIndex(w));
  const int front = test::objectNamed(w, "front")->id;
  int partial = 0;
  for (std::size_t i = 0; i < f.camera.scanlines.size(); ++i) {
    const grid::ScanlinePercept& p = f.camera.scanlines[i];
    EXPECT_NEAR(p.start.x(), 0.5 / std::tan(0.45 + 0.5 * 0.8029), 0.05);
    if (std::abs(p.start.y()) < 0.09) {
      EXPECT_EQ(p.kind, grid::PerceptClass::Partial) << "scanline " << i;
      EXPECT_EQ(p.point, p.start);
      EXPECT_EQ(f.truth.scanlines[i].object, front);
      ++partial;
    } else if (std::abs(p.start.y()) > 0.12) {
      EXPECT_NE(p.kind, grid::PerceptClass::Partial) << "scanline " << i;
    }
  }
  EXPECT_GE(partial, 4);
}

TEST(ObstaclePerceptor, FreeScanlinesEndAtTheUpperImageEdge) {
  Scenario s = test::standingRobot(true);
  s.robots[0].head = {0.3, 0.9};  // upper edge 0.9 − 0.4015 rad down: 0.915 m away
  World w(s);
  w.step();
  const RobotFrame& f = w.frame(robotIndex(w));
  const Eigen::Isometry3d head = w.camera().nominalPose({0.3, 0.9});
  const ObstaclePerceptor perceptor(w.camera(), s.parameters.obstaclePerceptor);
  for (std::size_t i = 0; i < f.camera.scanlines.size(); ++i) {
    const grid::ScanlinePercept& p = f.camera.scanlines[i];
    const double u = perceptor.scanlineU(static_cast<int>(i));
    ASSERT_EQ(p.kind, grid::PerceptClass::Free);
    EXPECT_LT((p.point - w.camera().groundPointClipped(head, u, 1.0)).norm(), 1e-9);
    EXPECT_LT((p.start - w.camera().groundPointClipped(head, u, -1.0)).norm(), 1e-9);
  }
  // The centre of the upper edge: 0.5 / tan(0.4985) = 0.9163 m along the pan direction.
  const grid::ScanlinePercept& middle = f.camera.scanlines[30];
  EXPECT_NEAR(middle.point.norm(), 0.5 / std::tan(0.9 - 0.5 * 0.8029), 0.01);
  EXPECT_NEAR(std::atan2(middle.point.y(), middle.point.x()), 0.3, 0.02);
}

TEST(ObstaclePerceptor, OutliersProjectTheObjectsSideFarBehindItsBase) {
  Scenario s = test::standingRobot(true);
  s.parameters.obstaclePerceptor.outlierRate = 0.5;
  s.objects.push_back(test::poleRelative("pole", "robot-1", 1.5, 0.0));
  s.robots[0].head = {0.0, std::atan2(0.5, 1.5)};
  World w(s, 3);
  int outliers = 0;
  int obstacles = 0;
  for (int frame = 0; frame < 100; ++frame) {
    w.step();
    const RobotFrame& f = w.frame(robotIndex(w));
    for (std::size_t i = 0; i < f.camera.scanlines.size(); ++i) {
      const grid::ScanlinePercept& p = f.camera.scanlines[i];
      if (p.kind != grid::PerceptClass::Obstacle) {
        continue;
      }
      ++obstacles;
      if (f.truth.scanlines[i].outlier) {
        ++outliers;
        // A point 0.3-0.9 of 0.5 m up the pole's side projects from the camera 0.5 m high to
        // 1.45 / (1 − z/0.5) ≥ 2.07 m, or beyond the horizon (clipped at 4.5 m).
        EXPECT_GT(p.point.norm(), 2.0);
        EXPECT_LE(p.point.norm(), 4.5 + 1e-9);
      } else {
        EXPECT_NEAR(p.point.norm(), 1.475, 0.03);  // 1.45 m, more for lines grazing the rim
      }
    }
  }
  ASSERT_GT(obstacles, 200);
  EXPECT_NEAR(static_cast<double>(outliers) / obstacles, 0.5, 0.08);
}

TEST(ObstaclePerceptor, ScanlinesNearTheImageEdgeSeeObjectsSides) {
  // Figure 5.1a without any injected outlier: looking down, the ground lines of the image
  // columns radiate from a point behind the robot (where the camera's vertical axis meets the
  // ground), not from the robot, so a column can pass beside a pole and then meet its shadow:
  // the first obstacle pixel is on the pole's side and projects behind its base.
  Scenario s = test::standingRobot(true);
  s.objects.push_back(test::poleRelative("pole", "robot-1", 0.9, 0.35, 0.05, 0.6));
  s.parameters.obstaclePerceptor.scanlineCount = 400;
  s.robots[0].head = {0.0, 0.75};
  World w(s);
  w.step();
  const RobotFrame& f = w.frame(robotIndex(w));
  int onBase = 0;
  int onSide = 0;
  for (const ScanlineTruth& t : f.truth.scanlines) {
    if (t.object < 0) {
      continue;
    }
    if (t.onBase) {
      ++onBase;
    } else if (!t.outlier) {
      ++onSide;
      // The side point lies behind the pole as seen from the camera, in its shadow.
      EXPECT_GT(t.groundPoint.norm(), Eigen::Vector2d(0.9, 0.35).norm());
    }
  }
  EXPECT_GT(onBase, 0);
  EXPECT_GT(onSide, 0);
}

}  // namespace
}  // namespace world
