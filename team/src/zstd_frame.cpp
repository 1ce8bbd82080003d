#include "team/zstd_frame.hpp"

#include <zstd.h>
#include <zstd_errors.h>

#include <cstring>
#include <stdexcept>

namespace team {
namespace {

// The magic number and the frame header descriptor: what the envelope reads.
constexpr std::size_t kEnvelopeSize = 5;

FrameCheck fault(FrameFault f, std::string detail) {
  return {f, std::move(detail)};
}

// What the frame header (RFC 8878, 3.1.1.1) says about itself. Parsed here, before zstd sees the
// frame, for two things zstd's stable API does not tell apart: a frame cut inside its header
// (truncated) and a frame without a content checksum (which we refuse: without it a flipped bit
// in a literal decodes into a wrong but valid-looking cell).
struct FrameHeader {
  std::size_t size = 0;  // octets including the magic number
  bool checksum = false;
  bool reservedBitSet = false;
  bool dictionary = false;
};

FrameHeader parseFrameHeader(const std::uint8_t* frame) {
  const std::uint8_t descriptor = frame[4];
  const unsigned contentSizeFlag = descriptor >> 6U;
  const bool singleSegment = ((descriptor >> 5U) & 1U) != 0;
  const unsigned dictionaryFlag = descriptor & 3U;
  static constexpr std::size_t kDictionarySize[4] = {0, 1, 2, 4};
  static constexpr std::size_t kContentSize[4] = {0, 2, 4, 8};
  FrameHeader header;
  header.size = 4 + 1 + (singleSegment ? 0 : 1) + kDictionarySize[dictionaryFlag] +
                (contentSizeFlag == 0 && singleSegment ? 1 : kContentSize[contentSizeFlag]);
  header.checksum = ((descriptor >> 2U) & 1U) != 0;
  header.reservedBitSet = ((descriptor >> 3U) & 1U) != 0;
  header.dictionary = dictionaryFlag != 0;
  return header;
}

FrameCheck checkHeader(std::span<const std::uint8_t> frame) {
  const FrameHeader header = parseFrameHeader(frame.data());
  if (frame.size() < header.size) {
    return fault(FrameFault::Truncated, "frame header of " + std::to_string(header.size) +
                                            " octets in " + std::to_string(frame.size()));
  }
  if (header.reservedBitSet || header.dictionary) {
    return fault(FrameFault::Corrupt, "reserved bit or dictionary in the frame header");
  }
  if (!header.checksum) {
    return fault(FrameFault::Corrupt, "frame without content checksum");
  }
  return {};
}

FrameCheck checkDeclaredContent(std::span<const std::uint8_t> frame, std::size_t content) {
  const unsigned long long declared = ZSTD_getFrameContentSize(frame.data(), frame.size());
  if (declared == ZSTD_CONTENTSIZE_ERROR) {
    return fault(FrameFault::Corrupt, "unreadable frame header");
  }
  if (declared == ZSTD_CONTENTSIZE_UNKNOWN) {
    return fault(FrameFault::UndeclaredSize, "the frame does not declare its content size");
  }
  if (declared != content) {
    return fault(declared > content ? FrameFault::ContentTooLarge : FrameFault::ContentTooSmall,
                 "frame declares " + std::to_string(declared) + " octets of content, " +
                     std::to_string(content) + " expected");
  }
  return {};
}

}  // namespace

FrameCheck checkFrameEnvelope(std::span<const std::uint8_t> frame, std::size_t maxContent) {
  const std::size_t length = frame.size();
  // Before anything is read or allocated for it: an oversized frame is refused on its length.
  if (length > ZSTD_COMPRESSBOUND(maxContent)) {
    return fault(FrameFault::Oversized, std::to_string(length) +
                                            " octets exceed zstd's bound for " +
                                            std::to_string(maxContent) + " octets of content");
  }
  if (length < kEnvelopeSize) {
    return fault(FrameFault::Truncated,
                 std::to_string(length) + " octets are too short for a zstd frame header");
  }
  std::uint32_t magic = 0;
  std::memcpy(&magic, frame.data(), sizeof magic);
  if (magic != ZSTD_MAGICNUMBER) {
    return fault(FrameFault::Corrupt, "no zstd magic number");
  }
  return {};
}

FrameCheck checkFrame(std::span<const std::uint8_t> frame, std::size_t content) {
  if (FrameCheck envelope = checkFrameEnvelope(frame, content); !envelope.ok()) {
    return envelope;
  }
  if (FrameCheck header = checkHeader(frame); !header.ok()) {
    return header;
  }
  if (FrameCheck declared = checkDeclaredContent(frame, content); !declared.ok()) {
    return declared;
  }
  const std::size_t frameSize = ZSTD_findFrameCompressedSize(frame.data(), frame.size());
  if (ZSTD_isError(frameSize) != 0U) {
    return zstdErrorFault(frameSize);
  }
  if (frameSize != frame.size()) {
    return fault(FrameFault::Corrupt,
                 std::to_string(frame.size() - frameSize) + " octets after the zstd frame");
  }
  return {};
}

FrameCheck zstdErrorFault(std::size_t code) {
  return fault(ZSTD_getErrorCode(code) == ZSTD_error_srcSize_wrong ? FrameFault::Truncated
                                                                   : FrameFault::Corrupt,
               ZSTD_getErrorName(code));
}

ZstdCompressor::ZstdCompressor(int level) : level_(level), context_(ZSTD_createCCtx()) {
  if (context_ == nullptr) {
    throw std::runtime_error("zstd: cannot create a compression context");
  }
  // ZSTD_compressCCtx would ignore these (it mirrors ZSTD_compress), hence ZSTD_compress2 with
  // sticky parameters.
  const std::size_t errors[] = {ZSTD_CCtx_setParameter(context_, ZSTD_c_compressionLevel, level_),
                                ZSTD_CCtx_setParameter(context_, ZSTD_c_checksumFlag, 1),
                                ZSTD_CCtx_setParameter(context_, ZSTD_c_contentSizeFlag, 1),
                                ZSTD_CCtx_setParameter(context_, ZSTD_c_dictIDFlag, 0)};
  for (const std::size_t e : errors) {
    if (ZSTD_isError(e) != 0U) {
      ZSTD_freeCCtx(context_);
      throw std::invalid_argument(std::string("zstd: ") + ZSTD_getErrorName(e));
    }
  }
}

ZstdCompressor::~ZstdCompressor() {
  ZSTD_freeCCtx(context_);
}

void ZstdCompressor::compress(std::span<const std::uint8_t> content,
                              std::vector<std::uint8_t>& frame) {
  frame.resize(ZSTD_compressBound(content.size()));
  const std::size_t written =
      ZSTD_compress2(context_, frame.data(), frame.size(), content.data(), content.size());
  if (ZSTD_isError(written) != 0U) {
    throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(written));
  }
  frame.resize(written);
}

ZstdDecompressor::ZstdDecompressor() : context_(ZSTD_createDCtx()) {
  if (context_ == nullptr) {
    throw std::runtime_error("zstd: cannot create a decompression context");
  }
  // Single-shot decompression writes into our buffer and needs no window of its own; the limit
  // also stops any streaming use from allocating for a frame that claims a huge window.
  ZSTD_DCtx_setParameter(context_, ZSTD_d_windowLogMax, 20);
}

ZstdDecompressor::~ZstdDecompressor() {
  ZSTD_freeDCtx(context_);
}

FrameCheck ZstdDecompressor::decompress(std::span<const std::uint8_t> frame, std::size_t size,
                                        std::vector<std::uint8_t>& content) {
  if (FrameCheck checked = checkFrame(frame, size); !checked.ok()) {
    return checked;
  }
  content.resize(size);
  const std::size_t written =
      ZSTD_decompressDCtx(context_, content.data(), size, frame.data(), frame.size());
  if (ZSTD_isError(written) != 0U) {
    return zstdErrorFault(written);
  }
  if (written != size) {
    return fault(FrameFault::Corrupt, std::to_string(written) + " octets decoded, " +
                                          std::to_string(size) + " declared");
  }
  return {};
}

}  // namespace team
