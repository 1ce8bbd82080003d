// The team share's encoder and decoder (8.1): round trips within the quantisation error that
// keep every obstacle, and every malformed, foreign or stale share refused with its reason; the
// zstd frame checks the decoder shares with the DDS validation.
#include "team/share_codec.hpp"

#include <gtest/gtest.h>
#include <zstd.h>

#include <functional>
#include <string>
#include <vector>

#include "synthetic_world.hpp"
#include "team/team_fusion.hpp"
#include "team/zstd_frame.hpp"

namespace team {
namespace {

const grid::GridMapBase& carpet() {
  static const grid::GridMapBase geometry = grid::FieldGeometry().carpetGrid(0.05);
  return geometry;
}

ShareSender sender() {
  ShareSender s;
  s.team = 1;
  s.robot = 2;
  s.sourceTime = 10.0;
  s.pose = {-1.5, 0.3, 0.1};
  s.localizationReliability = 0.9;
  // Its ball, seen 0.25 s before the share (validity decayed), rolling.
  grid::BallModel ball;
  ball.time = 9.75;
  ball.position = {0.5, -0.25};
  ball.velocity = {1.0, 0.5};
  ball.covariance << 0.0025, 0.0005, 0.0005, 0.01;
  ball.validity = 0.75;
  s.ball = ball;
  return s;
}

DecodeContext receiverContext(double now = 10.2) {
  DecodeContext c;
  c.team = 1;
  c.robot = 1;
  c.now = now;
  c.maxAge = 3.0;
  c.maxClockSkew = 0.1;
  c.receiver = &carpet();
  return c;
}

int classOf(float p) {
  return p > grid::kOccupiedThreshold ? 2 : (p < grid::kFreeThreshold ? 0 : 1);
}

// A zstd frame of `content` compressed with the given frame options (without the content size
// flag the frame header leaves the size out).
std::vector<std::uint8_t> frame(const std::vector<std::uint8_t>& content, bool checksum = true,
                                bool contentSize = true) {
  ZSTD_CCtx* context = ZSTD_createCCtx();
  ZSTD_CCtx_setParameter(context, ZSTD_c_checksumFlag, checksum ? 1 : 0);
  ZSTD_CCtx_setParameter(context, ZSTD_c_contentSizeFlag, contentSize ? 1 : 0);
  std::vector<std::uint8_t> out(ZSTD_compressBound(content.size()));
  const std::size_t n =
      ZSTD_compress2(context, out.data(), out.size(), content.data(), content.size());
  ZSTD_freeCCtx(context);
  EXPECT_FALSE(ZSTD_isError(n));
  out.resize(n);
  return out;
}

class ShareCodecTest : public ::testing::Test {
 protected:
  ShareCodecTest() : map_(testing::realisticMap()) { share_ = encoder_.encode(map_, 4, sender()); }

