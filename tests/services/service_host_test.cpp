// ServiceHost and Outbox in one process (issue 17: no exception from DDS ends a service): a
// handler whose DDS call fails is counted and the loop goes on; a write that fails for a
// transient reason is written again at the next cycle, one that Cyclone refuses for what it is
// is counted and dropped.
#include "service/service_host.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "dds/error.hpp"
#include "dds/reader.hpp"
#include "dds/waitset.hpp"
#include "dds/writer.hpp"

namespace gridgaze::service {
namespace {

namespace gdds = gridgaze::dds;
// Away from the other suites' domains (tests/dds/support.hpp: 190 and up; tests/services: 61-79).
constexpr std::uint32_t kDomain = 180;

class ServiceHostTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string uri =
        "file://" + std::string(GRIDGAZE_CONFIG_DIR) + "/cyclonedds-loopback.xml";
    setenv("CYCLONEDDS_URI", uri.c_str(), 1);
  }
  static ServiceOptions options() {
    ServiceOptions o;
    o.domain = kDomain;
    return o;
  }
  std::uint64_t stat(const std::string& name) {
    const auto& stats = host.status().stats();
    const auto it = stats.find(name);
    return it == stats.end() ? 0 : it->second;
  }

  ServiceHost host{options(), "mapper", {1, 1}};
};

TEST_F(ServiceHostTest, AFailingDdsCallInAHandlerIsCountedAndTheLoopGoesOn) {
  gdds::GuardCondition wake(host.participant());
  int calls = 0;
  host.on(wake.handle(), [&] {
    wake.reset();
    if (++calls <= 2) {
      wake.trigger();  // the next cycle calls again
      throw gdds::Error("dds_take gridgaze/percepts", DDS_RETCODE_ERROR);
    }
    host.stop();
  });
  wake.trigger();
  host.run();  // would end with the exception of the first call without the guard
  EXPECT_EQ(calls, 3);
  EXPECT_EQ(stat("dds_take_failed"), 2U);
  EXPECT_EQ(host.status().rejectedCount(), 0U);  // a failed call is not a rejected sample
}

TEST_F(ServiceHostTest, AnExceptionThatIsNotFromDdsStillEndsTheService) {
  gdds::GuardCondition wake(host.participant());
  host.on(wake.handle(), [&] { throw std::logic_error("a bug"); });
  wake.trigger();
  EXPECT_THROW(host.run(), std::logic_error);
}

// Fails the first `failures` writes with `code`, then records what it writes.
struct FlakyWriter {
  explicit FlakyWriter(int failing, dds_return_t failure = DDS_RETCODE_TIMEOUT)
      : failures(failing), code(failure) {}
  int failures;
  dds_return_t code;
  std::vector<double> written;
  void write(const gridgaze_RobotState& sample) {
    if (failures > 0) {
      --failures;
      throw gdds::Error("dds_write gridgaze/robot_state", code);
    }
    written.push_back(sample.source_time);
  }
};

gdds::Sample<gridgaze_RobotState> stateAt(double time) {
  gdds::Sample<gridgaze_RobotState> s;
  s->source_time = time;
  return s;
}

TEST_F(ServiceHostTest, AWriteThatTimedOutIsWrittenAtTheNextCycle) {
  FlakyWriter writer(2);
  Outbox<gridgaze_RobotState, FlakyWriter> outbox(host, writer);
  EXPECT_FALSE(outbox.send(stateAt(1.0)));
  EXPECT_TRUE(outbox.pending());
  EXPECT_FALSE(outbox.retry());  // the second failure
  EXPECT_TRUE(outbox.retry());
  EXPECT_FALSE(outbox.pending());
  EXPECT_EQ(writer.written, (std::vector<double>{1.0}));
  EXPECT_EQ(stat("dds_write_failed"), 2U);
}

TEST_F(ServiceHostTest, ANewerSampleReplacesOneThatWaits) {
  FlakyWriter writer(2);
  Outbox<gridgaze_RobotState, FlakyWriter> outbox(host, writer);
  EXPECT_FALSE(outbox.send(stateAt(1.0)));
  EXPECT_FALSE(outbox.send(stateAt(2.0)));  // fails too, and 1.0 is gone
  EXPECT_TRUE(outbox.retry());
  EXPECT_EQ(writer.written, (std::vector<double>{2.0}));
}

TEST_F(ServiceHostTest, TheLoopRetriesAWaitingWriteOnItsOwn) {
  FlakyWriter writer(1);
  Outbox<gridgaze_RobotState, FlakyWriter> outbox(host, writer);
  EXPECT_FALSE(outbox.send(stateAt(3.0)));
  gdds::GuardCondition wake(host.participant());
  host.on(wake.handle(), [&] {
    wake.reset();
    host.stop();
  });
  wake.trigger();
  host.run();  // its first cycle retries before it handles the stop
  EXPECT_EQ(writer.written, (std::vector<double>{3.0}));
}

TEST_F(ServiceHostTest, ASampleCycloneRefusesIsCountedAndDropped) {
  FlakyWriter writer(1, DDS_RETCODE_BAD_PARAMETER);
  Outbox<gridgaze_RobotState, FlakyWriter> outbox(host, writer);
  EXPECT_FALSE(outbox.send(stateAt(4.0)));
  EXPECT_FALSE(outbox.pending());  // it would be refused again
  EXPECT_TRUE(outbox.retry());
  EXPECT_TRUE(writer.written.empty());
  EXPECT_EQ(stat("dds_write_failed"), 1U);
}

// The real writer: Cyclone refuses a sequence over its IDL bound when it serialises the sample.
TEST_F(ServiceHostTest, CycloneRefusesASequenceOverItsBoundAndTheOutboxDropsIt) {
  auto writer = gdds::makeWriter<gdds::TopicId::Status>(host.participant());
  gdds::Sample<gridgaze_ServiceStatus> status;
  status->team = 1;
  status->robot = 1;
  std::snprintf(status->service, sizeof status->service, "probe");
  const std::uint32_t over = gridgaze_SERVICE_STATUS_MAX_STATS + 1;
  status->stats._buffer = dds_sequence_gridgaze_StatValue_allocbuf(over);
  status->stats._length = over;
  status->stats._maximum = over;
  status->stats._release = true;
  for (std::uint32_t i = 0; i < over; ++i) {
    std::snprintf(status->stats._buffer[i].name, sizeof status->stats._buffer[i].name, "s%u", i);
  }
  Outbox<gridgaze_ServiceStatus> outbox(host, writer);
  EXPECT_FALSE(outbox.send(std::move(status)));
  EXPECT_FALSE(outbox.pending());
  EXPECT_EQ(stat("dds_write_failed"), 1U);
}

}  // namespace
}  // namespace gridgaze::service
