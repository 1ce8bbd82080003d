// gridgaze-security-probe: one participant of the security tests, run as its own process so
// that each has its own identity (Cyclone takes the <Security> of CYCLONEDDS_URI once per
// process and domain). It writes or reads one topic of one robot's (or the team's) partition
// and reports what happened on stdout, one "key value" per line, for the test to parse:
//   refused <error>         the endpoint could not be created (permissions, exit 3)
//   wrote <n>               samples written (writer)
//   matched <n>             most readers (writer) or writers (reader) matched at once
//   received <marker> <n>   samples taken per marker (reader)
// Usage: gridgaze-security-probe --domain D --team T --robot R --topic share|percepts|obstacle_map
//          --role write|read --seconds S [--as-robot R2] [--marker M] [--expect M --grace G]
//   --robot     the participant's robot (0: world or tools); --as-robot the robot whose partition
//               and key the samples use (default --robot)
//   --marker    written into each sample (share: sequence_number, percepts: frame, map: width)
//   --expect    a reader ends G seconds (default 2) after the first sample with this marker
//               instead of at the --seconds deadline; SIGTERM ends either role early.
#include <chrono>
#include <cstdint>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "dds/convert.hpp"
#include "dds/reader.hpp"
#include "dds/shutdown.hpp"
#include "dds/waitset.hpp"
#include "dds/writer.hpp"

namespace {

namespace gdds = gridgaze::dds;
using Clock = std::chrono::steady_clock;

struct Args {
  dds_domainid_t domain = 0;
  std::uint16_t team = 1;
  std::uint16_t robot = 0;
  int asRobot = -1;
  std::string topic;
  std::string role;
  double seconds = 5.0;
  std::uint32_t marker = 1;
  int expect = -1;
  double grace = 2.0;
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (i + 1 >= argc) {
      throw std::invalid_argument("missing value after " + flag);
    }
    const std::string v = argv[++i];
    if (flag == "--domain") {
      a.domain = static_cast<dds_domainid_t>(std::stoul(v));
    } else if (flag == "--team") {
      a.team = static_cast<std::uint16_t>(std::stoul(v));
    } else if (flag == "--robot") {
      a.robot = static_cast<std::uint16_t>(std::stoul(v));
    } else if (flag == "--as-robot") {
      a.asRobot = std::stoi(v);
    } else if (flag == "--topic") {
      a.topic = v;
    } else if (flag == "--role") {
      a.role = v;
    } else if (flag == "--seconds") {
      a.seconds = std::stod(v);
    } else if (flag == "--marker") {
      a.marker = static_cast<std::uint32_t>(std::stoul(v));
    } else if (flag == "--expect") {
      a.expect = std::stoi(v);
    } else if (flag == "--grace") {
      a.grace = std::stod(v);
    } else {
      throw std::invalid_argument("unknown flag " + flag);
    }
  }
  if (a.topic != "share" && a.topic != "percepts" && a.topic != "obstacle_map") {
    throw std::invalid_argument("--topic must be share, percepts or obstacle_map");
  }
  if (a.role != "write" && a.role != "read") {
    throw std::invalid_argument("--role must be write or read");
  }
  return a;
}

// Valid samples (validate() accepts them), so that a receiver would take them as real data.
gdds::Sample<gridgaze_TeamShare> share(gdds::RobotId who, std::uint32_t marker) {
  gdds::Sample<gridgaze_TeamShare> s;
  s->version = gridgaze_TEAM_SHARE_VERSION;
  s->team = who.team;
  s->robot = who.robot;
  s->sequence_number = marker;
  s->localization_reliability = 0.5;
  s->width = 10;
  s->height = 10;
  s->resolution = 0.2;
  s->encoding = gridgaze_GRID_ENCODING_UINT8_ZSTD;
  const std::vector<std::uint8_t> frame{0x28, 0xB5, 0x2F, 0xFD, 0, 0, 0, 0};
  gdds::assignSequence(s->payload, std::span<const std::uint8_t>(frame));
  return s;
}

