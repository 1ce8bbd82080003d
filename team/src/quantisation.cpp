#include "team/quantisation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "grid/grid_cell.hpp"

namespace team {
namespace {

// 0 free, 1 neither, 2 occupied: the three classes of 7.3 that quantisation must keep.
int classOf(float p) {
  if (p > grid::kOccupiedThreshold) {
    return 2;
  }
  return p < grid::kFreeThreshold ? 0 : 1;
}

}  // namespace

const char* toString(ShareEncoding encoding) {
  switch (encoding) {
    case ShareEncoding::Uint8Zstd:
      return "uint8-zstd";
    case ShareEncoding::Levels11Zstd:
      return "levels11-zstd";
  }
  return "unknown";
}

bool isKnownEncoding(std::uint32_t encoding) {
  return encoding == static_cast<std::uint32_t>(ShareEncoding::Uint8Zstd) ||
         encoding == static_cast<std::uint32_t>(ShareEncoding::Levels11Zstd);
}

Quantiser::Quantiser(ShareEncoding encoding) : encoding_(encoding) {
  table_.fill(std::numeric_limits<float>::quiet_NaN());
  switch (encoding) {
    case ShareEncoding::Levels11Zstd:
      levels_ = 11;
      unknownCode_ = 5;
      scale_ = 10.0F;
      for (int k = 0; k < levels_; ++k) {
        table_[static_cast<std::size_t>(k)] = static_cast<float>(k) / 10.0F;
      }
      table_[0] = 0.025F;
      table_[10] = 0.975F;
      // Bin k is [k/10 − 0.05, k/10 + 0.05) around its level: half a step.
      maxError_ = 0.05F;
      break;
    case ShareEncoding::Uint8Zstd:
      levels_ = 256;
      unknownCode_ = 128;
      scale_ = 255.0F;
      for (int k = 0; k < levels_; ++k) {
        table_[static_cast<std::size_t>(k)] = static_cast<float>(k) / 255.0F;
      }
      table_[128] = grid::kUnknown;
      // Half a step from rounding; a full step where the class correction moves a value.
      maxError_ = 1.0F / 255.0F;
      break;
    default:
      throw std::invalid_argument("Quantiser: unknown share encoding");
  }
}

std::uint8_t Quantiser::encode(float probability) const {
  if (probability == grid::kUnknown || std::isnan(probability)) {
    return unknownCode_;
  }
  const float p = std::clamp(probability, 0.0F, 1.0F);
  int code = std::clamp(static_cast<int>(std::lround(p * scale_)), 0, levels_ - 1);
  const int wanted = classOf(p);
  // Steps towards the wanted class; one step suffices because each class spans several levels.
  while (classOf(table_[static_cast<std::size_t>(code)]) < wanted && code < levels_ - 1) {
    ++code;
  }
  while (classOf(table_[static_cast<std::size_t>(code)]) > wanted && code > 0) {
    --code;
  }
  return static_cast<std::uint8_t>(code);
}

}  // namespace team
