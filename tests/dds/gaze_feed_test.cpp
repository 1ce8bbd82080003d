// gridgaze/gaze_feed at the DDS edge: a feed survives the round trip exactly (FLOAT32 coverage)
// or within the UINT8 quantisation, and a malformed sample is refused with the reason and the
// field that was wrong, so that nothing of it reaches the gaze.
#include "dds/gaze_feed.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "grid/field_geometry.hpp"

namespace gridgaze::dds {
namespace {

constexpr RobotId kWho{1, 2};
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

pipeline::GazeFeed feed() {
  pipeline::GazeFeed f;
  f.time = 2.5;
  f.robot.time = 2.5;
  f.robot.pose = {0.5, -1.0, 0.3};
  f.robot.localizationReliability = 0.8;
  f.head = {0.2, 0.4, 0.01, 0.02, 0.5, -0.1};
  f.ball.time = 2.4;
  f.ball.position = {1.0, 2.0};
  f.ball.velocity = {0.3, 0.0};
  f.ball.validity = 0.7;
  pipeline::MapObjectState mate;
  mate.guid = grid::makeGuid(grid::MapObjectKind::Teammate, 3);
  mate.model.position = {1.5, 0.5};
  mate.model.orientation = 0.7;
  mate.model.size = {0.4, 0.4};
  mate.model.confidence = 0.6;
  mate.model.time = 2.3;
  pipeline::MapObjectState opponent = mate;
  opponent.guid = grid::makeGuid(grid::MapObjectKind::Opponent, 9);
  Eigen::Matrix2d c;
  c << 0.04, 0.01, 0.01, 0.09;
  opponent.model.covariance = c;
  f.objects = {mate, opponent};
  f.teamCoverage = {1.0F, 0.5F, 0.25F, 0.7F};
  return f;
}

// The feed as the mapper sends it, with an obstacle map of its coverage's cells (2 x 2, or the
// carpet's 148 x 108) in the same encoding.
Sample<gridgaze_GazeFeed> sampleOf(const pipeline::GazeFeed& f, gridgaze_GridEncoding encoding) {
  const grid::GridMapBase geometry = f.teamCoverage.size() == 4
                                         ? grid::GridMapBase::covering({0, 0}, {1, 1}, 0.5)
                                         : grid::FieldGeometry().carpetGrid(0.05);
  const std::vector<float> cells(geometry.cellCount(), 0.5F);
  const auto map = toDds(gridgaze_GRID_OBSTACLE, geometry, cells, f.time, kWho, encoding);
  return toDds(f, *map, kWho, encoding);
}

void expectRejected(const Validation& v, std::string_view why, std::string_view field) {
  ASSERT_TRUE(v.has_value()) << "accepted, expected " << why;
  EXPECT_EQ(v->reason, why) << v->detail;
  EXPECT_NE(v->detail.find(field), std::string::npos) << v->detail;
}

TEST(GazeFeedSample, RoundTripsExactlyWithFloatCoverage) {
  const pipeline::GazeFeed in = feed();
  const auto sample = sampleOf(in, gridgaze_GRID_ENCODING_FLOAT32);
  ASSERT_FALSE(validate(*sample));
  pipeline::GazeFeed out;
  ASSERT_FALSE(fromDds(*sample, out));
  EXPECT_EQ(out.time, in.time);
  EXPECT_EQ(out.robot.pose.theta, in.robot.pose.theta);
  EXPECT_EQ(out.robot.localizationReliability, in.robot.localizationReliability);
  EXPECT_EQ(out.head.tiltStdDev, in.head.tiltStdDev);
  EXPECT_EQ(out.ball.position, in.ball.position);
  EXPECT_EQ(out.ball.time, in.ball.time);
  ASSERT_EQ(out.objects.size(), 2U);
  EXPECT_EQ(out.objects[0].guid, in.objects[0].guid);
  EXPECT_FALSE(out.objects[0].model.covariance.has_value());
  EXPECT_EQ(out.objects[0].model.orientation, 0.7);
  ASSERT_TRUE(out.objects[1].model.covariance.has_value());
  EXPECT_EQ(*out.objects[1].model.covariance, *in.objects[1].model.covariance);
  EXPECT_EQ(out.teamCoverage, in.teamCoverage);
}

TEST(GazeFeedSample, Uint8CoverageIsWithinHalfAStep) {
  const pipeline::GazeFeed in = feed();
  const auto sample = sampleOf(in, gridgaze_GRID_ENCODING_UINT8);
  EXPECT_EQ(sample->team_coverage._length, 4U);
  EXPECT_EQ(sample->coverage_cells, 4U);
  pipeline::GazeFeed out;
  ASSERT_FALSE(fromDds(*sample, out));
  ASSERT_EQ(out.teamCoverage.size(), 4U);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(out.teamCoverage[i], in.teamCoverage[i], 0.5F / 255.0F + 1e-7F);
  }
  EXPECT_EQ(out.teamCoverage[0], 1.0F);  // 255 / 255: a cell nobody covers stays exactly 1
}

TEST(GazeFeedSample, CompressedCoverageIsExactAndSmallerAndACorruptFrameIsRefused) {
  pipeline::GazeFeed in = feed();
  in.teamCoverage.assign(148 * 108, 1.0F);  // a carpet nobody covers but a corner
  std::fill_n(in.teamCoverage.begin(), 200, 0.5F);
  auto sample = sampleOf(in, gridgaze_GRID_ENCODING_FLOAT32_ZSTD);
  ASSERT_FALSE(validate(*sample));
  EXPECT_LT(sample->team_coverage._length, 1000U);  // 63 936 octets raw
  pipeline::GazeFeed out;
  ASSERT_FALSE(fromDds(*sample, out));
  EXPECT_EQ(out.teamCoverage, in.teamCoverage);
  sample->team_coverage._buffer[sample->team_coverage._length - 1] ^= 0xFF;  // the checksum
  ASSERT_FALSE(validate(*sample));                                           // the envelope is fine
  const Validation bad = fromDds(*sample, out);
  ASSERT_TRUE(bad.has_value());
  EXPECT_EQ(bad->reason, reason::kBadZstdFrame);
  EXPECT_TRUE(out.teamCoverage.empty());  // nothing of it is kept
}

TEST(GazeFeedSample, MalformedSamplesAreRefusedWithTheirReason) {
  auto sample = sampleOf(feed(), gridgaze_GRID_ENCODING_FLOAT32);
  sample->robot_state.robot = 3;
  expectRejected(validate(*sample), reason::kInconsistent, "robot_state");

  sample = sampleOf(feed(), gridgaze_GRID_ENCODING_FLOAT32);
  sample->robot_state.pose.x = kNaN;
  expectRejected(validate(*sample), reason::kNonFinite, "robot_state: pose.x");

  sample = sampleOf(feed(), gridgaze_GRID_ENCODING_FLOAT32);
  sample->ball.validity = 1.5;
  expectRejected(validate(*sample), reason::kReliabilityOutOfRange, "ball: validity");

  sample = sampleOf(feed(), gridgaze_GRID_ENCODING_FLOAT32);
  sample->head.pan_std_dev = -0.1;
  expectRejected(validate(*sample), reason::kOutOfRange, "standard deviation");

  sample = sampleOf(feed(), gridgaze_GRID_ENCODING_FLOAT32);
  sample->objects._buffer[1].guid = grid::makeGuid(grid::MapObjectKind::TeamShare, 2);
  expectRejected(validate(*sample), reason::kUnknownEnum, "objects[1]");

  sample = sampleOf(feed(), gridgaze_GRID_ENCODING_FLOAT32);
  sample->objects._buffer[0].guid |= std::uint64_t{1} << 40;  // bits that no GUID sets
  expectRejected(validate(*sample), reason::kUnknownEnum, "objects[0]");

  sample = sampleOf(feed(), gridgaze_GRID_ENCODING_FLOAT32);
  sample->objects._buffer[0].confidence = kNaN;
  expectRejected(validate(*sample), reason::kNonFinite, "objects[0].confidence");

  sample = sampleOf(feed(), gridgaze_GRID_ENCODING_FLOAT32);
  sample->objects._buffer[1].covariance[1] = 0.5;  // no longer symmetric
  expectRejected(validate(*sample), reason::kBadCovariance, "objects[1].covariance");

  sample = sampleOf(feed(), gridgaze_GRID_ENCODING_FLOAT32);
  sample->objects._buffer[0].size.x = -0.4;
  expectRejected(validate(*sample), reason::kOutOfRange, "objects[0]");

  sample = sampleOf(feed(), gridgaze_GRID_ENCODING_FLOAT32);
  const float bad = 1.5F;
  std::memcpy(sample->team_coverage._buffer + 4, &bad, sizeof bad);
  ASSERT_FALSE(validate(*sample));  // the values are checked as they are read
  pipeline::GazeFeed out;
  expectRejected(fromDds(*sample, out), reason::kOutOfRange, "cell 1");

  sample = sampleOf(feed(), gridgaze_GRID_ENCODING_FLOAT32);
  sample->team_coverage._length = 7;  // not the coverage's cells
  expectRejected(validate(*sample), reason::kDataSizeMismatch, "team_coverage");

  sample = sampleOf(feed(), gridgaze_GRID_ENCODING_FLOAT32);
  sample->coverage_cells = 0;  // octets without cells
  expectRejected(validate(*sample), reason::kDataSizeMismatch, "0 cells");

  sample = sampleOf(feed(), gridgaze_GRID_ENCODING_UINT8);
  sample->coverage_encoding = gridgaze_GRID_ENCODING_LEVELS11_ZSTD;
  expectRejected(validate(*sample), reason::kUnsupportedEncoding, "team_coverage");

  sample = sampleOf(feed(), gridgaze_GRID_ENCODING_FLOAT32);
  sample->obstacle_map.robot = 3;
  expectRejected(validate(*sample), reason::kInconsistent, "obstacle_map");

  sample = sampleOf(feed(), gridgaze_GRID_ENCODING_FLOAT32);
  sample->obstacle_map.source_time = 2.4;  // another frame's map
  expectRejected(validate(*sample), reason::kInconsistent, "source time");

  sample = sampleOf(feed(), gridgaze_GRID_ENCODING_FLOAT32);
  sample->obstacle_map.kind = gridgaze_GRID_OCCUPANCY;
  expectRejected(validate(*sample), reason::kInconsistent, "ObstacleGridMap");

  sample = sampleOf(feed(), gridgaze_GRID_ENCODING_FLOAT32);
  sample->obstacle_map.width = 3;  // 3 x 2 cells of data for 2 x 2
  expectRejected(validate(*sample), reason::kDataSizeMismatch, "obstacle_map");

  sample = sampleOf(feed(), gridgaze_GRID_ENCODING_FLOAT32);
  sample->coverage_cells = 5;
  sample->team_coverage._length = 20;
  expectRejected(validate(*sample), reason::kInconsistent, "obstacle map of 4");

  sample = sampleOf(feed(), gridgaze_GRID_ENCODING_FLOAT32);
  sample->source_time = -1.0;
  expectRejected(validate(*sample), reason::kNegativeTime, "source_time");
}

}  // namespace
}  // namespace gridgaze::dds
