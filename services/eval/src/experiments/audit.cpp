#include <string>

#include "eval/experiments.hpp"
#include "eval/markdown.hpp"

namespace eval {

void defineFilterMetrics(Report& report, const std::string& prefix, const std::string& what) {
  defineMetrics(
      report, prefix + "filters.",
      {{"base_points", "percepts",
        "True base-point percepts (world ScanlineTruth.onBase, not injected outliers) of the "
        "frames the ObstacleGridMap was updated from, " +
            what + "."},
       {"min_occupied_count.false_rejection_percent", "%",
        "Share of those true base points that min-occupied-count refused (peak × ValueScaling "
        "below it: no Gaussian; a filter the thesis does not describe), " +
            what + "."},
       {"line_of_sight.false_rejection_percent", "%",
        "Share of those true base points that the line-of-sight check refused (a nearer Gaussian "
        "of the frame or an occupied map cell on the line from the robot: no Gaussian; a filter "
        "the thesis does not describe), " +
            what + "."},
       {"outlier_filter.false_rejection_percent", "%",
        "Share of those true base points that the thesis' outlier filter (6.1.6: the previous "
        "scanline's percept farther than filter-max-obstacle-within-distance) refused, " +
            what + "."}});
}

void recordFilterMetrics(Report& report, const std::string& prefix, const FilterAudit& filters) {
  recordMetrics(report, prefix + "filters.",
                {{"base_points", filters.basePoints},
                 {"min_occupied_count.false_rejection_percent", filters.minOccupiedPercent()},
                 {"line_of_sight.false_rejection_percent", filters.lineOfSightPercent()},
                 {"outlier_filter.false_rejection_percent", filters.outlierPercent()}});
}

void defineAuditMetrics(Report& report, const std::string& prefix, const std::string& what) {
  defineMetrics(
      report, prefix + "missed_obstacles.",
      {{"sample_percent", "%",
        "Share of the (object, 500 ms sample) pairs in which an object whose base the camera saw "
        "within max-obstacle-distance for at least 1 s in total within the last max-age (5 s) "
        "has no occupied cell (p > 0.55) of the OccupancyGridMap within 0.15 m of its footprint "
        "(test objects and robots; goals and field poles are drawn by the static list), " +
            what + "."},
       {"objects", "objects",
        "Objects missed (as in sample_percent) in at least one sample, " + what + "."},
       {"objects_looked_at", "objects",
        "Objects counted (base seen for at least 1 s within max-age) in at least one sample, " +
            what + "."}});
  defineFilterMetrics(report, prefix, what);
}

void recordAuditMetrics(Report& report, const std::string& prefix, const MissedSummary& missed,
                        const FilterAudit& filters) {
  recordMetrics(report, prefix + "missed_obstacles.",
                {{"sample_percent", missed.missedPercent()},
                 {"objects", missed.objectsMissed},
                 {"objects_looked_at", missed.objectsCounted}});
  recordFilterMetrics(report, prefix, filters);
}

void writeFilterSection(std::ostream& md, const Report& report) {
  md << "## Filters the thesis does not describe\n\n"
     << "The sensor model (grid::CameraSensorModel) refuses an obstacle percept's Gaussian for two "
        "reasons 6.1.6 does not give: min-occupied-count (its peak after ValueScaling is below "
        "the count: a Gaussian smeared by head motion or a poorly localized robot) and the "
        "line-of-sight check (a nearer Gaussian of the frame or an occupied cell of the map lies "
        "on the line from the robot). Measured from outside, from the sensor model's decision per "
        "scanline against the world's truth of that scanline: of the true base points (the "
        "camera saw where an object stands) of the frames the map was updated from, the share "
        "each filter dropped. The thesis' outlier filter is beside them.\n\n";
  tableHeader(md, {"experiment", "true base points", "min-occupied-count [%]", "line of sight [%]",
                   "outlier filter (thesis) [%]"});
  const std::pair<const char*, std::string> rows[] = {
      {"7.2 validity (fast sweeps)", "validity."},
      {"7.3 experiment 1", "accuracy.exp1."},
      {"7.3 experiment 2", "accuracy.exp2."},
      {"7.3 experiment 3", "accuracy.exp3."},
      {"7.4 experiment 1, active gaze", "coverage.exp1.active."},
      {"7.4 experiment 1, ball tracking", "coverage.exp1.ball_tracking."},
      {"7.4 experiment 2, active gaze", "coverage.exp2.active."},
      {"team (all robots)", "team."}};
  for (const auto& [name, prefix] : rows) {
    const std::string p = prefix + "filters.";
    if (report.find(p + "base_points") == nullptr) {
      continue;
    }
    tableRow(md, {name, cell(report, p + "base_points", 0),
                  cell(report, p + "min_occupied_count.false_rejection_percent", 2),
                  cell(report, p + "line_of_sight.false_rejection_percent", 2),
                  cell(report, p + "outlier_filter.false_rejection_percent", 2)});
  }
  md << "\n";
}

}  // namespace eval
