// EntropyGridMap (6.3.1) values against 2.20 at known cells, object entropy with priorities and
// coupling, inhibition marks, and the particles tracked while the map is written (6.3.3).
#include "gaze/entropy_grid_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "grid/entropy.hpp"
#include "test_maps.hpp"

namespace gaze {
namespace {

using test::carpet;
using test::mapOf;
using test::uniformMap;

EntropyMapOptions noObjects() {
  EntropyMapOptions o;
  o.addStaticModel = false;
  o.addDynamicModel = false;
  return o;
}

TEST(EntropyGridMap, CellsFollowEquation220) {
  // Four cells with hand-computed entropies (2.20):
  //   p = 0.5:  −(0.5·log2 0.5 + 0.5·log2 0.5) = 1 bit
  //   p = 0.25: −(0.25·(−2) + 0.75·log2 0.75) = 0.5 + 0.311278 = 0.811278 bit
  //   p = 0.9:  −(0.9·log2 0.9 + 0.1·log2 0.1) = 0.136803 + 0.332193 = 0.468996 bit
  //   p = 0:    0 bit
  grid::ObstacleGridMap obstacles = uniformMap(0.5F);
  obstacles.cell(10, 10).setValue(0.25F);
  obstacles.cell(11, 10).setValue(0.9F);
  obstacles.cell(12, 10).setValue(0.0F);
  for (const bool lut : {false, true}) {
    EntropyGridMap map(obstacles);
    EntropyMapOptions options = noObjects();
    options.useLookupTable = lut;
    EntropySources sources;
    sources.obstacles = &obstacles;
    map.build(sources, options);
    const float tolerance = lut ? grid::EntropyLookupTable::kMaxError : 1e-6F;
    EXPECT_NEAR(map.cell(9, 10).getValue(), 1.0F, tolerance);
    EXPECT_NEAR(map.cell(10, 10).getValue(), 0.811278F, tolerance);
    EXPECT_NEAR(map.cell(11, 10).getValue(), 0.468996F, tolerance);
    EXPECT_NEAR(map.cell(12, 10).getValue(), 0.0F, tolerance);
    EXPECT_NEAR(map.maxEntropy(), 1.0F, tolerance);
  }
}

TEST(EntropyGridMap, TeamEvidenceGivesTheEntropyOfTheFusedCell) {
  // Team-aware gaze: H(σ(logit p_own + logit p_team)), objects added afterwards. By hand
  // (H(p) = −p log2 p − (1 − p) log2(1 − p)):
  // - conflict, own 0.9 against the team's 0.1: ln 9 − ln 9 = 0, p = 0.5, 1 bit (the old factor
  //   1 − w·s·|2p − 1| gave 0.469 · (1 − 0.5 · 0.8) = 0.28 bit: a conflict repelled the gaze);
  // - own unknown, the team 0.9: p = 0.9, 0.468996 bit (the old factor left 1 · (1 − 0.5 · 0.8)
  //   = 0.6 bit even for a teammate that is sure);
  // - agreement, 0.9 and 0.9: 2 ln 9 = 4.394449, p = 81/82 = 0.987805, 0.095017 bit (below the
  //   own 0.468996);
  // - no team evidence (0.5): the own H, 0.25 → 0.811278 bit.
  grid::ObstacleGridMap obstacles = uniformMap(0.5F);
  std::vector<float> coverage(obstacles.cellCount(), 0.5F);
  const auto set = [&](int x, float own, float team) {
    obstacles.cell(x, 10).setValue(own);
    coverage[obstacles.linearIndex(x, 10)] = team;
  };
  set(10, 0.9F, 0.1F);
  set(11, 0.5F, 0.9F);
  set(12, 0.9F, 0.9F);
  set(13, 0.25F, 0.5F);
  for (const bool lut : {false, true}) {
    EntropyGridMap map(obstacles);
    EntropyMapOptions options = noObjects();
    options.useLookupTable = lut;
    EntropySources sources;
    sources.obstacles = &obstacles;
    sources.teamCoverage = coverage;
    map.build(sources, options);
    const float tolerance = lut ? 1e-4F : 1e-5F;
    EXPECT_NEAR(map.cell(10, 10).getValue(), 1.0F, tolerance) << lut;
    EXPECT_NEAR(map.cell(11, 10).getValue(), 0.468996F, tolerance) << lut;
    EXPECT_NEAR(map.cell(12, 10).getValue(), 0.095017F, tolerance) << lut;
    EXPECT_NEAR(map.cell(13, 10).getValue(), 0.811278F,
                lut ? grid::EntropyLookupTable::kMaxError : 1e-6F)
        << lut;
    EXPECT_NEAR(map.cell(14, 10).getValue(), 1.0F, 1e-4F) << lut;  // unknown, team 0.5
  }
  // A coverage of another size is refused before anything is written.
  EntropyGridMap map(obstacles);
  EntropySources sources;
  sources.obstacles = &obstacles;
  std::vector<float> wrong(7, 0.5F);
  sources.teamCoverage = wrong;
  EXPECT_THROW(map.build(sources, noObjects()), std::invalid_argument);
}

TEST(EntropyGridMap, EveryCellIsTheEntropyOfItsObstacleCell) {
  const grid::ObstacleGridMap obstacles = test::realisticMap();
  EntropySources sources;
  sources.obstacles = &obstacles;
  EntropyGridMap exact(obstacles);
  EntropyMapOptions options = noObjects();
  options.useLookupTable = false;
  exact.build(sources, options);
  EntropyGridMap table(obstacles);
  options.useLookupTable = true;
  table.build(sources, options);
  float worst = 0.0F;
  for (std::size_t i = 0; i < obstacles.cellCount(); ++i) {
    const float p = obstacles.cells()[i].getValue();
    EXPECT_EQ(exact.cells()[i].getValue(), grid::cellEntropy(p));
    worst = std::max(worst, std::abs(table.cells()[i].getValue() - grid::cellEntropy(p)));
  }
  EXPECT_LE(worst, grid::EntropyLookupTable::kMaxError);
}

TEST(EntropyGridMap, ObstaclesSwitchedOffLeavesOnlyObjects) {
  const grid::ObstacleGridMap obstacles = uniformMap(0.5F);
  EntropySources sources;
  sources.obstacles = &obstacles;
  EntropyMapOptions options = noObjects();
  options.addObstaclesMap = false;
  EntropyGridMap map(obstacles);
  map.build(sources, options);
  EXPECT_EQ(map.maxEntropy(), 0.0F);
}

// A carpet grid shifted by half a cell, so that the pole at (0, 2.4) is a cell centre.
grid::GridMapBase shiftedCarpet() {
  Eigen::Isometry2d mapTworld = Eigen::Isometry2d::Identity();
  mapTworld.translate(Eigen::Vector2d(3.725, 2.725));
  return {148, 108, 0.05, mapTworld};
}

TEST(EntropyGridMap, LandmarkEntropyIsCoupledToLocalizationReliability) {
  const grid::GridMapBase geometry = shiftedCarpet();
  const grid::ObstacleGridMap obstacles = uniformMap(0.5F, geometry);
  const grid::FieldGeometry field;
  const grid::StaticMapObjectList statics(field);
  EntropySources sources;
  sources.obstacles = &obstacles;
  sources.staticObjects = &statics;
  sources.localizationReliability = 0.4;
  EntropyMapOptions options = noObjects();
  options.addStaticModel = true;
  options.priorityLandmarks = 0.5;
  options.useLookupTable = false;
  EntropyGridMap map(geometry);
  map.build(sources, options);
  const grid::CellIndex pole = map.worldToCell({0.0, 2.4});
  ASSERT_EQ(pole, grid::CellIndex(74, 102));
  // Pole: diameter 0.2 m, stretch 0.5 ⇒ σ = 0.1 m, Σ = 0.01·I (6.22-6.23). Peak
  // (1 − 0.4)·0.5 = 0.3 bit over the cell's own 1 bit; one cell over (0.05 m) Δ² = 0.25 and
  // 0.3·exp(−0.125) = 0.264749.
  EXPECT_NEAR(map.cell(pole).getValue(), 1.3F, 1e-5F);
  EXPECT_NEAR(map.cell(75, 102).getValue(), 1.264749F, 1e-5F);
  // Fully reliable localization: nothing to learn from landmarks.
  sources.localizationReliability = 1.0;
  map.build(sources, options);
  EXPECT_NEAR(map.cell(pole).getValue(), 1.0F, 1e-6F);
  // simulator-mode inverts: reliability 1 then reads as 0, the full priority shows.
  options.simulatorMode = true;
  map.build(sources, options);
  EXPECT_NEAR(map.cell(pole).getValue(), 1.5F, 1e-5F);
  // add-static-model off.
  options.addStaticModel = false;
  map.build(sources, options);
  EXPECT_NEAR(map.cell(pole).getValue(), 1.0F, 1e-6F);
}

TEST(EntropyGridMap, BallEntropyRisesAsBallValidityFalls) {
  // Known free ground (0 bit), the ball at the centre of cell (94, 64): world (1.025, 0.525).
  const grid::ObstacleGridMap obstacles = uniformMap(0.0F);
  grid::BallModel ball;
  ball.position = Eigen::Vector2d(1.025, 0.525);
  EntropySources sources;
  sources.obstacles = &obstacles;
  sources.ball = &ball;
  EntropyMapOptions options = noObjects();
  options.addDynamicModel = true;
  options.priorityBall = 1.0;
  EntropyGridMap map(obstacles);
  float last = -1.0F;
  // At the mean the Gaussian is 1: the cell holds (1 − validity)·priority-ball.
  for (const double validity : {1.0, 0.75, 0.5, 0.2, 0.0}) {
    ball.validity = validity;
    map.build(sources, options);
    const float h = map.entropyAt(ball.position);
    EXPECT_NEAR(h, static_cast<float>(1.0 - validity), 1e-5F) << validity;
    EXPECT_GT(h, last);
    last = h;
  }
  // priority-ball scales it.
  options.priorityBall = 0.25;
  map.build(sources, options);
  EXPECT_NEAR(map.entropyAt(ball.position), 0.25F, 1e-5F);
  // Even a certain ball model spreads its entropy over at least the ball itself.
  EXPECT_GE(kBallMinStdDev, 0.5 * grid::kBallDiameter);
}

TEST(EntropyGridMap, TeammatesUseTheirPriorityAndTheListBallIsNotCountedTwice) {
  const grid::ObstacleGridMap obstacles = uniformMap(0.0F);
  grid::DynamicMapObjectList dynamics;
  auto gaussian = std::make_shared<const grid::MapObjectEntropyEstimatorGaussian>();
  grid::MapObjectModel mate;
  mate.position = Eigen::Vector2d(1.025, 0.525);
  mate.size = Eigen::Vector2d(0.4, 0.4);
  mate.confidence = 0.2;
  dynamics.add(grid::makeGuid(grid::MapObjectKind::Teammate, 2),
               {grid::MapObjectKind::Teammate, "mate", mate, nullptr, gaussian});
  grid::MapObjectModel listBall;
  listBall.position = Eigen::Vector2d(-1.025, 0.525);
  listBall.confidence = 0.0;
  dynamics.add(grid::makeGuid(grid::MapObjectKind::Ball, 0),
               {grid::MapObjectKind::Ball, "ball", listBall, nullptr, gaussian});
  grid::BallModel ball;
  ball.position = Eigen::Vector2d(2.025, 0.525);
  ball.validity = 1.0;
  EntropySources sources;
  sources.obstacles = &obstacles;
  sources.dynamicObjects = &dynamics;
  sources.ball = &ball;
  EntropyMapOptions options = noObjects();
  options.addDynamicModel = true;
  options.priorityTeammodel = 0.5;
  EntropyGridMap map(obstacles);
  map.build(sources, options);
  // (1 − 0.2)·0.5 = 0.4 bit at the teammate; the list's ball is ignored while a ball model is
  // given (the model is valid, so no ball entropy at all).
  EXPECT_NEAR(map.entropyAt(mate.position), 0.4F, 1e-5F);
  EXPECT_EQ(map.entropyAt(listBall.position), 0.0F);
  EXPECT_EQ(map.entropyAt(ball.position), 0.0F);
  // Without a ball model the list's ball counts: confidence 0, priority-ball 1 ⇒ 1 bit.
  sources.ball = nullptr;
  map.build(sources, options);
  EXPECT_NEAR(map.entropyAt(listBall.position), 1.0F, 1e-5F);
}

TEST(EntropyGridMap, InhibitionMarksRemoveEntropyAndAgeOut) {
  const grid::ObstacleGridMap unknown = uniformMap(0.5F);
  InhibitionOfReturn ior;
  ior.setParameters({0.6, 4.0, 0.3});
  const Eigen::Vector2d at(1.025, 0.525);  // a cell centre
  ior.add(at, 10.0);
  EntropySources sources;
  sources.obstacles = &unknown;
  sources.inhibition = &ior;
  EntropyMapOptions options = noObjects();
  options.useLookupTable = false;
  EntropyGridMap map(unknown);
  // Fresh: 1 − 0.6 = 0.4 bit. After 1 s of 4: 0.6·(1 − 1/4) = 0.45 removed ⇒ 0.55 bit.
  sources.time = 10.0;
  map.build(sources, options);
  EXPECT_NEAR(map.entropyAt(at), 0.4F, 1e-5F);
  sources.time = 11.0;
  map.build(sources, options);
  EXPECT_NEAR(map.entropyAt(at), 0.55F, 1e-5F);
  sources.time = 14.0;
  map.build(sources, options);
  EXPECT_NEAR(map.entropyAt(at), 1.0F, 1e-6F);
  // A mark never makes entropy negative.
  const grid::ObstacleGridMap known = uniformMap(0.0F);
  sources.obstacles = &known;
  sources.time = 10.0;
  map.build(sources, options);
  EXPECT_EQ(map.entropyAt(at), 0.0F);
  ior.prune(14.0);
  EXPECT_TRUE(ior.marks().empty());
}

// --- Particles while writing (6.3.3) ---------------------------------------------------------

struct Scene {
  grid::ObstacleGridMap obstacles = test::realisticMap();
  grid::BallModel ball;
  SearchSpace space;
  ParticleOptions particles;
  EntropySources sources;

