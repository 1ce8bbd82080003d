// The team share (thesis 8.1: robots "exchange their maps among each other via wireless"): the
// message a robot sends its teammates, its encoder (down-sampling, quantisation, zstd) and its
// decoder, which refuses anything malformed, foreign or stale with a reason and a counter.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "grid/frames.hpp"
#include "grid/grid_map.hpp"
#include "grid/mapping_parameters.hpp"
#include "grid/percepts.hpp"
#include "team/grid_sampling.hpp"
#include "team/quantisation.hpp"
#include "team/team_parameters.hpp"
#include "team/zstd_frame.hpp"

namespace team {

// Layout version of the share; idl/team_share.idl's TEAM_SHARE_VERSION. 2: the sender's ball.
inline constexpr std::uint16_t kShareVersion = 2;

// The sender's own ball model in a share, field for field gridgaze::SharedBall (single precision:
// 36 octets a share). validity 0 means the sender knows no ball; the other fields are then zero.
struct ShareBall {
  float validity = 0.0F;              // [0, 1], as grid::BallModel's
  float age = 0.0F;                   // s, share source time minus the estimate's time, ≥ 0
  std::array<float, 2> position{};    // m, world frame
  std::array<float, 2> velocity{};    // m/s, world frame
  std::array<float, 3> covariance{};  // m², the position's xx, xy, yy

  bool known() const { return validity > 0.0F; }
  // The sender's ball model at the share's `sourceTime`, rounded to single precision. A model
  // with non-finite numbers, or one stamped after `sourceTime`, travels as no ball.
  static ShareBall from(const grid::BallModel& ball, double sourceTime);
  // Back to a ball model (time = sourceTime − age).
  grid::BallModel model(double sourceTime) const;
  bool operator==(const ShareBall&) const = default;
};

// The fastest ball a share may carry (m/s): a KidSize kick reaches about 5 m/s; anything
// beyond 20 m/s is a broken filter, and predicted for a second it would leave the field.
inline constexpr double kMaxShareBallSpeed = 20.0;

// Why a share's ball is malformed (a non-finite number, validity off [0, 1], a negative age, a
// covariance that is not positive definite, a speed above kMaxShareBallSpeed), or empty when it
// is well-formed. Shared by the decoder and the DDS validation.
std::string ballFault(const ShareBall& ball);

// One share, field for field the DDS type gridgaze::TeamShare (idl/team_share.idl), so that the
// service converts 1:1. `encoding` is kept as the raw number so that a sample with an encoding
// this build does not know can be carried to the decoder and refused there.
struct TeamShare {
  std::uint16_t version = kShareVersion;
  std::uint16_t team = 0;
  std::uint16_t robot = 0;
  std::uint32_t sequenceNumber = 0;      // per sender, counts shares
  double sourceTime = 0.0;               // s, time of the newest data in the grid
  grid::Pose2 pose;                      // sender's worldTrobot when the grid was built
  double localizationReliability = 0.0;  // [0, 1]
  std::uint32_t width = 0;               // cells of the shared (down-sampled) grid
  std::uint32_t height = 0;
  double resolution = 0.0;  // m per share cell
  grid::Pose2 origin;       // worldTmap of the shared grid
  std::uint32_t encoding = static_cast<std::uint32_t>(ShareEncoding::Levels11Zstd);
  ShareBall ball;                     // the sender's own ball
  std::vector<std::uint8_t> payload;  // one zstd frame

  // Size of the DDS sample on the wire in XCDR1 (4 octets of encapsulation, the fixed fields
  // with their alignment: 104 octets, the ball's 36, then the payload): what the bandwidth
  // budget counts.
  std::size_t wireSize() const { return kWireOverhead + payload.size(); }
  static constexpr std::size_t kWireOverhead = 144;
};

// Who sends a share, and the state it was built under.
struct ShareSender {
  std::uint16_t team = 0;
  std::uint16_t robot = 0;
  double sourceTime = 0.0;
  grid::Pose2 pose;
  double localizationReliability = 1.0;
  // The sender's own ball model (not a team ball), when it has one.
  std::optional<grid::BallModel> ball;
};

// Why a share was not used. The first group is the decoder's, the second the fusion's.
enum class RejectReason : std::uint8_t {
  None,
  UnsupportedVersion,   // version is not kShareVersion
  ForeignTeam,          // another team's share
  OwnShare,             // this robot's own share coming back
  InvalidHeader,        // robot 0, non-finite time, pose or origin, reliability off [0, 1],
                        // sender pose off the receiver's carpet (kSenderOffCarpetMargin)
  InvalidBall,          // the sender's ball is malformed (ballFault) or off the carpet
  FromFuture,           // in the receiver's clock, stamped later than now + share-max-clock-skew
  TooOld,               // in the receiver's clock, older than max-teammodel-age
  ClockOffset,          // the sender's clock is off the receiver's by more than
                        // share-max-clock-offset (ClockOffsets)
  UnsupportedEncoding,  // an encoding this build does not know
  BadDimensions,        // zero or too many cells, or not the receiver's carpet
  OversizedFrame,       // payload larger than zstd makes for the declared grid
  TruncatedFrame,       // payload ends inside its zstd frame
  CorruptFrame,         // no zstd frame, bad checksum, trailing data, undecodable
  UndeclaredSize,       // the frame does not declare its content size
  DecompressionBomb,    // the frame declares more content than the grid has cells
  SizeMismatch,         // the frame declares less content than the grid has cells
  InvalidCell,          // a decompressed octet that is no level of the encoding
  OutOfOrder,           // not newer than the last share fused from that teammate
  TeammateNotAlive,     // the teammate's liveliness is lost (until regained)
  UnreliableSender,     // sender's localization below share-min-reliability: grid not fused
  Count_
};
inline constexpr std::size_t kRejectReasonCount = static_cast<std::size_t>(RejectReason::Count_);
// Stable snake_case keys for ServiceStatus.rejections (as services/dds/convert.hpp's).
const char* toString(RejectReason reason);

// Totals since start, by reason.
class RejectCounters {
 public:
  void count(RejectReason reason) { ++counts_[static_cast<std::size_t>(reason)]; }
  std::uint64_t operator[](RejectReason reason) const {
    return counts_[static_cast<std::size_t>(reason)];
  }
  std::uint64_t accepted() const { return (*this)[RejectReason::None]; }
  std::uint64_t rejected() const;

