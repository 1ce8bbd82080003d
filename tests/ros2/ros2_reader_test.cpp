// Issue 18, "what must hold": a DDS program written against ROS 2's own message definitions
// (gridgaze_ros2_probe, built from ros2_messages.idl alone) reads `map` and `tf` from a running
// team. The probe's map of each robot must be, cell by cell, the OccupancyGridMap the mapper
// published on gridgaze/occupancy_map at the same source time (unknown -1 by table 6.1's
// thresholds, else the percentage); its transforms map -> team1/robot<R>/base_link must be the
// robot_state pose of the same stamp (translation x, y, 0; yaw as the quaternion (0, 0, sin θ/2,
// cos θ/2)).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "dds/convert.hpp"
#include "dds/reader.hpp"
#include "dds/waitset.hpp"
#include "grid/grid_cell.hpp"
#include "team_harness.hpp"

namespace gridgaze::test {
namespace {

namespace fs = std::filesystem;
namespace gdds = gridgaze::dds;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

constexpr std::uint32_t kDomain = 131;
constexpr int kRobots = 3;
constexpr int kTransformsPerRobot = 20;

std::int64_t nanoseconds(std::int64_t sec, std::int64_t nanosec) {
  return sec * 1000000000 + nanosec;
}
std::int64_t nanoseconds(double seconds) {
  return std::llround(seconds * 1e9);
}

struct Pose {
  double x, y, theta;
};

TEST(Ros2Reader, ProgramOnRos2MessageDefinitionsReadsEachRobotsMapAndTransform) {
  LoopbackTeam team({.domain = kDomain, .robots = kRobots, .name = "ros2"});
  team.startAll();
  Statuses statuses;
  ASSERT_TRUE(team.waitForStatus(statuses, 30s, [](const Statuses& s) {
    for (int r = 1; r <= kRobots; ++r) {
      const auto it = s.find({r, "mapper"});
      if (it == s.end() || it->second->cycles < 30) {
        return false;
      }
    }
    return true;
  })) << team.allLogs();

  // What the mappers publish on gridgaze's own topics while the probe runs, by (robot, stamp).
  gdds::ReaderOptions deep;
  deep.historyDepth = 256;
  deep.limits = gdds::ResourceLimits{};  // the depth, not the topic's keep-last-1 bound
  auto states = gdds::makeTeamReader<gdds::TopicId::RobotState>(team.participant(), deep);
  auto occupancy = gdds::makeTeamReader<gdds::TopicId::OccupancyMap>(team.participant(), deep);
  gdds::WaitSet waitset(team.participant());
  waitset.attach(states.dataCondition(), 1);
  waitset.attach(occupancy.dataCondition(), 2);
  std::map<std::pair<int, std::int64_t>, Pose> poses;
  std::map<std::pair<int, std::int64_t>, std::vector<float>> maps;
  std::map<std::pair<int, std::int64_t>, grid::GridMapBase> geometries;
  const auto collect = [&] {
    waitset.wait(100ms);
    for (auto& r : states.take(64)) {
      if (r.valid()) {
        const auto& s = *r.sample;
        poses[{s.robot, nanoseconds(s.source_time)}] = {s.pose.x, s.pose.y, s.pose.theta};
      }
    }
    for (auto& r : occupancy.take(64)) {
      if (r.valid()) {
        const auto& s = *r.sample;
        maps[{s.robot, nanoseconds(s.source_time)}] = gdds::gridValues(s);
        geometries.insert_or_assign({s.robot, nanoseconds(s.source_time)}, gdds::gridGeometry(s));
      }
    }
  };
  // Both readers have matched the mappers (transient local: the newest map is already here).
  for (const auto deadline = Clock::now() + 10s;
       maps.size() < kRobots && Clock::now() < deadline;) {
    collect();
  }
  ASSERT_GE(maps.size(), static_cast<std::size_t>(kRobots));

  ChildProcess probe("ros2-probe",
                     {(kBin / "gridgaze_ros2_probe").string(), std::to_string(kDomain), "1",
                      std::to_string(kRobots), std::to_string(kTransformsPerRobot), "30"},
                     (fs::temp_directory_path() / "gridgaze-ros2-probe.log").string());
  for (const auto deadline = Clock::now() + 40s; probe.running() && Clock::now() < deadline;) {
    collect();
  }
  const std::optional<int> exit = probe.stop(SIGTERM, 5s);
  ASSERT_TRUE(exit.has_value());
  ASSERT_EQ(*exit, 0) << "the probe did not get every robot's map and transforms:\n"
                      << probe.log().substr(0, 4000);

  std::istringstream lines(probe.log());
  std::string line;
  int mapsChecked = 0;
  std::map<int, int> transformsChecked;
  while (std::getline(lines, line)) {
    std::istringstream in(line);
    std::string kind;
    in >> kind;
    if (kind == "MAP") {
      int robot = 0;
      std::int64_t sec = 0, nanosec = 0;
      std::string frame;
      double resolution = 0, ox = 0, oy = 0, qz = 0, qw = 0;
      unsigned width = 0, height = 0, length = 0;
      in >> robot >> sec >> nanosec >> frame >> resolution >> width >> height >> ox >> oy >> qz >>
          qw >> length;
      EXPECT_EQ(frame, "map");
      const auto key = std::make_pair(robot, nanoseconds(sec, nanosec));
      const auto ours = maps.find(key);
      ASSERT_NE(ours, maps.end()) << "no gridgaze/occupancy_map of robot " << robot << " at " << sec
                                  << "." << nanosec;
      const grid::GridMapBase& g = geometries.at(key);
      EXPECT_EQ(width, static_cast<unsigned>(g.sizeX()));
      EXPECT_EQ(height, static_cast<unsigned>(g.sizeY()));
      EXPECT_NEAR(resolution, g.resolution(), 1e-6);
      ASSERT_EQ(length, ours->second.size());
      int mismatches = 0, unknown = 0;
      for (unsigned i = 0; i < length; ++i) {
        int value = 0;
        in >> value;
        const float p = ours->second[i];
        const bool isUnknown = p >= grid::kFreeThreshold && p <= grid::kOccupiedThreshold;
        const int expected = isUnknown ? -1 : static_cast<int>(std::lround(p * 100.0F));
        mismatches += value == expected ? 0 : 1;
        unknown += value == -1 ? 1 : 0;
      }
      EXPECT_EQ(mismatches, 0) << "robot " << robot;
      EXPECT_GT(unknown, 0) << "robot " << robot << ": a map of a running team has unknown cells";
      EXPECT_LT(unknown, static_cast<int>(length)) << "robot " << robot << ": nothing known";
      ++mapsChecked;
    } else if (kind == "TF") {
      std::string frame, child;
      std::int64_t sec = 0, nanosec = 0;
      double x = 0, y = 0, z = 0, qx = 0, qy = 0, qz = 0, qw = 0;
      in >> frame >> child >> sec >> nanosec >> x >> y >> z >> qx >> qy >> qz >> qw;
      EXPECT_EQ(frame, "map");
      int robot = 0;
      ASSERT_EQ(std::sscanf(child.c_str(), "team1/robot%d/base_link", &robot), 1) << child;
      const auto pose = poses.find({robot, nanoseconds(sec, nanosec)});
      if (pose == poses.end()) {
        continue;  // robot_state is best effort: this process may have missed that one
      }
      EXPECT_DOUBLE_EQ(x, pose->second.x);
      EXPECT_DOUBLE_EQ(y, pose->second.y);
      EXPECT_DOUBLE_EQ(z, 0.0);
      EXPECT_DOUBLE_EQ(qx, 0.0);
      EXPECT_DOUBLE_EQ(qy, 0.0);
      EXPECT_NEAR(qz, std::sin(pose->second.theta / 2.0), 1e-12);
      EXPECT_NEAR(qw, std::cos(pose->second.theta / 2.0), 1e-12);
      ++transformsChecked[robot];
    }
  }
  std::cout << "ros2 probe: " << mapsChecked << " maps checked cell by cell; transforms matched:";
  for (const auto& [robot, n] : transformsChecked) {
    std::cout << " robot " << robot << " " << n;
  }
  std::cout << "\n";
  fs::remove(fs::temp_directory_path() / "gridgaze-ros2-probe.log");
  EXPECT_EQ(mapsChecked, kRobots);
  for (int r = 1; r <= kRobots; ++r) {
    // Loopback loses next to nothing; half of the transforms matched is a loose floor.
    EXPECT_GE(transformsChecked[r], kTransformsPerRobot / 2) << "robot " << r;
  }
  std::string why;
  EXPECT_TRUE(team.stopAll(&why)) << why;
}

}  // namespace
}  // namespace gridgaze::test
