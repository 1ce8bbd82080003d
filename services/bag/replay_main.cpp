// gridgaze-replay: plays a bag back (issue 21, item 2).
//
//   gridgaze-replay BAG --list
//       The bag's topics (name, type, format, message count); foreign ones are marked.
//   gridgaze-replay BAG --offline --robot R [--team T] [--no-team] [--every-frame]
//                   [--set key=value]...
//                   [--config mapping.yaml] [--team-config team.yaml] [--gaze-config gaze.yaml]
//                   [--png FILE]
//       Robot R's recorded inputs into MappingStage and GazeStage in this process, as fast as
//       they run (bag/offline_replay.hpp); prints the comparison with the recorded outputs and
//       the speed as a multiple of real time; --png writes figure 6.7 of the last frame's maps.
//       Only frames the live mapper published a map of are stepped (--every-frame: all).
//       Exit 0 when it ran (whether outputs differ is reported, not an error), 1 on a bad bag.
//   gridgaze-replay BAG [--domain D] [--rate F] [--topics a,b]
//       Publishes every recorded sample onto DDS at its recorded pace times F (default 1), each
//       in its robot's partition with its topic's QoS preset, as if the robots were there.
//       Samples are decoded from the bag's CDR and written as samples (Cyclone 0.10's public API
//       offers no way to build a serdata for a writer's own type).
#include <dds/dds.h>

#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "bag/bag_file.hpp"
#include "bag/bag_topics.hpp"
#include "bag/cdr.hpp"
#include "bag/offline_replay.hpp"
#include "dds/error.hpp"
#include "dds/participant.hpp"
#include "dds/qos.hpp"
#include "dds/shutdown.hpp"
#include "dds/waitset.hpp"
#include "grid/map_rendering.hpp"
#include "service/options.hpp"

namespace {

namespace gdds = gridgaze::dds;
namespace bag = gridgaze::bag;

struct Options {
  std::string bag;
  bool list = false;
  bool offline = false;
  std::uint16_t team = 1;
  std::uint16_t robot = 0;
  bool noTeam = false;
  bool everyFrame = false;
  std::vector<std::pair<std::string, std::string>> overrides;
  std::string config = "mapping.yaml";
  std::string teamConfig = "team.yaml";
  std::string gazeConfig = "gaze.yaml";
  std::string png;
  dds_domainid_t domain = 0;
  double rate = 1.0;
  std::vector<gdds::TopicId> topics;  // empty: all
};

namespace service = gridgaze::service;

Options parse(int argc, char** argv) {
  service::CommandLineSpec spec;
  spec.program = "gridgaze-replay";
  spec.synopsis = "BAG (--list | --offline --robot R [options] | [--rate F] [--topics a,b])";
  spec.flags = {
      {"list", false, "list the bag's topics and counts"},
      {"offline", false, "feed one robot's recorded inputs into the stages in this process"},
      {"no-team", false, "offline: without the teammates' shares"},
      {"every-frame", false, "offline: step every recorded frame, not only those mapped live"},
      {"set", true, "offline: key=value, a parameter of the YAML files (repeatable)"},
      {"team-config", true, "offline: team parameters (default config/team.yaml)"},
      {"gaze-config", true, "offline: gaze parameters (default config/gaze.yaml)"},
      {"png", true, "offline: write the last obstacle map as this PNG"},
      {"rate", true, "onto DDS: pace factor, 0.01 to 100 (default 1: as recorded)"},
      {"topics", true, "onto DDS: comma-separated short names (default all)"}};
  spec.maxPositional = 1;
  const service::ServiceOptions parsed = service::parseServiceOptions(
      argc, argv, spec, {.team = true, .robot = true, .config = true, .domain = true});
  Options o;
  if (parsed.positional().empty()) {
    throw service::UsageError("gridgaze-replay: no BAG\n" + usageText(spec));
  }
  o.bag = parsed.positional()[0];
  o.list = parsed.has("list");
  o.offline = parsed.has("offline");
  o.team = parsed.team;
  o.robot = parsed.value("robot") ? parsed.robot : 0;
  if (o.offline && o.robot == 0) {
    throw service::UsageError("gridgaze-replay: --offline needs --robot R");
  }
  o.noTeam = parsed.has("no-team");
  o.everyFrame = parsed.has("every-frame");
  for (const std::string& kv : parsed.values("set")) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw service::UsageError("--set: expected key=value, got '" + kv + "'");
    }
    o.overrides.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
  }
  o.config = parsed.config.empty() ? o.config : parsed.config;
  o.teamConfig = parsed.value("team-config").value_or(o.teamConfig);
  o.gazeConfig = parsed.value("gaze-config").value_or(o.gazeConfig);
  o.png = parsed.value("png").value_or("");
  o.domain = static_cast<dds_domainid_t>(parsed.domain);
  o.rate = parsed.number("rate", 1.0, 0.01, 100.0);
  if (const auto topics = parsed.value("topics")) {
    std::stringstream list(*topics);
    std::string name;
    while (std::getline(list, name, ',')) {
      const auto id = gdds::findTopic(name);
      if (!id) {
        throw service::UsageError("--topics: unknown topic '" + name + "'");
      }
      o.topics.push_back(*id);
    }
  }
  return o;
}

