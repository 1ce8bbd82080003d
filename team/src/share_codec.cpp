#include "team/share_codec.hpp"

#include <zstd.h>
#include <zstd_errors.h>

#include <cmath>
#include <cstring>
#include <numeric>
#include <stdexcept>

namespace team {
namespace {

DecodeResult result(RejectReason reason, std::string detail) {
  return {reason, std::move(detail), std::nullopt};
}

// The share without its payload.
TeamShare headerOf(const TeamShare& s) {
  TeamShare h;
  h.version = s.version;
  h.team = s.team;
  h.robot = s.robot;
  h.sequenceNumber = s.sequenceNumber;
  h.sourceTime = s.sourceTime;
  h.pose = s.pose;
  h.localizationReliability = s.localizationReliability;
  h.width = s.width;
  h.height = s.height;
  h.resolution = s.resolution;
  h.origin = s.origin;
  h.encoding = s.encoding;
  return h;
}

bool finitePose(const grid::Pose2& p) {
  return p.isFinite();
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

RejectReason zstdReason(std::size_t code) {
  return ZSTD_getErrorCode(code) == ZSTD_error_srcSize_wrong ? RejectReason::TruncatedFrame
                                                             : RejectReason::CorruptFrame;
}

}  // namespace

const char* toString(RejectReason reason) {
  switch (reason) {
    case RejectReason::None:
      return "accepted";
    case RejectReason::UnsupportedVersion:
      return "unsupported_version";
    case RejectReason::ForeignTeam:
      return "foreign_team";
    case RejectReason::OwnShare:
      return "own_share";
    case RejectReason::InvalidHeader:
      return "invalid_header";
    case RejectReason::FromFuture:
      return "from_future";
    case RejectReason::TooOld:
      return "too_old";
    case RejectReason::UnsupportedEncoding:
      return "unsupported_encoding";
    case RejectReason::BadDimensions:
      return "bad_dimensions";
    case RejectReason::OversizedFrame:
      return "oversized_frame";
    case RejectReason::TruncatedFrame:
      return "truncated_frame";
    case RejectReason::CorruptFrame:
      return "bad_zstd_frame";
    case RejectReason::UndeclaredSize:
      return "undeclared_size";
    case RejectReason::DecompressionBomb:
      return "decompression_bomb";
    case RejectReason::SizeMismatch:
      return "data_size_mismatch";
    case RejectReason::InvalidCell:
      return "invalid_cell_code";
    case RejectReason::OutOfOrder:
      return "out_of_order";
    case RejectReason::TeammateNotAlive:
      return "teammate_not_alive";
    case RejectReason::UnreliableSender:
      return "unreliable_sender";
    case RejectReason::Count_:
      break;
  }
  return "unknown";
}

std::uint64_t RejectCounters::rejected() const {
  return std::accumulate(counts_.begin() + 1, counts_.end(), std::uint64_t{0});
}

// --- Encoder --------------------------------------------------------------------------------

ShareEncoder::ShareEncoder(ShareEncoding encoding, int zstdLevel)
    : quantiser_(encoding), level_(zstdLevel), context_(ZSTD_createCCtx()) {
  if (context_ == nullptr) {
    throw std::runtime_error("ShareEncoder: cannot create a zstd context");
  }
  // ZSTD_compressCCtx would ignore these (it mirrors ZSTD_compress), hence ZSTD_compress2 with
  // sticky parameters: the checksum lets the receiver refuse corrupt frames, the content size
  // lets it refuse oversized ones before decompressing, no dictionary id saves octets.
  const std::size_t errors[] = {ZSTD_CCtx_setParameter(context_, ZSTD_c_compressionLevel, level_),
                                ZSTD_CCtx_setParameter(context_, ZSTD_c_checksumFlag, 1),
                                ZSTD_CCtx_setParameter(context_, ZSTD_c_contentSizeFlag, 1),
                                ZSTD_CCtx_setParameter(context_, ZSTD_c_dictIDFlag, 0)};
  for (const std::size_t e : errors) {
    if (ZSTD_isError(e) != 0U) {
      ZSTD_freeCCtx(context_);
      throw std::invalid_argument(std::string("ShareEncoder: zstd: ") + ZSTD_getErrorName(e));
    }
  }
}

ShareEncoder::~ShareEncoder() {
  ZSTD_freeCCtx(context_);
}

TeamShare ShareEncoder::encodeGrid(const ValueGrid& grid, const ShareSender& sender) {
  const auto cells = grid.cells();
  codes_.resize(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    codes_[i] = quantiser_.encode(cells[i].getValue());
  }
  TeamShare share;
  share.version = kShareVersion;
  share.team = sender.team;
  share.robot = sender.robot;
  share.sequenceNumber = sequence_++;
  share.sourceTime = sender.sourceTime;
  share.pose = sender.pose;
  share.localizationReliability = sender.localizationReliability;
  share.width = static_cast<std::uint32_t>(grid.sizeX());
  share.height = static_cast<std::uint32_t>(grid.sizeY());
  share.resolution = grid.resolution();
  share.origin = grid::Pose2::fromTransform(grid.worldTmap());
  share.encoding = static_cast<std::uint32_t>(quantiser_.encoding());
  share.payload.resize(ZSTD_compressBound(codes_.size()));
  const std::size_t written = ZSTD_compress2(context_, share.payload.data(), share.payload.size(),
                                             codes_.data(), codes_.size());
  if (ZSTD_isError(written) != 0U) {
    throw std::runtime_error(std::string("ShareEncoder: zstd: ") + ZSTD_getErrorName(written));
  }
  share.payload.resize(written);
  return share;
}

// --- Decoder --------------------------------------------------------------------------------

ShareDecoder::ShareDecoder() : ShareDecoder(Limits{}) {}

ShareDecoder::ShareDecoder(const Limits& limits) : limits_(limits), context_(ZSTD_createDCtx()) {
  if (context_ == nullptr) {
    throw std::runtime_error("ShareDecoder: cannot create a zstd context");
  }
  // Single-shot decompression writes into our buffer and needs no window of its own; the limit
  // also stops any streaming use from allocating for a frame that claims a huge window.
  ZSTD_DCtx_setParameter(context_, ZSTD_d_windowLogMax, 20);
}

ShareDecoder::~ShareDecoder() {
  ZSTD_freeDCtx(context_);
}

DecodeResult ShareDecoder::refuse(RejectReason reason, std::string detail) {
  counters_.count(reason);
  return result(reason, std::move(detail));
}

DecodeResult ShareDecoder::check(const TeamShare& s, const DecodeContext& c) const {
  using R = RejectReason;
  if (s.version != kShareVersion) {
    return result(R::UnsupportedVersion, "version " + std::to_string(s.version) +
                                             ", this build reads " + std::to_string(kShareVersion));
  }
  if (s.team != c.team) {
    return result(R::ForeignTeam, "team " + std::to_string(s.team) + ", this robot plays in team " +
                                      std::to_string(c.team));
  }
  if (s.robot == c.robot) {
    return result(R::OwnShare, "robot " + std::to_string(s.robot) + " is this robot");
  }
  if (s.robot == 0) {
    return result(R::InvalidHeader, "robot id 0");
  }
  if (!std::isfinite(s.sourceTime) || !finitePose(s.pose) || !finitePose(s.origin) ||
      !std::isfinite(s.resolution)) {
    return result(R::InvalidHeader, "non-finite source_time, pose, origin or resolution");
  }
  if (!(s.localizationReliability >= 0.0 && s.localizationReliability <= 1.0)) {
    return result(R::InvalidHeader, "localization_reliability " +
                                        std::to_string(s.localizationReliability) +
                                        " outside [0, 1]");
  }
  if (s.sourceTime > c.now + c.maxClockSkew) {
    return result(R::FromFuture, "source_time " + std::to_string(s.sourceTime) + " s, now is " +
                                     std::to_string(c.now) + " s");
  }
  if (c.now - s.sourceTime > c.maxAge) {
    return result(R::TooOld, std::to_string(c.now - s.sourceTime) + " s old, max-teammodel-age " +
                                 std::to_string(c.maxAge) + " s");
  }
  if (!isKnownEncoding(s.encoding)) {
    return result(R::UnsupportedEncoding, "encoding " + std::to_string(s.encoding));
  }
  const std::uint64_t cells = std::uint64_t{s.width} * s.height;
  // Text for the refusals only, so that an accepted share formats nothing.
  const auto size = [&s] {
    return std::to_string(s.width) + " x " + std::to_string(s.height) + " cells of " +
           std::to_string(s.resolution) + " m";
  };
  if (s.width == 0 || s.height == 0 || cells > limits_.maxCells || !(s.resolution > 0.0) ||
      s.resolution > limits_.maxResolution) {
    return result(R::BadDimensions, size());
  }
  if (c.receiver != nullptr) {
    const grid::GridMapBase& r = *c.receiver;
    const grid::Pose2 expected = grid::Pose2::fromTransform(r.worldTmap());
    // The share must lie on the receiver's carpet: same corner (1 mm) and heading, an extent
    // that differs by less than one share cell (the last cell covers a partial block), and no
    // finer resolution (up-sampling a finer grid would drop obstacles between its samples).
    const bool sameOrigin = std::hypot(s.origin.x - expected.x, s.origin.y - expected.y) <= 1e-3 &&
                            std::abs(grid::normalizeAngle(s.origin.theta - expected.theta)) <= 1e-6;
    const bool sameExtent =
        std::abs(s.width * s.resolution - r.sizeX() * r.resolution()) < s.resolution &&
        std::abs(s.height * s.resolution - r.sizeY() * r.resolution()) < s.resolution;
    if (!sameOrigin || !sameExtent || s.resolution < r.resolution() * (1.0 - 1e-9)) {
      return result(R::BadDimensions,
                    size() + " at (" + std::to_string(s.origin.x) + ", " +
                        std::to_string(s.origin.y) + ") does not cover this robot's map of " +
                        std::to_string(r.sizeX()) + " x " + std::to_string(r.sizeY()) +
                        " cells of " + std::to_string(r.resolution()) + " m");
    }
    // The sender stands on the carpet (a robot off it by more than a metre is a broken pose):
    // a pose far away would be drawn as the teammate's object into the map.
    const Eigen::Vector2d m = r.worldToMapCells({s.pose.x, s.pose.y}) * r.resolution();
    const double margin = kSenderOffCarpetMargin;
    if (!(m.x() >= -margin && m.y() >= -margin && m.x() <= r.sizeX() * r.resolution() + margin &&
          m.y() <= r.sizeY() * r.resolution() + margin)) {
      return result(R::InvalidHeader, "sender pose (" + std::to_string(s.pose.x) + ", " +
                                          std::to_string(s.pose.y) +
                                          ") m is off this robot's carpet");
    }
  }
  const std::size_t length = s.payload.size();
  if (length > ZSTD_compressBound(static_cast<std::size_t>(cells))) {
    return result(R::OversizedFrame,
                  std::to_string(length) + " octets for " + std::to_string(cells) + " cells");
  }
  if (length < 5) {
    return result(R::TruncatedFrame, std::to_string(length) + " octets");
  }
  std::uint32_t magic = 0;
  std::memcpy(&magic, s.payload.data(), sizeof magic);
  if (magic != ZSTD_MAGICNUMBER) {
    return result(R::CorruptFrame, "no zstd magic number");
  }
  const FrameHeader header = parseFrameHeader(s.payload.data());
  if (length < header.size) {
    return result(R::TruncatedFrame, "frame header of " + std::to_string(header.size) +
                                         " octets in " + std::to_string(length));
  }
  if (header.reservedBitSet || header.dictionary) {
    return result(R::CorruptFrame, "reserved bit or dictionary in the frame header");
  }
  if (!header.checksum) {
    return result(R::CorruptFrame, "frame without content checksum");
  }
  const unsigned long long declared = ZSTD_getFrameContentSize(s.payload.data(), length);
  if (declared == ZSTD_CONTENTSIZE_ERROR) {
    return result(R::CorruptFrame, "unreadable frame header");
  }
  if (declared == ZSTD_CONTENTSIZE_UNKNOWN) {
    return result(R::UndeclaredSize, "the frame does not declare its content size");
  }
  if (declared > cells) {
    return result(R::DecompressionBomb, "frame declares " + std::to_string(declared) +
                                            " octets for " + std::to_string(cells) + " cells");
  }
  if (declared < cells) {
    return result(R::SizeMismatch, "frame declares " + std::to_string(declared) + " octets for " +
                                       std::to_string(cells) + " cells");
  }
  const std::size_t frameSize = ZSTD_findFrameCompressedSize(s.payload.data(), length);
  if (ZSTD_isError(frameSize) != 0U) {
    return result(zstdReason(frameSize), ZSTD_getErrorName(frameSize));
  }
  if (frameSize != length) {
    return result(R::CorruptFrame,
                  std::to_string(length - frameSize) + " octets after the zstd frame");
  }
  return {};
}

DecodeResult ShareDecoder::decode(const TeamShare& s, const DecodeContext& c) {
  if (DecodeResult checked = check(s, c); !checked.ok()) {
    counters_.count(checked.reason);
    return checked;
  }
  const std::size_t cells = std::size_t{s.width} * s.height;
  scratch_.resize(cells);
  const std::size_t written =
      ZSTD_decompressDCtx(context_, scratch_.data(), cells, s.payload.data(), s.payload.size());
  if (ZSTD_isError(written) != 0U) {
    return refuse(zstdReason(written), ZSTD_getErrorName(written));
  }
  if (written != cells) {
    return refuse(RejectReason::CorruptFrame, std::to_string(written) + " octets decoded for " +
                                                  std::to_string(cells) + " cells");
  }
  const Quantiser quantiser(static_cast<ShareEncoding>(s.encoding));
  for (std::size_t i = 0; i < cells; ++i) {
    if (!quantiser.valid(scratch_[i])) {
      return refuse(RejectReason::InvalidCell,
                    "cell " + std::to_string(i) + " has code " + std::to_string(scratch_[i]));
    }
  }
  const grid::GridMapBase geometry(static_cast<int>(s.width), static_cast<int>(s.height),
                                   s.resolution, s.origin.transform().inverse());
  ValueGrid grid(geometry, grid::WrapperCell<float>(grid::kUnknown));
  const auto table = quantiser.table();
  auto target = grid.cells();
  for (std::size_t i = 0; i < cells; ++i) {
    target[i].setValue(table[scratch_[i]]);
  }
  counters_.count(RejectReason::None);
  return {RejectReason::None, {}, DecodedShare{headerOf(s), std::move(grid)}};
}

}  // namespace team
