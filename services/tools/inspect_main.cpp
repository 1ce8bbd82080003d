// gridgaze-inspect: what a team's DDS traffic looks like, without ROS or vendor tools.
//
//   gridgaze-inspect [--domain D] [--team T] list [--seconds S] [--all] [--json]
//       Endpoints found by DDS discovery (builtin DCPSPublication / DCPSSubscription topics):
//       topic, type, partition, reliability, durability, history, liveliness lease and the
//       participant's name. Only the team's partitions and ROS maps unless --all. Then the
//       writer/reader pairs that share a topic and a partition but whose QoS do not match (the
//       pairs DDS reports as incompatible QoS to their own programs), and the types of other
//       programs' endpoints as type discovery (XTypes type lookup) resolves them.
//   gridgaze-inspect [--domain D] [--team T] echo TOPIC [--robot R] [--count N] [--seconds S]
//       Samples of one of our topics as JSON lines. TOPIC is "gridgaze/ball", "ball" or a ROS
//       map "rt/team1/robot2/map". Without --robot, robot topics of every robot of the team.
//   gridgaze-inspect [--domain D] [--team T] rates [--seconds S] [--robots N]
//       Traffic per topic over S seconds (default 10): samples and bytes per second of the
//       serialized samples (CDR, as DDS puts them into RTPS messages, without the RTPS and UDP
//       headers), for the whole team and per robot, each sample counted for the robot whose
//       partition its writer is in (robots 1..N, default 3).
//   gridgaze-inspect [--domain D] [--team T] hz TOPIC [--robot R] [--seconds S]
//       As `ros2 topic hz`: per robot the rate and the min, max and standard deviation of the
//       period between arrivals, over S seconds (default 10).
//   gridgaze-inspect [--domain D] [--team T] delay TOPIC [--robot R] [--seconds S]
//       As `ros2 topic delay`: per robot the time from a sample's DDS source timestamp (the
//       writer's clock) to its arrival here: mean, min, median, p99, max.
//
// Reads: everything (as a tool it asks for no liveliness lease, so it matches any writer).
// Writes: nothing. Honours CYCLONEDDS_URI. Stops on SIGINT / SIGTERM, after --count samples
// or after --seconds (0: no limit; list waits 2 s by default for discovery to settle).
#include <fnmatch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "dds/ddsi/ddsi_serdata.h"
#include "dds/error.hpp"
#include "dds/participant.hpp"
#include "dds/reader.hpp"
#include "dds/shutdown.hpp"
#include "dds/topics.hpp"
#include "dds/waitset.hpp"
#include "json_print.hpp"
#include "service/options.hpp"

