// Every topic type written and read back through DDS with all of its fields set, and the
// conversions from and to the library types (grid/percepts.hpp) on the way.
#include <gtest/gtest.h>

#include <cstring>
#include <numbers>

#include "dds/convert.hpp"
#include "dds/reader.hpp"
#include "dds/writer.hpp"
#include "support.hpp"

namespace gridgaze::dds::test {
namespace {

constexpr RobotId kRobot{3, 2};

// Writes `sample` on topic Id of kRobot and returns what a reader of the same robot took.
template <TopicId Id>
Sample<TopicType_t<Id>> roundTrip(dds_domainid_t domain, const TopicType_t<Id>& sample) {
  Participant writerSide({.domain = domain, .id = kRobot, .service = "test-writer"});
  Participant readerSide({.domain = domain, .id = kRobot, .service = "test-reader"});
  auto reader = makeReader<Id>(readerSide);
  auto writer = makeWriter<Id>(writerSide);
  EXPECT_TRUE(writer.waitForReaders(1, 5s));
  writer.write(sample);
  auto received = takeWithin(readerSide, reader, 1, 5s);
  EXPECT_EQ(received.size(), 1U);
  if (received.empty()) {
    return {};
  }
  EXPECT_TRUE(received[0].valid());
  EXPECT_EQ(received[0].info.instance_state, DDS_ALIVE_INSTANCE_STATE);
  return std::move(received[0].sample);
}

template <class Seq>
void expectSameOctets(const Seq& a, const Seq& b) {
  ASSERT_EQ(a._length, b._length);
  if (a._length > 0) {
    EXPECT_EQ(std::memcmp(a._buffer, b._buffer, a._length * sizeof(*a._buffer)), 0);
  }
}

void expectPose(const gridgaze_Pose2& a, const gridgaze_Pose2& b) {
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.theta, b.theta);
}

TEST(RoundTrip, PerceptsCarryEveryFieldOfACameraFrame) {
  grid::CameraFrame frame;
  frame.time = 12.345;
  frame.head = {0.3, 0.6, 0.01, 0.02, -0.5, 0.25};
  frame.fieldOfView.corners = {Eigen::Vector2d(0.5, 0.2), Eigen::Vector2d(0.5, -0.2),
                               Eigen::Vector2d(3.0, -1.5), Eigen::Vector2d(3.0, 1.5)};
  frame.fieldOfView.upperClipped = true;
  frame.scanlines = {{grid::PerceptClass::Obstacle, {0.5, 0.1}, {1.2, 0.3}},
                     {grid::PerceptClass::Partial, {0.5, 0.0}, {0.5, 0.0}},
                     {grid::PerceptClass::Free, {0.5, -0.1}, {4.5, -0.9}}};
  const auto sent = toDds(frame, kRobot, 77);
  ASSERT_FALSE(validate(*sent));
  const auto got = roundTrip<TopicId::Percepts>(kRoundTripPercepts, *sent);
  EXPECT_EQ(got->team, kRobot.team);
  EXPECT_EQ(got->robot, kRobot.robot);
  EXPECT_EQ(got->frame, 77U);
  ASSERT_FALSE(validate(*got));
  const grid::CameraFrame back = fromDds(*got);
  EXPECT_EQ(back.time, frame.time);
  EXPECT_EQ(back.head.pan, frame.head.pan);
  EXPECT_EQ(back.head.tilt, frame.head.tilt);
  EXPECT_EQ(back.head.panStdDev, frame.head.panStdDev);
  EXPECT_EQ(back.head.tiltStdDev, frame.head.tiltStdDev);
  EXPECT_EQ(back.head.panVelocity, frame.head.panVelocity);
  EXPECT_EQ(back.head.tiltVelocity, frame.head.tiltVelocity);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(back.fieldOfView.corners[i], frame.fieldOfView.corners[i]) << i;
  }
  EXPECT_TRUE(back.fieldOfView.upperClipped);
  ASSERT_EQ(back.scanlines.size(), frame.scanlines.size());
  for (std::size_t i = 0; i < frame.scanlines.size(); ++i) {
    EXPECT_EQ(back.scanlines[i].kind, frame.scanlines[i].kind) << i;
    EXPECT_EQ(back.scanlines[i].start, frame.scanlines[i].start) << i;
    EXPECT_EQ(back.scanlines[i].point, frame.scanlines[i].point) << i;
  }
}

