// OctoMap beside our beam updates (a peer on the same work, beyond chapter 7): the percept rays
// of 7.1's runs inserted into a fresh ObstacleGridMap and into an OcTree, both timed.
#pragma once

#include <cstdint>
#include <ostream>
#include <vector>

#include "eval/experiments/context.hpp"
#include "eval/octomap_comparison.hpp"
#include "world/scenario.hpp"

namespace eval {

// Per seed, compareWithOctomap on that seed's rays (`rays[i]` of `seeds[i]`, as
// runRuntimeExperiment returns them) on `team`'s carpet at the default resolution; records
// octomap.*.
void runOctomapExperiment(const ExperimentContext& context, const world::Scenario& team,
                          const std::vector<std::uint64_t>& seeds,
                          const std::vector<std::vector<RayFrame>>& rays);

// report.md's "OctoMap beside our beam updates": rays per second of both and their ratio.
void writeOctomapSection(std::ostream& md, const Report& report);

}  // namespace eval
