// Malformed samples are rejected with a specific reason before they reach a map: NaN and
// infinity, reliabilities outside [0, 1], grids whose data does not fit their dimensions,
// unknown encodings and enumerators, bad resolutions, zstd frames that are not, versions we
// do not read, and more. Each test starts from a valid sample and breaks one thing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <string>

#include "dds/convert.hpp"
#include "dds/grid_codec.hpp"

namespace gridgaze::dds {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr RobotId kWho{1, 2};

// Expects `v` to be a rejection with reason `why`, and its detail to mention `field`.
void expectRejected(const Validation& v, std::string_view why, std::string_view field = {}) {
  ASSERT_TRUE(v.has_value()) << "accepted, expected " << why;
  EXPECT_EQ(v->reason, why) << v->detail;
  EXPECT_NE(v->detail.find(field), std::string::npos) << v->detail;
}

Sample<gridgaze_Percepts> percepts() {
  grid::CameraFrame frame;
  frame.time = 1.0;
  frame.head = {0.1, 0.5, 0.01, 0.01, 0.0, 0.0};
  // grid::FieldOfView's corners{} leaves the Eigen vectors uninitialised: set them.
  frame.fieldOfView.corners.fill(Eigen::Vector2d::Zero());
  frame.scanlines.resize(3);
  return toDds(frame, kWho, 1);
}

Sample<gridgaze_Grid> grid2x2() {
  const grid::GridMapBase geometry = grid::GridMapBase::covering({0, 0}, {1, 1}, 0.5);
  const std::vector<float> cells{0.1F, 0.2F, 0.3F, 0.4F};
  return toDds(gridgaze_GRID_OBSTACLE, geometry, cells, 1.0, kWho);
}

Sample<gridgaze_TeamShare> share() {
  Sample<gridgaze_TeamShare> s;
  s->version = gridgaze_TEAM_SHARE_VERSION;
  s->team = kWho.team;
  s->robot = kWho.robot;
  s->localization_reliability = 0.5;
  s->width = 10;
  s->height = 10;
  s->resolution = 0.2;
  s->encoding = gridgaze_GRID_ENCODING_UINT8_ZSTD;
  const std::vector<std::uint8_t> frame{0x28, 0xB5, 0x2F, 0xFD, 0, 0, 0, 0};
  assignSequence(s->payload, std::span<const std::uint8_t>(frame));
  return s;
}

TEST(Validation, GoodSamplesPass) {
  EXPECT_FALSE(validate(*percepts()));
  EXPECT_FALSE(validate(toDds(grid::RobotState{}, kWho)));
  EXPECT_FALSE(validate(toDds(grid::BallModel{}, kWho)));
  EXPECT_FALSE(validate(*grid2x2()));
  EXPECT_FALSE(validate(*share()));
}

TEST(Validation, NonFiniteValuesAreRejectedAndNamed) {
  auto p = percepts();
  p->head.tilt = kNaN;
  expectRejected(validate(*p), reason::kNonFinite, "head.tilt");
  p = percepts();
  p->scanlines._buffer[2].point.y = kInf;
  expectRejected(validate(*p), reason::kNonFinite, "scanlines[2].point.y");
  p = percepts();
  p->field_of_view.corners[3].x = -kInf;
  expectRejected(validate(*p), reason::kNonFinite, "field_of_view.corners[3].x");
  p = percepts();
  p->source_time = kNaN;
  expectRejected(validate(*p), reason::kNonFinite, "source_time");

  auto state = toDds(grid::RobotState{}, kWho);
  state.pose.theta = kNaN;
  expectRejected(validate(state), reason::kNonFinite, "pose.theta");
  state = toDds(grid::RobotState{}, kWho);
  state.covariance[4] = kInf;
  expectRejected(validate(state), reason::kNonFinite, "covariance[4]");

  auto ball = toDds(grid::BallModel{}, kWho);
  ball.velocity.x = kNaN;
  expectRejected(validate(ball), reason::kNonFinite, "velocity.x");

  auto g = grid2x2();
  g->origin.y = kNaN;
  expectRejected(validate(*g), reason::kNonFinite, "origin.y");
  g = grid2x2();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(g->data._buffer + 2 * sizeof(float), &nan, sizeof nan);
  expectRejected(validate(*g), reason::kNonFinite, "cell 2");
}

TEST(Validation, ReliabilitiesOutsideTheUnitIntervalAreRejected) {
  auto state = toDds(grid::RobotState{}, kWho);
  state.localization_reliability = 1.5;
  expectRejected(validate(state), reason::kReliabilityOutOfRange, "localization_reliability");
  state.localization_reliability = -0.1;
  expectRejected(validate(state), reason::kReliabilityOutOfRange, "localization_reliability");
  auto ball = toDds(grid::BallModel{}, kWho);
  ball.validity = 2.0;
  expectRejected(validate(ball), reason::kReliabilityOutOfRange, "validity");
  auto s = share();
  s->localization_reliability = 1.01;
  expectRejected(validate(*s), reason::kReliabilityOutOfRange, "localization_reliability");
}

// The uint8 encoding rounds 255·p as std::lround does (ties away from zero), also where the float
// product lies one ulp off a half step: every value whose product is within 4 ulps of k + 0.5,
// k = 0..254, every exact k/255, and a dense sweep of [0, 1].
TEST(Conversion, Uint8GridsRoundAsLround) {
  std::vector<float> values;
  for (int k = 0; k <= 255; ++k) {
    const float exact = static_cast<float>(k) / 255.0F;
    const float half = (static_cast<float>(k) + 0.5F) / 255.0F;
    for (float base : {exact, half}) {
      float v = base;
      for (int u = 0; u < 4; ++u) {
        v = std::nextafter(v, 0.0F);
      }
      for (int u = 0; u < 9; ++u, v = std::nextafter(v, 2.0F)) {
        values.push_back(v);
      }
    }
  }
  for (int i = 0; i <= 100000; ++i) {
    values.push_back(static_cast<float>(i) / 100000.0F);
  }
  std::vector<std::uint8_t> octets;
  GridCodec::forThisThread().encode(values, gridgaze_GRID_ENCODING_UINT8, octets);
  ASSERT_EQ(octets.size(), values.size());
  int differing = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const float v = std::clamp(values[i], 0.0F, 1.0F);
    differing += octets[i] == static_cast<std::uint8_t>(std::lround(255.0F * v)) ? 0 : 1;
  }
  EXPECT_EQ(differing, 0);
}