TEST(RoundTrip, RobotStateCarriesPoseCovarianceReliabilityAndFlags) {
  grid::RobotState state;
  state.time = 3.5;
  state.pose = {1.25, -0.75, 2.0};
  state.covariance << 0.04, 0.001, 0.002, 0.001, 0.09, 0.003, 0.002, 0.003, 0.01;
  state.localizationReliability = 0.8;
  state.fallen = true;
  state.poseJumped = true;
  const auto got = roundTrip<TopicId::RobotState>(kRoundTripRobotState, toDds(state, kRobot));
  EXPECT_EQ(got->team, kRobot.team);
  EXPECT_EQ(got->robot, kRobot.robot);
  ASSERT_FALSE(validate(*got));
  const grid::RobotState back = fromDds(*got);
  EXPECT_EQ(back.time, state.time);
  EXPECT_EQ(back.pose.x, state.pose.x);
  EXPECT_EQ(back.pose.y, state.pose.y);
  EXPECT_EQ(back.pose.theta, state.pose.theta);
  EXPECT_EQ(back.covariance, state.covariance);
  EXPECT_EQ(back.localizationReliability, state.localizationReliability);
  EXPECT_TRUE(back.fallen);
  EXPECT_TRUE(back.poseJumped);
}

TEST(RoundTrip, BallModelCarriesPositionVelocityCovarianceAndValidity) {
  grid::BallModel ball;
  ball.time = 8.0;
  ball.position = {1.5, -0.5};
  ball.velocity = {0.25, 0.125};
  ball.covariance << 0.02, 0.005, 0.005, 0.03;
  ball.validity = 0.6;
  const auto got = roundTrip<TopicId::Ball>(kRoundTripBall, toDds(ball, kRobot));
  ASSERT_FALSE(validate(*got));
  const grid::BallModel back = fromDds(*got);
  EXPECT_EQ(back.time, ball.time);
  EXPECT_EQ(back.position, ball.position);
  EXPECT_EQ(back.velocity, ball.velocity);
  EXPECT_EQ(back.covariance, ball.covariance);
  EXPECT_EQ(back.validity, ball.validity);
}

TEST(RoundTrip, GridCarriesGeometryEncodingAndEveryCell) {
  const grid::GridMapBase geometry =
      grid::GridMapBase::covering({-3.7, -2.7}, {7.4, 5.4}, 0.05);  // the default carpet
  std::vector<float> values(geometry.cellCount());
  for (std::size_t i = 0; i < values.size(); ++i) {
    values[i] = static_cast<float>(i % 101) / 100.0F;
  }
  const auto sent = toDds(gridgaze_GRID_OCCUPANCY, geometry, values, 4.25, kRobot);
  ASSERT_FALSE(validate(*sent));
  const auto got = roundTrip<TopicId::OccupancyMap>(kRoundTripGrid, *sent);
  ASSERT_FALSE(validate(*got));
  EXPECT_EQ(got->kind, gridgaze_GRID_OCCUPANCY);
  EXPECT_EQ(got->source_time, 4.25);
  EXPECT_EQ(got->width, 148U);
  EXPECT_EQ(got->height, 108U);
  EXPECT_EQ(got->resolution, 0.05);
  expectPose(got->origin, sent->origin);
  EXPECT_EQ(got->encoding, gridgaze_GRID_ENCODING_FLOAT32);
  EXPECT_EQ(gridValues(*got), values);
  const grid::GridMapBase back = gridGeometry(*got);
  EXPECT_TRUE(back.sameGeometry(geometry));
  EXPECT_TRUE(back.cellCentreToWorld({0, 0}).isApprox(geometry.cellCentreToWorld({0, 0})));
}

