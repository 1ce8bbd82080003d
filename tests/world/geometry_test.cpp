// Footprints, shadows, occlusion and the truth grid against geometry worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "grid/field_geometry.hpp"
#include "world/footprint.hpp"
#include "world/ground_truth.hpp"
#include "world/occlusion.hpp"
#include "world/random.hpp"
#include "world/shadow.hpp"

namespace world {
namespace {

TEST(Footprint, ContactWithDiscAndRectangle) {
  const Footprint disc = Footprint::circle({1.0, 0.0}, 0.5);
  EXPECT_NEAR(disc.contact({3.0, 0.0}).distance, 1.5, 1e-12);
  EXPECT_NEAR(disc.contact({1.0, 0.2}).distance, -0.3, 1e-12);
  EXPECT_NEAR(disc.contact({1.0, 2.0}).normal.y(), 1.0, 1e-12);
  // 2 m × 1 m rectangle turned by 90°: its long side runs along y.
  const Footprint box = Footprint::rectangle({0.0, 0.0}, {2.0, 1.0}, M_PI / 2.0);
  EXPECT_TRUE(box.contains({0.0, 0.9}));
  EXPECT_FALSE(box.contains({0.9, 0.0}));
  EXPECT_NEAR(box.contact({0.0, 3.0}).distance, 2.0, 1e-12);
  // Off the corner (0.5, 1): the point (1.5, 2) is √2 away.
  EXPECT_NEAR(box.contact({1.5, 2.0}).distance, std::sqrt(2.0), 1e-12);
  // Inside: 0.1 from the side x = 0.5, leaving along +x.
  const Contact inside = box.contact({0.4, 0.0});
  EXPECT_NEAR(inside.distance, -0.1, 1e-12);
  EXPECT_NEAR(inside.normal.x(), 1.0, 1e-12);
  EXPECT_NEAR(separation(disc, Footprint::circle({3.0, 0.0}, 0.5)), 1.0, 1e-12);
  EXPECT_NEAR(separation(disc, box), 1.0 - 0.5 - 0.5, 1e-12);
}

TEST(Shadow, CylinderLowerThanTheCamera) {
  // Pole at 1.5 m, r = 0.05 m, h = 0.25 m under a camera at 0.5 m: the top projects with
  // k = 0.5 / (0.5 − 0.25) = 2, the shadow reaches from 1.45 m to 2 · 1.55 = 3.1 m.
  const Shadow s = Shadow::cast(Footprint::circle({1.5, 0.0}, 0.05), 0.25, 1.0, 0.5, 4.5);
  double in = 0.0;
  double out = 0.0;
  ASSERT_TRUE(s.clip({0.0, 0.0}, {1.0, 0.0}, in, out));
  EXPECT_NEAR(in, 1.45, 1e-9);
  EXPECT_NEAR(out, 3.1, 1e-9);
  // 0.04 m aside: in at 1.5 − √(0.05² − 0.04²) = 1.47, out through the top disc (3, 0) of
  // radius 0.1 at 3 + √(0.1² − 0.04²) = 3.091652.
  ASSERT_TRUE(s.clip({0.0, 0.04}, {1.0, 0.0}, in, out));
  EXPECT_NEAR(in, 1.47, 1e-9);
  EXPECT_NEAR(out, 3.091652, 1e-6);
  // 0.07 m aside misses the pole but not its shadow: in through the tangent from the origin,
  // y = x·tan(asin(0.05 / 1.5)) = 0.0333519·x, at x = 2.098831; out through the top disc at
  // 3 + √(0.1² − 0.07²) = 3.071414.
  ASSERT_TRUE(s.clip({0.0, 0.07}, {1.0, 0.0}, in, out));
  EXPECT_NEAR(in, 2.098831, 1e-5);
  EXPECT_NEAR(out, 3.071414, 1e-6);
  EXPECT_TRUE(s.contains({2.5, 0.0}));
  EXPECT_FALSE(s.contains({3.2, 0.0}));
  EXPECT_FALSE(s.contains({2.0, 0.1}));  // beyond the tangent 0.0667 m at x = 2
  EXPECT_FALSE(s.clip({0.0, 0.2}, {1.0, 0.0}, in, out));
}

TEST(Shadow, ObjectAsTallAsTheCameraHidesEverythingBehindWithinReach) {
  const Shadow s = Shadow::cast(Footprint::circle({1.5, 0.0}, 0.05), 0.6, 1.0, 0.5, 4.5);
  double in = 0.0;
  double out = 0.0;
  ASSERT_TRUE(s.clip({0.0, 0.0}, {1.0, 0.0}, in, out));
  EXPECT_NEAR(in, 1.45, 1e-9);
  EXPECT_GT(out, 4.5);
  EXPECT_TRUE(s.contains({4.4, 0.0}));
  // The shadow keeps the pole's angular width: at 4 m it is 4·tan(asin(1/30)) = 0.1334 m wide.
  EXPECT_TRUE(s.contains({4.0, 0.13}));
  EXPECT_FALSE(s.contains({4.0, 0.14}));
}

TEST(Shadow, BoxIsTheHullOfItsCornersAndTheirProjections) {
  // 0.4 m box at 2 m, h = 0.25 m, k = 2: hull of (1.8, ±0.2), (2.2, ±0.2) and (3.6, ±0.4),
  // (4.4, ±0.4). Along y = 0.3 the line enters through (1.8, 0.2)-(3.6, 0.4) at x = 2.7 and
  // leaves through x = 4.4.
  const Shadow s =
      Shadow::cast(Footprint::rectangle({2.0, 0.0}, {0.4, 0.4}, 0.0), 0.25, 1.0, 0.5, 4.5);
  double in = 0.0;
  double out = 0.0;
  ASSERT_TRUE(s.clip({0.0, 0.0}, {1.0, 0.0}, in, out));
  EXPECT_NEAR(in, 1.8, 1e-9);
  EXPECT_NEAR(out, 4.4, 1e-9);
  ASSERT_TRUE(s.clip({0.0, 0.3}, {1.0, 0.0}, in, out));
  EXPECT_NEAR(in, 2.7, 1e-9);
  EXPECT_NEAR(out, 4.4, 1e-9);
  EXPECT_FALSE(s.clip({0.0, 0.45}, {1.0, 0.0}, in, out));
}

TEST(Shadow, ConeShadowIsShorterAndNarrower) {
  // Pylon r = 0.1 m, h = 0.3 m, top radius 0.02 m: the apex region projects with k = 2.5 to
  // a disc of 0.05 m at 3.75 m, so the shadow ends at 3.8 m.
  const Shadow s = Shadow::cast(Footprint::circle({1.5, 0.0}, 0.1), 0.3, 0.2, 0.5, 4.5);
  double in = 0.0;
  double out = 0.0;
  ASSERT_TRUE(s.clip({0.0, 0.0}, {1.0, 0.0}, in, out));
  EXPECT_NEAR(in, 1.4, 1e-9);
  EXPECT_NEAR(out, 3.8, 1e-9);
}

TEST(OcclusionScene, NearerShadowComesFirstAndHidesTheFartherPole) {
  std::vector<WorldObject> objects(2);
  objects[0].id = 0;
  objects[0].footprint = Footprint::circle({3.0, 1.0}, 0.05);  // world frame
  objects[0].height = 0.6;
  objects[1].id = 1;
  objects[1].footprint = Footprint::circle({2.0, 1.0}, 0.05);
  objects[1].height = 0.6;
  // Robot at (0.5, 1) facing +x: the poles stand 1.5 m and 2.5 m ahead.
  const Eigen::Isometry2d robotTworld = grid::Pose2{0.5, 1.0, 0.0}.transform().inverse();
  OcclusionScene scene;
  scene.build(objects, robotTworld, -1, 0.5, 4.5);
  ASSERT_EQ(scene.occluders().size(), 2U);
  const ShadowHit hit = scene.firstHit({0.5, 0.0}, {1.0, 0.0}, 4.0);
  ASSERT_EQ(hit.kind, ShadowHit::Kind::Entry);
  EXPECT_EQ(scene.occluders()[static_cast<std::size_t>(hit.occluder)].object, 1);
  EXPECT_NEAR(hit.s, 1.45 - 0.5, 1e-9);
  EXPECT_TRUE(scene.hidden({2.45, 0.0}, 0));  // the far pole's base, by the near pole
  EXPECT_FALSE(scene.hidden({2.45, 0.3}));    // beside it the ground is in view
  // A line starting inside the near pole's shadow: the image's lower edge shows it.
  EXPECT_EQ(scene.firstHit({1.6, 0.0}, {1.0, 0.0}, 2.0).kind, ShadowHit::Kind::Inside);
  // The robot's own body is left out.
  scene.build(objects, robotTworld, 1, 0.5, 4.5);
  EXPECT_EQ(scene.occluders().size(), 1U);
}

TEST(GroundTruth, RasterisesFootprintsCoverage) {
  const grid::FieldGeometry field;
  const grid::GridMapBase geometry = field.carpetGrid(0.1);  // origin (−3.7, −2.7)
  std::vector<WorldObject> objects(2);
  objects[0].footprint = Footprint::rectangle({0.0, 0.0}, {0.2, 0.2}, 0.0);
  objects[0].height = 0.3;
  // A 0.05 m disc centred on the cell (0, 0.1)-(0.1, 0.2): of the 4 × 4 samples at ±0.0125
  // and ±0.0375 from the centre all but the four corners (0.053 m out) lie inside: 12 / 16.
  objects[1].footprint = Footprint::circle({0.05, 0.15}, 0.05);
  objects[1].height = 0.6;
  const TruthGrid truth = rasterizeTruth(objects, geometry);
  const grid::CellIndex c = geometry.worldToCell({0.05, 0.05});
  EXPECT_EQ(c, grid::CellIndex(37, 27));
  EXPECT_FLOAT_EQ(truth.cell(36, 26).getValue(), 1.0F);
  EXPECT_FLOAT_EQ(truth.cell(37, 27).getValue(), 1.0F);
  EXPECT_FLOAT_EQ(truth.cell(38, 27).getValue(), 0.0F);
  EXPECT_FLOAT_EQ(truth.cell(37, 28).getValue(), 0.75F);
  EXPECT_FLOAT_EQ(truth.cell(36, 28).getValue(), 0.0F);
  float total = 0.0F;
  for (const auto& cell : truth.cells()) {
    total += cell.getValue();
  }
  EXPECT_FLOAT_EQ(total, 4.75F);
  // A finer grid resolves the disc's area π·0.05² = 0.00785 m² more closely.
  const TruthGrid fine = rasterizeTruth(objects, field.carpetGrid(0.01), {8, true, true});
  float area = 0.0F;
  for (const auto& cell : fine.cells()) {
    area += cell.getValue() * 1e-4F;
  }
  EXPECT_NEAR(area, 0.04 + 0.0078540, 2e-4);
}

TEST(Random, StreamsAreReproducibleAndIndependent) {
  Random a = Random::forStream(7, Stream::Perception, 1);
  Random b = Random::forStream(7, Stream::Perception, 1);
  Random c = Random::forStream(7, Stream::Perception, 2);
  for (int i = 0; i < 100; ++i) {
    const double x = a.normal();
    EXPECT_EQ(x, b.normal());
    EXPECT_NE(x, c.normal());
  }
  // Normal draws have unit variance.
  Random r(3);
  double sum = 0.0;
  double squares = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    sum += x;
    squares += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.03);
  EXPECT_NEAR(squares / n, 1.0, 0.03);
}

}  // namespace
}  // namespace world
