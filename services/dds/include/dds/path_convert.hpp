// Conversions of a planned path (issue 19) to its DDS samples: gridgaze/path and ROS 2's
// nav_msgs/Path for RViz2. Plain values in, so that the DDS layer needs no planning library.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>

#include "dds/sample.hpp"
#include "dds/topics.hpp"
#include "dds/types.hpp"

namespace gridgaze::dds {

struct PathSummary {
  std::uint8_t status = 0;   // grid::PlanStatus as a number (path.idl)
  std::uint8_t planner = 0;  // 0 astar, 1 potential-field
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  double length = 0.0;  // m
  double cost = 0.0;
};

// gridgaze/path: the waypoints (world, m) with the plan's summary, keyed by `who`.
Sample<gridgaze_Path> toDdsPath(std::span<const Eigen::Vector2d> waypoints,
                                const PathSummary& summary, double sourceTime, RobotId who);
// nav_msgs/Path in frame "map" (the field frame, as the ROS map's): one PoseStamped per waypoint,
// heading along the segment that leaves it (the last keeps its predecessor's), every stamp the
// plan's. sourceTime >= 0.
Sample<nav_msgs_msg_dds__Path_> toRosPath(std::span<const Eigen::Vector2d> waypoints,
                                          double sourceTime);

}  // namespace gridgaze::dds
