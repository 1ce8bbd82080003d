// gridgaze-record: records a team's DDS topics as serialized CDR into a rosbag2-compatible
// SQLite3 bag (issue 21, item 1; bag layout in bag/bag_file.hpp, topic names in
// bag/bag_topics.hpp).
//
//   gridgaze-record --out DIR [--domain D] [--team T] [--topics a,b,...] [--max-seconds S]
//                   [--max-bytes B] [--quiet]
//
// One reader per topic over the team's robot partitions (the wildcard gridgaze/team<T>/robot*),
// taking serialized samples (dds_takecdr) and writing their bytes, encapsulation header included,
// with the writer's source timestamp: a bag's order is then the order the samples were written
// in, which is what the services' stages go by (their sources' times), whatever the delays of
// the recorder's own reception. Each sample's robot is its writer's partition.
//
// Bounded memory: nothing is queued in the recorder; the readers' histories (keep last
// kHistoryDepth per instance) hold what arrives between two takes (every kTakePeriod), so a
// recorder that falls behind by more than that loses samples, which takes-vs-writes counts then
// show. The open transaction is committed once a second and at every
// BagWriterOptions::batchMessages rows. SIGINT / SIGTERM: takes what the readers still hold,
// commits, writes metadata.yaml, exit 0. Reads with no liveliness lease (matches any writer);
// writes nothing on DDS.
#include <dds/dds.h>

#include <charconv>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bag/bag_file.hpp"
#include "bag/bag_topics.hpp"
#include "dds/ddsi/ddsi_serdata.h"
#include "dds/error.hpp"
#include "dds/participant.hpp"
#include "dds/qos.hpp"
#include "dds/reader.hpp"
#include "dds/shutdown.hpp"
#include "dds/topics.hpp"
#include "dds/waitset.hpp"
#include "service/options.hpp"

namespace {

namespace gdds = gridgaze::dds;
namespace bag = gridgaze::bag;
using Clock = std::chrono::steady_clock;

// Samples per instance a reader keeps between two takes: at 30 Hz, two seconds of one robot's
// stream, far more than a commit takes (microseconds with the journal in memory).
constexpr std::int32_t kHistoryDepth = 64;
// How often the readers are taken. Waking at every sample (a read condition per reader) cost
// 2.7 % of a core for a 3-robot team (550 samples/s); a batch every 50 ms holds 1-2 samples per
// instance at 30 Hz, far below kHistoryDepth.
constexpr auto kTakePeriod = std::chrono::milliseconds(50);

struct Options {
  dds_domainid_t domain = 0;
  std::uint16_t team = 1;
  std::string out;
  std::vector<gdds::TopicId> topics;
  double maxSeconds = 0.0;     // 0: no limit
  std::uint64_t maxBytes = 0;  // 0: no limit
  bool quiet = false;
};

namespace service = gridgaze::service;

Options parse(int argc, char** argv) {
  service::CommandLineSpec spec;
  spec.program = "gridgaze-record";
  spec.synopsis = "--out DIR [options]";
  spec.flags = {
      {"out", true, "the bag directory to create (metadata.yaml and <name>_0.db3)"},
      {"topics", true,
       "comma-separated short names (default percepts,robot_state,ball,gaze_feed,obstacle_map,"
       "gaze_command,team_share,status)"},
      {"max-seconds", true, "stop after this many seconds (default 0: no limit)"},
      {"max-bytes", true, "stop after this many sample bytes (default 0: no limit)"},
      {"quiet", false, "no progress line"}};
  const service::ServiceOptions parsed = service::parseServiceOptions(
      argc, argv, spec, {.team = true, .robot = false, .config = false, .domain = true});
  Options o;
  o.domain = static_cast<dds_domainid_t>(parsed.domain);
  o.team = parsed.team;
  o.out = parsed.value("out").value_or("");
  if (o.out.empty()) {
    throw service::UsageError("gridgaze-record: --out DIR is required\n" + usageText(spec));
  }
  o.maxSeconds = parsed.number("max-seconds", 0.0, 0.0);
  o.maxBytes = static_cast<std::uint64_t>(
      parsed.integer("max-bytes", 0, 0, std::numeric_limits<std::int64_t>::max()));
  o.quiet = parsed.has("quiet");
  std::stringstream list(parsed.value("topics").value_or(
      "percepts,robot_state,ball,gaze_feed,obstacle_map,gaze_command,team_share,status"));
  std::string name;
  while (std::getline(list, name, ',')) {
    const auto id = gdds::findTopic(name);
    if (!id || gdds::topicInfo(*id).scope == gdds::Scope::Ros ||
        gdds::topicInfo(*id).scope == gdds::Scope::RosShared) {
      throw service::UsageError("--topics: unknown topic '" + name + "'");
    }
    o.topics.push_back(*id);
  }
  if (o.topics.empty()) {
    throw service::UsageError("--topics: no topic to record");
  }
  return o;
}

// One DDS reader and the bag topics (one per writing robot) its samples go to.
struct TopicRecorder {
  gdds::TopicId id;
  gdds::Entity reader;
  std::map<std::uint16_t, std::int64_t> bagTopics;         // robot → bag topic id
  std::map<dds_instance_handle_t, std::uint16_t> writers;  // publication → robot
  std::uint64_t takes = 0;                                 // valid samples taken
  std::uint64_t unattributed = 0;  // samples of a writer in no robot partition (not recorded)
  std::uint64_t bytes = 0;
};

class Recorder {
 public:
  Recorder(const Options& options, gdds::Participant& participant)
      : options_(options), participant_(participant), bag_(options.out) {
    const std::string partition = gdds::teamRobotsWildcard(options.team);
    for (const gdds::TopicId id : options.topics) {
      const gdds::TopicInfo& info = gdds::topicInfo(id);
      gdds::Qos qos = gdds::readerQos(info.qos, std::nullopt);
      dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, kHistoryDepth);
      const dds_entity_t topic =
          participant.topic(std::string(info.name), bag::topicDescriptor(id));
      const dds_entity_t reader =
          dds_create_reader(participant.subscriber(partition), topic, qos.get(), nullptr);
      gdds::check(reader, "dds_create_reader");
      recorders_.push_back({id, gdds::Entity(reader), {}, {}});
    }
  }

