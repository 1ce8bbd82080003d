// gridgaze-inspect, run as a child process against writers of this test: `list` shows our
// topics with type name, partition and QoS from DDS discovery, only of the asked team; `echo`
// prints samples as JSON lines.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include "dds/reader.hpp"
#include "dds/writer.hpp"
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

}  // namespace
}  // namespace gridgaze::dds::test
