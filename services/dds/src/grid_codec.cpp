#include "dds/grid_codec.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

namespace gridgaze::dds {

namespace {

static_assert(std::endian::native == std::endian::little,
              "GRID_ENCODING_FLOAT32 is little-endian; a big-endian host must swap");

bool isFloat(std::uint32_t encoding) {
  return encoding == gridgaze_GRID_ENCODING_FLOAT32 ||
         encoding == gridgaze_GRID_ENCODING_FLOAT32_ZSTD;
}
bool isZstd(std::uint32_t encoding) {
  return encoding == gridgaze_GRID_ENCODING_FLOAT32_ZSTD ||
         encoding == gridgaze_GRID_ENCODING_UINT8_ZSTD;
}

void rawOctets(std::span<const float> values, bool asFloat, std::vector<std::uint8_t>& octets) {
  if (asFloat) {
    octets.resize(values.size() * sizeof(float));
    std::memcpy(octets.data(), values.data(), octets.size());
    return;
  }
  octets.resize(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const float v = std::isfinite(values[i]) ? std::clamp(values[i], 0.0F, 1.0F) : 0.5F;
    // std::lround(255 v), without its libm call (the mapper's top user-space entry in a perf
    // profile of a running team, issue 22): for f in [0, 255], double(f) + 0.5 is exact and
    // truncating it is floor(f + 0.5), which is lround(f) with ties away from zero.
    const float f = 255.0F * v;
    octets[i] = static_cast<std::uint8_t>(static_cast<double>(f) + 0.5);
  }
}

Validation rawValues(std::span<const std::uint8_t> octets, bool asFloat, std::size_t cells,
                     std::vector<float>& values) {
  const std::size_t need = cells * (asFloat ? sizeof(float) : 1U);
  if (octets.size() != need) {
    return Rejection{
        reason::kDataSizeMismatch,
        std::to_string(octets.size()) + " octets, the cells need " + std::to_string(need)};
  }
  values.resize(cells);
  if (!asFloat) {
    for (std::size_t i = 0; i < cells; ++i) {
      values[i] = static_cast<float>(octets[i]) / 255.0F;
    }
    return std::nullopt;
  }
  std::memcpy(values.data(), octets.data(), need);
  for (std::size_t i = 0; i < cells; ++i) {
    if (!std::isfinite(values[i])) {
      return Rejection{reason::kNonFinite, "cell " + std::to_string(i) + " is not finite"};
    }
  }
  return std::nullopt;
}

}  // namespace

GridCodec& GridCodec::forThisThread() {
  static thread_local GridCodec codec;
  return codec;
}

bool GridCodec::supports(const gridgaze_GridEncoding& encoding) {
  const std::uint32_t e = enumValue(encoding);
  return isFloat(e) || e == gridgaze_GRID_ENCODING_UINT8 || e == gridgaze_GRID_ENCODING_UINT8_ZSTD;
}

void GridCodec::encode(std::span<const float> values, gridgaze_GridEncoding encoding,
                       std::vector<std::uint8_t>& octets) {
  const std::uint32_t e = enumValue(encoding);
  if (!supports(encoding)) {
    throw std::invalid_argument("GridCodec: encoding " + std::to_string(e) + " is not a grid's");
  }
  if (!isZstd(e)) {
    rawOctets(values, isFloat(e), octets);
    return;
  }
  rawOctets(values, isFloat(e), raw_);
  compressor_.compress(raw_, octets);
}

Validation GridCodec::decode(std::span<const std::uint8_t> octets,
                             const gridgaze_GridEncoding& encoding, std::size_t cells,
                             std::vector<float>& values) {
  const std::uint32_t e = enumValue(encoding);
  if (!supports(encoding)) {
    return Rejection{
        isKnownEncoding(encoding) ? reason::kUnsupportedEncoding : reason::kUnknownEncoding,
        "encoding " + std::to_string(e) + " is not a grid's"};
  }
  if (!isZstd(e)) {
    return rawValues(octets, isFloat(e), cells, values);
  }
  const std::size_t content = cells * (isFloat(e) ? sizeof(float) : 1U);
  if (const team::FrameCheck frame = decompressor_.decompress(octets, content, raw_); !frame.ok()) {
    return Rejection{reason::kBadZstdFrame, frame.detail};
  }
  return rawValues(raw_, isFloat(e), cells, values);
}

}  // namespace gridgaze::dds
