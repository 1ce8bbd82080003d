// The MappingStage's contract (DESIGN.md, issue "One robot pipeline"): what goes in and comes out
// of a step, with hand-made inputs: teammates' shares encoded from a real ObstacleGridMap, pose
// estimates and ball models. Percepts are left out (a frame without an image ages and composes
// only, 6.2.1), so that every map value below comes from the shares alone.
#include "pipeline/mapping_stage.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "grid/field_geometry.hpp"
#include "pipeline/robot_pipeline.hpp"

namespace pipeline {
namespace {

constexpr double kFrame = 1.0 / 30.0;
const Eigen::Vector2d kObstacle(1.0, 1.0);  // what the teammate saw
const grid::Pose2 kTeammatePose{0.5, 0.5, 0.0};

// Robot 2's share: an obstacle at kObstacle with free space around it, stamped `time`.
team::TeamShare shareOfRobot2(double time, team::ShareEncoder& encoder) {
  grid::ObstacleGridMap map(grid::FieldGeometry().carpetGrid(0.05));
  const grid::CellIndex obstacle = map.worldToCell(kObstacle);
  for (int dy = -8; dy <= 8; ++dy) {
    for (int dx = -8; dx <= 8; ++dx) {
      map.cell(obstacle.x() + dx, obstacle.y() + dy).setValue(0.1F);
    }
  }
  map.cell(obstacle).setValue(0.95F);
  team::ShareSender sender;
  sender.team = 1;
  sender.robot = 2;
  sender.sourceTime = time;
  sender.pose = kTeammatePose;
  sender.localizationReliability = 0.9;
  return encoder.encode(map, 4, sender);
}

grid::RobotState stateAt(double time) {
  grid::RobotState robot;
  robot.time = time;
  robot.pose = {-2.0, 0.0, 0.0};
  robot.localizationReliability = 0.9;
  return robot;
}

MappingOutputs stepWith(MappingStage& stage, double time,
                        std::span<const team::TeamShare> shares = {},
                        std::span<const std::uint16_t> lost = {},
                        std::optional<grid::BallModel> ball = std::nullopt) {
  return stage.step({stateAt(time), nullptr, ball, shares, lost});
}

float cellAt(const grid::OccupancyGridMap& map, const Eigen::Vector2d& p) {
  return map.cell(map.worldToCell(p)).getValue();
}

bool hasKind(const grid::MapObjectList& list, grid::MapObjectKind kind) {
  for (const auto& [guid, object] : list.objects()) {
    if (object.kind == kind) {
      return true;
    }
  }
  return false;
}

// Runs `frames` frames, each with a fresh share of robot 2 stamped a frame earlier.
void feedShares(MappingStage& stage, int frames, double start = 1.0) {
  team::ShareEncoder encoder;
  for (int i = 0; i < frames; ++i) {
    const double t = start + i * kFrame;
    const std::vector<team::TeamShare> shares{shareOfRobot2(t - kFrame, encoder)};
    stepWith(stage, t, shares);
  }
}

TEST(MappingStage, OpponentsFoundInTheMapAreNeverDrawnBackIntoIt) {
  // The obstacle at (1, 1) is 0.71 m from the teammate's pose and 3.2 m from the robot: with
  // the default noise growth (σ = 0.1 + 0.05·3.2 = 0.26 m) it would lie within the teammate's
  // Mahalanobis gate (m² = 0.5 / (0.0225 + 0.067) = 5.6 ≤ 9.21). Constant noise (σ = 0.1 m:
  // m² = 0.5 / 0.0325 = 15.4) tells them apart.
  MappingStageParameters params;
  params.team.opponentMeasurementStdDevPerMetre = 0.0;
  MappingStage tracking(params, {1, 1});
  MappingStageParameters blind = params;
  blind.team.opponentMinOccupancy = 1.0;  // no cell is above it: no opponent is ever found
  MappingStage notTracking(blind, {1, 1});
  feedShares(tracking, 12);
  feedShares(notTracking, 12);

  // The teammate's obstacle is explained by nobody: after three detections (every third frame)
  // it is a confirmed opponent, and it reaches the gaze.
  ASSERT_EQ(tracking.opponents().size(), 1U);
  const grid::MapObject& opponent = tracking.opponents().objects().begin()->second;
  EXPECT_EQ(opponent.kind, grid::MapObjectKind::Opponent);
  EXPECT_LT((opponent.model.position - kObstacle).norm(), 0.15);
  EXPECT_TRUE(notTracking.opponents().empty());
  const MappingOutputs out = stepWith(tracking, 1.0 + 12 * kFrame);
  bool fedToGaze = false;
  for (const MapObjectState& object : out.gaze->objects) {
    fedToGaze = fedToGaze || grid::guidKind(object.guid) == grid::MapObjectKind::Opponent;
  }
  EXPECT_TRUE(fedToGaze);
  stepWith(notTracking, 1.0 + 12 * kFrame);

  // But it is in neither the DynamicMapObjectList nor the OccupancyGridMap composed from it:
  // both stages compose the very same map, cell for cell.
  EXPECT_FALSE(hasKind(tracking.dynamicObjects(), grid::MapObjectKind::Opponent));
  const grid::OccupancyGridMap& a = tracking.composeOccupancyMap();
  const grid::OccupancyGridMap& b = notTracking.composeOccupancyMap();
  EXPECT_GT(cellAt(a, kObstacle), 0.7F);  // the teammate's evidence is there, once
  for (std::size_t i = 0; i < a.cellCount(); ++i) {
    ASSERT_EQ(a.cells()[i].getValue(), b.cells()[i].getValue()) << "cell " << i;
  }
}

TEST(MappingStage, AShareIsFusedAtTheFirstFrameAfterItsSourceTime) {
  team::ShareEncoder encoder;
  const std::vector<team::TeamShare> share{shareOfRobot2(1.0, encoder)};
  // Early: the share arrives before the frame it is stamped with.
  MappingStage early(MappingStageParameters{}, {1, 1});
  stepWith(early, 1.0, share);
  EXPECT_EQ(early.sharesFused(), 0U);
  EXPECT_TRUE(early.fusion()->teammates().empty());
  // Late: it arrives a frame later.
  MappingStage late(MappingStageParameters{}, {1, 1});
  stepWith(late, 1.0);
  stepWith(early, 1.0 + kFrame);
  stepWith(late, 1.0 + kFrame, share);
  EXPECT_EQ(early.sharesFused(), 1U);
  EXPECT_EQ(late.sharesFused(), 1U);
  // When it arrived within the frame period does not change the map.
  const grid::OccupancyGridMap& a = early.composeOccupancyMap();
  const grid::OccupancyGridMap& b = late.composeOccupancyMap();
  EXPECT_GT(cellAt(a, kObstacle), 0.6F);
  for (std::size_t i = 0; i < a.cellCount(); ++i) {
    ASSERT_EQ(a.cells()[i].getValue(), b.cells()[i].getValue()) << "cell " << i;
  }
}

TEST(MappingStage, AShareTooFarInTheFutureIsRefusedAtOnceNotHeld) {
  MappingStage stage(MappingStageParameters{}, {1, 1});
  team::ShareEncoder encoder;
  const std::vector<team::TeamShare> share{shareOfRobot2(2.0, encoder)};  // 1 s ahead
  const MappingOutputs out = stepWith(stage, 1.0, share);
  ASSERT_EQ(out.rejections.size(), 1U);
  EXPECT_EQ(out.rejections[0].reason, "team_share_from_future");
}

// Robot 2's clock 0.3 s ahead of or behind robot 1's (issue 17): its share is fused and aged in
// robot 1's clock (team::ClockOffsets) as on one clock. On one clock the share stamped 1.0
// arrives at frame 1.0, waits a frame and is fused at 1.0 + 1/30 with d = 1/30 = o: age
// share-min-delay = 1/30, grid time 1.0. Ahead, stamped 1.3, it waits the same frame (d =
// 1/30 − 0.3 = o); behind, stamped 0.7, it arrives a frame later (d = 0.3 + 1/30 = o). Same age,
// same grid time, the same map cell for cell.
TEST(MappingStage, ATeammatesClockOffsetChangesNothing) {
  std::vector<const grid::OccupancyGridMap*> maps;
  std::vector<std::unique_ptr<MappingStage>> stages;
  for (const double offset : {0.0, 0.3, -0.3}) {
    team::ShareEncoder encoder;
    const std::vector<team::TeamShare> share{shareOfRobot2(1.0 + offset, encoder)};
    auto& stage = *stages.emplace_back(
        std::make_unique<MappingStage>(MappingStageParameters{}, RobotIdentity{1, 1}));
    stepWith(stage, 1.0, offset < 0.0 ? std::vector<team::TeamShare>{} : share);
    EXPECT_EQ(stage.sharesFused(), 0U) << offset;
    stepWith(stage, 1.0 + kFrame, offset < 0.0 ? share : std::vector<team::TeamShare>{});
    ASSERT_EQ(stage.sharesFused(), 1U) << offset;
    ASSERT_EQ(stage.fusion()->teammates().size(), 1U);
    EXPECT_NEAR(stage.fusion()->teammates()[0].gridTime, 1.0, 1e-9) << offset;
    EXPECT_NEAR(*stage.fusion()->clocks().offset(2, 1.0 + kFrame), kFrame - offset, 1e-9);
    maps.push_back(&stage.composeOccupancyMap());
  }
  EXPECT_GT(cellAt(*maps[0], kObstacle), 0.6F);
  for (std::size_t k = 1; k < maps.size(); ++k) {
    for (std::size_t i = 0; i < maps[0]->cellCount(); ++i) {
      ASSERT_EQ(maps[k]->cells()[i].getValue(), maps[0]->cells()[i].getValue()) << k << " " << i;
    }
  }
}

TEST(MappingStage, TheOwnShareAndLostTeammatesAreHandled) {
  MappingStage stage(MappingStageParameters{}, {1, 1});
  team::ShareEncoder encoder;
  team::TeamShare own = shareOfRobot2(0.9, encoder);
  own.robot = 1;
  const std::vector<team::TeamShare> shares{own, shareOfRobot2(0.95, encoder)};
  stepWith(stage, 1.0, shares);
  EXPECT_EQ(stage.sharesFused(), 1U);  // robot 2's only
  EXPECT_EQ(stage.teammatesAlive(), 1);
  const std::vector<std::uint16_t> lost{2};
  stepWith(stage, 1.0 + kFrame, {}, lost);
  EXPECT_EQ(stage.teammatesAlive(), 0);
  // Its next share brings it back.
  const std::vector<team::TeamShare> again{shareOfRobot2(1.0 + kFrame, encoder)};
  stepWith(stage, 1.0 + 2 * kFrame, again);
  EXPECT_EQ(stage.teammatesAlive(), 1);
  EXPECT_EQ(stage.sharesFused(), 2U);
}

TEST(MappingStage, TheGazeFeedCarriesTeammatesAndTheCoverageOnlyWhenItActs) {
  MappingStage aware(MappingStageParameters{}, {1, 1});
  MappingStageParameters soloGaze;
  soloGaze.team.teamGazeWeight = 0.0;
  MappingStage solo(soloGaze, {1, 1});
  const MappingOutputs before = stepWith(aware, 0.9);
  EXPECT_TRUE(before.gaze->teamCoverage.empty());  // no teammate yet
  feedShares(aware, 2);
  feedShares(solo, 2);
  const MappingOutputs a = stepWith(aware, 1.0 + 2 * kFrame);
  const MappingOutputs s = stepWith(solo, 1.0 + 2 * kFrame);
  EXPECT_EQ(a.gaze->teamCoverage.size(), a.obstacleMap->cellCount());
  EXPECT_TRUE(s.gaze->teamCoverage.empty());
  // Where the teammate saw free space, its evidence says free (p_team < 0.5).
  const grid::CellIndex free = a.obstacleMap->worldToCell(kObstacle + Eigen::Vector2d(0.3, 0.0));
  EXPECT_LT(a.gaze->teamCoverage[a.obstacleMap->linearIndex(free.x(), free.y())], 0.45F);
  // The teammate's pose is in both feeds, as a Teammate object at the share's pose.
  for (const MappingOutputs* out : {&a, &s}) {
    ASSERT_EQ(out->gaze->objects.size(), 1U);
    EXPECT_EQ(grid::guidKind(out->gaze->objects[0].guid), grid::MapObjectKind::Teammate);
    EXPECT_LT((out->gaze->objects[0].model.position - kTeammatePose.position()).norm(), 1e-9);
  }
}

TEST(MappingStage, AnOldBallModelIsPredictedToTheFrame) {
  MappingStage stage(MappingStageParameters{}, {1, 1});
  grid::BallModel ball;
  ball.validity = 1.0;
  ball.covariance = Eigen::Matrix2d::Identity() * 1e-4;
  ball.velocity = Eigen::Vector2d(1.0, 0.0);
  // Ten frames of a ball rolling at 1 m/s along x, then its model stops coming.
  for (int i = 0; i < 10; ++i) {
    ball.time = 1.0 + i * kFrame;
    ball.position = Eigen::Vector2d(ball.time, 0.0);
    const MappingOutputs out = stepWith(stage, ball.time, {}, {}, ball);
    EXPECT_EQ(out.gaze->ball.position, ball.position);  // fresh: passed on as it is
  }
  const double later = ball.time + 3 * kFrame;
  const MappingOutputs out = stepWith(stage, later, {}, {}, ball);
  EXPECT_NEAR(out.gaze->ball.position.x(), later, 0.02);
  EXPECT_GT(out.gaze->ball.covariance(0, 0), ball.covariance(0, 0));
  EXPECT_EQ(out.gaze->ball.validity, ball.validity);
}

TEST(MappingStage, TheOccupancyGridMapIsComposedWhenItIsDue) {
  MappingStageParameters p;
  p.occupancyRate = 2.0;
  MappingStage stage(p, {1, 1});
  int composed = 0;
  for (int i = 0; i < 30; ++i) {  // one second
    composed += stepWith(stage, 1.0 + i * kFrame).occupancyMap != nullptr ? 1 : 0;
  }
  EXPECT_EQ(composed, 2);
}

TEST(MappingStage, ATimeBaseThatWentBackStartsAfresh) {
  MappingStage stage(MappingStageParameters{}, {1, 1});
  feedShares(stage, 3, 100.0);
  EXPECT_EQ(stage.fusion()->teammates().size(), 1U);
  // The new base (from 0.5 s) is taken once its frames span confirmTime, 0.3 s: at its tenth
  // frame (in one process the frames' own times stand in for arrival times, TimeBase). The nine
  // before are refused and change nothing.
  MappingOutputs out;
  int refused = 0;
  for (int k = 0; k < 20; ++k) {
    out = stepWith(stage, 0.5 + k * kFrame);
    if (out.clockRestarted) {
      break;
    }
    ++refused;
    EXPECT_EQ(out.frame.status, grid::FrameStatus::Rejected);
    ASSERT_EQ(out.rejections.size(), 1U);
    EXPECT_EQ(out.rejections[0].reason, "time_far_behind");
    EXPECT_EQ(stage.fusion()->teammates().size(), 1U);
  }
  EXPECT_EQ(refused, 9);
  EXPECT_TRUE(out.clockRestarted);
  EXPECT_EQ(out.frame.status, grid::FrameStatus::Suspended);  // a frame, not a refused one
  EXPECT_TRUE(stage.fusion()->teammates().empty());
  EXPECT_FALSE(hasKind(stage.dynamicObjects(), grid::MapObjectKind::TeamShare));
  // A late sample of the new clock, by contrast, is refused as going backwards.
  const MappingOutputs late = stepWith(stage, 0.5 + 8 * kFrame);
  EXPECT_FALSE(late.clockRestarted);
  EXPECT_EQ(late.frame.status, grid::FrameStatus::Rejected);
}

// Issue 17: one sample far from the robot's time base (a hostile participant's, a glitch of the
// time service) is refused and counted; the map it would have reset keeps what it holds.
TEST(MappingStage, OneFrameFarFromTheTimeBaseIsRefusedAndTheMapsStay) {
  MappingStage stage(MappingStageParameters{}, {1, 1});
  feedShares(stage, 3, 100.0);
  const double t = 100.0 + 3 * kFrame;
  stepWith(stage, t);
  ASSERT_GT(cellAt(stage.composeOccupancyMap(), kObstacle), 0.7F);  // robot 2's obstacle
  // Arriving right after the frame at t (in one process the frames' own times are the arrivals).
  for (const double hostile : {1.0e6, 0.001, -5.0}) {
    const MappingOutputs out =
        stage.step({stateAt(hostile), nullptr, std::nullopt, {}, {}, t + 0.01});
    EXPECT_FALSE(out.clockRestarted) << hostile;
    EXPECT_EQ(out.frame.status, grid::FrameStatus::Rejected) << hostile;
    ASSERT_EQ(out.rejections.size(), 1U);
    EXPECT_EQ(out.rejections[0].reason, hostile > t ? "time_far_ahead" : "time_far_behind");
  }
  const MappingOutputs next = stepWith(stage, t + kFrame);
  EXPECT_FALSE(next.clockRestarted);
  EXPECT_NE(next.frame.status, grid::FrameStatus::Rejected);
  EXPECT_EQ(stage.fusion()->teammates().size(), 1U);
  EXPECT_GT(cellAt(stage.composeOccupancyMap(), kObstacle), 0.7F);
}

TEST(MappingStage, ARefusedFrameGivesTheGazeNothing) {
  MappingStage stage(MappingStageParameters{}, {1, 1});
  grid::RobotState robot = stateAt(1.0);
  robot.pose.x = std::numeric_limits<double>::quiet_NaN();
  const MappingOutputs out = stage.step({robot, nullptr, std::nullopt, {}, {}});
  EXPECT_EQ(out.frame.status, grid::FrameStatus::Rejected);
  ASSERT_EQ(out.rejections.size(), 1U);
  EXPECT_EQ(out.rejections[0].reason, "frame_rejected");
  EXPECT_FALSE(gazeInputsOf(out).has_value());
}

TEST(ShareExchange, ASharesReachesEveryTeammateOnceAndNeverItsSender) {
  ShareExchange exchange(3);
  team::ShareEncoder encoder;
  exchange.send(0, shareOfRobot2(1.0, encoder));
  EXPECT_TRUE(exchange.inbox(0).empty());
  EXPECT_EQ(exchange.inbox(1).size(), 1U);
  EXPECT_EQ(exchange.inbox(2).size(), 1U);
  EXPECT_TRUE(exchange.inbox(1).empty());  // handed out once
}

}  // namespace
}  // namespace pipeline
