#include "dds/participant.hpp"

#include <cstring>
#include <map>
#include <string>

#include "dds/qos.hpp"

namespace gridgaze::dds {

namespace {

using CreateInPartition = dds_entity_t (*)(dds_entity_t, const dds_qos_t*, const dds_listener_t*);

// The publisher or subscriber of `partition` in `cache`, made with `create` on first use.
dds_entity_t inPartition(std::map<std::string, Entity>& cache, dds_entity_t participant,
                         const std::string& partition, CreateInPartition create, const char* what) {
  auto& entity = cache[partition];
  if (!entity) {
    const Qos qos = partitionQos(partition);
    entity =
        Entity(check(create(participant, qos.get(), nullptr), std::string(what) + " " + partition));
  }
  return entity.get();
}

}  // namespace

Participant::Participant(const ParticipantOptions& options)
    : domain_(options.domain),
      id_(options.id),
      name_(robotPartition(options.id.team, options.id.robot) + "/" +
            (options.service.empty() ? std::string("unnamed") : options.service)) {
  Qos qos;
  dds_qset_entity_name(qos.get(), name_.c_str());
  participant_ = Entity(
      check(dds_create_participant(options.domain, qos.get(), nullptr), "dds_create_participant"));
}

Participant::~Participant() {
  // Deleting the participant deletes every entity in it; the cached handles die with it.
  for (auto& [name, entry] : topics_) {
    entry.entity.release();
  }
  for (auto& [name, entity] : publishers_) {
    entity.release();
  }
  for (auto& [name, entity] : subscribers_) {
    entity.release();
  }
}

dds_entity_t Participant::topic(const std::string& name, const dds_topic_descriptor_t& descriptor) {
  const std::scoped_lock lock(mutex_);
  if (const auto it = topics_.find(name); it != topics_.end()) {
    if (std::strcmp(it->second.descriptor->m_typename, descriptor.m_typename) != 0) {
      throw Error("topic " + name + " exists with type " + it->second.descriptor->m_typename +
                      ", asked for " + descriptor.m_typename,
                  DDS_RETCODE_INCONSISTENT_POLICY);
    }
    return it->second.entity.get();
  }
  const dds_entity_t topic =
      check(dds_create_topic(participant_.get(), &descriptor, name.c_str(), nullptr, nullptr),
            "dds_create_topic " + name);
  topics_.emplace(name, TopicEntry{Entity(topic), &descriptor});
  return topic;
}

dds_entity_t Participant::publisher(const std::string& partition) {
  const std::scoped_lock lock(mutex_);
  return inPartition(publishers_, participant_.get(), partition, dds_create_publisher,
                     "dds_create_publisher");
}

dds_entity_t Participant::subscriber(const std::string& partition) {
  const std::scoped_lock lock(mutex_);
  return inPartition(subscribers_, participant_.get(), partition, dds_create_subscriber,
                     "dds_create_subscriber");
}

}  // namespace gridgaze::dds
