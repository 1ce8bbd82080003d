// Thesis 7.1 (tables 7.3 and 7.1, figure 7.1): the time per frame of each component of one
// robot's pipeline, with and without the entropy look-up table, on the goalie of team.yaml.
#pragma once

#include <cstdint>
#include <ostream>
#include <vector>

#include "eval/experiments/context.hpp"
#include "eval/octomap_comparison.hpp"
#include "world/scenario.hpp"

namespace eval {

// Per seed, one timed run of `team` with the look-up table and one with the exact log2; records
// runtime.*, draws figure-7.1-runtime.png from the first seed. Returns each seed's percept rays
// of its run with the look-up table, which the OctoMap comparison inserts again.
std::vector<std::vector<RayFrame>> runRuntimeExperiment(const ExperimentContext& context,
                                                        const world::Scenario& team,
                                                        const std::vector<std::uint64_t>& seeds,
                                                        double duration);

// report.md's "7.1 Runtime": table 7.3 (per component), table 7.1 (with and without the
// look-up table) and figure 7.1.
void writeRuntimeSection(std::ostream& md, const Report& report);

}  // namespace eval
