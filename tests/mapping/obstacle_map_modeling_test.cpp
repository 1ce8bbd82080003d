// ObstacleMapModeling (6.2, 6.2.1): every switch of table 6.1, aging (6.2), the composition of
// the OccupancyGridMap, teammates by GUID, failure handling and bad input, on hand-made frames.
#include "grid/obstacle_map_modeling.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace grid {
namespace {

// The carpet at 5 cm: 148 × 108 cells from (−3.7, −2.7); the centre of cell (i, j) lies at
// (−3.675 + 0.05·i, −2.675 + 0.05·j). The points below are cell centres.
const Eigen::Vector2d kA(1.025, 0.025);  // cell (94, 54)
const Eigen::Vector2d kB(0.025, 1.025);  // cell (74, 74)
const CellIndex kCellA(94, 54);
const CellIndex kCellB(74, 74);

RobotState robotAt(double time, const Pose2& pose = {}, double reliability = 1.0) {
  RobotState s;
  s.time = time;
  s.pose = pose;
  s.localizationReliability = reliability;
  return s;
}

// Two obstacle percepts at `point` (robot frame): the second passes the outlier filter. Head at
// rest, so both σ are min-std-dev (25 mm): Σ = 0.000625·I and peak 1 (σ₁σ₂ < (50 mm)²). The four
// neighbours of the centre cell lie at Δ² = 0.05²/0.000625 = 4, weight exp(−2) = 0.135, below
// min-occupied-count 0.2: the percept occupies exactly the cell it lies in.
CameraFrame obstacleFrame(double time, const Eigen::Vector2d& point) {
  CameraFrame f;
  f.time = time;
  const Eigen::Vector2d start = 0.2 * point.normalized();
  f.scanlines = {{PerceptClass::Obstacle, start, point}, {PerceptClass::Obstacle, start, point}};
  return f;
}

CameraFrame emptyFrame(double time) {
  CameraFrame f;
  f.time = time;
  return f;
}

// The hand numbers below are the thesis' cell's (6.3: one occupied count reads p = 1), so these
// tests run with thesis-occupancy; BetaCellIsTheDefault checks the parameters of the default.
MappingParameters thesisCell() {
  MappingParameters p;
  p.thesisOccupancy = true;
  return p;
}
class ThesisModeling : public ObstacleMapModeling {
 public:
  ThesisModeling() : ObstacleMapModeling(FieldGeometry{}, CameraModel{}, thesisCell()) {}
};

const CountGridCell& cellAt(const ObstacleMapModeling& m, const CellIndex& c) {
  return m.obstacleMap().cell(c);
}
float occupancyAt(const ObstacleMapModeling& m, const CellIndex& c) {
  return m.occupancyMap().cell(c).getValue();
}

int cellsWithIndex(const ObstacleGridMap& map, int index) {
  int n = 0;
  for (const CountGridCell& c : map.cells()) {
    n += c.getUpdateIndex() == index ? 1 : 0;
  }
  return n;
}

TEST(ObstacleMapModeling, CarpetGeometryAtTheDefaultResolution) {
  const ObstacleMapModeling m;
  EXPECT_EQ(m.obstacleMap().sizeX(), 148);
  EXPECT_EQ(m.obstacleMap().sizeY(), 108);
  EXPECT_TRUE(m.occupancyMap().sameGeometry(m.obstacleMap()));
  EXPECT_EQ(m.obstacleMap().worldToCell(kA), kCellA);
  EXPECT_EQ(m.obstacleMap().worldToCell(kB), kCellB);
  EXPECT_FLOAT_EQ(m.obstacleMap().cell(0, 0).maxCount(), 10.0F);
}

TEST(ObstacleMapModeling, UpdateDrawsThePerceptAndScalesByLocalizationReliability) {
  ThesisModeling m;
  const FrameResult r = m.update(obstacleFrame(0.0, kA), robotAt(0.0, {}, 0.5));
  EXPECT_EQ(r.status, FrameStatus::Updated);
  EXPECT_EQ(r.sensor.obstaclePercepts, 1);
  EXPECT_EQ(r.sensor.cellsOccupied, 1);
  EXPECT_FLOAT_EQ(cellAt(m, kCellA).occupiedCount(), 0.5F);             // ValueScaling = 0.5
  EXPECT_FLOAT_EQ(m.obstacleMap().cell(95, 54).occupiedCount(), 0.0F);  // exp(−2) < 0.2
  // With min-occupied-count 0.05 the neighbours are drawn too: exp(−2)·0.5 = 0.068.
  ThesisModeling wider;
  wider.parameterTable().set("min-occupied-count", 0.05);
  EXPECT_EQ(wider.update(obstacleFrame(0.0, kA), robotAt(0.0, {}, 0.5)).sensor.cellsOccupied, 5);
  EXPECT_FLOAT_EQ(wider.obstacleMap().cell(95, 54).occupiedCount(), 0.5F * 0.13533528F);
  // min-occupied-count compares the scaled evidence: at reliability 0.15 the peak 0.15 < 0.2,
  // nothing is marked occupied, the free beam is still drawn (scaled).
  ThesisModeling lost;
  const FrameResult l = lost.update(obstacleFrame(0.0, kA), robotAt(0.0, {}, 0.15));
  EXPECT_EQ(l.sensor.uncertain, 1);
  EXPECT_EQ(l.sensor.cellsOccupied, 0);
  EXPECT_GT(l.sensor.cellsFree, 0);
  // Reliability 0: nothing at all.
  ThesisModeling unlocalized;
  const FrameResult u = unlocalized.update(obstacleFrame(0.0, kA), robotAt(0.0, {}, 0.0));
  EXPECT_EQ(u.sensor.cellsOccupied + u.sensor.cellsFree, 0);
  EXPECT_EQ(cellsWithIndex(unlocalized.obstacleMap(), u.updateIndex), 0);
  EXPECT_TRUE(r.occupancyGenerated);
  EXPECT_FLOAT_EQ(occupancyAt(m, kCellA), 1.0F);  // the copy of 6.2
}

TEST(ObstacleMapModeling, AgingOfCellsNotUpdated6_2) {
  ThesisModeling m;
  m.update(obstacleFrame(0.0, kA), robotAt(0.0));
  ASSERT_FLOAT_EQ(cellAt(m, kCellA).getValue(), 1.0F);
  // 1 s later, nothing seen: rel = 1 − 1/5 = 0.8, p = 1·0.8 + 0.5 − 0.4 = 0.9 (6.2, 6.3).
  const FrameResult r = m.update(emptyFrame(1.0), robotAt(1.0));
  EXPECT_TRUE(r.aged);
  EXPECT_FLOAT_EQ(cellAt(m, kCellA).reliability(), 0.8F);
  EXPECT_FLOAT_EQ(cellAt(m, kCellA).getValue(), 0.9F);
  EXPECT_FLOAT_EQ(occupancyAt(m, kCellA), 0.9F);
  // max-age 5 s after the last update: the cell is reset (6.2: "If reliability reaches zero").
  m.update(emptyFrame(5.0), robotAt(5.0));
  EXPECT_FLOAT_EQ(cellAt(m, kCellA).getValue(), 0.5F);
  EXPECT_FLOAT_EQ(cellAt(m, kCellA).occupiedCount(), 0.0F);
}

TEST(ObstacleMapModeling, CellsUpdatedThisFrameAreNotAged) {
  ThesisModeling m;
  m.update(obstacleFrame(0.0, kA), robotAt(0.0));
  m.update(obstacleFrame(1.0, kA), robotAt(1.0));
  EXPECT_FLOAT_EQ(cellAt(m, kCellA).reliability(), 1.0F);
  EXPECT_FLOAT_EQ(cellAt(m, kCellA).occupiedCount(), 2.0F);
}

TEST(ObstacleMapModeling, SwitchDoAging) {
  ThesisModeling m;
  m.parameterTable().set("do-aging", false);
  m.update(obstacleFrame(0.0, kA), robotAt(0.0));
  const FrameResult r = m.update(emptyFrame(4.0), robotAt(4.0));
  EXPECT_FALSE(r.aged);
  EXPECT_FLOAT_EQ(cellAt(m, kCellA).getValue(), 1.0F);
}

TEST(ObstacleMapModeling, SwitchMaxAge) {
  ThesisModeling m;
  ASSERT_FALSE(m.parameterTable().set("max-age", std::int64_t{2000}));  // 2000 ms
  EXPECT_DOUBLE_EQ(m.parameters().maxAge, 2.0);
  m.update(obstacleFrame(0.0, kA), robotAt(0.0));
  m.update(emptyFrame(1.0), robotAt(1.0));
  // rel = 1 − 1/2 = 0.5: p = 0.5 + 0.5 − 0.25 = 0.75.
  EXPECT_FLOAT_EQ(cellAt(m, kCellA).getValue(), 0.75F);
}

TEST(ObstacleMapModeling, SwitchGenerateObstaclesMapWithKeepLastState) {
  ThesisModeling m;
  m.update(obstacleFrame(0.0, kA), robotAt(0.0));
  m.parameterTable().set("generate-obstacles-map", false);
  // keep-last-state (default on): neither updated nor aged.
  const FrameResult r = m.update(obstacleFrame(1.0, kB), robotAt(1.0));
  EXPECT_EQ(r.status, FrameStatus::Disabled);
  EXPECT_FLOAT_EQ(cellAt(m, kCellA).getValue(), 1.0F);
  EXPECT_FLOAT_EQ(cellAt(m, kCellB).getValue(), 0.5F);
  // keep-last-state off: cleared while updating is disabled.
  m.parameterTable().set("keep-last-state", false);
  m.update(obstacleFrame(2.0, kB), robotAt(2.0));
  EXPECT_FLOAT_EQ(cellAt(m, kCellA).getValue(), 0.5F);
  EXPECT_FLOAT_EQ(cellAt(m, kCellB).getValue(), 0.5F);
  // On again: updates resume.
  m.parameterTable().set("generate-obstacles-map", true);
  EXPECT_EQ(m.update(obstacleFrame(3.0, kB), robotAt(3.0)).status, FrameStatus::Updated);
  EXPECT_FLOAT_EQ(cellAt(m, kCellB).getValue(), 1.0F);
}

TEST(ObstacleMapModeling, SwitchClearBeforeUpdate) {
  ThesisModeling m;
  m.parameterTable().set("clear-before-update", true);
  m.update(obstacleFrame(0.0, kA), robotAt(0.0));
  m.update(obstacleFrame(0.1, kB), robotAt(0.1));
  EXPECT_FLOAT_EQ(cellAt(m, kCellA).getValue(), 0.5F);  // gone, not merely aged
  EXPECT_FLOAT_EQ(cellAt(m, kCellB).getValue(), 1.0F);
  // Without clearing, A is only aged by 0.1/5: p = 0.98·1 + 0.5 − 0.49.
  ThesisModeling keep;
  keep.update(obstacleFrame(0.0, kA), robotAt(0.0));
  keep.update(obstacleFrame(0.1, kB), robotAt(0.1));
  EXPECT_NEAR(cellAt(keep, kCellA).getValue(), 0.99F, 1e-5F);
}

TEST(ObstacleMapModeling, SwitchesOfTheComposition) {
  ThesisModeling m;
  // A cell inside the own goal (x ∈ [−3.5, −3], |y| ≤ 0.75) and one at the left pole (0, 2.4).
  const CellIndex goal(5, 54);    // (−3.425, 0.025)
  const CellIndex pole(74, 102);  // (0.025, 2.425), 0.035 m from the pole centre
  // A teammate on a cell centre, reliability 0.8: Gaussian of its 0.4 m footprint, σ = 0.2 m;
  // at the mean the measurement is 0.5 + 0.5·0.8 = 0.9, Bayes with 0.5 gives 0.9 (2.10).
  ASSERT_TRUE(m.updateTeammate(2, Pose2{1.025, 1.025, 0.0}, 0.0, 0.8));
  const CellIndex mate(94, 74);
  m.update(obstacleFrame(0.0, kA), robotAt(0.0));
  EXPECT_FLOAT_EQ(occupancyAt(m, goal), 1.0F);
  EXPECT_FLOAT_EQ(occupancyAt(m, pole), 1.0F);
  EXPECT_NEAR(occupancyAt(m, mate), 0.9F, 1e-5F);
  // One σ (4 cells) away: weight exp(−½), 0.5 + 0.60653·0.4 = 0.742612.
  EXPECT_NEAR(occupancyAt(m, CellIndex(98, 74)), 0.742612F, 1e-5F);
  EXPECT_FLOAT_EQ(occupancyAt(m, kCellA), 1.0F);

  m.parameterTable().set("add-static-model", false);
  m.update(emptyFrame(0.1), robotAt(0.1));
  EXPECT_FLOAT_EQ(occupancyAt(m, goal), 0.5F);
  EXPECT_FLOAT_EQ(occupancyAt(m, pole), 0.5F);

  m.parameterTable().set("add-dynamic-model", false);
  m.update(emptyFrame(0.2), robotAt(0.2));
  EXPECT_FLOAT_EQ(occupancyAt(m, mate), 0.5F);

  m.parameterTable().set("add-obstacles-map", false);
  m.update(emptyFrame(0.3), robotAt(0.3));
  EXPECT_GT(cellAt(m, kCellA).getValue(), 0.9F);
  EXPECT_FLOAT_EQ(occupancyAt(m, kCellA), 0.5F);

  // generate-occupancy-map off: the OccupancyGridMap keeps its last content.
  m.parameterTable().set("add-obstacles-map", true);
  m.update(emptyFrame(0.4), robotAt(0.4));
  const float before = occupancyAt(m, kCellA);
  m.parameterTable().set("generate-occupancy-map", false);
  const FrameResult r = m.update(obstacleFrame(0.5, kB), robotAt(0.5));
  EXPECT_FALSE(r.occupancyGenerated);
  EXPECT_FLOAT_EQ(cellAt(m, kCellB).getValue(), 1.0F);
  EXPECT_FLOAT_EQ(occupancyAt(m, kCellB), 0.5F);
  EXPECT_FLOAT_EQ(occupancyAt(m, kCellA), before);
}

TEST(ObstacleMapModeling, SwitchMaxTeammodelAge) {
  ThesisModeling m;
  ASSERT_TRUE(m.updateTeammate(3, Pose2{1.0, 1.0, 0.0}, 0.0, 1.0));
  ASSERT_TRUE(m.updateBall(
      BallModel{0.0, {0.5, 0.5}, {0.0, 0.0}, Eigen::Matrix2d::Identity() * 0.01, 0.9}));
  EXPECT_EQ(m.update(emptyFrame(2.9), robotAt(2.9)).teammodelsRemoved, 0);
  EXPECT_NE(m.dynamicObjects().find(makeGuid(MapObjectKind::Teammate, 3)), nullptr);
  // 3.5 s − 0 s > 3 s: removed; the own ball model stays (it is not a team model).
  EXPECT_EQ(m.update(emptyFrame(3.5), robotAt(3.5)).teammodelsRemoved, 1);
  EXPECT_EQ(m.dynamicObjects().find(makeGuid(MapObjectKind::Teammate, 3)), nullptr);
  EXPECT_NE(m.dynamicObjects().find(makeGuid(MapObjectKind::Ball, 0)), nullptr);
  // A newer pose of the same teammate replaces the model by GUID.
  ASSERT_TRUE(m.updateTeammate(3, Pose2{1.0, 1.0, 0.0}, 3.5, 1.0));
  ASSERT_TRUE(m.updateTeammate(3, Pose2{1.5, 1.0, 0.0}, 3.6, 1.0));
  EXPECT_EQ(m.dynamicObjects().size(), 2U);
  EXPECT_DOUBLE_EQ(
      m.dynamicObjects().find(makeGuid(MapObjectKind::Teammate, 3))->model.position.x(), 1.5);
  ASSERT_FALSE(m.parameterTable().set("max-teammodel-age", std::int64_t{100}));
  EXPECT_EQ(m.update(emptyFrame(3.8), robotAt(3.8)).teammodelsRemoved, 1);
}

TEST(ObstacleMapModeling, BallIsDrawnOnlyWithDrawBall) {
  ThesisModeling m;
  const BallModel ball{0.0, {1.025, -1.025}, {0.0, 0.0}, Eigen::Matrix2d::Identity() * 0.01, 1.0};
  ASSERT_TRUE(m.updateBall(ball));
  const CellIndex at = m.occupancyMap().worldToCell(ball.position);
  m.update(emptyFrame(0.0), robotAt(0.0));
  EXPECT_FLOAT_EQ(occupancyAt(m, at), 0.5F);
  m.parameterTable().set("draw-ball", true);
  m.update(emptyFrame(0.1), robotAt(0.1));
  EXPECT_GT(occupancyAt(m, at), 0.9F);
}

TEST(ObstacleMapModeling, SwitchFilterMaxObstacleWithinDistance) {
  // Two obstacle percepts 0.3 m apart: refused at 200 mm, drawn at 400 mm.
  CameraFrame f;
  f.scanlines = {{PerceptClass::Obstacle, {0.2, 0.0}, kA},
                 {PerceptClass::Obstacle, {0.2, 0.0}, kA + Eigen::Vector2d(0.0, 0.3)}};
  const CellIndex second(94, 60);  // (1.025, 0.325)
  ThesisModeling m;
  FrameResult r = m.update(f, robotAt(0.0));
  EXPECT_EQ(r.sensor.outliersFiltered, 2);
  EXPECT_FLOAT_EQ(cellAt(m, second).getValue(), 0.5F);
  ASSERT_FALSE(m.parameterTable().set("filter-max-obstacle-within-distance", 400.0));
  f.time = 0.1;
  r = m.update(f, robotAt(0.1));
  EXPECT_EQ(r.sensor.outliersFiltered, 1);
  EXPECT_FLOAT_EQ(cellAt(m, second).getValue(), 1.0F);
}

TEST(ObstacleMapModeling, SwitchMaxBeamLength) {
  CameraFrame f;
  // Along y = 0.025 (cell row 54's centre line, away from a cell border).
  f.scanlines = {{PerceptClass::Free, {0.2, 0.025}, {4.0, 0.025}}};
  ThesisModeling m;
  m.update(f, robotAt(0.0));
  // Cells up to the default 3.5 m are free: the clip point x = √(12.25 − 0.025²) = 3.499911
  // lies in cell 143 (3.45..3.5), which is updated; cell 144 (3.5..3.55) is not.
  EXPECT_GT(m.obstacleMap().cell(143, 54).freeCount(), 0.0F);
  EXPECT_EQ(m.obstacleMap().cell(144, 54).getUpdateIndex(), kNeverUpdated);
  ThesisModeling shorter;
  shorter.parameterTable().set("max-beam-length", std::int64_t{2000});
  shorter.update(f, robotAt(0.0));
  EXPECT_GT(shorter.obstacleMap().cell(112, 54).freeCount(), 0.0F);                // 1.925 m
  EXPECT_EQ(shorter.obstacleMap().cell(115, 54).getUpdateIndex(), kNeverUpdated);  // 2.075 m
}

TEST(ObstacleMapModeling, SwitchMaxObstacleDistance) {
  const Eigen::Vector2d far(3.025, 0.025);  // cell (134, 54)
  ThesisModeling m;
  m.update(obstacleFrame(0.0, far), robotAt(0.0));
  EXPECT_FLOAT_EQ(m.obstacleMap().cell(134, 54).getValue(), 1.0F);  // 3.0 m < 3.5 m
  ThesisModeling nearer;
  nearer.parameterTable().set("max-obstacle-distance", std::int64_t{2500});
  const FrameResult r = nearer.update(obstacleFrame(0.0, far), robotAt(0.0));
  EXPECT_EQ(r.sensor.tooFar, 1);
  EXPECT_EQ(r.sensor.cellsOccupied, 0);
  EXPECT_FALSE(nearer.obstacleMap().cell(134, 54).isOccupied());
  EXPECT_GT(nearer.obstacleMap().cell(120, 54).freeCount(), 0.0F);  // its free beam
}

TEST(ObstacleMapModeling, NoUpdatesWhileFallenButAgingGoesOn6_2_1) {
  ThesisModeling m;
  m.update(obstacleFrame(0.0, kA), robotAt(0.0));
  RobotState fallen = robotAt(1.0);
  fallen.fallen = true;
  const FrameResult r = m.update(obstacleFrame(1.0, kB), fallen);
  EXPECT_EQ(r.status, FrameStatus::Suspended);
  EXPECT_EQ(r.suspendReason, SuspendReason::Fallen);
  EXPECT_EQ(cellsWithIndex(m.obstacleMap(), r.updateIndex), 0);  // nothing written
  EXPECT_FLOAT_EQ(cellAt(m, kCellB).getValue(), 0.5F);
  EXPECT_FLOAT_EQ(cellAt(m, kCellA).getValue(), 0.9F);  // aged as in AgingOfCellsNotUpdated
  // No camera frame at all (no camera matrix while lying): the same.
  const FrameResult none = m.update(robotAt(2.0));
  EXPECT_EQ(none.suspendReason, SuspendReason::NoCameraFrame);
  EXPECT_FLOAT_EQ(cellAt(m, kCellA).getValue(), 0.8F);  // rel 0.6: 0.6 + 0.5 − 0.3
  EXPECT_EQ(m.counters().suspendedFallen, 1U);
  EXPECT_EQ(m.counters().suspendedNoCamera, 1U);
}

TEST(ObstacleMapModeling, LocalizationJumpSuspendsUntilThePoseSettles6_2_1) {
  ThesisModeling m;  // pose-settle-time 1 s
  const double dt = 1.0 / 30.0;
  EXPECT_EQ(m.update(emptyFrame(0.0), robotAt(0.0)).status, FrameStatus::Updated);
  RobotState jumped = robotAt(dt, Pose2{0.0, 0.0, 0.0});
  jumped.poseJumped = true;
  FrameResult r = m.update(obstacleFrame(dt, kA), jumped);
  EXPECT_EQ(r.suspendReason, SuspendReason::PoseJump);
  EXPECT_TRUE(m.settling());
  // Frames within the settle time: suspended, nothing written.
  r = m.update(obstacleFrame(0.5, kA), robotAt(0.5));
  EXPECT_EQ(r.suspendReason, SuspendReason::PoseSettling);
  EXPECT_FLOAT_EQ(cellAt(m, kCellA).getValue(), 0.5F);
  // 1 s after the jump with a consistent pose: mapping resumes.
  r = m.update(obstacleFrame(dt + 1.01, kA), robotAt(dt + 1.01));
  EXPECT_EQ(r.status, FrameStatus::Updated);
  EXPECT_FALSE(m.settling());
  EXPECT_FLOAT_EQ(cellAt(m, kCellA).getValue(), 1.0F);
}

TEST(ObstacleMapModeling, UnflaggedPoseJumpIsDetectedFromTheStep) {
  ThesisModeling m;
  m.update(emptyFrame(0.0), robotAt(0.0));
  // 1 cm per frame (walking) is no jump.
  EXPECT_EQ(m.update(emptyFrame(0.033), robotAt(0.033, Pose2{0.01, 0.0, 0.0})).status,
            FrameStatus::Updated);
  // 0.5 m in one frame is (pose-jump-distance 300 mm); so is 0.6 rad (pose-jump-angle 0.5).
  EXPECT_EQ(m.update(emptyFrame(0.066), robotAt(0.066, Pose2{0.51, 0.0, 0.0})).suspendReason,
            SuspendReason::PoseJump);
  EXPECT_EQ(m.update(emptyFrame(2.0), robotAt(2.0, Pose2{0.51, 0.0, 0.0})).status,
            FrameStatus::Updated);
  EXPECT_EQ(m.update(emptyFrame(2.033), robotAt(2.033, Pose2{0.51, 0.0, 0.6})).suspendReason,
            SuspendReason::PoseJump);
  EXPECT_EQ(m.counters().poseJumps, 2U);
}

// Snapshot of everything a frame could change in the obstacle map.
std::vector<std::tuple<float, float, float, int>> snapshot(const ObstacleGridMap& map) {
  std::vector<std::tuple<float, float, float, int>> s;
  for (const CountGridCell& c : map.cells()) {
    s.emplace_back(c.freeCount(), c.occupiedCount(), c.reliability(), c.getUpdateIndex());
  }
  return s;
}

TEST(ObstacleMapModeling, BadInputIsRejectedCountedAndChangesNothing) {
  ThesisModeling m;
  m.update(obstacleFrame(0.0, kA), robotAt(0.0));
  const auto before = snapshot(m.obstacleMap());
  const float occupancy = occupancyAt(m, kCellA);

  RobotState nanPose = robotAt(1.0, Pose2{std::nan(""), 0.0, 0.0});
  FrameResult r = m.update(obstacleFrame(1.0, kB), nanPose);
  EXPECT_EQ(r.status, FrameStatus::Rejected);
  EXPECT_STREQ(r.rejection, "robot pose is not finite");

  CameraFrame nanPercept = obstacleFrame(1.0, kB);
  nanPercept.scanlines[1].point.y() = std::nan("");
  r = m.update(nanPercept, robotAt(1.0));
  EXPECT_EQ(r.status, FrameStatus::Rejected);
  EXPECT_STREQ(r.rejection, "scanline percept start or point is not finite");

  RobotState unreliable = robotAt(1.0);
  unreliable.localizationReliability = 1.5;
  EXPECT_EQ(m.update(obstacleFrame(1.0, kB), unreliable).status, FrameStatus::Rejected);

  RobotState nanCovariance = robotAt(1.0);
  nanCovariance.covariance(1, 1) = std::nan("");
  EXPECT_EQ(m.update(obstacleFrame(1.0, kB), nanCovariance).status, FrameStatus::Rejected);

  EXPECT_EQ(m.counters().rejected, 4U);
  EXPECT_EQ(m.counters().lastRejection, "robot pose covariance is not finite");
  EXPECT_EQ(snapshot(m.obstacleMap()), before);  // not even aged
  EXPECT_FLOAT_EQ(occupancyAt(m, kCellA), occupancy);
  EXPECT_DOUBLE_EQ(m.lastTime(), 0.0);

  // Time running backwards is refused too; a good frame afterwards is used.
  m.update(emptyFrame(2.0), robotAt(2.0));
  EXPECT_EQ(m.update(emptyFrame(1.5), robotAt(1.5)).status, FrameStatus::Rejected);
  EXPECT_EQ(m.update(obstacleFrame(2.1, kB), robotAt(2.1)).status, FrameStatus::Updated);
  EXPECT_FLOAT_EQ(cellAt(m, kCellB).getValue(), 1.0F);

  // Non-finite models are refused.
  EXPECT_FALSE(m.updateTeammate(1, Pose2{std::nan(""), 0.0, 0.0}, 2.1, 1.0));
  BallModel ball;
  ball.validity = std::nan("");
  EXPECT_FALSE(m.updateBall(ball));
  EXPECT_EQ(m.counters().rejectedModels, 2U);
  EXPECT_TRUE(m.dynamicObjects().empty());
}

TEST(ObstacleMapModeling, LiveParameterChangesRebuildTheMapsWhenNeeded) {
  ThesisModeling m;
  m.update(obstacleFrame(0.0, kA), robotAt(0.0));
  ASSERT_FALSE(m.parameterTable().set("max-count", 20.0));
  EXPECT_FLOAT_EQ(m.obstacleMap().cell(0, 0).maxCount(), 20.0F);
  EXPECT_FLOAT_EQ(cellAt(m, kCellA).getValue(), 0.5F);  // rebuilt, so relearnt
  ASSERT_FALSE(m.parameterTable().set("map-resolution", std::int64_t{100}));
  EXPECT_EQ(m.obstacleMap().sizeX(), 74);
  EXPECT_EQ(m.occupancyMap().sizeY(), 54);
  m.update(obstacleFrame(0.1, kA), robotAt(0.1));
  EXPECT_TRUE(m.obstacleMap().cell(m.obstacleMap().worldToCell(kA)).isOccupied());
  // A refused value names the key and its range and changes nothing.
  const std::optional<std::string> error = m.parameterTable().set("max-age", -1.0);
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("max-age"), std::string::npos);
  EXPECT_NE(error->find("[1, 600000] ms"), std::string::npos);
  EXPECT_DOUBLE_EQ(m.parameters().maxAge, 5.0);
}

