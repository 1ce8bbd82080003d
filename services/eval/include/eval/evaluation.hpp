// gridgaze-eval's work (issue 8): reruns thesis chapter 7's experiments on the simulated world
// (7.1 runtime, 7.2 validity, 7.3 accuracy, 7.4 observation coverage, 7.5 inhibition of return),
// the team against one robot, and OctoMap beside our beam updates, deterministically in one
// process; writes DIR/report.md, DIR/report.json and PNG figures.
#pragma once

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

#include "eval/report.hpp"
#include "eval/seeds.hpp"
#include "world/camera_rig.hpp"

namespace eval {

struct EvaluationOptions {
  std::filesystem::path out;          // created when missing
  bool quick = false;                 // shorter runs (CI)
  int seeds = 0;                      // seeds per experiment; 0: 1 when quick, else 5
  SeedSet seedSet = SeedSet::Report;  // the report's tables are over the report set
  std::filesystem::path scenarioDir = GRIDGAZE_SCENARIO_DIR;
  // The world's camera in every scenario instead of the scenario's own (issue 15: the idealised
  // camera's figures beside the realistic ones): its error sources at their defaults
  // (Realistic) or off (Idealised), the scenario's intrinsics kept. Nullopt: as the scenarios say.
  std::optional<world::CameraModelKind> camera;
  std::ostream* progress = nullptr;  // one line per run; null: silent
  std::string commandLine;           // written into the report
};

// Runs everything, writes the files and returns the report (the CI test reads it).
Report evaluate(const EvaluationOptions& options);

}  // namespace eval
