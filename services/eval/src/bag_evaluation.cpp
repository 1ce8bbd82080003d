#include "eval/bag_evaluation.hpp"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "bag/bag_file.hpp"
#include "bag/bag_topics.hpp"
#include "bag/offline_replay.hpp"
#include "eval/coverage.hpp"
#include "eval/markdown.hpp"

namespace eval {

namespace {

namespace gbag = gridgaze::bag;
namespace gdds = gridgaze::dds;

// The robots whose inputs the bag holds: a robot_state topic each (the frame's start).
std::vector<gdds::RobotId> robotsIn(const gbag::BagReader& bag) {
  std::set<std::pair<std::uint16_t, std::uint16_t>> robots;
  for (const gbag::BagTopic& t : bag.topics()) {
    const auto parsed = gbag::parseBagTopicName(t.name);
    if (parsed && parsed->topic == gdds::TopicId::RobotState) {
      robots.insert({parsed->robot.team, parsed->robot.robot});
    }
  }
  std::vector<gdds::RobotId> ids;
  for (const auto& [team, robot] : robots) {
    ids.push_back({team, robot});
  }
  return ids;
}

void defineRobotMetrics(Report& report, const std::string& prefix) {
  defineMetrics(
      report, prefix,
      {{"frames", "", "robot_state samples of the robot stepped through the MappingStage"},
       {"recorded_seconds", "s", "source-time span of the stepped frames"},
       {"mapping_ms", "ms", "mean MappingStage::step time per frame in the offline replay"},
       {"mapping_max_ms", "ms", "slowest MappingStage::step of the replay"},
       {"gaze_ms", "ms", "mean GazeStage::step time per gaze decision in the offline replay"},
       {"gaze_max_ms", "ms", "slowest GazeStage::step of the replay"},
       {"replay_speed", "x", "recorded seconds per wall-clock second of the offline replay"},
       {"staring", "", "7.5's staring share over the recorded head pan of the frames"},
       {"pan_entropy", "bit", "entropy of the recorded head pan in 10-degree bins (7.5)"},
       {"new_targets_per_minute", "1/min", "gaze decisions that chose a new target, per minute"},
       {"shares_per_second", "1/s", "teammates' shares fused per recorded second"},
       {"share_payload_mean", "B", "mean zstd payload of the teammates' shares fused"},
       {"share_payload_max", "B", "largest zstd payload of a teammate's share fused"},
       {"map_known", "%", "cells of the last ObstacleGridMap away from the prior 0.5"},
       {"map_occupied", "%", "cells of the last ObstacleGridMap above 0.5"},
       {"maps_differing", "",
        "recorded obstacle maps the replay did not reproduce cell for cell (0: deterministic)"},
       {"commands_differing", "", "recorded gaze commands the replay did not reproduce"},
       {"skipped_samples", "", "samples of the robot that did not decode or validate"}});
}

void recordRobot(Report& report, const std::string& prefix, const gbag::OfflineReplayReport& r) {
  const double seconds = r.recordedSeconds;
  const double perMinute = seconds > 0.0 ? 60.0 / seconds : 0.0;
  const double cells = r.mapCells > 0 ? static_cast<double>(r.mapCells) : 1.0;
  recordMetrics(
      report, prefix,
      {{"frames", static_cast<double>(r.frames)},
       {"recorded_seconds", seconds},
       {"mapping_ms", r.frames > 0 ? 1e3 * r.mappingSeconds / static_cast<double>(r.frames) : 0.0},
       {"mapping_max_ms", 1e3 * r.mappingMaxSeconds},
       {"gaze_ms", r.decisions > 0 ? 1e3 * r.gazeSeconds / static_cast<double>(r.decisions) : 0.0},
       {"gaze_max_ms", 1e3 * r.gazeMaxSeconds},
       {"replay_speed", r.wallSeconds > 0.0 ? seconds / r.wallSeconds : 0.0},
       {"staring", staringShare(r.headPan)},
       {"pan_entropy", panEntropy(r.headPan)},
       {"new_targets_per_minute", static_cast<double>(r.newTargets) * perMinute},
       {"shares_per_second", seconds > 0.0 ? static_cast<double>(r.shares) / seconds : 0.0},
       {"share_payload_mean",
        r.shares > 0 ? static_cast<double>(r.sharePayloadBytes) / static_cast<double>(r.shares)
                     : 0.0},
       {"share_payload_max", static_cast<double>(r.sharePayloadMax)},
       {"map_known", 100.0 * static_cast<double>(r.mapKnown) / cells},
       {"map_occupied", 100.0 * static_cast<double>(r.mapOccupied) / cells},
       {"maps_differing", static_cast<double>(r.mapsDiffering)},
       {"commands_differing", static_cast<double>(r.commandsDiffering)},
       {"skipped_samples", static_cast<double>(r.undecodable + r.invalid)}});
}

void writeMarkdown(const BagEvaluationOptions& options, const std::vector<gdds::RobotId>& robots,
                   const Report& report) {
  std::ostringstream md;
  md << "# gridgaze evaluation of a recorded run\n\n"
     << "Bag `" << options.bag.string() << "` (`" << options.commandLine << "`): each robot's "
     << "recorded inputs and teammates' shares replayed offline into the MappingStage and the "
     << "GazeStage (as `gridgaze-replay --offline`), compared with the outputs the live services "
     << "recorded. No ground truth: only the measures that need none (runtime, staring, shares, "
     << "map statistics). Timings are this machine's, in this process.\n\n";
  tableHeader(md, {"robot", "frames", "s", "mapping ms", "gaze ms", "replay x", "staring",
                   "pan entropy bit", "new targets/min", "shares/s", "share B", "known %",
                   "occupied %", "maps differ", "commands differ"});
  for (const gdds::RobotId& id : robots) {
    const std::string p =
        "bag.team" + std::to_string(id.team) + ".robot" + std::to_string(id.robot) + ".";
    tableRow(md,
             {std::to_string(id.team) + "/" + std::to_string(id.robot),
              cell(report, p + "frames", 0), cell(report, p + "recorded_seconds", 1),
              cell(report, p + "mapping_ms", 3), cell(report, p + "gaze_ms", 3),
              cell(report, p + "replay_speed", 1), cell(report, p + "staring", 2),
              cell(report, p + "pan_entropy", 2), cell(report, p + "new_targets_per_minute", 1),
              cell(report, p + "shares_per_second", 1), cell(report, p + "share_payload_mean", 0),
              cell(report, p + "map_known", 1), cell(report, p + "map_occupied", 1),
              cell(report, p + "maps_differing", 0), cell(report, p + "commands_differing", 0)});
  }
  md << "\n";
  writeDefinitions(md, report);
  std::ofstream(options.out / "report.md") << md.str();
}

}  // namespace

Report evaluateBag(const BagEvaluationOptions& options) {
  gbag::BagReader bag(options.bag);
  const std::vector<gdds::RobotId> robots = robotsIn(bag);
  if (robots.empty()) {
    throw gbag::BagError(options.bag.string() + ": no robot_state topic, nothing to evaluate");
  }
  Report report;
  report.setting("bag", options.bag.string());
  report.setting("robots", static_cast<double>(robots.size()));
  for (const gdds::RobotId& id : robots) {
    const std::string prefix =
        "bag.team" + std::to_string(id.team) + ".robot" + std::to_string(id.robot) + ".";
    defineRobotMetrics(report, prefix);
    gbag::OfflineReplay replay({.team = id.team,
                                .robot = id.robot,
                                .teamSharing = true,
                                .onlyRecordedFrames = true,
                                .mappingYaml = options.mappingYaml,
                                .teamYaml = options.teamYaml,
                                .gazeYaml = options.gazeYaml,
                                .overrides = {}});
    const gbag::OfflineReplayReport r = replay.run(bag);
    recordRobot(report, prefix, r);
    if (options.progress != nullptr) {
      *options.progress << "gridgaze-eval --bag: team " << id.team << " robot " << id.robot << ": "
                        << r.frames << " frames in " << r.wallSeconds << " s\n";
    }
  }
  std::filesystem::create_directories(options.out);
  std::ofstream json(options.out / "report.json");
  report.writeJson(json);
  writeMarkdown(options, robots, report);
  return report;
}

}  // namespace eval
