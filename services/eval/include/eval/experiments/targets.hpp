// The targets (issue 8) read against the experiments' metrics once all have run: no
// phantoms (7.2), σ (7.3), coverage (7.4), the team's and OctoMap's.
#pragma once

#include <ostream>

#include "eval/report.hpp"

namespace eval {

// Reads every target against the report's metrics (they must have run) and keeps them in it.
void addTargets(Report& report);

// report.md's "Targets" table and the count of those missed.
void writeTargetsSection(std::ostream& md, const Report& report);

// report.md's "Where we fall short": every target missed, with our value and the bound.
void writeShortfallSection(std::ostream& md, const Report& report);

}  // namespace eval