namespace {

using namespace gridgaze::dds;
using Clock = std::chrono::steady_clock;

struct Options {
  dds_domainid_t domain = 0;
  std::uint16_t team = 1;
  std::string command;
  std::string topic;
  std::optional<std::uint16_t> robot;
  std::uint64_t count = 0;
  double seconds = -1.0;  // < 0: the command's default
  bool all = false;
  bool json = false;
  std::uint16_t robots = 3;
};

namespace service = gridgaze::service;

service::CommandLineSpec commandLine() {
  service::CommandLineSpec spec;
  spec.program = "gridgaze-inspect";
  spec.synopsis = "[options] list | echo TOPIC | rates | hz TOPIC | delay TOPIC";
  spec.flags = {
      {"seconds", true, "how long to watch (default: list 2, rates/hz/delay 10, echo no limit)"},
      {"count", true, "echo: stop after this many samples"},
      {"robots", true, "rates: robots 1..N get a column (default 3, at most 16)"},
      {"all", false, "list: every endpoint of the domain, not only the team's"},
      {"json", false, "list: JSON lines"}};
  spec.maxPositional = 2;
  spec.epilogue =
      "  list         endpoints, QoS mismatches and other programs' types (discovery)\n"
      "  echo TOPIC   samples as JSON lines (gridgaze/ball, ball, rt/team1/robot2/map)\n"
      "  rates        samples and bytes per second per topic, per robot by partition\n"
      "  hz TOPIC     rate and period statistics per robot\n"
      "  delay TOPIC  source timestamp to arrival per robot\n";
  return spec;
}

Options parse(int argc, char** argv) {
  const service::CommandLineSpec spec = commandLine();
  const service::ServiceOptions parsed = service::parseServiceOptions(
      argc, argv, spec, {.team = true, .robot = true, .config = false, .domain = true});
  Options o;
  o.domain = static_cast<dds_domainid_t>(parsed.domain);
  o.team = parsed.team;
  if (parsed.value("robot")) {
    o.robot = parsed.robot;
  }
  o.count = static_cast<std::uint64_t>(
      parsed.integer("count", 0, 0, std::numeric_limits<std::int64_t>::max()));
  o.seconds = parsed.number("seconds", -1.0, 0.0);
  o.robots = static_cast<std::uint16_t>(
      parsed.integer("robots", 3, service::kMinRobotNumber, service::kMaxRobotNumber));
  o.all = parsed.has("all");
  o.json = parsed.has("json");
  const std::vector<std::string>& positional = parsed.positional();
  if (positional.empty()) {
    throw service::UsageError("gridgaze-inspect: no command\n" + service::usageText(spec));
  }
  o.command = positional[0];
  const bool takesTopic = o.command == "echo" || o.command == "hz" || o.command == "delay";
  if (takesTopic) {
    if (positional.size() != 2) {
      throw service::UsageError("gridgaze-inspect: " + o.command + " needs one TOPIC");
    }
    o.topic = positional[1];
  } else if ((o.command != "list" && o.command != "rates") || positional.size() != 1) {
    throw service::UsageError("gridgaze-inspect: unknown command '" + o.command + "'\n" +
                              service::usageText(spec));
  }
  return o;
}

// The end of a run of `seconds` (<= 0: no end).
Clock::time_point deadlineAfter(double seconds) {
  if (seconds <= 0.0) {
    return Clock::time_point::max();
  }
  return Clock::now() +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

// Waits on `waitset` until something triggers or the deadline; false once the deadline passed.
bool waitFor(WaitSet& waitset, Clock::time_point deadline) {
  const auto now = Clock::now();
  if (now >= deadline) {
    return false;
  }
  (void)waitset.wait(deadline - now);
  return true;
}

// ---- list --------------------------------------------------------------------------------

struct EndpointRow {
  std::string kind;  // "pub" or "sub"
  std::string topic;
  std::string type;
  std::vector<std::string> partitions;
  std::string reliability;
  std::string durability;
  std::string history;
  std::string lease;
  dds_guid_t participant{};
  // The QoS as values, for matching writers against readers (requested/offered, DDS 2.2.3).
  dds_reliability_kind_t reliabilityKind = DDS_RELIABILITY_BEST_EFFORT;
  dds_durability_kind_t durabilityKind = DDS_DURABILITY_VOLATILE;
  dds_liveliness_kind_t livelinessKind = DDS_LIVELINESS_AUTOMATIC;
  dds_duration_t leaseDuration = DDS_INFINITY;
};

std::string guidText(const dds_guid_t& guid) {
  std::string text;
  char buffer[4];
  for (const auto byte : guid.v) {
    std::snprintf(buffer, sizeof buffer, "%02x", byte);
    text += buffer;
  }
  return text;
}

std::string durationText(dds_duration_t d) {
  if (d == DDS_INFINITY) {
    return "inf";
  }
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%gs", static_cast<double>(d) / 1e9);
  return buffer;
}

EndpointRow describe(const std::string& kind, const dds_builtintopic_endpoint_t& e) {
  EndpointRow row;
  row.kind = kind;
  row.topic = e.topic_name != nullptr ? e.topic_name : "";
  row.type = e.type_name != nullptr ? e.type_name : "";
  row.participant = e.participant_key;
  row.partitions = partitionsOf(e.qos);
  dds_reliability_kind_t reliability{};
  dds_duration_t blocking = 0;
  if (dds_qget_reliability(e.qos, &reliability, &blocking)) {
    row.reliability = reliability == DDS_RELIABILITY_RELIABLE ? "reliable" : "best-effort";
    row.reliabilityKind = reliability;
  }
  dds_durability_kind_t durability{};
  if (dds_qget_durability(e.qos, &durability)) {
    constexpr const char* kNames[] = {"volatile", "transient-local", "transient", "persistent"};
    row.durability = kNames[static_cast<int>(durability)];
    row.durabilityKind = durability;
  }
  dds_history_kind_t history{};
  std::int32_t depth = 0;
  if (dds_qget_history(e.qos, &history, &depth)) {
    row.history =
        history == DDS_HISTORY_KEEP_ALL ? "keep-all" : "keep-last(" + std::to_string(depth) + ")";
  }
  dds_liveliness_kind_t liveliness{};
  dds_duration_t lease = 0;
  if (dds_qget_liveliness(e.qos, &liveliness, &lease)) {
    row.lease = durationText(lease);
    row.livelinessKind = liveliness;
    row.leaseDuration = lease;
  }
  return row;
}

// Cyclone's own builtin readers (of the DCPS* topics) are no application traffic.
bool isBuiltin(const EndpointRow& row) {
  return row.type.starts_with("org::eclipse::cyclonedds::builtin::");
}

bool inTeam(const EndpointRow& row, std::uint16_t team) {
  const std::string partition = teamPartition(team);
  for (const auto& p : row.partitions) {
    if (p == partition || p.starts_with(partition + "/")) {
      return true;
    }
  }
  return row.topic.starts_with("rt/team" + std::to_string(team) + "/");
}

// Whether two partition lists meet: DDS matches names with fnmatch-style wildcards on either
// side ("gridgaze/team1/robot*" meets "gridgaze/team1/robot2").
bool partitionsMeet(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  for (const std::string& x : a) {
    for (const std::string& y : b) {
      if (x == y || fnmatch(x.c_str(), y.c_str(), 0) == 0 ||
          fnmatch(y.c_str(), x.c_str(), 0) == 0) {
        return true;
      }
    }
  }
  return false;
}

// Why a writer does not serve a reader of its topic and partition (DDS 2.2.3 requested/offered:
// the offer must be at least what is asked), empty when they match. Type names must agree too.
std::vector<std::string> mismatches(const EndpointRow& writer, const EndpointRow& reader) {
  std::vector<std::string> why;
  if (writer.type != reader.type) {
    why.push_back("type " + writer.type + " offered, " + reader.type + " read");
  }
  if (reader.reliabilityKind == DDS_RELIABILITY_RELIABLE &&
      writer.reliabilityKind != DDS_RELIABILITY_RELIABLE) {
    why.push_back("reliability: reader asks reliable, writer offers best-effort");
  }
  if (reader.durabilityKind > writer.durabilityKind) {
    why.push_back("durability: reader asks " + reader.durability + ", writer offers " +
                  writer.durability);
  }
  if (reader.livelinessKind > writer.livelinessKind ||
      writer.leaseDuration > reader.leaseDuration) {
    why.push_back("liveliness: reader asks a lease of " + reader.lease + ", writer offers " +
                  writer.lease);
  }
  return why;
}

// A type of another program's endpoint as type discovery resolves it.
struct ForeignType {
  std::string name;
  bool resolved = false;
  std::string detail;  // sample size and keys, or why it did not resolve
};

// Resolves the type of endpoint `e` through XTypes type lookup (the writer's or reader's DDS
// answers with its type object), waiting at most `timeout`.
ForeignType resolveType(Participant& participant, dds_builtintopic_endpoint_t& e,
                        dds_duration_t timeout) {
  ForeignType type;
  type.name = e.type_name != nullptr ? e.type_name : "";
  const dds_typeinfo_t* info = nullptr;
  if (dds_builtintopic_get_endpoint_type_info(&e, &info) != DDS_RETCODE_OK || info == nullptr) {
    type.detail = "no type information (its DDS sends none: not XTypes-aware)";
    return type;
  }
  dds_topic_descriptor_t* descriptor = nullptr;
  const dds_return_t rc = dds_create_topic_descriptor(DDS_FIND_SCOPE_GLOBAL, participant.handle(),
                                                      info, timeout, &descriptor);
  if (rc != DDS_RETCODE_OK || descriptor == nullptr) {
    type.detail = std::string("type lookup failed: ") + dds_strretcode(rc);
    return type;
  }
  type.resolved = true;
  type.detail = "resolved by type lookup: " + std::to_string(descriptor->m_size) +
                "-byte sample, " + std::to_string(descriptor->m_nkeys) + " key(s)";
  for (std::uint32_t k = 0; k < descriptor->m_nkeys; ++k) {
    type.detail += (k == 0 ? ": " : ", ") + std::string(descriptor->m_keys[k].m_name);
  }
  dds_delete_topic_descriptor(descriptor);
  return type;
}

bool isOurType(const std::string& type) {
  for (const TopicInfo& info : allTopics()) {
    if (info.typeName == type) {
      return true;
    }
  }
  return false;
}

int list(const Options& o, Participant& participant, GuardCondition& stop) {
  const Entity publications(check(
      dds_create_reader(participant.handle(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr),
      "dds_create_reader DCPSPublication"));
  const Entity subscriptions(check(
      dds_create_reader(participant.handle(), DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, nullptr, nullptr),
      "dds_create_reader DCPSSubscription"));
  const Entity participants(check(
      dds_create_reader(participant.handle(), DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, nullptr, nullptr),
      "dds_create_reader DCPSParticipant"));
  WaitSet waitset(participant);
  waitset.attach(stop.handle(), 0);
  for (const auto& reader : {publications.get(), subscriptions.get(), participants.get()}) {
    waitset.attach(check(dds_create_readcondition(reader, DDS_ANY_STATE), "readcondition"), 1);
  }

  std::map<std::string, EndpointRow> endpoints;     // by endpoint GUID
  std::map<std::string, std::string> names;         // participant GUID -> entity name
  std::map<std::string, ForeignType> foreignTypes;  // by type name
  auto drain = [&](dds_entity_t reader, const std::string& kind) {
    void* samples[32] = {};
    dds_sample_info_t infos[32];
    const dds_return_t n = check(dds_take(reader, samples, infos, 32, 32), "dds_take");
    for (dds_return_t i = 0; i < n; ++i) {
      const auto& e = *static_cast<const dds_builtintopic_endpoint_t*>(samples[i]);
      const std::string key = guidText(e.key);
      if (infos[i].valid_data && infos[i].instance_state == DDS_ALIVE_INSTANCE_STATE) {
        endpoints[key] = describe(kind, e);
        const EndpointRow& row = endpoints[key];
        if (!isBuiltin(row) && !isOurType(row.type) && (o.all || inTeam(row, o.team)) &&
            foreignTypes.count(row.type) == 0) {
          foreignTypes[row.type] =
              resolveType(participant, const_cast<dds_builtintopic_endpoint_t&>(e), DDS_SECS(1));
        }
      } else {
        endpoints.erase(key);  // gone again
      }
    }
    if (n > 0) {
      check(dds_return_loan(reader, samples, n), "dds_return_loan");
    }
    return n;
  };
  auto drainParticipants = [&]() {
    void* samples[32] = {};
    dds_sample_info_t infos[32];
    const dds_return_t n = check(dds_take(participants.get(), samples, infos, 32, 32), "dds_take");
    for (dds_return_t i = 0; i < n; ++i) {
      const auto& p = *static_cast<const dds_builtintopic_participant_t*>(samples[i]);
      char* name = nullptr;
      if (infos[i].valid_data && dds_qget_entity_name(p.qos, &name)) {
        names[guidText(p.key)] = name;
        dds_free(name);
      }
    }
    if (n > 0) {
      check(dds_return_loan(participants.get(), samples, n), "dds_return_loan");
    }
    return n;
  };

  const Clock::time_point deadline = deadlineAfter(o.seconds < 0.0 ? 2.0 : o.seconds);
  do {
    while (drain(publications.get(), "pub") + drain(subscriptions.get(), "sub") +
               drainParticipants() >
           0) {
    }
  } while (!stop.triggered() && waitFor(waitset, deadline));

  std::vector<EndpointRow> rows;
  for (auto& [key, row] : endpoints) {
    if (!isBuiltin(row) && (o.all || inTeam(row, o.team))) {
      rows.push_back(row);
    }
  }
  std::sort(rows.begin(), rows.end(), [](const EndpointRow& a, const EndpointRow& b) {
    return std::tie(a.topic, a.kind, a.partitions) < std::tie(b.topic, b.kind, b.partitions);
  });
  for (const auto& row : rows) {
    std::string partitions;
    for (const auto& p : row.partitions) {
      partitions += (partitions.empty() ? "" : ",") + (p.empty() ? std::string("\"\"") : p);
    }
    const auto name = names.find(guidText(row.participant));
    const std::string participantName = name != names.end() ? name->second : "?";
    if (o.json) {
      inspect::Json j;
      j.beginObject().key("kind").value(row.kind).key("topic").value(row.topic);
      j.key("type").value(row.type).key("partitions").beginArray();
      for (const auto& p : row.partitions) {
        j.value(p);
      }
      j.endArray().key("reliability").value(row.reliability);
      j.key("durability").value(row.durability).key("history").value(row.history);
      j.key("lease").value(row.lease).key("participant").value(participantName).endObject();
      std::cout << j.str() << "\n";
    } else {
      std::printf("%-3s %-24s %-38s %-24s %-11s %-15s %-12s lease=%-5s %s\n", row.kind.c_str(),
                  row.topic.c_str(), row.type.c_str(), partitions.c_str(), row.reliability.c_str(),
                  row.durability.c_str(), row.history.c_str(), row.lease.c_str(),
                  participantName.c_str());
    }
  }
  // Writer/reader pairs of one topic whose partitions meet but whose QoS do not match: DDS
  // tells only their own programs (incompatible QoS status), so a tool has to compare them.
  const auto nameOf = [&](const EndpointRow& row) {
    const auto name = names.find(guidText(row.participant));
    return name != names.end() ? name->second : std::string("?");
  };
  std::size_t incompatible = 0;
  for (const EndpointRow& writer : rows) {
    for (const EndpointRow& reader : rows) {
      if (writer.kind != "pub" || reader.kind != "sub" || writer.topic != reader.topic ||
          !partitionsMeet(writer.partitions, reader.partitions)) {
        continue;
      }
      for (const std::string& why : mismatches(writer, reader)) {
        if (o.json) {
          inspect::Json j;
          j.beginObject().key("kind").value("incompatible").key("topic").value(writer.topic);
          j.key("writer").value(nameOf(writer)).key("reader").value(nameOf(reader));
          j.key("why").value(why).endObject();
          std::cout << j.str() << "\n";
        } else {
          if (incompatible == 0) {
            std::printf("incompatible QoS (these writers do not serve these readers):\n");
          }
          std::printf("  %s: %s -> %s: %s\n", writer.topic.c_str(), nameOf(writer).c_str(),
                      nameOf(reader).c_str(), why.c_str());
        }
        ++incompatible;
      }
    }
  }
  for (const auto& [name, type] : foreignTypes) {
    if (o.json) {
      inspect::Json j;
      j.beginObject().key("kind").value("type").key("type").value(name);
      j.key("resolved").value(type.resolved).key("detail").value(type.detail).endObject();
      std::cout << j.str() << "\n";
    } else {
      std::printf("type of another program: %s: %s\n", name.c_str(), type.detail.c_str());
    }
  }
  std::cout.flush();
  return 0;
}

// ---- echo --------------------------------------------------------------------------------

std::string_view instanceState(dds_instance_state_t state) {
  switch (state) {
    case DDS_ALIVE_INSTANCE_STATE:
      return "alive";
    case DDS_NOT_ALIVE_DISPOSED_INSTANCE_STATE:
      return "disposed";
    case DDS_NOT_ALIVE_NO_WRITERS_INSTANCE_STATE:
      return "no_writers";
  }
  return "unknown";
}

template <TopicId Id>
int echo(const Options& o, Participant& participant, GuardCondition& stop, RobotId rosRobot) {
  using T = TopicType_t<Id>;
  ReaderOptions options;
  options.lease = std::nullopt;  // match every writer, with or without a lease
  const Endpoint endpoint = topicInfo(Id).scope == Scope::Ros
                                ? endpointFor(Id, rosRobot)
                                : (o.robot ? endpointFor(Id, RobotId{o.team, *o.robot})
                                           : teamWideEndpointFor(Id, o.team));
  Reader<T> reader(participant, endpoint, options);
  WaitSet waitset(participant);
  waitset.attach(reader.dataCondition(), 1);
  waitset.attach(stop.handle(), 0);
  const Clock::time_point deadline = deadlineAfter(o.seconds);
  std::uint64_t printed = 0;
  do {
    reader.takeLoaned([&](const T& sample, const dds_sample_info_t& info) {
      if (o.count > 0 && printed >= o.count) {
        return;
      }
      inspect::Json j;
      j.beginObject().key("topic").value(endpoint.topic);
      j.key("partition").value(endpoint.partition);
      j.key("instance_state").value(instanceState(info.instance_state));
      j.key("source_timestamp").value(static_cast<std::int64_t>(info.source_timestamp));
      j.key("valid").value(info.valid_data);
      j.key("sample");
      if (info.valid_data) {
        inspect::print(j, sample);
      } else {
        j.beginObject();
        inspect::printKey(j, sample);
        j.endObject();
      }
      j.endObject();
      std::cout << j.str() << "\n" << std::flush;
      ++printed;
    });
  } while (!(o.count > 0 && printed >= o.count) && !stop.triggered() && waitFor(waitset, deadline));
  return 0;
}

// Calls f.template operator()<Id>() for the topic `id`: the one switch over the topics, so that a
// new topic fails to compile here until every command handles it.
template <class F>
int withTopic(TopicId id, F&& f) {
  switch (id) {
    case TopicId::Percepts:
      return f.template operator()<TopicId::Percepts>();
    case TopicId::RobotState:
      return f.template operator()<TopicId::RobotState>();
    case TopicId::Ball:
      return f.template operator()<TopicId::Ball>();
    case TopicId::ObstacleMap:
      return f.template operator()<TopicId::ObstacleMap>();
    case TopicId::OccupancyMap:
      return f.template operator()<TopicId::OccupancyMap>();
    case TopicId::EntropyMap:
      return f.template operator()<TopicId::EntropyMap>();
    case TopicId::GazeFeed:
      return f.template operator()<TopicId::GazeFeed>();
    case TopicId::GazeCommand:
      return f.template operator()<TopicId::GazeCommand>();
    case TopicId::ParamRequest:
      return f.template operator()<TopicId::ParamRequest>();
    case TopicId::ParamReply:
      return f.template operator()<TopicId::ParamReply>();
    case TopicId::Status:
      return f.template operator()<TopicId::Status>();
    case TopicId::TeamShare:
      return f.template operator()<TopicId::TeamShare>();
    case TopicId::RosMap:
      return f.template operator()<TopicId::RosMap>();
    case TopicId::Path:
      return f.template operator()<TopicId::Path>();
    case TopicId::RosPlan:
      return f.template operator()<TopicId::RosPlan>();
    case TopicId::RosTf:
      return f.template operator()<TopicId::RosTf>();
  }
  return 1;
}

// The topic a command names, with the robot of a ROS map's name; a UsageError if unknown.
TopicId topicOf(const Options& o, RobotId& rosRobot) {
  rosRobot = RobotId{o.team, o.robot.value_or(0)};
  const auto id = findTopic(o.topic, &rosRobot);
  if (!id) {
    throw service::UsageError("gridgaze-inspect: unknown topic '" + o.topic + "'");
  }
  if (topicInfo(*id).scope == Scope::Ros && rosRobot.robot == 0) {
    throw service::UsageError(
        "gridgaze-inspect: a ROS topic needs a robot: rt/team<T>/robot<R>/map (or /plan) or "
        "--robot R");
  }
  return *id;
}

int echo(const Options& o, Participant& participant, GuardCondition& stop) {
  RobotId rosRobot;
  const TopicId id = topicOf(o, rosRobot);
  return withTopic(id, [&]<TopicId Id>() { return echo<Id>(o, participant, stop, rosRobot); });
}

// ---- samples per robot -------------------------------------------------------------------

// The robot whose partition a sample's writer is in (gridgaze/team<T>/robot<R>), looked up once
// per writer from its discovered QoS; robot topics and team shares are written there.
class WriterRobots {
 public:
  WriterRobots(dds_entity_t reader, std::uint16_t team) : reader_(reader), team_(team) {}

  std::optional<std::uint16_t> robotOf(dds_instance_handle_t publication) {
    const auto known = robots_.find(publication);
    if (known != robots_.end()) {
      return known->second;
    }
    std::optional<std::uint16_t> robot;
    if (dds_builtintopic_endpoint_t* e = dds_get_matched_publication_data(reader_, publication)) {
      for (const std::string& partition : partitionsOf(e->qos)) {
        robot = robot ? robot : robotOfPartition(partition, team_);
      }
      dds_builtintopic_free_endpoint(e);
    }
    robots_[publication] = robot;
    return robot;
  }

 private:
  dds_entity_t reader_;
  std::uint16_t team_;
  std::map<dds_instance_handle_t, std::optional<std::uint16_t>> robots_;
};

// Samples per instance a measuring reader keeps between two takes: a second of a 30 Hz topic
// four times over.
constexpr std::int32_t kMeasureDepth = 128;

// A serialized reader of topic Id for a whole team (or one robot, or the ROS map of one robot),
// matching any writer: the measuring commands count what DDS delivers, not the C structs.
template <TopicId Id>
Reader<TopicType_t<Id>> serializedReader(Participant& participant, const Options& o,
                                         RobotId rosRobot) {
  ReaderOptions options;
  options.lease = std::nullopt;
  // A burst of a keep-last-1 topic between two takes would count as one sample.
  options.historyDepth = kMeasureDepth;
  const Endpoint endpoint = topicInfo(Id).scope == Scope::Ros ? endpointFor(Id, rosRobot)
                            : o.robot ? endpointFor(Id, RobotId{o.team, *o.robot})
                                      : teamWideEndpointFor(Id, o.team);
  return Reader<TopicType_t<Id>>(participant, endpoint, options);
}

// Takes every serialized sample `reader` holds: f(info, bytes) for each valid one.
template <class F>
void takeSerialized(dds_entity_t reader, F&& f) {
  constexpr std::uint32_t kMax = 64;
  ddsi_serdata* data[kMax];
  dds_sample_info_t infos[kMax];
  for (;;) {
    const dds_return_t n = dds_takecdr(reader, data, kMax, infos, DDS_ANY_STATE);
    if (n <= 0) {
      return;
    }
    for (dds_return_t i = 0; i < n; ++i) {
      if (infos[i].valid_data) {
        f(infos[i], ddsi_serdata_size(data[i]));
      }
      ddsi_serdata_unref(data[i]);
    }
    if (n < static_cast<dds_return_t>(kMax)) {
      return;
    }
  }
}

// Values of one robot (periods or delays, in seconds): count, mean, spread and quantiles.
class Series {
 public:
  void add(double v) {
    if (values_.size() < kMaxValues) {
      values_.push_back(v);
    }
    ++count_;
    sum_ += v;
    sumSquares_ += v * v;
    min_ = std::min(min_, v);
    max_ = std::max(max_, v);
  }
  std::uint64_t count() const { return count_; }
  double mean() const { return count_ > 0 ? sum_ / static_cast<double>(count_) : 0.0; }
  double stddev() const {
    if (count_ < 2) {
      return 0.0;
    }
    const double n = static_cast<double>(count_);
    return std::sqrt(std::max(0.0, (sumSquares_ - sum_ * sum_ / n) / (n - 1.0)));
  }
  double min() const { return count_ > 0 ? min_ : 0.0; }
  double max() const { return count_ > 0 ? max_ : 0.0; }
  // The q-quantile of the kept values (nearest rank).
  double quantile(double q) const {
    if (values_.empty()) {
      return 0.0;
    }
    std::vector<double> sorted = values_;
    const auto rank =
        static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size())) - 1.0 < 0.0
                                     ? 0.0
                                     : std::ceil(q * static_cast<double>(sorted.size())) - 1.0);
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(rank),
                     sorted.end());
    return sorted[rank];
  }

 private:
  // A minute at 1 kHz: the quantiles of a longer run are those of its first minute.
  static constexpr std::size_t kMaxValues = 60000;
  std::vector<double> values_;
  std::uint64_t count_ = 0;
  double sum_ = 0.0;
  double sumSquares_ = 0.0;
  double min_ = std::numeric_limits<double>::infinity();
  double max_ = -std::numeric_limits<double>::infinity();
};

