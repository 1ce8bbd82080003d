// Partitions keep teams and robots apart: a reader never matches (so never receives) another
// team's or robot's writer, while its own team's or robot's samples arrive.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "dds/convert.hpp"
#include "dds/reader.hpp"
#include "dds/writer.hpp"
#include "support.hpp"

namespace gridgaze::dds::test {
namespace {

gridgaze_RobotState state(RobotId who, double time) {
  gridgaze_RobotState s{};
  s.team = who.team;
  s.robot = who.robot;
  s.source_time = time;
  s.localization_reliability = 1.0;
  return s;
}

Sample<gridgaze_TeamShare> share(RobotId who) {
  Sample<gridgaze_TeamShare> s;
  s->version = gridgaze_TEAM_SHARE_VERSION;
  s->team = who.team;
  s->robot = who.robot;
  return s;
}

TEST(Isolation, TwoTeamsOnOneDomainNeverMix) {
  // Robot 1 of team 1 and robot 1 of team 2: same robot number, same topics, same domain.
  Participant team1Robot({.domain = kIsolationTeams, .id = {1, 1}, .service = "mapper"});
  Participant team1Source({.domain = kIsolationTeams, .id = {1, 1}, .service = "world"});
  Participant team2Source({.domain = kIsolationTeams, .id = {2, 1}, .service = "world"});
  Participant team1Mate({.domain = kIsolationTeams, .id = {1, 2}, .service = "mapper"});
  Participant team2Mate({.domain = kIsolationTeams, .id = {2, 2}, .service = "mapper"});

  auto states = makeReader<TopicId::RobotState>(team1Robot);
  auto shares = makeReader<TopicId::TeamShare>(team1Robot);
  auto team2State = makeWriter<TopicId::RobotState>(team2Source);
  auto team1State = makeWriter<TopicId::RobotState>(team1Source);
  auto team2Share = makeWriter<TopicId::TeamShare>(team2Mate);
  auto team1Share = makeWriter<TopicId::TeamShare>(team1Mate);

  ASSERT_TRUE(states.waitForWriters(1, 5s));
  ASSERT_TRUE(shares.waitForWriters(1, 5s));
  // Team 2 writes first: were it delivered, it would arrive before team 1's sample.
  team2State.write(state({2, 1}, 2.0));
  team2Share.write(*share({2, 2}));
  team1State.write(state({1, 1}, 1.0));
  team1Share.write(*share({1, 2}));

  const auto gotStates = takeWithin(team1Robot, states, 1, 5s);
  ASSERT_EQ(gotStates.size(), 1U);
  EXPECT_EQ(gotStates[0].sample->team, 1U);
  EXPECT_EQ(gotStates[0].sample->source_time, 1.0);
  const auto gotShares = takeWithin(team1Robot, shares, 1, 5s);
  ASSERT_EQ(gotShares.size(), 1U);
  EXPECT_EQ(gotShares[0].sample->team, 1U);
  EXPECT_EQ(gotShares[0].sample->robot, 2U);

  // Isolation is by matching, not by filtering: team 2's writers have no reader at all here.
  EXPECT_EQ(states.matchedWriters(), 1U);
  EXPECT_EQ(shares.matchedWriters(), 1U);
  EXPECT_EQ(team2State.matchedReaders(), 0U);
  EXPECT_EQ(team2Share.matchedReaders(), 0U);
  EXPECT_EQ(states.foreignSamples(), 0U);
  EXPECT_EQ(shares.foreignSamples(), 0U);
}

TEST(Isolation, InternalTopicsOfARobotStayWithThatRobot) {
  Participant robot1({.domain = kIsolationRobots, .id = {1, 1}, .service = "gaze"});
  Participant robot2({.domain = kIsolationRobots, .id = {1, 2}, .service = "mapper"});
  Participant robot1Mapper({.domain = kIsolationRobots, .id = {1, 1}, .service = "mapper"});
  auto maps = makeReader<TopicId::ObstacleMap>(robot1);
  auto otherRobot = makeWriter<TopicId::ObstacleMap>(robot2);
  auto ownRobot = makeWriter<TopicId::ObstacleMap>(robot1Mapper);
  ASSERT_TRUE(maps.waitForWriters(1, 5s));

  const grid::GridMapBase geometry = grid::GridMapBase::covering({0, 0}, {1, 1}, 0.5);
  const std::vector<float> cells(4, 0.5F);
  otherRobot.write(*toDds(gridgaze_GRID_OBSTACLE, geometry, cells, 2.0, {1, 2}));
  ownRobot.write(*toDds(gridgaze_GRID_OBSTACLE, geometry, cells, 1.0, {1, 1}));
  const auto got = takeWithin(robot1, maps, 1, 5s);
  ASSERT_EQ(got.size(), 1U);
  EXPECT_EQ(got[0].sample->robot, 1U);
  EXPECT_EQ(maps.matchedWriters(), 1U);
  EXPECT_EQ(otherRobot.matchedReaders(), 0U);
}

TEST(Isolation, KeyCheckDropsASampleOfAnotherRobotWrittenIntoOurPartition) {
  // A misconfigured writer: it sits in robot 1's partition but writes robot 2's key.
  Participant participant({.domain = kKeyCheck, .id = {1, 1}, .service = "mapper"});
  auto reader = makeReader<TopicId::RobotState>(participant);
  auto writer = makeWriter<TopicId::RobotState>(participant);
  ASSERT_TRUE(writer.waitForReaders(1, 5s));
  writer.write(state({1, 2}, 2.0));
  writer.write(state({3, 1}, 3.0));
  writer.write(state({1, 1}, 1.0));
  const auto got = takeWithin(participant, reader, 1, 5s);
  ASSERT_EQ(got.size(), 1U);
  EXPECT_EQ(got[0].sample->source_time, 1.0);
  EXPECT_EQ(reader.foreignSamples(), 2U);
}

TEST(Isolation, ATeamWideReaderSeesEveryRobotOfItsTeamAndNoOther) {
  Participant monitor({.domain = kTeamWide, .id = {1, 0}, .service = "monitor"});
  Participant r1({.domain = kTeamWide, .id = {1, 1}, .service = "mapper"});
  Participant r2({.domain = kTeamWide, .id = {1, 2}, .service = "mapper"});
  Participant other({.domain = kTeamWide, .id = {2, 1}, .service = "mapper"});
  auto reader = makeTeamReader<TopicId::RobotState>(monitor);
  EXPECT_EQ(reader.endpoint().partition, "gridgaze/team1/robot*");
  auto w1 = makeWriter<TopicId::RobotState>(r1);
  auto w2 = makeWriter<TopicId::RobotState>(r2);
  auto wOther = makeWriter<TopicId::RobotState>(other);
  ASSERT_TRUE(reader.waitForWriters(2, 5s));
  wOther.write(state({2, 1}, 9.0));
  w1.write(state({1, 1}, 1.0));
  w2.write(state({1, 2}, 2.0));
  const auto got = takeWithin(monitor, reader, 2, 5s);
  std::set<std::uint16_t> robots;
  for (const auto& r : got) {
    EXPECT_EQ(r.sample->team, 1U);
    robots.insert(r.sample->robot);
  }
  EXPECT_EQ(robots, (std::set<std::uint16_t>{1, 2}));
  EXPECT_EQ(reader.matchedWriters(), 2U);
  EXPECT_EQ(wOther.matchedReaders(), 0U);
}

// What a share's receiver checks its sender against (service::TeamShareReceiver): the
// partitions the writer declared, found from the sample's publication handle, for a remote
// writer and for the reader's own participant's.
TEST(Isolation, AReaderKnowsThePartitionOfTheWriterOfEachSample) {
  Participant robot1({.domain = kWriterPartitions, .id = {1, 1}, .service = "mapper"});
  Participant robot2({.domain = kWriterPartitions, .id = {1, 2}, .service = "mapper"});
  auto shares = makeReader<TopicId::TeamShare>(robot1);
  auto own = makeWriter<TopicId::TeamShare>(robot1);
  auto mate = makeWriter<TopicId::TeamShare>(robot2);
  ASSERT_TRUE(shares.waitForWriters(2, 5s));
  own.write(*share({1, 1}));
  mate.write(*share({1, 3}));  // robot 2's writer, a share that claims to be robot 3's
  const auto got = takeWithin(robot1, shares, 2, 5s);
  ASSERT_EQ(got.size(), 2U);
  std::map<std::uint16_t, std::vector<std::string>> partitionOf;
  for (const auto& r : got) {
    const auto partitions = shares.writerPartitions(r.info.publication_handle);
    ASSERT_TRUE(partitions.has_value());
    partitionOf[r.sample->robot] = *partitions;
  }
  EXPECT_EQ(partitionOf[1], std::vector<std::string>{"gridgaze/team1/robot1"});
  EXPECT_EQ(partitionOf[3], std::vector<std::string>{"gridgaze/team1/robot2"});
  EXPECT_FALSE(shares.writerPartitions(0).has_value());
}

}  // namespace
}  // namespace gridgaze::dds::test
