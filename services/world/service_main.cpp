// gridgaze-world: the world service, stand-in for the robots' perception and the simulator
// MuRoSimF (thesis 3.2). Simulates a scenario in real time at its frame rate (30 Hz) and, for
// every perceiving robot of --team:
//   publishes   gridgaze/percepts, gridgaze/robot_state, gridgaze/ball  (robot partitions)
//   subscribes  gridgaze/gaze_command of each of those robots, which drives its simulated head
//   publishes   gridgaze/status (service "world"), with the percept-to-gaze-command latency
//               and, per robot, whether its gaze service is alive (liveliness of its command
//               writer: a killed gaze service is reported within about a second)
// Flags: --scenario FILE (default config/scenarios/team.yaml), --seed N, --seconds S (stop
// after S simulated seconds; default: until SIGINT/SIGTERM), --speed F (simulated seconds per
// wall second, default 1).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <iostream>
#include <map>
#include <memory>
#include <vector>

#include "dds/convert.hpp"
#include "dds/reader.hpp"
#include "dds/shutdown.hpp"
#include "dds/waitset.hpp"
#include "dds/writer.hpp"
#include "service/intake.hpp"
#include "service/options.hpp"
#include "service/status.hpp"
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

// Tags: 0 stop, 1..N a robot's commands (data), kStatusTag + i a robot's command liveliness.
constexpr dds_attach_t kStatusTag = 1000;

// When each frame's percepts went out (wall clock), to measure percept → gaze command latency.
class LatencyProbe {
 public:
  void sent(double sourceTime, Clock::time_point when) {
    sent_.emplace_back(sourceTime, when);
    while (sent_.size() > 256) {
      sent_.pop_front();
    }
  }
  void commandFor(double sourceTime, Clock::time_point now) {
    for (const auto& [t, when] : sent_) {
      if (std::abs(t - sourceTime) < 1e-9) {
        samples_.push_back(std::chrono::duration<double>(now - when).count());
        return;
      }
    }
  }
  // Median and 99th percentile (µs) of the samples since the last call.
  std::pair<std::uint64_t, std::uint64_t> drain() {
    if (samples_.empty()) {
      return {0, 0};
    }
    std::sort(samples_.begin(), samples_.end());
    const double median = samples_[samples_.size() / 2];
    const double p99 = samples_[std::min(samples_.size() - 1, samples_.size() * 99 / 100)];
    samples_.clear();
    return {static_cast<std::uint64_t>(median * 1e6), static_cast<std::uint64_t>(p99 * 1e6)};
  }

 private:
  std::deque<std::pair<double, Clock::time_point>> sent_;
  std::vector<double> samples_;
};

world::GazeCommand toWorldCommand(const gridgaze_GazeCommand& command) {
  return world::GazeCommand::headAngles(command.pan, command.tilt);
}

