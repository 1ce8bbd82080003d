// The particle list of 6.3.3: the order of 6.34/6.35, replacement of the worst particle, the
// minimum distance rule, forced particles and seeds.
#include "gaze/particles.hpp"

#include <gtest/gtest.h>

namespace gaze {
namespace {

Particle at(int x, int y, float h, float w, ParticleOrigin o = ParticleOrigin::Map) {
  return {grid::CellIndex(x, y), h, w, o};
}

TEST(Particles, OrderOf634And635) {
  // 6.34: 0.5·0.5 = 0.25 < 0.4·0.7 = 0.28.
  EXPECT_TRUE(particleLess(at(0, 0, 0.5F, 0.5F), at(0, 0, 0.4F, 0.7F)));
  EXPECT_FALSE(particleLess(at(0, 0, 0.4F, 0.7F), at(0, 0, 0.5F, 0.5F)));
  // 6.35 when the products tie at 0 (weight 0: outside the search space): entropy decides ...
  EXPECT_TRUE(particleLess(at(0, 0, 0.3F, 0.0F), at(0, 0, 0.6F, 0.0F)));
  // ... then the weight (entropy 0 everywhere).
  EXPECT_TRUE(particleLess(at(0, 0, 0.0F, 0.2F), at(0, 0, 0.0F, 0.4F)));
  // Irreflexive.
  EXPECT_FALSE(particleLess(at(0, 0, 0.5F, 0.5F), at(0, 0, 0.5F, 0.5F)));
}

TEST(Particles, WorstIsReplacedAndTheListStaysSorted) {
  ParticleList list;
  list.reset(3, 0.0);
  EXPECT_TRUE(list.offer({0, 0}, 1.0F, 0.2F));   // 0.2
  EXPECT_TRUE(list.offer({10, 0}, 1.0F, 0.5F));  // 0.5
  EXPECT_TRUE(list.offer({20, 0}, 1.0F, 0.3F));  // 0.3
  ASSERT_EQ(list.particles().size(), 3U);
  EXPECT_EQ(list.particles()[0].cell, grid::CellIndex(10, 0));
  EXPECT_EQ(list.particles()[2].cell, grid::CellIndex(0, 0));
  EXPECT_FALSE(list.offer({30, 0}, 1.0F, 0.1F));  // worse than the worst (0.2)
  EXPECT_TRUE(list.offer({30, 0}, 1.0F, 0.4F));   // moves the worst particle here
  ASSERT_EQ(list.particles().size(), 3U);
  EXPECT_EQ(list.particles()[0].score(), 0.5F);
  EXPECT_EQ(list.particles()[1].cell, grid::CellIndex(30, 0));
  EXPECT_EQ(list.particles()[2].cell, grid::CellIndex(20, 0));
  EXPECT_EQ(list.moves(), 4);
  // The same cell never holds two particles, even with a minimum distance of 0.
  EXPECT_FALSE(list.offer({30, 0}, 1.0F, 0.4F));
}

TEST(Particles, MinimumDistanceRule) {
  ParticleList list;
  list.reset(4, 5.0);  // 5 cells
  ASSERT_TRUE(list.offer({0, 0}, 1.0F, 0.5F));
  ASSERT_TRUE(list.offer({20, 0}, 1.0F, 0.6F));
  ASSERT_TRUE(list.offer({8, 0}, 1.0F, 0.2F));
  // (3, 4) is exactly 5 cells from (0, 0): not closer, so no conflict.
  EXPECT_TRUE(list.offer({3, 4}, 1.0F, 0.1F));
  ASSERT_EQ(list.particles().size(), 4U);
  // (2, 0) is 2 cells from (0, 0) (0.5) and 6 from (8, 0): worse than its neighbour ⇒ refused,
  // although it beats the worst particle (0.1).
  EXPECT_FALSE(list.offer({2, 0}, 1.0F, 0.3F));
  // (1, 0) is within 5 cells of (0, 0) (0.5, d = 1) and of (3, 4) (0.1, d² = 20): it beats
  // both, so it replaces both.
  EXPECT_TRUE(list.offer({1, 0}, 1.0F, 0.55F));
  ASSERT_EQ(list.particles().size(), 3U);
  // (4, 1) is within 5 of (1, 0) (0.55, d² = 10) and of (8, 0) (0.2, d² = 17): at 0.7 it beats
  // both and takes their neighbourhood alone.
  EXPECT_TRUE(list.offer({4, 1}, 1.0F, 0.7F));
  ASSERT_EQ(list.particles().size(), 2U);
  EXPECT_EQ(list.particles()[0].cell, grid::CellIndex(4, 1));
  EXPECT_EQ(list.particles()[1].cell, grid::CellIndex(20, 0));
  // The list is not full now: any cell far enough away is taken.
  EXPECT_TRUE(list.offer({40, 0}, 0.01F, 0.01F));
  EXPECT_EQ(list.particles().size(), 3U);
}

TEST(Particles, ForcedParticlesBlockAndAreNeverReplaced) {
  ParticleList list;
  list.reset(3, 4.0);
  list.addForced(at(10, 10, 0.1F, 0.1F, ParticleOrigin::Ball));
  list.addForced(at(11, 10, 0.0F, 0.0F, ParticleOrigin::Front));  // forced may be close
  EXPECT_FALSE(list.offer({12, 12}, 1.0F, 1.0F));  // within 4 cells of the ball particle
  EXPECT_TRUE(list.offer({20, 10}, 1.0F, 1.0F));
  EXPECT_EQ(list.forced().size(), 2U);
  EXPECT_EQ(list.particles().size(), 1U);
  // Seeds keep the distance too, and fill only free slots.
  EXPECT_FALSE(list.seed(at(9, 9, 0.5F, 0.0F, ParticleOrigin::Seed)));
  EXPECT_TRUE(list.seed(at(30, 30, 0.5F, 0.0F, ParticleOrigin::Seed)));
  EXPECT_TRUE(list.seed(at(40, 30, 0.4F, 0.0F, ParticleOrigin::Seed)));
  EXPECT_FALSE(list.seed(at(50, 30, 0.4F, 0.0F, ParticleOrigin::Seed)));  // full
  // A seed of weight 0 loses against any cell of positive score (6.35 only orders seeds).
  EXPECT_TRUE(list.offer({60, 60}, 0.1F, 0.1F));
  EXPECT_EQ(list.particles().back().cell, grid::CellIndex(30, 30));
  // reset empties everything.
  list.reset(2, 0.0);
  EXPECT_TRUE(list.particles().empty());
  EXPECT_TRUE(list.forced().empty());
  EXPECT_EQ(list.capacity(), 2);
}

}  // namespace
}  // namespace gaze
