// The DDS participant of one service of one robot: it knows its domain, team and robot, and
// owns the topics, publishers and subscribers (one per partition) its readers and writers use.
//
//   Participant participant({.domain = 0, .id = {.team = 1, .robot = 2}, .service = "mapper"});
//   auto percepts = makeReader<TopicId::Percepts>(participant);   // own robot's percepts
//   auto map = makeWriter<TopicId::ObstacleMap>(participant);
//
// Cyclone reads its configuration from CYCLONEDDS_URI when the domain is first created; with
// config/cyclonedds-loopback.xml (Domain id="any") the domain id here chooses the domain.
#pragma once

#include <dds/dds.h>

#include <map>
#include <mutex>
#include <string>

#include "dds/entity.hpp"
#include "dds/error.hpp"
#include "dds/topics.hpp"
#include "dds/types.hpp"

namespace gridgaze::dds {

struct ParticipantOptions {
  dds_domainid_t domain = DDS_DOMAIN_DEFAULT;
  RobotId id;
  // Name of the service ("mapper", "gaze", "world", "gridgaze-inspect", ...). The participant
  // is announced as "gridgaze/team<T>/robot<R>/<service>" (QoS entity name), which DDS tools
  // such as gridgaze-inspect show.
  std::string service;
};

class Participant {
 public:
  explicit Participant(const ParticipantOptions& options);
  ~Participant();
  // Readers, writers and waitsets are created from a participant and must not outlive it; it
  // stays where it is so that nothing needs to follow it around.
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  dds_entity_t handle() const { return participant_.get(); }
  dds_domainid_t domain() const { return domain_; }
  RobotId id() const { return id_; }
  const std::string& name() const { return name_; }

  // The topic `name` of type T in this participant, created on first use. Asking for an
  // existing name with another type throws.
  template <IdlType T>
  dds_entity_t topic(const std::string& name) {
    return topic(name, DdsType<T>::descriptor());
  }
  dds_entity_t topic(const std::string& name, const dds_topic_descriptor_t& descriptor);

  // The publisher / subscriber of a partition (empty: the default partition), created on
  // first use. Partition QoS belongs to publishers and subscribers, not to readers or writers.
  dds_entity_t publisher(const std::string& partition);
  dds_entity_t subscriber(const std::string& partition);

 private:
  struct TopicEntry {
    Entity entity;
    const dds_topic_descriptor_t* descriptor;
  };

  Entity participant_;
  dds_domainid_t domain_;
  RobotId id_;
  std::string name_;
  std::mutex mutex_;  // guards the caches below; endpoints may be created from any thread
  std::map<std::string, TopicEntry> topics_;
  std::map<std::string, Entity> publishers_;
  std::map<std::string, Entity> subscribers_;
};

}  // namespace gridgaze::dds
