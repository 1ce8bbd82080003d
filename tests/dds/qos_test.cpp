// The QoS presets behave as their names promise: latest-state hands a late reader the last
// sample of each instance, commands keep a burst, sensor data keeps only the newest.
#include <gtest/gtest.h>

#include "dds/reader.hpp"
#include "dds/writer.hpp"
#include "support.hpp"

namespace gridgaze::dds::test {
namespace {

Sample<gridgaze_ServiceStatus> status(RobotId who, std::string_view service, std::uint64_t cycles) {
  Sample<gridgaze_ServiceStatus> s;
  s->team = who.team;
  s->robot = who.robot;
  assignString(s->service, service);
  s->cycles = cycles;
  return s;
}

TEST(LatestState, LateJoiningReaderGetsTheLastSampleOfEachInstance) {
  const RobotId robot{1, 4};
  Participant writerSide({.domain = kLatestState, .id = robot, .service = "writer"});
  auto writer = makeWriter<TopicId::Status>(writerSide);
  for (std::uint64_t i = 1; i <= 3; ++i) {
    writer.write(*status(robot, "mapper", i));
    writer.write(*status(robot, "gaze", 10 + i));
  }
  // The reader exists only after the writer went quiet.
  Participant readerSide({.domain = kLatestState, .id = robot, .service = "late"});
  auto reader = makeReader<TopicId::Status>(readerSide);
  const auto received = takeWithin(readerSide, reader, 2, 5s);
  ASSERT_EQ(received.size(), 2U);
  std::map<std::string, std::uint64_t> last;
  for (const auto& r : received) {
    ASSERT_TRUE(r.valid());
    last[std::string(stringOf(r.sample->service))] = r.sample->cycles;
  }
  EXPECT_EQ(last["mapper"], 3U);
  EXPECT_EQ(last["gaze"], 13U);
}

TEST(Commands, ABurstOfCommandsArrivesWholeAndInOrder) {
  const RobotId robot{1, 1};
  Participant participant({.domain = kCommands, .id = robot, .service = "test"});
  auto reader = makeReader<TopicId::ParamRequest>(participant);
  auto writer = makeWriter<TopicId::ParamRequest>(participant);
  ASSERT_TRUE(writer.waitForReaders(1, 5s));
  for (std::uint32_t i = 0; i < 10; ++i) {
    gridgaze_ParamRequest r{};
    r.team = robot.team;
    r.robot = robot.robot;
    r.request_id = i;
    assignString(r.service, "mapper");
    assignString(r.name, "max-age");
    writer.write(r);
  }
  const auto received = takeWithin(participant, reader, 10, 5s);
  ASSERT_EQ(received.size(), 10U);
  for (std::uint32_t i = 0; i < 10; ++i) {
    EXPECT_EQ(received[i].sample->request_id, i);
  }
}

TEST(SensorData, OnlyTheNewestSampleWaitsForASlowReader) {
  const RobotId robot{1, 1};
  Participant participant({.domain = kSensorData, .id = robot, .service = "test"});
  auto reader = makeReader<TopicId::RobotState>(participant);
  auto writer = makeWriter<TopicId::RobotState>(participant);
  ASSERT_TRUE(writer.waitForReaders(1, 5s));
  for (int i = 1; i <= 5; ++i) {
    gridgaze_RobotState s{};
    s.team = robot.team;
    s.robot = robot.robot;
    s.source_time = i;
    writer.write(s);
  }
  // Delivery to a reader of the same process happens within dds_write: all five went into a
  // history of depth 1, so only the fifth is left.
  const auto received = takeWithin(participant, reader, 1, 5s);
  ASSERT_EQ(received.size(), 1U);
  EXPECT_EQ(received[0].sample->source_time, 5.0);
}

TEST(Qos, PresetsSetReliabilityDurabilityHistoryAndLease) {
  auto expect = [](const Qos& qos, dds_reliability_kind_t reliability,
                   dds_durability_kind_t durability, std::int32_t depth, dds_duration_t lease) {
    dds_reliability_kind_t r{};
    dds_duration_t blocking = 0;
    ASSERT_TRUE(dds_qget_reliability(qos.get(), &r, &blocking));
    EXPECT_EQ(r, reliability);
    dds_durability_kind_t d{};
    ASSERT_TRUE(dds_qget_durability(qos.get(), &d));
    EXPECT_EQ(d, durability);
    dds_history_kind_t h{};
    std::int32_t n = 0;
    ASSERT_TRUE(dds_qget_history(qos.get(), &h, &n));
    EXPECT_EQ(h, DDS_HISTORY_KEEP_LAST);
    EXPECT_EQ(n, depth);
    dds_liveliness_kind_t l{};
    dds_duration_t duration = 0;
    ASSERT_TRUE(dds_qget_liveliness(qos.get(), &l, &duration));
    EXPECT_EQ(l, DDS_LIVELINESS_AUTOMATIC);
    EXPECT_EQ(duration, lease);
  };
  const dds_duration_t second = DDS_SECS(1);
  expect(writerQos(QosPreset::SensorData), DDS_RELIABILITY_BEST_EFFORT, DDS_DURABILITY_VOLATILE, 1,
         second);
  expect(writerQos(QosPreset::LatestState), DDS_RELIABILITY_RELIABLE,
         DDS_DURABILITY_TRANSIENT_LOCAL, 1, second);
  expect(writerQos(QosPreset::Commands), DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_VOLATILE,
         kCommandDepth, second);
  expect(writerQos(QosPreset::Setpoint), DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_VOLATILE, 1,
         second);
  expect(readerQos(QosPreset::Setpoint), DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_VOLATILE, 1,
         second);
  expect(writerQos(QosPreset::LockstepSensorData), DDS_RELIABILITY_RELIABLE,
         DDS_DURABILITY_VOLATILE, 1, second);
  expect(readerQos(QosPreset::LockstepSensorData), DDS_RELIABILITY_RELIABLE,
         DDS_DURABILITY_VOLATILE, 1, second);
  expect(readerQos(QosPreset::LatestState), DDS_RELIABILITY_RELIABLE,
         DDS_DURABILITY_TRANSIENT_LOCAL, 1, second);
  // tf2_ros' DynamicBroadcasterQoS / DynamicListenerQoS: reliable, volatile, keep last 100.
  expect(writerQos(QosPreset::Transforms), DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_VOLATILE, 100,
         second);
  expect(readerQos(QosPreset::Transforms), DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_VOLATILE, 100,
         second);
  expect(readerQos(QosPreset::SensorData, std::nullopt), DDS_RELIABILITY_BEST_EFFORT,
         DDS_DURABILITY_VOLATILE, 1, DDS_INFINITY);
}

}  // namespace
}  // namespace gridgaze::dds::test
