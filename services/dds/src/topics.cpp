#include "dds/topics.hpp"

#include <array>
#include <charconv>
#include <stdexcept>

namespace gridgaze::dds {

namespace {

constexpr std::string_view kPrefix = "gridgaze/";

constexpr std::array<TopicInfo, 16> kTopics{{
    {TopicId::Percepts, "gridgaze/percepts", "gridgaze::Percepts", QosPreset::SensorData,
     Scope::Robot},
    {TopicId::RobotState, "gridgaze/robot_state", "gridgaze::RobotState", QosPreset::SensorData,
     Scope::Robot},
    {TopicId::Ball, "gridgaze/ball", "gridgaze::BallModel", QosPreset::SensorData, Scope::Robot},
    {TopicId::ObstacleMap, "gridgaze/obstacle_map", "gridgaze::Grid", QosPreset::LatestState,
     Scope::Robot},
    {TopicId::OccupancyMap, "gridgaze/occupancy_map", "gridgaze::Grid", QosPreset::LatestState,
     Scope::Robot},
    {TopicId::EntropyMap, "gridgaze/entropy_map", "gridgaze::Grid", QosPreset::LatestState,
     Scope::Robot},
    {TopicId::GazeFeed, "gridgaze/gaze_feed", "gridgaze::GazeFeed", QosPreset::LatestState,
     Scope::Robot},
    {TopicId::GazeCommand, "gridgaze/gaze_command", "gridgaze::GazeCommand", QosPreset::Setpoint,
     Scope::Robot},
    {TopicId::ParamRequest, "gridgaze/param_request", "gridgaze::ParamRequest", QosPreset::Commands,
     Scope::Robot},
    {TopicId::ParamReply, "gridgaze/param_reply", "gridgaze::ParamReply", QosPreset::Commands,
     Scope::Robot},
    {TopicId::Status, "gridgaze/status", "gridgaze::ServiceStatus", QosPreset::LatestState,
     Scope::Robot},
    {TopicId::TeamShare, "gridgaze/team_share", "gridgaze::TeamShare", QosPreset::LatestState,
     Scope::Team},
    {TopicId::RosMap, "map", "nav_msgs::msg::dds_::OccupancyGrid_", QosPreset::LatestState,
     Scope::Ros},
    {TopicId::Path, "gridgaze/path", "gridgaze::Path", QosPreset::LatestState, Scope::Robot},
    {TopicId::RosPlan, "plan", "nav_msgs::msg::dds_::Path_", QosPreset::LatestState, Scope::Ros},
    {TopicId::RosTf, "tf", "tf2_msgs::msg::dds_::TFMessage_", QosPreset::Transforms,
     Scope::RosShared},
}};

}  // namespace

std::optional<std::uint16_t> parseNumbered(std::string_view& text, std::string_view word) {
  if (!text.starts_with(word)) {
    return std::nullopt;
  }
  text.remove_prefix(word.size());
  std::uint16_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end == text.data()) {
    return std::nullopt;
  }
  text.remove_prefix(static_cast<std::size_t>(end - text.data()));
  return value;
}

std::span<const TopicInfo> allTopics() {
  return kTopics;
}

const TopicInfo& topicInfo(TopicId id) {
  for (const auto& info : kTopics) {
    if (info.id == id) {
      return info;
    }
  }
  throw std::invalid_argument("unknown TopicId");
}

std::optional<TopicId> findTopic(std::string_view name, RobotId* robot) {
  for (const auto& info : kTopics) {
    if (info.scope == Scope::Ros || info.scope == Scope::RosShared) {
      continue;
    }
    if (name == info.name || name == info.name.substr(kPrefix.size())) {
      return info.id;
    }
  }
  if (name == "map" || name == "ros_map") {
    return TopicId::RosMap;
  }
  if (name == "plan" || name == "ros_plan") {
    return TopicId::RosPlan;
  }
  if (name == "tf" || name == "rt/tf") {
    return TopicId::RosTf;
  }
  // rt/team<T>/robot<R>/map
  std::string_view rest = name;
  if (!rest.starts_with("rt/")) {
    return std::nullopt;
  }
  rest.remove_prefix(3);
  const auto team = parseNumbered(rest, "team");
  if (!team || !rest.starts_with('/')) {
    return std::nullopt;
  }
  rest.remove_prefix(1);
  const auto number = parseNumbered(rest, "robot");
  if (!number || (rest != "/map" && rest != "/plan")) {
    return std::nullopt;
  }
  if (robot != nullptr) {
    *robot = RobotId{*team, *number};
  }
  return rest == "/map" ? TopicId::RosMap : TopicId::RosPlan;
}

