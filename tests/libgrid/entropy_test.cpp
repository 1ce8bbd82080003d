// Shannon entropy of a cell (2.20) and its look-up table (7.1).
#include "grid/entropy.hpp"

#include <gtest/gtest.h>

namespace grid {
namespace {

TEST(CellEntropy, Equation2_20ByHand) {
  EXPECT_FLOAT_EQ(cellEntropy(0.5F), 1.0F);
  EXPECT_FLOAT_EQ(cellEntropy(0.0F), 0.0F);
  EXPECT_FLOAT_EQ(cellEntropy(1.0F), 0.0F);
  // p = 0.25: −(0.25·(−2) + 0.75·log2 0.75) = 0.5 + 0.311278 = 0.811278
  EXPECT_NEAR(cellEntropy(0.25F), 0.811278F, 1e-6F);
  EXPECT_NEAR(cellEntropy(0.75F), 0.811278F, 1e-6F);
  // p = 0.1: 0.1·3.321928 + 0.9·0.152003 = 0.468996
  EXPECT_NEAR(cellEntropy(0.1F), 0.468996F, 1e-6F);
}

TEST(EntropyLookupTable, LargestErrorBelowStatedBound) {
  const EntropyLookupTable& table = EntropyLookupTable::instance();
  float worst = 0.0F;
  for (int i = 0; i <= 1000000; ++i) {
    const float p = static_cast<float>(i) / 1000000.0F;
    worst = std::max(worst, std::abs(table(p) - cellEntropy(p)));
  }
  EXPECT_LT(worst, EntropyLookupTable::kMaxError);
  EXPECT_LT(EntropyLookupTable::kMaxError, 1e-3F);  // the requirement
  // The bound is tight: the analytic worst case h·log2(e)/e = 1.30e-4 bit is reached.
  EXPECT_GT(worst, 1.0e-4F);
  EXPECT_FLOAT_EQ(table(0.5F), 1.0F);
  EXPECT_FLOAT_EQ(table(-0.5F), 0.0F);
  EXPECT_FLOAT_EQ(table(1.5F), 0.0F);
}

}  // namespace
}  // namespace grid