TEST(RoundTrip, TeamShareCarriesEveryField) {
  Sample<gridgaze_TeamShare> s;
  s->version = gridgaze_TEAM_SHARE_VERSION;
  s->team = kRobot.team;
  s->robot = kRobot.robot;
  s->sequence_number = 41;
  s->source_time = 20.5;
  s->pose = {0.5, 1.0, -0.25};
  s->localization_reliability = 0.9;
  s->width = 37;
  s->height = 27;
  s->resolution = 0.2;
  s->origin = {-3.7, -2.7, 0.0};
  s->encoding = gridgaze_GRID_ENCODING_UINT8_ZSTD;
  s->ball = {0.75F, 0.25F, {0.5F, -1.5F}, {1.0F, 0.0F}, {0.01F, 0.002F, 0.02F}};
  const std::vector<std::uint8_t> payload{0x28, 0xB5, 0x2F, 0xFD, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  assignSequence(s->payload, std::span<const std::uint8_t>(payload));
  ASSERT_FALSE(validate(*s));
  const auto got = roundTrip<TopicId::TeamShare>(kRoundTripTeamShare, *s);
  EXPECT_EQ(got->version, s->version);
  EXPECT_EQ(got->team, s->team);
  EXPECT_EQ(got->robot, s->robot);
  EXPECT_EQ(got->sequence_number, 41U);
  EXPECT_EQ(got->source_time, 20.5);
  expectPose(got->pose, s->pose);
  EXPECT_EQ(got->localization_reliability, 0.9);
  EXPECT_EQ(got->width, 37U);
  EXPECT_EQ(got->height, 27U);
  EXPECT_EQ(got->resolution, 0.2);
  expectPose(got->origin, s->origin);
  EXPECT_EQ(got->encoding, gridgaze_GRID_ENCODING_UINT8_ZSTD);
  EXPECT_EQ(got->ball.validity, 0.75F);
  EXPECT_EQ(got->ball.age, 0.25F);
  EXPECT_EQ(got->ball.position[1], -1.5F);
  EXPECT_EQ(got->ball.velocity[0], 1.0F);
  EXPECT_EQ(got->ball.covariance[1], 0.002F);
  EXPECT_EQ(got->ball.covariance[2], 0.02F);
  expectSameOctets(got->payload, s->payload);
}

TEST(RoundTrip, GazeCommandCarriesTargetAndRankedCandidates) {
  Sample<gridgaze_GazeCommand> s;
  s->team = kRobot.team;
  s->robot = kRobot.robot;
  s->source_time = 6.0;
  s->sequence_number = 9;
  s->behavior = gridgaze_HEAD_LOOK_AT_BALL;
  s->target = {2.0, 0.5};
  s->pan = 0.4;
  s->tilt = 0.7;
  const std::vector<gridgaze_GazeCandidate> candidates{{{2.0, 0.5}, 0.4, 0.7, 0.95, 0.8, 0.6},
                                                       {{1.0, -1.0}, -0.8, 0.9, 0.7, 0.5, 0.4}};
  assignSequence(s->candidates, std::span<const gridgaze_GazeCandidate>(candidates));
  ASSERT_FALSE(validate(*s));
  const auto got = roundTrip<TopicId::GazeCommand>(kRoundTripGaze, *s);
  EXPECT_EQ(got->source_time, 6.0);
  EXPECT_EQ(got->sequence_number, 9U);
  EXPECT_EQ(got->behavior, gridgaze_HEAD_LOOK_AT_BALL);
  EXPECT_EQ(got->target.x, 2.0);
  EXPECT_EQ(got->target.y, 0.5);
  EXPECT_EQ(got->pan, 0.4);
  EXPECT_EQ(got->tilt, 0.7);
  const auto back = elements(got->candidates);
  ASSERT_EQ(back.size(), 2U);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back[i].target.x, candidates[i].target.x);
    EXPECT_EQ(back[i].target.y, candidates[i].target.y);
    EXPECT_EQ(back[i].pan, candidates[i].pan);
    EXPECT_EQ(back[i].tilt, candidates[i].tilt);
    EXPECT_EQ(back[i].entropy, candidates[i].entropy);
    EXPECT_EQ(back[i].weight, candidates[i].weight);
    EXPECT_EQ(back[i].fove, candidates[i].fove);
  }
}

TEST(RoundTrip, ParamRequestCarriesEveryField) {
  gridgaze_ParamRequest s{};
  s.team = kRobot.team;
  s.robot = kRobot.robot;
  s.request_id = 1234;
  assignString(s.requester, "test@host:1");
  assignString(s.service, "mapper");
  assignString(s.name, "max-beam-length");
  assignString(s.value, "3000");
  ASSERT_FALSE(validate(s));
  const auto got = roundTrip<TopicId::ParamRequest>(kRoundTripParamRequest, s);
  EXPECT_EQ(got->request_id, 1234U);
  EXPECT_EQ(stringOf(got->requester), "test@host:1");
  EXPECT_EQ(stringOf(got->service), "mapper");
  EXPECT_EQ(stringOf(got->name), "max-beam-length");
  EXPECT_EQ(stringOf(got->value), "3000");
}

