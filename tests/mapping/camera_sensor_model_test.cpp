// Camera sensor model of 6.1.6 against numbers worked out by hand: percept σ (figure 6.4), the
// rotated covariance (6.22-6.24), the outlier filter, Gaussian before beams, UpdateIndex,
// shading, max-beam-length and max-obstacle-distance.
#include "grid/camera_sensor_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace grid {
namespace {

constexpr double kPi = std::numbers::pi;

ScanlinePercept obstacle(const Eigen::Vector2d& start, const Eigen::Vector2d& point) {
  return {PerceptClass::Obstacle, start, point};
}
ScanlinePercept freePercept(const Eigen::Vector2d& start, const Eigen::Vector2d& point) {
  return {PerceptClass::Free, start, point};
}

// 61 × 61 cells of 0.1 m; the world origin is the centre of cell (30, 30), so cell i has its
// centre at 0.1·(i − 30). The thesis' cell by default (prior 0, 6.3), whose occupancy and
// shading the hand numbers below follow; BetaCellNeedsEvidenceBeforeItShades has the prior.
ObstacleGridMap testMap(float priorCount = 0.0F) {
  return ObstacleGridMap(GridMapBase::covering({-3.05, -3.05}, {6.1, 6.1}, 0.1),
                         CountGridCell(CountGridCell::kDefaultMaxCount, priorCount));
}

// σ floors and the reference σ of one cell, so that a head at rest gives Σ = 0.01·I and a
// Gaussian peak of exactly occupied-count.
CameraSensorModelParameters oneCellParameters() {
  CameraSensorModelParameters p;
  p.minStdDev = 0.1;
  p.referenceStdDev = 0.1;
  p.maxTrustedDistance = 5.0;
  p.maxBeamLength = 3.0;
  p.maxObstacleDistance = 2.0;
  p.filterMaxObstacleWithinDistance = 0.2;
  p.minOccupiedCount = 0.0F;  // only the χ² quantile bounds the Gaussian
  return p;
}

TEST(CameraSensorModel, PerceptStdDevFromHeadDeviationsFigure6_4) {
  CameraSensorModelParameters p;
  p.minStdDev = 0.025;
  const CameraSensorModel model(CameraModel{}, p);
  HeadState head;
  head.panStdDev = 0.01;
  head.tiltStdDev = 0.01;
  // Camera 0.5 m high, point 1.5 m ahead: depression atan(0.5/1.5) = 0.32175 rad. One tilt σ
  // higher, 0.31175 rad: tan = 1/3 − 0.01·(1 + 1/9) + ½·0.01²·(2·(1/3)·(10/9)) = 0.322259, so
  // the point moves to 0.5/0.322259 = 1.551546 m: σ_radial = 0.051546 m.
  // σ_lateral = 1.5·tan(0.01) = 0.015000 m, below the floor of 0.025 m.
  const Eigen::Vector2d sigma = model.perceptStdDev({1.5, 0.0}, head);
  EXPECT_NEAR(sigma.x(), 0.051546, 2e-5);
  EXPECT_DOUBLE_EQ(sigma.y(), 0.025);
  // A head at rest: both deviations at the floor, so Σ is never singular.
  const Eigen::Vector2d rest = model.perceptStdDev({1.5, 0.0}, HeadState{});
  EXPECT_DOUBLE_EQ(rest.x(), 0.025);
  EXPECT_DOUBLE_EQ(rest.y(), 0.025);
}

TEST(CameraSensorModel, CovarianceRotatedByTheBearingInTheWorld6_24) {
  CameraSensorModelParameters p;
  p.minStdDev = 0.025;
  const CameraSensorModel model(CameraModel{}, p);
  HeadState head;
  head.panStdDev = 0.01;
  head.tiltStdDev = 0.01;
  // Straight ahead of a robot heading 0: Σ = diag(σ_r², σ_l²) = diag(0.051546², 0.025²).
  const Eigen::Matrix2d ahead = model.perceptCovariance({1.5, 0.0}, head, 0.0);
  EXPECT_NEAR(ahead(0, 0), 0.051546 * 0.051546, 3e-6);
  EXPECT_NEAR(ahead(1, 1), 0.000625, 1e-12);
  EXPECT_NEAR(ahead(0, 1), 0.0, 1e-12);
  // 90° to the left (bearing π/2, heading 0) or ahead of a robot heading π/2: α = π/2 and
  // T_α diag(a, b) T_αᵀ = diag(b, a).
  const Eigen::Matrix2d left = model.perceptCovariance({0.0, 1.5}, head, 0.0);
  const Eigen::Matrix2d turned = model.perceptCovariance({1.5, 0.0}, head, kPi / 2.0);
  for (const Eigen::Matrix2d& m : {left, turned}) {
    EXPECT_NEAR(m(0, 0), 0.000625, 1e-12);
    EXPECT_NEAR(m(1, 1), 0.051546 * 0.051546, 3e-6);
    EXPECT_NEAR(m(0, 1), 0.0, 1e-12);
  }
  // At 45°: Σ = ½(a + b)·[[1, 0], [0, 1]] + ½(a − b)·[[0, 1], [1, 0]] with a = σ_r², b = σ_l².
  const Eigen::Matrix2d diagonal = model.perceptCovariance({1.0606602, 1.0606602}, head, 0.0);
  const double a = diagonal.trace() / 2.0;
  EXPECT_NEAR(diagonal(0, 0), a, 1e-12);
  EXPECT_GT(diagonal(0, 1), 0.0);  // elongated along the bearing (x = y)
}

TEST(CameraSensorModel, PeakFallsWithTheGaussiansArea) {
  CameraSensorModelParameters p;
  p.referenceStdDev = 0.05;
  p.occupiedCount = 2.0F;
  const CameraSensorModel model(CameraModel{}, p);
  // σ₁σ₂ = 0.05·0.025 < 0.05²: full peak.
  EXPECT_FLOAT_EQ(model.perceptPeak({0.05, 0.025}), 2.0F);
  // σ₁σ₂ = 0.1·0.1: 2·0.0025/0.01 = 0.5.
  EXPECT_FLOAT_EQ(model.perceptPeak({0.1, 0.1}), 0.5F);
}

TEST(CameraSensorModel, ClipBeamToRange) {
  Eigen::Vector2d end(4.0, 0.0);
  ASSERT_TRUE(clipBeamToRange({0.5, 0.0}, end, 3.0));
  EXPECT_NEAR(end.x(), 3.0, 1e-12);
  // From (0, 1) towards (4, 1) within √10: x² + 1 = 10, x = 3.
  end = {4.0, 1.0};
  ASSERT_TRUE(clipBeamToRange({0.0, 1.0}, end, std::sqrt(10.0)));
  EXPECT_NEAR(end.x(), 3.0, 1e-12);
  EXPECT_NEAR(end.y(), 1.0, 1e-12);
  end = {2.0, 0.0};
  ASSERT_TRUE(clipBeamToRange({0.5, 0.0}, end, 3.0));
  EXPECT_EQ(end, Eigen::Vector2d(2.0, 0.0));            // inside: unchanged
  EXPECT_FALSE(clipBeamToRange({3.5, 0.0}, end, 3.0));  // starts outside
}

TEST(CameraSensorModel, OutlierFilterNeedsACloseObstacleOnThePrecedingScanline) {
  const std::vector<ScanlinePercept> s{
      freePercept({0.3, 0.0}, {3.0, 0.0}),
      obstacle({0.3, 0.0}, {1.0, 0.0}),   // 1: preceded by a free percept
      obstacle({0.3, 0.0}, {1.0, 0.1}),   // 2: 0.1 m from 1
      obstacle({0.3, 0.0}, {2.5, 0.2}),   // 3: 1.503 m from 2
      obstacle({0.3, 0.0}, {2.5, 0.35}),  // 4: 0.15 m from 3 (3 itself refused does not matter)
      {PerceptClass::Partial, {0.3, 0.0}, {0.3, 0.0}},
      obstacle({0.3, 0.0}, {1.0, 0.5}),  // 6: preceded by a partial percept
  };
  std::vector<bool> accepted;
  CameraSensorModel::outlierFilter(s, 0.2, accepted);
  EXPECT_EQ(accepted, (std::vector<bool>{false, false, true, false, true, false, false}));
  // 0 switches the filter off: every obstacle percept passes.
  CameraSensorModel::outlierFilter(s, 0.0, accepted);
  EXPECT_EQ(accepted, (std::vector<bool>{false, true, true, true, true, false, true}));
}

// The frame of the next tests; robot at the origin heading 0, head at rest.
CameraFrame handFrame() {
  CameraFrame f;
  f.scanlines = {
      // 0: refused (nothing precedes it); 1: accepted, Gaussian at cell (45, 30).
      obstacle({0.3, 0.0}, {1.5, 0.0}),
      obstacle({0.3, 0.0}, {1.5, 0.0}),
      // 2: refused (2.5 m from scanline 1): its column x = 30 stays unknown.
      obstacle({0.0, 0.3}, {0.0, 2.0}),
      // 3: free to 4 m, clipped at max-beam-length 3 m.
      freePercept({0.0, -0.3}, {0.0, -4.0}),
      // 4: partial: nothing.
      {PerceptClass::Partial, {-0.3, 0.3}, {-0.3, 0.3}},
      // 5: refused (preceded by a partial); 6: accepted but 2.5 m > max-obstacle-distance 2 m.
      obstacle({-0.3, 0.0}, {-2.5, 0.0}),
      obstacle({-0.3, 0.0}, {-2.5, 0.0}),
  };
  return f;
}

TEST(CameraSensorModel, OneFrameDrawnByHand) {
  ObstacleGridMap map = testMap();
  CameraSensorModel model(CameraModel{}, oneCellParameters());
  const int frame = map.beginFrame();
  const SensorUpdateStats stats = model.update(map, handFrame(), Pose2{}, 0.5F);

  EXPECT_EQ(stats.obstaclePercepts, 1);
  EXPECT_EQ(stats.outliersFiltered, 3);
  EXPECT_EQ(stats.partialPercepts, 1);
  EXPECT_EQ(stats.tooFar, 1);
  EXPECT_EQ(stats.freePercepts, 1);
  EXPECT_EQ(stats.beamsDrawn, 3);  // scanlines 1, 3, 6

  // Gaussian: Σ = 0.01·I, mean at the centre of cell (45, 30), so Δ² = k² for a cell k cells
  // away. χ²₂(0.95) = 5.991: the offsets with dx² + dy² ≤ 5.991 are 1 + 4 + 4 + 4 + 8 = 21
  // cells. Weight exp(−Δ²/2)·ValueScaling(0.5)·peak(1).
  EXPECT_EQ(stats.cellsOccupied, 21);
  EXPECT_FLOAT_EQ(map.cell(45, 30).occupiedCount(), 0.5F);
  EXPECT_FLOAT_EQ(map.cell(46, 30).occupiedCount(), 0.5F * 0.60653066F);   // Δ² = 1
  EXPECT_FLOAT_EQ(map.cell(46, 31).occupiedCount(), 0.5F * 0.36787944F);   // Δ² = 2
  EXPECT_FLOAT_EQ(map.cell(45, 32).occupiedCount(), 0.5F * 0.13533528F);   // Δ² = 4
  EXPECT_FLOAT_EQ(map.cell(47, 31).occupiedCount(), 0.5F * 0.082084999F);  // Δ² = 5
  EXPECT_FLOAT_EQ(map.cell(47, 32).getValue(), 0.5F);                      // Δ² = 8: outside
  // Counts only, so every touched cell reads p = 1 at reliability 1 (6.3).
  EXPECT_FLOAT_EQ(map.cell(47, 31).getValue(), 1.0F);

  // Beam of scanline 1: from cell 33 (x = 0.3) towards 45; cells 33..42 free, then cell 43 of
  // the Gaussian, occupied this frame, stops it (shading). Free count 6.9: 1 − d/d_max with d
  // in cells from the robot's cell 30, 0.02 per cell, times ValueScaling 0.5.
  EXPECT_TRUE(model.lastDecisions()[1].shaded);
  EXPECT_FLOAT_EQ(map.cell(33, 30).freeCount(), 0.5F * 0.94F);
  EXPECT_FLOAT_EQ(map.cell(42, 30).freeCount(), 0.5F * 0.76F);
  EXPECT_FLOAT_EQ(map.cell(43, 30).freeCount(), 0.0F);  // Gaussian cell, not cleared

  // Scanline 2 refused: nothing drawn in its column.
  for (int y = 33; y <= 50; ++y) {
    EXPECT_EQ(map.cell(30, y).getUpdateIndex(), kNeverUpdated) << y;
  }
  // Scanline 3: from y = −0.3 (cell 27) to the clip at y = −3.0 (cell 0): 28 free cells, cell
  // (30, 0) 30 cells from the robot: (1 − 0.6)·0.5 = 0.2.
  EXPECT_FLOAT_EQ(map.cell(30, 27).freeCount(), 0.5F * 0.94F);
  EXPECT_FLOAT_EQ(map.cell(30, 0).freeCount(), 0.5F * 0.4F);
  // Scanline 6 beyond max-obstacle-distance: a free beam only, ending 2.4477·σ_r = 0.2448 m
  // before the percept at x = −2.2552 (cell 7); cells 5 and 6 around the percept stay unknown,
  // nothing is occupied there.
  EXPECT_GT(map.cell(7, 30).freeCount(), 0.0F);
  EXPECT_EQ(map.cell(6, 30).getUpdateIndex(), kNeverUpdated);
  EXPECT_EQ(map.cell(5, 30).getUpdateIndex(), kNeverUpdated);
  for (const CountGridCell& c : map.cells()) {
    if (c.occupiedCount() > 0.0F) {
      EXPECT_EQ(c.getUpdateIndex(), frame);
    }
  }
  // Total: 21 + 10 + 28 + 21 (cells 27 down to 7) cells updated.
  EXPECT_EQ(stats.cellsFree, 10 + 28 + 21);
}

// free-beam-lateral-scaling: a free beam's cell d from the robot, d·tan σ_pan across the ray at
// one σ of the head's pan error, counts as an obstacle Gaussian that wide would, σ_ref/σ_lat, so
// that the beams of an image turned by a fast pan do not clear a thin obstacle beside them at
// full count.
TEST(CameraSensorModel, FreeBeamCellsOfAFastPanCountLessByTheirLateralDeviation) {
  CameraFrame frame;
  frame.scanlines = {freePercept({0.3, 0.0}, {1.5, 0.0})};
  frame.head.panStdDev = 0.1;  // about 4 rad/s with 25 ms between exposure and joint reading
  // tan 0.1 = 0.1003347: σ_lat = d·0.1003347 passes σ_ref = 0.1 m (one cell) beyond d = 0.9967 m.
  // Cell 33 (d = 0.3 m): full, 0.94·ValueScaling 0.5 = 0.47. Cell 40 (1.0 m): 0.1/0.1003347 =
  // 0.9966644, 0.8·0.5·0.9966644 = 0.3986658. Cell 44 (1.4 m): 0.1/0.1404686 = 0.7119033,
  // 0.72·0.5·0.7119033 = 0.2562852.
  ObstacleGridMap scaled = testMap();
  CameraSensorModel model(CameraModel{}, oneCellParameters());
  scaled.beginFrame();
  model.update(scaled, frame, Pose2{}, 0.5F);
  EXPECT_FLOAT_EQ(scaled.cell(33, 30).freeCount(), 0.47F);
  EXPECT_NEAR(scaled.cell(40, 30).freeCount(), 0.3986658F, 1e-6F);
  EXPECT_NEAR(scaled.cell(44, 30).freeCount(), 0.2562852F, 1e-6F);
  // Off, the thesis' beam: 0.4 and 0.36 whatever the head did.
  CameraSensorModelParameters off = oneCellParameters();
  off.freeBeamLateralScaling = false;
  ObstacleGridMap full = testMap();
  CameraSensorModel thesis(CameraModel{}, off);
  full.beginFrame();
  thesis.update(full, frame, Pose2{}, 0.5F);
  EXPECT_FLOAT_EQ(full.cell(40, 30).freeCount(), 0.4F);
  EXPECT_FLOAT_EQ(full.cell(44, 30).freeCount(), 0.36F);
  // A head at rest keeps the full count.
  frame.head.panStdDev = 0.0;
  ObstacleGridMap rest = testMap();
  rest.beginFrame();
  model.update(rest, frame, Pose2{}, 0.5F);
  EXPECT_FLOAT_EQ(rest.cell(44, 30).freeCount(), 0.36F);
}

TEST(CameraSensorModel, BetaCellNeedsEvidenceBeforeItShades) {
  // OneFrameDrawnByHand's frame on Beta-prior cells (a = 1): the same counts, but
  // p = w·(w + 1)/(w + 2) + (1 − w)·0.5 for a fresh cell given occupied count w.
  ObstacleGridMap map = testMap(1.0F);
  CameraSensorModel model(CameraModel{}, oneCellParameters());
  map.beginFrame();
  const SensorUpdateStats stats = model.update(map, handFrame(), Pose2{}, 0.5F);
  EXPECT_EQ(stats.cellsOccupied, 21);
  EXPECT_FLOAT_EQ(map.cell(47, 31).occupiedCount(), 0.5F * 0.082084999F);
  // Δ² = 5, w = 0.041042: p_beta = 1.041042/2.041042 = 0.510054, p = 0.020934 + 0.479479.
  EXPECT_NEAR(map.cell(47, 31).getValue(), 0.500413F, 1e-6F);
  // Δ² = 1, w = 0.303265: p_beta = 1.303265/2.303265 = 0.565834, p = 0.171596 + 0.348367.
  EXPECT_NEAR(map.cell(46, 30).getValue(), 0.519965F, 1e-6F);
  // No Gaussian cell of this faint first sighting (ValueScaling 0.5) is occupied yet, so the
  // beam of scanline 1 is not shaded: it runs to its percept, skipping the cells the Gaussian
  // updated this frame (UpdateIndex).
  for (const CountGridCell& c : map.cells()) {
    ASSERT_FALSE(c.isOccupied());
  }
  EXPECT_FALSE(model.lastDecisions()[1].shaded);
  EXPECT_FLOAT_EQ(map.cell(42, 30).freeCount(), 0.5F * 0.76F);
  EXPECT_FLOAT_EQ(map.cell(43, 30).freeCount(), 0.0F);
  // Seen again at full reliability the next frame, the centre is occupied and shades:
  // c_occ 0.5 + 1 = 1.5, rel = 0.5 + 1·0.5 = 1, p = 2.5/3.5 = 0.714286.
  map.beginFrame();
  model.update(map, handFrame(), Pose2{}, 1.0F);
  EXPECT_NEAR(map.cell(45, 30).getValue(), 2.5F / 3.5F, 1e-6F);
  EXPECT_TRUE(model.lastDecisions()[1].shaded);
}

TEST(CameraSensorModel, MinOccupiedCountCutsFaintTailsAndSmearedPercepts) {
  CameraSensorModelParameters p = oneCellParameters();
  p.minOccupiedCount = 0.1F;
  CameraSensorModel model(CameraModel{}, p);
  ObstacleGridMap map = testMap();
  map.beginFrame();
  CameraFrame f;
  f.scanlines = {obstacle({0.3, 0.0}, {1.5, 0.0}), obstacle({0.3, 0.0}, {1.5, 0.0})};
  // exp(−Δ²/2) ≥ 0.1 ⇔ Δ² ≤ 2 ln 10 = 4.61: the 21 cells of OneFrameDrawnByHand less the 8 at
  // Δ² = 5.
  EXPECT_EQ(model.update(map, f, Pose2{}, 1.0F).cellsOccupied, 13);
  EXPECT_EQ(map.cell(47, 31).getUpdateIndex(), kNeverUpdated);

  // The head pans fast: σ_pan = 0.6 rad gives σ_lateral = 1.5·tan 0.6 = 1.026 m, σ_radial the
  // floor 0.1 m, peak 0.1²/(0.1·1.026) = 0.0975 < 0.1: no Gaussian, only the free beam, ending
  // 2.4477·0.1 m before the percept at x = 1.255 (cell 43).
  ObstacleGridMap smeared = testMap();
  smeared.beginFrame();
  f.head.panStdDev = 0.6;
  EXPECT_NEAR(model.perceptPeak(model.perceptStdDev({1.5, 0.0}, f.head)), 0.0975F, 1e-4F);
  const SensorUpdateStats stats = model.update(smeared, f, Pose2{}, 1.0F);
  EXPECT_EQ(stats.uncertain, 1);
  EXPECT_EQ(stats.obstaclePercepts, 0);
  EXPECT_EQ(stats.cellsOccupied, 0);
  EXPECT_EQ(stats.cellsFree, 11);  // cells 33..43
  EXPECT_EQ(model.lastDecisions()[1].use, PerceptUse::Uncertain);
  for (const CountGridCell& c : smeared.cells()) {
    ASSERT_FALSE(c.isOccupied());
  }
  EXPECT_EQ(smeared.cell(45, 30).getUpdateIndex(), kNeverUpdated);
}

TEST(CameraSensorModel, PerceptsHiddenBehindANearerObstacleOfThisFrameAreNotBasePoints) {
  CameraSensorModel model(CameraModel{}, oneCellParameters());
  ObstacleGridMap map = testMap();
  map.beginFrame();
  CameraFrame f;
  // A pole at (1, 0) seen by scanlines 0-2; scanlines 3-4 (a tilted image column, 5.1a) report
  // points 2 m ahead, in its shadow, close to each other so that the outlier filter passes
  // them: their line of sight from the robot crosses the pole's Gaussian long before their own
  // (2 m − 2.45·0.1 m − 0.2 m), so they are not drawn; their beams (beside the pole, from
  // y = 0.3) still clear the ground before them.
  f.scanlines = {obstacle({0.3, 0.0}, {1.0, 0.0}), obstacle({0.3, 0.0}, {1.0, 0.0}),
                 obstacle({0.3, 0.0}, {1.0, 0.1}), obstacle({0.3, 0.3}, {2.0, 0.05}),
                 obstacle({0.3, 0.3}, {2.0, 0.0})};
  const SensorUpdateStats stats = model.update(map, f, Pose2{}, 1.0F);
  EXPECT_EQ(stats.obstaclePercepts, 2);
  EXPECT_EQ(stats.hidden, 1);  // scanline 4; scanline 3 is refused by the filter (1.0 m jump)
  EXPECT_EQ(stats.outliersFiltered, 2);
  EXPECT_EQ(model.lastDecisions()[4].use, PerceptUse::Hidden);
  EXPECT_EQ(map.cell(50, 30).getUpdateIndex(), kNeverUpdated);  // (2.0, 0): nothing
  EXPECT_TRUE(model.lastDecisions()[4].beamDrawn);
  // The same percepts without the pole: drawn.
  ObstacleGridMap alone = testMap();
  alone.beginFrame();
  CameraFrame g;
  g.scanlines = {f.scanlines[3], f.scanlines[4]};
  EXPECT_EQ(model.update(alone, g, Pose2{}, 1.0F).obstaclePercepts, 1);
  EXPECT_TRUE(alone.cell(50, 30).isOccupied());

  // An obstacle the map already holds (cell (40, 30), from an earlier frame) hides them too;
  // the refused percept's free beam runs through that cell and weakens it.
  ObstacleGridMap known = testMap();
  known.beginFrame();
  known.cell(40, 30).updateOccupied(2.0F);
  known.cell(40, 30).setUpdateIndex(known.currentUpdateIndex());
  known.beginFrame();
  g.scanlines = {f.scanlines[4], f.scanlines[4]};
  g.scanlines[0].start = g.scanlines[1].start = {0.3, 0.0};
  const SensorUpdateStats hiddenByMap = model.update(known, g, Pose2{}, 1.0F);
  EXPECT_EQ(hiddenByMap.hidden, 1);
  EXPECT_EQ(known.cell(50, 30).getUpdateIndex(), kNeverUpdated);
  // Cell 40 is 10 cells from the robot: free count 1 − 10·0.02 = 0.8.
  EXPECT_FLOAT_EQ(known.cell(40, 30).freeCount(), 0.8F);
}

TEST(CameraSensorModel, EachCellIsUpdatedAtMostOncePerFrame) {
  ObstacleGridMap map = testMap();
  CameraSensorModel model(CameraModel{}, oneCellParameters());
  map.beginFrame();
  model.update(map, handFrame(), Pose2{}, 1.0F);
  std::vector<CountGridCell> before(map.cells().begin(), map.cells().end());
  // The same percepts again in the same frame (same UpdateIndex) change nothing.
  const SensorUpdateStats again = model.update(map, handFrame(), Pose2{}, 1.0F);
  EXPECT_EQ(again.cellsFree, 0);
  EXPECT_EQ(again.cellsOccupied, 0);
  for (std::size_t i = 0; i < before.size(); ++i) {
    ASSERT_EQ(map.cells()[i].freeCount(), before[i].freeCount()) << i;
    ASSERT_EQ(map.cells()[i].occupiedCount(), before[i].occupiedCount()) << i;
  }
  // Overlapping Gaussians of neighbouring scanlines give each cell the larger weight, once:
  // two percepts one cell apart, cell (46, 30) is 0 from the second and 1 from the first.
  ObstacleGridMap overlap = testMap();
  overlap.beginFrame();
  CameraFrame f;
  f.scanlines = {obstacle({0.3, 0.0}, {1.5, 0.0}), obstacle({0.3, 0.0}, {1.5, 0.0}),
                 obstacle({0.3, 0.0}, {1.6, 0.0})};
  model.update(overlap, f, Pose2{}, 1.0F);
  EXPECT_FLOAT_EQ(overlap.cell(46, 30).occupiedCount(), 1.0F);
  EXPECT_FLOAT_EQ(overlap.cell(45, 30).occupiedCount(), 1.0F);
  EXPECT_FLOAT_EQ(overlap.cell(47, 30).occupiedCount(), 0.60653066F);
}

TEST(CameraSensorModel, FreeBeamsStopBehindAnObstacleOfThisFrame) {
  ObstacleGridMap map = testMap();
  CameraSensorModel model(CameraModel{}, oneCellParameters());
  map.beginFrame();
  CameraFrame f;
  // An obstacle at (1.5, 0), then a free scanline along the same line to 2.9 m, drawn after
  // it in the frame: it stops at the Gaussian's first occupied cell, nothing behind is cleared.
  f.scanlines = {obstacle({0.3, 0.0}, {1.5, 0.0}), obstacle({0.3, 0.0}, {1.5, 0.0}),
                 freePercept({0.3, 0.0}, {2.9, 0.0})};
  const SensorUpdateStats stats = model.update(map, f, Pose2{}, 1.0F);
  EXPECT_EQ(stats.beamsShaded, 2);
  EXPECT_TRUE(model.lastDecisions()[2].shaded);
  for (int x = 48; x <= 59; ++x) {
    EXPECT_EQ(map.cell(x, 30).getUpdateIndex(), kNeverUpdated) << x;  // the shadow
  }
  EXPECT_FLOAT_EQ(map.cell(45, 30).freeCount(), 0.0F);
}

TEST(CameraSensorModel, RobotPoseMovesTheDrawingIntoTheWorld) {
  ObstacleGridMap map = testMap();
  CameraSensorModel model(CameraModel{}, oneCellParameters());
  map.beginFrame();
  CameraFrame f;
  f.scanlines = {obstacle({0.3, 0.0}, {1.0, 0.0}), obstacle({0.3, 0.0}, {1.0, 0.0})};
  // Robot at (−1, −1) heading π/2: the percept 1 m ahead lies at (−1, 0), cell (20, 30).
  model.update(map, f, Pose2{-1.0, -1.0, kPi / 2.0}, 1.0F);
  EXPECT_FLOAT_EQ(map.cell(20, 30).occupiedCount(), 1.0F);
  EXPECT_GT(map.cell(20, 24).freeCount(), 0.0F);  // the beam from (−1, −0.7) upwards
}

TEST(CameraSensorModel, ValidateRefusesBadFrames) {
  CameraFrame good = handFrame();
  EXPECT_EQ(CameraSensorModel::validate(good), nullptr);
  CameraFrame f = good;
  f.scanlines[3].point.x() = std::nan("");
  EXPECT_STREQ(CameraSensorModel::validate(f), "scanline percept start or point is not finite");
  f = good;
  f.head.tiltStdDev = -0.1;
  EXPECT_NE(CameraSensorModel::validate(f), nullptr);
  f = good;
  f.scanlines[0].kind = static_cast<PerceptClass>(7);
  EXPECT_STREQ(CameraSensorModel::validate(f), "scanline percept of unknown class");
  f = good;
  f.fieldOfView.corners[2].y() = std::numeric_limits<double>::infinity();
  EXPECT_NE(CameraSensorModel::validate(f), nullptr);
  f = good;
  f.time = std::nan("");
  EXPECT_NE(CameraSensorModel::validate(f), nullptr);
  f = good;
  f.scanlines.resize(kMaxScanlines, good.scanlines[0]);
  EXPECT_EQ(CameraSensorModel::validate(f), nullptr);
  f.scanlines.push_back(good.scanlines[0]);
  EXPECT_STREQ(CameraSensorModel::validate(f), "too many scanlines in one frame (at most 4096)");
}

}  // namespace
}  // namespace grid
