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

TEST(ThesisCountGridCell, CountsAndOccupancyOfEquations6_1To6_7ByHand) {
  CountGridCell cell(10.0F, 0.0F);         // the thesis' cell (6.3)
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

TEST(ThesisCountGridCell, ClampsAtMaxCount) {
  CountGridCell cell(10.0F, 0.0F);  // the thesis' cell (6.3)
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

TEST(ThesisCountGridCell, AgingLowersReliabilityAndResetsAtZero) {
  CountGridCell cell(10.0F, 0.0F);  // the thesis' cell (6.3)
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

TEST(ThesisCountGridCell, UpdateRestoresFullReliability) {
  CountGridCell cell(10.0F, 0.0F);  // the thesis' cell (6.3)
  cell.updateOccupied(1.0F);
  cell.doAging(1.9F, 2.0F);
  EXPECT_NEAR(cell.reliability(), 0.05F, 1e-6F);
  cell.updateOccupied(0.5F);  // 1.5 occupied counts, nothing lost while nearly aged out
  EXPECT_FLOAT_EQ(cell.reliability(), 1.0F);
  EXPECT_FLOAT_EQ(cell.occupiedCount(), 1.5F);
  EXPECT_FLOAT_EQ(cell.getValue(), 1.0F);
}

TEST(ThesisCountGridCell, UpdateValueMapsProbabilityToCounts) {
  CountGridCell cell(10.0F, 0.0F);  // the thesis' cell (6.3)
  cell.updateValue(0.75F);          // occupied with weight 0.5
  EXPECT_FLOAT_EQ(cell.occupiedCount(), 0.5F);
  cell.updateValue(0.25F);  // free with weight 0.5
  EXPECT_FLOAT_EQ(cell.freeCount(), 0.5F);
  EXPECT_FLOAT_EQ(cell.occupiedCount(), 0.375F);  // 0.5 − 0.5·0.5/2
  cell.setValue(0.8F);
  EXPECT_NEAR(cell.getValue(), 0.8F, 1e-6F);
}

// The Beta-prior cell, a = 1, c_max = 10 (grid_cell.hpp):
//   p = rel·(c_occ + 1)/(c_free + c_occ + 2) + (1 − rel)·0.5, rel' = rel + min(1, w)(1 − rel).
TEST(CountGridCell, OneFaintCountIsNotCertainty) {
  CountGridCell cell(10.0F, 1.0F);
  EXPECT_FLOAT_EQ(cell.getValue(), 0.5F);
  EXPECT_FLOAT_EQ(cell.reliability(), 0.0F);  // a reset cell knows nothing
  cell.updateFree(0.05F);
  // rel = 0.05; p_beta = 1/2.05 = 0.487805; p = 0.05·0.487805 + 0.95·0.5 = 0.499390.
  EXPECT_FLOAT_EQ(cell.reliability(), 0.05F);
  EXPECT_NEAR(cell.getValue(), 0.499390F, 1e-6F);
  EXPECT_FALSE(cell.isFree());
  // The thesis' cell: 0/(0.05 + 0)·1 + 0 = 0, certainly free.
  CountGridCell thesis(10.0F, 0.0F);
  thesis.updateFree(0.05F);
  EXPECT_FLOAT_EQ(thesis.getValue(), 0.0F);
  EXPECT_FLOAT_EQ(thesis.reliability(), 1.0F);
}

TEST(CountGridCell, MovesTowardsFreeWithEvidenceNotInOneStep) {
  CountGridCell cell(10.0F, 1.0F);
  // A beam at 3 m of a 5 m d_max: w = 1 − 3/5 = 0.4 per frame.
  cell.updateFree(0.4F);  // rel 0.4, p_beta = 1/2.4 = 0.416667, p = 0.166667 + 0.3 = 0.466667
  EXPECT_NEAR(cell.getValue(), 0.466667F, 1e-6F);
  EXPECT_FALSE(cell.isFree());
  // rel = 0.4 + 0.4·0.6 = 0.64, p_beta = 1/2.8 = 0.357143, p = 0.228571 + 0.18 = 0.408571.
  cell.updateFree(0.4F);
  EXPECT_NEAR(cell.reliability(), 0.64F, 1e-6F);
  EXPECT_NEAR(cell.getValue(), 0.408571F, 1e-6F);
  EXPECT_TRUE(cell.isFree());
  // At c_max the prior bounds it: rel → 1, p → 1/12 = 0.083333.
  for (int i = 0; i < 200; ++i) {
    cell.updateFree(0.4F);
  }
  EXPECT_FLOAT_EQ(cell.freeCount(), 10.0F);
  EXPECT_NEAR(cell.getValue(), 1.0F / 12.0F, 1e-6F);
}

TEST(CountGridCell, CountsOf6_5To6_7WithThePriorByHand) {
  CountGridCell cell(10.0F, 1.0F);
  cell.updateOccupied(1.0F);  // c_occ 1, rel 1: p = 2/3
  EXPECT_FLOAT_EQ(cell.reliability(), 1.0F);
  EXPECT_NEAR(cell.getValue(), 2.0F / 3.0F, 1e-6F);
  EXPECT_TRUE(cell.isOccupied());
  cell.updateFree(1.0F);  // c_free 1, c_occ 1 − 1·1/2 = 0.5 (6.6): p = 1.5/3.5 = 0.428571
  EXPECT_FLOAT_EQ(cell.occupiedCount(), 0.5F);
  EXPECT_NEAR(cell.getValue(), 1.5F / 3.5F, 1e-6F);
  // Aging as 6.2: rel 0.75, p = 0.75·0.428571 + 0.125 = 0.446429.
  cell.doAging(0.5F, 2.0F);
  EXPECT_FLOAT_EQ(cell.reliability(), 0.75F);
  EXPECT_NEAR(cell.getValue(), 0.446429F, 1e-6F);
  // Reset at reliability 0: back to no counts and rel 0.
  cell.doAging(2.0F, 2.0F);
  EXPECT_FLOAT_EQ(cell.getValue(), 0.5F);
  EXPECT_FLOAT_EQ(cell.freeCount(), 0.0F);
  EXPECT_FLOAT_EQ(cell.reliability(), 0.0F);
}

TEST(CountGridCell, AFaintUpdateRefreshesReliabilityByItsWeight) {
  CountGridCell cell(10.0F, 1.0F);
  for (int i = 0; i < 10; ++i) {
    cell.updateOccupied(1.0F);
  }
  EXPECT_FLOAT_EQ(cell.occupiedCount(), 10.0F);  // p = 11/12
  cell.doAging(1.5F, 2.0F);                      // rel 0.25: p = 0.229167 + 0.375 = 0.604167
  EXPECT_NEAR(cell.getValue(), 0.604167F, 1e-6F);
  // A faint contrary glimpse, w = 0.05: c_free 0.05, c_occ 10 − 0.05·10/2 = 9.75,
  // rel = 0.25 + 0.05·0.75 = 0.2875, p_beta = 10.75/11.8 = 0.911017,
  // p = 0.2875·0.911017 + 0.7125·0.5 = 0.261917 + 0.35625 = 0.618167.
  cell.updateFree(0.05F);
  EXPECT_FLOAT_EQ(cell.occupiedCount(), 9.75F);
  EXPECT_NEAR(cell.reliability(), 0.2875F, 1e-6F);
  EXPECT_NEAR(cell.getValue(), 0.618167F, 1e-5F);
  // The thesis' cell makes the old obstacle fully fresh: rel 1, p = 9.75/9.8 = 0.994898.
  CountGridCell thesis(10.0F, 0.0F);
  for (int i = 0; i < 10; ++i) {
    thesis.updateOccupied(1.0F);
  }
  thesis.doAging(1.5F, 2.0F);
  thesis.updateFree(0.05F);
  EXPECT_FLOAT_EQ(thesis.reliability(), 1.0F);
  EXPECT_NEAR(thesis.getValue(), 0.994898F, 1e-6F);
  // A weight above 1 refreshes fully, not beyond.
  CountGridCell strong(10.0F, 1.0F);
  strong.updateOccupied(3.0F);
  EXPECT_FLOAT_EQ(strong.reliability(), 1.0F);
}

TEST(CountGridCell, SetValueRoundTripsUnderBothModels) {
  for (const float prior : {0.0F, 0.5F, 1.0F, 4.0F}) {
    for (const float v : {0.0F, 0.001F, 0.05F, 0.2F, 0.45F, 0.5F, 0.8F, 0.999F, 1.0F}) {
      CountGridCell cell(10.0F, prior);
      cell.setValue(v);
      EXPECT_EQ(cell.getValue(), v) << "prior " << prior;
      EXPECT_FLOAT_EQ(cell.reliability(), 1.0F);
    }
  }
  // Within the prior's range the counts say the same: a = 1, 0.8 → c_occ = 0.8·12 − 1 = 8.6,
  // c_free = 1.4, and recomputing (aging by 0 s) gives (8.6 + 1)/12 = 0.8 again.
  CountGridCell cell(10.0F, 1.0F);
  cell.setValue(0.8F);
  EXPECT_NEAR(cell.occupiedCount(), 8.6F, 1e-5F);
  EXPECT_NEAR(cell.freeCount(), 1.4F, 1e-5F);
  cell.doAging(0.0F, 2.0F);
  EXPECT_NEAR(cell.getValue(), 0.8F, 1e-6F);
  // Beyond it (0 < 1/12) the counts are the bound's, c_free = c_max, which aging then reads.
  cell.setValue(0.0F);
  EXPECT_FLOAT_EQ(cell.freeCount(), 10.0F);
  EXPECT_FLOAT_EQ(cell.occupiedCount(), 0.0F);
  cell.doAging(0.0F, 2.0F);
  EXPECT_NEAR(cell.getValue(), 1.0F / 12.0F, 1e-6F);
  // The thesis' cell: c_occ = 0.8·10 = 8, c_free = 2 (6.3 gives 0.8 again).
  CountGridCell thesis(10.0F, 0.0F);
  thesis.setValue(0.8F);
  EXPECT_NEAR(thesis.occupiedCount(), 8.0F, 1e-5F);
  thesis.doAging(0.0F, 2.0F);
  EXPECT_NEAR(thesis.getValue(), 0.8F, 1e-6F);
}

TEST(CountGridCell, DefaultIsTheBetaPriorCell) {
  const CountGridCell cell;
  EXPECT_FLOAT_EQ(cell.maxCount(), CountGridCell::kDefaultMaxCount);
  EXPECT_FLOAT_EQ(cell.priorCount(), CountGridCell::kDefaultPriorCount);
  EXPECT_GT(cell.priorCount(), 0.0F);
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
