// OfflineReplay: one robot's recorded inputs from a bag fed straight into pipeline::MappingStage
// and pipeline::GazeStage in one process, as fast as they run (issue 21, item 2a), and the
// results compared with the outputs the live services recorded.
//
// Inputs go in as the services take them: in the bag's order (the writers' source timestamps,
// then row id), percepts are kept until the robot_state of their time starts the frame
// (service::FrameAssembly), the newest ball goes with the next state, and the teammates' shares
// that came since the previous state go with it (the stage fuses a share at the first frame after
// its source time, so its arrival within a frame does not matter). Samples go through the same
// validation and conversions (dds/convert.hpp) as in the services, and the obstacle map and gaze
// feed through the encoding the recorded obstacle_map used, as the live gaze received them.
// No DDS: only Cyclone's CDR stream code decodes (bag/cdr.hpp).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bag/bag_file.hpp"
#include "pipeline/gaze_stage.hpp"
#include "pipeline/mapping_stage.hpp"

namespace gridgaze::bag {

struct OfflineReplayOptions {
  std::uint16_t team = 1;
  std::uint16_t robot = 1;
  // Fuse the teammates' recorded shares (as a mapper without --no-team).
  bool teamSharing = true;
  // Step only the frames whose obstacle map the live mapper published: a frame the recorder got
  // but the live mapper lost (best effort) would otherwise be stepped here only and part the runs.
  // Without any recorded obstacle_map of the robot every frame is stepped.
  bool onlyRecordedFrames = true;
  // The YAML files the services load (empty: the stage's defaults).
  std::string mappingYaml;
  std::string teamYaml;
  std::string gazeYaml;
  // --set key=value: names of config/mapping.yaml, team.yaml or gaze.yaml.
  std::vector<std::pair<std::string, std::string>> overrides;
};

struct OfflineReplayReport {
  std::uint64_t frames = 0;         // robot_state samples stepped
  std::uint64_t framesSkipped = 0;  // not stepped: the live mapper published no map of them
  std::uint64_t rejected = 0;       // frames the mapping stage rejected
  std::uint64_t percepts = 0;
  std::uint64_t balls = 0;
  std::uint64_t shares = 0;                // teammates' shares handed to the stage
  std::uint64_t decisions = 0;             // gaze decisions
  std::uint64_t undecodable = 0;           // CDR that does not deserialise (skipped)
  std::uint64_t invalid = 0;               // decoded but refused by dds::validate (skipped)
  std::uint64_t skippedRows = 0;           // rows of no listed topic (BagReader::skipped)
  std::vector<std::string> foreignTopics;  // listed, of another naming or type: not replayed
  // Comparison against the recorded outputs of the robot, frame by frame (by source time).
  std::uint64_t mapsCompared = 0;
  std::uint64_t mapsDiffering = 0;
  std::uint64_t cellsDiffering = 0;  // summed over the compared maps
  std::uint64_t mapsUnmatched = 0;   // recorded maps of no frame replayed
  std::uint64_t commandsCompared = 0;
  std::uint64_t commandsDiffering = 0;    // target, pan or tilt not equal
  std::optional<double> firstDifference;  // s, source time of the first differing output
  // Metrics that need no ground truth (issue 21 item 4, in place of gridgaze-eval --bag):
  double mappingSeconds = 0.0;     // summed MappingStage::step time
  double mappingMaxSeconds = 0.0;  // the slowest step
  double gazeSeconds = 0.0;        // summed GazeStage::step time
  double gazeMaxSeconds = 0.0;
  std::uint64_t sharePayloadBytes = 0;  // zstd payload of the teammates' shares fused
  std::uint64_t sharePayloadMax = 0;
  std::uint64_t newTargets = 0;       // gaze decisions that chose a new target
  std::uint64_t mapCells = 0;         // the last obstacle map: cells,
  std::uint64_t mapKnown = 0;         // of them not at the prior 0.5,
  std::uint64_t mapOccupied = 0;      // and above it (evidence of an obstacle)
  std::vector<double> headPan;        // rad, the recorded head pan of each frame with percepts
  double recordedSeconds = 0.0;       // source time span of the frames
  double wallSeconds = 0.0;           // time the replay took
  std::vector<std::string> problems;  // first few skipped samples, named
};

class OfflineReplay {
 public:
  // Throws grid::ParameterError (bad YAML) or std::invalid_argument (an unknown --set key or a
  // value its table refuses, named).
  explicit OfflineReplay(const OfflineReplayOptions& options);
  ~OfflineReplay();
  OfflineReplay(const OfflineReplay&) = delete;
  OfflineReplay& operator=(const OfflineReplay&) = delete;

  OfflineReplayReport run(BagReader& bag);

  const pipeline::MappingStage& mapping() const { return *mapping_; }
  // The last frame's obstacle map values as the gaze saw them and the last decision's target.
  const std::vector<float>& lastObstacleValues() const { return values_; }

 private:
  OfflineReplayOptions options_;
  std::unique_ptr<pipeline::MappingStage> mapping_;
  std::unique_ptr<pipeline::GazeStage> gaze_;
  std::vector<float> values_;
  std::vector<float> lastRaw_;  // the last frame's obstacle values as the stage computed them
};

}  // namespace gridgaze::bag
