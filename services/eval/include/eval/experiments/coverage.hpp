// Thesis 7.4 (tables 7.6 and 7.7): observation coverage, the ball validity and the share of the
// field and of the robot's front observed under active gaze and under fixed head behaviours,
// with the robot standing (experiment 1) and walking around the ball (experiment 2).
#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "eval/coverage.hpp"
#include "eval/experiments/context.hpp"
#include "world/scenario.hpp"

namespace eval {

// The head's path over a run (rad, every frame), for figure 7.5.
struct Trajectory {
  std::vector<double> pan;
  std::vector<double> tilt;
};

// The measures of a coverage run under `prefix` (ball_validity, field_observed, front_observed
// with the thesis' three values when it has them, staring, pan_entropy), for 7.4 and 7.5.
void defineCoverageMetrics(Report& report, const std::string& prefix, const std::string& what,
                           const double* thesisValues);
void recordCoverageMetrics(Report& report, const std::string& prefix, const RunResult& run);

// Experiment 1 (active gaze, the look_around sweep, ball tracking) on each of `exp1Seeds` and
// experiment 2 (active gaze, look at ball, the sweep) on each of `exp2Seeds`; records
// coverage.exp1.* and coverage.exp2.*. Returns the sweep's head path of experiment 1's first
// seed (figure 7.5 a), none without seeds.
std::optional<Trajectory> runCoverageExperiment(const ExperimentContext& context,
                                                const world::Scenario& exp1,
                                                const std::vector<std::uint64_t>& exp1Seeds,
                                                const world::Scenario& exp2,
                                                const std::vector<std::uint64_t>& exp2Seeds,
                                                double duration);

// report.md's "7.4 Observation coverage": tables 7.6 and 7.7 beside the thesis'.
void writeCoverageSection(std::ostream& md, const Report& report, double duration);

}  // namespace eval
