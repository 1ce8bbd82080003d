// Quantisation of occupancy probabilities for the team share (thesis 8.1: the map's accuracy
// traded against traffic): a cell becomes one of a few documented levels, keeping its class
// (free < 0.45, unknown, occupied > 0.55 of 7.3) and "unknown" (exactly 0.5) exactly.
#pragma once

#include <array>
#include <cstdint>
#include <span>

namespace team {

// How a share's payload is laid out: one octet per share cell, row-major from cell (0, 0),
// x fastest, in one zstd frame. The numbers are those of idl/grid.idl's GridEncoding
// (UINT8_ZSTD = 3, LEVELS11_ZSTD = 4).
enum class ShareEncoding : std::uint32_t {
  // value = octet / 255 except octet 128, which is "unknown" (exactly 0.5; 128/255 is within
  // half a step of it). Error ≤ 1/255 (rounding, plus one step where a class must be kept).
  Uint8Zstd = 3,
  // Eleven levels, octets 0..10: value = k/10 for k = 1..9, 0.025 for k = 0 and 0.975 for
  // k = 10 (the centres of the end bins [0, 0.05) and [0.95, 1], so a share never claims
  // certainty that a Bayes update could not undo). Octet 5 is unknown (0.5). The class
  // thresholds 0.45 and 0.55 are the midpoints between levels 4, 5 and 6, so rounding to the
  // nearest level already keeps every cell's class; error ≤ 0.05.
  Levels11Zstd = 4,
};
const char* toString(ShareEncoding encoding);
bool isKnownEncoding(std::uint32_t encoding);

// Maps probabilities to codes and back for one encoding. Encoding rounds to the nearest level
// and then, where rounding crossed a class threshold (possible only with 256 levels), steps one
// level back so that free stays free, occupied stays occupied and neither stays neither: an
// obstacle is never quantised away. Exactly 0.5 (and NaN) become the unknown code.
class Quantiser {
 public:
  explicit Quantiser(ShareEncoding encoding);

  std::uint8_t encode(float probability) const;
  // The value of a code; NaN for an invalid code (check valid() first).
  float decode(std::uint8_t code) const { return table_[code]; }
  bool valid(std::uint8_t code) const { return code < levels_; }
  int levels() const { return levels_; }
  std::uint8_t unknownCode() const { return unknownCode_; }
  // Largest |decode(encode(p)) − p| over p in [0, 1] (0.05 for 11 levels, 1/255 for 256).
  float maxError() const { return maxError_; }
  ShareEncoding encoding() const { return encoding_; }
  // All 256 code values (NaN beyond levels()), for table look-ups in hot loops.
  std::span<const float, 256> table() const { return table_; }

 private:
  ShareEncoding encoding_;
  int levels_ = 0;
  std::uint8_t unknownCode_ = 0;
  float scale_ = 0.0F;  // codes per unit probability before the end-bin adjustments
  float maxError_ = 0.0F;
  std::array<float, 256> table_{};
};

}  // namespace team
