// The named QoS presets of gridgaze topics (DESIGN.md "QoS presets named after their use") and
// an owning wrapper of dds_qos_t. Every preset carries an automatic liveliness lease, so that a
// reader learns within about a second that a writer's process died (DDS-NOTES.md).
#pragma once

#include <dds/dds.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gridgaze::dds {

enum class QosPreset {
  // Streams at the camera rate (percepts, robot state, ball): best effort, volatile, keep last
  // 1. A late sample is worth less than the next one; nothing waits for retransmissions.
  SensorData,
  // The newest value of something (maps, team shares, status): reliable, transient local, keep
  // last 1, so that a reader that joins late still gets the current value of each instance.
  LatestState,
  // Requests and their replies (parameter requests and replies): reliable, volatile, keep last
  // kCommandDepth, so that a burst of requests is not collapsed into one.
  Commands,
  // A setpoint stream (gaze commands): reliable, volatile, keep last 1 on both sides. Only the
  // newest command matters: a writer whose history holds one sample repairs only that one, so a
  // lost command is never repaired once a newer one exists (the reader is sent a gap instead) and
  // the newest never waits behind repairs of older ones; reliable still delivers the last
  // command of a burst that a lost packet would otherwise leave unanswered for good.
  Setpoint,
  // The sensor streams of a lockstep run (gridgaze-world --lockstep, gridgaze-mapper --lockstep):
  // reliable, volatile, keep last 1. One frame is in flight at a time and the world waits for
  // its answer, so a frame lost on a loaded machine would stall the run and part it from one
  // process chaining the same stages; a writer of it still serves best-effort readers.
  LockstepSensorData,
  // Transforms on rt/tf, as tf2_ros' DynamicBroadcasterQoS and DynamicListenerQoS: reliable,
  // volatile, keep last kTransformDepth. One keyless topic carries every robot's transform, so a
  // reader keeping only the last sample would see one robot at a time.
  Transforms,
};

std::string_view presetName(QosPreset preset);

// Writers offer this lease; a killed writer is reported not-alive 0.2-1.0 s later. Readers of
// services request the same lease, which a writer must not exceed to match (offered <= asked).
inline constexpr std::chrono::milliseconds kLivelinessLease{1000};
// History depth of the Commands preset (it was the gaze commands' once: two seconds at 30 Hz). A
// reliable KEEP_LAST writer drops its oldest unacknowledged sample when the history is full; with
// 16 (half a second) one command in 50 was lost for good on a link dropping 30 % of the packets
// (tests/services/lossy_links_test.cpp), with 64 the repairs always finish first.
inline constexpr std::int32_t kCommandDepth = 64;
// History depth of the Transforms preset: tf2_ros' default (tf2_ros/qos.hpp).
inline constexpr std::int32_t kTransformDepth = 100;

// The size of a team, which bounds what a reader may hold (issue 17: a flood of instances must
// not grow a service). Robot numbers are 1..kMaxTeamRobots (a Humanoid League team fields four
// players plus substitutes; 16 leaves room), robot 0 is the world and team tools. Each robot runs
// at most kMaxServicesPerRobot services (mapper, gaze, ...: one status instance each).
inline constexpr std::uint16_t kMaxTeamRobots = 16;
inline constexpr std::int32_t kMaxServicesPerRobot = 8;

// RESOURCE_LIMITS of a reader: instances it keeps, samples per instance, samples in all. A
// reliable reader that refuses a sample for a limit stalls delivery in Cyclone 0.10: the store is
// retried every millisecond until the writer is gone (ddsi_deliver_locally.c), on the thread that
// delivers every remote writer's data. Hence the key filter (Reader) admits no more keys than the
// limits allow, and a reliable reader's instances stay unbounded: a dispose of a new key passes
// no filter (dds_rhc_default.c) and would hit the bound (tests/services/hostile_test.cpp: 50,000
// such disposes stopped every mapper at 0 Hz, unable even to exit on SIGTERM).
struct ResourceLimits {
  std::int32_t maxInstances = DDS_LENGTH_UNLIMITED;
  std::int32_t maxSamplesPerInstance = DDS_LENGTH_UNLIMITED;
  std::int32_t maxSamples = DDS_LENGTH_UNLIMITED;
  bool operator==(const ResourceLimits&) const = default;
};

// History depth of a preset's readers (1, kCommandDepth for Commands, kTransformDepth for
// Transforms).
std::int32_t historyDepth(QosPreset preset);

// Owns a dds_qos_t.
class Qos {
 public:
  Qos();
  dds_qos_t* get() const { return qos_.get(); }

 private:
  struct Deleter {
    void operator()(dds_qos_t* qos) const { dds_delete_qos(qos); }
  };
  std::unique_ptr<dds_qos_t, Deleter> qos_;
};

// QoS of a writer of the preset.
Qos writerQos(QosPreset preset);
// QoS of a reader of the preset. `lease` is the liveliness lease the reader asks for: services
// ask kLivelinessLease (a writer without a lease does not match, so every matched writer is
// one whose death is noticed in time); tools ask none (nullopt: infinite) to match any writer.
// `limits`: the reader's resource limits (topics.hpp: readerLimits); nullopt: unlimited.
Qos readerQos(QosPreset preset, std::optional<std::chrono::nanoseconds> lease = kLivelinessLease,
              std::optional<ResourceLimits> limits = std::nullopt);
// QoS of a publisher or subscriber in `partition` (empty: the default partition).
Qos partitionQos(std::string_view partition);
// The partition names in `qos` (a discovered endpoint's); {""} for the default partition.
std::vector<std::string> partitionsOf(const dds_qos_t* qos);

}  // namespace gridgaze::dds
