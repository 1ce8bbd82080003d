// How gridgaze topics are named in a bag (issue 21): one bag topic per DDS topic and robot,
// "/team<T>/robot<R>/<DDS topic name>", e.g. "/team1/robot2/gridgaze/percepts": the robot is the
// writer's partition (gridgaze/team<T>/robot<R>), so a robot's samples stay apart in the bag as
// they are apart on DDS, and the name is a valid ROS 2 topic name. The type is the DDS type name
// ("gridgaze::Percepts"), serialization format "cdr".
#pragma once

#include <dds/dds.h>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "dds/topics.hpp"

namespace gridgaze::bag {

struct BagTopicName {
  dds::TopicId topic;
  dds::RobotId robot;
};

std::string bagTopicName(dds::TopicId topic, dds::RobotId robot);
// The topic and robot of a bag topic name; nullopt for a name of another layout or topic.
std::optional<BagTopicName> parseBagTopicName(std::string_view name);
// The generated type descriptor of a topic (what decodeCdr and a reader of it need).
const dds_topic_descriptor_t& topicDescriptor(dds::TopicId topic);

}  // namespace gridgaze::bag
