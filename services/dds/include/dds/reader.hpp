// Reader<T>: a DDS reader of one idlc-generated type in the partition and with the QoS preset
// of its Endpoint (topics.hpp), with a read condition for waitsets, owned or loaned takes,
// and the liveliness and match statuses that tell its owner when a writer came or died.
//
// Learning that a writer died (DDS-NOTES.md: liveliness, never reader deadlines):
//   - waitset: attach statusCondition(); when it fires call liveliness(), which re-arms it
//     (it resets the subscription-matched status too; matchedWriters() has the count); or
//   - listener: ReaderOptions::onLivelinessChanged, called on a Cyclone thread (a listener
//     consumes the status, so the waitset route then stays silent);
//   - which robot: take() also returns the instance's NOT_ALIVE_* state change as a sample with
//     info.valid_data == false whose key fields (team, robot) name the instance.
#pragma once

#include <dds/dds.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <new>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dds/entity.hpp"
#include "dds/error.hpp"
#include "dds/participant.hpp"
#include "dds/qos.hpp"
#include "dds/sample.hpp"
#include "dds/topics.hpp"
#include "dds/types.hpp"
#include "dds/writer.hpp"

namespace gridgaze::dds {

// dds_liveliness_changed_status_t in our words: writers alive and not alive now, and the
// change since the last look.
struct LivelinessStatus {
  std::uint32_t alive = 0;
  std::uint32_t notAlive = 0;
  std::int32_t aliveChange = 0;
  std::int32_t notAliveChange = 0;
  dds_instance_handle_t lastWriter = 0;
};

inline LivelinessStatus toLivelinessStatus(const dds_liveliness_changed_status_t& s) {
  return {s.alive_count, s.not_alive_count, s.alive_count_change, s.not_alive_count_change,
          s.last_publication_handle};
}

// The partitions matched writer `publication` of `reader` declared (matched.cpp).
std::optional<std::vector<std::string>> matchedWriterPartitions(dds_entity_t reader,
                                                                dds_instance_handle_t publication);

struct ReaderOptions {
  // Liveliness lease the reader asks for (see readerQos); nullopt matches writers without one.
  std::optional<std::chrono::nanoseconds> lease = kLivelinessLease;
  // When set, samples whose key names another team or robot are dropped and counted in
  // foreignSamples(): partitions already keep them away, this guards against a writer that was
  // put into the wrong partition (a misconfigured robot number, a bug in a tool, a hostile
  // peer). The check is a filter on the reader's own topic entity, which Cyclone runs before it
  // creates an instance for a new key (dds_rhc_default.c), so a flood of keys costs no memory.
  std::optional<std::uint16_t> onlyTeam;
  std::optional<std::uint16_t> onlyRobot;
  // With onlyTeam and no onlyRobot (a team-wide reader): the highest robot number admitted.
  std::uint16_t maxRobot = kMaxTeamRobots;
  // The reader's resource limits (readerLimits); nullopt: unlimited. makeReader and
  // makeTeamReader set them from the topic.
  std::optional<ResourceLimits> limits;
  // The QoS preset instead of the topic's (a lockstep mapper reads the sensor topics with
  // QosPreset::LockstepSensorData); makeReader and makeTeamReader apply it.
  std::optional<QosPreset> qos;
  // History depth instead of the preset's: a tool that counts samples (gridgaze-inspect rates)
  // keeps a burst, where a service wants only the newest. History is no requested/offered QoS,
  // so the reader still matches the same writers.
  std::optional<std::int32_t> historyDepth;
  // Listener for liveliness changes, run on a Cyclone thread; must not block or throw.
  std::function<void(const LivelinessStatus&)> onLivelinessChanged;
};

template <IdlType T>
struct Received {
  Sample<T> sample;
  dds_sample_info_t info;
  // False for the notices of an instance's end (disposed, no writers): only the key is set.
  bool valid() const { return info.valid_data; }
};

template <IdlType T>
class Reader {
 public:
  Reader(Participant& participant, const Endpoint& endpoint, ReaderOptions options = {})
      : endpoint_(endpoint) {
    if (options.onLivelinessChanged) {
      callback_ = std::make_unique<Callback>(std::move(options.onLivelinessChanged));
    }
    const dds_entity_t shared = participant.topic<T>(endpoint.topic);  // checks the type
    dds_entity_t topic = shared;
    if constexpr (RobotKeyed<T>) {
      if (options.onlyTeam || options.onlyRobot) {
        filter_ =
            std::make_unique<KeyFilter>(options.onlyTeam, options.onlyRobot, options.maxRobot);
        // Cyclone's advice for a filter of one reader: a topic entity of its own.
        topic_ = Entity(check(dds_create_topic(participant.handle(), &DdsType<T>::descriptor(),
                                               endpoint.topic.c_str(), nullptr, nullptr),
                              "dds_create_topic (filtered) " + endpoint.topic));
        dds_topic_filter filter{};
        filter.mode = DDS_TOPIC_FILTER_SAMPLE_ARG;
        filter.f.sample_arg = &Reader::admitsKey;
        filter.arg = filter_.get();
        check(dds_set_topic_filter_extended(topic_.get(), &filter),
              "dds_set_topic_filter_extended");
        topic = topic_.get();
      }
    }
    const Qos qos = readerQos(endpoint.qos, options.lease, options.limits);
    if (options.historyDepth) {
      dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, *options.historyDepth);
    }
    dds_listener_t* listener = nullptr;
    if (callback_) {
      listener = dds_create_listener(callback_.get());
      if (listener == nullptr) {
        throw std::bad_alloc();
      }
      dds_lset_liveliness_changed(listener, &Reader::onLiveliness);
    }
    const dds_entity_t reader =
        dds_create_reader(participant.subscriber(endpoint.partition), topic, qos.get(), listener);
    if (listener != nullptr) {
      dds_delete_listener(listener);  // the reader keeps its own copy
    }
    reader_ = Entity(check(reader, "dds_create_reader " + endpoint.topic));
    // The reader as a waitset entry wakes on these statuses only; data has dataCondition().
    check(dds_set_status_mask(reader_.get(),
                              DDS_LIVELINESS_CHANGED_STATUS | DDS_SUBSCRIPTION_MATCHED_STATUS),
          "dds_set_status_mask");
    condition_ = Entity(
        check(dds_create_readcondition(reader_.get(), DDS_ANY_STATE), "dds_create_readcondition"));
  }