std::string robotLabel(std::optional<std::uint16_t> robot) {
  return robot ? "robot " + std::to_string(*robot) : std::string("unknown");
}

double secondsNow() {
  return static_cast<double>(dds_time()) / 1e9;
}

// Runs `take` on every data arrival of `reader` for the command's seconds (default 10).
template <class F>
double watch(Participant& participant, GuardCondition& stop, dds_entity_t reader, double seconds,
             F&& take) {
  WaitSet waitset(participant);
  waitset.attach(stop.handle(), 0);
  waitset.attach(check(dds_create_readcondition(reader, DDS_ANY_STATE), "readcondition"), 1);
  const Clock::time_point started = Clock::now();
  const Clock::time_point deadline = deadlineAfter(seconds < 0.0 ? 10.0 : seconds);
  while (!stop.triggered() && waitFor(waitset, deadline)) {
    take();
  }
  return std::chrono::duration<double>(Clock::now() - started).count();
}

// ---- hz ----------------------------------------------------------------------------------

int hz(const Options& o, Participant& participant, GuardCondition& stop) {
  RobotId rosRobot;
  const TopicId id = topicOf(o, rosRobot);
  return withTopic(id, [&]<TopicId Id>() {
    const dds_time_t since = dds_time();
    auto reader = serializedReader<Id>(participant, o, rosRobot);
    WriterRobots robots(reader.handle(), o.team);
    std::map<std::optional<std::uint16_t>, Series> periods;
    std::map<std::optional<std::uint16_t>, double> last;
    const double elapsed = watch(participant, stop, reader.handle(), o.seconds, [&] {
      const double now = secondsNow();
      takeSerialized(reader.handle(), [&](const dds_sample_info_t& info, std::size_t) {
        if (info.source_timestamp < since) {
          return;  // stored (transient local) before the run: no period of it
        }
        const auto robot = topicInfo(Id).scope == Scope::Ros
                               ? std::optional<std::uint16_t>(rosRobot.robot)
                               : robots.robotOf(info.publication_handle);
        const auto previous = last.find(robot);
        if (previous != last.end()) {
          periods[robot].add(now - previous->second);
        }
        last[robot] = now;
        periods.try_emplace(robot);
      });
    });
    std::printf("%s, %.1f s, team %u\n", std::string(topicInfo(Id).name).c_str(), elapsed,
                static_cast<unsigned>(o.team));
    std::printf("%-10s %9s %10s %10s %10s %10s %8s\n", "robot", "rate Hz", "mean ms", "min ms",
                "max ms", "std ms", "window");
    for (const auto& [robot, p] : periods) {
      std::printf("%-10s %9.2f %10.2f %10.2f %10.2f %10.2f %8llu\n", robotLabel(robot).c_str(),
                  p.mean() > 0.0 ? 1.0 / p.mean() : 0.0, 1e3 * p.mean(), 1e3 * p.min(),
                  1e3 * p.max(), 1e3 * p.stddev(), static_cast<unsigned long long>(p.count()));
    }
    if (periods.empty()) {
      std::printf("no samples\n");
    }
    return 0;
  });
}