  void takeAll() {
    for (TopicRecorder& r : recorders_) {
      take(r);
    }
  }

  void flush() { bag_.flush(); }
  void close() { bag_.close(); }
  std::uint64_t bytes() const { return bag_.bytes(); }
  std::uint64_t messages() const { return bag_.messages(); }

  std::string progress(double elapsed) const {
    std::ostringstream out;
    out.setf(std::ios::fixed);
    out.precision(1);
    out << "gridgaze-record: " << elapsed << " s, " << bag_.messages() << " samples, "
        << static_cast<double>(bag_.bytes()) / 1e6 << " MB |";
    for (const TopicRecorder& r : recorders_) {
      out << " " << gdds::topicInfo(r.id).name.substr(9) << " " << r.takes;
    }
    return out.str();
  }

  // Takes per bag topic, for checking against the writers' counts.
  void summary(std::ostream& out) const {
    out << "gridgaze-record: takes per topic (every take was written):\n";
    for (const TopicRecorder& r : recorders_) {
      for (const auto& [robot, id] : r.bagTopics) {
        out << "  " << bag::bagTopicName(r.id, {options_.team, robot}) << " "
            << bag_.countsByTopic().at(id) << "\n";
      }
      if (r.unattributed > 0) {
        out << "  " << gdds::topicInfo(r.id).name << ": " << r.unattributed
            << " samples of writers in no robot partition, not recorded\n";
      }
    }
    out << "gridgaze-record: " << bag_.messages() << " samples, " << bag_.bytes() << " bytes in "
        << bag_.databasePath().string() << "\n";
  }

 private:
  std::optional<std::uint16_t> robotOf(TopicRecorder& r, dds_instance_handle_t publication) {
    if (const auto known = r.writers.find(publication); known != r.writers.end()) {
      return known->second;
    }
    const auto partitions = gdds::matchedWriterPartitions(r.reader.get(), publication);
    if (!partitions || partitions->size() != 1) {
      return std::nullopt;
    }
    const auto robot = gdds::robotOfPartition(partitions->front(), options_.team);
    if (robot) {
      r.writers[publication] = *robot;
    }
    return robot;
  }

