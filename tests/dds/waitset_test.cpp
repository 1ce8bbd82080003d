// Service loops block on waitsets: a guard condition wakes a waiting loop (how a service is
// asked to stop), data wakes it, a quiet waitset times out, and SIGTERM reaches the loop of a
// process through StopOnSignal.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <future>
#include <thread>

#include "dds/reader.hpp"
#include "dds/writer.hpp"
#include "support.hpp"

namespace gridgaze::dds::test {
namespace {

enum Tag : dds_attach_t { kStop = 1, kData = 2 };

TEST(WaitSet, AGuardConditionWakesAWaitingLoop) {
  Participant participant({.domain = kGuardCondition, .id = {1, 1}, .service = "test"});
  GuardCondition stop(participant);
  WaitSet waitset(participant);
  waitset.attach(stop.handle(), kStop);
  EXPECT_FALSE(stop.triggered());

  // The loop a service runs: wait, handle what woke it, until asked to stop.
  auto loop = std::async(std::launch::async, [&] {
    const auto start = std::chrono::steady_clock::now();
    for (;;) {
      const auto woken = waitset.wait(30s);
      if (std::find(woken.begin(), woken.end(), kStop) != woken.end()) {
        return std::chrono::steady_clock::now() - start;
      }
      if (std::chrono::steady_clock::now() - start > 30s) {
        return std::chrono::steady_clock::duration::max();
      }
    }
  });
  stop.trigger();
  ASSERT_EQ(loop.wait_for(10s), std::future_status::ready) << "the loop did not wake";
  EXPECT_LT(loop.get(), 10s);
  EXPECT_TRUE(stop.triggered());
  stop.reset();
  EXPECT_FALSE(stop.triggered());
  EXPECT_TRUE(waitset.wait(20ms).empty()) << "a reset guard must not wake the waitset";
}

TEST(WaitSet, DataWakesTheLoopWithTheReadersTag) {
  Participant participant({.domain = kDataCondition, .id = {1, 1}, .service = "test"});
  auto reader = makeReader<TopicId::Ball>(participant);
  auto writer = makeWriter<TopicId::Ball>(participant);
  GuardCondition stop(participant);
  WaitSet waitset(participant);
  waitset.attach(stop.handle(), kStop);
  waitset.attach(reader.dataCondition(), kData);
  EXPECT_TRUE(waitset.wait(20ms).empty());
  gridgaze_BallModel ball{};
  ball.team = 1;
  ball.robot = 1;
  ball.validity = 0.5;
  writer.write(ball);
  const auto woken = waitset.wait(5s);
  ASSERT_EQ(woken, std::vector<dds_attach_t>{kData});
  EXPECT_EQ(reader.take().size(), 1U);
  EXPECT_TRUE(waitset.wait(20ms).empty()) << "taken samples must not keep the condition set";
}

TEST(WaitSet, SigtermStopsTheLoopOfAServiceThroughStopOnSignal) {
  Child child({helperPath(), "stop-on-signal", std::to_string(kStopOnSignal)});
  ASSERT_EQ(child.readLine(10s), "ready");
  child.kill(SIGTERM);
  EXPECT_EQ(child.readLine(10s), "stopped");
  const auto status = child.wait(10s);
  ASSERT_TRUE(status.has_value());
  ASSERT_TRUE(WIFEXITED(*status)) << "the process died of the signal instead of stopping";
  EXPECT_EQ(WEXITSTATUS(*status), 0);
}

}  // namespace
}  // namespace gridgaze::dds::test
