// Quantisation of share cells (8.1): the documented levels, their error and class preservation.
#include "team/quantisation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "grid/grid_cell.hpp"

namespace team {
namespace {

int classOf(float p) {
  return p > grid::kOccupiedThreshold ? 2 : (p < grid::kFreeThreshold ? 0 : 1);
}

TEST(Quantiser, ElevenLevelsAreTheDocumentedValues) {
  const Quantiser q(ShareEncoding::Levels11Zstd);
  EXPECT_EQ(q.levels(), 11);
  EXPECT_EQ(q.unknownCode(), 5);
  const float expected[] = {0.025F, 0.1F, 0.2F, 0.3F, 0.4F, 0.5F, 0.6F, 0.7F, 0.8F, 0.9F, 0.975F};
  for (int k = 0; k < 11; ++k) {
    EXPECT_FLOAT_EQ(q.decode(static_cast<std::uint8_t>(k)), expected[k]) << k;
  }
  EXPECT_FALSE(q.valid(11));
  EXPECT_TRUE(std::isnan(q.decode(11)));
  EXPECT_FLOAT_EQ(q.maxError(), 0.05F);
}

TEST(Quantiser, ElevenLevelsRoundToTheNearestLevelAndKeepTheClass) {
  const Quantiser q(ShareEncoding::Levels11Zstd);
  EXPECT_EQ(q.encode(0.0F), 0);  // fully free → 0.025, the centre of [0, 0.05)
  EXPECT_EQ(q.encode(0.04F), 0);
  EXPECT_EQ(q.encode(0.06F), 1);
  EXPECT_EQ(q.encode(0.449F), 4);  // free stays free
  EXPECT_EQ(q.encode(0.45F), 5);   // 0.45 is not free (p < 0.45 is)
  EXPECT_EQ(q.encode(0.5F), 5);    // unknown stays unknown
  EXPECT_EQ(q.encode(0.52F), 5);   // too weak to matter: becomes unknown, error 0.02
  EXPECT_EQ(q.encode(0.55F), 5);   // rounds to 6 (5.5), but 0.55 is not occupied: back to 5
  EXPECT_EQ(q.encode(0.551F), 6);  // occupied stays occupied
  EXPECT_EQ(q.encode(0.96F), 10);
  EXPECT_EQ(q.encode(1.0F), 10);
  EXPECT_EQ(q.encode(std::nanf("")), 5);
  EXPECT_EQ(q.encode(-3.0F), 0);  // clamped
  EXPECT_EQ(q.encode(7.0F), 10);
}

TEST(Quantiser, Uint8IsOctetOver255WithAnExactUnknown) {
  const Quantiser q(ShareEncoding::Uint8Zstd);
  EXPECT_EQ(q.levels(), 256);
  EXPECT_EQ(q.unknownCode(), 128);
  EXPECT_FLOAT_EQ(q.decode(128), 0.5F);
  EXPECT_FLOAT_EQ(q.decode(255), 1.0F);
  EXPECT_FLOAT_EQ(q.decode(51), 0.2F);
  EXPECT_EQ(q.encode(0.5F), 128);
  EXPECT_EQ(q.encode(0.2F), 51);
  // 0.5505·255 = 140.38 rounds to 140 = 0.54902, not occupied: the class moves it to 141.
  EXPECT_EQ(q.encode(0.5505F), 141);
  // 0.4499·255 = 114.72 rounds to 115 = 0.45098, not free: back to 114 = 0.44706.
  EXPECT_EQ(q.encode(0.4499F), 114);
  EXPECT_NEAR(q.maxError(), 1.0 / 255.0, 1e-9);
}

TEST(Quantiser, DenseSampleStaysWithinTheErrorAndKeepsEveryClass) {
  for (const ShareEncoding e : {ShareEncoding::Levels11Zstd, ShareEncoding::Uint8Zstd}) {
    const Quantiser q(e);
    float worst = 0.0F;
    for (int i = 0; i <= 100000; ++i) {
      const float p = static_cast<float>(i) / 100000.0F;
      const float back = q.decode(q.encode(p));
      worst = std::max(worst, std::abs(back - p));
      ASSERT_EQ(classOf(back), classOf(p)) << toString(e) << " p = " << p;
    }
    EXPECT_LE(worst, q.maxError() + 1e-6F) << toString(e);
    // The bound is tight: some value comes within 1 % of it.
    EXPECT_GE(worst, 0.99F * q.maxError()) << toString(e);
  }
}

TEST(ShareEncoding, KnownValuesMatchTheIdl) {
  EXPECT_EQ(static_cast<std::uint32_t>(ShareEncoding::Uint8Zstd), 3U);  // GRID_ENCODING_UINT8_ZSTD
  EXPECT_TRUE(isKnownEncoding(3));
  EXPECT_TRUE(isKnownEncoding(4));
  EXPECT_FALSE(isKnownEncoding(0));  // raw float32: not a share encoding
  EXPECT_FALSE(isKnownEncoding(2));
  EXPECT_FALSE(isKnownEncoding(99));
}

}  // namespace
}  // namespace team
