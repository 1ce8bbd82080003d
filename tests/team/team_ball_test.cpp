// TeamBall (team_ball.hpp): teammates' balls predicted and inflated by age and reliability,
// gated by Mahalanobis distance and fused by Kalman updates, against numbers worked by hand.
// Positions and variances are powers of two (or short decimals) so that the floats of a share
// carry them exactly or to 1e-8.
#include "team/team_ball.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace team {
namespace {

constexpr double kNow = 10.0;

// A share's ball at `position` with variance `variance` on both axes, `age` s before the share.
ShareBall shareBall(double x, double y, double variance, double age = 0.0, double vx = 0.0,
                    double validity = 1.0) {
  ShareBall b;
  b.validity = static_cast<float>(validity);
  b.age = static_cast<float>(age);
  b.position = {static_cast<float>(x), static_cast<float>(y)};
  b.velocity = {static_cast<float>(vx), 0.0F};
  b.covariance = {static_cast<float>(variance), 0.0F, static_cast<float>(variance)};
  return b;
}

grid::BallModel ownBall(double x, double y, double variance, double validity = 1.0) {
  grid::BallModel b;
  b.time = kNow;
  b.position = {x, y};
  b.covariance = Eigen::Matrix2d::Identity() * variance;
  b.validity = validity;
  return b;
}

TEST(TeamBall, GateIsTheChiSquareQuantileInClosedForm) {
  TeamBallSettings s;
  s.gateProbability = 0.99;
  // −2·ln(0.01) = 9.21034
  EXPECT_NEAR(s.gate(), 9.21034, 1e-5);
  s.gateProbability = 1.0 - std::exp(-2.0);  // −2·ln(e^−2) = 4
  EXPECT_NEAR(s.gate(), 4.0, 1e-12);
}

// Own (0, 0) and a fresh, fully reliable teammate's (0.5, 0), both Σ = 0.0625·I:
// K = Σ(Σ + Σ)⁻¹ = ½·I, x = 0.25, P = (I − K)Σ(I − K)ᵀ + KΣKᵀ = ¼Σ + ¼Σ = 0.03125·I.
// Gate: d² = 0.25 / 0.125 = 2 ≤ 9.21.
TEST(TeamBall, TwoEqualCovarianceBallsFuseToTheMidpointWithHalfTheCovariance) {
  TeamBall team;
  team.receive(2, shareBall(0.5, 0.0, 0.0625), kNow, 1.0);
  const grid::BallModel own = ownBall(0.0, 0.0, 0.0625);
  const TeamBall::Result r = team.fuse(kNow, &own);
  ASSERT_TRUE(r.valid);
  EXPECT_TRUE(r.ownTookPart);
  EXPECT_EQ(r.teammatesFused, 1);
  EXPECT_EQ(r.teammatesRejected, 0);
  EXPECT_NEAR(r.ball.position.x(), 0.25, 1e-12);
  EXPECT_NEAR(r.ball.position.y(), 0.0, 1e-12);
  EXPECT_NEAR(r.ball.covariance(0, 0), 0.03125, 1e-12);
  EXPECT_NEAR(r.ball.covariance(1, 1), 0.03125, 1e-12);
  EXPECT_NEAR(r.ball.covariance(0, 1), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.ball.time, kNow);
  EXPECT_EQ(team.fusedBalls(), 1U);
}

// The inflation rule with σv = 0.2 m/s, σa = 0.4 m/s², T = 3 s. Teammate 3's ball is 1 s old:
// Σ = 0.02·I at (0.3, 0) rolling at 0.2 m/s → at now (0.5, 0),
// P = 0.02 + σv²·dt² + σa²·dt⁴/4 = 0.02 + 0.04 + 0.16/4 = 0.1 (·I), validity 0.9 − 1/3 = 0.5667.
// Teammate 2's is fresh, Σ = 0.025·I at (0, 0). No own ball: both agree (d² = 0.25/0.125 = 2),
// the more precise (2) is the reference. K = 0.025 / 0.125 = 0.2:
// x = 0.2·0.5 = 0.1, P = 0.8²·0.025 + 0.2²·0.1 = 0.016 + 0.004 = 0.02, vx = 0.2·0.2 = 0.04.
// The old ball counts a fifth; fresh, with Σ = 0.02, it would have counted more than half.
TEST(TeamBall, AnOlderBallCountsLessByItsInflatedCovariance) {
  TeamBallSettings s;
  s.velocityStdDev = 0.2;
  s.accelerationStdDev = 0.4;
  s.validityDecayTime = 3.0;
  TeamBall team(s);
  team.receive(2, shareBall(0.0, 0.0, 0.025), kNow, 1.0);
  team.receive(3, shareBall(0.3, 0.0, 0.02, 1.0, 0.2, 0.9), kNow, 1.0);
  const auto old = team.teammate(3, kNow);
  ASSERT_TRUE(old.has_value());
  EXPECT_NEAR(old->position.x(), 0.5, 1e-7);
  EXPECT_NEAR(old->covariance(0, 0), 0.1, 1e-8);
  EXPECT_NEAR(old->covariance(1, 1), 0.1, 1e-8);
  EXPECT_NEAR(old->validity, 0.9 - 1.0 / 3.0, 1e-7);

  const TeamBall::Result r = team.fuse(kNow, nullptr);
  ASSERT_TRUE(r.valid);
  EXPECT_FALSE(r.ownTookPart);
  EXPECT_EQ(r.teammatesFused, 2);
  EXPECT_NEAR(r.ball.position.x(), 0.1, 1e-7);
  EXPECT_NEAR(r.ball.covariance(0, 0), 0.02, 1e-8);
  EXPECT_NEAR(r.ball.velocity.x(), 0.04, 1e-7);
  EXPECT_NEAR(r.ball.validity, 1.0, 1e-7);  // the largest that took part: teammate 2's
}

// Reliability r divides the covariance: r = 0.5 turns Σ = 0.02 into 0.04 (half the information).
TEST(TeamBall, AnUnreliableSendersBallCountsAsAFractionOfAnObservation) {
  TeamBall team;
  team.receive(2, shareBall(1.0, 1.0, 0.02), kNow, 0.5);
  const auto e = team.teammate(2, kNow);
  ASSERT_TRUE(e.has_value());
  EXPECT_NEAR(e->covariance(0, 0), 0.04, 1e-8);
  EXPECT_NEAR(e->covariance(0, 1), 0.0, 1e-12);
}

// Own (0, 0) and the teammate's ball both Σ = 0.01·I: S = 0.02·I, gate 9.21 (p = 0.99).
// At x = 0.42: d² = 0.1764 / 0.02 = 8.82, fused. At 0.43: 0.1849 / 0.02 = 9.245, an outlier;
// at 1 m: 50. The result is then the own ball as it was; the outlier is counted once per share.
TEST(TeamBall, ABallBeyondTheGateIsRejectedAndCountedOnce) {
  const grid::BallModel own = ownBall(0.0, 0.0, 0.01);
  {
    TeamBall team;
    team.receive(2, shareBall(0.42, 0.0, 0.01), kNow, 1.0);
    EXPECT_EQ(team.fuse(kNow, &own).teammatesFused, 1);
  }
  for (const double x : {0.43, 1.0}) {
    TeamBall team;
    team.receive(2, shareBall(x, 0.0, 0.01), kNow, 1.0);
    const TeamBall::Result r = team.fuse(kNow, &own);
    ASSERT_TRUE(r.valid);
    EXPECT_EQ(r.teammatesFused, 0) << x;
    EXPECT_EQ(r.teammatesRejected, 1) << x;
    EXPECT_DOUBLE_EQ(r.ball.position.x(), 0.0) << x;
    EXPECT_DOUBLE_EQ(r.ball.covariance(0, 0), 0.01) << x;
    team.fuse(kNow + 0.033, &own);
    EXPECT_EQ(team.rejectedBalls(), 1U) << x;
    // The teammate's next share is judged again.
    team.receive(2, shareBall(x, 0.0, 0.01), kNow + 0.5, 1.0);
    team.fuse(kNow + 0.5, &own);
    EXPECT_EQ(team.rejectedBalls(), 2U) << x;
    EXPECT_EQ(team.receivedBalls(), 2U) << x;
  }
}

// Without an own ball the teammates are gated among themselves. 2 at (0, 0) and 3 at (0.1, 0),
// Σ = 0.01·I each, agree (d² = 0.01/0.02 = 0.5); 4 at (2, 0) with Σ = 0.0001·I is far more
// precise but agrees with nobody (d² = 4/0.0101 = 396): 2 is the reference (one agreement, as
// 3, and the lower id at an equal det), 4 an outlier. x = 0.05, P = 0.005·I.
TEST(TeamBall, WithoutAnOwnBallTheConsensusOfTeammatesRejectsTheOddOneOut) {
  TeamBall team;
  team.receive(2, shareBall(0.0, 0.0, 0.01), kNow, 1.0);
  team.receive(3, shareBall(0.1, 0.0, 0.01), kNow, 1.0);
  team.receive(4, shareBall(2.0, 0.0, 0.0001), kNow, 1.0);
  const TeamBall::Result r = team.fuse(kNow, nullptr);
  ASSERT_TRUE(r.valid);
  EXPECT_EQ(r.teammatesFused, 2);
  EXPECT_EQ(r.teammatesRejected, 1);
  EXPECT_NEAR(r.ball.position.x(), 0.05, 1e-8);
  EXPECT_NEAR(r.ball.covariance(0, 0), 0.005, 1e-9);
  EXPECT_EQ(team.rejectedBalls(), 1U);
}

// An own ball below team-ball-own-min-validity (0.5) neither takes part nor gates: the
// teammate's ball at 1 m is then the team ball as it is.
TEST(TeamBall, AnInvalidOwnBallTakesNoPart) {
  TeamBall team;
  team.receive(2, shareBall(1.0, 0.0, 0.01), kNow, 1.0);
  const grid::BallModel own = ownBall(0.0, 0.0, 0.01, 0.4);
  const TeamBall::Result r = team.fuse(kNow, &own);
  ASSERT_TRUE(r.valid);
  EXPECT_FALSE(r.ownTookPart);
  EXPECT_EQ(r.teammatesFused, 1);
  EXPECT_NEAR(r.ball.position.x(), 1.0, 1e-7);
  EXPECT_NEAR(r.ball.validity, 1.0, 1e-7);
}

// Validity 0.3 decays by dt / 3 s: gone after 0.9 s. A ball older than max-teammodel-age (3 s)
// is gone too, whatever its validity; forget() drops a teammate at once; an older share than the
// one held is ignored.
TEST(TeamBall, StaleForgottenAndOutOfOrderBallsDoNotCount) {
  TeamBall team;
  team.receive(2, shareBall(0.0, 0.0, 0.01, 0.0, 0.0, 0.3), kNow, 1.0);
  EXPECT_TRUE(team.teammate(2, kNow + 0.8).has_value());
  EXPECT_FALSE(team.teammate(2, kNow + 0.91).has_value());
  EXPECT_FALSE(team.fuse(kNow + 0.91, nullptr).valid);

  TeamBallSettings s;
  s.validityDecayTime = 100.0;
  TeamBall slow(s);
  slow.receive(2, shareBall(0.0, 0.0, 0.01), kNow, 1.0);
  EXPECT_TRUE(slow.teammate(2, kNow + 2.9).has_value());
  EXPECT_FALSE(slow.teammate(2, kNow + 3.01).has_value());

  slow.receive(2, shareBall(0.5, 0.0, 0.01), kNow - 0.5, 1.0);  // older: ignored
  EXPECT_NEAR(slow.teammate(2, kNow)->position.x(), 0.0, 1e-12);
  EXPECT_EQ(slow.receivedBalls(), 1U);
  slow.forget(2);
  EXPECT_FALSE(slow.teammate(2, kNow).has_value());
}

// The Kalman updates in robot order give what the information form Σ⁻¹-weighted mean gives,
// whatever the robots' ids: three balls with Σ = 0.04, 0.02, 0.01 (information 25, 50, 100) at
// x = 0, 0.35, 0.7. 0 and 0.7 disagree (d² = 0.49 / 0.05 = 9.8 > 9.21), 0.35 agrees with both
// (2.04 and 4.08) and is the reference: all three are fused, x = (0 + 17.5 + 70) / 175 = 0.5,
// P = 1/175 = 0.0057143.
TEST(TeamBall, FusionDoesNotDependOnTheOrderOfTeammates) {
  const double xs[] = {0.0, 0.35, 0.7};
  const double vars[] = {0.04, 0.02, 0.01};
  const std::uint16_t orders[][3] = {{2, 3, 4}, {4, 3, 2}, {3, 4, 2}};
  for (const auto& ids : orders) {
    TeamBall team;
    for (int i = 0; i < 3; ++i) {
      team.receive(ids[i], shareBall(xs[i], 0.0, vars[i]), kNow, 1.0);
    }
    const TeamBall::Result r = team.fuse(kNow, nullptr);
    EXPECT_EQ(r.teammatesFused, 3);
    EXPECT_NEAR(r.ball.position.x(), 0.5, 1e-7);
    EXPECT_NEAR(r.ball.covariance(0, 0), 1.0 / 175.0, 1e-9);
  }
}

TEST(TeamBall, ABalllessShareOrAMalformedBallIsNoBall) {
  TeamBall team;
  team.receive(2, ShareBall{}, kNow, 1.0);
  ShareBall nan = shareBall(0.0, 0.0, 0.01);
  nan.position[0] = std::nanf("");
  team.receive(3, nan, kNow, 1.0);
  EXPECT_EQ(team.receivedBalls(), 0U);
  EXPECT_FALSE(team.fuse(kNow, nullptr).valid);
}

}  // namespace
}  // namespace team
