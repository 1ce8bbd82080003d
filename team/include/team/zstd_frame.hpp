// The checks of one zstd frame (RFC 8878) that need no decompression, written once for the two
// places that receive frames: ShareDecoder::check (all of them, before it decompresses a share)
// and the DDS validation of Grid and TeamShare samples in services/dds/src/convert.cpp (the
// envelope only: a sample is refused there before any service holds it, and the decoder gives
// the finer reasons later). It lives in team/, beside the encoder whose frames it checks and with
// zstd as team's private dependency; gridgaze_dds links gridgaze::team for it, since libraries
// never include from services/ and this needs nothing of DDS.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

// zstd's contexts, opaque here so that users of the header need not include zstd.h.
struct ZSTD_CCtx_s;
struct ZSTD_DCtx_s;

namespace team {

// What is wrong with a frame. Corrupt covers what no well-behaved encoder writes (no magic
// number, reserved bits, a dictionary, no checksum, blocks zstd cannot parse, trailing octets);
// `FrameCheck::detail` says which.
enum class FrameFault : std::uint8_t {
  None,
  Oversized,        // longer than zstd makes for the content (ZSTD_COMPRESSBOUND)
  Truncated,        // ends inside its frame header or its blocks
  Corrupt,          // see above
  UndeclaredSize,   // the frame header does not declare its content size
  ContentTooLarge,  // declares more content than expected: a decompression bomb
  ContentTooSmall,  // declares less content than expected
};

// The outcome of a check: the first fault found, or None.
struct FrameCheck {
  FrameFault fault = FrameFault::None;
  std::string detail;  // the sizes or the field at fault, for logs; empty when fine
  bool ok() const { return fault == FrameFault::None; }
};

// Whether `frame` may be a zstd frame of at most `maxContent` octets of content: no longer than
// zstd's bound for that content, at least a frame header's first field long (magic number and
// frame descriptor), and starting with the magic number. Cheap: looks at five octets.
FrameCheck checkFrameEnvelope(std::span<const std::uint8_t> frame, std::size_t maxContent);

// The envelope for exactly `content` octets, then the frame header (complete, no reserved bit,
// no dictionary, a content checksum, which lets the decompression refuse a flipped bit in a
// literal, and a declared content size of exactly `content`) and the blocks' extent (the frame
// ends where the payload does). What is left for decompression is the blocks' contents and the
// checksum.
FrameCheck checkFrame(std::span<const std::uint8_t> frame, std::size_t content);

// The fault a zstd error code of a decompression stands for: Truncated when the input ended
// early, Corrupt otherwise; the detail is zstd's name of the error.
FrameCheck zstdErrorFault(std::size_t code);

// Writes the frames checkFrame accepts: a content checksum (a flipped bit is refused), the
// declared content size (an oversized frame is refused before it is decompressed), no dictionary
// id. Keeps its context, allocated once.
class ZstdCompressor {
 public:
  explicit ZstdCompressor(int level);
  ~ZstdCompressor();
  ZstdCompressor(const ZstdCompressor&) = delete;
  ZstdCompressor& operator=(const ZstdCompressor&) = delete;
  // `content` as one frame into `frame` (resized to the frame).
  void compress(std::span<const std::uint8_t> content, std::vector<std::uint8_t>& frame);
  int level() const { return level_; }

 private:
  int level_;
  ZSTD_CCtx_s* context_;
};

// Decompresses frames of exactly a known content size after checkFrame, into a buffer of that
// size: nothing a peer sends can make it allocate more than the caller expects.
class ZstdDecompressor {
 public:
  ZstdDecompressor();
  ~ZstdDecompressor();
  ZstdDecompressor(const ZstdDecompressor&) = delete;
  ZstdDecompressor& operator=(const ZstdDecompressor&) = delete;
  // `frame` into `content` (resized to `size` octets); the fault when it is not a frame of
  // exactly `size` octets of content.
  FrameCheck decompress(std::span<const std::uint8_t> frame, std::size_t size,
                        std::vector<std::uint8_t>& content);

 private:
  ZSTD_DCtx_s* context_;
};

}  // namespace team
