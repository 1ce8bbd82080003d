// TeamShareReader in one process over DDS on loopback, feeding a MappingStage as the mapper
// does: a share counts only when its writer sits in the partition of the robot it names (issue
// "Reliability and security": a robot may publish only its own team share). Real shares of a
// real ObstacleGridMap, encoded as the mapper does.
#include "service/team_link.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <functional>

#include "dds/waitset.hpp"
#include "grid/field_geometry.hpp"
#include "pipeline/mapping_stage.hpp"

namespace {

namespace gdds = gridgaze::dds;
using gridgaze::service::StatusReporter;
using gridgaze::service::TeamIntake;
using gridgaze::service::TeamShareReader;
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
  TeamShareReader reader{robot1};
  TeamIntake intake;
  pipeline::MappingStage stage{pipeline::MappingStageParameters{}, {1, 1}};
  double frameTime = 1.0;

  // One frame of the stage with what the reader took (shares are fused at the first frame after
  // their source time, and these are stamped before 1 s). Returns the shares fused.
  int step() {
    const std::uint64_t before = stage.sharesFused();
    grid::RobotState robot;
    robot.time = frameTime;
    frameTime += 1.0 / 30.0;
    robot.pose = {-2.0, 0.0, 0.0};
    robot.localizationReliability = 0.9;
    stage.step({robot, nullptr, std::nullopt, intake.shares, intake.lost});
    intake.clear();
    return static_cast<int>(stage.sharesFused() - before);
  }

  // Takes shares (bounded wait on the reader's data) until `done`; returns the shares fused.
  int takeUntil(const std::function<bool()>& done, std::chrono::seconds timeout = 5s) {
    gdds::WaitSet waitset(robot1);
    waitset.attach(reader.condition(), 1);
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    int fused = 0;
    while (!done()) {
      const auto now = std::chrono::steady_clock::now();
      if (now >= deadline) {
        break;
      }
      (void)waitset.wait(deadline - now);
      reader.take(intake, status);
      fused += step();
    }
    return fused;
  }
  std::size_t teammates() const { return stage.fusion()->teammates().size(); }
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
  EXPECT_TRUE(stage.dynamicObjects().empty());
  EXPECT_EQ(teammates(), 0U);
  EXPECT_EQ(stage.teammatesAlive(), 0);

  // The control: robot 2's own writer, the same share, is fused.
  genuine.write(*shareNaming(2, 0.95));
  EXPECT_EQ(takeUntil([&] { return teammates() > 0; }), 1);
  ASSERT_EQ(teammates(), 1U);
  EXPECT_EQ(stage.fusion()->teammates()[0].robot, 2U);
  EXPECT_TRUE(stage.fusion()->teammates()[0].hasGrid);
  EXPECT_FALSE(stage.dynamicObjects().empty());
  EXPECT_EQ(stage.teammatesAlive(), 1);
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
  EXPECT_EQ(takeUntil([&] { return teammates() == 1; }), 1);
  EXPECT_EQ(stage.fusion()->teammates()[0].robot, 2U);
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
  EXPECT_EQ(takeUntil([&] { return stage.teammatesAlive() == 1; }), 1);

  impostor.dispose(*shareNaming(2, 0.9));
  gdds::WaitSet waitset(robot1);
  waitset.attach(reader.condition(), 1);
  ASSERT_FALSE(waitset.wait(5s).empty()) << "the dispose never arrived";
  reader.take(intake, status);
  EXPECT_TRUE(intake.lost.empty());
  EXPECT_EQ(step(), 0);
  EXPECT_EQ(stage.teammatesAlive(), 1);

  // The control: robot 2's writer shares again (the instance lives again), then ends it.
  genuine.write(*shareNaming(2, 0.95));
  EXPECT_EQ(takeUntil([&] { return status.receivedCount() >= 2; }), 1);
  genuine.dispose(*shareNaming(2, 0.95));
  takeUntil([&] { return stage.teammatesAlive() == 0; });
  EXPECT_EQ(stage.teammatesAlive(), 0);
}

}  // namespace
