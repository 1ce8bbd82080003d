#include "bag/offline_replay.hpp"

#include <chrono>
#include <cmath>
#include <deque>
#include <set>
#include <stdexcept>

#include "bag/bag_topics.hpp"
#include "bag/cdr.hpp"
#include "dds/convert.hpp"
#include "dds/gaze_command.hpp"
#include "dds/gaze_feed.hpp"
#include "service/frame_assembly.hpp"
#include "service/team_link.hpp"

namespace gridgaze::bag {

namespace gdds = gridgaze::dds;

namespace {

void applyOverrides(const std::vector<std::pair<std::string, std::string>>& overrides,
                    const std::vector<grid::ParameterTable*>& mapping,
                    const std::vector<grid::ParameterTable*>& gaze) {
  for (const auto& [key, value] : overrides) {
    bool found = false;
    for (const auto* tables : {&mapping, &gaze}) {
      for (grid::ParameterTable* table : *tables) {
        if (table->contains(key)) {
          found = true;
          if (const auto error = table->setFromString(key, value)) {
            throw std::invalid_argument("--set " + key + "=" + value + ": " + *error);
          }
        }
      }
    }
    if (!found) {
      throw std::invalid_argument("--set " + key +
                                  ": no such parameter in mapping.yaml, team.yaml or gaze.yaml");
    }
  }
}

// The offline result of one frame, kept until the recorded outputs of that frame come by.
struct FrameResult {
  double time = 0.0;
  std::vector<float> obstacles;  // through the recorded encoding
  std::optional<gdds::Sample<gridgaze_GazeCommand>> command;
};

}  // namespace

OfflineReplay::OfflineReplay(const OfflineReplayOptions& options) : options_(options) {
  pipeline::MappingStageParameters mapping = pipeline::loadMappingStageParameters(
      options.mappingYaml, options.teamSharing ? options.teamYaml : "");
  mapping.shareWithTeam = options.teamSharing;
  mapping_ = std::make_unique<pipeline::MappingStage>(
      mapping, pipeline::RobotIdentity{options.team, options.robot});
  gaze_ =
      std::make_unique<pipeline::GazeStage>(pipeline::loadGazeStageParameters(options.gazeYaml),
                                            pipeline::RobotIdentity{options.team, options.robot});
  applyOverrides(options.overrides, mapping_->parameterTables(), gaze_->parameterTables());
}

OfflineReplay::~OfflineReplay() = default;

OfflineReplayReport OfflineReplay::run(BagReader& bag) {
  OfflineReplayReport report;
  const auto started = std::chrono::steady_clock::now();
  const gdds::RobotId self{options_.team, options_.robot};
  // Which topics of the bag are ours, by id.
  std::map<std::int64_t, BagTopicName> known;
  for (const BagTopic& t : bag.topics()) {
    const auto parsed = parseBagTopicName(t.name);
    if (!parsed || t.serializationFormat != "cdr" ||
        t.type != gdds::topicInfo(parsed->topic).typeName) {
      report.foreignTopics.push_back(t.name + " (" + t.type + ", " + t.serializationFormat + ")");
      continue;
    }
    if (parsed->robot.team == options_.team) {
      known[t.id] = *parsed;
    }
  }
  auto problem = [&](const std::string& text) {
    if (report.problems.size() < 8) {
      report.problems.push_back(text);
    }
  };
  // The encoding the live mapper sent its maps in (its --map-encoding): the gaze saw the values
  // through it, so the replay's gaze must too.
  // And the frames it stepped (onlyRecordedFrames).
  gridgaze_GridEncoding encoding = gridgaze_GRID_ENCODING_UINT8_ZSTD;
  std::set<double> mappedTimes;
  bool anyMap = false;
  bag.forEach([&](const BagMessage& m) {
    const auto t = known.find(m.topicId);
    if (t == known.end() || t->second.topic != gdds::TopicId::ObstacleMap ||
        !(t->second.robot == self)) {
      return true;
    }
    gdds::Sample<gridgaze_Grid> grid;
    if (decodeCdr(m.data, grid)) {
      return true;
    }
    if (!anyMap) {
      encoding = grid->encoding;
      anyMap = true;
    }
    mappedTimes.insert(grid->source_time);
    return options_.onlyRecordedFrames;
  });
  const bool follow = options_.onlyRecordedFrames && anyMap;

  service::FrameAssembly frames;
  std::optional<grid::BallModel> ball;
  std::vector<team::TeamShare> shares;
  std::deque<FrameResult> results;  // newest last; a few frames suffice (outputs follow inputs)
  constexpr std::size_t kKeptFrames = 64;
  std::optional<double> firstTime;
  double lastTime = 0.0;
  pipeline::GazeFeed feed;
  std::vector<float> feedValues;
  std::uint32_t sequence = 0;
  auto resultAt = [&](double time) -> FrameResult* {
    for (auto it = results.rbegin(); it != results.rend(); ++it) {
      if (it->time == time) {
        return &*it;
      }
    }
    return nullptr;
  };
  auto differ = [&](double time) {
    if (!report.firstDifference) {
      report.firstDifference = time;
    }
  };

  bag.forEach([&](const BagMessage& m) {
    const auto t = known.find(m.topicId);
    if (t == known.end()) {
      return true;
    }
    const gdds::TopicId topic = t->second.topic;
    const gdds::RobotId writer = t->second.robot;
    const bool own = writer == self;
    auto decode = [&](auto& sample) {
      if (const auto error = decodeCdr(m.data, sample)) {
        ++report.undecodable;
        problem("message " + std::to_string(m.id) + ": " + *error);
        return false;
      }
      if (const gdds::Validation bad = gdds::validate(*sample)) {
        ++report.invalid;
        problem("message " + std::to_string(m.id) + ": " + std::string(bad->reason) + ": " +
                bad->detail);
        return false;
      }
      return true;
    };
    if (own && topic == gdds::TopicId::Percepts) {
      gdds::Sample<gridgaze_Percepts> s;
      if (decode(s)) {
        ++report.percepts;
        frames.addPercepts(gdds::fromDds(*s));
      }
    } else if (own && topic == gdds::TopicId::Ball) {
      gdds::Sample<gridgaze_BallModel> s;
      if (decode(s)) {
        ++report.balls;
        ball = gdds::fromDds(*s);
      }
    } else if (!own && options_.teamSharing && topic == gdds::TopicId::TeamShare) {
      gdds::Sample<gridgaze_TeamShare> s;
      // A share keyed to another robot than its writer's partition: TeamShareReader's impostor.
      if (decode(s) && s->robot == writer.robot) {
        constexpr std::size_t kMaxIntake = 64;  // as TeamShareReader
        if (shares.size() >= kMaxIntake) {
          shares.erase(shares.begin());
        }
        shares.push_back(service::fromDds(*s));
      }
    } else if (own && topic == gdds::TopicId::RobotState) {
      gdds::Sample<gridgaze_RobotState> s;
      if (!decode(s)) {
        return true;
      }
      const grid::RobotState robot = gdds::fromDds(*s);
      if (follow && mappedTimes.count(robot.time) == 0) {
        // The live mapper did not step this frame: its percepts wait in the frame assembly and
        // are dropped by the next state, the shares go with the next frame, as they did live.
        ++report.framesSkipped;
        return true;
      }
      const std::optional<grid::CameraFrame> camera = frames.takeFor(robot.time);
      if (camera) {
        report.headPan.push_back(camera->head.pan);
      }
      const auto mapStart = std::chrono::steady_clock::now();
      const pipeline::MappingOutputs out =
          mapping_->step({robot,
                          camera ? &*camera : nullptr,
                          ball,
                          shares,
                          {},
                          static_cast<double>(m.timestamp) * 1e-9});
      const double mapTook =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - mapStart).count();
      report.mappingSeconds += mapTook;
      report.mappingMaxSeconds = std::max(report.mappingMaxSeconds, mapTook);
      for (const team::TeamShare& share : shares) {
        report.sharePayloadBytes += share.payload.size();
        report.sharePayloadMax =
            std::max<std::uint64_t>(report.sharePayloadMax, share.payload.size());
      }
      report.shares += shares.size();
      shares.clear();
      ++report.frames;
      if (out.clockRestarted) {
        frames.clear();
      }
      if (out.frame.status == grid::FrameStatus::Rejected) {
        ++report.rejected;
        return true;
      }
      if (!firstTime) {
        firstTime = robot.time;
      }
      lastTime = robot.time;
      lastRaw_.assign(out.obstacleValues.begin(), out.obstacleValues.end());
      auto map = gdds::toDds(gridgaze_GRID_OBSTACLE, *out.obstacleMap, out.obstacleValues,
                             robot.time, self, encoding);
      FrameResult result;
      result.time = robot.time;
      if (gdds::gridValues(*map, result.obstacles)) {
        problem("the replayed map of t = " + std::to_string(robot.time) + " does not encode");
      }
      // The gaze as gridgaze-gaze runs it: on the feed as it crossed DDS.
      const auto feedSample = gdds::toDds(*out.gaze, *map, self, encoding);
      if (!gdds::gridValues(feedSample->obstacle_map, feedValues) &&
          !gdds::fromDds(*feedSample, feed)) {
        const auto gazeStart = std::chrono::steady_clock::now();
        const pipeline::GazeOutputs decided =
            gaze_->step({gdds::gridGeometry(feedSample->obstacle_map), feedValues, &feed});
        const double gazeTook =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - gazeStart).count();
        report.gazeSeconds += gazeTook;
        report.gazeMaxSeconds = std::max(report.gazeMaxSeconds, gazeTook);
        if (decided.decision != nullptr) {
          ++report.decisions;
          report.newTargets += decided.decision->newTarget ? 1 : 0;
          result.command = gdds::toDds(*decided.decision, self, feed.time, sequence++);
        }
      }
      values_ = result.obstacles;
      results.push_back(std::move(result));
      if (results.size() > kKeptFrames) {
        results.pop_front();
      }
    } else if (own && topic == gdds::TopicId::ObstacleMap) {
      gdds::Sample<gridgaze_Grid> s;
      if (!decode(s)) {
        return true;
      }
      FrameResult* result = resultAt(s->source_time);
      std::vector<float> recorded;
      if (result == nullptr || gdds::gridValues(*s, recorded)) {
        ++report.mapsUnmatched;
        return true;
      }
      ++report.mapsCompared;
      std::uint64_t cells = 0;
      if (recorded.size() != result->obstacles.size()) {
        cells = std::max(recorded.size(), result->obstacles.size());
      } else {
        for (std::size_t i = 0; i < recorded.size(); ++i) {
          cells += recorded[i] != result->obstacles[i] ? 1 : 0;
        }
      }
      if (cells > 0) {
        ++report.mapsDiffering;
        report.cellsDiffering += cells;
        differ(s->source_time);
      }
    } else if (own && topic == gdds::TopicId::GazeCommand) {
      gdds::Sample<gridgaze_GazeCommand> s;
      if (!decode(s)) {
        return true;
      }
      FrameResult* result = resultAt(s->source_time);
      if (result == nullptr || !result->command) {
        return true;
      }
      ++report.commandsCompared;
      const gridgaze_GazeCommand& mine = **result->command;
      if (mine.target.x != s->target.x || mine.target.y != s->target.y || mine.pan != s->pan ||
          mine.tilt != s->tilt || mine.behavior != s->behavior) {
        ++report.commandsDiffering;
        differ(s->source_time);
      }
    }
    return true;
  });
  report.skippedRows = bag.skipped();
  report.mapCells = lastRaw_.size();
  // The stage's own values (the encoded ones move the prior 0.5 to 128/255).
  std::vector<float> raw;
  if (report.frames > report.rejected) {
    raw.assign(lastRaw_.begin(), lastRaw_.end());
  }
  for (const float v : raw) {
    report.mapKnown += v != 0.5F ? 1 : 0;
    report.mapOccupied += v > 0.5F ? 1 : 0;
  }
  report.recordedSeconds = firstTime ? lastTime - *firstTime : 0.0;
  report.wallSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return report;
}

}  // namespace gridgaze::bag