  Reader(Reader&&) noexcept = default;
  Reader& operator=(Reader&& other) noexcept {
    if (this != &other) {
      // The old reader goes first: its deletion waits for a running listener, whose state
      // must live until then.
      condition_ = std::move(other.condition_);
      reader_ = std::move(other.reader_);
      topic_ = std::move(other.topic_);
      filter_ = std::move(other.filter_);
      callback_ = std::move(other.callback_);
      endpoint_ = std::move(other.endpoint_);
    }
    return *this;
  }
  ~Reader() {
    condition_.reset();
    reader_.reset();
    topic_.reset();
  }

  // Takes up to `max` samples into memory the caller owns (Sample<T> frees it).
  std::vector<Received<T>> take(std::uint32_t max = 32) {
    std::vector<Sample<T>> buffers(max);
    std::vector<void*> pointers(max);
    std::vector<dds_sample_info_t> infos(max);
    for (std::uint32_t i = 0; i < max; ++i) {
      pointers[i] = buffers[i].get();
    }
    const auto n = static_cast<std::uint32_t>(
        check(dds_take(reader_.get(), pointers.data(), infos.data(), max, max), "dds_take"));
    std::vector<Received<T>> result;
    result.reserve(n);
    for (std::uint32_t i = 0; i < n; ++i) {
      if (isForeign(*buffers[i])) {
        continue;
      }
      result.push_back(Received<T>{std::move(buffers[i]), infos[i]});
    }
    return result;
  }

  // Takes up to `max` samples on loan and calls f(const T&, const dds_sample_info_t&) for each;
  // the loan is returned before this returns (also when f throws). No copies of sequences.
  template <class F>
  std::uint32_t takeLoaned(F&& f, std::uint32_t max = 32) {
    std::vector<void*> pointers(max, nullptr);
    std::vector<dds_sample_info_t> infos(max);
    const auto n = static_cast<std::uint32_t>(
        check(dds_take(reader_.get(), pointers.data(), infos.data(), max, max), "dds_take (loan)"));
    struct Loan {
      dds_entity_t reader;
      std::vector<void*>& pointers;
      std::uint32_t n;
      ~Loan() {
        if (n > 0) {
          (void)dds_return_loan(reader, pointers.data(), static_cast<int32_t>(n));
        }
      }
    } loan{reader_.get(), pointers, n};
    std::uint32_t delivered = 0;
    for (std::uint32_t i = 0; i < n; ++i) {
      const T& sample = *static_cast<const T*>(pointers[i]);
      if (isForeign(sample)) {
        continue;
      }
      f(sample, infos[i]);
      ++delivered;
    }
    return delivered;
  }

  // Triggered while the reader holds samples (any state): attach it to a waitset.
  dds_entity_t dataCondition() const { return condition_.get(); }
  // Triggered while the liveliness-changed or subscription-matched status is set.
  dds_entity_t statusCondition() const { return reader_.get(); }

  // Reads and resets the liveliness-changed status and resets the subscription-matched one:
  // both trigger statusCondition(), and a waitset that leaves either set wakes at once for
  // ever (a busy loop once a writer matched).
  LivelinessStatus liveliness() const {
    dds_liveliness_changed_status_t status{};
    check(dds_get_liveliness_changed_status(reader_.get(), &status),
          "dds_get_liveliness_changed_status");
    (void)matchedWriters();
    return toLivelinessStatus(status);
  }
  // Writers matched now (resets the subscription-matched status).
  std::uint32_t matchedWriters() const {
    return matchedCount(reader_.get(), DDS_SUBSCRIPTION_MATCHED_STATUS_ID);
  }
  // The partitions of the matched writer `publication` (a sample's info.publication_handle),
  // as that writer declared them in discovery: under DDS Security they are what its
  // permissions allowed. nullopt when the writer is not matched (any more).
  std::optional<std::vector<std::string>> writerPartitions(
      dds_instance_handle_t publication) const {
    return matchedWriterPartitions(reader_.get(), publication);
  }
  bool waitForWriters(std::uint32_t count, std::chrono::nanoseconds timeout) const {
    return waitForMatched(reader_.get(), DDS_SUBSCRIPTION_MATCHED_STATUS_ID, count, timeout);
  }

