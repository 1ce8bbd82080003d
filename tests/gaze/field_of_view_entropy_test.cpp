// Field of view entropy (6.3.4, 6.36): the weight functions at hand points, the weighted mean
// over a small ellipse worked out cell by cell, off-map cells, the sub-lattice for large views,
// and the simulated view's ellipse from the camera's opening angles.
#include "gaze/field_of_view_entropy.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gaze {
namespace {

TEST(FieldOfViewEntropy, WeightFunctions) {
  // 6.36's 1 − Δ, clamped at 0 (errata).
  EXPECT_DOUBLE_EQ(foveWeight(FoveWeight::Clamped, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(foveWeight(FoveWeight::Clamped, 0.25), 0.75);
  EXPECT_DOUBLE_EQ(foveWeight(FoveWeight::Clamped, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(foveWeight(FoveWeight::Clamped, 1.5), 0.0);
  // exp(−Δ²/2): exp(−0.125) = 0.882497 at Δ = 0.5, exp(−0.5) = 0.606531 at the edge.
  EXPECT_NEAR(foveWeight(FoveWeight::Gaussian, 0.5), 0.882497, 1e-6);
  EXPECT_NEAR(foveWeight(FoveWeight::Gaussian, 1.0), 0.606531, 1e-6);
  EXPECT_EQ(foveWeight(FoveWeight::Gaussian, 1.01), 0.0);
}

// 20 × 20 cells of 5 cm with the map frame on the world frame.
grid::EntropyCellMap smallMap(float value) {
  grid::EntropyCellMap map(20, 20, 0.05, Eigen::Isometry2d::Identity());
  for (grid::EntropyCell& c : map.cells()) {
    c.setValue(value);
  }
  return map;
}

// A circle of 1.5 cells about the centre of cell (10, 10): the lattice points inside are the
// centre (Δ = 0), its four edge neighbours (Δ = 1/1.5 = 0.666667) and four corner neighbours
// (Δ = √2/1.5 = 0.942809); the next ring (Δ = 2/1.5) is outside. n = 9.
constexpr double kCentre = 10.5 * 0.05;
const grid::Ellipse kCircle{{kCentre, kCentre}, {0.075, 0.075}, 0.0};

TEST(FieldOfViewEntropy, WeightedMeanOfASmallEllipseByHand) {
  const FieldOfViewEntropy fove{grid::CameraModel{}};
  // Uniform 1 bit, clamped weight: Σ w = 1 + 4·(1/3) + 4·(1 − 0.942809) = 2.562097;
  // 6.36 divides by n = 9: 0.284677.
  const grid::EntropyCellMap uniform = smallMap(1.0F);
  FoveResult r = fove.evaluate(uniform, kCircle, FoveWeight::Clamped);
  EXPECT_EQ(r.cells, 9);
  EXPECT_EQ(r.samples, 9);
  EXPECT_NEAR(r.weightSum, 2.562097, 1e-6);
  EXPECT_NEAR(r.mean, 0.284677, 1e-6);
  // Gaussian weight: Σ = 1 + 4·exp(−0.222222) + 4·exp(−0.444444) = 6.767671; /9 = 0.751963.
  r = fove.evaluate(uniform, kCircle, FoveWeight::Gaussian);
  EXPECT_NEAR(r.mean, 0.751963, 1e-6);
  // Only the centre cell has entropy: 1·1/9.
  grid::EntropyCellMap centre = smallMap(0.0F);
  centre.cell(10, 10).setValue(1.0F);
  EXPECT_NEAR(fove.evaluate(centre, kCircle, FoveWeight::Clamped).mean, 1.0 / 9.0, 1e-9);
  // Rotation and a different y semi-axis: an ellipse 2.5 × 0.5 cells along x sees the centre
  // row only (0.5 cells leaves the rows above and below out).
  const grid::Ellipse thin{{kCentre, kCentre}, {0.125, 0.025}, 0.0};
  EXPECT_EQ(fove.evaluate(uniform, thin, FoveWeight::Clamped).cells, 5);
  const grid::Ellipse upright{{kCentre, kCentre}, {0.125, 0.025}, M_PI / 2};
  centre.cell(10, 12).setValue(1.0F);  // two cells up: inside the upright one (Δ = 0.8)
  EXPECT_NEAR(fove.evaluate(centre, upright, FoveWeight::Clamped).mean, (1.0 + 0.2) / 5.0, 1e-6);
}

TEST(FieldOfViewEntropy, CellsOffTheMapCountAsNothingToLearn) {
  const FieldOfViewEntropy fove{grid::CameraModel{}};
  const grid::EntropyCellMap uniform = smallMap(1.0F);
  // The same circle about cell (0, 0): the five lattice points with x = −1 or y = −1 are off
  // the map. In the map: the centre (1), two edge neighbours (1/3 each), one corner
  // (0.057191): 1.723858 / 9 = 0.191540.
  const grid::Ellipse corner{{0.025, 0.025}, {0.075, 0.075}, 0.0};
  const FoveResult r = fove.evaluate(uniform, corner, FoveWeight::Clamped);
  EXPECT_EQ(r.cells, 9);
  EXPECT_EQ(r.samples, 4);
  EXPECT_NEAR(r.mean, 0.191540, 1e-6);
}

TEST(FieldOfViewEntropy, LargeViewsAreSampledOnASubLattice) {
  grid::EntropyCellMap map(200, 200, 0.05, Eigen::Isometry2d::Identity());
  for (grid::EntropyCell& c : map.cells()) {
    c.setValue(1.0F);
  }
  // A 2 m × 1.5 m ellipse: π·40·30 = 3770 cells. The mean of 1 − Δ over a disc is 1/3.
  const grid::Ellipse big{{5.0, 5.0}, {2.0, 1.5}, 0.4};
  const FieldOfViewEntropy all{grid::CameraModel{}, 1000000};
  const FieldOfViewEntropy sampled{grid::CameraModel{}, 256};
  const FoveResult full = all.evaluate(map, big, FoveWeight::Clamped);
  const FoveResult part = sampled.evaluate(map, big, FoveWeight::Clamped);
  EXPECT_NEAR(full.cells, 3770, 40);
  EXPECT_NEAR(full.mean, 1.0 / 3.0, 0.005);
  EXPECT_LT(part.samples, 400);
  EXPECT_NEAR(part.mean, full.mean, 0.02);
}

TEST(FieldOfViewEntropy, ViewFromTheCameraOpeningAngles) {
  // Camera 0.5 m high, 60° × 46°. Looking at (1, 0): tilt = atan(0.5/1) = 0.463648.
  // Lower image edge: the ray 0.401450 rad further down, (cos t − sin t·tan 23°, ·,
  // −sin t − cos t·tan 23°) = (0.704598, 0, −0.826872) hits the ground at x = 0.426039, so the
  // radial semi-axis is 1 − 0.426039 = 0.573961. Image side at the centre row:
  // y = tan 30°·h/sin t = 0.577350·0.5/0.447214 = 0.645499.
  const FieldOfViewEntropy fove{grid::CameraModel{}};
  const FoveView v = fove.view({1.0, 0.0}, grid::Pose2{});
  EXPECT_NEAR(v.head.pan, 0.0, 1e-12);
  EXPECT_NEAR(v.head.tilt, 0.463648, 1e-6);
  EXPECT_NEAR(v.focusRobot.x(), 1.0, 1e-9);
  EXPECT_NEAR(v.ellipse.semiAxes.x(), 0.573961, 1e-5);
  EXPECT_NEAR(v.ellipse.semiAxes.y(), 0.645499, 1e-5);
  // Placed at the robot's pose: robot at (1, 1) facing +y, the view 1 m ahead at (1, 2).
  const FoveView w = fove.view({1.0, 0.0}, grid::Pose2{1.0, 1.0, M_PI / 2});
  EXPECT_NEAR(w.ellipse.centre.x(), 1.0, 1e-9);
  EXPECT_NEAR(w.ellipse.centre.y(), 2.0, 1e-9);
  EXPECT_NEAR(w.ellipse.angle, M_PI / 2, 1e-12);
  // A target beyond the pan limit is looked at with the pan clamped: the view is where the
  // camera really looks, not at the target.
  const FoveView behind = fove.view({-1.0, 0.1}, grid::Pose2{});
  EXPECT_NEAR(behind.head.pan, 1.9, 1e-12);
  EXPECT_NEAR(std::atan2(behind.focusRobot.y(), behind.focusRobot.x()), 1.9, 1e-9);
}

}  // namespace
}  // namespace gaze
