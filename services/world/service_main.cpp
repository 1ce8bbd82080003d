// gridgaze-world: the world service, stand-in for the robots' perception and the simulator
// MuRoSimF (thesis 3.2). Simulates a scenario in real time at its frame rate (30 Hz) and, for
// every perceiving robot of --team:
//   publishes   gridgaze/percepts, gridgaze/robot_state, gridgaze/ball  (robot partitions)
//   subscribes  gridgaze/gaze_command of each of those robots, which drives its simulated head
//   publishes   gridgaze/status (service "world"), with the percept-to-gaze-command latency
//               (latency_us_median/_p99, per robot's own frames) and its hops
//               (hop_<world_mapper|mapper_compute|mapper_gaze|gaze_compute|gaze_world>_us_median
//               and _p99, from the commands' FrameTimes) and, per robot, whether its gaze service
//               is alive (liveliness of its command writer: a killed gaze service is reported
//               within about a second)
// Flags: --scenario FILE (default config/scenarios/team.yaml), --seed N, --seconds S (stop
// after S simulated seconds; default: until SIGINT/SIGTERM), --speed F (simulated seconds per
// wall second, default 1), --lockstep (each frame waits for the gaze commands on the last, up to
// --lockstep-timeout S). For a team across hosts (issue 17 item 6), each robot runs a world of
// its own, all simulating the same scene from the same seed: --only-robot R publishes only robot
// R's percepts (its status then goes to robot R's partition), --clock-offset S adds S seconds to
// every source time it publishes and expects them back on the gaze commands, so that robot's
// whole pipeline runs on a clock of its own (default 0). --start-at T (UNIX time, s, at most 60 s
// ahead) holds the first frame until then, so that worlds started one after another begin their
// clocks together and differ only by their offsets (default: start at once).
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <deque>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "dds/convert.hpp"
#include "dds/reader.hpp"
#include "dds/writer.hpp"
#include "service/intake.hpp"
#include "service/service_host.hpp"
#include "world/world.hpp"

namespace {

using Clock = std::chrono::steady_clock;
namespace gdds = gridgaze::dds;

// One simulated robot of the team and its DDS endpoints.
struct RobotLink {
  std::size_t index;  // in the World
  gdds::RobotId id;
  gdds::Writer<gridgaze_Percepts> percepts;
  gdds::Writer<gridgaze_RobotState> state;
  gdds::Writer<gridgaze_BallModel> ball;
  gdds::Reader<gridgaze_GazeCommand> commands;
  std::uint32_t gazeAlive = 0;
};

// Each robot's frames as they went out, to time percepts -> gaze command per robot and, from the
// command's FrameTimes, each hop of the same frame (issue 22 item 5): world -> mapper (the
// percepts written to the state taken), mapper compute, mapper -> gaze, gaze compute, gaze ->
// world. The hops add up to the total. Times are DDS's (dds_time(), the host's real-time clock),
// as the services' FrameTimes.
class LatencyProbe {
 public:
  static constexpr std::array<std::string_view, 5> kHops{
      "world_mapper", "mapper_compute", "mapper_gaze", "gaze_compute", "gaze_world"};

  void sent(std::size_t robot, double sourceTime, dds_time_t when) {
    sent_.push_back({robot, sourceTime, when});
    while (sent_.size() > kKept) {
      sent_.pop_front();
    }
  }
  // A command of robot `robot` for the frame of `sourceTime` arrived `now`; a command of no frame
  // sent (a repeat, a restarted gaze's late one) is ignored.
  void commandFor(std::size_t robot, double sourceTime, const gridgaze_FrameTimes& times,
                  dds_time_t now) {
    for (auto it = sent_.begin(); it != sent_.end(); ++it) {
      if (it->robot != robot || std::abs(it->time - sourceTime) >= 1e-9) {
        continue;
      }
      total_.push_back(static_cast<double>(now - it->when));
      const std::array<dds_time_t, 6> t{it->when,          times.mapper_received,
                                        times.mapper_sent, times.gaze_received,
                                        times.gaze_sent,   now};
      if (std::all_of(t.begin(), t.end(), [](dds_time_t v) { return v > 0; })) {
        for (std::size_t h = 0; h < kHops.size(); ++h) {
          hops_[h].push_back(static_cast<double>(t[h + 1] - t[h]));
        }
      }
      sent_.erase(it);  // one command per frame is timed
      return;
    }
  }
  // Median and 99th percentile (µs) of the total and of each hop since the last call, as status
  // stats latency_us_median, latency_us_p99, hop_<name>_us_median, hop_<name>_us_p99.
  void report(gridgaze::service::StatusReporter& status) {
    const auto put = [&](const std::string& name, std::vector<double>& ns) {
      const auto [median, p99] = quantiles(ns);
      status.setStat(name + "_us_median", median);
      status.setStat(name + "_us_p99", p99);
      ns.clear();
    };
    put("latency", total_);
    for (std::size_t h = 0; h < kHops.size(); ++h) {
      put("hop_" + std::string(kHops[h]), hops_[h]);
    }
  }