 private:
  std::array<std::uint64_t, kRejectReasonCount> counts_{};
};

// Encodes grids into shares. Keeps its zstd context (allocated once) and counts the sequence.
// Defaults: team.yaml's (share-fine-quantisation off: eleven levels; share-zstd-level).
class ShareEncoder {
 public:
  explicit ShareEncoder(ShareEncoding encoding = ShareEncoding::Levels11Zstd,
                        int zstdLevel = TeamParameters{}.shareZstdLevel);

  // Down-samples `map` (the sender's ObstacleGridMap: its own percepts only, never the
  // OccupancyGridMap, which holds the teammates' shares and would echo them back) by `factor`,
  // quantises and compresses it.
  template <grid::GridCell Cell>
  TeamShare encode(const grid::GridMap<Cell>& map, int factor, const ShareSender& sender) {
    return encodeGrid(downsample(map, factor), sender);
  }
  // Quantises and compresses an already down-sampled grid.
  TeamShare encodeGrid(const ValueGrid& grid, const ShareSender& sender);

  const Quantiser& quantiser() const { return quantiser_; }
  std::uint32_t nextSequenceNumber() const { return sequence_; }

 private:
  Quantiser quantiser_;
  ZstdCompressor zstd_;
  std::vector<std::uint8_t> codes_;
  std::uint32_t sequence_ = 0;
};

// How far (m) a sender's pose may lie outside the receiver's carpet before the share is refused
// as InvalidHeader (localization noise at the carpet's edge stays well inside it).
inline constexpr double kSenderOffCarpetMargin = 1.0;

// What the receiver checks a share against.
struct DecodeContext {
  std::uint16_t team = 0;   // own team: other teams' shares are refused
  std::uint16_t robot = 0;  // own robot id: own shares are refused
  double now = 0.0;         // s, receiver's clock
  // s: the share's time in the receiver's clock is source_time + clockOffset (the sender's
  // offset as ClockOffsets estimates it; 0: one clock). Age = now − (source_time + clockOffset).
  double clockOffset = 0.0;
  double maxAge = grid::MappingParameters{}.maxTeammodelAge;  // max-teammodel-age (s)
  double maxClockSkew = TeamParameters{}.shareMaxClockSkew;   // share-max-clock-skew (s)
  // The receiver's map: a share must cover the same carpet (same origin and heading, extent
  // within one share cell) at a resolution no finer than this map's.
  const grid::GridMapBase* receiver = nullptr;
};

// A share that passed every check: its header and its grid at the share's resolution.
struct DecodedShare {
  TeamShare header;  // payload left empty
  ValueGrid grid;
};

// The outcome of decoding: the share when accepted, the reason and a detail when refused.
struct DecodeResult {
  RejectReason reason = RejectReason::None;
  std::string detail;  // names the field and the values, for logs
  std::optional<DecodedShare> share;
  bool ok() const { return reason == RejectReason::None; }
};

// Decodes shares. Keeps its zstd context and a scratch buffer; counts every outcome. A refused
// share yields no grid at all, so nothing downstream can see a part of it.
class ShareDecoder {
 public:
  // Hard limits independent of the receiver: no share has more cells than this (a 7.4 m ×
  // 5.4 m carpet at 1 cm has 399 600) or cells coarser than `maxResolution`.
  struct Limits {
    std::uint32_t maxCells = 1U << 20;
    double maxResolution = 2.0;  // m
  };
  ShareDecoder();
  explicit ShareDecoder(const Limits& limits);

  DecodeResult decode(const TeamShare& share, const DecodeContext& context);
  // The checks that need no decompression (header, time, geometry, frame header); not counted.
  DecodeResult check(const TeamShare& share, const DecodeContext& context) const;

  const RejectCounters& counters() const { return counters_; }

 private:
  DecodeResult refuse(RejectReason reason, std::string detail);

  Limits limits_;
  ZstdDecompressor zstd_;
  std::vector<std::uint8_t> scratch_;
  RejectCounters counters_;
};

}  // namespace team
