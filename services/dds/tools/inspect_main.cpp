// gridgaze-inspect: what a team's DDS traffic looks like, without ROS or vendor tools.
//
//   gridgaze-inspect [--domain D] [--team T] list [--seconds S] [--all] [--json]
//       Endpoints found by DDS discovery (builtin DCPSPublication / DCPSSubscription topics):
//       topic, type, partition, reliability, durability, history, liveliness lease and the
//       participant's name. Only the team's partitions and ROS maps unless --all.
//   gridgaze-inspect [--domain D] [--team T] echo TOPIC [--robot R] [--count N] [--seconds S]
//       Samples of one of our topics as JSON lines. TOPIC is "gridgaze/ball", "ball" or a ROS
//       map "rt/team1/robot2/map". Without --robot, robot topics of every robot of the team.
//   gridgaze-inspect [--domain D] [--team T] rates [--seconds S] [--robots N]
//       Traffic per topic over S seconds (default 10): samples and bytes per second of the
//       serialized samples (CDR, as DDS puts them into RTPS messages, without the RTPS and UDP
//       headers), for the whole team and per robot (robots 1..N, default 3, for the ROS maps).
//
// Reads: everything (as a tool it asks for no liveliness lease, so it matches any writer).
// Writes: nothing. Honours CYCLONEDDS_URI. Stops on SIGINT / SIGTERM, after --count samples
// or after --seconds (0: no limit; list waits 2 s by default for discovery to settle).
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <iostream>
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