 private:
  struct Sent {
    std::size_t robot;
    double time;
    dds_time_t when;
  };
  static constexpr std::size_t kKept = 1024;  // a few seconds of a large team's frames

  // In µs, clamped at 0 (hosts whose clocks disagree can make a hop negative).
  static std::pair<std::uint64_t, std::uint64_t> quantiles(std::vector<double>& ns) {
    if (ns.empty()) {
      return {0, 0};
    }
    std::sort(ns.begin(), ns.end());
    const double median = ns[ns.size() / 2];
    const double p99 = ns[std::min(ns.size() - 1, ns.size() * 99 / 100)];
    const auto us = [](double v) { return static_cast<std::uint64_t>(std::max(0.0, v) / 1e3); };
    return {us(median), us(p99)};
  }

  std::deque<Sent> sent_;
  std::vector<double> total_;
  std::array<std::vector<double>, kHops.size()> hops_;
};

world::GazeCommand toWorldCommand(const gridgaze_GazeCommand& command) {
  return world::GazeCommand::headAngles(command.pan, command.tilt);
}

// Lockstep (--lockstep): the next frame waits until every robot whose gaze service is alive has
// answered the last one (a command of its source time), or until the timeout. The services then
// compute exactly what one process chaining the same stages computes (pipeline::RobotPipeline),
// whatever the machine's load: for tests and evaluations, not for real time.
class Lockstep {
 public:
  Lockstep(bool on, std::chrono::nanoseconds timeout) : on_(on), timeout_(timeout) {}
  void sent(double time, std::size_t robots) {
    awaited_ = time;
    answered_.assign(robots, false);
    deadline_ = Clock::now() + timeout_;
  }
  void answered(std::size_t robot, double sourceTime) {
    if (on_ && sourceTime == awaited_ && robot < answered_.size()) {
      answered_[robot] = true;
    }
  }
  // Whether the next frame may go: every robot with a live gaze answered, or the timeout passed
  // (then `timedOut` is set).
  // Before the first frame: every robot's gaze service alive and its mapper reading the
  // percepts and the state, so that no frame is lost to a late discovery.
  bool ready(const std::vector<std::unique_ptr<RobotLink>>& robots, bool& timedOut) {
    timedOut = false;
    if (!on_) {
      return true;
    }
    if (answered_.empty()) {
      if (!startDeadline_) {
        startDeadline_ = Clock::now() + 5 * timeout_;
      }
      const bool all = std::all_of(robots.begin(), robots.end(), [](const auto& r) {
        return r->gazeAlive > 0 && r->percepts.matchedReaders() > 0 &&
               r->state.matchedReaders() > 0;
      });
      timedOut = !all && Clock::now() >= *startDeadline_;
      return all || timedOut;
    }
    for (std::size_t i = 0; i < robots.size(); ++i) {
      if (robots[i]->gazeAlive > 0 && !answered_[i]) {
        timedOut = Clock::now() >= deadline_;
        return timedOut;
      }
    }
    return true;
  }