TEST(Conversion, Uint8GridsRoundTheValuesTo255Levels) {
  // round(255·p): 0 → 0, 0.25 → 63.75 → 64, 0.5 → 127.5 → 128, 1 → 255; back: 64/255 =
  // 0.250980, 128/255 = 0.501961, each within 1/510 = 0.00196 of the value sent.
  const grid::GridMapBase geometry = grid::GridMapBase::covering({0, 0}, {1, 1}, 0.5);
  const std::vector<float> cells{0.0F, 0.25F, 0.5F, 1.0F};
  const auto g =
      toDds(gridgaze_GRID_OBSTACLE, geometry, cells, 1.0, kWho, gridgaze_GRID_ENCODING_UINT8);
  ASSERT_FALSE(validate(*g));
  const auto octets = elements(g->data);
  ASSERT_EQ(octets.size(), 4U);
  EXPECT_EQ(octets[0], 0);
  EXPECT_EQ(octets[1], 64);
  EXPECT_EQ(octets[2], 128);
  EXPECT_EQ(octets[3], 255);
  const std::vector<float> back = gridValues(*g);
  EXPECT_NEAR(back[1], 0.250980F, 1e-6F);
  EXPECT_NEAR(back[2], 0.501961F, 1e-6F);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    EXPECT_LE(std::abs(back[i] - cells[i]), 1.0F / 510.0F + 1e-7F);
  }
}