  std::int64_t bagTopic(TopicRecorder& r, std::uint16_t robot) {
    if (const auto known = r.bagTopics.find(robot); known != r.bagTopics.end()) {
      return known->second;
    }
    const gdds::TopicInfo& info = gdds::topicInfo(r.id);
    const gdds::Qos qos = gdds::writerQos(info.qos);
    dds_reliability_kind_t reliability{};
    dds_durability_kind_t durability{};
    dds_history_kind_t history{};
    dds_liveliness_kind_t liveliness{};
    std::int32_t depth = 1;
    dds_duration_t lease = DDS_INFINITY;
    dds_duration_t blocking = 0;
    dds_qget_reliability(qos.get(), &reliability, &blocking);
    dds_qget_durability(qos.get(), &durability);
    dds_qget_history(qos.get(), &history, &depth);
    dds_qget_liveliness(qos.get(), &liveliness, &lease);
    bag::BagTopic topic;
    topic.name = bag::bagTopicName(r.id, {options_.team, robot});
    topic.type = std::string(info.typeName);
    topic.offeredQosProfiles = bag::qosProfileYaml(reliability == DDS_RELIABILITY_RELIABLE,
                                                   durability == DDS_DURABILITY_TRANSIENT_LOCAL,
                                                   depth, lease == DDS_INFINITY ? -1 : lease);
    const std::int64_t id = bag_.addTopic(topic);
    r.bagTopics[robot] = id;
    return id;
  }

  void take(TopicRecorder& r) {
    constexpr std::uint32_t kMax = 64;
    ddsi_serdata* data[kMax];
    dds_sample_info_t infos[kMax];
    for (;;) {
      const dds_return_t n = dds_takecdr(r.reader.get(), data, kMax, infos, DDS_ANY_STATE);
      if (n <= 0) {
        return;
      }
      for (dds_return_t i = 0; i < n; ++i) {
        if (infos[i].valid_data) {
          ++r.takes;
          const auto robot = robotOf(r, infos[i].publication_handle);
          if (!robot) {
            ++r.unattributed;
          } else {
            const std::size_t size = ddsi_serdata_size(data[i]);
            buffer_.resize(size);
            ddsi_serdata_to_ser(data[i], 0, size, buffer_.data());
            bag_.write(bagTopic(r, *robot), infos[i].source_timestamp, buffer_);
            r.bytes += size;
          }
        }
        ddsi_serdata_unref(data[i]);
      }
      if (n < static_cast<dds_return_t>(kMax)) {
        return;
      }
    }
  }

  const Options& options_;
  gdds::Participant& participant_;
  bag::BagWriter bag_;
  std::vector<TopicRecorder> recorders_;
  std::vector<std::uint8_t> buffer_;
};

int run(const Options& options) {
  gdds::blockStopSignals();  // before the participant: Cyclone's threads inherit the mask
  gdds::Participant participant(
      {.domain = options.domain, .id = {options.team, 0}, .service = "gridgaze-record"});
  gdds::GuardCondition stop(participant);
  const gdds::StopOnSignal stopOnSignal(stop);
  Recorder recorder(options, participant);
  // Woken by the stop guard only: the readers are taken every kTakePeriod, not at every sample.
  gdds::WaitSet waitset(participant);
  waitset.attach(stop.handle(), 0);
  std::cerr << "gridgaze-record: recording team " << options.team << " on domain " << options.domain
            << " into " << options.out << "\n";
  const auto started = Clock::now();
  auto nextReport = started + std::chrono::seconds(1);
  const char* why = "stopped by signal";
  for (;;) {
    const auto now = Clock::now();
    const double elapsed = std::chrono::duration<double>(now - started).count();
    if (stop.triggered()) {
      break;
    }
    if (options.maxSeconds > 0.0 && elapsed >= options.maxSeconds) {
      why = "--max-seconds reached";
      break;
    }
    if (options.maxBytes > 0 && recorder.bytes() >= options.maxBytes) {
      why = "--max-bytes reached";
      break;
    }
    if (now >= nextReport) {
      recorder.flush();
      if (!options.quiet) {
        std::cerr << recorder.progress(elapsed) << "\n";
      }
      nextReport += std::chrono::seconds(1);
    }
    waitset.wait(std::min<Clock::duration>(nextReport - now, kTakePeriod));
    recorder.takeAll();
  }
  recorder.takeAll();  // what the readers hold was taken from the network already: keep it
  recorder.close();
  std::cerr << "gridgaze-record: " << why << "\n";
  recorder.summary(std::cerr);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return service::commandLineMain("gridgaze-record", argc, argv,
                                  [](int n, char** v) { return run(parse(n, v)); });
}
