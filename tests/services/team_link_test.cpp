// TeamShareReceiver in one process over DDS on loopback: a share counts only when its writer sits
// in the partition of the robot it names (issue "Reliability and security": a robot may publish
// only its own team share). Real shares of a real ObstacleGridMap, encoded as the mapper does.
#include "service/team_link.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <functional>

#include "dds/waitset.hpp"
#include "grid/field_geometry.hpp"

namespace {

namespace gdds = gridgaze::dds;
using gridgaze::service::StatusReporter;
using gridgaze::service::TeamShareReceiver;
using gridgaze::service::toDds;
using namespace std::chrono_literals;

const grid::GridMapBase& carpet() {
  static const grid::GridMapBase geometry = grid::FieldGeometry().carpetGrid(0.05);
  return geometry;
}

// A share naming robot `named`: an obstacle at (1, 1) with free space around it.
gdds::Sample<gridgaze_TeamShare> shareNaming(std::uint16_t named, double time) {
  grid::ObstacleGridMap map(carpet());
  const grid::CellIndex obstacle = map.worldToCell({1.0, 1.0});
  for (int dy = -8; dy <= 8; ++dy) {
    for (int dx = -8; dx <= 8; ++dx) {
      map.cell(obstacle.x() + dx, obstacle.y() + dy).setValue(0.1F);
    }
  }
  map.cell(obstacle).setValue(0.95F);
  team::ShareEncoder encoder(team::ShareEncoding::Levels11Zstd, 3);
  team::ShareSender sender;
  sender.team = 1;
  sender.robot = named;
  sender.sourceTime = time;
  sender.pose = {0.5, 0.5, 0.0};
  sender.localizationReliability = 0.9;
  return toDds(encoder.encode(map, 4, sender));
}

// ctest runs each test as its own process, side by side: each test has its own domain.
template <dds_domainid_t Domain>
class TeamLinkTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string uri =
        "file://" + std::string(GRIDGAZE_CONFIG_DIR) + "/cyclonedds-loopback.xml";
    setenv("CYCLONEDDS_URI", uri.c_str(), 1);
  }

  gdds::Participant robot1{{.domain = Domain, .id = {1, 1}, .service = "mapper"}};
  gdds::Participant robot2{{.domain = Domain, .id = {1, 2}, .service = "mapper"}};
  gdds::Participant robot3{{.domain = Domain, .id = {1, 3}, .service = "mapper"}};
  StatusReporter status{robot1, "mapper"};
  grid::DynamicMapObjectList list;
  TeamShareReceiver receiver{robot1, settings(), carpet()};

  static team::FusionSettings settings() {
    team::FusionSettings s;
    s.team = 1;
    s.robot = 1;
    return s;
  }

  // Takes shares (bounded wait on the reader's data) until `done`; returns the shares fused.
  int takeUntil(const std::function<bool()>& done, std::chrono::seconds timeout = 5s) {
    gdds::WaitSet waitset(robot1);
    waitset.attach(receiver.condition(), 1);
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    int fused = 0;
    while (!done()) {
      const auto now = std::chrono::steady_clock::now();
      if (now >= deadline) {
        break;
      }
      (void)waitset.wait(deadline - now);
      fused += receiver.take(1.0, list, status);
    }
    return fused;
  }
  std::uint64_t rejected(const std::string& reason) const {
    const auto it = status.rejections().find(reason);
    return it == status.rejections().end() ? 0 : it->second;
  }
};

using TeamLinkImpostor = TeamLinkTest<70>;
using TeamLinkOwnShare = TeamLinkTest<71>;
using TeamLinkDispose = TeamLinkTest<72>;

TEST_F(TeamLinkImpostor, AShareNamingAnotherRobotThanItsWritersPartitionIsRefused) {
  auto genuine = gdds::makeWriter<gdds::TopicId::TeamShare>(robot2);
  auto impostor = gdds::makeWriter<gdds::TopicId::TeamShare>(robot3);
  // A partition the team-wide wildcard matches but that is no robot's: "robot02".
  gdds::Writer<gridgaze_TeamShare> misspelt(
      robot3, {"gridgaze/team_share", "gridgaze/team1/robot02", gdds::QosPreset::LatestState});
  ASSERT_TRUE(genuine.waitForReaders(1, 5s));
  ASSERT_TRUE(impostor.waitForReaders(1, 5s));
  ASSERT_TRUE(misspelt.waitForReaders(1, 5s));

  // Robot 3 names robot 2 (a teammate) and robot 1 (the receiver itself); one at a time, as
  // each replaces the last of its instance in the reader's keep-last-1 history.
  impostor.write(*shareNaming(2, 0.9));
  EXPECT_EQ(takeUntil([&] { return rejected("team_share_impostor") >= 1; }), 0);
  impostor.write(*shareNaming(1, 0.9));
  EXPECT_EQ(takeUntil([&] { return rejected("team_share_impostor") >= 2; }), 0);
  misspelt.write(*shareNaming(3, 0.9));
  EXPECT_EQ(takeUntil([&] { return rejected("team_share_impostor") >= 3; }), 0);
  EXPECT_EQ(rejected("team_share_impostor"), 3U);
  // Nothing of theirs reached the map objects or the fusion.
  EXPECT_TRUE(list.empty());
  EXPECT_TRUE(receiver.fusion().teammates().empty());
  EXPECT_EQ(receiver.teammatesAlive(), 0);

  // The control: robot 2's own writer, the same share, is fused.
  genuine.write(*shareNaming(2, 0.95));
  EXPECT_EQ(takeUntil([&] { return !receiver.fusion().teammates().empty(); }), 1);
  ASSERT_EQ(receiver.fusion().teammates().size(), 1U);
  EXPECT_EQ(receiver.fusion().teammates()[0].robot, 2U);
  EXPECT_TRUE(receiver.fusion().teammates()[0].hasGrid);
  EXPECT_FALSE(list.empty());
  EXPECT_EQ(receiver.teammatesAlive(), 1);
  EXPECT_EQ(status.rejectedCount(), 3U);
  EXPECT_EQ(status.receivedCount(), 4U);
}

