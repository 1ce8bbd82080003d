// TimeBase (issue 17, "time you can trust"): frames at 30 Hz from t = 10 s, arrivals on a
// receiver clock of their own (offset 1000 s), as the services see them.
#include "pipeline/time_base.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace pipeline {
namespace {

constexpr double kPeriod = 1.0 / 30.0;
constexpr double kClockOffset = 1000.0;  // the receiver's steady clock is not the robot's
using Verdict = TimeBase::Verdict;

// Believes and accepts frames 10 s .. 10 s + n periods; returns the next frame's time.
double runGenuine(TimeBase& base, int frames, double from = 10.0) {
  double t = from;
  for (int i = 0; i < frames; ++i, t += kPeriod) {
    EXPECT_EQ(base.judge(t, t + kClockOffset).verdict, Verdict::Believe) << t;
    base.accepted(t, t + kClockOffset);
  }
  return t;
}

TEST(TimeBase, OneSampleFarAheadIsRefusedAndTheNextGenuineFrameIsBelieved) {
  TimeBase base;
  const double t = runGenuine(base, 30);
  const TimeBase::Judgement hostile = base.judge(1.0e6, t + kClockOffset);
  EXPECT_EQ(hostile.verdict, Verdict::Refuse);
  EXPECT_EQ(hostile.reason, "time_far_ahead");
  EXPECT_EQ(base.judge(t, t + kClockOffset).verdict, Verdict::Believe);
  EXPECT_FALSE(base.candidatePending());  // the old base is alive: the candidate is dropped
}

TEST(TimeBase, OneSampleFarBehindIsRefused) {
  TimeBase base;
  const double t = runGenuine(base, 60);
  // 10 s + 2 s of frames; a sample at 0.5 s is 1.5 s behind, beyond the 1 s threshold.
  const TimeBase::Judgement old = base.judge(0.5, t + kClockOffset);
  EXPECT_EQ(old.verdict, Verdict::Refuse);
  EXPECT_EQ(old.reason, "time_far_behind");
  // 0.9 s behind is a late frame of the same base: believed (the stage refuses it as old).
  EXPECT_EQ(base.judge(t - kPeriod - 0.9, t + kClockOffset).verdict, Verdict::Believe);
}

TEST(TimeBase, NotFiniteIsRefused) {
  TimeBase base;
  runGenuine(base, 3);
  EXPECT_EQ(base.judge(std::numeric_limits<double>::quiet_NaN(), 0.0).reason, "time_not_finite");
  EXPECT_EQ(base.judge(std::numeric_limits<double>::infinity(), 0.0).reason, "time_not_finite");
}

TEST(TimeBase, ARestartedClockIsTakenAfterThreeFramesOverAThirdOfASecond) {
  TimeBase base;
  const double stop = runGenuine(base, 90);
  // The world restarts: frames from 1/30 s on, arriving 30 Hz from `arrival` on. Hand count:
  // frames 1..9 arrive within 8/30 = 0.267 s of the first (refused); frame 10 arrives 9/30 = 0.3 s
  // after it (>= confirmTime, and 10 >= 3 frames): the new base.
  const double arrival = stop + kClockOffset + 0.5;
  for (int k = 0; k < 9; ++k) {
    const TimeBase::Judgement j = base.judge((k + 1) * kPeriod, arrival + k * kPeriod);
    EXPECT_EQ(j.verdict, Verdict::Refuse) << k;
    EXPECT_EQ(j.reason, "time_far_behind");
  }
  EXPECT_EQ(base.judge(10 * kPeriod, arrival + 9 * kPeriod).verdict, Verdict::Restart);
  base.accepted(10 * kPeriod, arrival + 9 * kPeriod);
  EXPECT_EQ(base.judge(11 * kPeriod, arrival + 10 * kPeriod).verdict, Verdict::Believe);
}

TEST(TimeBase, ABurstOfAgreeingHostileSamplesBetweenTwoFramesRestartsNothing) {
  TimeBase base;
  double t = runGenuine(base, 30);
  // Between every two genuine frames, 5 hostile samples that agree on a base 10^6 s ahead.
  for (int frame = 0; frame < 60; ++frame, t += kPeriod) {
    for (int k = 0; k < 5; ++k) {
      const double fake = 1.0e6 + frame * 5 * kPeriod + k * kPeriod;
      EXPECT_EQ(base.judge(fake, t + kClockOffset + k * 1e-3).verdict, Verdict::Refuse);
    }
    ASSERT_EQ(base.judge(t, t + kClockOffset + 0.01).verdict, Verdict::Believe);
    base.accepted(t, t + kClockOffset);
  }
}

TEST(TimeBase, AStepOfTheRobotsTimeServiceIsTakenOnceItHolds) {
  TimeBase base;
  const double t = runGenuine(base, 30);
  // +5 s step, then the clock runs on from there.
  Verdict last = Verdict::Refuse;
  int refused = 0;
  for (int k = 0; k < 20 && last != Verdict::Restart; ++k) {
    last = base.judge(t + 5.0 + k * kPeriod, t + kClockOffset + k * kPeriod).verdict;
    refused += last == Verdict::Refuse ? 1 : 0;
  }
  EXPECT_EQ(last, Verdict::Restart);
  EXPECT_EQ(refused, 9);  // as for a restart: 0.3 s of frames
}

TEST(TimeBase, WithoutArrivalTimesTheFramesOwnTimesCount) {
  // In one process (arrival NaN) a restart is followed once the new frames span 0.3 s.
  TimeBase base;
  runGenuine(base, 60);
  int frames = 0;
  Verdict v = Verdict::Refuse;
  while (v != Verdict::Restart && frames < 30) {
    ++frames;
    v = base.judge(frames * kPeriod, std::numeric_limits<double>::quiet_NaN()).verdict;
  }
  EXPECT_EQ(v, Verdict::Restart);
  EXPECT_EQ(frames, 10);  // frame 10 at 10/30 s is 9/30 = 0.3 s after frame 1
}

TEST(TimeBase, ASourceThatWasSilentResumesOnItsBase) {
  TimeBase base;
  const double t = runGenuine(base, 30);
  // 3 s of silence (the mapper restarted): the clock advanced by the silence, believed; a frame
  // 3 s ahead after one period of silence is not.
  EXPECT_EQ(base.judge(t + 3.0, t + kClockOffset + 3.0).verdict, Verdict::Believe);
  EXPECT_EQ(base.judge(t + 3.0, t + kClockOffset).verdict, Verdict::Refuse);
}

}  // namespace
}  // namespace pipeline
