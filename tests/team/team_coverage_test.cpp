// Team-aware gaze coverage: per-cell entropy factors from teammates' shares, by hand.
#include "team/team_coverage.hpp"

#include <gtest/gtest.h>

#include "grid/field_geometry.hpp"

namespace team {
namespace {

const grid::GridMapBase& carpet() {
  static const grid::GridMapBase geometry = grid::FieldGeometry().carpetGrid(0.05);
  return geometry;
}

// A share whose 20 cm block at `point` has value `value` (quantised to 11 levels).
TeamShare share(std::uint16_t robot, const Eigen::Vector2d& point, float value, double time) {
  grid::OccupancyGridMap map(carpet());
  const grid::CellIndex c = map.worldToCell(point);
  for (int dy = 0; dy < 4; ++dy) {
    for (int dx = 0; dx < 4; ++dx) {
      map.cell((c.x() / 4) * 4 + dx, (c.y() / 4) * 4 + dy).setValue(value);
    }
  }
  ShareEncoder encoder;
  ShareSender s;
  s.team = 1;
  s.robot = robot;
  s.sourceTime = time;
  s.localizationReliability = 0.9;
  return encoder.encode(map, 4, s);
}

TEST(TeamCoverage, LowersEntropyWhereTeammatesObserveRecently) {
  FusionSettings settings;
  settings.team = 1;
  settings.robot = 1;
  settings.maxTeammodelAge = 3.0;
  TeamFusion fusion(settings, carpet());
  grid::DynamicMapObjectList list;
  const Eigen::Vector2d seenFree(1.02, 1.02);
  const Eigen::Vector2d seenOccupied(-1.02, 0.52);
  ASSERT_TRUE(fusion.receive(share(2, seenFree, 0.1F, 10.0), 10.0, list).ok());
  ASSERT_TRUE(fusion.receive(share(3, seenOccupied, 0.96F, 10.0), 10.0, list).ok());
  TeamCoverage coverage(carpet(), 0.5);
  coverage.update(fusion, 10.5);
  const auto at = [&](const Eigen::Vector2d& p) {
    const grid::CellIndex c = carpet().worldToCell(p);
    return coverage.factor(c.x(), c.y());
  };
  // s = 0.9 · (1 − 0.5/3) = 0.75. Free 0.1: c = 0.8 → 1 − 0.5·0.75·0.8 = 0.7.
  EXPECT_NEAR(at(seenFree), 0.7F, 1e-6F);
  // Occupied 0.96 → level 0.975: c = 0.95 → 1 − 0.5·0.75·0.95 = 0.64375.
  EXPECT_NEAR(at(seenOccupied), 0.64375F, 1e-6F);
  EXPECT_FLOAT_EQ(at({0.0, -2.0}), 1.0F);  // nobody saw it
  EXPECT_EQ(coverage.factors().size(), carpet().cellCount());
  // Weight 0 switches team-aware gaze off.
  coverage.setWeight(0.0);
  coverage.update(fusion, 10.5);
  EXPECT_FLOAT_EQ(at(seenFree), 1.0F);
  // Past max-teammodel-age the shares count nothing.
  coverage.setWeight(0.5);
  coverage.update(fusion, 13.5);
  EXPECT_FLOAT_EQ(at(seenFree), 1.0F);
}

TEST(TeamCoverage, TakesTheBestTeammatePerCell) {
  FusionSettings settings;
  settings.team = 1;
  settings.robot = 1;
  TeamFusion fusion(settings, carpet());
  grid::DynamicMapObjectList list;
  const Eigen::Vector2d p(0.3, 0.3);
  ASSERT_TRUE(fusion.receive(share(2, p, 0.4F, 10.0), 10.0, list).ok());  // c = 0.2
  ASSERT_TRUE(fusion.receive(share(3, p, 0.2F, 10.0), 10.0, list).ok());  // c = 0.6
  TeamCoverage coverage(carpet(), 1.0);
  coverage.update(fusion, 10.0);
  const grid::CellIndex c = carpet().worldToCell(p);
  // max(0.9·0.2, 0.9·0.6) = 0.54 → 1 − 0.54 = 0.46.
  EXPECT_NEAR(coverage.factor(c.x(), c.y()), 0.46F, 1e-6F);
}

}  // namespace
}  // namespace team
