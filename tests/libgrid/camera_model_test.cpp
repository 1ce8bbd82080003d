// Camera geometry against values worked out by hand (camera 0.5 m high, tilted 45° down,
// 90° × 60° opening angles so that tan(h/2) = 1 and tan(v/2) = 0.57735).
#include "grid/camera_model.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace grid {
namespace {

constexpr double kPi = std::numbers::pi;

CameraModel handCamera() {
  CameraParameters p;
  p.height = 0.5;
  p.horizontalOpeningAngle = kPi / 2.0;
  p.verticalOpeningAngle = kPi / 3.0;
  p.maxDistance = 10.0;
  return CameraModel(p);
}

TEST(CameraModel, FieldOfViewCornersByHand) {
  const CameraModel camera = handCamera();
  const PanTilt head{0.0, kPi / 4.0};
  const FieldOfView fov = camera.fieldOfView(head);
  EXPECT_FALSE(fov.upperClipped);
  // Lower edge looks 75° down: 0.5/tan 75° = 0.133975 m ahead; the point's depth along the
  // optical axis is 0.133975·cos 45° + 0.5·sin 45° = 0.448288, so it lies ±0.448288 m aside.
  EXPECT_NEAR(fov.corners[0].x(), 0.133975, 1e-5);
  EXPECT_NEAR(fov.corners[0].y(), 0.448288, 1e-5);  // lower-left is to the robot's left
  EXPECT_NEAR(fov.corners[1].y(), -0.448288, 1e-5);
  // Upper edge looks 15° down: 0.5/tan 15° = 1.866025 m; depth 1.673033 m.
  EXPECT_NEAR(fov.corners[2].x(), 1.866025, 1e-5);
  EXPECT_NEAR(fov.corners[2].y(), -1.673033, 1e-5);
  EXPECT_NEAR(fov.corners[3].y(), 1.673033, 1e-5);
  // The image centre hits the ground 0.5 m ahead.
  const auto centre = camera.groundIntersection(head, 0.0, 0.0);
  ASSERT_TRUE(centre.has_value());
  EXPECT_NEAR(centre->x(), 0.5, 1e-9);
  EXPECT_NEAR(centre->y(), 0.0, 1e-9);
}

TEST(CameraModel, UpperCornersAboveHorizonAreClippedAtMaxDistance) {
  const CameraModel camera = handCamera();
  const PanTilt head{kPi / 2.0, 0.0};  // looking left, level
  const FieldOfView fov = camera.fieldOfView(head);
  EXPECT_TRUE(fov.upperClipped);
  EXPECT_NEAR(fov.corners[2].norm(), 10.0, 1e-9);
  EXPECT_NEAR(fov.corners[3].norm(), 10.0, 1e-9);
  // Lower corners look 30° down: 0.866 m ahead (to the robot's left now).
  EXPECT_NEAR(fov.corners[0].y(), 0.5 / std::tan(kPi / 6.0), 1e-9);
  EXPECT_FALSE(camera.groundIntersection(head, 0.0, 0.5).has_value());
}

TEST(CameraModel, ProjectionIsTheInverseOfTheGroundIntersection) {
  const CameraModel camera = handCamera();
  const PanTilt head{0.3, 0.6};
  const auto ground = camera.groundIntersection(head, 0.4, -0.2);
  ASSERT_TRUE(ground.has_value());
  const auto image = camera.projectToImage(head, {ground->x(), ground->y(), 0.0});
  ASSERT_TRUE(image.has_value());
  EXPECT_NEAR(image->x(), 0.4, 1e-9);
  EXPECT_NEAR(image->y(), -0.2, 1e-9);
  EXPECT_FALSE(camera.projectToImage(head, {-1.0, 0.0, 0.0}).has_value());  // behind
}

TEST(CameraModel, LookAtAndGroundStdDevByHand) {
  const CameraModel camera = handCamera();
  const PanTilt look = camera.lookAt({1.5, 1.5});
  EXPECT_NEAR(look.pan, kPi / 4.0, 1e-12);
  EXPECT_NEAR(look.tilt, 0.231477, 1e-6);  // atan(0.5 / 2.12132)
  // At 1.5 m the point is seen 18.435° down; 0.01 rad less gives 0.5/tan(0.311750) = 1.551548,
  // so 51.5 mm radially; 1.5·tan(0.02) = 30.0 mm laterally.
  const Eigen::Vector2d sigma = camera.groundStdDev({1.5, 0.0}, 0.02, 0.01);
  EXPECT_NEAR(sigma.x(), 0.051548, 1e-5);
  EXPECT_NEAR(sigma.y(), 0.030004, 1e-5);
  // Limits: a point behind the robot asks for a pan beyond the neck.
  const PanTilt behind = camera.lookAt({-1.0, 0.1});
  EXPECT_LE(behind.pan, 1.9);
}

}  // namespace
}  // namespace grid
