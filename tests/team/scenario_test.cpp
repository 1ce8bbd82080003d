// Team map sharing end to end, in one process (8.1): robot B sees an obstacle that is hidden
// from robot A behind another one; B's share, encoded, decoded and fused, makes A's
// OccupancyGridMap show it, without making A's map worse where A sees for itself; and when B
// dies its contribution is gone after max-teammodel-age. The maps are built by hand with the
// synthetic world (tests/team/synthetic_world.hpp): libgrid beams and aging, no perception.
#include <gtest/gtest.h>

#include <numbers>

#include "synthetic_world.hpp"
#include "team/team_fusion.hpp"

namespace team {
namespace {

using testing::Disc;

struct TwoRobots : ::testing::Test {
  // The thesis' cells (prior 0): with the Beta-prior default, A's own free cells are less
  // extreme and today's Bayes fusion lets B's share override some (accuracy 0.980 < 0.999), a
  // question for the fusion of issue 16, item 2.
  TwoRobots()
      : carpet(grid::FieldGeometry().carpetGrid(0.05)),
        mapA(carpet, grid::CountGridCell(grid::CountGridCell::kDefaultMaxCount, 0.0F)),
        mapB(carpet, grid::CountGridCell(grid::CountGridCell::kDefaultMaxCount, 0.0F)) {
    // A at (−2, 0) looks along +x; the occluder at (−1, 0) (±17° seen from A) hides the
    // obstacle at (0, 0) (±5.7°). B at (0, 1.8) looks down at the hidden obstacle from the side.
    world = {{{-1.0, 0.0}, 0.3}, {{0.0, 0.0}, 0.2}, {{1.0, -1.2}, 0.2}};
    const double deg = std::numbers::pi / 180.0;
    testing::sweep(mapA, {-2.0, 0.0}, 0.0, 60.0 * deg, 45, world);
    testing::sweep(mapB, {0.0, 1.8}, -90.0 * deg, 60.0 * deg, 45, world);
  }

  FusionSettings settingsA() const {
    FusionSettings s;
    s.team = 1;
    s.robot = 1;
    s.maxTeammodelAge = 3.0;
    return s;
  }

  TeamShare shareB(double time) {
    ShareSender sender;
    sender.team = 1;
    sender.robot = 2;
    sender.sourceTime = time;
    sender.pose = {0.0, 1.8, -std::numbers::pi / 2.0};
    sender.localizationReliability = 0.95;
    return encoder.encode(mapB, 4, sender);
  }

  // A's OccupancyGridMap as 6.2 composes it: a copy of its ObstacleGridMap, then the
  // DynamicMapObjectList merged by Bayes.
  grid::OccupancyGridMap occupancyA(const grid::DynamicMapObjectList& list) const {
    grid::OccupancyGridMap map(carpet);
    map.copyValuesFrom(mapA);
    list.drawInto(map);
    return map;
  }

  grid::GridMapBase carpet;
  std::vector<Disc> world;
  grid::ObstacleGridMap mapA;
  grid::ObstacleGridMap mapB;
  ShareEncoder encoder;
};

TEST_F(TwoRobots, ObstacleHiddenFromASeenByBEndsUpInAsMap) {
  // The cells on the hidden obstacle's face that B sees occupied and A does not know at all.
  std::vector<grid::CellIndex> face;
  for (int y = 0; y < carpet.sizeY(); ++y) {
    for (int x = 0; x < carpet.sizeX(); ++x) {
      if ((carpet.cellCentreToWorld({x, y}) - Eigen::Vector2d(0.0, 0.0)).norm() < 0.3 &&
          mapB.cell(x, y).isOccupied() && mapA.cell(x, y).getValue() == grid::kUnknown) {
        face.emplace_back(x, y);
      }
    }
  }
  ASSERT_GE(face.size(), 5U) << "B must see the obstacle that A cannot";

  TeamFusion fusion(settingsA(), carpet);
  grid::DynamicMapObjectList list;
  ASSERT_TRUE(fusion.receive(shareB(5.0), 5.1, list).ok());
  fusion.refresh(5.1, list);
  const grid::OccupancyGridMap fused = occupancyA(list);
  for (const grid::CellIndex& c : face) {
    EXPECT_TRUE(fused.cell(c).isOccupied()) << c.transpose() << ": " << fused.cell(c).getValue();
  }

  // Where A sees for itself the fused map is no less accurate than A's own map.
  const std::vector<std::uint8_t> truth = testing::truth(carpet, world);
  const std::vector<std::uint8_t> seenByA = testing::knownCells(mapA);
  const double own = testing::accuracy(mapA, truth, seenByA);
  const double withTeam = testing::accuracy(fused, truth, seenByA);
  EXPECT_GE(withTeam, own);
  // Where only B sees, A now knows most cells right (B's 20 cm blocks blur the obstacles' edges).
  std::vector<std::uint8_t> onlyB = testing::knownCells(mapB);
  for (std::size_t i = 0; i < onlyB.size(); ++i) {
    onlyB[i] = onlyB[i] != 0 && seenByA[i] == 0 ? 1 : 0;
  }
  EXPECT_EQ(testing::accuracy(mapA, truth, onlyB), 0.0);  // A knew none of them
  EXPECT_GT(testing::accuracy(fused, truth, onlyB), 0.85);
}

TEST_F(TwoRobots, KilledTeammatesContributionIsGoneAfterMaxTeammodelAge) {
  TeamFusion fusion(settingsA(), carpet);
  grid::DynamicMapObjectList list;
  ASSERT_TRUE(fusion.receive(shareB(5.0), 5.0, list).ok());
  ASSERT_TRUE(fusion.receive(shareB(5.5), 5.5, list).ok());
  // B dies: its liveliness lease runs out.
  fusion.livelinessLost(2);
  fusion.refresh(8.4, list);  // 2.9 s after B's last share: still there, fading
  const grid::OccupancyGridMap fading = occupancyA(list);
  int differ = 0;
  for (std::size_t i = 0; i < fading.cellCount(); ++i) {
    differ += fading.cells()[i].getValue() != mapA.cells()[i].getValue() ? 1 : 0;
  }
  EXPECT_GT(differ, 100);
  fusion.refresh(8.51, list);  // past max-teammodel-age
  EXPECT_TRUE(list.empty());
  const grid::OccupancyGridMap after = occupancyA(list);
  for (std::size_t i = 0; i < after.cellCount(); ++i) {
    ASSERT_EQ(after.cells()[i].getValue(), mapA.cells()[i].getValue()) << i;
  }
}

}  // namespace
}  // namespace team
