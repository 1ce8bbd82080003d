// StatusReporter's reports as a reader receives them: rejections and stats travel in their own
// sequences (a stat is never counted as a rejection), both in key order and cut at their
// bounds, and the report passes validation.
#include <gtest/gtest.h>

#include <optional>
#include <stdexcept>
#include <string>

#include "dds/convert.hpp"
#include "service/status.hpp"
#include "support.hpp"

namespace gridgaze::dds::test {
namespace {

constexpr RobotId kRobot{1, 3};

// Publishes one report of `status` and returns it as a reader of the robot took it.
std::optional<Sample<gridgaze_ServiceStatus>> published(Participant& participant,
                                                        service::StatusReporter& status) {
  auto reader = makeReader<TopicId::Status>(participant, kRobot);
  status.publish();
  auto received = takeWithin(participant, reader, 1, 5s);
  EXPECT_EQ(received.size(), 1U);
  if (received.empty() || !received[0].valid()) {
    return std::nullopt;
  }
  return std::move(received[0].sample);
}

TEST(StatusReporter, StatsTravelApartFromRejections) {
  Participant participant({.domain = kStatusReporterStats, .id = kRobot, .service = "mapper"});
  service::StatusReporter status(participant, "mapper");
  status.received(5);
  status.rejected(std::string(reason::kNonFinite));
  status.rejected(std::string(reason::kNonFinite));
  status.setStat("shares_sent", 12);
  status.setStat("occupied_cells", 3);
  status.setStat("shares_sent", 13);  // the latest value wins
  status.setStat("clock_restarts", 1);
  EXPECT_EQ(status.stats().size(), 3U);
  EXPECT_EQ(status.rejectedCount(), 2U);

  const auto received = published(participant, status);
  ASSERT_TRUE(received);
  const gridgaze_ServiceStatus* got = received->get();
  EXPECT_FALSE(validate(*got));
  EXPECT_EQ(got->samples_received, 5U);
  EXPECT_EQ(got->samples_rejected, 2U);
  const auto rejections = elements(got->rejections);
  ASSERT_EQ(rejections.size(), 1U);
  EXPECT_EQ(stringOf(rejections[0].reason), reason::kNonFinite);
  EXPECT_EQ(rejections[0].count, 2U);
  const auto stats = elements(got->stats);
  ASSERT_EQ(stats.size(), 3U);
  EXPECT_EQ(stringOf(stats[0].name), "clock_restarts");
  EXPECT_EQ(stats[0].value, 1U);
  EXPECT_EQ(stringOf(stats[1].name), "occupied_cells");
  EXPECT_EQ(stats[1].value, 3U);
  EXPECT_EQ(stringOf(stats[2].name), "shares_sent");
  EXPECT_EQ(stats[2].value, 13U);
}

TEST(StatusReporter, MoreStatsThanTheBoundSendTheFirstInKeyOrder) {
  Participant participant({.domain = kStatusReporterBound, .id = kRobot, .service = "gaze"});
  service::StatusReporter status(participant, "gaze");
  constexpr std::size_t kKeys = gridgaze_SERVICE_STATUS_MAX_STATS + 6;
  for (std::size_t i = 0; i < kKeys; ++i) {
    // Four digits each, so that key order is number order.
    status.setStat("stat_" + std::to_string(1000 + i), i);
  }
  const auto received = published(participant, status);
  ASSERT_TRUE(received);
  const gridgaze_ServiceStatus* got = received->get();
  EXPECT_FALSE(validate(*got));
  const auto stats = elements(got->stats);
  ASSERT_EQ(stats.size(), gridgaze_SERVICE_STATUS_MAX_STATS);
  for (std::size_t i = 0; i < stats.size(); ++i) {
    EXPECT_EQ(stats[i].value, i);
  }
  EXPECT_TRUE(elements(got->rejections).empty());
}

TEST(StatusReporter, AnEmptyStatKeyIsRefused) {
  Participant participant({.domain = kStatusReporterEmptyKey, .id = kRobot, .service = "world"});
  service::StatusReporter status(participant, "world");
  EXPECT_THROW(status.setStat("", 1), std::invalid_argument);
  EXPECT_TRUE(status.stats().empty());
}

}  // namespace
}  // namespace gridgaze::dds::test