  explicit Scene(const grid::Pose2& pose = {0.2, 0.1, 0.3},
                 const Eigen::Vector2d& focus = Eigen::Vector2d(1.0, 0.2)) {
    ball.position = Eigen::Vector2d(1.0, -0.6);
    ball.validity = 0.0;
    space = SearchSpace({4.0, 2.6, 3.5, 2.5}, pose, focus);
    particles.frontDistance = 0.0;
    sources.obstacles = &obstacles;
    sources.ball = &ball;
  }
};

double cellDistance(const Particle& a, const Particle& b) {
  return (a.cell - b.cell).cast<double>().norm();
}

// The best cell by H·w among cells weighted at least the threshold, by brute force.
float bestScore(const EntropyGridMap& map, const Scene& s) {
  float best = 0.0F;
  for (int y = 0; y < map.sizeY(); ++y) {
    for (int x = 0; x < map.sizeX(); ++x) {
      const Eigen::Vector2d r = s.space.robotTworld() * map.cellCentreToWorld({x, y});
      const float w = s.space.weightFast(static_cast<float>(r.x()), static_cast<float>(r.y()));
      if (w >= s.particles.weightThreshold) {
        best = std::max(best, map.cell(x, y).getValue() * w);
      }
    }
  }
  return best;
}

TEST(EntropyGridMap, BestParticleIsTheBestCell) {
  // Every cell offered (particle-block-size 0): the best particle is the best cell exactly, as
  // it can only be displaced by a better one.
  Scene s;
  s.particles.blockSize = 0.0;
  EntropyGridMap map(s.obstacles);
  map.build(s.sources, noObjects(), s.space, s.particles);
  ASSERT_FALSE(map.particles().particles().empty());
  const float best = bestScore(map, s);
  EXPECT_NEAR(map.particles().particles().front().score(), best, 1e-5F * best);
  // Every particle carries its cell's final entropy and is sorted by 6.34/6.35.
  const auto ps = map.particles().particles();
  for (std::size_t i = 0; i < ps.size(); ++i) {
    EXPECT_EQ(ps[i].entropy, map.cell(ps[i].cell).getValue());
    if (i > 0) {
      EXPECT_FALSE(particleLess(ps[i - 1], ps[i]));
    }
  }
  EXPECT_EQ(static_cast<int>(ps.size()), s.particles.count);
}

TEST(EntropyGridMap, BlockwiseOffersFindNearlyTheBestCell) {
  // The default offers each 20 cm block's cell of highest entropy: over many poses the best
  // particle stays within a few per cent of the best cell (the weight changes little across a
  // block) and within a block of it.
  for (int i = 0; i < 10; ++i) {
    Scene s({-1.0 + 0.2 * i, 0.5 - 0.1 * i, 0.6 * i}, Eigen::Vector2d(0.6 + 0.15 * i, 0.3));
    s.obstacles = test::realisticMap(static_cast<std::uint32_t>(20 + i));
    EntropyGridMap map(s.obstacles);
    map.build(s.sources, noObjects(), s.space, s.particles);
    ASSERT_FALSE(map.particles().particles().empty());
    const float best = bestScore(map, s);
    EXPECT_GE(map.particles().particles().front().score(), 0.95F * best) << i;
    EXPECT_LE(map.particles().particles().front().score(), best * (1.0F + 1e-5F)) << i;
  }
}

TEST(EntropyGridMap, ParticlesKeepTheMinimumDistanceUnlessForced) {
  for (std::uint32_t seed = 1; seed <= 12; ++seed) {
    Scene s({-1.0 + 0.2 * seed, 0.3 - 0.05 * seed, 0.5 * seed},
            Eigen::Vector2d(0.5 + 0.2 * seed, 0.1 * seed - 0.5));
    s.obstacles = test::realisticMap(seed);
    s.ball.validity = 1.0;
    s.ball.position = s.space.robotPose().transform() * Eigen::Vector2d(0.6, 0.1);
    s.particles.frontDistance = 0.6;  // next to the ball: the two forced particles conflict
    EntropyGridMap map(s.obstacles, seed);
    EntropyMapOptions options;
    map.build(s.sources, options, s.space, s.particles);
    const double minCells = s.particles.minDistance / map.resolution();
    const auto free = map.particles().particles();
    const auto forced = map.particles().forced();
    ASSERT_EQ(forced.size(), 2U) << seed;
    for (std::size_t i = 0; i < free.size(); ++i) {
      for (std::size_t j = i + 1; j < free.size(); ++j) {
        EXPECT_GE(cellDistance(free[i], free[j]), minCells) << seed;
      }
      for (const Particle& f : forced) {
        EXPECT_GE(cellDistance(free[i], f), minCells) << seed;
      }
    }
    // Only the forced ones may be closer: 0.6 m ahead and the ball 0.1 m beside it.
    EXPECT_LT(cellDistance(forced[0], forced[1]), minCells);
  }
}

TEST(EntropyGridMap, BallParticleOnlyWhenTheBallIsReliable) {
  Scene s;
  s.ball.validity = 0.29;  // below ball-particle-min-validity (0.3)
  EntropyGridMap map(s.obstacles);
  map.build(s.sources, noObjects(), s.space, s.particles);
  EXPECT_TRUE(map.particles().forced().empty());
  s.ball.validity = 0.31;
  map.build(s.sources, noObjects(), s.space, s.particles);
  ASSERT_EQ(map.particles().forced().size(), 1U);
  EXPECT_EQ(map.particles().forced()[0].origin, ParticleOrigin::Ball);
  EXPECT_EQ(map.particles().forced()[0].cell, map.worldToCell(s.ball.position));
  // The front particle sits front-particle-distance ahead of the robot.
  s.ball.validity = 0.0;
  s.particles.frontDistance = 0.6;
  map.build(s.sources, noObjects(), s.space, s.particles);
  ASSERT_EQ(map.particles().forced().size(), 1U);
  EXPECT_EQ(map.particles().forced()[0].origin, ParticleOrigin::Front);
  const Eigen::Vector2d ahead = s.space.robotPose().transform() * Eigen::Vector2d(0.6, 0.0);
  EXPECT_EQ(map.particles().forced()[0].cell, map.worldToCell(ahead));
}

TEST(EntropyGridMap, ParticlesAreReseededAroundTheBallAtEveryRebuild) {
  Scene s;
  // A threshold no cell reaches: only the seeds remain.
  s.particles.weightThreshold = 1.0;
  s.particles.startMaxDistance = 0.8;
  EntropyGridMap map(s.obstacles, 3);
  map.build(s.sources, noObjects(), s.space, s.particles);
  const std::vector<Particle> first(map.particles().particles().begin(),
                                    map.particles().particles().end());
  ASSERT_GE(first.size(), 3U);
  const double reach = s.particles.startMaxDistance + map.resolution();  // + a cell's diagonal/√2
  for (const Particle& p : first) {
    EXPECT_EQ(p.origin, ParticleOrigin::Seed);
    EXPECT_LE((map.cellCentreToWorld(p.cell) - s.ball.position).norm(), reach);
  }
  map.build(s.sources, noObjects(), s.space, s.particles);
  const auto second = map.particles().particles();
  bool moved = second.size() != first.size();
  for (std::size_t i = 0; !moved && i < second.size(); ++i) {
    moved = second[i].cell != first[i].cell;
  }
  EXPECT_TRUE(moved);
  // With a normal threshold the map's cells displace the seeds.
  s.particles.weightThreshold = 0.02;
  map.build(s.sources, noObjects(), s.space, s.particles);
  int fromMap = 0;
  for (const Particle& p : map.particles().particles()) {
    fromMap += p.origin == ParticleOrigin::Map ? 1 : 0;
  }
  EXPECT_GT(fromMap, 0);
}

TEST(EntropyGridMap, RefusesAMapOfAnotherGeometry) {
  const grid::ObstacleGridMap small(10, 10, 0.05, Eigen::Isometry2d::Identity());
  EntropyGridMap map(carpet());
  EntropySources sources;
  sources.obstacles = &small;
  EXPECT_THROW(map.build(sources, EntropyMapOptions{}), std::invalid_argument);
}

}  // namespace
}  // namespace gaze
