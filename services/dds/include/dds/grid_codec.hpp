// Cell values to and from the octets of a grid in any encoding of idl/grid.idl a robot's own
// maps travel in: raw FLOAT32 or UINT8, or either as one zstd frame (team/zstd_frame.hpp: the
// frames the team share's decoder checks). Compressed, the ObstacleGridMap and the team coverage
// cross to the gaze in a few fragments instead of a dozen, which is what keeps the gaze deciding
// on a lossy link (tests/services/lossy_links_test.cpp).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "dds/convert.hpp"
#include "team/zstd_frame.hpp"

namespace gridgaze::dds {

class GridCodec {
 public:
  // zstd level 1: a 148 × 108 map compresses in tens of microseconds, every frame.
  static constexpr int kZstdLevel = 1;
  GridCodec() : compressor_(kZstdLevel) {}

  // The codec of the calling thread (its zstd contexts are allocated once per thread).
  static GridCodec& forThisThread();
  // Whether a robot's grids may travel in `encoding` (not the team share's eleven levels).
  static bool supports(const gridgaze_GridEncoding& encoding);
  // `values` as the octets of `encoding`: FLOAT32 as they are (an EntropyGridMap's bits too),
  // UINT8 as round(255·p) of p clamped to [0, 1].
  void encode(std::span<const float> values, gridgaze_GridEncoding encoding,
              std::vector<std::uint8_t>& octets);
  // Exactly `cells` finite values from `octets` of `encoding`, or the rejection (bad_zstd_frame,
  // data_size_mismatch, non_finite, unsupported_encoding) when they are not that.
  Validation decode(std::span<const std::uint8_t> octets, const gridgaze_GridEncoding& encoding,
                    std::size_t cells, std::vector<float>& values);

 private:
  team::ZstdCompressor compressor_;
  team::ZstdDecompressor decompressor_;
  std::vector<std::uint8_t> raw_;
};

}  // namespace gridgaze::dds
