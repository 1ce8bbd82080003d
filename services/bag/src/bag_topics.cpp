#include "bag/bag_topics.hpp"

#include <stdexcept>

namespace gridgaze::bag {

std::string bagTopicName(dds::TopicId topic, dds::RobotId robot) {
  return "/team" + std::to_string(robot.team) + "/robot" + std::to_string(robot.robot) + "/" +
         std::string(dds::topicInfo(topic).name);
}

std::optional<BagTopicName> parseBagTopicName(std::string_view name) {
  std::string_view rest = name;
  const auto team = dds::parseNumbered(rest, "/team");
  if (!team) {
    return std::nullopt;
  }
  const auto robot = dds::parseNumbered(rest, "/robot");
  if (!robot || !rest.starts_with('/')) {
    return std::nullopt;
  }
  rest.remove_prefix(1);
  for (const dds::TopicInfo& info : dds::allTopics()) {
    if (info.scope != dds::Scope::Ros && info.scope != dds::Scope::RosShared && rest == info.name) {
      const BagTopicName parsed{info.id, {*team, *robot}};
      if (bagTopicName(parsed.topic, parsed.robot) != name) {
        return std::nullopt;  // "robot01" and the like: not the canonical spelling
      }
      return parsed;
    }
  }
  return std::nullopt;
}

const dds_topic_descriptor_t& topicDescriptor(dds::TopicId topic) {
  using dds::TopicId;
  switch (topic) {
    case TopicId::Percepts:
      return dds::DdsType<dds::TopicType_t<TopicId::Percepts>>::descriptor();
    case TopicId::RobotState:
      return dds::DdsType<dds::TopicType_t<TopicId::RobotState>>::descriptor();
    case TopicId::Ball:
      return dds::DdsType<dds::TopicType_t<TopicId::Ball>>::descriptor();
    case TopicId::ObstacleMap:
    case TopicId::OccupancyMap:
    case TopicId::EntropyMap:
      return dds::DdsType<dds::TopicType_t<TopicId::ObstacleMap>>::descriptor();
    case TopicId::GazeFeed:
      return dds::DdsType<dds::TopicType_t<TopicId::GazeFeed>>::descriptor();
    case TopicId::GazeCommand:
      return dds::DdsType<dds::TopicType_t<TopicId::GazeCommand>>::descriptor();
    case TopicId::ParamRequest:
      return dds::DdsType<dds::TopicType_t<TopicId::ParamRequest>>::descriptor();
    case TopicId::ParamReply:
      return dds::DdsType<dds::TopicType_t<TopicId::ParamReply>>::descriptor();
    case TopicId::Status:
      return dds::DdsType<dds::TopicType_t<TopicId::Status>>::descriptor();
    case TopicId::TeamShare:
      return dds::DdsType<dds::TopicType_t<TopicId::TeamShare>>::descriptor();
    case TopicId::RosMap:
      return dds::DdsType<dds::TopicType_t<TopicId::RosMap>>::descriptor();
    case TopicId::Path:
      return dds::DdsType<dds::TopicType_t<TopicId::Path>>::descriptor();
    case TopicId::RosPlan:
      return dds::DdsType<dds::TopicType_t<TopicId::RosPlan>>::descriptor();
    case TopicId::RosTf:
      return dds::DdsType<dds::TopicType_t<TopicId::RosTf>>::descriptor();
  }
  throw std::invalid_argument("unknown TopicId");
}

}  // namespace gridgaze::bag
