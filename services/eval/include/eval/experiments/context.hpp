// What every experiment of gridgaze-eval (thesis chapter 7) shares: how long each runs, the
// report it records into, the progress lines it prints and the directory its figures go to.
#pragma once

#include <chrono>
#include <filesystem>
#include <ostream>
#include <string>

#include "eval/report.hpp"

namespace eval {

// How long each experiment runs (s). Full runs take the thesis' 60 s where it names a duration
// (7.4); 7.2 and 7.3 name none. Quick runs (CI) shorten 7.1, 7.4/7.5 and the team.
struct Durations {
  double runtime;
  double validity;
  double accuracy;
  double coverage;  // 7.4 and 7.5
  double team;
};

Durations durationsFor(bool quick);

// Progress: one line per run with its number, the elapsed time and what it was.
class Progress {
 public:
  using Clock = std::chrono::steady_clock;
  Progress(std::ostream* out, int total);  // out null: silent
  void done(const std::string& what);
  double elapsed() const;  // s since construction

 private:
  std::ostream* out_;
  int total_;
  int count_ = 0;
  Clock::time_point start_;
};

// The report an experiment records into, its progress and where its figures go.
struct ExperimentContext {
  Report& report;
  Progress& progress;
  const std::filesystem::path& out;
};

}  // namespace eval
