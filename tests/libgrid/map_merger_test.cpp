// MapMerger (6.1.3) with every merge function, IgnoreValue and UpdateIndex as corrected in
// DESIGN.md, and refusal of maps of different dimensions.
#include "grid/map_merger.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>

namespace grid {
namespace {

GridMap<GridCellBase> smallMap(int sx = 3, int sy = 2) {
  return GridMap<GridCellBase>(sx, sy, 0.1, Eigen::Isometry2d::Identity());
}

TEST(MergeFunctions, ValuesWorkedOutByHand) {
  GridCellBase cell;
  cell.setValue(0.7F);
  MergeBayes{}(cell, 0.7F);
  EXPECT_NEAR(cell.getValue(), 0.844828F, 1e-6F);

  cell.setValue(0.5F);
  MergeBayesWithPrior{.prior = 0.3F}(cell, 0.7F);
  EXPECT_NEAR(cell.getValue(), 0.844828F, 1e-6F);

  // 2.13: l = 0 + l(0.7) − l(0.5) = 0.847298 → 0.7; then + l(0.7) again → 0.844828.
  LogOddsGridCell logCell;
  MergeLogOddsSum{}(logCell, 0.7F);
  EXPECT_NEAR(logCell.getValue(), 0.7F, 1e-6F);
  MergeLogOddsSum{}(logCell, 0.7F);
  EXPECT_NEAR(logCell.getValue(), 0.844828F, 1e-5F);
  cell.setValue(0.7F);
  MergeLogOddsSum{}(cell, 0.7F);
  EXPECT_NEAR(cell.getValue(), 0.844828F, 1e-5F);

  cell.setValue(0.3F);
  MergeMax{}(cell, 0.6F);
  EXPECT_FLOAT_EQ(cell.getValue(), 0.6F);
  MergeMax{}(cell, 0.2F);
  EXPECT_FLOAT_EQ(cell.getValue(), 0.6F);

  MergeOverwrite{}(cell, 0.1F);
  EXPECT_FLOAT_EQ(cell.getValue(), 0.1F);

  WrapperCell<float> entropy;
  MergeAdd{}(entropy, 0.25F);
  MergeAdd{}(entropy, 0.5F);
  EXPECT_FLOAT_EQ(entropy.getValue(), 0.75F);

  CountGridCell counts(10.0F);
  MergeCount{}(counts, 2.0F);
  EXPECT_FLOAT_EQ(counts.occupiedCount(), 2.0F);
  MergeCount{}(counts, -1.0F);
  EXPECT_FLOAT_EQ(counts.freeCount(), 1.0F);
  EXPECT_FLOAT_EQ(counts.occupiedCount(), 1.0F);  // 2 − 1·2/2
}

TEST(MergeFunctions, ValueScalingMovesTowardsTheNeutralElement) {
  EXPECT_FLOAT_EQ(MergeBayes::scale(0.9F, 0.5F), 0.7F);
  EXPECT_FLOAT_EQ(MergeBayes::scale(0.9F, 0.0F), 0.5F);
  EXPECT_FLOAT_EQ(MergeAdd::scale(0.8F, 0.25F), 0.2F);
  EXPECT_FLOAT_EQ(MergeCount::scale(-1.0F, 0.5F), -0.5F);
}

TEST(MergeCell, IgnoreValueSkipsOnlyThatValue) {
  GridCellBase cell;
  cell.setValue(0.3F);
  const MergeOptions options{.ignoreValue = 0.5F, .updateIndex = std::nullopt};
  EXPECT_FALSE(mergeCell(cell, 0.5F, MergeOverwrite{}, options));
  EXPECT_FLOAT_EQ(cell.getValue(), 0.3F);
  EXPECT_TRUE(mergeCell(cell, 0.9F, MergeOverwrite{}, options));
  EXPECT_FLOAT_EQ(cell.getValue(), 0.9F);
  // Without an IgnoreValue (the thesis' −1) every value is merged, 0.5 included.
  EXPECT_TRUE(mergeCell(cell, 0.5F, MergeOverwrite{}));
  EXPECT_FLOAT_EQ(cell.getValue(), 0.5F);
}

TEST(MergeCell, UpdateIndexIsSetOnlyWhenGiven) {
  GridCellBase cell;
  cell.setUpdateIndex(3);
  mergeCell(cell, 0.7F, MergeBayes{});
  EXPECT_EQ(cell.getUpdateIndex(), 3);  // no UpdateIndex: the cell keeps its own
  mergeCell(cell, 0.7F, MergeBayes{}, {.ignoreValue = std::nullopt, .updateIndex = 9});
  EXPECT_EQ(cell.getUpdateIndex(), 9);
  // A skipped merge does not stamp the cell either.
  mergeCell(cell, 0.5F, MergeBayes{}, {.ignoreValue = 0.5F, .updateIndex = 11});
  EXPECT_EQ(cell.getUpdateIndex(), 9);
}

TEST(MapMerger, MergesWholeMapsCellByCell) {
  auto to = smallMap();
  auto from = smallMap();
  to.cell(0, 0).setValue(0.7F);
  from.cell(0, 0).setValue(0.7F);
  from.cell(2, 1).setValue(0.2F);
  ASSERT_TRUE(mergeMaps(to, from, MergeBayes{}));
  EXPECT_NEAR(to.cell(0, 0).getValue(), 0.844828F, 1e-6F);
  EXPECT_NEAR(to.cell(2, 1).getValue(), 0.2F, 1e-6F);
  EXPECT_NEAR(to.cell(1, 0).getValue(), 0.5F, 1e-6F);
}

TEST(MapMerger, IgnoreValueLeavesUnknownCellsAlone) {
  auto to = smallMap();
  auto from = smallMap();
  to.cell(1, 1).setValue(0.9F);
  from.cell(0, 0).setValue(0.1F);
  ASSERT_TRUE(mergeMaps(to, from, MergeOverwrite{}, {.ignoreValue = 0.5F, .updateIndex = 4}));
  EXPECT_FLOAT_EQ(to.cell(1, 1).getValue(), 0.9F);  // from's 0.5 was skipped
  EXPECT_EQ(to.cell(1, 1).getUpdateIndex(), kNeverUpdated);
  EXPECT_FLOAT_EQ(to.cell(0, 0).getValue(), 0.1F);
  EXPECT_EQ(to.cell(0, 0).getUpdateIndex(), 4);
}

TEST(MapMerger, RefusesMapsOfDifferentDimensions) {
  auto to = smallMap(3, 2);
  to.cell(0, 0).setValue(0.8F);
  const auto wider = smallMap(4, 2);
  const MergeStatus status = mergeMaps(to, wider, MergeBayes{});
  EXPECT_FALSE(status);
  EXPECT_NE(status.error.find("4 x 2"), std::string::npos) << status.error;
  EXPECT_FLOAT_EQ(to.cell(0, 0).getValue(), 0.8F);  // nothing changed
  const GridMap<GridCellBase> finer(3, 2, 0.05, Eigen::Isometry2d::Identity());
  EXPECT_FALSE(mergeMaps(to, finer, MergeBayes{}));
}

}  // namespace
}  // namespace grid

