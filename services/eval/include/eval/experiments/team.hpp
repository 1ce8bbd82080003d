// The team against one robot (thesis 8.1, beyond chapter 7): three robots of team.yaml sharing
// their maps, against what each one's own map knows alone.
#pragma once

#include <cstdint>
#include <ostream>
#include <vector>

#include "eval/experiments/context.hpp"
#include "world/scenario.hpp"

namespace eval {

// runTeam on `team` once per seed; records team.* (solo, fused and union coverage and accuracy,
// the weakest robot's ball validity and front, bytes sent) and team.robotN.* per robot.
void runTeamExperiment(const ExperimentContext& context, const world::Scenario& team,
                       const std::vector<std::uint64_t>& seeds, double duration);

// report.md's "Team: one robot against three sharing maps": the team table and one row per
// robot.
void writeTeamSection(std::ostream& md, const Report& report);

}  // namespace eval
