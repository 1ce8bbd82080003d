// decodeCdr, bag topic names and OfflineReplay on bad bags (issue 21): CDR bytes as a bag holds
// them decode to the struct they were written from; bytes that are not such a sample are refused
// with a reason; a bag of foreign topics or corrupt samples is listed and skipped, never a crash.
#include "bag/cdr.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <vector>

#include "bag/bag_file.hpp"
#include "bag/bag_topics.hpp"
#include "bag/offline_replay.hpp"
#include "dds/ddsi/ddsi_cdrstream.h"

namespace gridgaze::bag {
namespace {

namespace gdds = gridgaze::dds;

// A sample's CDR as Cyclone writes it (little endian here), with the encapsulation header
// 0x00 0x01 0x00 0x00 that serdata carries and rosbag2 stores.
template <gdds::IdlType T>
std::vector<std::uint8_t> encode(const T& sample) {
  dds_ostream_t os;
  dds_ostream_init(&os, 0, 1);
  dds_stream_write(&os, reinterpret_cast<const char*>(&sample),
                   gdds::DdsType<T>::descriptor().m_ops);
  std::vector<std::uint8_t> bytes(4 + os.m_index, 0);
  bytes[1] = 0x01;
  std::memcpy(bytes.data() + 4, os.m_buffer, os.m_index);
  dds_ostream_fini(&os);
  return bytes;
}

BagTopic named(const std::string& name, const std::string& type) {
  BagTopic topic;
  topic.name = name;
  topic.type = type;
  return topic;
}

OfflineReplayOptions robot1() {
  OfflineReplayOptions options;
  options.team = 1;
  options.robot = 1;
  return options;
}

TEST(Cdr, DecodesARobotStateAtItsHandComputedOffsets) {
  gridgaze_RobotState state{};
  state.team = 1;
  state.robot = 2;
  state.source_time = 0.5;
  state.pose.x = 1.25;
  const std::vector<std::uint8_t> bytes = encode(state);
  // Payload: team u16 @0, robot u16 @2, 4 bytes padding, source_time f64 @8, pose x @16, y @24,
  // theta @32, covariance 9 x f64 @40..112, reliability f64 @112, two booleans @120 and @121:
  // 122 bytes, 126 with the header. 0.5 = 0x3FE0000000000000, little endian at 4 + 8.
  ASSERT_EQ(bytes.size(), 126U);
  EXPECT_EQ(bytes[4], 1);
  EXPECT_EQ(bytes[6], 2);
  EXPECT_EQ(bytes[4 + 8 + 6], 0xE0);
  EXPECT_EQ(bytes[4 + 8 + 7], 0x3F);
  gdds::Sample<gridgaze_RobotState> decoded;
  ASSERT_FALSE(decodeCdr(bytes, decoded));
  EXPECT_EQ(decoded->team, 1);
  EXPECT_EQ(decoded->robot, 2);
  EXPECT_EQ(decoded->source_time, 0.5);
  EXPECT_EQ(decoded->pose.x, 1.25);

  // Big endian (0x00 0x00): the same sample with every field byte-swapped.
  std::vector<std::uint8_t> big = bytes;
  big[1] = 0x00;
  std::swap(big[4], big[5]);
  std::swap(big[6], big[7]);
  for (std::size_t f = 4 + 8; f + 8 <= 4 + 120; f += 8) {
    std::reverse(big.begin() + static_cast<std::ptrdiff_t>(f),
                 big.begin() + static_cast<std::ptrdiff_t>(f + 8));
  }
  ASSERT_FALSE(decodeCdr(big, decoded));
  EXPECT_EQ(decoded->robot, 2);
  EXPECT_EQ(decoded->source_time, 0.5);
  EXPECT_EQ(decoded->pose.x, 1.25);
}

TEST(Cdr, RefusesBytesThatAreNotTheSample) {
  gridgaze_RobotState state{};
  const std::vector<std::uint8_t> bytes = encode(state);
  gdds::Sample<gridgaze_RobotState> decoded;
  // Shorter than the header; an XCDR2 header (0x00 0x07); one byte short of the 122.
  EXPECT_TRUE(decodeCdr(std::vector<std::uint8_t>{0x00, 0x01}, decoded));
  std::vector<std::uint8_t> xcdr2 = bytes;
  xcdr2[1] = 0x07;
  const auto refused = decodeCdr(xcdr2, decoded);
  ASSERT_TRUE(refused);
  EXPECT_NE(refused->find("not classic CDR"), std::string::npos);
  const std::vector<std::uint8_t> cut(bytes.begin(), bytes.end() - 1);
  const auto shortened = decodeCdr(cut, decoded);
  ASSERT_TRUE(shortened);
  EXPECT_NE(shortened->find("does not deserialise as gridgaze::RobotState"), std::string::npos)
      << *shortened;
}

TEST(Cdr, RefusesASequenceLongerThanItsBytes) {
  gdds::Sample<gridgaze_Grid> grid;
  grid->team = 1;
  grid->robot = 1;
  grid->width = 3;
  grid->height = 1;
  const std::uint8_t cells[] = {7, 8, 9};
  gdds::assignSequence(grid->data, std::span<const std::uint8_t>(cells));
  std::vector<std::uint8_t> bytes = encode(*grid);
  // The last 7 bytes: the octet sequence's length 3 (u32, little endian) and its 3 octets.
  ASSERT_GE(bytes.size(), 7U);
  EXPECT_EQ(bytes[bytes.size() - 7], 3);
  EXPECT_EQ(bytes.back(), 9);
  gdds::Sample<gridgaze_Grid> decoded;
  ASSERT_FALSE(decodeCdr(bytes, decoded));
  ASSERT_EQ(decoded->data._length, 3U);
  EXPECT_EQ(decoded->data._buffer[2], 9);
  // Claim 1000 octets: the buffer has 3.
  bytes[bytes.size() - 7] = 0xE8;
  bytes[bytes.size() - 6] = 0x03;
  EXPECT_TRUE(decodeCdr(bytes, decoded));
}

TEST(BagTopics, NamesCarryTeamRobotAndTopic) {
  EXPECT_EQ(bagTopicName(gdds::TopicId::Percepts, {1, 2}), "/team1/robot2/gridgaze/percepts");
  const auto parsed = parseBagTopicName("/team3/robot12/gridgaze/team_share");
  ASSERT_TRUE(parsed);
  EXPECT_EQ(parsed->topic, gdds::TopicId::TeamShare);
  EXPECT_EQ(parsed->robot, (gdds::RobotId{3, 12}));
  EXPECT_FALSE(parseBagTopicName("/team1/robot02/gridgaze/ball"));  // not canonical
  EXPECT_FALSE(parseBagTopicName("/team1/robot2/gridgaze/nothing"));
  EXPECT_FALSE(parseBagTopicName("/chatter"));
}

TEST(OfflineReplay, ListsForeignTopicsAndSkipsCorruptSamples) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("gridgaze_bag_replay_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  {
    BagWriter writer(dir);
    const auto chatter = writer.addTopic(named("/chatter", "std_msgs/msg/String"));
    const auto wrongType =
        writer.addTopic(named("/team1/robot1/gridgaze/ball", "std_msgs/msg/String"));
    const auto states = writer.addTopic(
        named(bagTopicName(gdds::TopicId::RobotState, {1, 1}), "gridgaze::RobotState"));
    const std::vector<std::uint8_t> junk{0x00, 0x01, 0x00, 0x00, 0x01, 0x02};
    writer.write(chatter, 1, junk);
    writer.write(wrongType, 2, junk);
    writer.write(states, 3, junk);  // 2 payload bytes: no RobotState
    gridgaze_RobotState bad{};
    bad.team = 1;
    bad.robot = 1;
    bad.source_time = -1.0;  // decodes, then validate refuses a negative time
    writer.write(states, 4, encode(bad));
  }
  BagReader reader(dir);
  OfflineReplay replay(robot1());
  const OfflineReplayReport report = replay.run(reader);
  ASSERT_EQ(report.foreignTopics.size(), 2U);
  EXPECT_NE(report.foreignTopics[0].find("/chatter"), std::string::npos);
  EXPECT_EQ(report.undecodable, 1U);
  EXPECT_EQ(report.invalid, 1U);
  EXPECT_EQ(report.frames, 0U);
  ASSERT_FALSE(report.problems.empty());
  EXPECT_NE(report.problems[0].find("does not deserialise"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(OfflineReplay, RefusesAnUnknownOverride) {
  OfflineReplayOptions options = robot1();
  options.overrides = {{"no_such_key", "1"}};
  EXPECT_THROW(OfflineReplay{options}, std::invalid_argument);
}

}  // namespace
}  // namespace gridgaze::bag
