// The evaluation's own measuring tools (issue 15): the stricter map measures (phantoms at 0.15 and
// 0.3 m, smear, missed obstacles, the filters' false rejections) on maps and decisions built by
// hand, the two seed sets, the build information and the runtime section of a sanitizer build.
#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "eval/build_info.hpp"
#include "eval/experiments.hpp"
#include "eval/map_audit.hpp"
#include "eval/seeds.hpp"
#include "world/world.hpp"

namespace eval {
namespace {

world::WorldObject disc(int id, const Eigen::Vector2d& centre, double radius) {
  world::WorldObject o;
  o.id = id;
  o.kind = world::ObjectKind::Pole;
  o.footprint = world::Footprint::circle(centre, radius);
  return o;
}

// A 2 m × 2 m map at 5 cm from (−1, −1): cell (i, j) has its centre at (−0.975 + 0.05 i, ...).
// A pole of radius 0.1 m at the origin; the mapping robot (id 1, radius 0.2 m) at (−0.5, −0.5).
// Occupied cells in row 20 (y = 0.025) at i = 20, 22, 24, 26, 30, whose centres lie
// |c| − 0.1 = −0.065, 0.0275, 0.126, 0.226, 0.426 m from the pole's surface, and one on the robot
// at (−0.475, −0.475), 0.672 − 0.1 = 0.572 m from the pole. The robot is no obstacle of its own
// map: phantoms (> 0.3 m) are i = 30 and the robot's cell; strict ones (> 0.15 m) also i = 26;
// smear (> one cell, 0.05 m) also i = 24: 4 cells of 25 cm².
TEST(EvalAudit, PhantomsAtBothDistancesAndTheSmearByHand) {
  grid::OccupancyGridMap map(
      grid::GridMapBase::covering(Eigen::Vector2d(-1.0, -1.0), Eigen::Vector2d(2.0, 2.0), 0.05));
  for (const int i : {20, 22, 24, 26, 30}) {
    map.cell(i, 20).setValue(0.9F);
  }
  map.cell(10, 10).setValue(0.9F);
  map.cell(0, 0).setValue(0.55F);  // not occupied: the threshold is strict (> 0.55)
  const std::vector<world::WorldObject> objects{disc(0, Eigen::Vector2d::Zero(), 0.1),
                                                disc(1, Eigen::Vector2d(-0.5, -0.5), 0.2)};
  const MapCheck c = checkMap(map, objects, 1);
  EXPECT_EQ(c.occupied, 6);
  EXPECT_EQ(c.phantoms, 2);
  EXPECT_EQ(c.strictPhantoms, 3);
  EXPECT_DOUBLE_EQ(c.smearArea, 100.0);
  // Judged against every obstacle (self −1), the robot's own cell is on an obstacle.
  const MapCheck all = checkMap(map, objects, -1);
  EXPECT_EQ(all.phantoms, 1);
  EXPECT_EQ(all.strictPhantoms, 2);
  EXPECT_DOUBLE_EQ(all.smearArea, 75.0);
}

// Six scanlines: base points on 0-3 (one kept, one refused by each filter), an injected outlier
// on a base (4: not a true base point), a free one (5). Shares are of the four true base points.
TEST(EvalAudit, FalseRejectionsCountTrueBasePointsOnly) {
  using grid::PerceptUse;
  std::vector<grid::ScanlineDecision> decisions(6);
  const PerceptUse uses[] = {PerceptUse::Obstacle, PerceptUse::Uncertain, PerceptUse::Hidden,
                             PerceptUse::Outlier,  PerceptUse::Uncertain, PerceptUse::Uncertain};
  for (std::size_t i = 0; i < 6; ++i) {
    decisions[i].use = uses[i];
  }
  std::vector<world::ScanlineTruth> truth(6);
  for (std::size_t i = 0; i < 5; ++i) {
    truth[i].object = 3;
    truth[i].onBase = true;
  }
  truth[4].outlier = true;
  FilterAudit a;
  a.add(decisions, truth);
  EXPECT_EQ(a.basePoints, 4);
  EXPECT_DOUBLE_EQ(a.minOccupiedPercent(), 25.0);
  EXPECT_DOUBLE_EQ(a.lineOfSightPercent(), 25.0);
  EXPECT_DOUBLE_EQ(a.outlierPercent(), 25.0);
  // A frame whose decisions do not line up with its truth is not guessed at.
  a.add(std::span(decisions).first(5), truth);
  EXPECT_EQ(a.basePoints, 4);
  EXPECT_EQ(a.unmatched, 1);
}

// A robot standing at the origin looking ahead (tilt 0.45 rad: the ground from about 0.6 m to
// beyond 2 m is in the image) with a pole 1.5 m ahead and one 1.5 m behind. After 45 frames
// (1.5 s) the pole ahead has been looked at for more than 1 s and counts; the one behind never.
// An empty map misses it; a map with one occupied cell on it does not.
TEST(EvalAudit, AnObstacleLookedAtForASecondIsMissedOnlyWhenTheMapLacksIt) {
  world::Scenario s;
  s.name = "missed";
  world::RobotSpec robot;
  robot.name = "robot-1";
  robot.placement.position = Eigen::Vector2d::Zero();
  s.robots.push_back(robot);
  for (const double x : {1.5, -1.5}) {
    world::ObjectSpec pole;
    pole.name = x > 0.0 ? "ahead" : "behind";
    pole.placement.position = Eigen::Vector2d(x, 0.0);
    pole.radius = 0.1;
    s.objects.push_back(pole);
  }
  world::World w(s, 1);
  const grid::MappingParameters mapping;
  MissedObstacles empty(w, 0, mapping);
  MissedObstacles held(w, 0, mapping);
  for (int i = 0; i < 45; ++i) {
    w.step();
    empty.frame(w);
    held.frame(w);
  }
  grid::OccupancyGridMap map(w.field().carpetGrid(mapping.resolution));
  empty.sample(map, w);
  const MissedSummary missed = empty.summary();
  EXPECT_EQ(missed.counted, 1);
  EXPECT_EQ(missed.missed, 1);
  EXPECT_EQ(missed.objectsMissed, 1);
  EXPECT_DOUBLE_EQ(missed.missedPercent(), 100.0);
  map.cell(map.worldToCell(Eigen::Vector2d(1.5, 0.0))).setValue(0.9F);
  held.sample(map, w);
  EXPECT_EQ(held.summary().counted, 1);
  EXPECT_EQ(held.summary().missed, 0);
  EXPECT_EQ(held.summary().objectsMissed, 0);
}

TEST(EvalAudit, TheTwoSeedSetsAreFixedAndDisjoint) {
  EXPECT_EQ(seedsOf(SeedSet::Report, 3), (std::vector<std::uint64_t>{1, 2, 3}));
  EXPECT_EQ(seedsOf(SeedSet::Tuning, 3), (std::vector<std::uint64_t>{1001, 1002, 1003}));
  const std::vector<std::uint64_t> report = seedsOf(SeedSet::Report, kMaxSeeds);
  const std::vector<std::uint64_t> tuning = seedsOf(SeedSet::Tuning, kMaxSeeds);
  EXPECT_EQ(report.size(), static_cast<std::size_t>(kMaxSeeds));
  std::set<std::uint64_t> all(report.begin(), report.end());
  all.insert(tuning.begin(), tuning.end());
  EXPECT_EQ(all.size(), 2U * kMaxSeeds);
  EXPECT_EQ(seedSetNamed("tuning"), SeedSet::Tuning);
  EXPECT_EQ(seedSetNamed("report"), SeedSet::Report);
  EXPECT_EQ(seedSetNamed("Report"), std::nullopt);
  EXPECT_STREQ(toString(SeedSet::Tuning), "tuning");
}

// The build information is CMake's for this build (passed to this test the same way).
TEST(EvalAudit, BuildInformationIsThisBuilds) {
  EXPECT_EQ(buildInfo().buildType, EXPECTED_BUILD_TYPE);
  EXPECT_EQ(buildInfo().sanitized, EXPECTED_SANITIZED != 0);
  EXPECT_NE(buildInfo().compiler.find(EXPECTED_COMPILER_ID), std::string::npos);
}

// Untimed, the runtime and OctoMap sections say so and print no time.
TEST(EvalAudit, AnUntimedRunSaysSoInsteadOfTimes) {
  Report report;
  report.define("runtime.lut.total.mean_ms", "ms", "test");
  report.record("runtime.lut.total.mean_ms", 1.25);
  std::ostringstream untimed;
  writeRuntimeSection(untimed, report, false);
  writeOctomapSection(untimed, report, false);
  const std::string text = untimed.str();
  EXPECT_NE(text.find("## 7.1 Runtime"), std::string::npos);
  std::size_t notTimed = 0;
  for (std::size_t at = text.find(kNotTimed); at != std::string::npos;
       at = text.find(kNotTimed, at + 1)) {
    ++notTimed;
  }
  EXPECT_EQ(notTimed, 2U);
  EXPECT_EQ(text.find("1.250"), std::string::npos);
  std::ostringstream timed;
  writeRuntimeSection(timed, report, true);
  EXPECT_EQ(timed.str().find(kNotTimed), std::string::npos);
  EXPECT_NE(timed.str().find("1.250"), std::string::npos);
}

}  // namespace
}  // namespace eval