TEST(Validation, CompressedGridSamplesAreReadTheShareLevelsAreNot) {
  // A robot's grids travel zstd-compressed (grid_codec.hpp): validation checks the envelope, and
  // reading the values checks the whole frame.
  const grid::GridMapBase geometry = grid::GridMapBase::covering({0, 0}, {1, 1}, 0.5);
  const std::vector<float> cells{0.1F, 0.2F, 0.3F, 0.4F};
  auto g = toDds(gridgaze_GRID_OBSTACLE, geometry, cells, 1.0, kWho,
                 gridgaze_GRID_ENCODING_FLOAT32_ZSTD);
  EXPECT_FALSE(validate(*g));
  std::vector<float> values;
  EXPECT_FALSE(gridValues(*g, values));
  EXPECT_EQ(values, cells);
  // A frame cut short passes the envelope but not the reading.
  g->data._length -= 3;
  EXPECT_FALSE(validate(*g));
  const Validation cut = gridValues(*g, values);
  ASSERT_TRUE(cut.has_value());
  EXPECT_EQ(cut->reason, reason::kBadZstdFrame);
  // No zstd frame at all stops at validation.
  const std::vector<std::uint8_t> notZstd{1, 2, 3, 4, 5, 6, 7, 8};
  assignSequence(g->data, std::span<const std::uint8_t>(notZstd));
  expectRejected(validate(*g), reason::kBadZstdFrame, "magic");
  // The team share's eleven levels are no grid topic's.
  g = toDds(gridgaze_GRID_OBSTACLE, geometry, cells, 1.0, kWho, gridgaze_GRID_ENCODING_UINT8_ZSTD);
  g->encoding = gridgaze_GRID_ENCODING_LEVELS11_ZSTD;
  expectRejected(validate(*g), reason::kUnsupportedEncoding, "team share");
  // The team share's default encoding (eleven levels) is known to the DDS layer.
  auto s = share();
  s->encoding = gridgaze_GRID_ENCODING_LEVELS11_ZSTD;
  EXPECT_FALSE(validate(*s));
  s->encoding = static_cast<gridgaze_GridEncoding>(5);
  expectRejected(validate(*s), reason::kUnknownEncoding, "encoding 5");
}

TEST(Validation, GridDataThatDoesNotMatchTheDimensionsIsRejected) {
  auto g = grid2x2();
  g->width = 3;  // 3 x 2 float cells need 24 octets, there are 16
  expectRejected(validate(*g), reason::kDataSizeMismatch, "24");
  g = grid2x2();
  g->encoding = gridgaze_GRID_ENCODING_UINT8;  // 4 cells need 4 octets, there are 16
  expectRejected(validate(*g), reason::kDataSizeMismatch, "16");
  g = grid2x2();
  assignSequence(g->data, std::span<const std::uint8_t>());
  expectRejected(validate(*g), reason::kDataSizeMismatch, "0 octets");

  nav_msgs_msg_dds__OccupancyGrid_ ros{};
  ros.info.resolution = 0.1F;
  ros.info.width = 2;
  ros.info.height = 2;
  ros.info.origin.orientation.w = 1.0;
  const std::vector<std::int8_t> three{0, 50, 100};
  assignSequence(ros.data, std::span<const std::int8_t>(three));
  expectRejected(validate(ros), reason::kDataSizeMismatch, "3 cells");
  dds_sample_free(&ros, &nav_msgs_msg_dds__OccupancyGrid__desc, DDS_FREE_CONTENTS);
}

TEST(Validation, UnknownEncodingsAndEnumeratorsAreRejected) {
  auto g = grid2x2();
  setEnumValue(g->encoding, 17U);
  expectRejected(validate(*g), reason::kUnknownEncoding, "17");
  g = grid2x2();
  setEnumValue(g->kind, 9U);
  expectRejected(validate(*g), reason::kUnknownEnum, "kind");
  auto p = percepts();
  setEnumValue(p->scanlines._buffer[1].kind, 3U);
  expectRejected(validate(*p), reason::kUnknownEnum, "scanlines[1].kind");
  gridgaze_GazeCommand gaze{};
  gaze.robot = 1;
  setEnumValue(gaze.behavior, 42U);
  expectRejected(validate(gaze), reason::kUnknownEnum, "behavior");
  auto s = share();
  setEnumValue(s->encoding, 0xFFFFFFFFU);
  expectRejected(validate(*s), reason::kUnknownEncoding);
}

TEST(Validation, NonPositiveOrNonFiniteResolutionsAreRejected) {
  for (const double r : {0.0, -0.05, kNaN, kInf}) {
    auto g = grid2x2();
    g->resolution = r;
    expectRejected(validate(*g), reason::kBadResolution, "resolution");
  }
  nav_msgs_msg_dds__OccupancyGrid_ ros{};
  ros.info.resolution = 0.0F;
  expectRejected(validate(ros), reason::kBadResolution);
}

