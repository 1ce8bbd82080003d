// gridgaze-view's page data (issue 18 item 1): JSON, base64 grids, the pictures taken from the
// samples, the rate meter and the events, against numbers worked out by hand.
#include "view/view_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "grid/map_object.hpp"
#include "view/event_hub.hpp"
#include "view/view_page.hpp"

namespace gridgaze::view {
namespace {

std::vector<std::uint8_t> bytesOf(const char* text) {
  return {text, text + std::strlen(text)};
}

TEST(ViewJson, Base64FollowsRfc4648WithPadding) {
  // RFC 4648 section 10's vectors: "M" 0x4D = 010011|01 0000 -> T Q = =; "Ma" -> TWE=; "Man" ->
  // TWFu.
  EXPECT_EQ(base64(bytesOf("")), "");
  EXPECT_EQ(base64(bytesOf("M")), "TQ==");
  EXPECT_EQ(base64(bytesOf("Ma")), "TWE=");
  EXPECT_EQ(base64(bytesOf("Man")), "TWFu");
  EXPECT_EQ(base64(bytesOf("foobar")), "Zm9vYmFy");
}

TEST(ViewJson, CellOctetsRoundClampAndZeroWhatIsNotANumber) {
  // 255 * 0.5 = 127.5 -> 128 (round half away from zero); 255 * 0.002 = 0.51 -> 1.
  const std::vector<float> values{
      0.0F, 0.5F, 1.0F, 1.2F, -0.1F, std::numeric_limits<float>::quiet_NaN(), 0.002F};
  EXPECT_EQ(cellOctets(values), (std::vector<std::uint8_t>{0, 128, 255, 255, 0, 0, 1}));
}

TEST(ViewJson, StringsAreEscapedAndNumbersWithoutNaN) {
  EXPECT_EQ(jsonString("a\"b\\c\n\x01"), "\"a\\\"b\\\\c\\n\\u0001\"");
  EXPECT_EQ(jsonNumber(1.5), "1.5");
  EXPECT_EQ(jsonNumber(-0.001), "-0.001");
  EXPECT_EQ(jsonNumber(std::numeric_limits<double>::quiet_NaN()), "null");
  EXPECT_EQ(jsonNumber(std::numeric_limits<double>::infinity()), "null");
}

TEST(ViewJson, GridCarriesGeometryScaleAndOctets) {
  // Three cells 0, 0.5, 1 -> octets 0x00 0x80 0xFF = 000000 001000 000011 111111 -> "AID/".
  Eigen::Isometry2d worldTmap = Eigen::Isometry2d::Identity();
  worldTmap.translation() = Eigen::Vector2d(-3.7, -2.7);
  const grid::GridMapBase geometry(3, 1, 0.05, worldTmap.inverse());
  const std::vector<float> values{0.0F, 0.5F, 1.0F};
  EXPECT_EQ(gridJson(geometry, values, 12.5, 3.0),
            "{\"width\":3,\"height\":1,\"resolution\":0.05,\"origin\":[-3.7,-2.7,0],"
            "\"time\":12.5,\"scale\":3,\"cells\":\"AID/\"}");
}

TEST(ViewJson, FieldHasTheLinesOfTable21) {
  // Defaults 6 m x 4 m: outline (4) + centre line + 2 x 3 goal-area sides = 11 segments; the
  // carpet is 6 + 2 x 0.7 = 7.4 m by 4 + 2 x 0.7 = 5.4 m from (-3.7, -2.7); circle r = 0.6 m.
  const std::string json = fieldJson(grid::FieldGeometry{});
  EXPECT_NE(json.find("\"carpet\":{\"origin\":[-3.7,-2.7],\"size\":[7.4,5.4]}"), std::string::npos)
      << json;
  EXPECT_NE(json.find("\"lines\":[[-3,-2,3,-2],"), std::string::npos) << json;
  EXPECT_NE(json.find("[0,-2,0,2]"), std::string::npos);           // centre line
  EXPECT_NE(json.find("[-3,-1.5,-2.4,-1.5]"), std::string::npos);  // own goal area, 0.6 m deep
  EXPECT_NE(json.find("\"circles\":[[0,0,0.6]]"), std::string::npos);
  const std::string lines =
      json.substr(json.find("\"lines\""), json.find("\"circles\"") - json.find("\"lines\""));
  // One ']' per segment and the list's own.
  EXPECT_EQ(std::count(lines.begin(), lines.end(), ']') - 1, 11) << lines;
}

TEST(ViewPicture, FieldOfViewIsPlacedAtThePose) {
  // Pose (1, 2) facing +y (pi/2): robot-frame (1, 0) is 1 m ahead -> world (1, 3); (0, 1) is
  // 1 m to the left -> world (0, 2).
  const PoseView pose{1.0, 2.0, M_PI / 2, 1.0, false, 0.0};
  const auto world = fovInWorld(
      {Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1), Eigen::Vector2d(0, 0), Eigen::Vector2d(2, -1)},
      pose);
  EXPECT_NEAR(world[0].x(), 1.0, 1e-12);
  EXPECT_NEAR(world[0].y(), 3.0, 1e-12);
  EXPECT_NEAR(world[1].x(), 0.0, 1e-12);
  EXPECT_NEAR(world[1].y(), 2.0, 1e-12);
  EXPECT_NEAR(world[3].x(), 2.0, 1e-12);  // (2, -1): 2 ahead (+y), 1 right (+x)
  EXPECT_NEAR(world[3].y(), 4.0, 1e-12);
}

TEST(ViewPicture, FeedGivesPoseBallAndOnlyTeammatesAndOpponents) {
  gridgaze_GazeFeed feed{};
  feed.robot = 2;
  feed.robot_state.pose = {0.5, -1.0, 0.25};
  feed.robot_state.localization_reliability = 0.8;
  feed.ball.position = {1.0, 1.5};
  feed.ball.validity = 0.6;
  feed.team_ball = true;
  gridgaze_MapObjectState objects[3]{};
  objects[0].guid = grid::makeGuid(grid::MapObjectKind::Teammate, 1);
  objects[0].position = {2.0, 0.0};
  objects[0].size = {0.4, 0.4};
  objects[1].guid = grid::makeGuid(grid::MapObjectKind::Ball, 1);
  objects[2].guid = grid::makeGuid(grid::MapObjectKind::Opponent, 9);
  objects[2].position = {-1.0, 0.5};
  feed.objects._buffer = objects;
  feed.objects._length = 3;
  RobotPicture picture;
  picture.robot = 2;
  takeFeed(feed, picture);
  ASSERT_TRUE(picture.pose);
  EXPECT_EQ(picture.pose->theta, 0.25);
  ASSERT_TRUE(picture.gazeBall);
  EXPECT_TRUE(picture.gazeBall->team);
  ASSERT_EQ(picture.objects.size(), 2U);
  EXPECT_FALSE(picture.objects[0].opponent);
  EXPECT_TRUE(picture.objects[1].opponent);
  EXPECT_EQ(picture.objects[1].x, -1.0);

  gridgaze_GazeCommand command{};
  command.behavior = gridgaze_HEAD_LOOK_AT_BALL;
  command.target = {1.0, 1.5};
  gridgaze_GazeCandidate candidates[2]{};
  candidates[0].target = {1.0, 1.5};
  candidates[0].fove = 0.75;
  candidates[1].target = {-2.0, 0.0};
  command.candidates._buffer = candidates;
  command.candidates._length = 2;
  takeCommand(command, picture);
  const std::string json = robotJson(picture);
  EXPECT_NE(json.find("\"pose\":{\"x\":0.5,\"y\":-1,\"theta\":0.25,\"reliability\":0.8,"),
            std::string::npos)
      << json;
  EXPECT_NE(json.find("\"gazeBall\":{\"x\":1,\"y\":1.5,\"validity\":0.6,\"team\":true}"),
            std::string::npos);
  EXPECT_NE(json.find("\"behavior\":\"look_at_ball\",\"target\":[1,1.5]"), std::string::npos);
  EXPECT_NE(json.find("\"candidates\":[[1,1.5,0,0,0.75],[-2,0,0,0,0]]"), std::string::npos);
  EXPECT_EQ(json.find("\"fov\""), std::string::npos);  // no percepts yet
  EXPECT_EQ(json.find("\"ball\""), std::string::npos);
}

TEST(ViewStatus, RateIsCyclesOverArrivalTimeOfStatusesApart) {
  RateMeter meter(0.5);
  meter.add(100, 10.0);
  EXPECT_FALSE(meter.rate());
  meter.add(130, 11.0);  // 30 cycles in 1 s
  ASSERT_TRUE(meter.rate());
  EXPECT_DOUBLE_EQ(*meter.rate(), 30.0);
  meter.add(131, 11.2);  // 0.2 s after: too close, kept for nothing
  EXPECT_DOUBLE_EQ(*meter.rate(), 30.0);
  meter.add(190, 13.0);  // from (130, 11.0): 60 cycles in 2 s
  EXPECT_DOUBLE_EQ(*meter.rate(), 30.0);
  meter.add(250, 14.5);  // 60 in 1.5 s
  EXPECT_DOUBLE_EQ(*meter.rate(), 40.0);
  meter.add(5, 15.5);  // a restarted service counts from 0 again
  EXPECT_FALSE(meter.rate());
}

TEST(ViewStatus, StatusJsonHasCycleTimesInMillisecondsRejectionsAndStats) {
  gridgaze_ServiceStatus status{};
  status.robot = 3;
  std::strcpy(status.service, "mapper");
  status.cycles = 42;
  status.cycle_time_min = 0.0005;
  status.cycle_time_median = 0.0015;
  status.cycle_time_max = 0.004;
  status.samples_received = 100;
  status.samples_rejected = 3;
  gridgaze_RejectionCount rejections[1]{};
  std::strcpy(rejections[0].reason, "non_finite");
  rejections[0].count = 3;
  status.rejections._buffer = rejections;
  status.rejections._length = 1;
  gridgaze_StatValue stats[1]{};
  std::strcpy(stats[0].name, "latency_us_median");
  stats[0].value = 900;
  status.stats._buffer = stats;
  status.stats._length = 1;
  EXPECT_EQ(statusJson(status, 29.5),
            "{\"robot\":3,\"service\":\"mapper\",\"rate\":29.5,\"cycles\":42,\"time\":0,"
            "\"cycleMs\":[0.5,1.5,4],\"received\":100,\"rejected\":3,"
            "\"rejections\":{\"non_finite\":3},\"stats\":{\"latency_us_median\":900}}");
  EXPECT_NE(statusJson(status, std::nullopt).find("\"rate\":null"), std::string::npos);
}

TEST(ViewEvents, AMapIsSentToAConnectionOnceAndAgainWhenNewer) {
  Snapshot snapshot;
  snapshot.dynamicJson = "{\"a\":1}";
  snapshot.maps[{1, "occupancy"}] = {2, "{\"width\":1}"};
  std::map<std::pair<int, std::string>, std::uint64_t> seen;
  EXPECT_EQ(eventJson(snapshot, seen),
            "{\"a\":1,\"maps\":[{\"robot\":1,\"kind\":\"occupancy\",\"width\":1}]}");
  EXPECT_EQ(eventJson(snapshot, seen), "{\"a\":1,\"maps\":[]}");
  snapshot.maps[{1, "occupancy"}] = {5, "{\"width\":2}"};
  EXPECT_EQ(eventJson(snapshot, seen),
            "{\"a\":1,\"maps\":[{\"robot\":1,\"kind\":\"occupancy\",\"width\":2}]}");
  snapshot.dynamicJson.clear();
  EXPECT_EQ(eventJson(snapshot, seen), "{\"maps\":[]}");
}

TEST(ViewEvents, HubWakesReadersOnANewerSnapshotAndReleasesThemOnClose) {
  EventHub hub;
  EXPECT_EQ(hub.waitNewer(0, std::chrono::milliseconds(1)), nullptr);
  auto s = std::make_shared<Snapshot>();
  s->sequence = 3;
  hub.publish(s);
  EXPECT_EQ(hub.waitNewer(2, std::chrono::milliseconds(1)), s);
  EXPECT_EQ(hub.waitNewer(3, std::chrono::milliseconds(1)), nullptr);
  hub.close();
  EXPECT_TRUE(hub.closed());
  EXPECT_EQ(hub.waitNewer(0, std::chrono::seconds(5)), nullptr);  // at once, not after 5 s
}

TEST(ViewPage, PageCarriesTeamAndFieldAndNoPlaceholder) {
  const std::string page = pageHtml(7, "{\"lines\":[]}", 200);
  EXPECT_NE(page.find("team 7"), std::string::npos);
  EXPECT_NE(page.find("const FIELD = {\"lines\":[]};"), std::string::npos);
  EXPECT_EQ(page.find('@'), std::string::npos);
}

}  // namespace
}  // namespace gridgaze::view
