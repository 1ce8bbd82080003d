// gridgaze-inspect, run as a child process against writers of this test: `list` shows our
// topics with type name, partition and QoS from DDS discovery, only of the asked team, the
// writer/reader pairs whose QoS do not match and other programs' types; `echo` prints samples as
// JSON lines; `hz`, `delay` and `rates` measure per robot, by the writers' partitions.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <thread>

#include "dds/reader.hpp"
#include "dds/writer.hpp"
#include "foreign_type.h"
#include "support.hpp"

namespace gridgaze::dds::test {
namespace {

Sample<gridgaze_ServiceStatus> status(RobotId who) {
  Sample<gridgaze_ServiceStatus> s;
  s->team = who.team;
  s->robot = who.robot;
  assignString(s->service, "mapper");
  s->cycles = 42;
  return s;
}

std::string lineWith(const std::string& text, const std::string& needle) {
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.find(needle) != std::string::npos) {
      return line;
    }
  }
  return {};
}

TEST(Inspect, ListShowsTheTeamsTopicsWithTypeNamePartitionAndQos) {
  Participant robot({.domain = kInspectList, .id = {1, 2}, .service = "mapper"});
  Participant otherTeam({.domain = kInspectList, .id = {2, 1}, .service = "mapper"});
  auto writer = makeWriter<TopicId::Status>(robot);
  auto foreign = makeWriter<TopicId::GazeCommand>(otherTeam);
  writer.write(*status({1, 2}));

  Child inspect({inspectPath(), "--domain", std::to_string(kInspectList), "--team", "1", "list",
                 "--seconds", "1.5"});
  const std::string out = inspect.readAll(15s);
  const auto exit = inspect.wait(5s);
  ASSERT_TRUE(exit.has_value());
  EXPECT_TRUE(WIFEXITED(*exit) && WEXITSTATUS(*exit) == 0);

  const std::string line = lineWith(out, "gridgaze/status");
  ASSERT_FALSE(line.empty()) << out;
  EXPECT_NE(line.find("pub"), std::string::npos) << line;
  EXPECT_NE(line.find("gridgaze::ServiceStatus"), std::string::npos) << line;
  EXPECT_NE(line.find("gridgaze/team1/robot2"), std::string::npos) << line;
  EXPECT_NE(line.find("reliable"), std::string::npos) << line;
  EXPECT_NE(line.find("transient-local"), std::string::npos) << line;
  EXPECT_NE(line.find("keep-last(1)"), std::string::npos) << line;
  EXPECT_NE(line.find("lease=1s"), std::string::npos) << line;
  EXPECT_NE(line.find("gridgaze/team1/robot2/mapper"), std::string::npos) << line;
  EXPECT_EQ(out.find("gridgaze/gaze_command"), std::string::npos)
      << "team 2's topic shows up in team 1's list:\n"
      << out;
}

TEST(Inspect, EchoPrintsSamplesAsJsonLines) {
  Participant robot({.domain = kInspectEcho, .id = {1, 2}, .service = "mapper"});
  auto writer = makeWriter<TopicId::Status>(robot);
  writer.write(*status({1, 2}));
  // Latest-state: the tool, joining late, still gets the sample.
  Child inspect({inspectPath(), "--domain", std::to_string(kInspectEcho), "--team", "1", "echo",
                 "gridgaze/status", "--count", "1", "--seconds", "10"});
  const auto line = inspect.readLine(15s);
  ASSERT_TRUE(line.has_value());
  EXPECT_EQ(line->front(), '{');
  EXPECT_EQ(line->back(), '}');
  EXPECT_NE(line->find("\"topic\":\"gridgaze/status\""), std::string::npos) << *line;
  EXPECT_NE(line->find("\"service\":\"mapper\""), std::string::npos) << *line;
  EXPECT_NE(line->find("\"cycles\":42"), std::string::npos) << *line;
  EXPECT_NE(line->find("\"robot\":2"), std::string::npos) << *line;
  const auto exit = inspect.wait(10s);
  ASSERT_TRUE(exit.has_value());
  EXPECT_TRUE(WIFEXITED(*exit) && WEXITSTATUS(*exit) == 0);
}

// The row of `robot` ("robot 2") in a table of `out`, split into its numbers.
std::vector<double> rowOf(const std::string& out, const std::string& robot) {
  const std::string line = lineWith(out, robot + " ");
  std::istringstream in(line.substr(std::min(line.size(), robot.size())));
  std::vector<double> numbers;
  for (double v = 0.0; in >> v;) {
    numbers.push_back(v);
  }
  return numbers;
}

Sample<gridgaze_RobotState> state(RobotId who) {
  Sample<gridgaze_RobotState> s;
  s->team = who.team;
  s->robot = who.robot;
  return s;
}

