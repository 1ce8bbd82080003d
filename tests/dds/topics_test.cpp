// The topic catalogue: names, partitions and the lookup the tools use.
#include "dds/topics.hpp"

#include <gtest/gtest.h>

#include <set>

namespace gridgaze::dds {
namespace {

TEST(Topics, NamesAndTypeNamesAreUniqueAndMatchTheGeneratedTypes) {
  std::set<std::string_view> names;
  for (const auto& info : allTopics()) {
    EXPECT_TRUE(names.insert(info.name).second) << info.name;
    EXPECT_EQ(&topicInfo(info.id), &info);
  }
  EXPECT_EQ(names.size(), 16U);
  EXPECT_STREQ(DdsType<TopicType_t<TopicId::RosTf>>::descriptor().m_typename,
               "tf2_msgs::msg::dds_::TFMessage_");
  EXPECT_STREQ(DdsType<TopicType_t<TopicId::RosPlan>>::descriptor().m_typename,
               std::string(topicInfo(TopicId::RosPlan).typeName).c_str());
  EXPECT_STREQ(DdsType<TopicType_t<TopicId::GazeFeed>>::descriptor().m_typename,
               std::string(topicInfo(TopicId::GazeFeed).typeName).c_str());
  EXPECT_STREQ(DdsType<TopicType_t<TopicId::Status>>::descriptor().m_typename,
               std::string(topicInfo(TopicId::Status).typeName).c_str());
  EXPECT_STREQ(DdsType<TopicType_t<TopicId::Percepts>>::descriptor().m_typename,
               "gridgaze::Percepts");
  EXPECT_STREQ(DdsType<TopicType_t<TopicId::RosMap>>::descriptor().m_typename,
               std::string(topicInfo(TopicId::RosMap).typeName).c_str());
}

TEST(Topics, EndpointsPutRobotTopicsTeamTopicsAndTheRosMapInTheirPartitions) {
  const RobotId who{3, 2};
  const Endpoint percepts = endpointFor(TopicId::Percepts, who);
  EXPECT_EQ(percepts.topic, "gridgaze/percepts");
  EXPECT_EQ(percepts.partition, "gridgaze/team3/robot2");
  EXPECT_EQ(percepts.qos, QosPreset::SensorData);
  // What the gaze needs from its own mapper stays in the robot's partition.
  EXPECT_EQ(endpointFor(TopicId::GazeFeed, who).partition, "gridgaze/team3/robot2");
  EXPECT_EQ(endpointFor(TopicId::GazeFeed, who).qos, QosPreset::LatestState);
  const Endpoint share = endpointFor(TopicId::TeamShare, who);
  EXPECT_EQ(share.topic, "gridgaze/team_share");
  // A share is written in its sender's own partition and read from the whole team's.
  EXPECT_EQ(share.partition, "gridgaze/team3/robot2");
  EXPECT_EQ(share.qos, QosPreset::LatestState);
  EXPECT_EQ(readerEndpointFor(TopicId::TeamShare, who).partition, "gridgaze/team3/robot*");
  EXPECT_EQ(readerEndpointFor(TopicId::Percepts, who).partition, "gridgaze/team3/robot2");
  const Endpoint map = endpointFor(TopicId::RosMap, who);
  EXPECT_EQ(map.topic, "rt/team3/robot2/map");
  EXPECT_EQ(map.partition, "");  // ROS 2 uses the default partition
  EXPECT_EQ(map.qos, QosPreset::LatestState);
  EXPECT_EQ(endpointFor(TopicId::GazeCommand, who).qos, QosPreset::Setpoint);
  EXPECT_EQ(teamWideEndpointFor(TopicId::Status, 3).partition, "gridgaze/team3/robot*");
  EXPECT_EQ(teamWideEndpointFor(TopicId::TeamShare, 3).partition, "gridgaze/team3/robot*");
  EXPECT_THROW(teamWideEndpointFor(TopicId::RosMap, 3), std::invalid_argument);
  EXPECT_EQ(endpointFor(TopicId::RosPlan, who).topic, "rt/team3/robot2/plan");
  EXPECT_EQ(endpointFor(TopicId::RosPlan, who).partition, "");
  EXPECT_EQ(endpointFor(TopicId::Path, who).partition, "gridgaze/team3/robot2");
  // One rt/tf for every robot and team, as ROS 2 has one /tf; tf2_ros' QoS.
  for (const Endpoint& tf :
       {endpointFor(TopicId::RosTf, who), readerEndpointFor(TopicId::RosTf, who),
        teamWideEndpointFor(TopicId::RosTf, 3), endpointFor(TopicId::RosTf, RobotId{1, 1})}) {
    EXPECT_EQ(tf.topic, "rt/tf");
    EXPECT_EQ(tf.partition, "");
    EXPECT_EQ(tf.qos, QosPreset::Transforms);
  }
  EXPECT_EQ(rosBaseLinkFrame(3, 2), "team3/robot2/base_link");
}

TEST(Topics, RobotOfPartitionAcceptsOnlyTheCanonicalRobotPartitionOfTheTeam) {
  EXPECT_EQ(robotOfPartition("gridgaze/team3/robot2", 3), std::optional<std::uint16_t>(2));
  EXPECT_EQ(robotOfPartition("gridgaze/team3/robot11", 3), std::optional<std::uint16_t>(11));
  EXPECT_FALSE(robotOfPartition("gridgaze/team3/robot2", 4));   // another team
  EXPECT_FALSE(robotOfPartition("gridgaze/team33/robot2", 3));  // another team, same prefix
  EXPECT_FALSE(robotOfPartition("gridgaze/team3/robot*", 3));   // a wildcard
  EXPECT_FALSE(robotOfPartition("gridgaze/team3", 3));          // the team partition
  EXPECT_FALSE(robotOfPartition("gridgaze/team3/robot02", 3));  // not how robot 2 is spelt
  EXPECT_FALSE(robotOfPartition("gridgaze/team3/robot2/x", 3));
  EXPECT_FALSE(robotOfPartition("", 3));
}

TEST(Topics, FindTopicAcceptsFullShortAndRosNames) {
  EXPECT_EQ(findTopic("gridgaze/ball"), TopicId::Ball);
  EXPECT_EQ(findTopic("ball"), TopicId::Ball);
  EXPECT_EQ(findTopic("occupancy_map"), TopicId::OccupancyMap);
  RobotId robot;
  EXPECT_EQ(findTopic("rt/team4/robot3/map", &robot), TopicId::RosMap);
  EXPECT_EQ(robot, (RobotId{4, 3}));
  EXPECT_FALSE(findTopic("rt/team4/robot/map"));
  EXPECT_FALSE(findTopic("rt/team4/robot3/mapx"));
  EXPECT_EQ(findTopic("rt/team4/robot3/plan", &robot), TopicId::RosPlan);
  EXPECT_EQ(findTopic("path"), TopicId::Path);
  EXPECT_EQ(findTopic("rt/tf"), TopicId::RosTf);
  EXPECT_EQ(findTopic("tf"), TopicId::RosTf);
  EXPECT_FALSE(findTopic("rt/tf2"));
  EXPECT_FALSE(findTopic("gridgaze/nothing"));
}

// Issue 17: the limits follow from the team. Hand numbers: a team-wide reader admits robots 0..16
// (17 keys), status 8 services each (136 keys); keep-last 1, except Commands (64). Instances are
// bounded on best-effort readers only (a reliable one that refuses a sample stalls Cyclone).
TEST(Topics, ReaderLimitsAreSizedFromTheTeam) {
  constexpr std::int32_t kUnlimited = DDS_LENGTH_UNLIMITED;
  EXPECT_EQ(readerLimits(TopicId::RobotState, false), (ResourceLimits{1, 1, 1}));
  EXPECT_EQ(readerLimits(TopicId::Percepts, true), (ResourceLimits{17, 1, 17}));
  EXPECT_EQ(readerLimits(TopicId::TeamShare, true), (ResourceLimits{kUnlimited, 1, 17}));
  EXPECT_EQ(readerLimits(TopicId::ParamRequest, false), (ResourceLimits{kUnlimited, 64, 64}));
  EXPECT_EQ(readerLimits(TopicId::Status, false), (ResourceLimits{kUnlimited, 1, 8}));
  EXPECT_EQ(readerLimits(TopicId::Status, true), (ResourceLimits{kUnlimited, 1, 136}));
  // A lockstep mapper's reliable sensor reader: its instances unbounded like any reliable one's.
  EXPECT_EQ(readerLimits(TopicId::RobotState, false, QosPreset::LockstepSensorData),
            (ResourceLimits{kUnlimited, 1, 1}));
  // rt/tf is keyless (one key) and reliable, 100 deep as tf2_ros' listener.
  EXPECT_EQ(readerLimits(TopicId::RosTf, false), (ResourceLimits{kUnlimited, 100, 100}));
}

}  // namespace
}  // namespace gridgaze::dds
