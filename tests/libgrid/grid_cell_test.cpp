// Cell update rules of 6.1.2 against numbers worked out by hand.
#include "grid/grid_cell.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace grid {
namespace {

TEST(BayesUpdate, MatchesEquation2_10ByHand) {
  // 2.10 with p = 0.7, bel = 0.7: 1 − (1 + (0.7/0.3)(0.7/0.3))^−1 = 1 − 1/6.4444 = 0.844828.
  EXPECT_NEAR(bayesUpdate(0.7F, 0.7F), 0.844828F, 1e-6F);
  EXPECT_NEAR(bayesUpdate(0.5F, 0.7F), 0.7F, 1e-6F);
  // p = 0.2, bel = 0.6: 1 − 1/(1 + 0.25·1.5) = 0.272727.
  EXPECT_NEAR(bayesUpdate(0.6F, 0.2F), 0.272727F, 1e-6F);
}

TEST(BayesUpdate, GeneralPriorMatchesEquation2_9ByHand) {
  // 2.9 with p = 0.7, bel = 0.5, p0 = 0.3: odds 7/3 · 1 · 7/3 = 5.4444 → 0.844828.
  EXPECT_NEAR(bayesUpdate(0.5F, 0.7F, 0.3F), 0.844828F, 1e-6F);
  // With p0 = 0.5 it is 2.10.
  EXPECT_NEAR(bayesUpdate(0.6F, 0.2F, 0.5F), bayesUpdate(0.6F, 0.2F), 1e-7F);
}

TEST(BayesUpdate, MeasurementOfOneHalfChangesNothing) {
  // 2.15-2.18: an update with p = 0.5 leaves every belief as it is.
  for (float bel : {0.001F, 0.1F, 0.37F, 0.5F, 0.8F, 0.999F}) {
    EXPECT_NEAR(bayesUpdate(bel, 0.5F), bel, 1e-6F) << bel;
  }
  GridCellBase cell;
  cell.setValue(0.8F);
  cell.updateValue(0.5F);
  EXPECT_FLOAT_EQ(cell.getValue(), 0.8F);
  LogOddsGridCell logCell;
  logCell.setValue(0.8F);
  logCell.updateValue(0.5F);
  EXPECT_NEAR(logCell.getValue(), 0.8F, 1e-6F);
}

TEST(LogOdds, RoundTripOfEquations2_11And2_12) {
  EXPECT_NEAR(logOdds(0.5F), 0.0F, 1e-7F);
  EXPECT_NEAR(logOdds(0.7F), std::log(0.7F / 0.3F), 1e-6F);  // 0.847298
  EXPECT_NEAR(probabilityFromLogOdds(0.847298F), 0.7F, 1e-6F);
}

TEST(LogOddsGridCell, AgreesWithProbabilityCellAfterSameUpdates) {
  GridCellBase probability;
  LogOddsGridCell logOddsCell;
  const float measurements[] = {0.7F, 0.7F, 0.4F, 0.9F, 0.2F, 0.55F, 0.3F, 0.3F, 0.3F};
  for (float m : measurements) {
    probability.updateValue(m);
    logOddsCell.updateValue(m);
    EXPECT_NEAR(probability.getValue(), logOddsCell.getValue(), 1e-5F);
  }
  probability.updateFree(0.5F);
  logOddsCell.updateFree(0.5F);
  EXPECT_NEAR(probability.getValue(), logOddsCell.getValue(), 1e-5F);
}

TEST(GridCellBase, FreeAndOccupiedUseWeightedInverseSensorModel) {
  GridCellBase cell;
  cell.updateOccupied(1.0F);  // measurement 0.7
  EXPECT_NEAR(cell.getValue(), 0.7F, 1e-6F);
  cell.resetGridCell();
  cell.updateFree(0.5F);  // measurement 0.5 + 0.5·(0.4 − 0.5) = 0.45
  EXPECT_NEAR(cell.getValue(), 0.45F, 1e-6F);
  cell.updateFree(0.0F);  // weight 0 is no information
  EXPECT_NEAR(cell.getValue(), 0.45F, 1e-6F);
}

TEST(GridCellBase, ThresholdsOf7_3) {
  GridCellBase cell;
  EXPECT_FALSE(cell.isOccupied());
  EXPECT_FALSE(cell.isFree());
  cell.setValue(0.56F);
  EXPECT_TRUE(cell.isOccupied());
  cell.setValue(0.55F);
  EXPECT_FALSE(cell.isOccupied());
  cell.setValue(0.44F);
  EXPECT_TRUE(cell.isFree());
  cell.setValue(0.45F);
  EXPECT_FALSE(cell.isFree());
}

TEST(GridCellBase, NeverConvergesToZeroOrOne) {
  GridCellBase cell;
  for (int i = 0; i < 100; ++i) {
    cell.updateValue(0.99F);
  }
  EXPECT_FLOAT_EQ(cell.getValue(), kMaxProbability);
  cell.updateValue(0.01F);
  EXPECT_LT(cell.getValue(), kMaxProbability);
}

TEST(CountGridCell, CountsAndOccupancyOfEquations6_1To6_7ByHand) {
  CountGridCell cell(10.0F);
  EXPECT_FLOAT_EQ(cell.getValue(), 0.5F);  // 6.3, no counts
  cell.updateOccupied(1.0F);
  EXPECT_FLOAT_EQ(cell.occupiedCount(), 1.0F);
  EXPECT_FLOAT_EQ(cell.getValue(), 1.0F);  // 1/(0 + 1)·1 + 0.5 − 0.5
  cell.updateFree(1.0F);
  EXPECT_FLOAT_EQ(cell.freeCount(), 1.0F);
  EXPECT_FLOAT_EQ(cell.occupiedCount(), 0.5F);  // 6.6: 1 − 1·1/2
  EXPECT_NEAR(cell.getValue(), 1.0F / 3.0F, 1e-6F);
  cell.updateOccupied(2.0F);
  EXPECT_FLOAT_EQ(cell.occupiedCount(), 2.5F);
  EXPECT_FLOAT_EQ(cell.freeCount(), 0.0F);  // 6.7: max(0, 1 − 2·1/2)
}

TEST(CountGridCell, ClampsAtMaxCount) {
  CountGridCell cell(10.0F);
  for (int i = 0; i < 25; ++i) {
    cell.updateOccupied(1.0F);
  }
  EXPECT_FLOAT_EQ(cell.occupiedCount(), 10.0F);
  for (int i = 0; i < 25; ++i) {
    cell.updateFree(0.7F);
  }
  EXPECT_FLOAT_EQ(cell.freeCount(), 10.0F);
  // Each free update of 0.7 keeps 1 − 0.7/2 = 0.65 of the occupied count (6.6).
  EXPECT_NEAR(cell.occupiedCount(), 10.0 * std::pow(0.65, 25), 1e-6);
}

TEST(CountGridCell, AgingLowersReliabilityAndResetsAtZero) {
  CountGridCell cell(10.0F);
  cell.updateOccupied(1.0F);
  cell.updateFree(1.0F);     // c_free = 1, c_occ = 0.5, p = 1/3
  cell.doAging(0.5F, 2.0F);  // 6.2: rel = 1 − 0.25 = 0.75
  EXPECT_FLOAT_EQ(cell.reliability(), 0.75F);
  // 6.3: (1/3)·0.75 + 0.5 − 0.375 = 0.375
  EXPECT_NEAR(cell.getValue(), 0.375F, 1e-6F);
  EXPECT_FLOAT_EQ(cell.freeCount(), 1.0F);  // knowledge is kept while it ages
  cell.doAging(1.0F, 2.0F);
  EXPECT_FLOAT_EQ(cell.reliability(), 0.25F);
  cell.doAging(1.0F, 2.0F);  // would reach −0.25: clamped to 0, the cell resets
  EXPECT_FLOAT_EQ(cell.getValue(), 0.5F);
  EXPECT_FLOAT_EQ(cell.freeCount(), 0.0F);
  EXPECT_FLOAT_EQ(cell.occupiedCount(), 0.0F);
}

TEST(CountGridCell, UpdateRestoresFullReliability) {
  CountGridCell cell(10.0F);
  cell.updateOccupied(1.0F);
  cell.doAging(1.9F, 2.0F);
  EXPECT_NEAR(cell.reliability(), 0.05F, 1e-6F);
  cell.updateOccupied(0.5F);  // 1.5 occupied counts, nothing lost while nearly aged out
  EXPECT_FLOAT_EQ(cell.reliability(), 1.0F);
  EXPECT_FLOAT_EQ(cell.occupiedCount(), 1.5F);
  EXPECT_FLOAT_EQ(cell.getValue(), 1.0F);
}

TEST(CountGridCell, UpdateValueMapsProbabilityToCounts) {
  CountGridCell cell(10.0F);
  cell.updateValue(0.75F);  // occupied with weight 0.5
  EXPECT_FLOAT_EQ(cell.occupiedCount(), 0.5F);
  cell.updateValue(0.25F);  // free with weight 0.5
  EXPECT_FLOAT_EQ(cell.freeCount(), 0.5F);
  EXPECT_FLOAT_EQ(cell.occupiedCount(), 0.375F);  // 0.5 − 0.5·0.5/2
  cell.setValue(0.8F);
  EXPECT_NEAR(cell.getValue(), 0.8F, 1e-6F);
}

TEST(EMACountGridCell, ExponentialMovingAverageOf6_8ByHand) {
  EMACountGridCell cell(0.3F);
  cell.updateOccupied(1.0F);  // c_occ = 0.3
  EXPECT_FLOAT_EQ(cell.occupiedCount(), 0.3F);
  cell.updateFree(1.0F);  // c_free = 0.3, c_occ = 0.7·0.3 = 0.21
  EXPECT_FLOAT_EQ(cell.freeCount(), 0.3F);
  EXPECT_FLOAT_EQ(cell.occupiedCount(), 0.21F);
  EXPECT_NEAR(cell.getValue(), 0.21F / 0.51F, 1e-6F);
}

TEST(WrapperCell, AddsAndKeepsUpdateIndex) {
  WrapperCell<float> cell;
  EXPECT_FLOAT_EQ(cell.getValue(), 0.0F);
  cell.update(0.25F);
  cell.updateValue(0.5F);
  EXPECT_FLOAT_EQ(cell.getValue(), 0.75F);
  cell.updateFree(0.25F);
  EXPECT_FLOAT_EQ(cell.getValue(), 0.5F);
  cell.setUpdateIndex(7);
  EXPECT_EQ(cell.getUpdateIndex(), 7);
  cell.resetGridCell();
  EXPECT_FLOAT_EQ(cell.getValue(), 0.0F);
  WrapperCell<double> number(0.5);
  EXPECT_FLOAT_EQ(number.getValue(), 0.5F);
  number.resetGridCell();
  EXPECT_FLOAT_EQ(number.getValue(), number.getInitialValue());
}

}  // namespace
}  // namespace grid
