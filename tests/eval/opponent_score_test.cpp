// Opponent precision, recall and position error against the truth (issue 16).
#include "eval/opponent_score.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace eval {
namespace {

TEST(OpponentScore, PairsOneToOneWithinTheRadius) {
  // Opponents at (0, 0) and (2, 0). Tracks: (0.1, 0) 0.1 m from the first, (0.25, 0) also
  // within 0.3 m of it but farther (the first is taken: a false track), (2, 0.4) 0.4 m from the
  // second (beyond 0.3 m: false, and the second opponent is missed).
  const std::vector<Eigen::Vector2d> opponents{{0.0, 0.0}, {2.0, 0.0}};
  const std::vector<Eigen::Vector2d> tracks{{0.25, 0.0}, {0.1, 0.0}, {2.0, 0.4}};
  const OpponentScore s = scoreOpponents(tracks, opponents, 0.3);
  EXPECT_EQ(s.tracks, 3);
  EXPECT_EQ(s.opponents, 2);
  EXPECT_EQ(s.matched, 1);
  EXPECT_NEAR(s.precision(), 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(s.recall(), 0.5, 1e-12);
  EXPECT_NEAR(s.meanError(), 0.1, 1e-12);
  // A second sample: one track 0.2 m from the second opponent. Pooled: 2 of 4 tracks, 2 of 4
  // opponents, mean error (0.1 + 0.2) / 2 = 0.15.
  OpponentScore pooled = s;
  pooled += scoreOpponents(std::vector<Eigen::Vector2d>{{2.0, 0.2}}, opponents, 0.3);
  EXPECT_NEAR(pooled.precision(), 0.5, 1e-12);
  EXPECT_NEAR(pooled.recall(), 0.5, 1e-12);
  EXPECT_NEAR(pooled.meanError(), 0.15, 1e-12);
  // Nothing to count.
  const OpponentScore none = scoreOpponents({}, {}, 0.3);
  EXPECT_DOUBLE_EQ(none.precision(), 1.0);
  EXPECT_DOUBLE_EQ(none.recall(), 0.0);
  EXPECT_DOUBLE_EQ(none.meanError(), 0.0);
}

}  // namespace
}  // namespace eval
