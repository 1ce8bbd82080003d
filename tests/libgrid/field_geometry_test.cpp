// Field geometry of table 2.1 and the carpet of the map frame C_m.
#include "grid/field_geometry.hpp"

#include <gtest/gtest.h>

namespace grid {
namespace {

TEST(FieldGeometry, Table2_1Positions) {
  const FieldGeometry field;
  EXPECT_DOUBLE_EQ(field.carpetSize().x(), 7.4);  // 6 m + 2 · 0.7 m
  EXPECT_DOUBLE_EQ(field.carpetSize().y(), 5.4);
  EXPECT_DOUBLE_EQ(field.carpetOrigin().x(), -3.7);
  const auto poles = field.poles();
  ASSERT_EQ(poles.size(), 2U);
  EXPECT_DOUBLE_EQ(poles[0].position.y(), 2.4);  // 2 m + 0.4 m beyond the touch line
  EXPECT_DOUBLE_EQ(poles[1].position.y(), -2.4);
  const auto crossings = field.lineCrossings();
  ASSERT_EQ(crossings.size(), 3U);
  EXPECT_DOUBLE_EQ(crossings[0].position.x(), -1.2);  // 3 m − 1.8 m
  EXPECT_DOUBLE_EQ(crossings[2].position.x(), 1.2);
  const auto goals = field.goals();
  ASSERT_EQ(goals.size(), 2U);
  EXPECT_DOUBLE_EQ(goals[1].centre.x(), 3.25);  // goal line 3 m + half of 0.5 m depth
  EXPECT_DOUBLE_EQ(goals[1].size.y(), 1.5);
  EXPECT_DOUBLE_EQ(goals[0].leftPost.y(), -0.75);
  EXPECT_TRUE(field.insideField({2.9, 1.9}));
  EXPECT_FALSE(field.insideField({3.1, 0.0}));
  EXPECT_TRUE(field.insideCarpet({3.6, 2.6}));
}

TEST(Frames, RobotToWorldToMapChain) {
  // 2.1-2.3: mTr = mTw · wTr. A robot at (1, 0.5) facing +y sees a point 1 m ahead at world
  // (1, 1.5), which is map (4.7, 4.2).
  const FieldGeometry field;
  const GridMapBase geometry = field.carpetGrid(0.05);
  const Pose2 robot{1.0, 0.5, std::numbers::pi / 2.0};
  const Eigen::Vector2d world = robot.transform() * Eigen::Vector2d(1.0, 0.0);
  EXPECT_NEAR(world.x(), 1.0, 1e-12);
  EXPECT_NEAR(world.y(), 1.5, 1e-12);
  const Eigen::Vector2d map = geometry.mapTworld() * robot.transform() * Eigen::Vector2d(1.0, 0.0);
  EXPECT_NEAR(map.x(), 4.7, 1e-12);
  EXPECT_NEAR(map.y(), 4.2, 1e-12);
  EXPECT_NEAR(normalizeAngle(3.5 * std::numbers::pi), -0.5 * std::numbers::pi, 1e-12);
}

}  // namespace
}  // namespace grid