gdds::Sample<gridgaze_Percepts> percepts(gdds::RobotId who, std::uint32_t marker) {
  grid::CameraFrame frame;
  frame.time = 1.0;
  frame.head = {0.1, 0.5, 0.01, 0.01, 0.0, 0.0};
  frame.fieldOfView.corners.fill(Eigen::Vector2d::Zero());
  frame.scanlines.resize(3);
  return gdds::toDds(frame, who, marker);
}

gdds::Sample<gridgaze_Grid> obstacleMap(gdds::RobotId who, std::uint32_t marker) {
  const grid::GridMapBase geometry = grid::GridMapBase::covering({0, 0}, {0.1 * marker, 0.1}, 0.1);
  const std::vector<float> cells(geometry.cellCount(), 0.5F);
  return gdds::toDds(gridgaze_GRID_OBSTACLE, geometry, cells, 1.0, who);
}

std::uint32_t markerOf(const gridgaze_TeamShare& s) {
  return s.sequence_number;
}
std::uint32_t markerOf(const gridgaze_Percepts& s) {
  return s.frame;
}
std::uint32_t markerOf(const gridgaze_Grid& s) {
  return s.width;
}

template <gdds::TopicId Id, class Make>
int run(const Args& a, Make make) {
  const gdds::RobotId self{a.team, a.robot};
  const gdds::RobotId as{a.team, a.asRobot < 0 ? a.robot : static_cast<std::uint16_t>(a.asRobot)};
  gdds::blockStopSignals();
  gdds::Participant participant({.domain = a.domain, .id = self, .service = "probe"});
  gdds::GuardCondition stop(participant);
  gdds::StopOnSignal onSignal(stop);
  gdds::WaitSet waitset(participant);
  waitset.attach(stop.handle(), 0);
  const auto seconds = [](double s) {
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
  };
  const Clock::time_point deadline = Clock::now() + seconds(a.seconds);
  if (a.role == "write") {
    std::optional<gdds::Writer<gdds::TopicType_t<Id>>> writer;
    try {
      writer.emplace(gdds::makeWriter<Id>(participant, as));
    } catch (const std::exception& e) {
      std::cout << "refused " << e.what() << std::endl;
      return 3;
    }
    long wrote = 0;
    std::uint32_t matched = 0;
    while (!stop.triggered() && Clock::now() < deadline) {
      writer->write(*make(as, a.marker));
      ++wrote;
      matched = std::max(matched, writer->matchedReaders());
      (void)waitset.wait(std::chrono::milliseconds(50));  // pacing; a stop signal ends it
    }
    std::cout << "wrote " << wrote << "\nmatched " << matched << std::endl;
    return 0;
  }
  std::optional<gdds::Reader<gdds::TopicType_t<Id>>> reader;
  try {
    // No key filter: the test wants to see everything that gets through.
    reader.emplace(participant, gdds::readerEndpointFor(Id, as), gdds::ReaderOptions{});
  } catch (const std::exception& e) {
    std::cout << "refused " << e.what() << std::endl;
    return 3;
  }
  waitset.attach(reader->dataCondition(), 1);
  std::map<std::uint32_t, long> received;
  std::uint32_t matched = 0;
  Clock::time_point end = deadline;
  while (!stop.triggered() && Clock::now() < end) {
    for (auto& r : reader->take()) {
      if (r.valid()) {
        const std::uint32_t m = markerOf(*r.sample);
        if (received[m]++ == 0 && static_cast<int>(m) == a.expect) {
          end = std::min(end, Clock::now() + seconds(a.grace));
        }
      }
    }
    matched = std::max(matched, reader->matchedWriters());
    (void)waitset.wait(
        std::min<Clock::duration>(end - Clock::now(), std::chrono::milliseconds(100)));
  }
  for (const auto& [m, n] : received) {
    std::cout << "received " << m << " " << n << "\n";
  }
  std::cout << "matched " << matched << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Args a = parse(argc, argv);
    if (a.topic == "share") {
      return run<gdds::TopicId::TeamShare>(a, share);
    }
    if (a.topic == "percepts") {
      return run<gdds::TopicId::Percepts>(a, percepts);
    }
    return run<gdds::TopicId::ObstacleMap>(a, obstacleMap);
  } catch (const std::exception& e) {
    std::cerr << "gridgaze-security-probe: " << e.what() << "\n";
    return 2;
  }
}