TEST(ObstacleMapModeling, TheThesisCellIsTheDefaultAndTheModelSwitchesLive) {
  ObstacleMapModeling m;
  EXPECT_FLOAT_EQ(cellAt(m, kCellA).priorCount(), 0.0F);  // thesis-occupancy (MappingParameters)
  m.update(obstacleFrame(0.0, kA), robotAt(0.0));
  EXPECT_FLOAT_EQ(cellAt(m, kCellA).getValue(), 1.0F);  // 6.3: 1/(0 + 1)
  // thesis-occupancy and prior-count build new cells (what was learnt is relearnt).
  ASSERT_FALSE(m.parameterTable().set("thesis-occupancy", false));
  EXPECT_FLOAT_EQ(cellAt(m, kCellA).priorCount(), CountGridCell::kDefaultPriorCount);
  EXPECT_FLOAT_EQ(cellAt(m, kCellA).getValue(), 0.5F);
  // The percept's cell gets count 1 at reliability 1: rel = 1, p = (1 + a)/(1 + 2a).
  m.update(obstacleFrame(0.1, kA), robotAt(0.1));
  const float a = CountGridCell::kDefaultPriorCount;
  EXPECT_NEAR(cellAt(m, kCellA).getValue(), (1.0F + a) / (1.0F + 2.0F * a), 1e-6F);
  ASSERT_FALSE(m.parameterTable().set("prior-count", 3.0));
  EXPECT_FLOAT_EQ(cellAt(m, kCellA).priorCount(), 3.0F);
  m.update(obstacleFrame(0.2, kA), robotAt(0.2));
  EXPECT_NEAR(cellAt(m, kCellA).getValue(), 4.0F / 7.0F, 1e-6F);  // (1 + 3)/(1 + 6)
  EXPECT_TRUE(m.parameterTable().set("prior-count", 0.0));        // 0 is thesis-occupancy's
}

TEST(ObstacleMapModeling, ResetForgetsEverything) {
  ThesisModeling m;
  m.updateTeammate(2, Pose2{1.0, 1.0, 0.0}, 0.0, 1.0);
  m.update(obstacleFrame(0.0, kA), robotAt(0.0));
  m.reset();
  EXPECT_FLOAT_EQ(cellAt(m, kCellA).getValue(), 0.5F);
  EXPECT_TRUE(m.dynamicObjects().empty());
  EXPECT_EQ(m.counters().frames, 0U);
  EXPECT_EQ(m.lastRobotState(), nullptr);
}

}  // namespace
}  // namespace grid
