// GridMap geometry and UpdateIndex handling of 6.1.1.
#include "grid/grid_map.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "grid/field_geometry.hpp"

namespace grid {
namespace {

TEST(GridMap, CarpetAtFiveCentimetres) {
  const FieldGeometry field;
  const GridMap<CountGridCell> map(field.carpetGrid(0.05));
  // 7.4 m × 5.4 m at 5 cm: 148 × 108 cells.
  EXPECT_EQ(map.sizeX(), 148);
  EXPECT_EQ(map.sizeY(), 108);
  EXPECT_EQ(map.cellCount(), 148U * 108U);
}

TEST(GridMap, WorldToCellAndCellCentreBack) {
  const FieldGeometry field;
  const GridMapBase geometry = field.carpetGrid(0.05);
  // The world origin (field centre) is 3.7 m, 2.7 m from the carpet corner: cell (74, 54).
  EXPECT_EQ(geometry.worldToCell({0.0, 0.0}), CellIndex(74, 54));
  // The carpet corner itself is cell (0, 0); a point just inside the far corner the last cell.
  EXPECT_EQ(geometry.worldToCell({-3.7, -2.7}), CellIndex(0, 0));
  EXPECT_EQ(geometry.worldToCell({3.699, 2.699}), CellIndex(147, 107));
  EXPECT_FALSE(geometry.contains(geometry.worldToCell({3.71, 0.0})));
  EXPECT_FALSE(geometry.contains(geometry.worldToCell({-3.71, 0.0})));
  // Far away and not finite: a cell 2^30 away, outside, with no overflowing conversion (UBSan
  // checks that in the sanitizer build).
  EXPECT_EQ(geometry.worldToCell({1e13, -1e13}), CellIndex(1 << 30, -(1 << 30)));
  EXPECT_EQ(geometry.worldToCell({std::nan(""), 0.0}).x(), -(1 << 30));
  EXPECT_FALSE(geometry.contains(geometry.worldToCell({1e13, 0.0})));
  // Cell (74, 54) covers [0, 0.05) × [0, 0.05) of the world; its centre is (0.025, 0.025).
  const Eigen::Vector2d centre = geometry.cellCentreToWorld({74, 54});
  EXPECT_NEAR(centre.x(), 0.025, 1e-12);
  EXPECT_NEAR(centre.y(), 0.025, 1e-12);
  const Eigen::Vector2d corner = geometry.cellCentreToWorld({0, 0});
  EXPECT_NEAR(corner.x(), -3.675, 1e-12);
  EXPECT_NEAR(corner.y(), -2.675, 1e-12);
}

TEST(GridMap, CheckedAccessThrowsOutside) {
  GridMap<GridCellBase> map(10, 5, 0.1, Eigen::Isometry2d::Identity());
  EXPECT_NO_THROW(map.at(9, 4));
  EXPECT_THROW(map.at(10, 0), std::out_of_range);
  EXPECT_THROW(map.at(0, -1), std::out_of_range);
  map.at(3, 2).setValue(0.9F);
  EXPECT_FLOAT_EQ(map.cell(3, 2).getValue(), 0.9F);
  EXPECT_FLOAT_EQ(map.cells()[2 * 10 + 3].getValue(), 0.9F);  // row-major, x fastest
}

TEST(GridMap, InvalidGeometryIsRefused) {
  EXPECT_THROW(GridMapBase(0, 5, 0.1, Eigen::Isometry2d::Identity()), std::invalid_argument);
  EXPECT_THROW(GridMapBase(5, 5, 0.0, Eigen::Isometry2d::Identity()), std::invalid_argument);
}

TEST(GridMap, AgesOnlyCellsNotUpdatedThisFrame) {
  GridMap<CountGridCell> map(4, 1, 0.1, Eigen::Isometry2d::Identity());
  for (int x = 0; x < 4; ++x) {
    map.cell(x, 0).updateOccupied(1.0F);
  }
  const int frame = map.beginFrame();
  map.cell(1, 0).updateOccupied(1.0F);
  map.cell(1, 0).setUpdateIndex(frame);
  map.ageNotUpdated(0.5F, 2.0F);
  EXPECT_FLOAT_EQ(map.cell(0, 0).reliability(), 0.75F);
  EXPECT_FLOAT_EQ(map.cell(1, 0).reliability(), 1.0F);
  EXPECT_FLOAT_EQ(map.cell(2, 0).reliability(), 0.75F);
  // The next frame has a new index, so the cell updated before ages now.
  map.beginFrame();
  map.ageNotUpdated(0.5F, 2.0F);
  EXPECT_FLOAT_EQ(map.cell(1, 0).reliability(), 0.75F);
  EXPECT_FLOAT_EQ(map.cell(0, 0).reliability(), 0.5F);
}

TEST(GridMap, CopyValuesFromRequiresSameGeometry) {
  GridMap<CountGridCell> counts(3, 3, 0.1, Eigen::Isometry2d::Identity());
  counts.cell(1, 1).updateOccupied(1.0F);
  GridMap<GridCellBase> occupancy(3, 3, 0.1, Eigen::Isometry2d::Identity());
  occupancy.copyValuesFrom(counts);
  // The default (Beta-prior) CountGridCell: (1 + a)/(1 + 2a) at reliability 1.
  const float a = CountGridCell::kDefaultPriorCount;
  EXPECT_FLOAT_EQ(occupancy.cell(1, 1).getValue(), (1.0F + a) / (1.0F + 2.0F * a));
  EXPECT_FLOAT_EQ(occupancy.cell(0, 0).getValue(), 0.5F);
  GridMap<GridCellBase> other(3, 4, 0.1, Eigen::Isometry2d::Identity());
  EXPECT_THROW(other.copyValuesFrom(counts), std::invalid_argument);
}

}  // namespace
}  // namespace grid
