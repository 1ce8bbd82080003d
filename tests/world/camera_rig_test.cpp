// The world's own camera (issue 15): the kinematic chain against projections worked out by hand,
// the reported head σ as the perception's estimate, and each error source switched on alone
// (skew, misses, false points, persistent spots, blur, ball and goal-post confusions, sway),
// with statistical tolerances derived in the comments; the idealised switch keeps the camera of
// before (the older perceptor tests run on it, and its percepts were compared bit for bit with the
// old world when it was written).
#include "world/camera_rig.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <vector>

#include "test_helpers.hpp"
#include "world/detection_errors.hpp"
#include "world/head_measurement.hpp"

namespace world {
namespace {

constexpr double kPi = std::numbers::pi;

// The realistic model with every error source off: the chain without offsets, the nominal σ.
CameraParameters quietRealistic() {
  CameraParameters c = CameraParameters::idealised();
  c.model = CameraModelKind::Realistic;
  return c;
}

double bearing(const Eigen::Vector2d& p) {
  return std::atan2(p.y(), p.x());
}

TEST(CameraRig, ChainWithOffsetsSwayAndMountingByHand) {
  CameraParameters c = quietRealistic();
  c.cameraForward = 0.04;
  c.cameraUp = 0.03;
  c.hipHeight = 0.25;
  const CameraRig rig(c);
  // Tilt 0.5 rad: the tilt axis is 0.5 − 0.03 = 0.47 m high; the offset (0.04, 0, 0.03) turned
  // down by 0.5 rad is (0.04 cos .5 + 0.03 sin .5, 0, −0.04 sin .5 + 0.03 cos .5) =
  // (0.049486, 0, 0.007150): optical centre (0.049486, 0, 0.477150). The optical axis
  // (cos .5, 0, −sin .5) meets the ground 0.477150 / tan .5 further: x = 0.922904.
  const Eigen::Isometry3d level = rig.nominalPose({0.0, 0.5});
  EXPECT_NEAR(level.translation().x(), 0.049486, 1e-6);
  EXPECT_NEAR(level.translation().y(), 0.0, 1e-12);
  EXPECT_NEAR(level.translation().z(), 0.477150, 1e-6);
  const std::optional<Eigen::Vector2d> centre = rig.groundIntersection(level, 0.0, 0.0);
  ASSERT_TRUE(centre);
  EXPECT_NEAR(centre->x(), 0.922904, 1e-6);
  EXPECT_NEAR(centre->y(), 0.0, 1e-12);
  // And back: the ground point projects to the image centre.
  const std::optional<Eigen::Vector2d> pixel =
      rig.projectToImage(level, Eigen::Vector3d(centre->x(), centre->y(), 0.0));
  ASSERT_TRUE(pixel);
  EXPECT_NEAR(pixel->norm(), 0.0, 1e-9);
  // Pan π/2 turns all of it about the vertical pan axis through the robot's centre.
  const std::optional<Eigen::Vector2d> left =
      rig.groundIntersection(rig.nominalPose({kPi / 2.0, 0.5}), 0.0, 0.0);
  EXPECT_NEAR(left->x(), 0.0, 1e-9);
  EXPECT_NEAR(left->y(), 0.922904, 1e-6);

  // Sway pitch 0.05 about the hip at 0.25 m: the tilt axis moves to
  // (0.22 sin .05, 0, 0.25 + 0.22 cos .05) = (0.010995, 0, 0.469725), the camera looks down by
  // 0.55 rad, optical centre (0.010995 + 0.04 cos .55 + 0.03 sin .55, 0,
  // 0.469725 − 0.04 sin .55 + 0.03 cos .55) = (0.060777, 0, 0.474393); the axis meets the
  // ground at 0.060777 + 0.474393 / tan .55 = 0.834532.
  ChainState pitched;
  pitched.joints = {0.0, 0.5};
  pitched.sway.pitch = 0.05;
  const Eigen::Isometry3d p = rig.pose(pitched);
  EXPECT_NEAR(p.translation().x(), 0.060777, 1e-6);
  EXPECT_NEAR(p.translation().z(), 0.474393, 1e-6);
  EXPECT_NEAR(rig.groundIntersection(p, 0.0, 0.0)->x(), 0.834532, 1e-6);

  // Roll 0.1 (leaning right) looking straight down, no camera offset: the camera, 0.25 m above
  // the hip, moves to (0, −0.25 sin .1, 0.25 + 0.25 cos .1) = (0, −0.024958, 0.498751); its axis
  // (0, sin .1, −cos .1) meets the ground at y = −0.024958 + 0.498751 tan .1 = 0.025084.
  CameraParameters bare = quietRealistic();
  bare.hipHeight = 0.25;
  const CameraRig plain(bare);
  ChainState rolled;
  rolled.joints = {0.0, kPi / 2.0};
  rolled.sway.roll = 0.1;
  const Eigen::Isometry3d r = plain.pose(rolled);
  EXPECT_NEAR(r.translation().y(), -0.024958, 1e-6);
  EXPECT_NEAR(r.translation().z(), 0.498751, 1e-6);
  const std::optional<Eigen::Vector2d> down = plain.groundIntersection(r, 0.0, 0.0);
  EXPECT_NEAR(down->x(), 0.0, 1e-9);
  EXPECT_NEAR(down->y(), 0.025084, 1e-6);

  // Mounting yaw 0.01 at tilt 0.5: the axis R_y(.5)·(cos .01, sin .01, 0) keeps the forward
  // distance 0.5 / tan .5 = 0.915244 and goes 0.5 tan(.01) / sin(.5) = 0.010429 to the left.
  ChainState mounted;
  mounted.joints = {0.0, 0.5};
  mounted.mounting = Eigen::Vector3d(0.0, 0.0, 0.01);
  const std::optional<Eigen::Vector2d> m = plain.groundIntersection(plain.pose(mounted), 0.0, 0.0);
  EXPECT_NEAR(m->x(), 0.915244, 1e-6);
  EXPECT_NEAR(m->y(), 0.010429, 1e-6);
}

TEST(CameraRig, IdealisedChainIsThePointCamera) {
  const CameraRig rig(CameraParameters::idealised());
  // 0.5 m high at any tilt; the lower image edge 0.5 + 0.40145 rad down meets the ground
  // 0.5 / tan(0.90145) = 0.3971 m ahead (the libgrid camera's hand numbers).
  const Eigen::Isometry3d pose = rig.nominalPose({0.0, 0.5});
  EXPECT_DOUBLE_EQ(pose.translation().z(), 0.5);
  EXPECT_NEAR(rig.groundIntersection(pose, 0.0, -1.0)->x(), 0.5 / std::tan(0.5 + 0.40145), 1e-4);
}

TEST(Sway, GaitSwayByHand) {
  const CameraParameters c;  // roll 0.03, pitch 0.02, turn gain 1, kick 0.08 over 0.6 s
  CameraState s;
  s.gaitPhase = 0.125;  // roll sin(π/4) = 0.7071, pitch sin(π/2) = 1
  const Sway walk = gaitSway(c, s, true, 0.0, 10.0);
  EXPECT_NEAR(walk.roll, 0.03 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(walk.pitch, 0.02, 1e-12);
  // Turning at half the maximum speed: amplitudes × 1.5.
  const Sway turning = gaitSway(c, s, true, 0.5, 10.0);
  EXPECT_NEAR(turning.roll, 1.5 * 0.03 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(turning.pitch, 0.03, 1e-12);
  // Standing: none; half way through a kick: the full kick pitch.
  const Sway standing = gaitSway(c, s, false, 0.0, 10.0);
  EXPECT_EQ(standing.roll, 0.0);
  EXPECT_EQ(standing.pitch, 0.0);
  s.kickStart = 9.7;
  EXPECT_NEAR(gaitSway(c, s, false, 0.0, 10.0).pitch, 0.08, 1e-12);
  EXPECT_EQ(gaitSway(c, s, false, 0.0, 10.5).pitch, 0.0);
}

TEST(HeadReading, RealisticCameraReportsTheNominalEstimateNotTheInjectedRms) {
  const HeadMeasurement realistic(HeadNoiseParameters{}, CameraParameters{});
  const HeadMeasurement idealised;  // as before issue 15
  // At 4 rad/s the perception assumes the nominal 30 ms: √(0.005² + (0.03·4)²) = 0.120104 rad;
  // the injected error's RMS with Δ ~ U[20, 40] ms is √(0.005² + 0.000933·16) = 0.122304 rad.
  EXPECT_NEAR(realistic.nominalStdDev({4.0, 0.0}, false).pan, 0.120104, 1e-6);
  EXPECT_NEAR(idealised.stdDev({4.0, 0.0}, false).pan, 0.122304, 1e-6);
  Random rng(3);
  double squares = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const HeadReading r = realistic.read({0.0, 0.5}, {4.0, 0.0}, false, 0.0, rng);
    EXPECT_NEAR(r.state.panStdDev, 0.120104, 1e-6);
    squares += r.error.pan * r.error.pan;
  }
  // The RMS of what was injected is the idealised σ (relative sampling error of an RMS over n
  // draws ≈ 1/√(2n) = 0.5 %, 4σ = 2 %), not the reported one, 1.8 % below it.
  EXPECT_NEAR(std::sqrt(squares / n), 0.122304, 0.02 * 0.122304);
  // Walking: no angle noise is injected (the sway is in the chain), σ_walk is still reported.
  const HeadReading w = realistic.read({0.0, 0.5}, {0.0, 0.0}, true, 0.0, rng);
  EXPECT_NEAR(w.state.panStdDev, std::hypot(0.005, 0.02), 1e-12);
  EXPECT_LT(std::abs(w.error.pan), 6.0 * 0.005);
}

// A quiet robot with the quiet realistic camera, a pole 1.5 m ahead and the image centre on it.
Scenario poleAhead(const CameraParameters& camera) {
  Scenario s = test::standingRobot(true);
  s.parameters.camera = camera;
  s.objects.push_back(test::poleRelative("pole", "robot-1", 1.5, 0.0));
  s.robots[0].head = {0.0, std::atan2(0.5, 1.5)};
  return s;
}

TEST(CameraErrors, SkewOfDeltaAtPanSpeedOmegaTurnsPerceptsByOmegaDelta) {
  Scenario s = poleAhead(quietRealistic());
  s.parameters.headNoise.imageJointOffsetMin = 0.03;
  s.parameters.headNoise.imageJointOffsetMax = 0.03;
  s.robots[0].head = {-0.8, std::atan2(0.5, 1.5)};
  World w(s);
  const int pole = test::objectNamed(w, "pole")->id;
  int checked = 0;
  for (int i = 0; i < 240; ++i) {
    w.setGazeCommand(0,
                     GazeCommand::headAngles((i / 30) % 2 == 0 ? 0.8 : -0.8, std::atan2(0.5, 1.5)));
    w.step();
    const RobotFrame& f = w.frame(0);
    const double omega = f.truth.headVelocity.pan;
    // The joints are read Δ = 30 ms after the exposure, the head turned on by ω·Δ; the nominal
    // chain turns about the pan axis through the robot's centre, so each percept turns by
    // exactly ω·Δ about it and keeps its distance (tilt at rest, no other error).
    EXPECT_NEAR(f.camera.head.pan - f.truth.head.pan, omega * 0.03, 1e-12);
    EXPECT_NEAR(f.camera.head.panStdDev, std::abs(omega) * 0.03, 1e-12);
    for (std::size_t k = 0; k < f.camera.scanlines.size(); ++k) {
      const ScanlineTruth& t = f.truth.scanlines[k];
      const grid::ScanlinePercept& p = f.camera.scanlines[k];
      if (t.object != pole || p.kind != grid::PerceptClass::Obstacle) {
        continue;
      }
      EXPECT_NEAR(grid::normalizeAngle(bearing(p.point) - bearing(t.groundPoint)), omega * 0.03,
                  1e-9);
      EXPECT_NEAR(p.point.norm(), t.groundPoint.norm(), 1e-9);
      checked += std::abs(omega) > 3.9 ? 1 : 0;
    }
  }
  EXPECT_GT(checked, 20);  // percepts taken at full speed, 0.12 rad off
}

// Sums of Bernoulli probabilities and counts: the count lies within 4σ of its mean,
// σ² = Σ p(1 − p) (independent draws, one per scanline).
struct Binomial {
  double mean = 0.0;
  double variance = 0.0;
  int count = 0;
  int trials = 0;
  void add(double p, bool happened) {
    mean += p;
    variance += p * (1.0 - p);
    count += happened ? 1 : 0;
    ++trials;
  }
  void expectWithinFourSigma(const char* what) const {
    EXPECT_NEAR(count, mean, 4.0 * std::sqrt(variance) + 1e-9)
        << what << ": " << count << " of " << trials << ", expected " << mean;
  }
};

TEST(CameraErrors, MissesGrowWithDistanceWithinTheirBinomialBand) {
  CameraParameters c = quietRealistic();
  c.missRateNear = 0.0;
  c.missRateFar = 0.45;  // p = 0.45·d / 4.5 = 0.1·d
  Scenario s = poleAhead(c);
  s.objects.push_back(test::poleRelative("far", "robot-1", 3.0, 0.8));
  World w(s, 17);
  const int near = test::objectNamed(w, "pole")->id;
  const int far = test::objectNamed(w, "far")->id;
  Binomial nearMisses;
  Binomial farMisses;
  for (int i = 0; i < 400; ++i) {
    w.step();
    const RobotFrame& f = w.frame(0);
    const int n = static_cast<int>(f.camera.scanlines.size());
    for (int k = 1; k + 1 < n; ++k) {  // the border columns count as partly hidden
      const ScanlineTruth& t = f.truth.scanlines[static_cast<std::size_t>(k)];
      const grid::ScanlinePercept& p = f.camera.scanlines[static_cast<std::size_t>(k)];
      if (t.object != near && t.object != far) {
        continue;
      }
      (t.object == near ? nearMisses : farMisses).add(0.1 * t.groundPoint.norm(), t.missed);
      if (t.missed) {
        // The segment is not found: the scanline reports free beyond the object.
        EXPECT_EQ(p.kind, grid::PerceptClass::Free);
        EXPECT_GT(p.point.norm(), t.groundPoint.norm());
      } else {
        EXPECT_EQ(p.kind, grid::PerceptClass::Obstacle);
      }
    }
  }
  nearMisses.expectWithinFourSigma("near pole (p ≈ 0.145)");
  farMisses.expectWithinFourSigma("far pole (p ≈ 0.31)");
  ASSERT_GT(nearMisses.trials, 500);
  ASSERT_GT(farMisses.trials, 300);
  EXPECT_GT(static_cast<double>(farMisses.count) / farMisses.trials,
            static_cast<double>(nearMisses.count) / nearMisses.trials);
}

TEST(CameraErrors, FalseObstaclePointsOnTheCarpetAtTheirRate) {
  CameraParameters c = quietRealistic();
  c.falsePositiveRate = 0.05;
  Scenario s = test::standingRobot(true);  // nothing in view within 4.5 m
  s.parameters.camera = c;
  World w(s, 23);
  Binomial falsePoints;
  for (int i = 0; i < 300; ++i) {
    w.step();
    const RobotFrame& f = w.frame(0);
    for (std::size_t k = 0; k < f.camera.scanlines.size(); ++k) {
      const ScanlineTruth& t = f.truth.scanlines[k];
      const grid::ScanlinePercept& p = f.camera.scanlines[k];
      ASSERT_EQ(t.object, -1);
      const bool obstacle = p.kind == grid::PerceptClass::Obstacle;
      EXPECT_EQ(obstacle, t.falsePositive);
      falsePoints.add(0.05, obstacle);
      if (obstacle) {
        // On the scanline's free ground, reported where it is (no noise switched on).
        EXPECT_LT((p.point - t.groundPoint).norm(), 1e-6);
      }
    }
  }
  // 18000 scanlines at 5 %: 900 ± 4·29.
  falsePoints.expectWithinFourSigma("false points");
}

TEST(CameraErrors, PersistentSpotsAreReportedAtOnePlaceOverSeveralFrames) {
  CameraParameters c = quietRealistic();
  c.phantomRate = 0.2;       // per frame: rarely two spots at once
  c.phantomLifetime = 0.09;  // s: alive in exactly three 30 Hz frames
  c.phantomDetection = 1.0;
  c.phantomRadius = 0.1;
  Scenario s = test::standingRobot(true);
  s.parameters.camera = c;
  World w(s, 29);
  std::vector<std::vector<Eigen::Vector2d>> points;  // per frame
  for (int i = 0; i < 150; ++i) {
    w.step();
    const RobotFrame& f = w.frame(0);
    points.emplace_back();
    for (std::size_t k = 0; k < f.camera.scanlines.size(); ++k) {
      // (A spot over the image's lower edge is entered at the scanline's start, a point that
      // any spot there shares: left out.)
      if (f.truth.scanlines[k].phantom &&
          (f.truth.scanlines[k].groundPoint - f.camera.scanlines[k].start).norm() > 1e-6) {
        EXPECT_TRUE(f.truth.scanlines[k].falsePositive);
        points.back().push_back(f.truth.scanlines[k].groundPoint);
      }
    }
  }
  // Robot and head at rest: a spot's crossing points are the same in each frame it lives, so a
  // point away from the ends of the run is seen in three frames, unless a newer spot nearer on
  // the same scanline hides it (rare at 0.2 spots per frame: at least 90 % see three), and
  // none in more than a few (spots vanish; only an overlapping newer spot repeats a point).
  int checked = 0;
  int three = 0;
  for (std::size_t i = 5; i + 5 < points.size(); ++i) {
    for (const Eigen::Vector2d& p : points[i]) {
      int frames = 0;
      for (const auto& other : points) {
        frames += std::any_of(other.begin(), other.end(),
                              [&](const Eigen::Vector2d& q) { return (q - p).norm() < 1e-9; })
                      ? 1
                      : 0;
      }
      three += frames >= 3 ? 1 : 0;
      EXPECT_LE(frames, 6);
      ++checked;
    }
  }
  EXPECT_GT(checked, 30);
  EXPECT_GE(three, 0.9 * checked);
}

TEST(CameraErrors, BlurAboveTheThresholdMissesAndBlursBasePoints) {
  for (const bool misses : {true, false}) {
    CameraParameters c = quietRealistic();
    c.blurSpeedThreshold = 1.5;
    c.blurMissPerSpeed = misses ? 0.2 : 0.0;      // at 4 rad/s: 0.2·2.5 = 0.5
    c.blurStdDevPerSpeed = misses ? 0.0 : 0.002;  // at 4 rad/s: 0.005 rad
    Scenario s = poleAhead(c);
    World w(s, misses ? 31 : 37);
    const int pole = test::objectNamed(w, "pole")->id;
    Binomial fast;
    int still = 0;
    double squares = 0.0;
    double predicted = 0.0;
    int blurred = 0;
    for (int i = 0; i < 1200; ++i) {
      // Sweep ±0.6 rad at full speed (4 rad/s), resting a second now and then.
      const int phase = (i / 15) % 6;
      w.setGazeCommand(0, GazeCommand::headAngles(phase == 0   ? 0.6
                                                  : phase == 1 ? -0.6
                                                               : 0.0,
                                                  std::atan2(0.5, 1.5)));
      w.step();
      const RobotFrame& f = w.frame(0);
      const double omega = std::abs(f.truth.headVelocity.pan);
      for (std::size_t k = 1; k + 1 < f.camera.scanlines.size(); ++k) {
        const ScanlineTruth& t = f.truth.scanlines[k];
        if (t.object != pole) {
          continue;
        }
        EXPECT_EQ(t.blurred, omega > 1.5);
        if (omega < 1.5) {
          EXPECT_FALSE(t.missed);
          EXPECT_EQ(f.camera.scanlines[k].kind, grid::PerceptClass::Obstacle);
          ++still;
        } else if (omega > 3.99) {
          ++blurred;
          if (misses) {
            fast.add(0.5, t.missed);
          } else {
            const double e = f.camera.scanlines[k].point.norm() - t.groundPoint.norm();
            squares += e * e;
            // Radial σ of a 0.005 rad tilt error at this point (figure 6.4's projection).
            const double sigma = w.camera().groundStdDev(t.groundPoint, 0.0, 0.005).x();
            predicted += sigma * sigma;
          }
        }
      }
    }
    ASSERT_GT(still, 100);
    ASSERT_GT(blurred, 100);
    if (misses) {
      fast.expectWithinFourSigma("blurred misses");
    } else {
      // Sample RMS over n ≥ 100 draws has a relative σ of 1/√(2n) ≤ 7 %; the one-sided
      // projection (groundStdDev looks one σ up, the error is symmetric in angle) adds ≤ 5 %.
      EXPECT_NEAR(std::sqrt(squares / blurred), std::sqrt(predicted / blurred),
                  0.33 * std::sqrt(predicted / blurred));
    }
  }
}

TEST(CameraErrors, BallAndGoalPostsConfusedWithObstacles) {
  CameraParameters c = quietRealistic();
  c.ballObstacleRate = 1.0;
  Scenario s = test::standingRobot(true);
  s.parameters.camera = c;
  s.ball.placement.position = Eigen::Vector2d(-1.0, 0.6);  // 1 m ahead of the robot
  s.robots[0].head = {0.0, std::atan2(0.5, 1.0)};
  World w(s);
  w.step();
  int ball = 0;
  for (std::size_t k = 0; k < w.frame(0).camera.scanlines.size(); ++k) {
    const ScanlineTruth& t = w.frame(0).truth.scanlines[k];
    if (t.ball) {
      ++ball;
      EXPECT_EQ(w.frame(0).camera.scanlines[k].kind, grid::PerceptClass::Obstacle);
      // The near side of the 4 cm ball, 0.96 m ahead.
      EXPECT_NEAR((t.groundPoint - Eigen::Vector2d(1.0, 0.0)).norm(), 0.04, 1e-6);
    }
  }
  // 8 cm wide at 1 m is 4.6°, 60 scanlines over 60°: four or five of them.
  EXPECT_GE(ball, 4);
  EXPECT_LE(ball, 5);

  // A goal post 1.5 m ahead: recognised as a goal (rate 0) the scanline ends free at its base;
  // with the idealised rate 1 it is an obstacle as before.
  for (const double rate : {0.0, 1.0}) {
    CameraParameters g = quietRealistic();
    g.goalPostObstacleRate = rate;
    Scenario goal = test::standingRobot(true);
    goal.parameters.camera = g;
    goal.robots[0].placement.position = Eigen::Vector2d(1.5, 0.75);  // post at (3, 0.75)
    goal.robots[0].head = {0.0, std::atan2(0.5, 1.45)};
    World wg(goal);
    wg.step();
    int post = 0;
    for (std::size_t k = 0; k < wg.frame(0).camera.scanlines.size(); ++k) {
      const ScanlineTruth& t = wg.frame(0).truth.scanlines[k];
      const grid::ScanlinePercept& p = wg.frame(0).camera.scanlines[k];
      if (t.object < 0 ||
          wg.objects()[static_cast<std::size_t>(t.object)].kind != ObjectKind::GoalPost) {
        continue;
      }
      ++post;
      EXPECT_EQ(t.goalPost, rate == 0.0);
      EXPECT_EQ(p.kind, rate == 0.0 ? grid::PerceptClass::Free : grid::PerceptClass::Obstacle);
      EXPECT_LT((p.point - t.groundPoint).norm(), 1e-6);  // at the base either way
    }
    EXPECT_GE(post, 3);
  }
}

TEST(CameraErrors, SwayMovesTheTrueCameraButNotTheReportedFieldOfView) {
  CameraParameters c = quietRealistic();
  c.swayRollAmplitude = 0.03;
  c.swayPitchAmplitude = 0.02;
  Scenario s = test::standingRobot(true);
  s.parameters.camera = c;
  s.robots[0].motion.type = MotionType::RandomWalk;
  s.robots[0].motion.region = Region{{-3.0, -1.5}, {0.0, 1.5}};
  World w(s, 41);
  double maxRoll = 0.0;
  int walking = 0;
  for (int i = 0; i < 300; ++i) {
    w.step();
    const RobotFrame& f = w.frame(0);
    const Sway& sway = f.truth.sway;
    // Amplitude at most × (1 + turn gain) = 2.
    EXPECT_LE(std::abs(sway.roll), 2.0 * 0.03 + 1e-12);
    EXPECT_LE(std::abs(sway.pitch), 2.0 * 0.02 + 1e-12);
    if (!f.truth.walking) {
      EXPECT_EQ(sway.roll, 0.0);
      continue;
    }
    ++walking;
    maxRoll = std::max(maxRoll, std::abs(sway.roll));
    // The image is taken with the swaying chain, the field of view reported with the nominal.
    const Eigen::Isometry3d truePose = w.camera().pose({f.truth.head, sway, f.truth.mounting});
    EXPECT_LT((truePose.matrix() - f.truth.camera.matrix()).norm(), 1e-12);
    const grid::FieldOfView nominal =
        w.camera().fieldOfView(w.camera().nominalPose({f.camera.head.pan, f.camera.head.tilt}));
    for (std::size_t k = 0; k < 4; ++k) {
      EXPECT_LT((nominal.corners[k] - f.camera.fieldOfView.corners[k]).norm(), 1e-12);
    }
  }
  ASSERT_GT(walking, 100);
  EXPECT_GT(maxRoll, 0.02);
}

TEST(CameraModelSwitch, IdealisedKeepsTheOldCameraAndRealisticAddsItsErrors) {
  const Scenario parsed = parseScenario("camera: idealised\n");
  EXPECT_EQ(parsed.parameters.camera.model, CameraModelKind::Idealised);
  EXPECT_EQ(parsed.parameters.camera.missRateFar, 0.0);
  const Scenario mixed = parseScenario("camera: {model: idealised, miss-rate-far: 0.1}\n");
  EXPECT_EQ(mixed.parameters.camera.missRateFar, 0.1);
  EXPECT_EQ(mixed.parameters.camera.falsePositiveRate, 0.0);
  EXPECT_EQ(parseScenario("name: x\n").parameters.camera.model, CameraModelKind::Realistic);
  try {
    parseScenario("camera: {model: perfect}\n");
    ADD_FAILURE() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.key(), "camera.model");
  }

  for (const bool idealised : {true, false}) {
    Scenario s = loadScenario(std::filesystem::path(GRIDGAZE_SCENARIO_DIR) / "team.yaml");
    if (idealised) {
      s.parameters.camera = CameraParameters::idealised();
    }
    World w(s, 3);
    const HeadMeasurement rms(s.parameters.headNoise);
    int flagged = 0;
    int frames = 0;
    for (int i = 0; i < 150; ++i) {
      for (std::size_t r = 0; r < w.robotCount(); ++r) {
        w.setGazeCommand(r, GazeCommand::headAngles(1.2 * std::sin(0.15 * i), 0.45));
      }
      w.step();
      for (std::size_t r = 0; r < w.robotCount(); ++r) {
        const RobotFrame& f = w.frame(r);
        if (!f.perceived) {
          continue;
        }
        ++frames;
        for (const ScanlineTruth& t : f.truth.scanlines) {
          flagged += t.missed || t.falsePositive || t.ball || t.goalPost || t.blurred ? 1 : 0;
        }
        if (idealised) {
          // Today's camera: the reported σ is the RMS of the injected errors, no sway.
          const PanTilt sigma = rms.stdDev(f.truth.headVelocity, f.truth.walking);
          EXPECT_DOUBLE_EQ(f.camera.head.panStdDev, sigma.pan);
          EXPECT_EQ(f.truth.sway.roll, 0.0);
          EXPECT_EQ(f.truth.mounting.norm(), 0.0);
        }
      }
    }
    ASSERT_GT(frames, 300);
    if (idealised) {
      EXPECT_EQ(flagged, 0);
    } else {
      EXPECT_GT(flagged, 100);
    }
  }
}

}  // namespace
}  // namespace world