TEST(RoundTrip, ParamReplyCarriesEveryField) {
  gridgaze_ParamReply s{};
  s.team = kRobot.team;
  s.robot = kRobot.robot;
  s.request_id = 99;
  assignString(s.requester, "test@host:1");
  assignString(s.service, "gaze");
  assignString(s.name, "number-of-particles");
  s.accepted = false;
  assignString(s.value, "5");
  assignString(s.message, "must be at least 1");
  ASSERT_FALSE(validate(s));
  const auto got = roundTrip<TopicId::ParamReply>(kRoundTripParamReply, s);
  EXPECT_EQ(got->request_id, 99U);
  EXPECT_EQ(stringOf(got->requester), "test@host:1");
  EXPECT_EQ(stringOf(got->service), "gaze");
  EXPECT_EQ(stringOf(got->name), "number-of-particles");
  EXPECT_FALSE(got->accepted);
  EXPECT_EQ(stringOf(got->value), "5");
  EXPECT_EQ(stringOf(got->message), "must be at least 1");
}

TEST(RoundTrip, ServiceStatusCarriesCycleTimesCountsRejectionsStatsAndChanges) {
  Sample<gridgaze_ServiceStatus> s;
  s->team = kRobot.team;
  s->robot = kRobot.robot;
  assignString(s->service, "mapper");
  s->source_time = 30.0;
  s->cycles = 900;
  s->cycle_time_min = 0.001;
  s->cycle_time_median = 0.004;
  s->cycle_time_max = 0.02;
  s->samples_received = 910;
  s->samples_rejected = 3;
  const auto rejections = resizeSequence(s->rejections, 2);
  assignString(rejections[0].reason, reason::kNonFinite);
  rejections[0].count = 2;
  assignString(rejections[1].reason, reason::kDataSizeMismatch);
  rejections[1].count = 1;
  const auto stats = resizeSequence(s->stats, 2);
  assignString(stats[0].name, "shares_sent");
  stats[0].value = 40;
  assignString(stats[1].name, "share_bytes_per_second");
  stats[1].value = std::uint64_t{1} << 40;  // a value beyond 32 bits comes through whole
  const auto changes = resizeSequence(s->parameter_changes, 1);
  changes[0].source_time = 12.0;
  assignString(changes[0].name, "max-age");
  assignString(changes[0].value, "4000");
  ASSERT_FALSE(validate(*s));
  const auto got = roundTrip<TopicId::Status>(kRoundTripStatus, *s);
  EXPECT_EQ(stringOf(got->service), "mapper");
  EXPECT_EQ(got->source_time, 30.0);
  EXPECT_EQ(got->cycles, 900U);
  EXPECT_EQ(got->cycle_time_min, 0.001);
  EXPECT_EQ(got->cycle_time_median, 0.004);
  EXPECT_EQ(got->cycle_time_max, 0.02);
  EXPECT_EQ(got->samples_received, 910U);
  EXPECT_EQ(got->samples_rejected, 3U);
  const auto r = elements(got->rejections);
  ASSERT_EQ(r.size(), 2U);
  EXPECT_EQ(stringOf(r[0].reason), reason::kNonFinite);
  EXPECT_EQ(r[0].count, 2U);
  EXPECT_EQ(stringOf(r[1].reason), reason::kDataSizeMismatch);
  EXPECT_EQ(r[1].count, 1U);
  const auto v = elements(got->stats);
  ASSERT_EQ(v.size(), 2U);
  EXPECT_EQ(stringOf(v[0].name), "shares_sent");
  EXPECT_EQ(v[0].value, 40U);
  EXPECT_EQ(stringOf(v[1].name), "share_bytes_per_second");
  EXPECT_EQ(v[1].value, std::uint64_t{1} << 40);
  const auto c = elements(got->parameter_changes);
  ASSERT_EQ(c.size(), 1U);
  EXPECT_EQ(c[0].source_time, 12.0);
  EXPECT_EQ(stringOf(c[0].name), "max-age");
  EXPECT_EQ(stringOf(c[0].value), "4000");
}