int run(int argc, char** argv) {
  const gridgaze::service::ServiceOptions options = gridgaze::service::parseServiceOptions(
      argc, argv, "gridgaze-world",
      {{"scenario", true, "scenario YAML (default config/scenarios/team.yaml)"},
       {"seed", true, "random seed (default: the scenario's)"},
       {"seconds", true, "stop after this many simulated seconds"},
       {"speed", true, "simulated seconds per wall-clock second (default 1)"}});
  const std::string scenarioPath =
      gridgaze::service::configPath(options.value("scenario").value_or("scenarios/team.yaml"));
  const world::Scenario scenario = world::loadScenario(scenarioPath);
  world::World simulation =
      options.value("seed")
          ? world::World(scenario, static_cast<std::uint64_t>(options.number("seed", 0.0)))
          : world::World(scenario);
  const double stopAfter = options.number("seconds", -1.0);
  const double speed = options.number("speed", 1.0);
  if (!(speed > 0.0)) {
    throw gridgaze::service::UsageError("--speed must be positive");
  }

  gdds::blockStopSignals();
  gdds::Participant participant(
      {.domain = options.domain, .id = {.team = options.team, .robot = 0}, .service = "world"});
  gridgaze::service::StatusReporter status(participant, "world");
  gdds::GuardCondition stop(participant);
  gdds::StopOnSignal stopOnSignal(stop);
  gdds::WaitSet waitset(participant);
  waitset.attach(stop.handle(), 0);

  std::vector<std::unique_ptr<RobotLink>> robots;
  for (std::size_t i = 0; i < simulation.robotCount(); ++i) {
    const world::RobotInfo& info = simulation.robot(i);
    if (info.team != options.team || !info.perceive) {
      continue;
    }
    const gdds::RobotId id{options.team, static_cast<std::uint16_t>(info.id)};
    robots.push_back(std::make_unique<RobotLink>(
        RobotLink{i, id, gdds::makeWriter<gdds::TopicId::Percepts>(participant, id),
                  gdds::makeWriter<gdds::TopicId::RobotState>(participant, id),
                  gdds::makeWriter<gdds::TopicId::Ball>(participant, id),
                  gdds::makeReader<gdds::TopicId::GazeCommand>(participant, id)}));
    waitset.attach(robots.back()->commands.dataCondition(),
                   static_cast<dds_attach_t>(robots.size()));
    waitset.attach(robots.back()->commands.statusCondition(),
                   kStatusTag + static_cast<dds_attach_t>(robots.size()));
    status.setExtra("gaze_alive_robot" + std::to_string(id.robot), 0);
  }
  if (robots.empty()) {
    std::cerr << "gridgaze-world: scenario " << scenarioPath << " has no perceiving robot of team "
              << options.team << "\n";
    return 2;
  }
  std::cerr << "gridgaze-world: " << scenarioPath << ", " << robots.size() << " robots of team "
            << options.team << ", domain " << options.domain << "\n";

  LatencyProbe latency;
  const auto step = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(simulation.stepDuration() / speed));
  auto nextStep = Clock::now();
  while (!stop.triggered()) {
    const auto now = Clock::now();
    if (now >= nextStep) {
      const auto started = Clock::now();
      simulation.step();
      for (const auto& robot : robots) {
        const world::RobotFrame& frame = simulation.frame(robot->index);
        if (frame.perceived) {
          const auto sample =
              gdds::toDds(frame.camera, robot->id, static_cast<std::uint32_t>(frame.frame));
          robot->percepts.write(*sample);
          latency.sent(frame.camera.time, Clock::now());
        }
        robot->state.write(gdds::toDds(frame.state, robot->id));
        robot->ball.write(gdds::toDds(frame.ballModel, robot->id));
      }
      status.setSourceTime(simulation.time());
      status.cycle(std::chrono::duration<double>(Clock::now() - started).count());
      nextStep += step;
      if (Clock::now() > nextStep + 10 * step) {
        nextStep = Clock::now() + step;  // fell far behind (machine busy): do not race to catch up
        status.rejected("frames_late", "the simulation could not keep its frame rate");
      }
      if (stopAfter >= 0.0 && simulation.time() >= stopAfter) {
        break;
      }
    }
    if (status.due(Clock::now())) {
      const auto [median, p99] = latency.drain();
      status.setExtra("latency_us_median", median);
      status.setExtra("latency_us_p99", p99);
      status.publish();
      continue;
    }
    const auto wait = std::max(nextStep - Clock::now(), Clock::duration::zero());
    for (const dds_attach_t tag : waitset.wait(wait)) {
      if (tag == 0) {
        continue;
      }
      if (tag > kStatusTag) {
        RobotLink& watched = *robots[static_cast<std::size_t>(tag - kStatusTag) - 1];
        // liveliness() re-arms the condition (both of its statuses), or the loop would spin.
        const gdds::LivelinessStatus live = watched.commands.liveliness();
        if (live.alive != watched.gazeAlive) {
          std::cerr << "gridgaze-world: gaze service of robot " << watched.id.robot
                    << (live.alive > watched.gazeAlive ? " is alive" : " lost (liveliness)")
                    << "\n";
          watched.gazeAlive = live.alive;
          status.setExtra("gaze_alive_robot" + std::to_string(watched.id.robot), live.alive);
        }
        continue;
      }
      RobotLink& robot = *robots[static_cast<std::size_t>(tag) - 1];
      gridgaze::service::takeValidated(robot.commands, status, [&](const auto& sample) {
        simulation.setGazeCommand(robot.index, toWorldCommand(*sample));
        latency.commandFor(sample->source_time, Clock::now());
      });
    }
  }
  status.publish();
  std::cerr << "gridgaze-world: stopped at t = " << simulation.time() << " s after "
            << status.cycles() << " frames\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return gridgaze::service::serviceMain("gridgaze-world", argc, argv, run);
}