// ---- delay -------------------------------------------------------------------------------

int delay(const Options& o, Participant& participant, GuardCondition& stop) {
  RobotId rosRobot;
  const TopicId id = topicOf(o, rosRobot);
  return withTopic(id, [&]<TopicId Id>() {
    auto reader = serializedReader<Id>(participant, o, rosRobot);
    WriterRobots robots(reader.handle(), o.team);
    std::map<std::optional<std::uint16_t>, Series> delays;
    // What a latest-state writer stored before the run is old by how long ago it was written,
    // not by its delivery: dropped. (Volatile topics have no such history; nothing to drop.)
    if (topicInfo(Id).qos == QosPreset::LatestState) {
      takeSerialized(reader.handle(), [](const dds_sample_info_t&, std::size_t) {});
    }
    const double elapsed = watch(participant, stop, reader.handle(), o.seconds, [&] {
      const double now = secondsNow();
      takeSerialized(reader.handle(), [&](const dds_sample_info_t& info, std::size_t) {
        const auto robot = topicInfo(Id).scope == Scope::Ros
                               ? std::optional<std::uint16_t>(rosRobot.robot)
                               : robots.robotOf(info.publication_handle);
        delays[robot].add(now - static_cast<double>(info.source_timestamp) / 1e9);
      });
    });
    std::printf("%s, %.1f s, team %u: DDS source timestamp to arrival\n",
                std::string(topicInfo(Id).name).c_str(), elapsed, static_cast<unsigned>(o.team));
    std::printf("%-10s %9s %9s %9s %9s %9s %8s\n", "robot", "mean ms", "min ms", "p50 ms", "p99 ms",
                "max ms", "samples");
    for (const auto& [robot, d] : delays) {
      std::printf("%-10s %9.3f %9.3f %9.3f %9.3f %9.3f %8llu\n", robotLabel(robot).c_str(),
                  1e3 * d.mean(), 1e3 * d.min(), 1e3 * d.quantile(0.5), 1e3 * d.quantile(0.99),
                  1e3 * d.max(), static_cast<unsigned long long>(d.count()));
    }
    if (delays.empty()) {
      std::printf("no samples\n");
    }
    return 0;
  });
}