TEST(Validation, EmptyOrOversizedDimensionsAreRejected) {
  auto g = grid2x2();
  g->height = 0;
  expectRejected(validate(*g), reason::kBadDimensions);
  g = grid2x2();
  g->width = kMaxGridSide + 1;
  expectRejected(validate(*g), reason::kBadDimensions);
  g = grid2x2();
  g->width = kMaxGridSide;
  g->height = kMaxGridSide;  // each side allowed, the product is not
  expectRejected(validate(*g), reason::kBadDimensions);
}

TEST(Validation, CompressedPayloadsMustBeZstdFramesWithinZstdsBound) {
  auto s = share();
  s->payload._buffer[0] = 0x00;
  expectRejected(validate(*s), reason::kBadZstdFrame, "magic");
  s = share();
  s->payload._length = 3;
  expectRejected(validate(*s), reason::kBadZstdFrame, "too short");
  s = share();
  // 100 one-octet cells cannot compress into a frame of 100 kB.
  std::vector<std::uint8_t> huge(100000, 0);
  huge[0] = 0x28;
  huge[1] = 0xB5;
  huge[2] = 0x2F;
  huge[3] = 0xFD;
  assignSequence(s->payload, std::span<const std::uint8_t>(huge));
  expectRejected(validate(*s), reason::kBadZstdFrame, "bound");
  s = share();
  s->encoding = gridgaze_GRID_ENCODING_UINT8;
  const auto raw = resizeSequence(s->payload, 100);
  (void)raw;
  expectRejected(validate(*s), reason::kUnsupportedEncoding);
}

TEST(Validation, TeamSharesOfAnotherVersionAreRejected) {
  auto s = share();
  s->version = gridgaze_TEAM_SHARE_VERSION + 1;
  expectRejected(validate(*s), reason::kUnsupportedVersion, "version 3");
}

// The share's ball is checked as the decoder checks it (team::ballFault): a NaN, a validity off
// [0, 1], a negative age or variance, a covariance that is not positive definite (xx = yy = 0.01,
// xy = 0.02: det = 1e-4 − 4e-4 < 0) or 25 m/s are refused as invalid_ball; no ball is fine.
TEST(Validation, TeamSharesWithAMalformedBallAreRejected) {
  const auto withBall = [] {
    auto s = share();
    s->ball.validity = 0.5F;
    s->ball.age = 0.1F;
    s->ball.covariance[0] = 0.01F;
    s->ball.covariance[2] = 0.01F;
    return s;
  };
  EXPECT_FALSE(validate(*withBall()));
  const std::pair<const char*, void (*)(gridgaze_TeamShare&)> spoilers[] = {
      {"non-finite", [](gridgaze_TeamShare& s) { s.ball.position[1] = std::nanf(""); }},
      {"validity", [](gridgaze_TeamShare& s) { s.ball.validity = 1.5F; }},
      {"age", [](gridgaze_TeamShare& s) { s.ball.age = -1.0F; }},
      {"positive definite", [](gridgaze_TeamShare& s) { s.ball.covariance[0] = -0.01F; }},
      {"positive definite", [](gridgaze_TeamShare& s) { s.ball.covariance[1] = 0.02F; }},
      {"speed", [](gridgaze_TeamShare& s) { s.ball.velocity[0] = 25.0F; }},
  };
  for (const auto& [detail, spoil] : spoilers) {
    auto s = withBall();
    spoil(*s);
    expectRejected(validate(*s), reason::kInvalidBall, detail);
  }
}

TEST(Validation, CovariancesMustBeSymmetricWithNonNegativeVariances) {
  auto state = toDds(grid::RobotState{}, kWho);
  state.covariance[1] = 0.5;  // (0, 1) without (1, 0)
  expectRejected(validate(state), reason::kBadCovariance, "symmetric");
  state = toDds(grid::RobotState{}, kWho);
  state.covariance[8] = -1e-3;
  expectRejected(validate(state), reason::kBadCovariance, "negative");
  auto ball = toDds(grid::BallModel{}, kWho);
  ball.covariance[0] = -1.0;
  expectRejected(validate(ball), reason::kBadCovariance);
}