// The whole-map Bayes merge of GridCellBase maps (four cells per SSE2 instruction) gives every
// cell the bits the cell-by-cell merge gives it and keeps the update indices, on a map whose size
// is not a multiple of four (the scalar tail), with the values where the filter's branches lie:
// 0 and 1 (occ + free = 0 for belief 0 and measurement 1: the prior 0.5), 0.5, the clamp bounds.
TEST(MapMerger, WholeMapBayesMergeEqualsTheCellByCellMerge) {
  const grid::GridMapBase geometry(7, 5, 0.05, Eigen::Isometry2d::Identity());
  grid::GridMap<grid::GridCellBase> to(geometry);
  grid::GridMap<grid::GridCellBase> from(geometry);
  const float special[] = {0.0F, 1.0F, 0.5F, 0.001F, 0.999F, 0.0005F, 0.9995F, 0.3F, 0.8F};
  std::size_t i = 0;
  for (std::size_t k = 0; k < to.cellCount(); ++k) {
    to.cells()[k].setValue(special[k % 9]);
    from.cells()[k].setValue(special[(k * 4 + 1) % 9]);
    to.cells()[k].setUpdateIndex(static_cast<int>(k) - 3);
    ++i;
  }
  grid::GridMap<grid::GridCellBase> expected = to;
  for (std::size_t k = 0; k < to.cellCount(); ++k) {
    grid::MergeBayes{}(expected.cells()[k], from.cells()[k].getValue());
  }
  ASSERT_TRUE(grid::mergeMaps(to, from, grid::MergeBayes{}));
  for (std::size_t k = 0; k < i; ++k) {
    EXPECT_EQ(std::bit_cast<std::uint32_t>(to.cells()[k].getValue()),
              std::bit_cast<std::uint32_t>(expected.cells()[k].getValue()))
        << "cell " << k;
    EXPECT_EQ(to.cells()[k].getUpdateIndex(), static_cast<int>(k) - 3);
  }
}
