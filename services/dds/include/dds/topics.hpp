// The catalogue of gridgaze topics: names, types, QoS presets and the partition each lives in.
// One place decides where a sample goes, so that services, tools and tests cannot disagree.
//
// Isolation (DESIGN.md: internal topics see their own robot, team topics their own team, two
// teams never mix) is by DDS partition, set on the publisher and subscriber:
//   - a robot's internal topics live in "gridgaze/team<T>/robot<R>";
//   - a team topic (team_share) is written in its sender's robot partition and read by the
//     teammates through the wildcard "gridgaze/team<T>/robot*": which partition a writer may
//     use is what DDS Security's permissions grant per robot certificate, so a share's
//     partition proves its sender, and a receiver refuses a share whose robot field names
//     another robot than its writer's partition (robotOfPartition);
//   - the ROS map and plan live in the default partition (ROS 2 uses no partitions), isolated
//     by their names "rt/team<T>/robot<R>/map" and ".../plan"; rt/tf is one topic for all, as
//     in ROS 2, its frames named per robot ("team<T>/robot<R>/base_link").
// Partitions are matched at discovery, so data of another robot or team is never even sent to
// a reader (no bandwidth on the robots' WiFi for percepts nobody of them reads), unlike a
// content filter, which Cyclone evaluates at the reader. On top of that, every gridgaze type
// carries (team, robot) as its key, and Reader filters keys inside Cyclone (ReaderOptions).
// Tools that watch a whole team read the robots' partitions through the wildcard
// "gridgaze/team<T>/robot*". Domain ids stay free for whole deployments (or parallel tests).
//
// | topic                  | type                               | QoS preset   | partition |
// | gridgaze/percepts      | gridgaze::Percepts                 | sensor-data  | robot     |
// | gridgaze/robot_state   | gridgaze::RobotState               | sensor-data  | robot     |
// | gridgaze/ball          | gridgaze::BallModel                | sensor-data  | robot     |
// | gridgaze/obstacle_map  | gridgaze::Grid                     | latest-state | robot     |
// | gridgaze/occupancy_map | gridgaze::Grid                     | latest-state | robot     |
// | gridgaze/entropy_map   | gridgaze::Grid (GRID_ENTROPY)      | latest-state | robot     |
// | gridgaze/gaze_feed     | gridgaze::GazeFeed                 | latest-state | robot     |
// | gridgaze/gaze_command  | gridgaze::GazeCommand              | setpoint     | robot     |
// | gridgaze/param_request | gridgaze::ParamRequest             | commands     | robot     |
// | gridgaze/param_reply   | gridgaze::ParamReply               | commands     | robot     |
// | gridgaze/status        | gridgaze::ServiceStatus            | latest-state | robot     |
// | gridgaze/team_share    | gridgaze::TeamShare                | latest-state | robot (w) |
// | rt/team<T>/robot<R>/map| nav_msgs::msg::dds_::OccupancyGrid_| latest-state | default   |
// | gridgaze/path          | gridgaze::Path                     | latest-state | robot     |
// | rt/team<T>/robot<R>/plan| nav_msgs::msg::dds_::Path_        | latest-state | default   |
// | rt/tf                  | tf2_msgs::msg::dds_::TFMessage_    | transforms   | default   |
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "dds/qos.hpp"
#include "dds/types.hpp"