std::string teamPartition(std::uint16_t team) {
  return std::string(kPrefix) + "team" + std::to_string(team);
}

std::string robotPartition(std::uint16_t team, std::uint16_t robot) {
  return teamPartition(team) + "/robot" + std::to_string(robot);
}

std::string teamRobotsWildcard(std::uint16_t team) {
  return teamPartition(team) + "/robot*";
}

std::string rosMapTopicName(std::uint16_t team, std::uint16_t robot) {
  return "rt/team" + std::to_string(team) + "/robot" + std::to_string(robot) + "/map";
}

std::string rosPlanTopicName(std::uint16_t team, std::uint16_t robot) {
  return "rt/team" + std::to_string(team) + "/robot" + std::to_string(robot) + "/plan";
}

std::string rosBaseLinkFrame(std::uint16_t team, std::uint16_t robot) {
  return "team" + std::to_string(team) + "/robot" + std::to_string(robot) + "/base_link";
}

Endpoint endpointFor(TopicId id, RobotId who) {
  const TopicInfo& info = topicInfo(id);
  switch (info.scope) {
    case Scope::Robot:
    case Scope::Team:
      return {std::string(info.name), robotPartition(who.team, who.robot), info.qos};
    case Scope::RosShared:
      return {"rt/" + std::string(info.name), std::string(), info.qos};
    case Scope::Ros:
      return {id == TopicId::RosPlan ? rosPlanTopicName(who.team, who.robot)
                                     : rosMapTopicName(who.team, who.robot),
              std::string(), info.qos};
  }
  throw std::invalid_argument("unknown Scope");
}

Endpoint readerEndpointFor(TopicId id, RobotId who) {
  if (topicInfo(id).scope == Scope::Team) {
    return teamWideEndpointFor(id, who.team);
  }
  return endpointFor(id, who);
}

Endpoint teamWideEndpointFor(TopicId id, std::uint16_t team) {
  const TopicInfo& info = topicInfo(id);
  if (info.scope == Scope::RosShared) {
    return endpointFor(id, RobotId{team, 0});  // one topic for every robot
  }
  if (info.scope == Scope::Ros) {
    // ROS names carry the robot; there is no wildcard over topic names.
    throw std::invalid_argument("the ROS map has one topic per robot: use endpointFor");
  }
  return {std::string(info.name), teamRobotsWildcard(team), info.qos};
}

ResourceLimits readerLimits(TopicId id, bool teamWide, std::optional<QosPreset> preset) {
  const TopicInfo& info = topicInfo(id);
  const QosPreset qos = preset.value_or(info.qos);
  const std::int32_t keysPerRobot = id == TopicId::Status ? kMaxServicesPerRobot : 1;
  const std::int32_t robots = teamWide ? std::int32_t{kMaxTeamRobots} + 1 : 1;
  const std::int32_t depth = historyDepth(qos);
  const std::int32_t keys = robots * keysPerRobot;
  // Only a best-effort reader may have its instances bounded: a dispose of a new key passes no
  // filter (it has no data), and a reliable reader that refuses it stalls every delivery of the
  // process (qos.hpp: ResourceLimits). With keys bounded by the filter, the samples are too.
  const bool bestEffort = qos == QosPreset::SensorData;
  return {bestEffort ? keys : DDS_LENGTH_UNLIMITED, depth, keys * depth};
}

std::optional<std::uint16_t> robotOfPartition(std::string_view partition, std::uint16_t team) {
  const std::string prefix = teamPartition(team) + "/";
  if (!partition.starts_with(prefix)) {
    return std::nullopt;
  }
  std::string_view rest = partition.substr(prefix.size());
  const auto robot = parseNumbered(rest, "robot");
  // Only the canonical spelling: "robot01" or "robot1 " would be another partition name, one
  // that permissions do not grant as robot 1's.
  if (!robot || partition != robotPartition(team, *robot)) {
    return std::nullopt;
  }
  return robot;
}

}  // namespace gridgaze::dds