namespace {

using namespace gridgaze::dds;
using Clock = std::chrono::steady_clock;

struct Options {
  dds_domainid_t domain = DDS_DOMAIN_DEFAULT;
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

[[noreturn]] void usage(const std::string& problem) {
  std::cerr << "gridgaze-inspect: " << problem << "\n"
            << "usage: gridgaze-inspect [--domain D] [--team T] list [--seconds S] [--all] "
               "[--json]\n"
            << "       gridgaze-inspect [--domain D] [--team T] echo TOPIC [--robot R] "
               "[--count N] [--seconds S]\n"
            << "       gridgaze-inspect [--domain D] [--team T] rates [--seconds S] [--robots N]\n";
  std::exit(2);
}

template <class N>
N number(const std::string& text, const std::string& option) {
  N value{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) {
    usage("bad value for " + option + ": " + text);
  }
  return value;
}

Options parse(int argc, char** argv) {
  Options o;
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        usage(arg + " needs a value");
      }
      return argv[++i];
    };
    if (arg == "--domain") {
      o.domain = number<dds_domainid_t>(next(), arg);
    } else if (arg == "--team") {
      o.team = number<std::uint16_t>(next(), arg);
    } else if (arg == "--robot") {
      o.robot = number<std::uint16_t>(next(), arg);
    } else if (arg == "--count") {
      o.count = number<std::uint64_t>(next(), arg);
    } else if (arg == "--seconds") {
      o.seconds = number<double>(next(), arg);
    } else if (arg == "--robots") {
      o.robots = number<std::uint16_t>(next(), arg);
    } else if (arg == "--all") {
      o.all = true;
    } else if (arg == "--json") {
      o.json = true;
    } else if (arg == "-h" || arg == "--help") {
      usage("help");
    } else if (arg.starts_with("--")) {
      usage("unknown option " + arg);
    } else {
      positional.push_back(arg);
    }
  }
  if (positional.empty()) {
    usage("no command");
  }
  o.command = positional[0];
  if (o.command == "echo") {
    if (positional.size() != 2) {
      usage("echo needs one TOPIC");
    }
    o.topic = positional[1];
  } else if ((o.command != "list" && o.command != "rates") || positional.size() != 1) {
    usage("unknown command " + o.command);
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
  }
  dds_durability_kind_t durability{};
  if (dds_qget_durability(e.qos, &durability)) {
    constexpr const char* kNames[] = {"volatile", "transient-local", "transient", "persistent"};
    row.durability = kNames[static_cast<int>(durability)];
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

  std::map<std::string, EndpointRow> endpoints;  // by endpoint GUID
  std::map<std::string, std::string> names;      // participant GUID -> entity name
  auto drain = [&](dds_entity_t reader, const std::string& kind) {
    void* samples[32] = {};
    dds_sample_info_t infos[32];
    const dds_return_t n = check(dds_take(reader, samples, infos, 32, 32), "dds_take");
    for (dds_return_t i = 0; i < n; ++i) {
      const auto& e = *static_cast<const dds_builtintopic_endpoint_t*>(samples[i]);
      const std::string key = guidText(e.key);
      if (infos[i].valid_data && infos[i].instance_state == DDS_ALIVE_INSTANCE_STATE) {
        endpoints[key] = describe(kind, e);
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

int echo(const Options& o, Participant& participant, GuardCondition& stop) {
  RobotId rosRobot{o.team, o.robot.value_or(0)};
  const auto id = findTopic(o.topic, &rosRobot);
  if (!id) {
    usage("unknown topic " + o.topic);
  }
  if (*id == TopicId::RosMap && rosRobot.robot == 0) {
    usage("the ROS map needs a robot: rt/team<T>/robot<R>/map or --robot R");
  }
  switch (*id) {
    case TopicId::Percepts:
      return echo<TopicId::Percepts>(o, participant, stop, rosRobot);
    case TopicId::RobotState:
      return echo<TopicId::RobotState>(o, participant, stop, rosRobot);
    case TopicId::Ball:
      return echo<TopicId::Ball>(o, participant, stop, rosRobot);
    case TopicId::ObstacleMap:
      return echo<TopicId::ObstacleMap>(o, participant, stop, rosRobot);
    case TopicId::OccupancyMap:
      return echo<TopicId::OccupancyMap>(o, participant, stop, rosRobot);
    case TopicId::EntropyMap:
      return echo<TopicId::EntropyMap>(o, participant, stop, rosRobot);
    case TopicId::GazeFeed:
      return echo<TopicId::GazeFeed>(o, participant, stop, rosRobot);
    case TopicId::GazeCommand:
      return echo<TopicId::GazeCommand>(o, participant, stop, rosRobot);
    case TopicId::ParamRequest:
      return echo<TopicId::ParamRequest>(o, participant, stop, rosRobot);
    case TopicId::ParamReply:
      return echo<TopicId::ParamReply>(o, participant, stop, rosRobot);
    case TopicId::Status:
      return echo<TopicId::Status>(o, participant, stop, rosRobot);
    case TopicId::TeamShare:
      return echo<TopicId::TeamShare>(o, participant, stop, rosRobot);
    case TopicId::RosMap:
      return echo<TopicId::RosMap>(o, participant, stop, rosRobot);
  }
  return 1;
}

// ---- rates -------------------------------------------------------------------------------

// One reader per topic of the team (and per robot for the ROS maps), taking serialized samples
// so that the count is the bytes DDS sends, not the size of the C structs.
template <TopicId Id>
Reader<TopicType_t<Id>> rateReader(Participant& participant, const Options& o, RobotId robot) {
  ReaderOptions options;
  options.lease = std::nullopt;
  const Endpoint endpoint =
      topicInfo(Id).scope == Scope::Ros ? endpointFor(Id, robot) : teamWideEndpointFor(Id, o.team);
  return Reader<TopicType_t<Id>>(participant, endpoint, options);
}

struct Traffic {
  std::string topic;
  dds_entity_t reader = 0;
  bool perRobot = true;  // a robot topic (bytes per robot = total / robots)
  std::uint64_t samples = 0;
  std::uint64_t bytes = 0;
};

void takeSerialized(Traffic& t) {
  constexpr std::uint32_t kMax = 64;
  ddsi_serdata* data[kMax];
  dds_sample_info_t infos[kMax];
  for (;;) {
    const dds_return_t n = dds_takecdr(t.reader, data, kMax, infos, DDS_ANY_STATE);
    if (n <= 0) {
      return;
    }
    for (dds_return_t i = 0; i < n; ++i) {
      if (infos[i].valid_data) {
        ++t.samples;
        t.bytes += ddsi_serdata_size(data[i]);
      }
      ddsi_serdata_unref(data[i]);
    }
    if (n < static_cast<dds_return_t>(kMax)) {
      return;
    }
  }
}

int rates(const Options& o, Participant& participant, GuardCondition& stop) {
  auto percepts = rateReader<TopicId::Percepts>(participant, o, {});
  auto states = rateReader<TopicId::RobotState>(participant, o, {});
  auto balls = rateReader<TopicId::Ball>(participant, o, {});
  auto obstacle = rateReader<TopicId::ObstacleMap>(participant, o, {});
  auto occupancy = rateReader<TopicId::OccupancyMap>(participant, o, {});
  auto feeds = rateReader<TopicId::GazeFeed>(participant, o, {});
  auto commands = rateReader<TopicId::GazeCommand>(participant, o, {});
  auto status = rateReader<TopicId::Status>(participant, o, {});
  auto shares = rateReader<TopicId::TeamShare>(participant, o, {});
  std::vector<Reader<TopicType_t<TopicId::RosMap>>> rosMaps;
  for (std::uint16_t r = 1; r <= o.robots; ++r) {
    rosMaps.push_back(rateReader<TopicId::RosMap>(participant, o, {o.team, r}));
  }
  std::vector<Traffic> traffic{
      {"gridgaze/percepts", percepts.handle()},
      {"gridgaze/robot_state", states.handle()},
      {"gridgaze/ball", balls.handle()},
      {"gridgaze/obstacle_map", obstacle.handle()},
      {"gridgaze/occupancy_map", occupancy.handle()},
      {"gridgaze/gaze_feed", feeds.handle()},
      {"gridgaze/gaze_command", commands.handle()},
      {"gridgaze/status", status.handle()},
      {"gridgaze/team_share", shares.handle()},
  };
  for (std::uint16_t r = 1; r <= o.robots; ++r) {
    traffic.push_back({rosMapTopicName(o.team, r), rosMaps[r - 1].handle(), false});
  }
  WaitSet waitset(participant);
  waitset.attach(stop.handle(), 0);
  for (std::size_t i = 0; i < traffic.size(); ++i) {
    const dds_entity_t condition = dds_create_readcondition(traffic[i].reader, DDS_ANY_STATE);
    check(condition, "dds_create_readcondition");
    waitset.attach(condition, static_cast<dds_attach_t>(i + 1));
  }
  // Samples already stored (transient local) belong to the past: start counting afresh.
  for (Traffic& t : traffic) {
    takeSerialized(t);
    t.samples = 0;
    t.bytes = 0;
  }
  const double seconds = o.seconds < 0.0 ? 10.0 : o.seconds;
  const Clock::time_point started = Clock::now();
  const Clock::time_point deadline = deadlineAfter(seconds);
  while (!stop.triggered() && waitFor(waitset, deadline)) {
    for (Traffic& t : traffic) {
      takeSerialized(t);
    }
  }
  const double elapsed = std::chrono::duration<double>(Clock::now() - started).count();
  std::printf("%-26s %10s %12s %12s %14s\n", "topic", "samples/s", "bytes/s", "B/sample",
              "bytes/s/robot");
  double total = 0.0;
  for (const Traffic& t : traffic) {
    const double bps = static_cast<double>(t.bytes) / elapsed;
    total += bps;
    std::printf("%-26s %10.1f %12.0f %12.0f %14.0f\n", t.topic.c_str(),
                static_cast<double>(t.samples) / elapsed, bps,
                t.samples > 0 ? static_cast<double>(t.bytes) / static_cast<double>(t.samples) : 0.0,
                t.perRobot ? bps / o.robots : bps);
  }
  std::printf("%-26s %10s %12.0f %12s %14.0f\n", "all", "", total, "", total / o.robots);
  std::printf("(%.1f s, team %u, serialized sample bytes; robot topics divided by %u robots)\n",
              elapsed, static_cast<unsigned>(o.team), static_cast<unsigned>(o.robots));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = parse(argc, argv);
  try {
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
    return echo(options, participant, stop);
  } catch (const std::exception& e) {
    std::cerr << "gridgaze-inspect: " << e.what() << "\n";
    return 1;
  }
}