// ---- rates -------------------------------------------------------------------------------

struct Traffic {
  std::string topic;
  dds_entity_t reader = 0;
  std::optional<std::uint16_t> rosRobot;  // a ROS map: the robot is in the topic's name
  std::unique_ptr<WriterRobots> robots;
  std::uint64_t samples = 0;
  std::uint64_t bytes = 0;
  std::map<std::uint16_t, std::uint64_t> bytesOf;  // per robot, by the writer's partition
};

int rates(const Options& o, Participant& participant, GuardCondition& stop) {
  // One reader per topic of the team (and per robot for the ROS maps); they live in `readers`.
  // Samples stamped before this (stored by transient-local writers) belong to the past.
  const dds_time_t since = dds_time();
  std::vector<std::shared_ptr<void>> readers;
  std::vector<Traffic> traffic;
  const auto add = [&](TopicId id, RobotId rosRobot) {
    withTopic(id, [&]<TopicId Id>() {
      Options team = o;
      team.robot.reset();
      auto reader = std::make_shared<Reader<TopicType_t<Id>>>(
          serializedReader<Id>(participant, team, rosRobot));
      Traffic t;
      t.reader = reader->handle();
      if (topicInfo(Id).scope == Scope::Ros) {
        t.topic = endpointFor(Id, rosRobot).topic;
        t.rosRobot = rosRobot.robot;
      } else {
        t.topic = std::string(topicInfo(Id).name);
        t.robots = std::make_unique<WriterRobots>(t.reader, o.team);
      }
      traffic.push_back(std::move(t));
      readers.push_back(std::move(reader));
      return 0;
    });
  };
  for (const TopicInfo& info : allTopics()) {
    if (info.scope == Scope::Ros) {
      for (std::uint16_t r = 1; r <= o.robots; ++r) {
        add(info.id, {o.team, r});
      }
    } else {
      add(info.id, {o.team, 0});
    }
  }
  WaitSet waitset(participant);
  waitset.attach(stop.handle(), 0);
  for (std::size_t i = 0; i < traffic.size(); ++i) {
    const dds_entity_t condition = dds_create_readcondition(traffic[i].reader, DDS_ANY_STATE);
    check(condition, "dds_create_readcondition");
    waitset.attach(condition, static_cast<dds_attach_t>(i + 1));
  }
  const auto takeAll = [&] {
    for (Traffic& t : traffic) {
      takeSerialized(t.reader, [&](const dds_sample_info_t& info, std::size_t bytes) {
        if (info.source_timestamp < since) {
          return;
        }
        ++t.samples;
        t.bytes += bytes;
        const auto robot = t.rosRobot ? t.rosRobot : t.robots->robotOf(info.publication_handle);
        if (robot) {
          t.bytesOf[*robot] += bytes;
        }
      });
    }
  };
  const double seconds = o.seconds < 0.0 ? 10.0 : o.seconds;
  const Clock::time_point deadline = deadlineAfter(seconds);
  while (!stop.triggered() && waitFor(waitset, deadline)) {
    takeAll();
  }
  const double elapsed = static_cast<double>(dds_time() - since) / 1e9;
  std::printf("%-26s %10s %12s %10s", "topic", "samples/s", "bytes/s", "B/sample");
  for (std::uint16_t r = 1; r <= o.robots; ++r) {
    std::printf(" %10s", ("robot" + std::to_string(r) + " B/s").c_str());
  }
  std::printf("\n");
  double total = 0.0;
  std::map<std::uint16_t, double> totalOf;
  for (const Traffic& t : traffic) {
    const double bps = static_cast<double>(t.bytes) / elapsed;
    total += bps;
    std::printf(
        "%-26s %10.1f %12.0f %10.0f", t.topic.c_str(), static_cast<double>(t.samples) / elapsed,
        bps, t.samples > 0 ? static_cast<double>(t.bytes) / static_cast<double>(t.samples) : 0.0);
    for (std::uint16_t r = 1; r <= o.robots; ++r) {
      const auto it = t.bytesOf.find(r);
      const double robotBps =
          it == t.bytesOf.end() ? 0.0 : static_cast<double>(it->second) / elapsed;
      totalOf[r] += robotBps;
      std::printf(" %10.0f", robotBps);
    }
    std::printf("\n");
  }
  std::printf("%-26s %10s %12.0f %10s", "all", "", total, "");
  for (std::uint16_t r = 1; r <= o.robots; ++r) {
    std::printf(" %10.0f", totalOf[r]);
  }
  std::printf(
      "\n(%.1f s, team %u, serialized sample bytes; a robot's columns count the samples "
      "its writers sent, by their partition)\n",
      elapsed, static_cast<unsigned>(o.team));
  return 0;
}

int run(int argc, char** argv) {
  const Options options = parse(argc, argv);
  blockStopSignals();  // before the participant: Cyclone's threads inherit the mask
  Participant participant(
      {.domain = options.domain, .id = {options.team, 0}, .service = "gridgaze-inspect"});
  GuardCondition stop(participant);
  const StopOnSignal stopOnSignal(stop);
  if (options.command == "list") {
    return list(options, participant, stop);
  }
  if (options.command == "rates") {
    return rates(options, participant, stop);
  }
  if (options.command == "hz") {
    return hz(options, participant, stop);
  }
  if (options.command == "delay") {
    return delay(options, participant, stop);
  }
  return echo(options, participant, stop);
}

}  // namespace

int main(int argc, char** argv) {
  return service::commandLineMain("gridgaze-inspect", argc, argv, run);
}
