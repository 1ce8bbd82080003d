#include "dds/path_convert.hpp"

#include <cmath>

#include "dds/convert.hpp"

namespace gridgaze::dds {

Sample<gridgaze_Path> toDdsPath(std::span<const Eigen::Vector2d> waypoints,
                                const PathSummary& summary, double sourceTime, RobotId who) {
  Sample<gridgaze_Path> sample;
  auto& s = *sample;
  s.team = who.team;
  s.robot = who.robot;
  s.source_time = sourceTime;
  s.status = summary.status;
  s.planner = summary.planner;
  s.goal = {summary.goal.x(), summary.goal.y()};
  s.length = summary.length;
  s.cost = summary.cost;
  const auto points = resizeSequence(s.waypoints, static_cast<std::uint32_t>(waypoints.size()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    points[i] = {waypoints[i].x(), waypoints[i].y()};
  }
  return sample;
}

Sample<nav_msgs_msg_dds__Path_> toRosPath(std::span<const Eigen::Vector2d> waypoints,
                                          double sourceTime) {
  Sample<nav_msgs_msg_dds__Path_> sample;
  auto& s = *sample;
  s.header.stamp = rosTime(sourceTime);
  // The fixed frame of the map (REP 105), which is the field frame C_w.
  assignString(s.header.frame_id, "map");
  const auto poses = resizeSequence(s.poses, static_cast<std::uint32_t>(waypoints.size()));
  double heading = 0.0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (i + 1 < waypoints.size()) {
      const Eigen::Vector2d d = waypoints[i + 1] - waypoints[i];
      heading = std::atan2(d.y(), d.x());
    }
    auto& p = poses[i];
    p.header.stamp = s.header.stamp;
    assignString(p.header.frame_id, "map");
    p.pose.position = {waypoints[i].x(), waypoints[i].y(), 0.0};
    p.pose.orientation = {0.0, 0.0, std::sin(heading / 2.0), std::cos(heading / 2.0)};
  }
  return sample;
}

}  // namespace gridgaze::dds
