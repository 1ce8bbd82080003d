// Team-aware gaze: the teammates' evidence per cell as the gaze counts it (p_team), by hand.
#include "team/team_coverage.hpp"

#include <gtest/gtest.h>

#include <cmath>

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
  TeamShare out = encoder.encode(map, 4, s);
  out.sequenceNumber = static_cast<std::uint32_t>(std::lround(time * 100.0));
  return out;
}

FusionSettings fusionSettings() {
  FusionSettings settings;
  settings.team = 1;
  settings.robot = 1;
  settings.maxTeammodelAge = 3.0;
  settings.evidenceFraction = 0.5;
  settings.cellMaxProbability = 0.95;
  settings.clockMinDelay = 0.0;  // a share received at its stamp is of age 0 (clock_offset.hpp)
  return settings;
}

TeamCoverage::Settings coverageSettings(double weight = 1.0) {
  return {.weight = weight, .ownRadius = 1.0, .ownRamp = 0.5};
}

const Eigen::Vector2d kFarAway(-4.0, -3.0);  // more than 1.5 m from every cell tested

TEST(TeamCoverage, IsTheTeamEvidenceAsAProbability) {
  TeamFusion fusion(fusionSettings(), carpet());
  grid::DynamicMapObjectList list;
  const Eigen::Vector2d seenFree(1.02, 1.02);
  const Eigen::Vector2d seenOccupied(-1.02, 0.52);
  ASSERT_TRUE(fusion.receive(share(2, seenFree, 0.1F, 10.0), 10.0, list).ok());
  ASSERT_TRUE(fusion.receive(share(3, seenOccupied, 0.96F, 10.0), 10.0, list).ok());
  TeamCoverage coverage(carpet(), coverageSettings());
  coverage.update(fusion, 10.5, kFarAway);
  const auto at = [&](const Eigen::Vector2d& p) {
    const grid::CellIndex c = carpet().worldToCell(p);
    return coverage.value(c.x(), c.y());
  };
  // τ = 0.5 · 0.9 · (1 − 0.5/3) = 0.375. Free 0.1: L = −0.375 · ln 9 = −0.823959,
  // σ(L) = 0.304924.
  EXPECT_NEAR(at(seenFree), 0.304924F, 1e-5F);
  // Occupied 0.96 is shared as 0.975 and bounded to 0.95: L = 0.375 · ln 19 = 1.104165,
  // σ(L) = 0.751040.
  EXPECT_NEAR(at(seenOccupied), 0.751040F, 1e-5F);
  EXPECT_EQ(at({0.0, -2.0}), grid::kUnknown);  // nobody saw it
  EXPECT_EQ(coverage.values().size(), carpet().cellCount());
  // Weight 0 switches team-aware gaze off.
  TeamCoverage off(carpet(), coverageSettings(0.0));
  off.update(fusion, 10.5, kFarAway);
  const grid::CellIndex c = carpet().worldToCell(seenFree);
  EXPECT_EQ(off.value(c.x(), c.y()), grid::kUnknown);
  // Past max-teammodel-age the shares count nothing.
  coverage.update(fusion, 13.5, kFarAway);
  EXPECT_EQ(at(seenFree), grid::kUnknown);
}

TEST(TeamCoverage, DisagreeingTeammatesCancel) {
  TeamFusion fusion(fusionSettings(), carpet());
  grid::DynamicMapObjectList list;
  const Eigen::Vector2d p(0.3, 0.3);
  ASSERT_TRUE(fusion.receive(share(2, p, 0.9F, 10.0), 10.0, list).ok());
  ASSERT_TRUE(fusion.receive(share(3, p, 0.1F, 10.0), 10.0, list).ok());
  ASSERT_TRUE(fusion.receive(share(4, p, 0.9F, 10.0), 10.0, list).ok());
  TeamCoverage coverage(carpet(), coverageSettings());
  coverage.update(fusion, 10.0, kFarAway);
  const grid::CellIndex c = carpet().worldToCell(p);
  // τ = 0.45 each: 0.45 · (ln 9 − ln 9 + ln 9) = 0.988751, σ = 0.728841 — two against one.
  EXPECT_NEAR(coverage.value(c.x(), c.y()), 0.728841F, 1e-5F);
  // Without robot 4, the two cancel: 0.5 (within float rounding: 0.1F and 0.9F are not exactly
  // 1 − each other).
  fusion.forget(4, list);
  coverage.update(fusion, 10.0, kFarAway);
  EXPECT_NEAR(coverage.value(c.x(), c.y()), 0.5F, 1e-6F);
}

TEST(TeamCoverage, NearTheRobotItsOwnEvidenceKeepsPriority) {
  const TeamCoverage coverage(carpet(), coverageSettings());
  // g = clamp((d − 1)/0.5, 0, 1).
  EXPECT_DOUBLE_EQ(coverage.ownPriority(0.6), 0.0);
  EXPECT_DOUBLE_EQ(coverage.ownPriority(1.0), 0.0);
  EXPECT_DOUBLE_EQ(coverage.ownPriority(1.25), 0.5);
  EXPECT_DOUBLE_EQ(coverage.ownPriority(2.0), 1.0);
  TeamFusion fusion(fusionSettings(), carpet());
  grid::DynamicMapObjectList list;
  const Eigen::Vector2d seenFree(1.02, 1.02);
  ASSERT_TRUE(fusion.receive(share(2, seenFree, 0.1F, 10.0), 10.0, list).ok());
  const grid::CellIndex c = carpet().worldToCell(seenFree);
  const Eigen::Vector2d centre = carpet().cellCentreToWorld(c);
  TeamCoverage near(carpet(), coverageSettings());
  // 0.6 m away: the robot's own evidence alone.
  near.update(fusion, 10.5, centre + Eigen::Vector2d(0.6, 0.0));
  EXPECT_EQ(near.value(c.x(), c.y()), grid::kUnknown);
  // 1.25 m away: half the team evidence, σ(0.5 · −0.823959) = 0.398438.
  near.update(fusion, 10.5, centre + Eigen::Vector2d(0.0, 1.25));
  EXPECT_NEAR(near.value(c.x(), c.y()), 0.398438F, 1e-5F);
  // An unknown robot position (NaN) gives the team evidence everywhere.
  near.update(fusion, 10.5, Eigen::Vector2d::Constant(std::nan("")));
  EXPECT_NEAR(near.value(c.x(), c.y()), 0.304924F, 1e-5F);
}

}  // namespace
}  // namespace team
