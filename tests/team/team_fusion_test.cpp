// Fusion of teammates' shares into the DynamicMapObjectList (8.1, 6.1.3, 6.1.5, 6.2), against
// Bayes updates and weights worked out by hand.
#include "team/team_fusion.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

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
  s.evidenceFraction = 0.5;
  s.cellMaxProbability = 0.95;
  s.teamMaxProbability = 0.99;
  s.clockMinDelay = 0.0;  // ages are max(0, d − o): a teammate's first share is of age 0
  return s;
}

// A share of `robot` whose fine cell at (1.0, 1.0) holds `block` (one of the 11 levels, so
// it arrives unchanged) and whose 17 × 17 fine cells around it hold `around`; the rest unknown.
// Its sequence number counts in 10 ms of source time, as a sender at up to 100 Hz would.
TeamShare shareWith(std::uint16_t robot, double time, float around, float block,
                    double reliability = 0.9) {
  grid::ObstacleGridMap map(carpet());
  const grid::CellIndex obstacle = map.worldToCell({1.0, 1.0});
  for (int dy = -8; dy <= 8; ++dy) {
    for (int dx = -8; dx <= 8; ++dx) {
      map.cell(obstacle.x() + dx, obstacle.y() + dy).setValue(around);
    }
  }
  map.cell(obstacle).setValue(block);
  ShareEncoder encoder;
  ShareSender s;
  s.team = 1;
  s.robot = robot;
  s.sourceTime = time;
  s.pose = {0.5, 0.5, 0.0};
  s.localizationReliability = reliability;
  TeamShare share = encoder.encode(map, 4, s);
  share.sequenceNumber = static_cast<std::uint32_t>(std::lround(time * 100.0));
  return share;
}

// Robot `robot`'s share: an obstacle at (1.0, 1.0), free space around it.
TeamShare shareOf(std::uint16_t robot, double time, double reliability = 0.9) {
  return shareWith(robot, time, 0.1F, 0.95F, reliability);
}

constexpr double kLogit09 = 2.1972245773362196;  // ln(0.9/0.1)

