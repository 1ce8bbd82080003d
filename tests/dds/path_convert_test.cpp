// Issue 19: a planned path to gridgaze/path and to ROS 2's nav_msgs/Path (no participant needed).
#include "dds/path_convert.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace gridgaze::dds {
namespace {

// Waypoints (0, 0) → (1, 0) → (1, 1): headings 0 and π/2, the last keeps π/2; a heading θ is the
// quaternion (0, 0, sin θ/2, cos θ/2) = (0, 0, 0.70711, 0.70711) at π/2. Stamp 12.25 s =
// 12 s + 250000000 ns.
TEST(PathConvert, RosPathHasOnePosePerWaypointHeadingAlongItsSegment) {
  const std::vector<Eigen::Vector2d> waypoints{{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}};
  const auto ros = toRosPath(waypoints, 12.25);
  EXPECT_EQ(ros->header.stamp.sec, 12);
  EXPECT_EQ(ros->header.stamp.nanosec, 250000000U);
  EXPECT_EQ(std::string(ros->header.frame_id), "map");
  const auto poses = elements(ros->poses);
  ASSERT_EQ(poses.size(), 3U);
  EXPECT_DOUBLE_EQ(poses[0].pose.orientation.z, 0.0);
  EXPECT_DOUBLE_EQ(poses[0].pose.orientation.w, 1.0);
  const double half = std::sin(std::numbers::pi / 4.0);
  EXPECT_NEAR(poses[1].pose.orientation.z, half, 1e-12);
  EXPECT_NEAR(poses[2].pose.orientation.w, half, 1e-12);
  EXPECT_DOUBLE_EQ(poses[2].pose.position.y, 1.0);
  EXPECT_EQ(std::string(poses[2].header.frame_id), "map");
  EXPECT_EQ(elements(toRosPath({}, 0.0)->poses).size(), 0U);  // no path: RViz clears it
}

TEST(PathConvert, GridgazePathCarriesTheWaypointsAndTheSummary) {
  const std::vector<Eigen::Vector2d> waypoints{{0.5, -1.0}, {2.0, 0.25}};
  PathSummary summary;
  summary.status = 1;
  summary.planner = 1;
  summary.goal = {2.0, 0.25};
  summary.length = 1.98;
  summary.cost = 2.5;
  const auto path = toDdsPath(waypoints, summary, 3.5, {2, 4});
  EXPECT_EQ(path->team, 2);
  EXPECT_EQ(path->robot, 4);
  EXPECT_DOUBLE_EQ(path->source_time, 3.5);
  EXPECT_EQ(path->status, 1);
  EXPECT_EQ(path->planner, 1);
  EXPECT_DOUBLE_EQ(path->goal.y, 0.25);
  EXPECT_DOUBLE_EQ(path->cost, 2.5);
  const auto points = elements(path->waypoints);
  ASSERT_EQ(points.size(), 2U);
  EXPECT_DOUBLE_EQ(points[0].x, 0.5);
  EXPECT_DOUBLE_EQ(points[1].y, 0.25);
}

}  // namespace
}  // namespace gridgaze::dds
