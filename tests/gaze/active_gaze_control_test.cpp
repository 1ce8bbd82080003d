// ActiveGazeControl on maps built in code: what attracts the gaze (an unexplored region, an
// obstacle edge), the target switching rule, the fallback rule, body exclusion, bad input and
// live parameters.
#include "gaze/active_gaze_control.hpp"

#include <gtest/gtest.h>

#include <random>

#include "test_maps.hpp"

namespace gaze {
namespace {

const grid::CameraModel kCamera;

GazeInput inputFor(const grid::ObstacleGridMap& map, double time = 0.0) {
  GazeInput in;
  in.time = time;
  in.obstacles = &map;
  in.robot.localizationReliability = 1.0;
  in.ball.position = Eigen::Vector2d(1.0, -1.2);
  in.ball.validity = 1.0;
  const grid::PanTilt look = kCamera.lookAt({1.0, 0.0});
  in.head.pan = look.pan;
  in.head.tilt = look.tilt;
  return in;
}

// Known free ground (0 bit) except for `patch`.
grid::ObstacleGridMap freeExcept(const std::function<float(const Eigen::Vector2d&)>& patch) {
  return test::mapOf(patch);
}

class Attraction : public ::testing::TestWithParam<bool> {};

TEST_P(Attraction, AnUnexploredRegionAttractsTheGaze) {
  const Eigen::Vector2d unknown(1.4, 1.1);
  const grid::ObstacleGridMap map = freeExcept(
      [&](const Eigen::Vector2d& w) { return (w - unknown).norm() < 0.5 ? 0.5F : 0.0F; });
  ActiveGazeControl control(map, kCamera);
  control.parameters().useFove = GetParam();
  const GazeDecision& d = control.update(inputFor(map));
  ASSERT_EQ(d.behavior, HeadBehavior::ActiveGaze);
  ASSERT_TRUE(d.newTarget);
  EXPECT_LT((d.target.world - unknown).norm(), 0.5) << d.target.world.transpose();
}

TEST_P(Attraction, AnObstacleEdgeAttractsTheGaze) {
  // A pole of 0.2 m radius seen as occupied inside, with an uncertain rim (p = 0.5) around it.
  const Eigen::Vector2d pole(1.8, -0.7);
  const grid::ObstacleGridMap map = freeExcept([&](const Eigen::Vector2d& w) {
    const double d = (w - pole).norm();
    return d < 0.2 ? 1.0F : (d < 0.32 ? 0.5F : 0.0F);
  });
  ActiveGazeControl control(map, kCamera);
  control.parameters().useFove = GetParam();
  const GazeDecision& d = control.update(inputFor(map));
  ASSERT_TRUE(d.newTarget);
  EXPECT_LT((d.target.world - pole).norm(), 0.45) << d.target.world.transpose();
}

INSTANTIATE_TEST_SUITE_P(WithAndWithoutFove, Attraction, ::testing::Bool());

TEST(ActiveGazeControl, CandidatesAreRankedByFove) {
  const grid::ObstacleGridMap map = test::realisticMap();
  ActiveGazeControl control(map, kCamera);
  const GazeDecision& d = control.update(inputFor(map));
  ASSERT_GE(d.candidates.size(), 5U);
  for (std::size_t i = 1; i < d.candidates.size(); ++i) {
    EXPECT_GE(d.candidates[i - 1].fove, d.candidates[i].fove);
  }
  // The target is the best candidate; the forced ones are among the candidates.
  EXPECT_EQ(d.target.world, d.candidates.front().world);
  int forced = 0;
  for (const GazeCandidate& c : d.candidates) {
    forced += c.origin == ParticleOrigin::Ball || c.origin == ParticleOrigin::Front ? 1 : 0;
    EXPECT_GT(c.fove, 0.0);
  }
  EXPECT_EQ(forced, 2);
  // Without FOVE the order is the particle order (6.34).
  control.parameters().useFove = false;
  const GazeDecision& e = control.update(inputFor(map, 0.1));
  for (std::size_t i = 1; i < e.candidates.size(); ++i) {
    EXPECT_GE(e.candidates[i - 1].entropy * e.candidates[i - 1].weight,
              e.candidates[i].entropy * e.candidates[i].weight);
  }
}

TEST(ActiveGazeControl, TargetIsKeptUntilReachedAndDwelt) {
  const grid::ObstacleGridMap map = test::realisticMap();
  // A dwell of 0.1 s (the default is 0: the next target the frame the head arrives).
  GazeParameters dwell;
  dwell.targetDwellTime = 0.1;
  ActiveGazeControl control(map, kCamera, dwell);
  const GazeParameters& p = control.parameters();
  GazeInput in = inputFor(map);
  const GazeDecision& first = control.update(in);
  ASSERT_TRUE(first.newTarget);
  const Eigen::Vector2d target = first.target.world;
  const grid::PanTilt angles = first.target.angles;
  // The head has not moved: the target stays (until the timeout).
  in.time = 0.5;
  EXPECT_FALSE(control.update(in).newTarget);
  EXPECT_EQ(control.decision().target.world, target);
  // The head arrives at 0.6 s; it has to stay target-dwell-time (0.1 s).
  ASSERT_DOUBLE_EQ(p.targetDwellTime, 0.1);
  in.head.pan = angles.pan + 0.5 * p.targetReachedAngle;
  in.head.tilt = angles.tilt - 0.5 * p.targetReachedAngle;
  in.time = 0.6;
  EXPECT_FALSE(control.update(in).newTarget);
  in.time = 0.68;
  EXPECT_FALSE(control.update(in).newTarget);
  in.time = 0.71;
  EXPECT_TRUE(control.update(in).newTarget);
  EXPECT_EQ(control.decision().targetCount, 2U);
  // The used target is marked for inhibition of return.
  ASSERT_EQ(control.inhibition().marks().size(), 1U);
  EXPECT_EQ(control.inhibition().marks()[0].position, target);
  // A target never reached is given up after target-timeout (1.5 s).
  in.head.pan = -1.5;
  in.time = 0.71 + 1.4;
  EXPECT_FALSE(control.update(in).newTarget);
  in.time = 0.71 + 1.55;
  EXPECT_TRUE(control.update(in).newTarget);
}

TEST(ActiveGazeControl, WithoutDwellTheNextTargetComesTheFrameTheHeadArrives) {
  const grid::ObstacleGridMap map = test::realisticMap();
  ActiveGazeControl control(map, kCamera);
  const GazeParameters& p = control.parameters();
  ASSERT_DOUBLE_EQ(p.targetDwellTime, 0.0);
  GazeInput in = inputFor(map);
  const GazeDecision& first = control.update(in);
  ASSERT_TRUE(first.newTarget);
  const grid::PanTilt angles = first.target.angles;
  in.time = 0.5;
  EXPECT_FALSE(control.update(in).newTarget);  // not reached yet
  in.head.pan = angles.pan + 0.5 * p.targetReachedAngle;
  in.head.tilt = angles.tilt - 0.5 * p.targetReachedAngle;
  in.time = 0.6;
  EXPECT_TRUE(control.update(in).newTarget);
  EXPECT_EQ(control.decision().targetCount, 2U);
}

TEST(ActiveGazeControl, ARestartedClockChoosesAFreshTargetAtOnce) {
  // A target chosen at t = 100 s, not reached: without restartClock a clock that restarts at 0
  // would keep it until 100 + target-timeout; after restartClock the first frame chooses anew
  // and the inhibition marks of the old time base are gone. With a dwell of 0.1 s, so that the
  // reached target is kept for a frame.
  const grid::ObstacleGridMap map = test::realisticMap();
  GazeParameters dwell;
  dwell.targetDwellTime = 0.1;
  ActiveGazeControl control(map, kCamera, dwell);
  GazeInput in = inputFor(map, 100.0);
  ASSERT_TRUE(control.update(in).newTarget);
  in.head.pan = control.decision().target.angles.pan;
  in.head.tilt = control.decision().target.angles.tilt;
  in.time = 100.2;
  ASSERT_FALSE(control.update(in).newTarget);  // reached
  in.time = 100.31;
  ASSERT_TRUE(control.update(in).newTarget);  // and dwelt 0.1 s: marked, a second target
  ASSERT_EQ(control.inhibition().marks().size(), 1U);
  in.head.pan = -1.5;
  in.time = 0.0;
  EXPECT_FALSE(control.update(in).newTarget) << "the old target should still block";
  control.restartClock();
  EXPECT_TRUE(control.inhibition().marks().empty());
  in.time = 0.033;
  EXPECT_TRUE(control.update(in).newTarget);
  EXPECT_EQ(control.decision().targetCount, 1U);
}

TEST(ActiveGazeControl, FallbackBehavioursRunUntilRecovery) {
  const grid::ObstacleGridMap map = test::realisticMap();
  ActiveGazeControl control(map, kCamera);
  GazeInput in = inputFor(map);
  in.robot.localizationReliability = 0.1;
  EXPECT_EQ(control.update(in).behavior, HeadBehavior::LookAround);
  EXPECT_EQ(control.decision().fallback, FallbackReason::LocalizationLost);
  EXPECT_TRUE(control.decision().mapBuilt);  // the map is built regardless
  in.robot.localizationReliability = 0.9;
  in.ball.validity = 0.0;
  in.time = 0.1;
  EXPECT_EQ(control.update(in).behavior, HeadBehavior::LookForBall);
  in.ball.validity = 1.0;
  in.time = 0.2;
  const GazeDecision& d = control.update(in);
  EXPECT_EQ(d.behavior, HeadBehavior::ActiveGaze);
  EXPECT_TRUE(d.newTarget);  // entering active gaze chooses at once
  // A requested fixed behaviour runs whatever the state.
  control.request(HeadBehavior::LookStraight);
  in.time = 0.3;
  EXPECT_EQ(control.update(in).behavior, HeadBehavior::LookStraight);
  EXPECT_EQ(control.decision().fallback, FallbackReason::None);
}

TEST(ActiveGazeControl, CandidatesNeverLookIntoTheBody) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const grid::ObstacleGridMap map = test::realisticMap(4);
  ActiveGazeControl control(map, kCamera);
  ASSERT_FALSE(control.bodyExclusion().empty());
  int checked = 0;
  for (int i = 0; i < 60; ++i) {
    GazeInput in = inputFor(map, 0.1 * i);
    in.robot.pose = grid::Pose2{u(rng), u(rng), 3.0 * u(rng)};
    in.head.pan = 1.8 * u(rng);
    in.head.tilt = 0.5 + 0.6 * u(rng);
    // The ball right beside the robot, where looking at it would show the shoulder.
    in.ball.position = in.robot.pose.transform() * Eigen::Vector2d(0.1, 0.35 * (i % 2 ? 1 : -1));
    const GazeDecision& d = control.update(in);
    for (const GazeCandidate& c : d.candidates) {
      EXPECT_FALSE(control.bodyExclusion().excludes(c.angles)) << c.world.transpose();
      ++checked;
    }
  }
  EXPECT_GT(checked, 300);
  // Switched off, the ball beside the robot is a candidate again.
  control.parameters().excludeBody = false;
  GazeInput in = inputFor(map, 10.0);
  in.ball.position = Eigen::Vector2d(0.1, 0.35);
  const GazeDecision& d = control.update(in);
  EXPECT_TRUE(control.bodyExclusion().empty());
  bool ball = false;
  for (const GazeCandidate& c : d.candidates) {
    ball = ball || c.origin == ParticleOrigin::Ball;
  }
  EXPECT_TRUE(ball);
}

TEST(ActiveGazeControl, BadInputIsRefusedWithoutHarm) {
  const grid::ObstacleGridMap map = test::realisticMap();
  ActiveGazeControl control(map, kCamera);
  GazeInput in = inputFor(map);
  in.robot.pose.x = std::nan("");
  const GazeDecision& d = control.update(in);
  EXPECT_FALSE(d.error.empty());
  EXPECT_EQ(d.behavior, HeadBehavior::Hold);
  // A map of another size: refused with a message naming both sizes; the head still moves.
  const grid::ObstacleGridMap small(10, 10, 0.05, Eigen::Isometry2d::Identity());
  GazeInput other = inputFor(small, 0.1);
  const GazeDecision& e = control.update(other);
  EXPECT_NE(e.error.find("10 x 10"), std::string::npos) << e.error;
  EXPECT_NE(e.error.find("148 x 108"), std::string::npos) << e.error;
  EXPECT_FALSE(e.mapBuilt);
  EXPECT_EQ(e.behavior, HeadBehavior::LookAround);
  // Reliabilities that are not numbers never reach the map.
  GazeInput nan = inputFor(map, 0.15);
  nan.robot.localizationReliability = std::nan("");
  nan.ball.validity = std::nan("");
  const grid::FieldGeometry field;
  const grid::StaticMapObjectList statics(field);
  nan.staticObjects = &statics;
  control.update(nan);
  for (const grid::EntropyCell& c : control.entropyMap().cells()) {
    ASSERT_TRUE(std::isfinite(c.getValue()));
  }
  // And it recovers with good input.
  const GazeDecision& f = control.update(inputFor(map, 0.3));
  EXPECT_TRUE(f.error.empty());
  EXPECT_TRUE(f.newTarget);
}

TEST(ActiveGazeControl, ParametersChangeWhileRunning) {
  const grid::ObstacleGridMap map = test::realisticMap();
  ActiveGazeControl control(map, kCamera);
  control.update(inputFor(map));
  EXPECT_EQ(control.entropyMap().particles().capacity(), 10);
  ASSERT_FALSE(control.parameterTable().set("number-of-particles", std::int64_t{3}));
  ASSERT_FALSE(control.parameterTable().set("priority-ball", 0.0));
  EXPECT_TRUE(control.parameterTable().set("priority-ball", 1.5));  // refused: out of [0, 1]
  control.update(inputFor(map, 0.1));
  EXPECT_EQ(control.entropyMap().particles().capacity(), 3);
  EXPECT_LE(control.decision().candidates.size(), 5U);
  EXPECT_EQ(control.parameters().priorityBall, 0.0);
  // generate-entropy-map off: no map, no candidates; active gaze explores with the sweep until
  // it has a target.
  ActiveGazeControl blind(map, kCamera);
  blind.parameters().generateEntropyMap = false;
  const GazeDecision& d = blind.update(inputFor(map));
  EXPECT_FALSE(d.mapBuilt);
  EXPECT_TRUE(d.candidates.empty());
  EXPECT_EQ(d.behavior, HeadBehavior::LookAround);
}

}  // namespace
}  // namespace gaze