namespace gridgaze::dds {

enum class TopicId {
  Percepts,
  RobotState,
  Ball,
  ObstacleMap,
  OccupancyMap,
  EntropyMap,
  GazeFeed,
  GazeCommand,
  ParamRequest,
  ParamReply,
  Status,
  TeamShare,
  RosMap,
  Path,
  RosPlan,
  RosTf,
};

// Which partition a topic's endpoints join. Robot: readers and writers in the robot's own
// partition. Team: writers in their robot's partition, readers in the team-wide wildcard. Ros: the
// default partition, one topic per robot named rt/team<T>/robot<R>/<name>. RosShared: the default
// partition, one topic for every robot and team, rt/<name> (rt/tf, as ROS 2 has one /tf).
enum class Scope { Robot, Team, Ros, RosShared };

struct TopicInfo {
  TopicId id;
  std::string_view name;  // DDS topic name; for ROS topics the leaf name ("map", "plan")
  std::string_view typeName;
  QosPreset qos;
  Scope scope;
};

// A robot of a team. Team numbers are the GameController's; robot numbers start at 1. Robot 0
// stands for "no particular robot" (a team-level tool or the world service).
struct RobotId {
  std::uint16_t team = 1;
  std::uint16_t robot = 0;
  bool operator==(const RobotId&) const = default;
};

std::span<const TopicInfo> allTopics();
const TopicInfo& topicInfo(TopicId id);
// Accepts a full name ("gridgaze/ball"), a short one ("ball"), or a ROS name
// ("rt/team1/robot2/map", ".../plan", also filling *robot when given).
std::optional<TopicId> findTopic(std::string_view name, RobotId* robot = nullptr);

std::string teamPartition(std::uint16_t team);                         // "gridgaze/team<T>"
std::string robotPartition(std::uint16_t team, std::uint16_t robot);   // ".../robot<R>"
std::string teamRobotsWildcard(std::uint16_t team);                    // ".../robot*"
std::string rosMapTopicName(std::uint16_t team, std::uint16_t robot);  // "rt/team<T>/robot<R>/map"
// "rt/team<T>/robot<R>/plan"
std::string rosPlanTopicName(std::uint16_t team, std::uint16_t robot);
// The tf frame of a robot's body, child of "map" on rt/tf: "team<T>/robot<R>/base_link" (REP 105
// names the robot's frame base_link; the prefix keeps robots of both teams apart).
std::string rosBaseLinkFrame(std::uint16_t team, std::uint16_t robot);
// Parses "<word><number>" at the front of `text` ("team3/..." with word "team"), advancing `text`
// past the number; nullopt (text unchanged or partly consumed) when it does not start so.
std::optional<std::uint16_t> parseNumbered(std::string_view& text, std::string_view word);
// R when `partition` is exactly robotPartition(team, R), nullopt otherwise (another team, a
// wildcard, the team partition, trailing text).
std::optional<std::uint16_t> robotOfPartition(std::string_view partition, std::uint16_t team);

// Where a reader or writer of one topic goes: topic name, partition and QoS preset.
struct Endpoint {
  std::string topic;
  std::string partition;
  QosPreset qos = QosPreset::SensorData;
};

// The endpoint robot `who` writes topic `id` on (and reads it on, for robot topics).
Endpoint endpointFor(TopicId id, RobotId who);
// The endpoint robot `who` reads topic `id` on: endpointFor for robot and ROS topics, the
// team-wide one for team topics (a robot reads its teammates' shares).
Endpoint readerEndpointFor(TopicId id, RobotId who);
// The endpoint that sees topic `id` of every robot of `team` (the wildcard partition for robot
// topics). Meant for tools and monitors; services read their own robot with endpointFor.
Endpoint teamWideEndpointFor(TopicId id, std::uint16_t team);

// The resource limits of a reader of topic `id` (issue 17), sized from the team: the keys the
// reader's key filter admits (a robot reader: its robot's key; a team-wide one: robots
// 0..kMaxTeamRobots), times kMaxServicesPerRobot for status (keyed by service too), bound the
// instances of a best-effort reader (reliable ones: unbounded, see ResourceLimits); samples per
// instance are the preset's history depth, samples in all keys x depth. Hand numbers: a mapper's
// robot_state reader keeps 1 instance of 1 sample; its team_share reader at most 17 samples; a
// param_request reader 64; a team's status monitor 17 x 8 = 136. `preset`: the reader's QoS when
// it is not the topic's (a lockstep mapper's reliable sensor readers: instances unbounded).
ResourceLimits readerLimits(TopicId id, bool teamWide, std::optional<QosPreset> preset = {});

// The generated C type of each topic.
template <TopicId Id>
struct TopicTypeOf;
template <>
struct TopicTypeOf<TopicId::Percepts> {
  using type = gridgaze_Percepts;
};
template <>
struct TopicTypeOf<TopicId::RobotState> {
  using type = gridgaze_RobotState;
};
template <>
struct TopicTypeOf<TopicId::Ball> {
  using type = gridgaze_BallModel;
};
template <>
struct TopicTypeOf<TopicId::ObstacleMap> {
  using type = gridgaze_Grid;
};
template <>
struct TopicTypeOf<TopicId::OccupancyMap> {
  using type = gridgaze_Grid;
};
template <>
struct TopicTypeOf<TopicId::EntropyMap> {
  using type = gridgaze_Grid;
};
template <>
struct TopicTypeOf<TopicId::GazeFeed> {
  using type = gridgaze_GazeFeed;
};
template <>
struct TopicTypeOf<TopicId::GazeCommand> {
  using type = gridgaze_GazeCommand;
};
template <>
struct TopicTypeOf<TopicId::ParamRequest> {
  using type = gridgaze_ParamRequest;
};
template <>
struct TopicTypeOf<TopicId::ParamReply> {
  using type = gridgaze_ParamReply;
};
template <>
struct TopicTypeOf<TopicId::Status> {
  using type = gridgaze_ServiceStatus;
};
template <>
struct TopicTypeOf<TopicId::TeamShare> {
  using type = gridgaze_TeamShare;
};
template <>
struct TopicTypeOf<TopicId::RosMap> {
  using type = nav_msgs_msg_dds__OccupancyGrid_;
};
template <>
struct TopicTypeOf<TopicId::Path> {
  using type = gridgaze_Path;
};
template <>
struct TopicTypeOf<TopicId::RosPlan> {
  using type = nav_msgs_msg_dds__Path_;
};
template <>
struct TopicTypeOf<TopicId::RosTf> {
  using type = tf2_msgs_msg_dds__TFMessage_;
};
template <TopicId Id>
using TopicType_t = typename TopicTypeOf<Id>::type;

}  // namespace gridgaze::dds
