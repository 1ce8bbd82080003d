// ClockOffsets (issue 17, item 1): teammates' clock offsets estimated from their shares' arrival,
// against ages worked out by hand.
#include "team/clock_offset.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>

namespace team {
namespace {

ClockOffsetSettings settings() {
  ClockOffsetSettings s;
  s.maxOffset = 0.5;
  s.maxSkew = 0.1;
  s.window = 10.0;
  s.confirmShares = 3;
  s.maxAge = 3.0;
  s.minDelay = 0.0;  // ages here are max(0, d − o); share-min-delay on its own below
  return s;
}

using V = ClockOffsets::Verdict;

// Judges a share and, as the fusion would, records it.
ClockOffsets::Judgement hand(ClockOffsets& clocks, std::uint16_t robot, double stamp, double now) {
  const ClockOffsets::Judgement j = clocks.judge(robot, stamp, now);
  if (j.verdict == V::Refuse) {
    clocks.refused(robot, stamp, now, j);
  } else {
    clocks.believed(robot, stamp, now, j);
  }
  return j;
}

// Delays (s) of ten shares, between 0 and 20 ms.
constexpr std::array<double, 10> kDelays{0.012, 0.003, 0.019, 0.007, 0.001,
                                         0.015, 0.010, 0.004, 0.018, 0.006};

// Teammate 2's clock runs 0.3 s ahead of the receiver's, teammate 3's 0.3 s behind; both send
// every 0.5 s (true time T = 100 + 0.5 k) and the share arrives after kDelays[k]. With d =
// now − stamp = delay ∓ 0.3, the estimate is the second-lowest d so far (the lowest for the
// first share), so the age is max(0, delay − second-lowest delay so far):
//   k = 0: o = 0.012 − 0.3, age 0;  k = 1: {12, 3} ms, o = 12 ms: age max(0, 3 − 12) = 0;
//   k = 2: {12, 3, 19}: o = 12 ms, age 7 ms;  k = 3: {.., 7}: o = 7 ms, age 0;
//   k = 4: {.., 1}: o = 3 ms, age 0;  from then on o = 3 ms: ages 12, 7, 1, 15, 3 ms.
// From the fifth share on every age is within 3 ms (the second-lowest delay) of the true delay.
TEST(ClockOffsets, TeammatesAheadAndBehindAreHeardWithTheirAgesInTheReceiversClock) {
  constexpr std::array<double, 10> kAges{0.0,   0.0,   0.007, 0.0,   0.0,
                                         0.012, 0.007, 0.001, 0.015, 0.003};
  for (const double offset : {0.3, -0.3}) {  // sender clock minus receiver clock
    ClockOffsets clocks(settings());
    for (std::size_t k = 0; k < kDelays.size(); ++k) {
      const double sent = 100.0 + 0.5 * static_cast<double>(k);
      const ClockOffsets::Judgement j = hand(clocks, 2, sent + offset, sent + kDelays[k]);
      ASSERT_NE(j.verdict, V::Refuse) << offset << " " << k << ": " << j.detail;
      EXPECT_EQ(j.verdict, k == 0 ? V::NewBase : V::Believe);
      EXPECT_NEAR(j.age, kAges[k], 1e-9) << offset << " " << k;
      if (k >= 4) {
        EXPECT_LE(std::abs(j.age - kDelays[k]), 0.003 + 1e-9);
      }
    }
    // The estimate: −offset plus the second-lowest delay, 3 ms.
    EXPECT_NEAR(*clocks.offset(2, 105.0), -offset + 0.003, 1e-9);
    EXPECT_EQ(clocks.newBases(), 0U);
  }
}

// Once all clocks agree, the estimate is the least delay and nothing is refused (the in-process
// team: every share is fused one frame, 1/30 s, after its stamp; ages 0).
TEST(ClockOffsets, OneClockGivesTheLeastDelay) {
  ClockOffsets clocks(settings());
  for (int k = 0; k < 40; ++k) {
    const double stamp = 1.0 + k / 2.0;
    const ClockOffsets::Judgement j = hand(clocks, 2, stamp, stamp + 1.0 / 30.0);
    EXPECT_NE(j.verdict, V::Refuse);
    EXPECT_NEAR(j.age, 0.0, 1e-9);
  }
  EXPECT_NEAR(*clocks.offset(2, 21.0), 1.0 / 30.0, 1e-9);
}

// A single share 10^6 s ahead fits no clock: refused as from the future, no candidate, and the
// estimate stays 10 ms. One 0.2 s ahead of the estimate (within the bound) is refused too and
// begins a candidate, which the next genuine share drops. One 90 ms faster than the others
// (within share-max-clock-skew) is believed but, being the lowest alone, moves the estimate
// (the second-lowest) by nothing.
TEST(ClockOffsets, ASingleFarOffShareIsRefusedAndDoesNotMoveTheEstimate) {
  ClockOffsets clocks(settings());
  for (int k = 0; k < 4; ++k) {
    hand(clocks, 2, 10.0 + k / 2.0, 10.01 + k / 2.0);
  }
  ASSERT_NEAR(*clocks.offset(2, 12.0), 0.01, 1e-9);

  ClockOffsets::Judgement j = hand(clocks, 2, 1e6, 12.0);
  EXPECT_EQ(j.verdict, V::Refuse);
  EXPECT_EQ(j.reason, RejectReason::FromFuture);
  EXPECT_FALSE(j.candidate);
  EXPECT_NEAR(*clocks.offset(2, 12.0), 0.01, 1e-9);

  // d = 12.1 − 12.3 = −0.2 < 0.01 − 0.1.
  j = hand(clocks, 2, 12.3, 12.1);
  EXPECT_EQ(j.reason, RejectReason::FromFuture);
  EXPECT_TRUE(j.candidate);
  EXPECT_NEAR(*clocks.offset(2, 12.1), 0.01, 1e-9);
  j = hand(clocks, 2, 12.5, 12.51);
  EXPECT_EQ(j.verdict, V::Believe);

  // d = −0.08: the lowest of the window, which the second-lowest (0.01) ignores; its age 0.
  j = hand(clocks, 2, 13.08, 13.0);
  EXPECT_EQ(j.verdict, V::Believe);
  EXPECT_DOUBLE_EQ(j.age, 0.0);
  EXPECT_NEAR(*clocks.offset(2, 13.0), 0.01, 1e-9);
  EXPECT_NEAR(hand(clocks, 2, 13.5, 13.51).age, 0.0, 1e-9);  // d = 0.01 = o
  // A share 10^6 s old fits no clock either.
  EXPECT_EQ(hand(clocks, 2, -1e6, 14.0).reason, RejectReason::TooOld);
  EXPECT_NEAR(*clocks.offset(2, 14.0), 0.01, 1e-9);
  EXPECT_EQ(clocks.newBases(), 0U);
}

// The teammate restarts with its clock 0.4 s back (d: 0.01 → 0.41): its first share, stamped
// 22.2 ≤ the newest 22.5 and 0.4 s later than the base explains, begins a run (out_of_order);
// the second, stamped 22.7, continues it (0.412 within 0.1 of 0.41) and is refused too, though a
// delayed share of the old base would look the same alone; the third confirms it: o =
// second-lowest of {0.41, 0.412, 0.405} = 0.41, its age 0.405 − 0.41 < 0 → 0. Its clock then steps
// 0.3 s ahead (d → 0.11): refused twice as from the future (0.11 < 0.41 − 0.1), confirmed by the
// third.
TEST(ClockOffsets, ATeammatesRestartIsConfirmedAndResetsTheEstimate) {
  ClockOffsets clocks(settings());
  for (int k = 0; k < 6; ++k) {
    hand(clocks, 2, 20.0 + k / 2.0, 20.01 + k / 2.0);  // newest stamp 22.5, o = 0.01
  }
  // New base: stamps 22.2, 22.7, 23.2 (the first two not after 22.5), arrivals d later.
  ClockOffsets::Judgement j = hand(clocks, 2, 22.2, 22.61);
  EXPECT_EQ(j.verdict, V::Refuse);
  EXPECT_EQ(j.reason, RejectReason::OutOfOrder);
  j = hand(clocks, 2, 22.7, 23.112);
  EXPECT_EQ(j.verdict, V::Refuse);
  EXPECT_EQ(j.reason, RejectReason::OutOfOrder);
  j = hand(clocks, 2, 23.2, 23.605);
  EXPECT_EQ(j.verdict, V::NewBase) << j.detail;
  EXPECT_DOUBLE_EQ(j.age, 0.0);
  EXPECT_NEAR(*clocks.offset(2, 23.605), 0.41, 1e-9);
  EXPECT_EQ(clocks.newBases(), 1U);
  EXPECT_NEAR(hand(clocks, 2, 23.7, 24.12).age, 0.01, 1e-9);  // d = 0.42, o = 0.41

  // Ahead by 0.3: d = 0.11.
  EXPECT_EQ(hand(clocks, 2, 24.5, 24.61).reason, RejectReason::FromFuture);
  EXPECT_EQ(hand(clocks, 2, 25.0, 25.11).reason, RejectReason::FromFuture);
  EXPECT_EQ(hand(clocks, 2, 25.5, 25.61).verdict, V::NewBase);
  EXPECT_NEAR(*clocks.offset(2, 25.61), 0.11, 1e-9);
  EXPECT_EQ(clocks.newBases(), 2U);
}

// Interleaved genuine shares keep the old base: a run of far-off shares is broken by every
// genuine one, so fewer than share-clock-confirm-shares far-off shares between two genuine ones,
// however many in all, never move the estimate (d: hostile −0.35, genuine 0.01).
TEST(ClockOffsets, FarOffSharesBetweenGenuineOnesNeverConfirmABase) {
  ClockOffsets clocks(settings());
  // Three genuine shares first: a base of fewer believed shares than share-clock-confirm-shares
  // is young and takes faster shares (YoungBaseIsLoweredByAFasterShare).
  for (int k = -3; k < 0; ++k) {
    hand(clocks, 2, 30.0 + k / 2.0, 30.01 + k / 2.0);
  }
  hand(clocks, 2, 30.0, 30.01);
  for (int k = 1; k < 20; ++k) {
    const double t = 30.0 + k / 2.0;
    EXPECT_EQ(hand(clocks, 2, t + 0.35, t).reason, RejectReason::FromFuture);
    EXPECT_EQ(hand(clocks, 2, t, t + 0.01).verdict, V::Believe);
  }
  EXPECT_NEAR(*clocks.offset(2, 40.0), 0.01, 1e-9);
  EXPECT_EQ(clocks.newBases(), 0U);
}

// Beyond share-max-clock-offset: a teammate 0.7 s behind (d = 0.705) or 0.55 s ahead (d =
// −0.545) is refused as clock_offset from its first share on; one 0.7 s ahead (d = −0.695,
// beyond −(0.5 + 0.1)) fits no clock at all and is from the future; at 0.45 s it is heard.
// The first share after a start was the teammate's last one kept for late joiners, 0.4 s old
// (d = 0.41); the next ones are fresh (d = 0.01). While the base holds fewer than 3 believed
// shares a faster one is believed: age max(0, d − o) = 0 (o, the second-lowest d of {0.41,
// 0.01}, is still 0.41), and from the third share on o = 0.01 (the second-lowest of {0.41,
// 0.01, 0.01}), so the fourth, d = 0.02, is 0.01 s old.
TEST(ClockOffsets, YoungBaseIsLoweredByAFasterShare) {
  ClockOffsets clocks(settings());
  EXPECT_EQ(hand(clocks, 3, 10.0, 10.41).verdict, V::NewBase);
  const auto second = hand(clocks, 3, 10.5, 10.51);
  EXPECT_EQ(second.verdict, V::Believe) << second.detail;
  EXPECT_DOUBLE_EQ(second.age, 0.0);
  EXPECT_EQ(hand(clocks, 3, 11.0, 11.01).verdict, V::Believe);
  EXPECT_NEAR(*clocks.offset(3, 11.01), 0.01, 1e-9);
  EXPECT_NEAR(hand(clocks, 3, 11.5, 11.52).age, 0.01, 1e-9);
  // No longer young: a share 0.3 s faster than the base is from the future.
  EXPECT_EQ(hand(clocks, 3, 12.3, 12.01).reason, RejectReason::FromFuture);
}

TEST(ClockOffsets, AnOffsetBeyondTheBoundIsRefused) {
  for (const double offset : {0.7, -0.55, -0.7}) {
    ClockOffsets clocks(settings());
    for (int k = 0; k < 5; ++k) {
      const double t = 50.0 + k / 2.0;
      const ClockOffsets::Judgement j = hand(clocks, 3, t - offset, t + 0.005);
      EXPECT_EQ(j.verdict, V::Refuse);
      EXPECT_EQ(j.reason, offset < -0.6 ? RejectReason::FromFuture : RejectReason::ClockOffset)
          << j.detail;
    }
    EXPECT_FALSE(clocks.offset(3, 53.0).has_value());
  }
  ClockOffsets clocks(settings());
  EXPECT_EQ(hand(clocks, 3, 49.55, 50.0).verdict, V::NewBase);
  EXPECT_NEAR(*clocks.offset(3, 50.0), 0.45, 1e-9);
}

// The window: shares older than share-clock-window no longer count. A teammate seen at d = 0.01
// until t = 60 and at 0.05 from then on (its clock drifted, or the link slowed) is estimated at
// 0.05 once the old shares are 10 s old.
TEST(ClockOffsets, TheWindowForgetsOldShares) {
  ClockOffsets clocks(settings());
  for (int k = 0; k <= 20; ++k) {
    hand(clocks, 2, 50.0 + k / 2.0, 50.01 + k / 2.0);
  }
  for (int k = 1; k <= 22; ++k) {
    hand(clocks, 2, 60.0 + k / 2.0, 60.05 + k / 2.0);
  }
  // At 71.05 the last share at 0.01 (60.01) is 11.04 s old.
  EXPECT_NEAR(*clocks.offset(2, 71.05), 0.05, 1e-9);
}

// share-min-delay m = 1/30 s: every age grows by m and the share's time in the receiver's clock
// is t + o − m. In one process a share is fused one frame after its stamp (d = 1/30 s): its age
// is then 1/30 s, as on one clock. Across hosts, a teammate 0.3 s ahead whose shares arrive 5 and
// 2 ms late: o = second-lowest of {−0.295, −0.298} = −0.295, the second share's age
// max(0, −0.298 + 0.295) + 1/30 = 1/30 s; the base is young (two shares), so the decoder places
// the second share by its own d: offset min(−0.295, −0.298) − 1/30.
TEST(ClockOffsets, TheMinDelayIsAddedToEveryAge) {
  ClockOffsetSettings s = settings();
  s.minDelay = 1.0 / 30.0;
  ClockOffsets clocks(s);
  for (int k = 0; k < 5; ++k) {
    const double stamp = 1.0 + k / 2.0;
    EXPECT_NEAR(hand(clocks, 2, stamp, stamp + 1.0 / 30.0).age, 1.0 / 30.0, 1e-12);
  }
  EXPECT_NEAR(hand(clocks, 3, 10.3, 10.005).age, 1.0 / 30.0, 1e-12);
  const ClockOffsets::Judgement j = hand(clocks, 3, 10.8, 10.502);
  EXPECT_NEAR(j.age, 1.0 / 30.0, 1e-12);
  EXPECT_NEAR(j.offset, -0.298 - 1.0 / 30.0, 1e-12);
  // A later share, 20 ms late (d = −0.28, 15 ms above o): 0.015 + 1/30 old.
  EXPECT_NEAR(hand(clocks, 3, 11.3, 11.02).age, 0.015 + 1.0 / 30.0, 1e-12);
}

}  // namespace
}  // namespace team
