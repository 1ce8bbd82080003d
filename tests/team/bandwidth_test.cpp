// Bandwidth budget → share rate and down-sampling factor, by hand.
#include "team/bandwidth.hpp"

#include <gtest/gtest.h>

#include "grid/field_geometry.hpp"

namespace team {
namespace {

const grid::GridMapBase& carpet() {
  static const grid::GridMapBase geometry = grid::FieldGeometry().carpetGrid(0.05);
  return geometry;
}

TEST(BandwidthController, FirstPlanAssumesIncompressibleShares) {
  BandwidthSettings s;  // 1250 B/s, 2 Hz, factors 4..8, 90 % headroom: 1125 B/s usable
  const BandwidthController c(s, carpet());
  EXPECT_EQ(c.cellsAt(4), 999U);  // 37 × 27
  EXPECT_EQ(c.cellsAt(7), 352U);  // 22 × 16
  // One octet per cell + 32 frame + 144 sample (the ball's 36 included): f = 4: 1175 B
  // (2350 B/s), f = 5: 836 B (660 cells, 1672 B/s), f = 6: 626 B (450 cells, 1252 B/s), f = 7:
  // 528 B (1056 B/s) fits.
  const SharePlan plan = c.plan();
  EXPECT_EQ(plan.factor, 7);
  EXPECT_DOUBLE_EQ(plan.rate, 2.0);
  EXPECT_DOUBLE_EQ(plan.expectedBytes, 528.0);
}

TEST(BandwidthController, AdaptsToMeasuredSharesAndToTightBudgets) {
  BandwidthSettings s;
  BandwidthController c(s, carpet());
  // A share of 100 payload octets at factor 7: 100/352 = 0.284 B/cell. At factor 4 that is
  // 144 + 283.8 = 427.8 B, 855.7 B/s: back to the finest factor at the full rate.
  c.recordSent(0.0, 7, 244);
  EXPECT_NEAR(c.bytesPerCell(), 100.0 / 352.0, 1e-12);
  EXPECT_EQ(c.plan().factor, 4);
  EXPECT_DOUBLE_EQ(c.plan().rate, 2.0);
  // A budget of 300 B/s (270 usable): even factor 8 (266 cells: 144 + 75.6 = 219.6 B) needs
  // 439 B/s at 2 Hz, so the rate drops to 270/219.57 = 1.230 Hz at factor 8.
  s.budget = 300.0;
  BandwidthController tight(s, carpet());
  tight.recordSent(0.0, 7, 244);
  const SharePlan plan = tight.plan();
  EXPECT_EQ(plan.factor, 8);
  EXPECT_NEAR(plan.rate, 270.0 / (144.0 + 266.0 * 100.0 / 352.0), 1e-9);
  EXPECT_LE(plan.bytesPerSecond(), 300.0);
}

TEST(BandwidthController, MovingAverageOfBytesPerCell) {
  BandwidthController c(BandwidthSettings{}, carpet());
  c.recordSent(0.0, 4, 144 + 999);  // 1 B/cell
  c.recordSent(0.5, 4, 144);        // 0 B/cell: 0.7·1 + 0.3·0 = 0.7
  EXPECT_NEAR(c.bytesPerCell(), 0.7, 1e-12);
}

TEST(BandwidthController, SchedulesAtThePlannedRateAndReportsBytesPerSecond) {
  BandwidthController c(BandwidthSettings{}, carpet());
  EXPECT_TRUE(c.due(0.0));
  c.recordSent(0.0, 4, 400);
  EXPECT_FALSE(c.due(0.49));
  EXPECT_TRUE(c.due(0.5));
  c.recordSent(0.5, 4, 400);
  c.recordSent(1.0, 4, 400);
  EXPECT_DOUBLE_EQ(c.bytesPerSecond(1.0), 1200.0 / 5.0);
  // After the 5 s window the first share no longer counts.
  EXPECT_DOUBLE_EQ(c.bytesPerSecond(5.2), 800.0 / 5.0);
}

TEST(BandwidthSettings, FollowTheTeamParameters) {
  TeamParameters p;
  p.bandwidthBudget = 2000.0;
  p.shareRate = 3.0;
  p.shareDownsamplingFactor = 2;
  p.shareMaxDownsamplingFactor = 1;  // below the finest: raised to it
  const BandwidthSettings s = BandwidthSettings::from(p);
  EXPECT_DOUBLE_EQ(s.budget, 2000.0);
  EXPECT_DOUBLE_EQ(s.maxRate, 3.0);
  EXPECT_EQ(s.minFactor, 2);
  EXPECT_EQ(s.maxFactor, 2);
}

}  // namespace
}  // namespace team
