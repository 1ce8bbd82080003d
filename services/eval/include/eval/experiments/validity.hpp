// Thesis 7.2 (figure 7.2): validity, the phantom obstacles of the sector model and of the grid
// when the head sweeps fast over three poles and a box and false percepts come in.
#pragma once

#include <cstdint>
#include <ostream>
#include <vector>

#include "eval/experiments/context.hpp"
#include "world/scenario.hpp"

namespace eval {

// runValidity on `figure72` once per seed; records validity.*, draws figure-7.2-validity.png
// from the first seed.
void runValidityExperiment(const ExperimentContext& context, const world::Scenario& figure72,
                           const std::vector<std::uint64_t>& seeds, double duration);

// report.md's "7.2 Validity": phantoms of both models beside the thesis', figure 7.2.
void writeValiditySection(std::ostream& md, const Report& report);

}  // namespace eval
