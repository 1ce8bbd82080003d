// Thesis 7.5 (figure 7.5): inhibition of return, how long the head stares under active gaze
// without and with FOVE (both without our inhibition marks) beside the fixed sweep.
#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <vector>

#include "eval/experiments/context.hpp"
#include "eval/experiments/coverage.hpp"
#include "world/scenario.hpp"

namespace eval {

// Active gaze without inhibition marks, without and with FOVE, on experiment 1 (`exp1`) for each
// of `seeds`; records ior.fove.* and ior.no_fove.*, draws figure-7.5-trajectories.png from the
// first seed's head paths beside `sweep` (7.4's look_around path, panel a).
void runInhibitionOfReturnExperiment(const ExperimentContext& context, const world::Scenario& exp1,
                                     const std::vector<std::uint64_t>& seeds, double duration,
                                     const std::optional<Trajectory>& sweep);

// report.md's "7.5 Inhibition of return": staring and pan entropy of the four head controls,
// figure 7.5.
void writeInhibitionOfReturnSection(std::ostream& md, const Report& report);

}  // namespace eval