TEST_F(TeamLinkOwnShare, TheRobotsOwnShareIsNeitherFusedNorCounted) {
  auto own = gdds::makeWriter<gdds::TopicId::TeamShare>(robot1);
  auto mate = gdds::makeWriter<gdds::TopicId::TeamShare>(robot2);
  ASSERT_TRUE(own.waitForReaders(1, 5s));
  ASSERT_TRUE(mate.waitForReaders(1, 5s));
  own.write(*shareNaming(1, 0.9));
  mate.write(*shareNaming(2, 0.9));
  EXPECT_EQ(takeUntil([&] { return receiver.fusion().teammates().size() == 1; }), 1);
  EXPECT_EQ(receiver.fusion().teammates()[0].robot, 2U);
  EXPECT_EQ(status.receivedCount(), 1U);  // only the teammate's
  EXPECT_EQ(status.rejectedCount(), 0U);
}

// A teammate counts as gone when its own writer ends its instance; another robot's writer
// disposing of that instance changes nothing.
TEST_F(TeamLinkDispose, OnlyTheTeammatesOwnWriterEndsItsPresence) {
  auto genuine = gdds::makeWriter<gdds::TopicId::TeamShare>(robot2);
  auto impostor = gdds::makeWriter<gdds::TopicId::TeamShare>(robot3);
  ASSERT_TRUE(genuine.waitForReaders(1, 5s));
  ASSERT_TRUE(impostor.waitForReaders(1, 5s));
  genuine.write(*shareNaming(2, 0.9));
  EXPECT_EQ(takeUntil([&] { return receiver.teammatesAlive() == 1; }), 1);

  impostor.dispose(*shareNaming(2, 0.9));
  gdds::WaitSet waitset(robot1);
  waitset.attach(receiver.condition(), 1);
  ASSERT_FALSE(waitset.wait(5s).empty()) << "the dispose never arrived";
  EXPECT_EQ(receiver.take(1.0, list, status), 0);
  EXPECT_EQ(receiver.teammatesAlive(), 1);
  EXPECT_EQ(receiver.livelinessLosses(), 0U);

  // The control: robot 2's writer shares again (the instance lives again), then ends it.
  genuine.write(*shareNaming(2, 0.95));
  EXPECT_EQ(takeUntil([&] { return status.receivedCount() >= 2; }), 1);
  genuine.dispose(*shareNaming(2, 0.95));
  takeUntil([&] { return receiver.livelinessLosses() == 1; });
  EXPECT_EQ(receiver.livelinessLosses(), 1U);
  EXPECT_EQ(receiver.teammatesAlive(), 0);
}

// The gaze's teammate settings come from the mapper's YAML (gaze_main.cpp, --mapping-config),
// in the thesis' units: ms and mm.
TEST(TeamLinkParameters, TeammateKeysOfTheMappingYamlReachTheFusionSettings) {
  char path[] = "/tmp/gridgaze-mapping-XXXXXX";
  const int fd = mkstemp(path);
  ASSERT_GE(fd, 0);
  const std::string text = "mapping:\n  max-teammodel-age: 1500\n  teammate-diameter: 300\n";
  ASSERT_EQ(write(fd, text.data(), text.size()), static_cast<ssize_t>(text.size()));
  close(fd);
  grid::MappingParameters mapping;
  gridgaze::service::loadMappingParameters(mapping, path);
  unlink(path);
  const team::FusionSettings s = team::FusionSettings::from(team::TeamParameters{}, mapping, 1, 2);
  EXPECT_DOUBLE_EQ(s.maxTeammodelAge, 1.5);
  EXPECT_DOUBLE_EQ(s.teammateDiameter, 0.3);
  EXPECT_EQ(s.robot, 2U);
  // And the file the services ship with: 3000 ms, 400 mm.
  grid::MappingParameters shipped;
  gridgaze::service::loadMappingParameters(shipped,
                                           std::string(GRIDGAZE_CONFIG_DIR) + "/mapping.yaml");
  EXPECT_DOUBLE_EQ(shipped.maxTeammodelAge, 3.0);
  EXPECT_DOUBLE_EQ(shipped.teammateDiameter, 0.4);
}

}  // namespace
