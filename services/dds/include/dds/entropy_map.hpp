// How the EntropyGridMap (thesis 6.3.1) travels on gridgaze/entropy_map (issue 18): a Grid of kind
// GRID_ENTROPY whose cell values in [0, 1] are bits / kEntropyMapFullScale, clamped. A Grid's
// values are probabilities in [0, 1] in every encoding (validate refuses others), so the bits
// are scaled onto that range; readers (gridgaze-view) multiply back.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace gridgaze::dds {

// Bits at cell value 1. A cell holds at most H(p) <= 1 bit plus the objects' Gaussians, each at
// most its class priority (table 6.2 defaults: ball 1, landmarks 0.5, teammates 0.3), so 3 bits
// clamps only where three objects overlap; as UINT8 a step is 3/255 = 0.012 bits.
inline constexpr double kEntropyMapFullScale = 3.0;  // bits

// Bits -> cell values of the topic; a value that is not a number becomes 0 (nothing to gain).
inline void entropyCellValues(std::span<const float> bits, std::vector<float>& values) {
  values.resize(bits.size());
  constexpr float kScale = static_cast<float>(1.0 / kEntropyMapFullScale);
  for (std::size_t i = 0; i < bits.size(); ++i) {
    const float v = bits[i] * kScale;
    values[i] = v > 0.0F ? (v < 1.0F ? v : 1.0F) : 0.0F;
  }
}

}  // namespace gridgaze::dds
