// Writer<T>: a DDS writer of one idlc-generated type in the partition and with the QoS preset
// of its Endpoint (topics.hpp). makeWriter<TopicId::X>(participant) picks all three.
#pragma once

#include <dds/dds.h>

#include <chrono>
#include <cstdint>
#include <optional>

#include "dds/entity.hpp"
#include "dds/error.hpp"
#include "dds/participant.hpp"
#include "dds/qos.hpp"
#include "dds/topics.hpp"
#include "dds/types.hpp"

namespace gridgaze::dds {

// Blocks until `entity`'s matched count (current_count of `status`) reaches `count` or the
// timeout passes; returns whether it did. Uses a waitset on the entity's matched status.
bool waitForMatched(dds_entity_t entity, dds_status_id_t status, std::uint32_t count,
                    std::chrono::nanoseconds timeout);
// current_count of the publication- or subscription-matched status.
std::uint32_t matchedCount(dds_entity_t entity, dds_status_id_t status);

template <IdlType T>
class Writer {
 public:
  Writer(Participant& participant, const Endpoint& endpoint)
      : endpoint_(endpoint),
        writer_(check(dds_create_writer(participant.publisher(endpoint.partition),
                                        participant.topic<T>(endpoint.topic),
                                        writerQos(endpoint.qos).get(), nullptr),
                      "dds_create_writer " + endpoint.topic)) {
    check(dds_set_status_mask(writer_.get(), DDS_PUBLICATION_MATCHED_STATUS),
          "dds_set_status_mask");
  }

  void write(const T& sample) {
    check(dds_write(writer_.get(), &sample), "dds_write " + endpoint_.topic);
  }
  // Ends an instance (its key fields count): readers see it NOT_ALIVE_DISPOSED.
  void dispose(const T& key) {
    check(dds_dispose(writer_.get(), &key), "dds_dispose " + endpoint_.topic);
  }

  // Readers currently matched, and a bounded wait for them (tests, start-up ordering).
  std::uint32_t matchedReaders() const {
    return matchedCount(writer_.get(), DDS_PUBLICATION_MATCHED_STATUS_ID);
  }
  bool waitForReaders(std::uint32_t count, std::chrono::nanoseconds timeout) const {
    return waitForMatched(writer_.get(), DDS_PUBLICATION_MATCHED_STATUS_ID, count, timeout);
  }

  // Blocks until every matched reliable reader acknowledged what was written, or the timeout;
  // returns whether they did. For lockstep runs, where the next step must find the sample there.
  bool waitForAcks(std::chrono::nanoseconds timeout) const {
    return dds_wait_for_acks(writer_.get(), static_cast<dds_duration_t>(timeout.count())) ==
           DDS_RETCODE_OK;
  }

  const Endpoint& endpoint() const { return endpoint_; }
  dds_entity_t handle() const { return writer_.get(); }

 private:
  Endpoint endpoint_;
  Entity writer_;
};

// The writer of topic Id for robot `who` (default: the participant's own robot).
template <TopicId Id>
Writer<TopicType_t<Id>> makeWriter(Participant& participant) {
  return Writer<TopicType_t<Id>>(participant, endpointFor(Id, participant.id()));
}
// `qos`: the preset instead of the topic's (a lockstep world's QosPreset::LockstepSensorData).
template <TopicId Id>
Writer<TopicType_t<Id>> makeWriter(Participant& participant, RobotId who,
                                   std::optional<QosPreset> qos = {}) {
  Endpoint endpoint = endpointFor(Id, who);
  endpoint.qos = qos.value_or(endpoint.qos);
  return Writer<TopicType_t<Id>>(participant, endpoint);
}

}  // namespace gridgaze::dds
