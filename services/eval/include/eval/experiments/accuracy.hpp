// Thesis 7.3 (tables 7.4 and 7.5): accuracy, σ of the errors of the sector model's
// representatives and of the occupied and free cells at a pole in three placements.
#pragma once

#include <ostream>
#include <vector>

#include "eval/experiments/context.hpp"
#include "world/scenario.hpp"

namespace eval {

// runAccuracy on each of table 7.4's three scenarios (`table74[k]` is experiment k + 1) for its
// first `seedCount` seeds; records accuracy.expN.*, draws table-7.4-experiment-N.png from each
// experiment's first seed.
void runAccuracyExperiment(const ExperimentContext& context,
                           const std::vector<world::Scenario>& table74, int seedCount,
                           double duration);

// report.md's "7.3 Accuracy": table 7.5's σ per experiment and state beside the thesis'.
void writeAccuracySection(std::ostream& md, const Report& report);

}  // namespace eval
