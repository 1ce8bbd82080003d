#include <string>

#include "eval/experiments.hpp"
#include "eval/markdown.hpp"
#include "eval/thesis_values.hpp"

namespace eval {

namespace {

// 7.4: active gaze's three measures at least the thesis' active gaze of `table` (7.6 or 7.7).
void addCoverageTargets(Report& report, const std::string& table, const std::string& experiment,
                        const double* thesisActive) {
  const char* columns[] = {"ball_validity", "field_observed", "front_observed"};
  const char* columnNames[] = {"ball validity", "field observed", "front observed"};
  for (int c = 0; c < 3; ++c) {
    report.target("7.4 table " + table + ": active gaze " + columnNames[c] +
                      " at least the thesis' active gaze",
                  "coverage." + experiment + ".active." + columns[c], true, thesisActive[c]);
  }
}

int missedTargets(const Report& report) {
  int missed = 0;
  for (const Target& t : report.targets()) {
    missed += t.met ? 0 : 1;
  }
  return missed;
}

std::string boundOf(const Target& t) {
  return (t.atLeast ? "≥ " : "≤ ") + format(t.bound, 2);
}

}  // namespace

void addTargets(Report& report, bool timed) {
  report.target("7.2: no phantom obstacles in the grid", "validity.grid.max_phantom_cells", false,
                0.0);
  for (int k = 0; k < 3; ++k) {
    report.target(
        "7.3: occupied-state σ no worse than the thesis', experiment " + std::to_string(k + 1),
        "accuracy.exp" + std::to_string(k + 1) + ".occupied.sigma_truth_mm", false,
        thesis::kTable75Occupied[k]);
  }
  addCoverageTargets(report, "7.6", "exp1", thesis::kTable76Active);
  addCoverageTargets(report, "7.7", "exp2", thesis::kTable77Active);
  report.target("team: three robots observe at least 95 % of the field",
                "team.union.field_observed", true, 95.0);
  report.target("team: every robot keeps ball validity at least 90 %", "team.min_ball_validity",
                true, 90.0);
  report.target("team: every robot's ball known (own or team ball) at least 90 % of the time",
                "team.min_ball_known_with_team", true, 90.0);
  report.target("team: every robot observes its front at least 99 %", "team.min_front_observed",
                true, 99.0);
  if (timed) {  // a sanitizer build times nothing (build_info.hpp)
    report.target("OctoMap: our beam updates at least 10 times OctoMap's", "octomap.ratio", true,
                  10.0);
  }
}

void writeTargetsSection(std::ostream& md, const Report& report) {
  md << "## Targets\n\n";
  tableHeader(md, {"target", "ours", "bound", "met"});
  for (const Target& t : report.targets()) {
    tableRow(md, {t.name, format(t.value, 2), boundOf(t), t.met ? "yes" : "**NO**"});
  }
  const int missed = missedTargets(report);
  md << "\n"
     << (missed == 0 ? std::string("Every target is met.")
                     : std::to_string(missed) + " of " + std::to_string(report.targets().size()) +
                           " targets are not met (marked **NO**); the sections below "
                           "say where we fall short.")
     << "\n\n";
}

void writeShortfallSection(std::ostream& md, const Report& report) {
  md << "\n## Where we fall short\n\n";
  if (missedTargets(report) == 0) {
    md << "Nowhere: every target is met.\n";
  }
  for (const Target& t : report.targets()) {
    if (!t.met) {
      md << "- " << t.name << ": ours " << format(t.value, 2) << ", the target " << boundOf(t)
         << ".\n";
    }
  }
}

}  // namespace eval