// Writes robot_state of robot `who` every `period` for `duration` from a thread of its own.
std::thread paced(Writer<gridgaze_RobotState>& writer, RobotId who,
                  std::chrono::milliseconds period, std::chrono::milliseconds duration) {
  return std::thread([&writer, who, period, duration] {
    const auto start = std::chrono::steady_clock::now();
    for (auto next = start; next < start + duration; next += period) {
      // Pacing a writer, not waiting for an event: the rate is what the test measures.
      std::this_thread::sleep_until(next);
      writer.write(*state(who));
    }
  });
}

TEST(Inspect, HzMeasuresEachRobotsRateAndPeriod) {
  Participant two({.domain = kInspectHz, .id = {1, 2}, .service = "world"});
  Participant three({.domain = kInspectHz, .id = {1, 3}, .service = "world"});
  auto fast = makeWriter<TopicId::RobotState>(two);
  auto slow = makeWriter<TopicId::RobotState>(three);
  Child inspect({inspectPath(), "--domain", std::to_string(kInspectHz), "--team", "1", "hz",
                 "robot_state", "--seconds", "4"});
  ASSERT_TRUE(fast.waitForReaders(1, 10s));
  ASSERT_TRUE(slow.waitForReaders(1, 10s));
  // 40 Hz (25 ms) and 10 Hz (100 ms) for 2.5 s: about 100 and 25 samples.
  std::thread a = paced(fast, {1, 2}, 25ms, 2500ms);
  std::thread b = paced(slow, {1, 3}, 100ms, 2500ms);
  a.join();
  b.join();
  const std::string out = inspect.readAll(20s);
  const auto exit = inspect.wait(5s);
  ASSERT_TRUE(exit.has_value());
  EXPECT_TRUE(WIFEXITED(*exit) && WEXITSTATUS(*exit) == 0) << out;
  // rate Hz, mean ms, min ms, max ms, std ms, window.
  const std::vector<double> r2 = rowOf(out, "robot 2");
  const std::vector<double> r3 = rowOf(out, "robot 3");
  ASSERT_EQ(r2.size(), 6U) << out;
  ASSERT_EQ(r3.size(), 6U) << out;
  // A loaded machine delays single samples (max, std), not the pace over 2.5 s (mean).
  EXPECT_NEAR(r2[1], 25.0, 5.0) << out;
  EXPECT_NEAR(r3[1], 100.0, 15.0) << out;
  EXPECT_NEAR(r2[0], 1000.0 / r2[1], 0.05 * r2[0]) << out;
  EXPECT_LE(r2[2], r2[1]) << out;
  EXPECT_GE(r2[3], r2[1]) << out;
  EXPECT_GT(r2[5], 80.0) << out;
  EXPECT_GT(r3[5], 18.0) << out;
  EXPECT_LT(r3[5], 26.0) << out;
}

TEST(Inspect, DelayIsSourceTimestampToArrival) {
  Participant robot({.domain = kInspectDelay, .id = {1, 2}, .service = "world"});
  auto writer = makeWriter<TopicId::RobotState>(robot);
  Child inspect({inspectPath(), "--domain", std::to_string(kInspectDelay), "--team", "1", "delay",
                 "robot_state", "--seconds", "3"});
  ASSERT_TRUE(writer.waitForReaders(1, 10s));
  // Each sample claims to have been written 500 ms ago (dds_write_ts): the delay is 500 ms plus
  // loopback delivery, well under 50 ms even on a loaded machine. Best effort: the reader drops
  // what comes before it has discovered the writer (which may be after the writer matched it),
  // hence a sample every 100 ms for 1.5 s rather than one burst.
  for (int k = 0; k < 15; ++k) {
    ASSERT_EQ(dds_write_ts(writer.handle(), &*state({1, 2}), dds_time() - DDS_MSECS(500)),
              DDS_RETCODE_OK);
    std::this_thread::sleep_for(100ms);  // pacing the writer, not synchronisation
  }
  const std::string out = inspect.readAll(20s);
  const auto exit = inspect.wait(5s);
  ASSERT_TRUE(exit.has_value());
  EXPECT_TRUE(WIFEXITED(*exit) && WEXITSTATUS(*exit) == 0) << out;
  // mean, min, p50, p99, max (ms), samples.
  const std::vector<double> r2 = rowOf(out, "robot 2");
  ASSERT_EQ(r2.size(), 6U) << out;
  EXPECT_GE(r2[1], 500.0) << out;
  EXPECT_LT(r2[4], 550.0) << out;
  EXPECT_LE(r2[1], r2[2]) << out;
  EXPECT_LE(r2[2], r2[3]) << out;
  EXPECT_GE(r2[5], 5.0) << out;
  EXPECT_LE(r2[5], 15.0) << out;
}