  grid::ObstacleGridMap map_;
  ShareEncoder encoder_;
  TeamShare share_;
  ShareDecoder decoder_;
};

TEST_F(ShareCodecTest, HeaderCarriesSenderDimensionsAndEncoding) {
  EXPECT_EQ(share_.version, kShareVersion);
  EXPECT_EQ(share_.team, 1);
  EXPECT_EQ(share_.robot, 2);
  EXPECT_EQ(share_.sequenceNumber, 0U);
  EXPECT_DOUBLE_EQ(share_.sourceTime, 10.0);
  EXPECT_DOUBLE_EQ(share_.pose.theta, 0.1);
  EXPECT_DOUBLE_EQ(share_.localizationReliability, 0.9);
  EXPECT_EQ(share_.width, 37U);
  EXPECT_EQ(share_.height, 27U);
  EXPECT_DOUBLE_EQ(share_.resolution, 0.2);
  // worldTmap: the carpet corner at (−3.7, −2.7).
  EXPECT_NEAR(share_.origin.x, -3.7, 1e-12);
  EXPECT_NEAR(share_.origin.y, -2.7, 1e-12);
  EXPECT_EQ(share_.encoding, static_cast<std::uint32_t>(ShareEncoding::Levels11Zstd));
  // 104 octets of fixed fields, 36 of the ball and 4 of encapsulation.
  EXPECT_EQ(share_.wireSize(), 144 + share_.payload.size());
  EXPECT_EQ(encoder_.encode(map_, 4, sender()).sequenceNumber, 1U);
}

TEST_F(ShareCodecTest, RoundTripStaysWithinTheQuantisationErrorAndKeepsEveryObstacle) {
  for (const ShareEncoding e : {ShareEncoding::Levels11Zstd, ShareEncoding::Uint8Zstd}) {
    ShareEncoder encoder(e);
    const TeamShare share = encoder.encode(map_, 4, sender());
    const DecodeResult r = decoder_.decode(share, receiverContext());
    ASSERT_TRUE(r.ok()) << toString(r.reason) << ": " << r.detail;
    const ValueGrid expected = downsample(map_, 4);
    const ValueGrid& got = r.share->grid;
    ASSERT_TRUE(got.sameGeometry(expected));
    const float bound = encoder.quantiser().maxError() + 1e-6F;
    int known = 0;
    for (std::size_t i = 0; i < expected.cellCount(); ++i) {
      const float want = expected.cells()[i].getValue();
      const float have = got.cells()[i].getValue();
      ASSERT_LE(std::abs(have - want), bound) << toString(e) << " cell " << i;
      ASSERT_EQ(classOf(have), classOf(want)) << toString(e) << " cell " << i;
      // Unknown stays unknown; a known value within the error of 0.5 may become unknown.
      if (want == grid::kUnknown) {
        ASSERT_EQ(have, grid::kUnknown) << toString(e) << " cell " << i;
      }
      known += want != grid::kUnknown ? 1 : 0;
    }
    EXPECT_GT(known, 100) << "the realistic map should have a seen region";
    // Every occupied fine cell is occupied after up-sampling back to 5 cm.
    std::vector<float> back;
    upsample(got, map_, back);
    int obstacles = 0;
    for (std::size_t i = 0; i < map_.cellCount(); ++i) {
      if (map_.cells()[i].isOccupied()) {
        ++obstacles;
        ASSERT_GT(back[i], grid::kOccupiedThreshold) << toString(e) << " fine cell " << i;
      }
    }
    EXPECT_GT(obstacles, 10) << "the realistic map should contain obstacles";
  }
}

// The ball goes into the share in single precision, relative to the share's time, and comes out
// of the decoder as it went in: 0.5, −0.25, 1.0, 0.5, 0.75 and 0.25 are exact in a float.
TEST_F(ShareCodecTest, RoundTripCarriesTheSendersBall) {
  const ShareBall& b = share_.ball;
  EXPECT_FLOAT_EQ(b.validity, 0.75F);
  EXPECT_FLOAT_EQ(b.age, 0.25F);  // 10.0 − 9.75 s
  EXPECT_FLOAT_EQ(b.position[0], 0.5F);
  EXPECT_FLOAT_EQ(b.position[1], -0.25F);
  EXPECT_FLOAT_EQ(b.velocity[0], 1.0F);
  EXPECT_FLOAT_EQ(b.velocity[1], 0.5F);
  EXPECT_FLOAT_EQ(b.covariance[0], 0.0025F);
  EXPECT_FLOAT_EQ(b.covariance[1], 0.0005F);
  EXPECT_FLOAT_EQ(b.covariance[2], 0.01F);
  const DecodeResult r = decoder_.decode(share_, receiverContext());
  ASSERT_TRUE(r.ok()) << r.detail;
  EXPECT_EQ(r.share->header.ball, share_.ball);
  const grid::BallModel back = r.share->header.ball.model(r.share->header.sourceTime);
  EXPECT_DOUBLE_EQ(back.time, 9.75);
  EXPECT_DOUBLE_EQ(back.position.x(), 0.5);
  EXPECT_DOUBLE_EQ(back.validity, 0.75);
  EXPECT_NEAR(back.covariance(1, 0), 0.0005, 1e-10);
  EXPECT_NEAR(back.covariance(1, 1), 0.01, 1e-9);

  // No ball, a ball stamped after the share and a NaN ball all travel as "no ball".
  ShareSender none = sender();
  none.ball.reset();
  EXPECT_FALSE(encoder_.encode(map_, 4, none).ball.known());
  ShareSender future = sender();
  future.ball->time = 10.5;
  EXPECT_EQ(encoder_.encode(map_, 4, future).ball, ShareBall{});
  ShareSender broken = sender();
  broken.ball->position.x() = std::nan("");
  EXPECT_EQ(encoder_.encode(map_, 4, broken).ball, ShareBall{});
  EXPECT_TRUE(decoder_.decode(encoder_.encode(map_, 4, none), receiverContext()).ok());
}

TEST_F(ShareCodecTest, DecodedHeaderHasNoPayloadAndCountsAccepted) {
  const DecodeResult r = decoder_.decode(share_, receiverContext());
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r.share->header.payload.empty());
  EXPECT_EQ(r.share->header.robot, 2);
  EXPECT_EQ(decoder_.counters().accepted(), 1U);
  EXPECT_EQ(decoder_.counters().rejected(), 0U);
}

// Each case: how to spoil the share, what the decoder must say.
struct Spoiled {
  const char* name;
  std::function<void(TeamShare&)> spoil;
  RejectReason reason;
  double now = 10.2;
};

std::vector<std::uint8_t> codes(std::size_t n, std::uint8_t value) {
  return std::vector<std::uint8_t>(n, value);
}

std::vector<Spoiled> spoiledShares() {
  using R = RejectReason;
  constexpr std::size_t kCells = 37 * 27;
  return {
      // Version 1 is the layout before the ball.
      {"version", [](TeamShare& s) { s.version = kShareVersion - 1; }, R::UnsupportedVersion},
      {"other team", [](TeamShare& s) { s.team = 2; }, R::ForeignTeam},
      {"own share", [](TeamShare& s) { s.robot = 1; }, R::OwnShare},
      {"robot 0", [](TeamShare& s) { s.robot = 0; }, R::InvalidHeader},
      {"NaN pose", [](TeamShare& s) { s.pose.x = std::nan(""); }, R::InvalidHeader},
      {"infinite time", [](TeamShare& s) { s.sourceTime = HUGE_VAL; }, R::InvalidHeader},
      {"reliability 1.5", [](TeamShare& s) { s.localizationReliability = 1.5; }, R::InvalidHeader},
      // The fuzzer's find (tests/fuzz/regressions): a pose 1e13 m away reached the drawing.
      {"sender 1e13 m off the field", [](TeamShare& s) { s.pose.x = 1e13; }, R::InvalidHeader},
      // The carpet ends at x = 3.7 m; the margin is 1 m.
      {"sender 1.1 m off the carpet", [](TeamShare& s) { s.pose.x = 4.8; }, R::InvalidHeader},
      // A malformed ball refuses the whole share: its sender's state is broken.
      {"NaN ball", [](TeamShare& s) { s.ball.position[0] = std::nanf(""); }, R::InvalidBall},
      {"ball validity 1.5", [](TeamShare& s) { s.ball.validity = 1.5F; }, R::InvalidBall},
      {"ball from after the share", [](TeamShare& s) { s.ball.age = -0.1F; }, R::InvalidBall},
      {"negative ball variance", [](TeamShare& s) { s.ball.covariance[0] = -0.01F; },
       R::InvalidBall},
      // xx = 0.0025, yy = 0.01, xy = 0.01: det = 2.5e-5 − 1e-4 < 0.
      {"ball covariance not positive definite", [](TeamShare& s) { s.ball.covariance[1] = 0.01F; },
       R::InvalidBall},
      {"ball at 25 m/s",
       [](TeamShare& s) {
         s.ball.velocity = {25.0F, 0.0F};
       },
       R::InvalidBall},
      {"ball 1.1 m off the carpet", [](TeamShare& s) { s.ball.position[0] = 4.8F; },
       R::InvalidBall},
      // Beyond any clock the fusion's ClockOffsets allows (offset 0.5 s, skew 0.1 s), so that the
      // fusion refuses them as the decoder does: d = 10.2 − 10.81 = −0.61 and 13.51 − 10 = 3.51.
      {"from the future", [](TeamShare& s) { s.sourceTime = 10.81; }, R::FromFuture},
      {"older than max-teammodel-age", [](TeamShare&) {}, R::TooOld, 13.51},
      {"float32 encoding", [](TeamShare& s) { s.encoding = 0; }, R::UnsupportedEncoding},
      {"unknown encoding", [](TeamShare& s) { s.encoding = 77; }, R::UnsupportedEncoding},
      {"zero width", [](TeamShare& s) { s.width = 0; }, R::BadDimensions},
      {"one column short", [](TeamShare& s) { s.width = 36; }, R::BadDimensions},
      {"huge", [](TeamShare& s) { s.width = s.height = 65535; }, R::BadDimensions},
      {"finer than the receiver",
       [](TeamShare& s) {
         s.resolution = 0.025;
         s.width = 296;
         s.height = 216;
       },
       R::BadDimensions},
      {"shifted origin", [](TeamShare& s) { s.origin.x += 0.1; }, R::BadDimensions},
      {"rotated origin", [](TeamShare& s) { s.origin.theta = 0.01; }, R::BadDimensions},
      {"oversized payload", [](TeamShare& s) { s.payload.resize(4096, 0); }, R::OversizedFrame},
      {"empty payload", [](TeamShare& s) { s.payload.clear(); }, R::TruncatedFrame},
      {"cut in the header", [](TeamShare& s) { s.payload.resize(6); }, R::TruncatedFrame},
      {"cut in the blocks", [](TeamShare& s) { s.payload.resize(s.payload.size() / 2); },
       R::TruncatedFrame},
      {"no magic number", [](TeamShare& s) { s.payload[0] ^= 0xFFU; }, R::CorruptFrame},
      {"flipped bit in the blocks", [](TeamShare& s) { s.payload[s.payload.size() - 8] ^= 0x10U; },
       R::CorruptFrame},
      {"trailing octets", [](TeamShare& s) { s.payload.push_back(0); }, R::CorruptFrame},
      {"no checksum", [](TeamShare& s) { s.payload = frame(codes(kCells, 5), false); },
       R::CorruptFrame},
      {"undeclared size", [](TeamShare& s) { s.payload = frame(codes(kCells, 5), true, false); },
       R::UndeclaredSize},
      {"decompression bomb", [](TeamShare& s) { s.payload = frame(codes(kCells * 1000, 5)); },
       R::DecompressionBomb},
      {"one cell short", [](TeamShare& s) { s.payload = frame(codes(kCells - 1, 5)); },
       R::SizeMismatch},
      {"code 11 in 11 levels",
       [](TeamShare& s) {
         auto c = codes(kCells, 5);
         c[500] = 11;
         s.payload = frame(c);
       },
       R::InvalidCell},
  };
}

TEST_F(ShareCodecTest, RefusesEveryMalformedForeignOrStaleShareWithItsReason) {
  std::size_t refused = 0;
  for (const Spoiled& c : spoiledShares()) {
    TeamShare bad = share_;
    c.spoil(bad);
    const DecodeResult r = decoder_.decode(bad, receiverContext(c.now));
    EXPECT_EQ(r.reason, c.reason) << c.name << ": got " << toString(r.reason) << " (" << r.detail
                                  << ")";
    EXPECT_FALSE(r.share.has_value()) << c.name;
    EXPECT_FALSE(r.detail.empty()) << c.name;
    ++refused;
    EXPECT_EQ(decoder_.counters().rejected(), refused) << c.name;
  }
  EXPECT_EQ(decoder_.counters()[RejectReason::BadDimensions], 6U);
  EXPECT_EQ(decoder_.counters()[RejectReason::InvalidBall], 7U);
  EXPECT_EQ(decoder_.counters().accepted(), 0U);
  // The unspoiled share still decodes with the same decoder (no state was left behind).
  EXPECT_TRUE(decoder_.decode(share_, receiverContext()).ok());
}

// Ages in the receiver's clock: the sender's stamp moved by its offset (receiver minus sender).
// A sender 0.3 s ahead (offset −0.3): stamped 10.45 at 10.2 it is 0.05 s old; stamped 10.61 it
// is 0.11 s in the future, beyond the 0.1 s skew. A sender 0.3 s behind (offset 0.3): stamped
// 10.0, at 13.2 it is 2.9 s old, at 13.31 3.01 s, beyond max-teammodel-age.
TEST_F(ShareCodecTest, JudgesAgesInTheReceiversClock) {
  TeamShare share = share_;
  DecodeContext c = receiverContext(10.2);
  c.clockOffset = -0.3;
  share.sourceTime = 10.45;
  EXPECT_TRUE(decoder_.decode(share, c).ok());
  share.sourceTime = 10.61;
  EXPECT_EQ(decoder_.decode(share, c).reason, RejectReason::FromFuture);
  share.sourceTime = 10.0;
  c.clockOffset = 0.3;
  c.now = 13.2;
  EXPECT_TRUE(decoder_.decode(share, c).ok());
  c.now = 13.31;
  EXPECT_EQ(decoder_.decode(share, c).reason, RejectReason::TooOld);
  EXPECT_STREQ(toString(RejectReason::ClockOffset), "clock_offset");
}

TEST_F(ShareCodecTest, RefusedSharesChangeNothingInAnyMap) {
  FusionSettings settings;
  settings.team = 1;
  settings.robot = 1;
  TeamFusion fusion(settings, carpet());
  grid::DynamicMapObjectList list;
  grid::OccupancyGridMap before(carpet());
  before.copyValuesFrom(map_);
  for (const Spoiled& c : spoiledShares()) {
    TeamShare bad = share_;
    c.spoil(bad);
    EXPECT_EQ(fusion.receive(bad, c.now, list).reason, c.reason) << c.name;
    EXPECT_TRUE(list.empty()) << c.name;
    EXPECT_TRUE(fusion.teammates().empty()) << c.name;
    grid::OccupancyGridMap after(carpet());
    after.copyValuesFrom(map_);
    fusion.refresh(c.now, list);
    EXPECT_EQ(list.drawInto(after), 0) << c.name;
    for (std::size_t i = 0; i < after.cellCount(); ++i) {
      ASSERT_EQ(after.cells()[i].getValue(), before.cells()[i].getValue()) << c.name;
    }
  }
  EXPECT_EQ(fusion.counters().rejected(), spoiledShares().size());
  EXPECT_TRUE(fusion.receive(share_, 10.2, list).ok());
  EXPECT_EQ(list.size(), 2U);  // the share and the teammate's pose
}

// The frame checks on their own (team/zstd_frame.hpp), as the DDS validation uses the envelope:
// the length bound comes first, so an oversized frame is refused on its length alone.
TEST(ZstdFrame, EnvelopeChecksBoundThenLengthThenMagicNumber) {
  const std::vector<std::uint8_t> good = frame(std::vector<std::uint8_t>(100, 5));
  EXPECT_TRUE(checkFrameEnvelope(good, 100).ok());
  EXPECT_TRUE(checkFrame(good, 100).ok());

  const std::vector<std::uint8_t> junk(ZSTD_compressBound(100) + 1, 0);
  const FrameCheck oversized = checkFrameEnvelope(junk, 100);
  EXPECT_EQ(oversized.fault, FrameFault::Oversized);
  EXPECT_NE(oversized.detail.find("bound"), std::string::npos) << oversized.detail;

  const std::vector<std::uint8_t> magicOnly(good.begin(), good.begin() + 4);
  const FrameCheck short4 = checkFrameEnvelope(magicOnly, 100);
  EXPECT_EQ(short4.fault, FrameFault::Truncated);
  EXPECT_NE(short4.detail.find("too short"), std::string::npos) << short4.detail;

  std::vector<std::uint8_t> noMagic = good;
  noMagic[1] ^= 0xFFU;
  const FrameCheck corrupt = checkFrameEnvelope(noMagic, 100);
  EXPECT_EQ(corrupt.fault, FrameFault::Corrupt);
  EXPECT_NE(corrupt.detail.find("magic"), std::string::npos) << corrupt.detail;
}

// The envelope takes a bound on the content; the full check wants the content size exactly.
TEST(ZstdFrame, FullCheckWantsTheDeclaredContentSizeExactly) {
  const std::vector<std::uint8_t> hundred = frame(std::vector<std::uint8_t>(100, 5));
  EXPECT_TRUE(checkFrameEnvelope(hundred, 400).ok());
  EXPECT_EQ(checkFrame(hundred, 101).fault, FrameFault::ContentTooSmall);
  EXPECT_EQ(checkFrame(hundred, 99).fault, FrameFault::ContentTooLarge);
  EXPECT_EQ(checkFrame(frame(std::vector<std::uint8_t>(100, 5), true, false), 100).fault,
            FrameFault::UndeclaredSize);
  EXPECT_EQ(zstdErrorFault(ZSTD_decompress(nullptr, 0, hundred.data(), 6)).fault,
            FrameFault::Truncated);
}

TEST(RejectReason, NamesAreStableKeys) {
  EXPECT_STREQ(toString(RejectReason::DecompressionBomb), "decompression_bomb");
  EXPECT_STREQ(toString(RejectReason::CorruptFrame), "bad_zstd_frame");
  EXPECT_STREQ(toString(RejectReason::BadDimensions), "bad_dimensions");
  EXPECT_STREQ(toString(RejectReason::InvalidBall), "invalid_ball");
  for (std::size_t i = 0; i < kRejectReasonCount; ++i) {
    EXPECT_STRNE(toString(static_cast<RejectReason>(i)), "unknown") << i;
  }
}

}  // namespace
}  // namespace team