 private:
  bool on_;
  std::chrono::nanoseconds timeout_;
  double awaited_ = -1.0;
  std::vector<bool> answered_;
  Clock::time_point deadline_;
  std::optional<Clock::time_point> startDeadline_;
};

// How long a lockstep frame's state waits for the acks of its percepts and ball: only a mapper
// that is gone takes that long.
constexpr std::chrono::seconds kLockstepAckTimeout{30};

// The frame's samples, in the order a robot's perception sends them: percepts, ball, then the
// pose estimate that starts the frame at the mapper.
// `clockOffset` (s) is added to every source time: the robot's clock, not the simulation's.
// `lockstep`: the state, which starts the frame at the mapper, waits until the mapper acknowledged
// the percepts and the ball, so that a repaired packet cannot make it a frame without them.
void publishFrame(const world::World& simulation, RobotLink& robot, LatencyProbe& latency,
                  double clockOffset, bool lockstep) {
  const world::RobotFrame& frame = simulation.frame(robot.index);
  if (frame.perceived) {
    auto percepts = gdds::toDds(frame.camera, robot.id, static_cast<std::uint32_t>(frame.frame));
    percepts->source_time += clockOffset;
    robot.percepts.write(*percepts);
    latency.sent(robot.id.robot, percepts->source_time, dds_time());
  }
  gridgaze_BallModel ball = gdds::toDds(frame.ballModel, robot.id);
  ball.source_time += clockOffset;
  robot.ball.write(ball);
  if (lockstep) {
    (void)robot.percepts.waitForAcks(kLockstepAckTimeout);
    (void)robot.ball.waitForAcks(kLockstepAckTimeout);
  }
  gridgaze_RobotState state = gdds::toDds(frame.state, robot.id);
  state.source_time += clockOffset;
  robot.state.write(state);
}

// Liveliness of a robot's command writer: whether its gaze service runs.
void watchGaze(RobotLink& watched, gridgaze::service::StatusReporter& status) {
  // liveliness() re-arms the condition (both of its statuses), or the loop would spin.
  const gdds::LivelinessStatus live = watched.commands.liveliness();
  if (live.alive != watched.gazeAlive) {
    std::cerr << "gridgaze-world: gaze service of robot " << watched.id.robot
              << (live.alive > watched.gazeAlive ? " is alive" : " lost (liveliness)") << "\n";
    watched.gazeAlive = live.alive;
    status.setStat("gaze_alive_robot" + std::to_string(watched.id.robot), live.alive);
  }
}

// Command-line ranges: any 63-bit seed; a simulation 100 times slower or faster than real time
// is the widest anyone has a use for.
constexpr std::int64_t kMaxSeed = std::numeric_limits<std::int64_t>::max();
constexpr double kMinSpeed = 0.01;
constexpr double kMaxSpeed = 100.0;

int run(int argc, char** argv) {
  namespace service = gridgaze::service;
  const service::ServiceOptions options = service::parseServiceOptions(
      argc, argv, "gridgaze-world",
      {{"scenario", true, "scenario YAML (default config/scenarios/team.yaml)"},
       {"seed", true, "random seed (default: the scenario's)"},
       {"seconds", true, "stop after this many simulated seconds"},
       {"speed", true, "simulated seconds per wall-clock second (default 1)"},
       {"lockstep", false, "each frame waits for every live gaze service's command on the last"},
       {"lockstep-timeout", true, "seconds a lockstep frame waits at most (default 2)"},
       {"only-robot", true, "publish only this robot's percepts (one world per host)"},
       {"clock-offset", true, "seconds added to every published source time (default 0)"},
       {"start-at", true, "UNIX time (s) of the first frame, at most 60 s ahead (default now)"}},
      {.team = true, .robot = false, .config = false, .domain = true});
  const std::string scenarioPath =
      service::configPath(options.value("scenario").value_or("scenarios/team.yaml"));
  const world::Scenario scenario = world::loadScenario(scenarioPath);
  world::World simulation =
      options.value("seed")
          ? world::World(scenario,
                         static_cast<std::uint64_t>(options.integer("seed", 0, 0, kMaxSeed)))
          : world::World(scenario);
  const double stopAfter = options.number("seconds", -1.0, 0.0);
  const double speed = options.number("speed", 1.0, kMinSpeed, kMaxSpeed);
  const double lockstepTimeout = options.number("lockstep-timeout", 2.0, 0.001, 3600.0);
  const double clockOffset = options.number("clock-offset", 0.0, -3600.0, 3600.0);
  const auto onlyRobot =
      options.integer("only-robot", 0, service::kMinRobotNumber, service::kMaxRobotNumber);
  std::optional<std::chrono::system_clock::time_point> startAt;
  if (options.value("start-at")) {
    const double now =
        std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    // In the past is fine (the world starts at once); more than a minute ahead is a mistake.
    const double at = options.number("start-at", 0.0, 0.0, now + 60.0);
    startAt = std::chrono::system_clock::time_point(
        std::chrono::duration_cast<std::chrono::system_clock::duration>(
            std::chrono::duration<double>(at)));
  }
  service::ServiceHost host(options, "world",
                            {.team = options.team, .robot = static_cast<std::uint16_t>(onlyRobot)});
  std::vector<std::unique_ptr<RobotLink>> robots;
  // In lockstep a lost frame would stall the run until the timeout (a sanitizer build on a loaded
  // two-core machine lost one on loopback); a reliable writer still serves best-effort readers,
  // and a mapper started with --lockstep reads reliably.
  const std::optional<gdds::QosPreset> sensorQos =
      options.has("lockstep") ? std::optional(gdds::QosPreset::LockstepSensorData) : std::nullopt;
  for (std::size_t i = 0; i < simulation.robotCount(); ++i) {
    const world::RobotInfo& info = simulation.robot(i);
    if (info.team != options.team || !info.perceive ||
        (onlyRobot > 0 && info.id != static_cast<int>(onlyRobot))) {
      continue;
    }
    const gdds::RobotId id{options.team, static_cast<std::uint16_t>(info.id)};
    gdds::Participant& p = host.participant();
    robots.push_back(std::make_unique<RobotLink>(
        RobotLink{i, id, gdds::makeWriter<gdds::TopicId::Percepts>(p, id, sensorQos),
                  gdds::makeWriter<gdds::TopicId::RobotState>(p, id, sensorQos),
                  gdds::makeWriter<gdds::TopicId::Ball>(p, id, sensorQos),
                  gdds::makeReader<gdds::TopicId::GazeCommand>(p, id)}));
    host.status().setStat("gaze_alive_robot" + std::to_string(id.robot), 0);
  }
  if (robots.empty()) {
    std::cerr << "gridgaze-world: scenario " << scenarioPath << " has no perceiving robot of team "
              << options.team
              << (onlyRobot > 0 ? " with id " + std::to_string(static_cast<int>(onlyRobot)) : "")
              << "\n";
    return 2;
  }
  std::cerr << "gridgaze-world: " << scenarioPath << ", " << robots.size() << " robots of team "
            << options.team << ", domain " << options.domain << "\n";

  LatencyProbe latency;
  Lockstep lockstep(options.has("lockstep"), std::chrono::duration_cast<std::chrono::nanoseconds>(
                                                 std::chrono::duration<double>(lockstepTimeout)));
  for (std::size_t k = 0; k < robots.size(); ++k) {
    RobotLink& robot = *robots[k];
    host.on(robot.commands.statusCondition(), [&robot, &host] { watchGaze(robot, host.status()); });
    host.on(robot.commands.dataCondition(), [&, k] {
      service::takeValidated(robots[k]->commands, host.status(), [&](const auto& sample) {
        simulation.setGazeCommand(robots[k]->index, toWorldCommand(*sample));
        latency.commandFor(robots[k]->id.robot, sample->source_time, sample->times, dds_time());
        lockstep.answered(k, sample->source_time);
      });
    });
  }
  host.beforeStatus([&] { latency.report(host.status()); });
  const auto frameTick = [&] {
    bool timedOut = false;
    if (!lockstep.ready(robots, timedOut)) {
      return service::ServiceHost::Tick::Waiting;
    }
    if (timedOut) {
      host.status().rejected("lockstep_timeout",
                             "a live gaze service did not answer a frame in time");
    }
    // --seconds reached: in lockstep the last frame has now gone through every robot's chain.
    if (stopAfter >= 0.0 && simulation.time() >= stopAfter) {
      return service::ServiceHost::Tick::Stop;
    }
    const auto started = Clock::now();
    simulation.step();
    // One robot's failed write (counted by the host) does not keep the others' frames back; a
    // frame's sensor data are not written again, the next frame replaces them.
    for (const auto& robot : robots) {
      host.guarded(
          [&] { publishFrame(simulation, *robot, latency, clockOffset, options.has("lockstep")); });
    }
    lockstep.sent(simulation.time() + clockOffset, robots.size());
    host.setSourceTime(simulation.time() + clockOffset);
    host.status().cycle(std::chrono::duration<double>(Clock::now() - started).count());
    return service::ServiceHost::Tick::Ran;
  };
  if (startAt) {
    // Discovery goes on in Cyclone's threads meanwhile; a stop signal is seen once the loop runs.
    std::this_thread::sleep_until(*startAt);
  }
  host.every(std::chrono::duration_cast<std::chrono::nanoseconds>(
                 std::chrono::duration<double>(simulation.stepDuration() / speed)),
             frameTick);
  host.run();
  std::cerr << "gridgaze-world: stopped at t = " << simulation.time() << " s after "
            << host.status().cycles() << " frames\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return gridgaze::service::serviceMain("gridgaze-world", argc, argv, run);
}
