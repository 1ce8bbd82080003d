// The GazeStage's contract: everything it weighs comes from the ObstacleGridMap and the GazeFeed
// it is given (issue "One robot pipeline": opponents reach the gaze, priority-opponents acts;
// one team fusion per robot, the mapper's).
#include "pipeline/gaze_stage.hpp"

#include <gtest/gtest.h>

#include "grid/field_geometry.hpp"

namespace pipeline {
namespace {

// At a cell centre of the 5 cm carpet grid, so that the Gaussian is sampled at its mean.
const Eigen::Vector2d kOpponent(1.025, 0.025);

GazeFeed feedAt(double time) {
  GazeFeed feed;
  feed.time = time;
  feed.robot.time = time;
  feed.robot.pose = {0.0, 0.0, 0.0};
  feed.robot.localizationReliability = 1.0;
  feed.ball.time = time;
  feed.ball.position = Eigen::Vector2d(-1.0, 1.0);
  feed.ball.validity = 1.0;
  feed.head.tilt = 0.4;
  return feed;
}

MapObjectState opponentAt(const Eigen::Vector2d& p, double confidence) {
  MapObjectState o;
  o.guid = grid::makeGuid(grid::MapObjectKind::Opponent, 7);
  o.model.position = p;
  o.model.size = Eigen::Vector2d::Constant(0.4);
  o.model.confidence = confidence;
  o.model.covariance = Eigen::Matrix2d::Identity() * 0.01;
  return o;
}

// The stage's input for a map of `geometry` whose cells are all unknown, or `values`.
struct MapInput {
  explicit MapInput(const grid::GridMapBase& g) : geometry(g), values(g.cellCount(), 0.5F) {}
  GazeInputs with(const GazeFeed& feed) const { return {geometry, values, &feed}; }
  grid::GridMapBase geometry;
  std::vector<float> values;
};
const grid::GridMapBase kCarpet = grid::FieldGeometry().carpetGrid(0.05);

float entropyAt(const GazeStage& stage, const Eigen::Vector2d& p) {
  const gaze::EntropyGridMap& map = stage.control()->entropyMap();
  return map.cell(map.worldToCell(p)).getValue();
}

TEST(GazeStage, OpponentsOfTheFeedCarryTheirEntropyWithPriorityOpponents) {
  const MapInput map(kCarpet);
  GazeFeed feed = feedAt(1.0);
  feed.objects.push_back(opponentAt(kOpponent, 0.0));
  GazeStageParameters ignoring;
  ignoring.gaze.priorityOpponents = 0.0;
  GazeStageParameters watching;
  watching.gaze.priorityOpponents = 1.0;
  GazeStage a(ignoring, {1, 1});
  GazeStage b(watching, {1, 1});
  ASSERT_NE(a.step(map.with(feed)).decision, nullptr);
  ASSERT_NE(b.step(map.with(feed)).decision, nullptr);
  ASSERT_EQ(b.dynamicObjects().size(), 1U);
  EXPECT_EQ(b.dynamicObjects().objects().begin()->second.kind, grid::MapObjectKind::Opponent);
  // An unknown cell holds 1 bit (2.20); an opponent of confidence 0 adds (1 − 0) bit at its mean
  // with priority 1, nothing with priority 0.
  EXPECT_NEAR(entropyAt(a, kOpponent), 1.0F, 1e-3F);
  EXPECT_NEAR(entropyAt(b, kOpponent), 2.0F, 1e-2F);
}

TEST(GazeStage, ATeamCoverageOfAnotherSizeIsRefused) {
  const MapInput map(kCarpet);
  GazeFeed feed = feedAt(1.0);
  feed.teamCoverage.assign(10, 1.0F);
  GazeStage stage(GazeStageParameters{}, {1, 1});
  const GazeOutputs out = stage.step(map.with(feed));
  EXPECT_EQ(out.decision, nullptr);
  ASSERT_EQ(out.rejections.size(), 1U);
  EXPECT_EQ(out.rejections[0].reason, "bad_team_coverage");
}

TEST(GazeStage, TheCoverageLowersTheEntropyOfTheCellsItCovers) {
  const MapInput map(kCarpet);
  GazeFeed feed = feedAt(1.0);
  feed.teamCoverage.assign(kCarpet.cellCount(), 0.5F);
  const grid::CellIndex covered = kCarpet.worldToCell({0.525, -1.175});
  feed.teamCoverage[kCarpet.linearIndex(covered.x(), covered.y())] = 0.9F;
  GazeStage stage(GazeStageParameters{}, {1, 1});
  stage.step(map.with(feed));
  EXPECT_NEAR(entropyAt(stage, {0.525, -1.175}), 0.468996F, 1e-3F);  // own 0.5, team 0.9: H(0.9)
}

TEST(GazeStage, TheControlFollowsTheGeometryOfTheMapItIsGiven) {
  GazeStage stage(GazeStageParameters{}, {1, 1});
  stage.request(gaze::HeadBehavior::LookAround);
  const MapInput fine(kCarpet);
  const MapInput coarse(grid::FieldGeometry().carpetGrid(0.1));
  GazeFeed feed = feedAt(1.0);
  stage.step(fine.with(feed));
  EXPECT_TRUE(stage.control()->entropyMap().sameGeometry(fine.geometry));
  feed = feedAt(1.0 + 1.0 / 30.0);
  const GazeOutputs out = stage.step(coarse.with(feed));
  EXPECT_TRUE(stage.control()->entropyMap().sameGeometry(coarse.geometry));
  EXPECT_EQ(out.decision->behavior, gaze::HeadBehavior::LookAround);  // the request survives
}

TEST(GazeStage, ATimeBaseThatWentBackRestartsTheControl) {
  const MapInput map(kCarpet);
  GazeStage stage(GazeStageParameters{}, {1, 1});
  for (int i = 0; i < 10; ++i) {
    GazeFeed feed = feedAt(100.0 + i / 30.0);
    EXPECT_FALSE(stage.step(map.with(feed)).clockRestarted);
  }
  // One feed far from the time base is refused, and restarts nothing (issue 17).
  GazeFeed hostile = feedAt(1.0e6);
  GazeInputs in = map.with(hostile);
  in.arrival = 100.0 + 9 / 30.0 + 0.01;  // right after the last feed
  const GazeOutputs refused = stage.step(in);
  EXPECT_FALSE(refused.clockRestarted);
  EXPECT_EQ(refused.decision, nullptr);
  ASSERT_EQ(refused.rejections.size(), 1U);
  EXPECT_EQ(refused.rejections[0].reason, "time_far_ahead");
  // A new base from 0.5 s is taken at its tenth frame, once its frames span 0.3 s (TimeBase).
  int frames = 0;
  bool restarted = false;
  while (!restarted && frames < 20) {
    GazeFeed feed = feedAt(0.5 + frames / 30.0);
    restarted = stage.step(map.with(feed)).clockRestarted;
    ++frames;
  }
  EXPECT_TRUE(restarted);
  EXPECT_EQ(frames, 10);
  EXPECT_EQ(stage.statistics()[1].name, "clock_restarts");
  EXPECT_EQ(stage.statistics()[1].value, 1U);
}

TEST(GazeStage, ObstacleValuesThatDoNotFitTheirGeometryAreRefused) {
  MapInput map(kCarpet);
  map.values.pop_back();
  const GazeFeed feed = feedAt(1.0);
  GazeStage stage(GazeStageParameters{}, {1, 1});
  const GazeOutputs out = stage.step(map.with(feed));
  EXPECT_EQ(out.decision, nullptr);
  ASSERT_EQ(out.rejections.size(), 1U);
  EXPECT_EQ(out.rejections[0].reason, "gaze_input_missing");
}

TEST(GazeStage, TheHeadAnglesAreTheDecisionsTarget) {
  const MapInput map(kCarpet);
  GazeFeed feed = feedAt(1.0);
  GazeStage stage(GazeStageParameters{}, {1, 1});
  const GazeOutputs out = stage.step(map.with(feed));
  ASSERT_NE(out.decision, nullptr);
  EXPECT_EQ(out.head.pan, out.decision->target.angles.pan);
  EXPECT_EQ(out.head.tilt, out.decision->target.angles.tilt);
}

}  // namespace
}  // namespace pipeline
