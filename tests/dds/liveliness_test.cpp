// A service that dies is noticed within about a second (DESIGN.md: a robot notices a teammate
// that died): a writer in a child process is killed with SIGKILL, and the reader learns it
// through the liveliness-changed status (waitset and listener) and the instance's state.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <atomic>

#include "dds/reader.hpp"
#include "support.hpp"

namespace gridgaze::dds::test {
namespace {

TEST(Liveliness, AKilledWriterIsReportedNotAliveWithinThreeSeconds) {
  const RobotId robot{1, 3};
  Participant participant({.domain = kLiveliness, .id = {1, 0}, .service = "monitor"});

  // Route 1: status on a waitset.
  auto reader = makeReader<TopicId::Status>(participant, robot);
  // Route 2: a listener, which here wakes the test through a guard condition.
  GuardCondition listenerFired(participant);
  std::atomic<std::uint32_t> listenerAlive{0};
  std::atomic<std::uint32_t> listenerNotAlive{0};
  ReaderOptions options;
  options.onLivelinessChanged = [&](const LivelinessStatus& s) {
    listenerAlive = s.alive;
    listenerNotAlive = s.notAlive;
    listenerFired.trigger();
  };
  auto listened = makeReader<TopicId::Status>(participant, robot, options);

  Child child({helperPath(), "writer", std::to_string(kLiveliness), "1", "3"});
  ASSERT_EQ(child.readLine(10s), "ready");

  WaitSet waitset(participant);
  waitset.attach(reader.statusCondition(), 1);
  auto waitUntil = [&](auto predicate, std::chrono::nanoseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!predicate()) {
      const auto now = std::chrono::steady_clock::now();
      if (now >= deadline) {
        return false;
      }
      (void)waitset.wait(deadline - now);
    }
    return true;
  };
  LivelinessStatus status;
  ASSERT_TRUE(waitUntil([&] { return (status = reader.liveliness()).alive == 1; }, 10s));
  const auto alive = takeWithin(participant, reader, 1, 5s);
  ASSERT_EQ(alive.size(), 1U);
  EXPECT_EQ(stringOf(alive[0].sample->service), "helper");

  child.kill(SIGKILL);
  const auto killedAt = std::chrono::steady_clock::now();
  const auto exit = child.wait(5s);
  ASSERT_TRUE(exit.has_value());
  EXPECT_TRUE(WIFSIGNALED(*exit));

  ASSERT_TRUE(waitUntil([&] { return (status = reader.liveliness()).alive == 0; }, 3s))
      << "liveliness still alive 3 s after SIGKILL";
  const auto noticed = std::chrono::steady_clock::now() - killedAt;
  EXPECT_LE(noticed, 3s);
  RecordProperty(
      "noticed_ms",
      static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(noticed).count()));

  // Which robot died: the instance's end arrives as an invalid sample carrying the key.
  WaitSet dataWait(participant);
  dataWait.attach(reader.dataCondition(), 3);
  std::optional<Received<gridgaze_ServiceStatus>> ended;
  for (const auto until = std::chrono::steady_clock::now() + 3s; !ended;) {
    for (auto& r : reader.take()) {
      if (!r.valid()) {
        ended = std::move(r);
      }
    }
    const auto now = std::chrono::steady_clock::now();
    if (ended || now >= until) {
      break;
    }
    (void)dataWait.wait(until - now);
  }
  ASSERT_TRUE(ended.has_value()) << "no instance state change within 3 s";
  EXPECT_NE(ended->info.instance_state, DDS_ALIVE_INSTANCE_STATE);
  EXPECT_EQ(ended->sample->team, robot.team);
  EXPECT_EQ(ended->sample->robot, robot.robot);
  EXPECT_EQ(stringOf(ended->sample->service), "helper");

  // The listener saw the same change; it wakes us through its guard condition (bounded).
  WaitSet listenerWait(participant);
  listenerWait.attach(listenerFired.handle(), 2);
  for (const auto until = std::chrono::steady_clock::now() + 3s;
       !(listenerAlive == 0 && listenerNotAlive > 0);) {
    const auto now = std::chrono::steady_clock::now();
    ASSERT_LT(now, until) << "the listener never reported the writer not alive";
    (void)listenerWait.wait(until - now);
    listenerFired.reset();
  }
}

// liveliness() must leave statusCondition() untriggered: the condition also fires on
// subscription-matched, and a waitset left with it set wakes at once for ever (the world
// service once spun at 100 % of a core that way after its gaze services matched).
TEST(Liveliness, ReadingLivelinessRearmsTheStatusCondition) {
  const RobotId robot{1, 2};
  Participant monitor({.domain = kStatusRearm, .id = {1, 0}, .service = "monitor"});
  Participant source({.domain = kStatusRearm, .id = robot, .service = "gaze"});
  auto reader = makeReader<TopicId::Status>(monitor, robot);
  WaitSet waitset(monitor);
  waitset.attach(reader.statusCondition(), 1);
  auto writer = makeWriter<TopicId::Status>(source);
  // The writer's side only: reading the reader's matched count here would reset its status.
  ASSERT_TRUE(writer.waitForReaders(1, 10s));
  gridgaze_ServiceStatus status{};
  status.team = robot.team;
  status.robot = robot.robot;
  writer.write(status);  // an automatic-liveliness writer becomes alive with its first sample
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (reader.liveliness().alive != 1) {
    const auto now = std::chrono::steady_clock::now();
    ASSERT_LT(now, deadline) << "the writer never became alive";
    (void)waitset.wait(deadline - now);
  }
  // Nothing changes from here on: a triggered condition now is one that was never reset.
  EXPECT_TRUE(waitset.wait(300ms).empty()) << "statusCondition() still triggered";
  EXPECT_EQ(reader.matchedWriters(), 1U);
}

}  // namespace
}  // namespace gridgaze::dds::test