TEST(Inspect, RatesCountEachSampleForTheRobotWhoseWriterSentIt) {
  Participant two({.domain = kInspectRates, .id = {1, 2}, .service = "mapper"});
  Participant three({.domain = kInspectRates, .id = {1, 3}, .service = "mapper"});
  auto status2 = makeWriter<TopicId::Status>(two);
  auto status3 = makeWriter<TopicId::Status>(three);
  Child inspect({inspectPath(), "--domain", std::to_string(kInspectRates), "--team", "1", "rates",
                 "--seconds", "3", "--robots", "3"});
  ASSERT_TRUE(status2.waitForReaders(1, 10s));
  ASSERT_TRUE(status3.waitForReaders(1, 10s));
  // Robot 2 sends 40 samples, robot 3 20 of the same size, 20 ms apart: reliable, but a writer
  // keeps the newest sample of an instance only (keep last 1), so a burst would leave it free to
  // drop all but the last.
  for (int k = 0; k < 40; ++k) {
    status2.write(*status({1, 2}));
    if (k % 2 == 0) {
      status3.write(*status({1, 3}));
    }
    std::this_thread::sleep_for(20ms);  // pacing the writers, not synchronisation
  }
  const std::string out = inspect.readAll(20s);
  ASSERT_TRUE(inspect.wait(5s).has_value());
  // samples/s, bytes/s, B/sample, robot1, robot2, robot3 (B/s).
  const std::vector<double> row = rowOf(out, "gridgaze/status");
  ASSERT_EQ(row.size(), 6U) << out;
  EXPECT_GT(row[1], 0.0) << out;
  EXPECT_EQ(row[3], 0.0) << out;
  // Twice robot 3's traffic, within two samples (row[2] bytes each, over the 3 s): a keep-last-1
  // writer may replace a sample before a slow (sanitizer) reader took it, which is the writer's
  // QoS, not a miscount (a fresh-clone sanitizer run lost one of robot 2's 40).
  EXPECT_NEAR(row[4], 2.0 * row[5], 2.0 * row[2] / 3.0 + 2.0) << out;
  EXPECT_NEAR(row[4] + row[5], row[1], 2.0) << out;
  EXPECT_EQ(rowOf(out, "gridgaze/robot_state").at(1), 0.0) << out;
}

TEST(Inspect, ListShowsWritersAndReadersWhoseQosDoNotMatch) {
  Participant robot({.domain = kInspectQos, .id = {1, 2}, .service = "world"});
  Participant mapper({.domain = kInspectQos, .id = {1, 2}, .service = "mapper"});
  auto writer = makeWriter<TopicId::Percepts>(robot);  // sensor-data: best effort
  ReaderOptions reliable;
  reliable.qos = QosPreset::LockstepSensorData;  // asks reliable
  auto reader = makeReader<TopicId::Percepts>(mapper, reliable);
  auto matching = makeReader<TopicId::RobotState>(mapper);  // no writer: nothing to report
  Child inspect({inspectPath(), "--domain", std::to_string(kInspectQos), "--team", "1", "list",
                 "--seconds", "1.5"});
  const std::string out = inspect.readAll(15s);
  ASSERT_TRUE(inspect.wait(5s).has_value());
  const std::string line = lineWith(out, "reliability: reader asks reliable");
  ASSERT_FALSE(line.empty()) << out;
  EXPECT_NE(line.find("gridgaze/percepts"), std::string::npos) << line;
  EXPECT_NE(line.find("gridgaze/team1/robot2/world -> gridgaze/team1/robot2/mapper"),
            std::string::npos)
      << line;
  EXPECT_EQ(writer.matchedReaders(), 0U) << "DDS itself matched them";
  EXPECT_EQ(lineWith(out, "robot_state:").find("incompatible"), std::string::npos) << out;
}

TEST(Inspect, ListResolvesOtherProgramsTypesByTypeDiscovery) {
  Participant robot({.domain = kInspectTypes, .id = {1, 2}, .service = "telemetry"});
  // Another vendor's program publishing in the robot's partition, with a type of its own.
  const dds_entity_t topic = dds_create_topic(robot.handle(), &othervendor_Telemetry_desc,
                                              "othervendor/telemetry", nullptr, nullptr);
  ASSERT_GT(topic, 0);
  const dds_entity_t writer =
      dds_create_writer(robot.publisher(robotPartition(1, 2)), topic, nullptr, nullptr);
  ASSERT_GT(writer, 0);
  Child inspect({inspectPath(), "--domain", std::to_string(kInspectTypes), "--team", "1", "list",
                 "--seconds", "2"});
  const std::string out = inspect.readAll(20s);
  ASSERT_TRUE(inspect.wait(5s).has_value());
  const std::string line = lineWith(out, "type of another program: othervendor::Telemetry");
  ASSERT_FALSE(line.empty()) << out;
  // struct { long unit; long channel; double value; }: 4 + 4 + 8 = 16 bytes, keys unit, channel.
  EXPECT_NE(line.find("resolved by type lookup: 16-byte sample, 2 key(s): unit, channel"),
            std::string::npos)
      << line;
  EXPECT_EQ(lineWith(out, "type of another program: gridgaze::"), "") << out;
}

}  // namespace
}  // namespace gridgaze::dds::test
