// Down- and up-sampling of grids (8.1), against block values worked out by hand.
#include "team/grid_sampling.hpp"

#include <gtest/gtest.h>

#include "grid/field_geometry.hpp"
#include "grid/maps.hpp"

namespace team {
namespace {

Eigen::Isometry2d shifted(double x, double y) {
  Eigen::Isometry2d t = Eigen::Isometry2d::Identity();
  t.translation() = Eigen::Vector2d(x, y);
  return t;
}

TEST(Downsample, KeepsObstaclesAveragesTheRestAndKeepsUnknown) {
  // 8 × 8 cells of 5 cm, factor 4: four blocks of 16 cells.
  grid::OccupancyGridMap fine(8, 8, 0.05, shifted(1.0, 2.0));
  // Block (0, 0): one occupied cell among unknown ones → its value, not 0.5 + 0.4/16.
  fine.cell(1, 2).setValue(0.9F);
  // Block (1, 0): eight cells free at 0.1, eight unknown → (8·0.1 + 8·0.5)/16 = 0.3.
  for (int y = 0; y < 2; ++y) {
    for (int x = 4; x < 8; ++x) {
      fine.cell(x, y).setValue(0.1F);
    }
  }
  // Block (0, 1): nothing seen → exactly unknown.
  // Block (1, 1): 0.6 and 0.7 are both occupied: the larger wins.
  fine.cell(5, 5).setValue(0.6F);
  fine.cell(6, 6).setValue(0.7F);
  fine.cell(7, 7).setValue(0.2F);
  const ValueGrid coarse = downsample(fine, 4);
  ASSERT_EQ(coarse.sizeX(), 2);
  ASSERT_EQ(coarse.sizeY(), 2);
  EXPECT_DOUBLE_EQ(coarse.resolution(), 0.2);
  EXPECT_TRUE(coarse.mapTworld().isApprox(fine.mapTworld()));
  EXPECT_FLOAT_EQ(coarse.cell(0, 0).getValue(), 0.9F);
  EXPECT_NEAR(coarse.cell(1, 0).getValue(), 0.3F, 1e-6F);
  EXPECT_EQ(coarse.cell(0, 1).getValue(), grid::kUnknown);  // exact
  EXPECT_FLOAT_EQ(coarse.cell(1, 1).getValue(), 0.7F);
}

TEST(Downsample, PartialBlocksAtTheFarEdgesAverageTheirOwnCells) {
  // 6 × 5 cells, factor 4: 2 × 2 share cells; block (1, 1) holds 2 × 1 fine cells.
  grid::OccupancyGridMap fine(6, 5, 0.05, Eigen::Isometry2d::Identity());
  fine.cell(4, 4).setValue(0.1F);
  fine.cell(5, 4).setValue(0.3F);
  const ValueGrid coarse = downsample(fine, 4);
  ASSERT_EQ(coarse.sizeX(), 2);
  ASSERT_EQ(coarse.sizeY(), 2);
  EXPECT_NEAR(coarse.cell(1, 1).getValue(), 0.2F, 1e-6F);
  // The carpet: 148 × 108 at 5 cm is 37 × 27 at 20 cm, 19 × 14 at 40 cm.
  const grid::GridMapBase carpet = grid::FieldGeometry().carpetGrid(0.05);
  EXPECT_EQ(downsampledGeometry(carpet, 4).sizeX(), 37);
  EXPECT_EQ(downsampledGeometry(carpet, 4).sizeY(), 27);
  EXPECT_EQ(downsampledGeometry(carpet, 8).sizeX(), 19);
  EXPECT_EQ(downsampledGeometry(carpet, 8).sizeY(), 14);
  EXPECT_THROW(downsample(fine, 0), std::invalid_argument);
}

TEST(Upsample, FillsEachBlockWithItsShareCell) {
  grid::OccupancyGridMap fine(8, 8, 0.05, shifted(1.0, 2.0));
  ValueGrid coarse(downsampledGeometry(fine, 4), grid::WrapperCell<float>(grid::kUnknown));
  coarse.cell(1, 0).setValue(0.8F);
  coarse.cell(0, 1).setValue(0.2F);
  std::vector<float> values;
  upsample(coarse, fine, values);
  ASSERT_EQ(values.size(), 64U);
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      const float expected = (x >= 4 && y < 4) ? 0.8F : ((x < 4 && y >= 4) ? 0.2F : 0.5F);
      EXPECT_FLOAT_EQ(values[fine.linearIndex(x, y)], expected) << x << ", " << y;
    }
  }
}

TEST(Upsample, ShiftedShareCoversOnlyItsPartOfTheTarget) {
  // Target: 4 × 1 cells of 0.1 m from world x = 0. Share: 2 cells of 0.2 m from world x = 0.1,
  // covering [0.1, 0.5). Target centres 0.05 (outside), 0.15 and 0.25 (share cell 0),
  // 0.35 (share cell 1).
  const grid::GridMapBase target(4, 1, 0.1, Eigen::Isometry2d::Identity());
  ValueGrid share(grid::GridMapBase(2, 1, 0.2, shifted(-0.1, 0.0)),
                  grid::WrapperCell<float>(grid::kUnknown));
  share.cell(0, 0).setValue(0.3F);
  share.cell(1, 0).setValue(0.9F);
  std::vector<float> values;
  upsample(share, target, values);
  EXPECT_FLOAT_EQ(values[0], 0.5F);
  EXPECT_FLOAT_EQ(values[1], 0.3F);
  EXPECT_FLOAT_EQ(values[2], 0.3F);
  EXPECT_FLOAT_EQ(values[3], 0.9F);
}

TEST(Upsample, RotatedShareIsSampledPerCell) {
  // The share is rotated by 90° about the world origin: its map x axis points along world y.
  // Share cell (0, 0) covers world x in (−0.2, 0], y in [0, 0.2); cell (1, 0) y in [0.2, 0.4).
  Eigen::Isometry2d worldTshare = Eigen::Isometry2d::Identity();
  worldTshare.rotate(std::numbers::pi / 2.0);
  ValueGrid share(grid::GridMapBase(2, 1, 0.2, worldTshare.inverse()),
                  grid::WrapperCell<float>(grid::kUnknown));
  share.cell(0, 0).setValue(0.1F);
  share.cell(1, 0).setValue(0.9F);
  // Target: 1 × 4 cells of 0.1 m along world y at x in [−0.1, 0).
  const grid::GridMapBase target(1, 4, 0.1, shifted(0.1, 0.0));
  std::vector<float> values;
  upsample(share, target, values);
  EXPECT_FLOAT_EQ(values[0], 0.1F);  // centre (−0.05, 0.05)
  EXPECT_FLOAT_EQ(values[1], 0.1F);  // (−0.05, 0.15)
  EXPECT_FLOAT_EQ(values[2], 0.9F);  // (−0.05, 0.25)
  EXPECT_FLOAT_EQ(values[3], 0.9F);  // (−0.05, 0.35)
}

}  // namespace
}  // namespace team