TEST(TeamFusionWeight, FallsLinearlyWithAgeAndScalesWithReliability) {
  const TeamFusion fusion(settings(), carpet());
  EXPECT_DOUBLE_EQ(fusion.weight(0.0, 0.9), 0.9);
  EXPECT_DOUBLE_EQ(fusion.weight(1.5, 0.8), 0.4);  // 0.8 · (1 − 1.5/3)
  EXPECT_DOUBLE_EQ(fusion.weight(3.5, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(fusion.weight(-0.05, 1.0), 1.0);  // within the clock skew: fresh
  // τ = f · weight: 0.5 · 0.4 = 0.2.
  EXPECT_DOUBLE_EQ(fusion.tempering(1.5, 0.8), 0.2);
}

TEST(MapObjectDrawingGrid, AddsBoundedLogOddsToTheOwnCells) {
  const grid::GridMapBase geometry(5, 1, 0.05, Eigen::Isometry2d::Identity());
  const MapObjectDrawingGrid drawing(geometry, {0.5F, 0.9F, 0.9F, 0.1F, 0.0F}, 0.95F);
  EXPECT_EQ(drawing.knownCells(), 4U);
  // A shared 0 is "below 0.05": ln(0.05/0.95) = −2.944439.
  EXPECT_NEAR(drawing.knownLogOdds()[3], -2.944439F, 1e-5F);
  grid::OccupancyGridMap map(geometry);
  map.cell(0, 0).setValue(0.3F);
  map.cell(2, 0).setValue(0.2F);
  grid::MapObjectModel model;
  model.confidence = 1.0;
  EXPECT_EQ(drawing.draw(map, model, grid::ListMerge::Bayes, {}), 4);
  EXPECT_FLOAT_EQ(map.cell(0, 0).getValue(), 0.3F);     // unknown share cell: skipped
  EXPECT_NEAR(map.cell(1, 0).getValue(), 0.9F, 1e-6F);  // own 0.5: σ(0 + 2.197225)
  // Own 0.2: ln(0.25) + 2.197225 = 0.810930, σ = 0.692308 (= 0.18 / 0.26, 2.10).
  EXPECT_NEAR(map.cell(2, 0).getValue(), 0.692308F, 1e-5F);
  EXPECT_NEAR(map.cell(3, 0).getValue(), 0.1F, 1e-6F);
  EXPECT_NEAR(map.cell(4, 0).getValue(), 0.05F, 1e-6F);  // not 0: nothing absorbs
}

TEST(MapObjectDrawingGrid, ConfidenceTempersTheLogOdds) {
  const grid::GridMapBase geometry(2, 1, 0.05, Eigen::Isometry2d::Identity());
  const MapObjectDrawingGrid drawing(geometry, {0.9F, 0.9F});
  grid::OccupancyGridMap map(geometry);
  map.cell(1, 0).setValue(0.2F);
  grid::MapObjectModel model;
  model.confidence = 0.5;
  drawing.draw(map, model, grid::ListMerge::Bayes, {});
  // 0.5 · 2.197225 = 1.098612: own 0.5 → σ = 0.75; own 0.2 → σ(−1.386294 + 1.098612) = 3/7.
  EXPECT_NEAR(map.cell(0, 0).getValue(), 0.75F, 1e-6F);
  EXPECT_NEAR(map.cell(1, 0).getValue(), 0.428571F, 1e-5F);
  // Confidence 0 draws nothing.
  model.confidence = 0.0;
  EXPECT_EQ(drawing.draw(map, model, grid::ListMerge::Bayes, {}), 0);
}

TEST(MapObjectDrawingGrid, RespectsUpdateIndexAndRefusesOtherGeometries) {
  const grid::GridMapBase geometry(2, 1, 0.05, Eigen::Isometry2d::Identity());
  const MapObjectDrawingGrid drawing(geometry, {0.9F, 0.9F});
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
  EXPECT_THROW(MapObjectDrawingGrid(geometry, {0.1F}), std::invalid_argument);
}

TEST(TeamFusion, SharesBecomeOneTeamEvidenceObjectAndRobotSizedTeammates) {
  TeamFusion fusion(settings(), carpet());
  grid::DynamicMapObjectList list;
  // Each teammate's first share is taken as delay-free (ClockOffsets: its offset is its d), so
  // the shares arrive at their stamps and age until 10.2.
  ASSERT_TRUE(fusion.receive(shareOf(2, 10.0), 10.0, list).ok());
  ASSERT_TRUE(fusion.receive(shareOf(3, 10.1), 10.1, list).ok());
  fusion.refresh(10.2, list);
  ASSERT_EQ(list.size(), 3U);  // one evidence object, two teammates
  const grid::MapObject* share = list.find(TeamFusion::teamEvidenceGuid());
  const grid::MapObject* mate = list.find(TeamFusion::teammateGuid(2));
  ASSERT_NE(share, nullptr);
  ASSERT_NE(mate, nullptr);
  EXPECT_EQ(share->kind, grid::MapObjectKind::TeamShare);
  EXPECT_EQ(mate->kind, grid::MapObjectKind::Teammate);
  EXPECT_EQ(grid::guidKind(TeamFusion::teamEvidenceGuid()), grid::MapObjectKind::TeamShare);
  EXPECT_STREQ(share->drawing->name(), "TeamEvidence");
  EXPECT_STREQ(mate->drawing->name(), "Circle");
  EXPECT_STREQ(mate->estimator->name(), "Gaussian");
  EXPECT_DOUBLE_EQ(mate->model.size.x(), 0.4);
  EXPECT_DOUBLE_EQ(mate->model.position.x(), 0.5);
  // weight = 0.9 · (1 − 0.2/3) = 0.84
  EXPECT_NEAR(mate->model.confidence, 0.84, 1e-12);
  // Drawn into the receiver's map, the obstacle shows where the teammates saw it.
  grid::OccupancyGridMap map(carpet());
  EXPECT_GT(list.drawInto(map), 0);
  EXPECT_TRUE(map.find({1.0, 1.0})->isOccupied());
  EXPECT_TRUE(map.find({1.3, 1.3})->isFree());
  EXPECT_EQ(map.find({-2.0, -1.0})->getValue(), grid::kUnknown);
  // A free cell both saw (0.1): τ2 = 0.5 · 0.84 = 0.42, τ3 = 0.5 · 0.9 · (1 − 0.1/3) = 0.435;
  // L = −(0.42 + 0.435) · 2.197225 = −1.878627, σ(L) = 0.132547.
  std::vector<float> evidence;
  fusion.teamEvidence(10.2, evidence);
  const grid::CellIndex free = carpet().worldToCell({1.2, 1.2});
  EXPECT_NEAR(evidence[carpet().linearIndex(free.x(), free.y())], -1.878627F, 1e-5F);
  EXPECT_NEAR(map.find({1.2, 1.2})->getValue(), 0.132547F, 1e-5F);
  // refresh lowers the weight with age: at 11.5, τ2 = 0.5 · 0.9 · 0.5 = 0.225 and
  // τ3 = 0.5 · 0.9 · (1 − 1.4/3) = 0.24, L = −0.465 · 2.197225 = −1.021710.
  EXPECT_EQ(fusion.refresh(11.5, list), 0);
  fusion.teamEvidence(11.5, evidence);
  EXPECT_NEAR(evidence[carpet().linearIndex(free.x(), free.y())], -1.021710F, 1e-5F);
}

TEST(TeamFusion, ThreeSharesInAnyOrderGiveTheSameCells) {
  // Robots 2 and 3 saw the block occupied (0.9) and the ring around it at 0.2, robot 4 all of
  // it free (0.1). (A block of 0.9 in a ring of 0.2 is shared as 0.9: down-sampling keeps an
  // obstacle's largest value.)
  const std::vector<TeamShare> shares{shareWith(2, 10.0, 0.2F, 0.9F, 1.0),
                                      shareWith(3, 10.3, 0.2F, 0.9F, 0.8),
                                      shareWith(4, 10.6, 0.1F, 0.1F, 1.0)};
  std::vector<int> order{0, 1, 2};
  std::vector<float> first;
  int orders = 0;
  do {
    TeamFusion fusion(settings(), carpet());
    grid::DynamicMapObjectList list;
    for (const int k : order) {
      const TeamShare& share = shares[static_cast<std::size_t>(k)];
      ASSERT_TRUE(fusion.receive(share, share.sourceTime, list).ok());
    }
    fusion.refresh(11.0, list);
    grid::OccupancyGridMap map(carpet());
    list.drawInto(map);
    std::vector<float> cells;
    for (const auto& c : map.cells()) {
      cells.push_back(c.getValue());
    }
    if (first.empty()) {
      first = cells;
      // The block at 11.0: τ2 = 0.5 · 1 · (1 − 1/3) = 1/3, τ3 = 0.5 · 0.8 · (1 − 0.7/3) = 0.306667,
      // τ4 = 0.5 · (1 − 0.4/3) = 0.433333; L = (1/3 + 0.306667 − 0.433333) · 2.197225 =
      // 0.454093, σ = 0.611611 (own unknown).
      EXPECT_NEAR(map.find({1.0, 1.0})->getValue(), 0.611611F, 1e-5F);
    } else {
      ASSERT_EQ(cells, first);  // bit for bit
    }
    ++orders;
  } while (std::next_permutation(order.begin(), order.end()));
  EXPECT_EQ(orders, 6);
}

TEST(TeamFusion, TheSumIsClampedOnceAndNothingAbsorbs) {
  FusionSettings s = settings();
  s.evidenceFraction = 1.0;
  TeamFusion fusion(s, carpet());
  grid::DynamicMapObjectList list;
  for (const int robot : {2, 3, 4}) {
    ASSERT_TRUE(fusion
                    .receive(shareWith(static_cast<std::uint16_t>(robot), 10.0, 0.5F, 1.0F, 1.0),
                             10.0, list)
                    .ok());
  }
  // Each 1.0 is bounded to 0.95 (2.944439); three sum to 8.833317, clamped once to
  // ln(0.99/0.01) = 4.595120.
  std::vector<float> evidence;
  fusion.teamEvidence(10.0, evidence);
  const grid::CellIndex block = carpet().worldToCell({1.0, 1.0});
  EXPECT_NEAR(evidence[carpet().linearIndex(block.x(), block.y())], 4.595120F, 1e-4F);
  // An own cell at 0 (free counts only) is bounded by the map's 0.001 (−6.906755), so the team
  // still moves it: σ(−6.906755 + 4.595120) = 0.090163.
  grid::OccupancyGridMap map(carpet());
  map.cell(block).setValue(0.0F);
  list.drawInto(map);
  EXPECT_NEAR(map.cell(block).getValue(), 0.090163F, 1e-4F);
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
  EXPECT_NE(list.find(TeamFusion::teamEvidenceGuid()), nullptr);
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
  // In the receiver's clock: the first share, taken as delay-free, is of 10.2.
  EXPECT_DOUBLE_EQ(fusion.teammates()[0].gridTime, 10.2);
  EXPECT_DOUBLE_EQ(fusion.teammates()[0].poseSourceTime, 10.0);
  EXPECT_TRUE(fusion.receive(shareOf(2, 10.5), 10.6, list).ok());
  EXPECT_EQ(fusion.counters()[RejectReason::OutOfOrder], 2U);
  EXPECT_EQ(fusion.counters().accepted(), 2U);
}

TEST(TeamFusion, AReplayedShareIsNeverFusedAgainAlsoAfterForget) {
  TeamFusion fusion(settings(), carpet());
  grid::DynamicMapObjectList list;
  const TeamShare share = shareOf(2, 10.0);
  ASSERT_TRUE(fusion.receive(share, 10.1, list).ok());
  ASSERT_TRUE(fusion.forget(2, list));
  EXPECT_TRUE(list.empty());
  // Forgotten, the teammate has no time to compare with; its sequence number is still known.
  const FusionResult again = fusion.receive(share, 10.2, list);
  EXPECT_EQ(again.reason, RejectReason::OutOfOrder);
  EXPECT_NE(again.detail.find("sequence number 1000"), std::string::npos) << again.detail;
  EXPECT_TRUE(list.empty());
  // An older time under a newer number is refused too while the teammate is known (its time).
  EXPECT_TRUE(fusion.receive(shareOf(2, 10.5), 10.6, list).ok());  // number 1050
  TeamShare older = shareOf(2, 10.4);
  older.sequenceNumber = 2000;
  EXPECT_EQ(fusion.receive(older, 10.6, list).reason, RejectReason::OutOfOrder);
  // A sender that rebuilt its encoder counts from 0 again: a newer time is heard.
  TeamShare rebuilt = shareOf(2, 10.7);
  rebuilt.sequenceNumber = 0;
  EXPECT_TRUE(fusion.receive(rebuilt, 10.7, list).ok());
  ASSERT_TRUE(fusion.forget(2, list));
  EXPECT_EQ(fusion.receive(rebuilt, 10.8, list).reason, RejectReason::OutOfOrder);
  EXPECT_EQ(fusion.receive(share, 10.8, list).reason, RejectReason::OutOfOrder);
  // A writer that lost its liveliness comes back as a new one, counting from 0 again.
  fusion.livelinessLost(2);
  fusion.livelinessRegained(2);
  TeamShare restarted = shareOf(2, 0.5);
  restarted.sequenceNumber = 0;
  EXPECT_TRUE(fusion.receive(restarted, 0.6, list).ok());
}

TEST(TeamFusion, UnreliableSenderMovesItsPoseButNotItsGrid) {
  TeamFusion fusion(settings(), carpet());
  grid::DynamicMapObjectList list;
  EXPECT_EQ(fusion.receive(shareOf(2, 10.0, 0.2), 10.1, list).reason,
            RejectReason::UnreliableSender);
  EXPECT_EQ(list.find(TeamFusion::teamEvidenceGuid()), nullptr);
  ASSERT_NE(list.find(TeamFusion::teammateGuid(2)), nullptr);
  // A good share, then a bad one: the good grid stays and ages from its own time.
  ASSERT_TRUE(fusion.receive(shareOf(2, 10.5, 0.9), 10.5, list).ok());
  EXPECT_EQ(fusion.receive(shareOf(2, 11.0, 0.1), 11.0, list).reason,
            RejectReason::UnreliableSender);
  EXPECT_DOUBLE_EQ(fusion.teammates()[0].gridTime, 10.5);
  EXPECT_NE(list.find(TeamFusion::teamEvidenceGuid()), nullptr);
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
  // Still there, fading: τ = 0.5 · 0.9 · (1 − 2.9/3) = 0.015 each, the free ring's
  // L = −2 · 0.015 · 2.197225 = −0.065917.
  EXPECT_EQ(fusion.refresh(12.9, list), 0);
  std::vector<float> evidence;
  fusion.teamEvidence(12.9, evidence);
  const grid::CellIndex free = carpet().worldToCell({1.2, 1.2});
  EXPECT_NEAR(evidence[carpet().linearIndex(free.x(), free.y())], -0.065917F, 1e-5F);
  // Past max-teammodel-age both poses and both grids are gone, and with them the evidence.
  EXPECT_EQ(fusion.refresh(13.01, list), 4);
  EXPECT_TRUE(list.empty());
  grid::OccupancyGridMap map(carpet());
  EXPECT_EQ(list.drawInto(map), 0);
  // Robot 2 stays refused until its liveliness is back.
  EXPECT_EQ(fusion.receive(shareOf(2, 13.0), 13.1, list).reason, RejectReason::TeammateNotAlive);
  fusion.livelinessRegained(2);
  EXPECT_TRUE(fusion.receive(shareOf(2, 13.2), 13.3, list).ok());
  EXPECT_NE(list.find(TeamFusion::teamEvidenceGuid()), nullptr);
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
  team.shareEvidenceFraction = 0.25;
  grid::MappingParameters mapping;
  mapping.maxTeammodelAge = 2.5;
  mapping.teammateDiameter = 0.35;
  const FusionSettings s = FusionSettings::from(team, mapping, 3, 4);
  EXPECT_EQ(s.team, 3);
  EXPECT_EQ(s.robot, 4);
  EXPECT_DOUBLE_EQ(s.maxTeammodelAge, 2.5);
  EXPECT_DOUBLE_EQ(s.teammateDiameter, 0.35);
  EXPECT_DOUBLE_EQ(s.minReliability, 0.4);
  EXPECT_DOUBLE_EQ(s.evidenceFraction, 0.25);
  EXPECT_DOUBLE_EQ(s.cellMaxProbability, 0.95);
  EXPECT_DOUBLE_EQ(s.teamMaxProbability, 0.99);
}

// Clocks (issue 17): robot 2's clock runs 0.3 s ahead of the receiver's, robot 3's 0.3 s behind
// (on the sender's stamp alone, 2 would be from the future and 3 aged 0.3 s too much). Both
// send every 0.5 s (true time T = 10 + 0.5 k) and their shares arrive after 0-19 ms. The ages
// in the receiver's clock are max(0, delay − second-lowest delay so far), as clock_offset_test
// works out: 0, 0, 7, 0, 0, 12, 7, 1, 15, 3 ms; the grid's time is arrival − age.
TEST(TeamFusion, TeammatesAheadAndBehindAreHeardWithAgesInTheReceiversClock) {
  constexpr std::array<double, 10> kDelays{0.012, 0.003, 0.019, 0.007, 0.001,
                                           0.015, 0.010, 0.004, 0.018, 0.006};
  constexpr std::array<double, 10> kAges{0.0,   0.0,   0.007, 0.0,   0.0,
                                         0.012, 0.007, 0.001, 0.015, 0.003};
  TeamFusion fusion(settings(), carpet());
  grid::DynamicMapObjectList list;
  for (std::size_t k = 0; k < kDelays.size(); ++k) {
    const double sent = 10.0 + 0.5 * static_cast<double>(k);
    const double now = sent + kDelays[k];
    for (const auto& [robot, offset] : {std::pair<std::uint16_t, double>{2, 0.3}, {3, -0.3}}) {
      const FusionResult r = fusion.receive(shareOf(robot, sent + offset), now, list);
      ASSERT_TRUE(r.ok()) << robot << " " << k << ": " << r.detail;
      EXPECT_NEAR(r.age, kAges[k], 1e-9) << robot << " " << k;
      EXPECT_NEAR(r.time, now - kAges[k], 1e-9);
    }
  }
  const std::vector<TeamFusion::TeammateView> mates = fusion.teammates();
  ASSERT_EQ(mates.size(), 2U);
  // The last shares arrived at 14.506, 3 ms old: in the receiver's clock of 14.503.
  EXPECT_NEAR(mates[0].gridTime, 14.503, 1e-9);
  EXPECT_NEAR(mates[1].gridTime, 14.503, 1e-9);
  EXPECT_NEAR(mates[0].poseSourceTime, 14.8, 1e-9);
  // At 15.003 both are 0.5 s old: weight 0.9 · (1 − 0.5/3) = 0.75.
  fusion.refresh(15.003, list);
  EXPECT_NEAR(list.find(TeamFusion::teammateGuid(2))->model.confidence, 0.75, 1e-9);
  EXPECT_NEAR(list.find(TeamFusion::teammateGuid(3))->model.confidence, 0.75, 1e-9);
  // Estimates: −0.3 and 0.3 plus the second-lowest delay, 3 ms.
  EXPECT_NEAR(*fusion.clocks().offset(2, 15.0), -0.297, 1e-9);
  EXPECT_NEAR(*fusion.clocks().offset(3, 15.0), 0.303, 1e-9);

  // One share 10^6 s ahead: refused, counted, the estimate as it was, robot 2's grid too.
  EXPECT_EQ(fusion.receive(shareOf(2, 1e6), 15.1, list).reason, RejectReason::FromFuture);
  EXPECT_EQ(fusion.counters()[RejectReason::FromFuture], 1U);
  EXPECT_NEAR(*fusion.clocks().offset(2, 15.1), -0.297, 1e-9);
  EXPECT_NEAR(fusion.teammates()[0].gridTime, 14.503, 1e-9);
  // Robot 2's next genuine share is heard as before (d = 15.005 − 15.3 = −0.295: 2 ms old).
  const FusionResult next = fusion.receive(shareOf(2, 15.3), 15.005, list);
  ASSERT_TRUE(next.ok()) << next.detail;
  EXPECT_NEAR(next.age, 0.002, 1e-9);
  // Robot 4, 0.7 s behind: beyond share-max-clock-offset, refused and counted, never fused.
  EXPECT_EQ(fusion.receive(shareOf(4, 14.4), 15.1, list).reason, RejectReason::ClockOffset);
  EXPECT_EQ(fusion.receive(shareOf(4, 14.9), 15.6, list).reason, RejectReason::ClockOffset);
  EXPECT_EQ(fusion.counters()[RejectReason::ClockOffset], 2U);
  EXPECT_EQ(fusion.teammates().size(), 2U);
}

// A teammate restarts with its clock 0.4 s back and its sequence numbers from 0 (a new base): its
// first two shares are refused (out_of_order: stamped before its newest, 0.4 s late), the third
// confirms the new base and is fused (the old order forgotten), and so are the ones after it.
TEST(TeamFusion, ATeammatesRestartedClockIsFollowedAfterThreeShares) {
  TeamFusion fusion(settings(), carpet());
  grid::DynamicMapObjectList list;
  for (int k = 0; k < 6; ++k) {
    const double t = 20.0 + k / 2.0;
    ASSERT_TRUE(fusion.receive(shareOf(2, t), t + 0.01, list).ok());  // newest 22.5
  }
  const auto restarted = [](double t, std::uint32_t sequence) {
    TeamShare share = shareOf(2, t);
    share.sequenceNumber = sequence;
    return share;
  };
  EXPECT_EQ(fusion.receive(restarted(22.2, 0), 22.61, list).reason, RejectReason::OutOfOrder);
  EXPECT_EQ(fusion.receive(restarted(22.7, 1), 23.112, list).reason, RejectReason::OutOfOrder);
  const FusionResult third = fusion.receive(restarted(23.2, 2), 23.605, list);
  ASSERT_TRUE(third.ok()) << third.detail;
  EXPECT_NEAR(*fusion.clocks().offset(2, 23.605), 0.41, 1e-9);
  EXPECT_EQ(fusion.clocks().newBases(), 1U);
  EXPECT_NEAR(fusion.teammates()[0].gridTime, 23.605, 1e-9);  // age max(0, 0.405 − 0.41)
  const FusionResult fourth = fusion.receive(restarted(23.7, 3), 24.12, list);
  ASSERT_TRUE(fourth.ok()) << fourth.detail;
  EXPECT_NEAR(fourth.age, 0.01, 1e-9);
}

}  // namespace
}  // namespace team