int list(bag::BagReader& reader) {
  std::map<std::int64_t, std::uint64_t> counts;
  reader.forEach([&](const bag::BagMessage& m) {
    ++counts[m.topicId];
    return true;
  });
  std::printf("%s (schema %d)\n", reader.databasePath().c_str(), reader.schemaVersion());
  for (const bag::BagTopic& t : reader.topics()) {
    const auto parsed = bag::parseBagTopicName(t.name);
    const bool ours = parsed && t.serializationFormat == "cdr" &&
                      t.type == gdds::topicInfo(parsed->topic).typeName;
    std::printf("%-42s %-26s %-4s %8llu%s\n", t.name.c_str(), t.type.c_str(),
                t.serializationFormat.c_str(), static_cast<unsigned long long>(counts[t.id]),
                ours ? "" : "  (foreign: not replayed)");
  }
  if (reader.skipped() > 0) {
    std::printf("%llu rows of no listed topic skipped\n",
                static_cast<unsigned long long>(reader.skipped()));
  }
  return 0;
}

int offline(const Options& o, bag::BagReader& reader) {
  namespace service = gridgaze::service;
  bag::OfflineReplay replay({.team = o.team,
                             .robot = o.robot,
                             .teamSharing = !o.noTeam,
                             .onlyRecordedFrames = !o.everyFrame,
                             .mappingYaml = service::configPath(o.config),
                             .teamYaml = service::configPath(o.teamConfig),
                             .gazeYaml = service::configPath(o.gazeConfig),
                             .overrides = o.overrides});
  const bag::OfflineReplayReport r = replay.run(reader);
  for (const std::string& t : r.foreignTopics) {
    std::printf("foreign topic, not replayed: %s\n", t.c_str());
  }
  for (const std::string& p : r.problems) {
    std::printf("skipped: %s\n", p.c_str());
  }
  std::printf(
      "robot %u: %llu frames (%llu rejected, %llu not stepped live), %llu percepts, %llu balls, "
      "%llu shares, %llu gaze "
      "decisions; skipped %llu undecodable, %llu invalid, %llu orphan rows\n",
      static_cast<unsigned>(o.robot), static_cast<unsigned long long>(r.frames),
      static_cast<unsigned long long>(r.rejected), static_cast<unsigned long long>(r.framesSkipped),
      static_cast<unsigned long long>(r.percepts), static_cast<unsigned long long>(r.balls),
      static_cast<unsigned long long>(r.shares), static_cast<unsigned long long>(r.decisions),
      static_cast<unsigned long long>(r.undecodable), static_cast<unsigned long long>(r.invalid),
      static_cast<unsigned long long>(r.skippedRows));
  std::printf(
      "obstacle maps: %llu compared, %llu differ (%llu cells), %llu recorded without a "
      "replayed frame\n",
      static_cast<unsigned long long>(r.mapsCompared),
      static_cast<unsigned long long>(r.mapsDiffering),
      static_cast<unsigned long long>(r.cellsDiffering),
      static_cast<unsigned long long>(r.mapsUnmatched));
  std::printf("gaze commands: %llu compared, %llu differ\n",
              static_cast<unsigned long long>(r.commandsCompared),
              static_cast<unsigned long long>(r.commandsDiffering));
  if (r.mapsUnmatched > 0) {
    std::printf(
        "warning: %llu recorded maps are of frames whose inputs the bag lacks (the "
        "recording started after the live mapper, or lost a frame it got): the maps after "
        "such a frame cannot match\n",
        static_cast<unsigned long long>(r.mapsUnmatched));
  }
  if (r.firstDifference) {
    std::printf("first difference at source time %.3f s\n", *r.firstDifference);
  }
  const double frames = r.frames > 0 ? static_cast<double>(r.frames) : 1.0;
  std::printf("runtime: mapping %.3f ms mean, %.3f ms max; gaze %.3f ms mean, %.3f ms max\n",
              1e3 * r.mappingSeconds / frames, 1e3 * r.mappingMaxSeconds,
              1e3 * r.gazeSeconds / frames, 1e3 * r.gazeMaxSeconds);
  std::printf(
      "shares fused: %llu, payload %.0f B mean, %llu B max; gaze: %llu new targets\n",
      static_cast<unsigned long long>(r.shares),
      r.shares > 0 ? static_cast<double>(r.sharePayloadBytes) / static_cast<double>(r.shares) : 0.0,
      static_cast<unsigned long long>(r.sharePayloadMax),
      static_cast<unsigned long long>(r.newTargets));
  std::printf("last obstacle map: %llu cells, %llu not at the prior 0.5: %llu above, %llu below\n",
              static_cast<unsigned long long>(r.mapCells),
              static_cast<unsigned long long>(r.mapKnown),
              static_cast<unsigned long long>(r.mapOccupied),
              static_cast<unsigned long long>(r.mapKnown - r.mapOccupied));
  std::printf("%.2f s of recorded frames replayed in %.3f s: %.1f x real time\n", r.recordedSeconds,
              r.wallSeconds, r.wallSeconds > 0.0 ? r.recordedSeconds / r.wallSeconds : 0.0);
  if (!o.png.empty()) {
    if (!grid::writeImage(grid::renderFigure67(replay.mapping().modeling()), o.png)) {
      std::cerr << "gridgaze-replay: cannot write " << o.png << "\n";
      return 1;
    }
    std::printf("maps written to %s\n", o.png.c_str());
  }
  return 0;
}