  // Samples dropped because their key named another team or robot (ReaderOptions).
  std::uint64_t foreignSamples() const {
    return filter_ ? filter_->foreign.load(std::memory_order_relaxed) : 0;
  }
  // foreignSamples() that arrived since the last call, for a status report's rejections.
  std::uint64_t newForeignSamples() {
    return filter_ ? filter_->unreported.exchange(0, std::memory_order_relaxed) : 0;
  }
  const Endpoint& endpoint() const { return endpoint_; }
  dds_entity_t handle() const { return reader_.get(); }

 private:
  using Callback = std::function<void(const LivelinessStatus&)>;

  static void onLiveliness(dds_entity_t, const dds_liveliness_changed_status_t status, void* arg) {
    try {
      (*static_cast<Callback*>(arg))(toLivelinessStatus(status));
    } catch (...) {  // an exception must not unwind into Cyclone's C code
    }
  }

  // The key check, run by Cyclone on its receive or delivery thread (hence the atomic count).
  struct KeyFilter {
    KeyFilter(std::optional<std::uint16_t> onlyTeam, std::optional<std::uint16_t> onlyRobot,
              std::uint16_t highestRobot)
        : team(onlyTeam), robot(onlyRobot), maxRobot(highestRobot) {}
    std::optional<std::uint16_t> team;
    std::optional<std::uint16_t> robot;
    std::uint16_t maxRobot;
    std::atomic<std::uint64_t> foreign{0};
    std::atomic<std::uint64_t> unreported{0};
    void count() {
      foreign.fetch_add(1, std::memory_order_relaxed);
      unreported.fetch_add(1, std::memory_order_relaxed);
    }
    bool admits(std::uint16_t t, std::uint16_t r) const {
      return (!team || t == *team) && (robot ? r == *robot : !team || r <= maxRobot);
    }
  };

  static bool admitsKey(const void* sample, void* arg) {
    auto& filter = *static_cast<KeyFilter*>(arg);
    const T& s = *static_cast<const T*>(sample);
    if (filter.admits(s.team, s.robot)) {
      return true;
    }
    filter.count();
    return false;
  }

  // The filter runs in Cyclone before the sample is stored; this checks again what take()
  // hands out (e.g. an instance's end, which Cyclone does not filter).
  bool isForeign(const T& sample) {
    if constexpr (RobotKeyed<T>) {
      if (filter_ && !filter_->admits(sample.team, sample.robot)) {
        filter_->count();
        return true;
      }
    }
    return false;
  }

  // Declared first so that they are destroyed last (after the reader that calls them).
  std::unique_ptr<Callback> callback_;
  std::unique_ptr<KeyFilter> filter_;
  Endpoint endpoint_;
  Entity topic_;  // the reader's own topic entity when it filters keys
  Entity reader_;
  Entity condition_;
};

// The reader of topic Id of robot `who` (default: the participant's own robot): a robot
// topic is key-checked against that robot, a team topic (read from every robot of the team)
// against its team.
template <TopicId Id>
Reader<TopicType_t<Id>> makeReader(Participant& participant, RobotId who,
                                   ReaderOptions options = {}) {
  const Scope scope = topicInfo(Id).scope;
  if (scope != Scope::Ros && scope != Scope::RosShared && !options.onlyTeam) {
    options.onlyTeam = who.team;
  }
  if (scope == Scope::Robot && !options.onlyRobot) {
    options.onlyRobot = who.robot;
  }
  if (!options.limits) {
    options.limits = readerLimits(Id, scope == Scope::Team, options.qos);
  }
  Endpoint endpoint = readerEndpointFor(Id, who);
  endpoint.qos = options.qos.value_or(endpoint.qos);
  return Reader<TopicType_t<Id>>(participant, endpoint, std::move(options));
}
template <TopicId Id>
Reader<TopicType_t<Id>> makeReader(Participant& participant, ReaderOptions options = {}) {
  return makeReader<Id>(participant, participant.id(), std::move(options));
}
// A reader of topic Id of every robot of the participant's team (tools, team monitors).
template <TopicId Id>
Reader<TopicType_t<Id>> makeTeamReader(Participant& participant, ReaderOptions options = {}) {
  if (!options.onlyTeam) {
    options.onlyTeam = participant.id().team;
  }
  if (!options.limits) {
    options.limits = readerLimits(Id, true, options.qos);
  }
  Endpoint endpoint = teamWideEndpointFor(Id, participant.id().team);
  endpoint.qos = options.qos.value_or(endpoint.qos);
  return Reader<TopicType_t<Id>>(participant, endpoint, std::move(options));
}

}  // namespace gridgaze::dds
