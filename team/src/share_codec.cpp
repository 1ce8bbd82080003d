#include "team/share_codec.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <utility>

#include "team/zstd_frame.hpp"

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
  h.ball = s.ball;
  return h;
}

bool finitePose(const grid::Pose2& p) {
  return p.isFinite();
}

RejectReason reasonOf(FrameFault fault) {
  switch (fault) {
    case FrameFault::None:
      return RejectReason::None;
    case FrameFault::Oversized:
      return RejectReason::OversizedFrame;
    case FrameFault::Truncated:
      return RejectReason::TruncatedFrame;
    case FrameFault::Corrupt:
      return RejectReason::CorruptFrame;
    case FrameFault::UndeclaredSize:
      return RejectReason::UndeclaredSize;
    case FrameFault::ContentTooLarge:
      return RejectReason::DecompressionBomb;
    case FrameFault::ContentTooSmall:
      return RejectReason::SizeMismatch;
  }
  return RejectReason::CorruptFrame;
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
    case RejectReason::InvalidBall:
      return "invalid_ball";
    case RejectReason::FromFuture:
      return "from_future";
    case RejectReason::TooOld:
      return "too_old";
    case RejectReason::ClockOffset:
      return "clock_offset";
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

// --- The sender's ball --------------------------------------------------------------------

ShareBall ShareBall::from(const grid::BallModel& ball, double sourceTime) {
  const double age = sourceTime - ball.time;
  const Eigen::Matrix2d& c = ball.covariance;
  if (!(ball.validity > 0.0) || !std::isfinite(age) || !(age >= 0.0) ||
      !ball.position.allFinite() || !ball.velocity.allFinite() || !c.allFinite()) {
    return {};
  }
  ShareBall b;
  b.validity = static_cast<float>(std::min(ball.validity, 1.0));
  b.age = static_cast<float>(age);
  b.position = {static_cast<float>(ball.position.x()), static_cast<float>(ball.position.y())};
  b.velocity = {static_cast<float>(ball.velocity.x()), static_cast<float>(ball.velocity.y())};
  // The symmetric part: a filter's rounding may leave xy and yx a few ulps apart.
  b.covariance = {static_cast<float>(c(0, 0)), static_cast<float>(0.5 * (c(0, 1) + c(1, 0))),
                  static_cast<float>(c(1, 1))};
  return b;
}

grid::BallModel ShareBall::model(double sourceTime) const {
  grid::BallModel m;
  m.time = sourceTime - age;
  m.position = {position[0], position[1]};
  m.velocity = {velocity[0], velocity[1]};
  m.covariance << covariance[0], covariance[1], covariance[1], covariance[2];
  m.validity = validity;
  return m;
}

std::string ballFault(const ShareBall& b) {
  const float numbers[] = {b.validity,      b.age,           b.position[0],
                           b.position[1],   b.velocity[0],   b.velocity[1],
                           b.covariance[0], b.covariance[1], b.covariance[2]};
  for (const float v : numbers) {
    if (!std::isfinite(v)) {
      return "ball has a non-finite number";
    }
  }
  if (!(b.validity >= 0.0F && b.validity <= 1.0F)) {
    return "ball validity " + std::to_string(b.validity) + " outside [0, 1]";
  }
  if (!b.known()) {
    return {};  // no ball: nothing else is read
  }
  if (b.age < 0.0F) {
    return "ball age " + std::to_string(b.age) + " s is negative";
  }
  // Positive definite: both variances positive and a positive determinant (in double, so that
  // a tiny float determinant does not underflow).
  const double xx = b.covariance[0];
  const double xy = b.covariance[1];
  const double yy = b.covariance[2];
  if (!(xx > 0.0 && yy > 0.0 && xx * yy - xy * xy > 0.0)) {
    return "ball covariance (" + std::to_string(xx) + ", " + std::to_string(xy) + ", " +
           std::to_string(yy) + ") m² is not positive definite";
  }
  if (std::hypot(double{b.velocity[0]}, double{b.velocity[1]}) > kMaxShareBallSpeed) {
    return "ball speed above " + std::to_string(kMaxShareBallSpeed) + " m/s";
  }
  return {};
}

std::uint64_t RejectCounters::rejected() const {
  return std::accumulate(counts_.begin() + 1, counts_.end(), std::uint64_t{0});
}

// --- Encoder --------------------------------------------------------------------------------

ShareEncoder::ShareEncoder(ShareEncoding encoding, int zstdLevel)
    : quantiser_(encoding), zstd_(zstdLevel) {}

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
  if (sender.ball) {
    share.ball = ShareBall::from(*sender.ball, sender.sourceTime);
  }
  zstd_.compress(codes_, share.payload);
  return share;
}

// --- Decoder --------------------------------------------------------------------------------

ShareDecoder::ShareDecoder() : ShareDecoder(Limits{}) {}

ShareDecoder::ShareDecoder(const Limits& limits) : limits_(limits) {}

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
  if (std::string fault = ballFault(s.ball); !fault.empty()) {
    return result(R::InvalidBall, std::move(fault));
  }
  // Ages in the receiver's clock: the sender's stamp moved by its estimated offset.
  const double age = c.now - (s.sourceTime + c.clockOffset);
  if (!(age >= -c.maxClockSkew)) {
    return result(R::FromFuture, "source_time " + std::to_string(s.sourceTime) + " s (" +
                                     std::to_string(s.sourceTime + c.clockOffset) +
                                     " s in this robot's clock), now is " + std::to_string(c.now) +
                                     " s");
  }
  if (age > c.maxAge) {
    return result(R::TooOld, std::to_string(age) +
                                 " s old in this robot's clock, max-teammodel-age " +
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
    // So does the ball it reports (a ball far off the carpet is a broken estimate, which the
    // fusion would otherwise hand to the gaze when the receiver has no ball of its own).
    if (s.ball.known()) {
      const Eigen::Vector2d b =
          r.worldToMapCells({s.ball.position[0], s.ball.position[1]}) * r.resolution();
      if (!(b.x() >= -margin && b.y() >= -margin && b.x() <= r.sizeX() * r.resolution() + margin &&
            b.y() <= r.sizeY() * r.resolution() + margin)) {
        return result(R::InvalidBall, "ball (" + std::to_string(s.ball.position[0]) + ", " +
                                          std::to_string(s.ball.position[1]) +
                                          ") m is off this robot's carpet");
      }
    }
  }
  // One octet per cell: the frame's content is the cells' codes.
  if (FrameCheck frame = checkFrame(s.payload, static_cast<std::size_t>(cells)); !frame.ok()) {
    return result(reasonOf(frame.fault), std::move(frame.detail));
  }
  return {};
}

DecodeResult ShareDecoder::decode(const TeamShare& s, const DecodeContext& c) {
  if (DecodeResult checked = check(s, c); !checked.ok()) {
    counters_.count(checked.reason);
    return checked;
  }
  const std::size_t cells = std::size_t{s.width} * s.height;
  if (FrameCheck frame = zstd_.decompress(s.payload, cells, scratch_); !frame.ok()) {
    return refuse(reasonOf(frame.fault), std::move(frame.detail));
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
