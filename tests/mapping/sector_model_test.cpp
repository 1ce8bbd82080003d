// SectorModel (4.2) against hand-worked sectors, aging (five times faster in view), the odometry
// transform and the update by obstacle percepts without filtering.
#include "grid/sector_model.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace grid {
namespace {

constexpr double kPi = std::numbers::pi;

// A field of view in front of the robot from 0.3 m to 3 m, ±1 m wide at the far edge.
FieldOfView frontView() {
  FieldOfView fov;
  fov.corners = {Eigen::Vector2d(0.3, 0.2), Eigen::Vector2d(0.3, -0.2), Eigen::Vector2d(3.0, -1.0),
                 Eigen::Vector2d(3.0, 1.0)};
  return fov;
}

CameraFrame framePercepts(const std::vector<ScanlinePercept>& percepts,
                          const FieldOfView& fov = frontView()) {
  CameraFrame f;
  f.fieldOfView = fov;
  f.scanlines = percepts;
  return f;
}

ScanlinePercept obstacleAt(double x, double y) {
  return {PerceptClass::Obstacle, Eigen::Vector2d(0.3, 0.0), Eigen::Vector2d(x, y)};
}

TEST(SectorModel, SectorsOf10Degrees) {
  const SectorModel model;
  EXPECT_DOUBLE_EQ(model.sectorWidth(), kPi / 18.0);
  // Angle 0: (0 + π)/(π/18) = 18.
  EXPECT_EQ(model.sectorOf({1.0, 0.0}), 18);
  EXPECT_EQ(model.sectorOf({1.0, -0.01}), 17);
  EXPECT_EQ(model.sectorOf({-1.0, -1e-9}), 0);
  EXPECT_EQ(model.sectorOf({-1.0, 1e-9}), 35);
  // 90°: 27.
  EXPECT_EQ(model.sectorOf({0.0, 1.0}), 27);
  EXPECT_NEAR(model.sectorCentre(18), kPi / 36.0, 1e-12);
}

TEST(SectorModel, NearestObstaclePerceptPerSectorWithoutFiltering) {
  SectorModel model;
  // Two percepts in sector 18 (0° … 10°) and a lone one, an outlier as the grid would filter
  // it, in sector 20 (20° … 30°): 2.5·(cos 25°, sin 25°).
  model.update(framePercepts({obstacleAt(1.5, 0.05),
                              obstacleAt(1.2, 0.06),
                              obstacleAt(2.2658, 1.0565),
                              {PerceptClass::Free, {0.3, 0.0}, {3.0, -0.2}},
                              {PerceptClass::Partial, {0.3, -0.5}, {0.3, -0.5}}}),
               Eigen::Isometry2d::Identity(), 0.0);
  const auto s = model.sectors();
  ASSERT_TRUE(s[18].occupied());
  EXPECT_NEAR(s[18].distance, std::hypot(1.2, 0.06), 1e-12);  // 1.201499
  EXPECT_DOUBLE_EQ(s[18].confidence, 1.0);
  EXPECT_TRUE(s[20].occupied());
  EXPECT_FALSE(s[17].occupied());  // free percept: no information in a sector model
  EXPECT_EQ(model.obstaclePoints().size(), 2U);
  // The coordinates for the path planner: sector 18's centre is at 5°, at 1.201499 m:
  // (1.196927, 0.104718).
  const std::vector<Eigen::Vector2d> coordinates = model.obstacleCoordinates();
  ASSERT_EQ(coordinates.size(), 2U);
  EXPECT_NEAR(coordinates[0].x(), 1.201499 * std::cos(kPi / 36.0), 1e-6);
  EXPECT_NEAR(coordinates[0].y(), 1.201499 * std::sin(kPi / 36.0), 1e-6);
}

TEST(SectorModel, AgingIsFiveTimesFasterInView) {
  SectorModelParameters parameters;
  parameters.maxAge = 5.0;
  SectorModel model(parameters);
  model.update(framePercepts({obstacleAt(1.2, 0.06), obstacleAt(-1.0, 0.05)}),
               Eigen::Isometry2d::Identity(), 0.0);
  // 0.5 s later, nothing seen: the sector in view (1.2, 0.06) loses 5·0.5/5 = 0.5, the one
  // behind the robot 0.5/5 = 0.1.
  model.update(framePercepts({}), Eigen::Isometry2d::Identity(), 0.5);
  const auto s = model.sectors();
  EXPECT_NEAR(s[18].confidence, 0.5, 1e-12);
  const int behind = model.sectorOf({-1.0, 0.05});
  EXPECT_NEAR(s[static_cast<std::size_t>(behind)].confidence, 0.9, 1e-12);
  // Another 0.5 s in view: 0 and the sector is unoccupied again.
  model.update(framePercepts({}), Eigen::Isometry2d::Identity(), 0.5);
  EXPECT_FALSE(model.sectors()[18].occupied());
  EXPECT_TRUE(std::isinf(model.sectors()[18].distance));
  // Without an image (no field of view), aging is the slow one.
  model.update(Eigen::Isometry2d::Identity(), 1.0);
  EXPECT_NEAR(model.sectors()[static_cast<std::size_t>(behind)].confidence, 0.6, 1e-12);
}

TEST(SectorModel, OdometryTransformMovesAndResortsThePoints) {
  SectorModel model;
  model.update(framePercepts({obstacleAt(1.2, 0.06)}), Eigen::Isometry2d::Identity(), 0.0);
  // The robot walked 0.5 m forward: robotNew_T_robotOld translates by (−0.5, 0).
  Eigen::Isometry2d forward = Eigen::Isometry2d::Identity();
  forward.translate(Eigen::Vector2d(-0.5, 0.0));
  model.update(forward, 0.0);
  EXPECT_NEAR(model.sectors()[18].distance, std::hypot(0.7, 0.06), 1e-12);
  EXPECT_NEAR(model.sectors()[18].point.x(), 0.7, 1e-12);
  // The robot turned 90° to the left: the point, now at bearing 4.9°, goes to −85.1°, sector
  // (−85.1° + 180°)/10° = 9.
  Eigen::Isometry2d turn = Eigen::Isometry2d::Identity();
  turn.rotate(-kPi / 2.0);
  model.update(turn, 0.0);
  EXPECT_FALSE(model.sectors()[18].occupied());
  ASSERT_TRUE(model.sectors()[9].occupied());
  EXPECT_NEAR(model.sectors()[9].point.y(), -0.7, 1e-12);
}

TEST(SectorModel, InsideFieldOfView) {
  const FieldOfView fov = frontView();
  EXPECT_TRUE(insideFieldOfView(fov, {1.0, 0.0}));
  EXPECT_TRUE(insideFieldOfView(fov, {2.9, 0.9}));
  EXPECT_FALSE(insideFieldOfView(fov, {0.2, 0.0}));
  EXPECT_FALSE(insideFieldOfView(fov, {1.0, 0.9}));
  EXPECT_FALSE(insideFieldOfView(fov, {-1.0, 0.0}));
}

}  // namespace
}  // namespace grid
