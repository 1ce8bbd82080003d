// GridMapDrawings of 6.1.4 against cell counts and values worked out by hand.
#include <gtest/gtest.h>

#include <numbers>

#include "grid/drawing_beam.hpp"
#include "grid/drawing_ellipse.hpp"
#include "grid/drawing_gaussian.hpp"
#include "grid/drawing_rectangle.hpp"

namespace grid {
namespace {

constexpr double kPi = std::numbers::pi;

// 41 × 41 cells of 0.1 m with the world origin at the centre of cell (20, 20).
template <class Cell>
GridMap<Cell> centredMap(const Cell& prototype = Cell{}) {
  return GridMap<Cell>(GridMapBase::covering({-2.05, -2.05}, {4.1, 4.1}, 0.1), prototype);
}

template <class Cell>
int countAbove(const GridMap<Cell>& map, float threshold) {
  int n = 0;
  for (const Cell& c : map.cells()) {
    n += c.getValue() > threshold ? 1 : 0;
  }
  return n;
}

TEST(DrawBeam, FreeCellsWeightedByEquation6_9AndOccupiedEnd) {
  GridMap<CountGridCell> map(20, 1, 0.1, Eigen::Isometry2d::Identity());
  BeamParameters beam;
  beam.robotPosition = {0.05, 0.05};
  beam.maxTrustedDistance = 2.0;
  beam.isObstacle = true;
  const BeamResult r = drawBeam(map, {0.05, 0.05}, {1.05, 0.05}, beam, MergeCount{});
  EXPECT_EQ(r.cellsUpdated, 11);
  EXPECT_FALSE(r.shaded);
  // Cell i is 0.1·i m from the robot: rel_d = 1 − 0.1·i/2 = 1 − 0.05·i.
  EXPECT_FLOAT_EQ(map.cell(0, 0).freeCount(), 1.0F);  // start cell always free
  EXPECT_FLOAT_EQ(map.cell(4, 0).freeCount(), 0.8F);
  EXPECT_FLOAT_EQ(map.cell(9, 0).freeCount(), 0.55F);
  EXPECT_FLOAT_EQ(map.cell(10, 0).occupiedCount(), 0.5F);  // end cell, IsObstacle
  EXPECT_FLOAT_EQ(map.cell(10, 0).freeCount(), 0.0F);
  EXPECT_FLOAT_EQ(map.cell(11, 0).getValue(), 0.5F);  // nothing beyond the end
}

TEST(DrawBeam, ValueScalingAndMaxTrustedDistance) {
  GridMap<CountGridCell> map(20, 1, 0.1, Eigen::Isometry2d::Identity());
  BeamParameters beam;
  beam.robotPosition = {0.05, 0.05};
  beam.maxTrustedDistance = 0.5;
  DrawOptions options;
  options.valueScaling = 0.5F;  // e.g. localization reliability
  drawBeam(map, {0.05, 0.05}, {1.05, 0.05}, beam, MergeCount{}, options);
  EXPECT_FLOAT_EQ(map.cell(0, 0).freeCount(), 0.5F);
  EXPECT_FLOAT_EQ(map.cell(2, 0).freeCount(), 0.3F);  // (1 − 0.2/0.5)·0.5
  EXPECT_FLOAT_EQ(map.cell(7, 0).freeCount(), 0.0F);  // beyond d_max: weight 0
}

TEST(DrawBeam, StopsBehindAnOccupiedCellOfThisFrame) {
  GridMap<CountGridCell> map(20, 1, 0.1, Eigen::Isometry2d::Identity());
  const int frame = map.beginFrame();
  DrawOptions options;
  options.updateIndex = frame;
  // An obstacle found earlier this frame at cell 5.
  mergeCell(map.cell(5, 0), 3.0F, MergeCount{}, options.mergeOptions());
  BeamParameters beam;
  beam.robotPosition = {0.05, 0.05};
  beam.maxTrustedDistance = 4.0;
  const BeamResult r = drawBeam(map, {0.05, 0.05}, {1.55, 0.05}, beam, MergeCount{}, options);
  EXPECT_TRUE(r.shaded);
  EXPECT_EQ(r.stopCell, CellIndex(5, 0));
  EXPECT_EQ(r.cellsUpdated, 5);
  EXPECT_GT(map.cell(4, 0).freeCount(), 0.0F);
  EXPECT_FLOAT_EQ(map.cell(5, 0).occupiedCount(), 3.0F);  // not cleared
  for (int x = 6; x <= 15; ++x) {
    EXPECT_FLOAT_EQ(map.cell(x, 0).getValue(), 0.5F) << x;  // the shadow
    EXPECT_EQ(map.cell(x, 0).getUpdateIndex(), kNeverUpdated);
  }
  // A second beam over the same cells this frame updates nothing twice.
  GridMap<CountGridCell> fresh(20, 1, 0.1, Eigen::Isometry2d::Identity());
  const int f2 = fresh.beginFrame();
  DrawOptions o2;
  o2.updateIndex = f2;
  drawBeam(fresh, {0.05, 0.05}, {0.55, 0.05}, beam, MergeCount{}, o2);
  drawBeam(fresh, {0.05, 0.05}, {0.55, 0.05}, beam, MergeCount{}, o2);
  EXPECT_FLOAT_EQ(fresh.cell(0, 0).freeCount(), 1.0F);
}

TEST(DrawBeam, ClipsAtTheMapBorderWithoutError) {
  GridMap<CountGridCell> map(10, 10, 0.1, Eigen::Isometry2d::Identity());
  BeamParameters beam;
  beam.robotPosition = {-1.0, 0.55};
  beam.maxTrustedDistance = 4.0;
  beam.isObstacle = true;
  const BeamResult r = drawBeam(map, {-1.0, 0.55}, {2.0, 0.55}, beam, MergeCount{});
  EXPECT_EQ(r.cellsUpdated, 10);  // only the 10 cells of row 5 inside the map
  EXPECT_GT(map.cell(9, 5).freeCount(), 0.0F);
  EXPECT_FLOAT_EQ(map.cell(9, 5).occupiedCount(), 0.0F);  // the end lies outside the map
  const BeamResult outside = drawBeam(map, {-3.0, -3.0}, {-2.0, -1.0}, beam, MergeCount{});
  EXPECT_EQ(outside.cellsUpdated, 0);
}

TEST(DrawBeam, BayesMergeWithProbabilityValues) {
  GridMap<GridCellBase> map(10, 1, 0.1, Eigen::Isometry2d::Identity());
  BeamParameters beam;
  beam.robotPosition = {0.05, 0.05};
  beam.maxTrustedDistance = 1e9;  // every cell fully trusted
  beam.isObstacle = true;
  beam.freeValue = 0.4F;
  beam.occupiedValue = 0.7F;
  drawBeam(map, {0.05, 0.05}, {0.55, 0.05}, beam, MergeBayes{});
  EXPECT_NEAR(map.cell(2, 0).getValue(), 0.4F, 1e-5F);
  EXPECT_NEAR(map.cell(5, 0).getValue(), 0.7F, 1e-5F);
}

TEST(DrawCircle, CellCountByHand) {
  auto map = centredMap<GridCellBase>();
  // Radius 0.25 m at a cell centre: offsets (i, j)·0.1 with i² + j² ≤ 6.25: 5 + 2·5 + 2·3 = 21.
  EXPECT_EQ(drawCircle(map, {0.0, 0.0}, 0.25, 0.9F, MergeOverwrite{}), 21);
  EXPECT_EQ(countAbove(map, 0.8F), 21);
  EXPECT_FLOAT_EQ(map.cell(22, 21).getValue(), 0.9F);  // (2, 1): 5 ≤ 6.25
  EXPECT_FLOAT_EQ(map.cell(22, 22).getValue(), 0.5F);  // (2, 2): 8 > 6.25
}

TEST(DrawEllipse, CellCountByHandAndRotationBy90SwapsAxes) {
  auto map = centredMap<GridCellBase>();
  // Semi-axes 0.35 × 0.15: j = 0 → |i| ≤ 3 (7 cells); j = ±1 → (i/3.5)² ≤ 5/9 → |i| ≤ 2 (5 each).
  const Ellipse ellipse{{0.0, 0.0}, {0.35, 0.15}, 0.0};
  EXPECT_EQ(drawEllipse(map, ellipse, 0.9F, MergeOverwrite{}), 17);
  EXPECT_FLOAT_EQ(map.cell(23, 20).getValue(), 0.9F);
  EXPECT_FLOAT_EQ(map.cell(20, 23).getValue(), 0.5F);

  auto rotated = centredMap<GridCellBase>();
  auto swapped = centredMap<GridCellBase>();
  drawEllipse(rotated, Ellipse{{0.03, -0.11}, {0.55, 0.21}, kPi / 2.0}, 0.9F, MergeOverwrite{});
  drawEllipse(swapped, Ellipse{{0.03, -0.11}, {0.21, 0.55}, 0.0}, 0.9F, MergeOverwrite{});
  int differences = 0;
  for (std::size_t i = 0; i < rotated.cellCount(); ++i) {
    differences += rotated.cells()[i].getValue() != swapped.cells()[i].getValue() ? 1 : 0;
  }
  EXPECT_EQ(differences, 0);
  EXPECT_GT(countAbove(rotated, 0.8F), 30);
  // The thesis' parameters: diameter 0.3 stretched by (a, b) = (7/3, 1) is the same ellipse.
  const Ellipse thesis = Ellipse::fromThesis({0.0, 0.0}, 0.3, 7.0 / 3.0, 1.0, 0.0);
  EXPECT_NEAR(thesis.semiAxes.x(), 0.35, 1e-12);
  EXPECT_NEAR(thesis.semiAxes.y(), 0.15, 1e-12);
}

TEST(DrawEllipse, ClipsAtTheBorder) {
  auto map = centredMap<GridCellBase>();
  // A circle of radius 0.25 around the corner cell's centre: only the quarter inside, i, j ≥ 0
  // with i² + j² ≤ 6.25: 3 + 3 + 2 = 8 cells.
  EXPECT_EQ(drawCircle(map, map.cellCentreToWorld({0, 0}), 0.25, 0.9F, MergeOverwrite{}), 8);
}

TEST(GaussianHelpers, ChiSquareAndCovarianceByHand) {
  EXPECT_NEAR(chiSquare2Quantile(0.95), 5.991465, 1e-6);
  EXPECT_NEAR(chiSquare2Quantile(0.75), 2.772589, 1e-6);  // −2 ln 0.25
  // 6.22-6.24: d = 0.1, a = 1, b = 2, α = 90°: Σ₀ = diag(0.01, 0.04) turned into diag(0.04, 0.01).
  const Eigen::Matrix2d sigma = covarianceFromShape(0.1, 1.0, 2.0, kPi / 2.0);
  EXPECT_NEAR(sigma(0, 0), 0.04, 1e-12);
  EXPECT_NEAR(sigma(1, 1), 0.01, 1e-12);
  EXPECT_NEAR(sigma(0, 1), 0.0, 1e-12);
  // 45°: Σ = R diag(0.04, 0.01) Rᵀ = [[0.025, 0.015], [0.015, 0.025]].
  const Eigen::Matrix2d diagonal = covarianceFromShape(0.1, 2.0, 1.0, kPi / 4.0);
  EXPECT_NEAR(diagonal(0, 0), 0.025, 1e-12);
  EXPECT_NEAR(diagonal(0, 1), 0.015, 1e-12);
  const Ellipse e = gaussianEllipse({0.0, 0.0}, diagonal, 0.95);
  EXPECT_NEAR(std::abs(std::cos(e.angle)), std::cos(kPi / 4.0), 1e-9);  // 6.20
  EXPECT_NEAR(e.semiAxes.x(), 0.2 * std::sqrt(5.991465), 1e-6);         // sqrt(λ₁)·sqrt(χ²)
  EXPECT_NEAR(e.semiAxes.y(), 0.1 * std::sqrt(5.991465), 1e-6);
  EXPECT_NEAR(diameterForQuantile(0.1, 0.75), 0.1 * std::sqrt(2.772589), 1e-7);
}

TEST(DrawGaussian, PeaksAtTheMeanAndIsSymmetric) {
  auto map = centredMap<GridCellBase>(GridCellBase{});
  for (GridCellBase& c : map.cells()) {
    c.setValue(0.0F);
  }
  GaussianParameters g;
  g.mean = {0.0, 0.0};
  g.covariance = Eigen::Vector2d(0.01, 0.04).asDiagonal();  // σx = 0.1, σy = 0.2
  g.quantile = 0.95;
  drawGaussian(map, g, 1.0F, MergeOverwrite{});
  EXPECT_FLOAT_EQ(map.cell(20, 20).getValue(), 1.0F);
  // One σ along x: Δ² = 1 → e^−0.5 = 0.606531; along y one σ is two cells.
  EXPECT_NEAR(map.cell(21, 20).getValue(), 0.606531F, 1e-6F);
  EXPECT_NEAR(map.cell(20, 22).getValue(), 0.606531F, 1e-6F);
  // Outside the 95 % bound (Δ² = 9 > 5.99) nothing is drawn.
  EXPECT_FLOAT_EQ(map.cell(23, 20).getValue(), 0.0F);
  float peak = 0.0F;
  for (int y = 0; y < map.sizeY(); ++y) {
    for (int x = 0; x < map.sizeX(); ++x) {
      const float v = map.cell(x, y).getValue();
      peak = std::max(peak, v);
      EXPECT_FLOAT_EQ(v, map.cell(40 - x, y).getValue());  // mirror in x
      EXPECT_FLOAT_EQ(v, map.cell(x, 40 - y).getValue());  // mirror in y
    }
  }
  EXPECT_FLOAT_EQ(peak, map.cell(20, 20).getValue());
}

TEST(DrawGaussian, BayesMergeScalesTowardsUnknownAndRefusesSingularCovariance) {
  auto map = centredMap<GridCellBase>();
  GaussianParameters g;
  g.covariance = Eigen::Vector2d(0.01, 0.01).asDiagonal();
  DrawOptions options;
  options.valueScaling = 0.5F;
  drawGaussian(map, g, 0.9F, MergeBayes{}, options);
  // At the mean: measurement 0.5 + 0.5·(0.9 − 0.5) = 0.7 merged into 0.5 → 0.7.
  EXPECT_NEAR(map.cell(20, 20).getValue(), 0.7F, 1e-6F);
  g.covariance = Eigen::Matrix2d::Zero();
  EXPECT_EQ(drawGaussian(map, g, 0.9F, MergeBayes{}), 0);
}

TEST(DrawRectangle, CellCountByHandAndRotation) {
  auto map = centredMap<GridCellBase>();
  // 0.45 × 0.25 m: |u| ≤ 0.225 → 5 columns, |v| ≤ 0.125 → 3 rows.
  EXPECT_EQ(drawRectangle(map, Rectangle{{0.0, 0.0}, {0.45, 0.25}, 0.0}, 1.0F, MergeOverwrite{}),
            15);
  EXPECT_FLOAT_EQ(map.cell(22, 21).getValue(), 1.0F);
  EXPECT_FLOAT_EQ(map.cell(21, 22).getValue(), 0.5F);
  auto rotated = centredMap<GridCellBase>();
  drawRectangle(rotated, Rectangle{{0.0, 0.0}, {0.45, 0.25}, kPi / 2.0}, 1.0F, MergeOverwrite{});
  EXPECT_FLOAT_EQ(rotated.cell(21, 22).getValue(), 1.0F);
  EXPECT_FLOAT_EQ(rotated.cell(22, 21).getValue(), 0.5F);
  EXPECT_EQ(countAbove(rotated, 0.9F), 15);
}

TEST(Drawings, UpdateIndexLetsACellBeDrawnOncePerFrame) {
  auto map = centredMap<CountGridCell>();
  const int frame = map.beginFrame();
  DrawOptions options;
  options.updateIndex = frame;
  drawCircle(map, {0.0, 0.0}, 0.15, 1.0F, MergeCount{}, options);
  drawCircle(map, {0.0, 0.0}, 0.15, 1.0F, MergeCount{}, options);
  EXPECT_FLOAT_EQ(map.cell(20, 20).occupiedCount(), 1.0F);
  EXPECT_EQ(map.cell(20, 20).getUpdateIndex(), frame);
}

}  // namespace
}  // namespace grid