TEST(Validation, RobotZeroNegativeTimesAndNegativeDeviationsAreRejected) {
  auto state = toDds(grid::RobotState{}, RobotId{1, 0});
  expectRejected(validate(state), reason::kBadRobotId);
  auto p = percepts();
  p->source_time = -1.0;
  expectRejected(validate(*p), reason::kNegativeTime);
  p = percepts();
  p->head.pan_std_dev = -0.1;
  expectRejected(validate(*p), reason::kOutOfRange, "deviation");
}

TEST(Validation, ParameterMessagesNeedTerminatedNonEmptyNames) {
  gridgaze_ParamRequest r{};
  r.robot = 1;
  assignString(r.service, "mapper");
  expectRejected(validate(r), reason::kBadString, "name is empty");
  assignString(r.name, "max-age");
  EXPECT_FALSE(validate(r));
  std::memset(r.value, 'x', sizeof r.value);  // no terminator anywhere
  expectRejected(validate(r), reason::kBadString, "value is not terminated");
}

TEST(Validation, StatusCycleTimesMustBeOrdered) {
  Sample<gridgaze_ServiceStatus> s;
  s->robot = 1;
  assignString(s->service, "gaze");
  s->cycle_time_min = 0.001;
  s->cycle_time_median = 0.002;
  s->cycle_time_max = 0.003;
  EXPECT_FALSE(validate(*s));
  s->cycle_time_median = 0.004;
  expectRejected(validate(*s), reason::kInconsistent);
  s->cycle_time_median = kNaN;
  expectRejected(validate(*s), reason::kNonFinite, "cycle_time_median");
}

TEST(Validation, StatusStatsAreBoundedAndNamed) {
  Sample<gridgaze_ServiceStatus> s;
  s->robot = 1;
  assignString(s->service, "mapper");
  auto stats = resizeSequence(s->stats, gridgaze_SERVICE_STATUS_MAX_STATS);
  for (std::size_t i = 0; i < stats.size(); ++i) {
    assignString(stats[i].name, "stat_" + std::to_string(i));
  }
  EXPECT_FALSE(validate(*s));
  stats[3].name[0] = '\0';
  expectRejected(validate(*s), reason::kBadString, "stats.name is empty");
  std::memset(stats[3].name, 'x', sizeof stats[3].name);  // no terminator anywhere
  expectRejected(validate(*s), reason::kBadString, "stats.name is not terminated");
  // One more than the IDL's bound: Cyclone refuses it on the wire, validation in the process.
  stats = resizeSequence(s->stats, gridgaze_SERVICE_STATUS_MAX_STATS + 1);
  for (auto& stat : stats) {
    assignString(stat.name, "shares_sent");
  }
  expectRejected(validate(*s), reason::kTooLarge, "65 stats");
}

TEST(Validation, RosMapsNeedOccupanciesFromMinusOneToHundred) {
  nav_msgs_msg_dds__OccupancyGrid_ ros{};
  ros.info.resolution = 0.1F;
  ros.info.width = 2;
  ros.info.height = 1;
  ros.info.origin.orientation.w = 1.0;
  const std::vector<std::int8_t> cells{-1, 101};
  assignSequence(ros.data, std::span<const std::int8_t>(cells));
  expectRejected(validate(ros), reason::kOutOfRange, "101");
  dds_sample_free(&ros, &nav_msgs_msg_dds__OccupancyGrid__desc, DDS_FREE_CONTENTS);
}

TEST(Validation, ReasonsAreDistinctKeys) {
  const std::vector<std::string_view> all{
      reason::kNonFinite,           reason::kNegativeTime,
      reason::kBadRobotId,          reason::kReliabilityOutOfRange,
      reason::kOutOfRange,          reason::kBadCovariance,
      reason::kUnknownEnum,         reason::kUnknownEncoding,
      reason::kUnsupportedEncoding, reason::kBadResolution,
      reason::kBadDimensions,       reason::kDataSizeMismatch,
      reason::kBadZstdFrame,        reason::kTooLarge,
      reason::kUnsupportedVersion,  reason::kBadString,
      reason::kInconsistent};
  const std::set<std::string_view> unique(all.begin(), all.end());
  EXPECT_EQ(unique.size(), all.size());
}

}  // namespace
}  // namespace gridgaze::dds