TEST(RoundTrip, RosOccupancyGridHasTheRosTypeNameAndEveryField) {
  EXPECT_STREQ(DdsType<nav_msgs_msg_dds__OccupancyGrid_>::descriptor().m_typename,
               "nav_msgs::msg::dds_::OccupancyGrid_");
  EXPECT_EQ(DdsType<nav_msgs_msg_dds__OccupancyGrid_>::descriptor().m_nkeys, 0U);
  const grid::GridMapBase geometry = grid::GridMapBase::covering({-3.7, -2.7}, {1.0, 0.5}, 0.25);
  // 0.52 lies between table 6.1's free (0.45) and occupied (0.55) thresholds: unknown, -1.
  const std::vector<float> p{0.0F, 0.5F, 1.0F, 0.52F, 0.56F, 0.999F, 0.44F, 0.5F};
  ASSERT_EQ(geometry.cellCount(), p.size());
  const auto sent = toRosMap(geometry, p, 5.25);
  ASSERT_FALSE(validate(*sent));
  const auto got = roundTrip<TopicId::RosMap>(kRoundTripRosMap, *sent);
  ASSERT_FALSE(validate(*got));
  EXPECT_EQ(got->header.stamp.sec, 5);
  EXPECT_EQ(got->header.stamp.nanosec, 250000000U);
  EXPECT_EQ(stringOf(got->header.frame_id), "map");
  EXPECT_EQ(got->info.map_load_time.sec, 5);
  EXPECT_EQ(got->info.resolution, 0.25F);
  EXPECT_EQ(got->info.width, 4U);
  EXPECT_EQ(got->info.height, 2U);
  EXPECT_DOUBLE_EQ(got->info.origin.position.x, -3.7);
  EXPECT_DOUBLE_EQ(got->info.origin.position.y, -2.7);
  EXPECT_EQ(got->info.origin.position.z, 0.0);
  EXPECT_DOUBLE_EQ(got->info.origin.orientation.w, 1.0);
  EXPECT_DOUBLE_EQ(got->info.origin.orientation.z, 0.0);
  const auto cells = elements(got->data);
  const std::vector<std::int8_t> expected{0, -1, 100, -1, 56, 100, 44, -1};
  EXPECT_EQ(std::vector<std::int8_t>(cells.begin(), cells.end()), expected);
}

// rt/tf: the pose estimate (1.5, -2.0, π/2) of robot 3 of team 2 at 7.125 s is the transform
// map -> team2/robot3/base_link with translation (1.5, -2.0, 0) and the yaw quaternion
// (0, 0, sin π/4, cos π/4) = (0, 0, 0.70711, 0.70711); stamp 7 s + 125000000 ns.
TEST(RosTf, TransformIsThePoseEstimateFromMapToTheRobotsBaseLink) {
  const auto tf = toRosTf(grid::Pose2{1.5, -2.0, std::numbers::pi / 2.0}, 7.125, RobotId{2, 3});
  const auto transforms = elements(tf->transforms);
  ASSERT_EQ(transforms.size(), 1U);
  const auto& t = transforms[0];
  EXPECT_EQ(stringOf(t.header.frame_id), "map");
  EXPECT_EQ(stringOf(t.child_frame_id), "team2/robot3/base_link");
  EXPECT_EQ(t.header.stamp.sec, 7);
  EXPECT_EQ(t.header.stamp.nanosec, 125000000U);
  EXPECT_DOUBLE_EQ(t.transform.translation.x, 1.5);
  EXPECT_DOUBLE_EQ(t.transform.translation.y, -2.0);
  EXPECT_EQ(t.transform.translation.z, 0.0);
  EXPECT_EQ(t.transform.rotation.x, 0.0);
  EXPECT_EQ(t.transform.rotation.y, 0.0);
  EXPECT_NEAR(t.transform.rotation.z, 0.7071067811865476, 1e-15);
  EXPECT_NEAR(t.transform.rotation.w, 0.7071067811865476, 1e-15);
  EXPECT_EQ(DdsType<tf2_msgs_msg_dds__TFMessage_>::descriptor().m_nkeys, 0U);
}

TEST(RoundTrip, LoanedTakeSeesTheSameSampleWithoutCopies) {
  Participant participant({.domain = kLoans, .id = kRobot, .service = "test"});
  auto reader = makeReader<TopicId::Percepts>(participant);
  auto writer = makeWriter<TopicId::Percepts>(participant);
  grid::CameraFrame frame;
  frame.time = 1.0;
  frame.fieldOfView.corners.fill(Eigen::Vector2d::Zero());  // corners{} leaves them unset
  frame.scanlines.resize(100);
  writer.write(*toDds(frame, kRobot, 5));
  WaitSet waitset(participant);
  waitset.attach(reader.dataCondition(), 1);
  ASSERT_EQ(waitset.wait(5s).size(), 1U);
  std::size_t lines = 0;
  EXPECT_EQ(reader.takeLoaned([&](const gridgaze_Percepts& s, const dds_sample_info_t& info) {
    EXPECT_TRUE(info.valid_data);
    lines = s.scanlines._length;
  }),
            1U);
  EXPECT_EQ(lines, 100U);
}

}  // namespace
}  // namespace gridgaze::dds::test
