// gridgaze-eval --bag (issue 21 item 4): the evaluation's metrics that need no ground truth,
// computed on a recorded team run: each robot's recorded inputs replayed offline into the
// deployed stages (bag::OfflineReplay) give the runtime per frame; the head's recorded pan gives
// 7.5's staring share and pan entropy; the teammates' shares their sizes and rate; the last map
// its statistics; the comparison with the recorded outputs says whether the replay reproduced
// the run. Writes report.md and report.json as gridgaze-eval does.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "eval/report.hpp"

namespace eval {

struct BagEvaluationOptions {
  std::filesystem::path bag;
  std::filesystem::path out;  // report.md and report.json go here (created)
  // The YAML files the services ran with (empty: the stages' defaults).
  std::string mappingYaml;
  std::string teamYaml;
  std::string gazeYaml;
  std::string commandLine;  // for the report's head
  std::ostream* progress = nullptr;
};

// Replays every robot with a robot_state topic in the bag; metrics bag.robot<R>.* and the
// robots' means as bag.*. Throws bag::BagError for a bag that cannot be read.
Report evaluateBag(const BagEvaluationOptions& options);

}  // namespace eval
