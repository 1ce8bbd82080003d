// Fusion of teammates' shares into the DynamicMapObjectList (8.1, 6.1.3, 6.1.5, 6.2), against
// Bayes updates and weights worked out by hand.
#include "team/team_fusion.hpp"

#include <gtest/gtest.h>

#include "grid/field_geometry.hpp"

namespace team {
namespace {

const grid::GridMapBase& carpet() {
  static const grid::GridMapBase geometry = grid::FieldGeometry().carpetGrid(0.05);
  return geometry;
}

FusionSettings settings() {
  FusionSettings s;
  s.team = 1;
  s.robot = 1;
  s.maxTeammodelAge = 3.0;
  s.teammateDiameter = 0.4;
  s.minReliability = 0.3;
  s.ownEvidenceExponent = 2;
  return s;
}

// Robot 2's share: an obstacle at (1.0, 1.0), free space around it, the rest unknown.
TeamShare shareOf(std::uint16_t robot, double time, double reliability = 0.9) {
  grid::ObstacleGridMap map(carpet());
  const grid::CellIndex obstacle = map.worldToCell({1.0, 1.0});
  for (int dy = -8; dy <= 8; ++dy) {
    for (int dx = -8; dx <= 8; ++dx) {
      map.cell(obstacle.x() + dx, obstacle.y() + dy).setValue(0.1F);
    }
  }
  map.cell(obstacle).setValue(0.95F);
  ShareEncoder encoder;
  ShareSender s;
  s.team = 1;
  s.robot = robot;
  s.sourceTime = time;
  s.pose = {0.5, 0.5, 0.0};
  s.localizationReliability = reliability;
  return encoder.encode(map, 4, s);
}

TEST(TeamFusionWeight, FallsLinearlyWithAgeAndScalesWithReliability) {
  const TeamFusion fusion(settings(), carpet());
  EXPECT_DOUBLE_EQ(fusion.weight(0.0, 0.9), 0.9);
  EXPECT_DOUBLE_EQ(fusion.weight(1.5, 0.8), 0.4);  // 0.8 · (1 − 1.5/3)
  EXPECT_DOUBLE_EQ(fusion.weight(3.5, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(fusion.weight(-0.05, 1.0), 1.0);  // within the clock skew: fresh
}

TEST(MapObjectDrawingGrid, BayesMergesKnownCellsDeferringToConfidentOwnCells) {
  const grid::GridMapBase geometry(4, 1, 0.05, Eigen::Isometry2d::Identity());
  const MapObjectDrawingGrid drawing(geometry, {0.5F, 0.9F, 0.9F, 0.1F}, 2);
  EXPECT_EQ(drawing.knownCells(), 3U);
  grid::OccupancyGridMap map(geometry);
  map.cell(0, 0).setValue(0.3F);
  map.cell(2, 0).setValue(0.2F);
  grid::MapObjectModel model;
  model.confidence = 1.0;
  EXPECT_EQ(drawing.draw(map, model, grid::ListMerge::Bayes, {}), 3);
  EXPECT_FLOAT_EQ(map.cell(0, 0).getValue(), 0.3F);     // unknown share cell: IgnoreValue
  EXPECT_NEAR(map.cell(1, 0).getValue(), 0.9F, 1e-6F);  // own 0.5: c = 0, full weight, 2.10
  // Own 0.2: c = 0.6, weight (1 − 0.6)² = 0.16, value 0.5 + 0.16·0.4 = 0.564;
  // 2.10: 0.564·0.2 / (0.564·0.2 + 0.436·0.8) = 0.1128 / 0.4616 = 0.244367.
  EXPECT_NEAR(map.cell(2, 0).getValue(), 0.244367F, 1e-5F);
  EXPECT_NEAR(map.cell(3, 0).getValue(), 0.1F, 1e-6F);
}

TEST(MapObjectDrawingGrid, ConfidenceScalesTowardsUnknownWithoutDeferral) {
  const grid::GridMapBase geometry(2, 1, 0.05, Eigen::Isometry2d::Identity());
  const MapObjectDrawingGrid drawing(geometry, {0.9F, 0.9F}, 0);
  grid::OccupancyGridMap map(geometry);
  map.cell(1, 0).setValue(0.2F);
  grid::MapObjectModel model;
  model.confidence = 0.5;
  drawing.draw(map, model, grid::ListMerge::Bayes, {});
  // Value 0.5 + 0.5·0.4 = 0.7. Own 0.5 → 0.7; own 0.2 → 0.14 / (0.14 + 0.24) = 0.368421.
  EXPECT_NEAR(map.cell(0, 0).getValue(), 0.7F, 1e-6F);
  EXPECT_NEAR(map.cell(1, 0).getValue(), 0.368421F, 1e-5F);
  // Confidence 0 draws nothing.
  model.confidence = 0.0;
  EXPECT_EQ(drawing.draw(map, model, grid::ListMerge::Bayes, {}), 0);
}

TEST(MapObjectDrawingGrid, RespectsUpdateIndexAndRefusesOtherGeometries) {
  const grid::GridMapBase geometry(2, 1, 0.05, Eigen::Isometry2d::Identity());
  const MapObjectDrawingGrid drawing(geometry, {0.9F, 0.9F}, 0);
  grid::OccupancyGridMap map(geometry);
  map.cell(0, 0).setUpdateIndex(7);
  grid::MapObjectModel model;
  grid::DrawOptions options;
  options.updateIndex = 7;
  EXPECT_EQ(drawing.draw(map, model, grid::ListMerge::Bayes, options), 1);
  EXPECT_FLOAT_EQ(map.cell(0, 0).getValue(), 0.5F);  // already updated this frame
  EXPECT_EQ(map.cell(1, 0).getUpdateIndex(), 7);
  grid::OccupancyGridMap other(3, 1, 0.05, Eigen::Isometry2d::Identity());
  EXPECT_EQ(drawing.draw(other, model, grid::ListMerge::Bayes, {}), 0);
  EXPECT_THROW(MapObjectDrawingGrid(geometry, {0.1F}, 0), std::invalid_argument);
}

TEST(TeamFusion, ShareBecomesAGridObjectAndARobotSizedTeammate) {
  TeamFusion fusion(settings(), carpet());
  grid::DynamicMapObjectList list;
  ASSERT_TRUE(fusion.receive(shareOf(2, 10.0), 10.2, list).ok());
  ASSERT_EQ(list.size(), 2U);
  const grid::MapObject* share = list.find(TeamFusion::shareGuid(2));
  const grid::MapObject* mate = list.find(TeamFusion::teammateGuid(2));
  ASSERT_NE(share, nullptr);
  ASSERT_NE(mate, nullptr);
  EXPECT_EQ(share->kind, grid::MapObjectKind::TeamShare);
  EXPECT_EQ(mate->kind, grid::MapObjectKind::Teammate);
  EXPECT_EQ(grid::guidKind(TeamFusion::shareGuid(2)), grid::MapObjectKind::TeamShare);
  EXPECT_NE(TeamFusion::shareGuid(2), TeamFusion::shareGuid(3));
  EXPECT_STREQ(share->drawing->name(), "Grid");
  EXPECT_STREQ(mate->drawing->name(), "Circle");
  EXPECT_STREQ(mate->estimator->name(), "Gaussian");
  EXPECT_DOUBLE_EQ(mate->model.size.x(), 0.4);
  EXPECT_DOUBLE_EQ(mate->model.position.x(), 0.5);
  // weight = 0.9 · (1 − 0.2/3) = 0.84
  EXPECT_NEAR(share->model.confidence, 0.84, 1e-12);
  EXPECT_NEAR(mate->model.confidence, 0.84, 1e-12);
  EXPECT_DOUBLE_EQ(share->model.time, 10.0);
  // Drawn into the receiver's map, the obstacle shows where robot 2 saw it.
  grid::OccupancyGridMap map(carpet());
  EXPECT_GT(list.drawInto(map), 0);
  EXPECT_TRUE(map.find({1.0, 1.0})->isOccupied());
  EXPECT_TRUE(map.find({1.3, 1.3})->isFree());
  EXPECT_EQ(map.find({-2.0, -1.0})->getValue(), grid::kUnknown);
  // refresh lowers the weight with age: 0.9 · (1 − 1.5/3) = 0.45.
  EXPECT_EQ(fusion.refresh(11.5, list), 0);
  EXPECT_NEAR(list.find(TeamFusion::shareGuid(2))->model.confidence, 0.45, 1e-12);
}

TEST(TeamFusion, TeammateGuidIsTheMappingPipelinesAndPosesCanBeLeftOut) {
  EXPECT_EQ(TeamFusion::teammateGuid(2), grid::makeGuid(grid::MapObjectKind::Teammate, 2));
  FusionSettings s = settings();
  s.writeTeammatePoses = false;
  TeamFusion fusion(s, carpet());
  grid::DynamicMapObjectList list;
  ASSERT_TRUE(fusion.receive(shareOf(2, 10.0), 10.0, list).ok());
  fusion.refresh(10.1, list);
  EXPECT_EQ(list.size(), 1U);
  EXPECT_NE(list.find(TeamFusion::shareGuid(2)), nullptr);
  // The shares alone, as the OpponentTracker's input: the same cells as the list draws.
  grid::OccupancyGridMap viaList(carpet());
  grid::OccupancyGridMap direct(carpet());
  EXPECT_EQ(list.drawInto(viaList), fusion.drawSharesInto(direct, 10.1));
  for (std::size_t i = 0; i < direct.cellCount(); ++i) {
    ASSERT_EQ(direct.cells()[i].getValue(), viaList.cells()[i].getValue()) << i;
  }
}

TEST(TeamFusion, RefusesSharesNotNewerThanTheLastOne) {
  TeamFusion fusion(settings(), carpet());
  grid::DynamicMapObjectList list;
  ASSERT_TRUE(fusion.receive(shareOf(2, 10.0), 10.2, list).ok());
  EXPECT_EQ(fusion.receive(shareOf(2, 10.0), 10.3, list).reason, RejectReason::OutOfOrder);
  EXPECT_EQ(fusion.receive(shareOf(2, 9.5), 10.3, list).reason, RejectReason::OutOfOrder);
  EXPECT_DOUBLE_EQ(list.find(TeamFusion::shareGuid(2))->model.time, 10.0);
  EXPECT_TRUE(fusion.receive(shareOf(2, 10.5), 10.6, list).ok());
  EXPECT_EQ(fusion.counters()[RejectReason::OutOfOrder], 2U);
  EXPECT_EQ(fusion.counters().accepted(), 2U);
}

TEST(TeamFusion, UnreliableSenderMovesItsPoseButNotItsGrid) {
  TeamFusion fusion(settings(), carpet());
  grid::DynamicMapObjectList list;
  EXPECT_EQ(fusion.receive(shareOf(2, 10.0, 0.2), 10.1, list).reason,
            RejectReason::UnreliableSender);
  EXPECT_EQ(list.find(TeamFusion::shareGuid(2)), nullptr);
  ASSERT_NE(list.find(TeamFusion::teammateGuid(2)), nullptr);
  // A good share, then a bad one: the good grid stays and ages from its own time.
  ASSERT_TRUE(fusion.receive(shareOf(2, 10.5, 0.9), 10.5, list).ok());
  EXPECT_EQ(fusion.receive(shareOf(2, 11.0, 0.1), 11.0, list).reason,
            RejectReason::UnreliableSender);
  EXPECT_DOUBLE_EQ(list.find(TeamFusion::shareGuid(2))->model.time, 10.5);
  EXPECT_DOUBLE_EQ(list.find(TeamFusion::teammateGuid(2))->model.time, 11.0);
  // The teammate's pose weight follows its current reliability: 0.1 · 1.
  EXPECT_NEAR(list.find(TeamFusion::teammateGuid(2))->model.confidence, 0.1, 1e-12);
}

TEST(TeamFusion, LostTeammateAgesOutAndIsFusedAgainWhenItComesBack) {
  TeamFusion fusion(settings(), carpet());
  grid::DynamicMapObjectList list;
  ASSERT_TRUE(fusion.receive(shareOf(2, 10.0), 10.0, list).ok());
  ASSERT_TRUE(fusion.receive(shareOf(3, 10.0), 10.0, list).ok());
  fusion.livelinessLost(2);
  EXPECT_EQ(fusion.receive(shareOf(2, 10.5), 10.5, list).reason, RejectReason::TeammateNotAlive);
  // Still there, fading: 0.9 · (1 − 2.9/3) = 0.03.
  EXPECT_EQ(fusion.refresh(12.9, list), 0);
  EXPECT_NEAR(list.find(TeamFusion::shareGuid(2))->model.confidence, 0.03, 1e-9);
  // Past max-teammodel-age both of robot 2's objects are gone (and robot 3's, not refreshed).
  EXPECT_EQ(fusion.refresh(13.01, list), 4);
  EXPECT_TRUE(list.empty());
  grid::OccupancyGridMap map(carpet());
  EXPECT_EQ(list.drawInto(map), 0);
  // Robot 2 stays refused until its liveliness is back.
  EXPECT_EQ(fusion.receive(shareOf(2, 13.0), 13.1, list).reason, RejectReason::TeammateNotAlive);
  fusion.livelinessRegained(2);
  EXPECT_TRUE(fusion.receive(shareOf(2, 13.2), 13.3, list).ok());
  EXPECT_NE(list.find(TeamFusion::shareGuid(2)), nullptr);
}

TEST(TeamFusion, ForgetRemovesAtOnce) {
  TeamFusion fusion(settings(), carpet());
  grid::DynamicMapObjectList list;
  ASSERT_TRUE(fusion.receive(shareOf(2, 10.0), 10.0, list).ok());
  EXPECT_TRUE(fusion.forget(2, list));
  EXPECT_TRUE(list.empty());
  EXPECT_TRUE(fusion.teammates().empty());
  EXPECT_FALSE(fusion.forget(2, list));
}

TEST(FusionSettings, TakesTeammodelAgeAndDiameterFromTheMappingParameters) {
  TeamParameters team;
  team.shareMinReliability = 0.4;
  grid::MappingParameters mapping;
  mapping.maxTeammodelAge = 2.5;
  mapping.teammateDiameter = 0.35;
  const FusionSettings s = FusionSettings::from(team, mapping, 3, 4);
  EXPECT_EQ(s.team, 3);
  EXPECT_EQ(s.robot, 4);
  EXPECT_DOUBLE_EQ(s.maxTeammodelAge, 2.5);
  EXPECT_DOUBLE_EQ(s.teammateDiameter, 0.35);
  EXPECT_DOUBLE_EQ(s.minReliability, 0.4);
  EXPECT_EQ(s.ownEvidenceExponent, 2);
}

}  // namespace
}  // namespace team