// A writer per bag topic (topic and robot), created on first use.
class Publisher {
 public:
  explicit Publisher(gdds::Participant& participant) : participant_(participant) {}
  dds_entity_t writer(const bag::BagTopicName& name) {
    const auto key = std::make_pair(static_cast<int>(name.topic), name.robot.robot);
    if (const auto known = writers_.find(key); known != writers_.end()) {
      return known->second.get();
    }
    const gdds::TopicInfo& info = gdds::topicInfo(name.topic);
    const gdds::Endpoint endpoint = gdds::endpointFor(name.topic, name.robot);
    const gdds::Qos qos = gdds::writerQos(info.qos);
    const dds_entity_t topic = participant_.topic(endpoint.topic, bag::topicDescriptor(name.topic));
    const dds_entity_t w =
        dds_create_writer(participant_.publisher(endpoint.partition), topic, qos.get(), nullptr);
    gdds::check(w, "dds_create_writer");
    return writers_.emplace(key, gdds::Entity(w)).first->second.get();
  }

 private:
  gdds::Participant& participant_;
  std::map<std::pair<int, std::uint16_t>, gdds::Entity> writers_;
};

int publish(const Options& o, bag::BagReader& reader) {
  gdds::blockStopSignals();
  gdds::Participant participant(
      {.domain = o.domain, .id = {o.team, 0}, .service = "gridgaze-replay"});
  gdds::GuardCondition stop(participant);
  const gdds::StopOnSignal stopOnSignal(stop);
  gdds::WaitSet waitset(participant);
  waitset.attach(stop.handle(), 0);
  Publisher publisher(participant);
  std::map<std::int64_t, bag::BagTopicName> known;
  for (const bag::BagTopic& t : reader.topics()) {
    const auto parsed = bag::parseBagTopicName(t.name);
    const bool wanted = o.topics.empty() ||
                        std::find(o.topics.begin(), o.topics.end(),
                                  parsed ? parsed->topic : gdds::TopicId::RosMap) != o.topics.end();
    if (parsed && wanted && t.type == gdds::topicInfo(parsed->topic).typeName) {
      known[t.id] = *parsed;
    } else if (!parsed || t.type != gdds::topicInfo(parsed->topic).typeName) {
      std::cerr << "gridgaze-replay: foreign topic, not published: " << t.name << "\n";
    }
  }
  std::uint64_t written = 0;
  std::uint64_t undecodable = 0;
  std::optional<std::int64_t> first;
  const auto started = std::chrono::steady_clock::now();
  std::vector<std::uint64_t> buffer;
  reader.forEach([&](const bag::BagMessage& m) {
    const auto t = known.find(m.topicId);
    if (t == known.end()) {
      return true;
    }
    if (!first) {
      first = m.timestamp;
    }
    const auto due = started + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                   std::chrono::duration<double>(
                                       static_cast<double>(m.timestamp - *first) * 1e-9 / o.rate));
    while (!stop.triggered() && std::chrono::steady_clock::now() < due) {
      waitset.wait(due - std::chrono::steady_clock::now());
    }
    if (stop.triggered()) {
      return false;
    }
    const dds_topic_descriptor_t& descriptor = bag::topicDescriptor(t->second.topic);
    buffer.assign(descriptor.m_size / sizeof(std::uint64_t) + 1, 0);
    void* sample = buffer.data();
    if (const auto error = bag::decodeCdr(m.data, descriptor, sample)) {
      ++undecodable;
      std::cerr << "gridgaze-replay: message " << m.id << " skipped: " << *error << "\n";
      return true;
    }
    const dds_return_t rc = dds_write(publisher.writer(t->second), sample);
    dds_sample_free(sample, &descriptor, DDS_FREE_CONTENTS);
    if (rc == DDS_RETCODE_OK) {
      ++written;
    }
    return true;
  });
  std::cerr << "gridgaze-replay: " << written << " samples published, " << undecodable
            << " undecodable skipped\n";
  return 0;
}

int run(int argc, char** argv) {
  const Options options = parse(argc, argv);
  bag::BagReader reader(options.bag);
  if (options.list) {
    return list(reader);
  }
  if (options.offline) {
    return offline(options, reader);
  }
  return publish(options, reader);
}

}  // namespace

int main(int argc, char** argv) {
  return service::commandLineMain("gridgaze-replay", argc, argv, run);
}
