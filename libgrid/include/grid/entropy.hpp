// Shannon entropy of a binary cell (thesis 2.20) exactly and through the look-up table with
// linear interpolation that 7.1 introduced to cut the cost of log2 in the EntropyGridMap.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace grid {

// H(m) = −(p·log2 p + (1 − p)·log2(1 − p)) in bits, with 0·log2 0 = 0; 2.20 (2.19 lacks the
// minus sign, DESIGN.md). Arguments outside [0, 1] are clamped.
inline float cellEntropy(float p) {
  const float q = std::clamp(p, 0.0F, 1.0F);
  float h = 0.0F;
  if (q > 0.0F) {
    h -= q * std::log2(q);
  }
  if (q < 1.0F) {
    h -= (1.0F - q) * std::log2(1.0F - q);
  }
  return h;
}

// H(p) sampled at kIntervals + 1 equidistant points on [0, 1] and interpolated linearly.
// The largest error is at the ends, where the chord misses −p·log2 p by h·log2(e)/e on the
// first interval (h = 1/kIntervals): 1/4096 · 0.5307 = 1.30e-4 bit. kMaxError states it with a
// margin for float rounding; the tests check it over a dense sample.
class EntropyLookupTable {
 public:
  static constexpr std::size_t kIntervals = 4096;
  static constexpr float kMaxError = 1.5e-4F;

  EntropyLookupTable() {
    for (std::size_t i = 0; i <= kIntervals; ++i) {
      table_[i].value = cellEntropy(static_cast<float>(static_cast<double>(i) / kIntervals));
    }
    // The slope is the float difference the interpolation would compute, so the result is the
    // same to the bit; p = 1 interpolates with slope 0, without a branch.
    for (std::size_t i = 0; i < kIntervals; ++i) {
      table_[i].slope = table_[i + 1].value - table_[i].value;
    }
    table_[kIntervals].slope = 0.0F;
  }

  // One 8-byte read per cell, and an int index (a float → size_t conversion costs a compare and
  // a second conversion on x86-64).
  float operator()(float p) const {
    const float x = std::clamp(p, 0.0F, 1.0F) * static_cast<float>(kIntervals);
    const int i = static_cast<int>(x);
    const float t = x - static_cast<float>(i);
    const Entry& e = table_[static_cast<std::size_t>(i)];
    return e.value + t * e.slope;
  }

  // One table per process is enough; it is immutable after construction.
  static const EntropyLookupTable& instance() {
    static const EntropyLookupTable table;
    return table;
  }

 private:
  struct Entry {
    float value = 0.0F;  // H(i / kIntervals)
    float slope = 0.0F;  // H((i + 1) / kIntervals) − H(i / kIntervals)
  };
  std::array<Entry, kIntervals + 1> table_{};
};

}  // namespace grid
