#include <string>

#include "eval/coverage.hpp"
#include "eval/experiments.hpp"
#include "eval/mapping_experiments.hpp"
#include "eval/markdown.hpp"
#include "eval/thesis_values.hpp"

namespace eval {

namespace {

// The three states of table 7.5, in its order: key, the report.md row, what is measured, the
// thesis' σ per experiment and where runAccuracy keeps the errors.
struct State {
  const char* key;
  const char* name;
  const char* what;
  const double* thesisSigma;
  Spread AccuracyResult::*errors;
};

const State kStates[] = {
    {"sector", "sector model",
     "the sector representatives (4.2) whose nearest obstacle is the pole", thesis::kTable75Sector,
     &AccuracyResult::sector},
    {"occupied", "occupied state",
     "the occupied cells (p > 0.55) whose nearest obstacle is the pole", thesis::kTable75Occupied,
     &AccuracyResult::occupied},
    {"free", "free state",
     "the free cells (p < 0.45) that border a not-free cell within 0.3 m of the pole",
     thesis::kTable75Free, &AccuracyResult::free}};

std::string experimentPrefix(int k) {
  return "accuracy.exp" + std::to_string(k + 1) + ".";
}

// The metrics of table 7.4's experiment k + 1.
void defineAccuracyMetrics(Report& report, int k) {
  const std::string p = experimentPrefix(k);
  const std::string where = "table-7.4-experiment-" + std::to_string(k + 1) + ".yaml";
  for (const State& s : kStates) {
    const std::string what = s.what;
    defineMetrics(
        report, p + s.key + ".",
        {{"sigma_truth_mm", "mm",
          "Deviation about the truth (root mean square) of the errors of " + what +
              ", every 500 ms, " + where +
              "; the error is the distance to the pole's centre minus its radius.",
          s.thesisSigma[k]},
         {"sigma_mean_mm", "mm",
          "Standard deviation about their mean of the same errors of " + what + ", " + where + "."},
         {"mean_error_mm", "mm", "Mean error (bias) of " + what + ", " + where + "."}});
  }
  defineMetrics(
      report, p + "occupied.",
      {{"bound_mm", "mm",
        "Largest error an occupied cell can have under the camera model: sqrt(2 ln(1 / "
        "min-occupied-count)) σ_radial plus half a cell diagonal, " +
            where + "."},
       {"samples", "cells", "Occupied-cell errors recorded over the run, " + where + "."}});
  defineMetrics(report, p,
                {{"smear_mean_cm2", "cm²",
                  "Mean over the 500 ms samples of the smear (occupied area whose cell centres lie "
                  "outside every obstacle's footprint grown by one cell), " +
                      where + "."}});
  defineFilterMetrics(report, p, where);
}

void recordAccuracy(Report& report, int k, const AccuracyResult& a) {
  const std::string p = experimentPrefix(k);
  for (const State& s : kStates) {
    const Spread& spread = a.*s.errors;
    recordMetrics(report, p + s.key + ".",
                  {{"sigma_truth_mm", 1000.0 * spread.rms()},
                   {"sigma_mean_mm", 1000.0 * spread.sigma()},
                   {"mean_error_mm", 1000.0 * spread.mean()}});
  }
  recordMetrics(report, p + "occupied.",
                {{"bound_mm", 1000.0 * a.bound}, {"samples", a.occupied.n}});
  recordMetrics(report, p, {{"smear_mean_cm2", a.smearMean}});
  recordFilterMetrics(report, p, a.filters);
}

}  // namespace

void runAccuracyExperiment(const ExperimentContext& context,
                           const std::vector<world::Scenario>& table74,
                           const std::vector<std::uint64_t>& seeds, double duration) {
  for (int k = 0; k < static_cast<int>(table74.size()); ++k) {
    defineAccuracyMetrics(context.report, k);
    const world::Scenario& scene = table74[static_cast<std::size_t>(k)];
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      AccuracyOptions o;
      o.duration = duration;
      o.seed = seeds[i];
      if (i == 0) {
        o.figurePath =
            (context.out / ("table-7.4-experiment-" + std::to_string(k + 1) + ".png")).string();
      }
      const AccuracyResult a = runAccuracy(scene, o);
      recordAccuracy(context.report, k, a);
      context.progress.done("7.3 accuracy experiment " + std::to_string(k + 1) + ", seed " +
                            std::to_string(seeds[i]) + ": occupied σ " +
                            format(1000.0 * a.occupied.rms(), 1) + " mm, sector σ " +
                            format(1000.0 * a.sector.rms(), 1) + " mm");
    }
  }
}

void writeAccuracySection(std::ostream& md, const Report& report) {
  md << "## 7.3 Accuracy (tables 7.4 and 7.5)\n\n"
     << "A pole at the placements of table 7.4; every 500 ms the error of every occupied cell "
        "(p > 0.55), free-edge cell (p < 0.45) and sector representative nearest the pole: the "
        "distance to its centre minus its radius. σ is the deviation of these errors about the "
        "truth (error 0, so a bias counts: 7.3 measures \"the distance to the real obstacle "
        "position\", and only so do the sector model's large σ make sense); the standard "
        "deviation about the errors' own mean and the mean (bias) are given beside it. The free "
        "state's cells are our reading (7.3 does not say which free cells): free cells bordering "
        "a not-free cell within 0.3 m of the pole, error = distance to the surface.\n\n";
  tableHeader(md, {"experiment (Δx, Δy mm)", "state", "σ [mm]", "thesis σ [mm]",
                   "about the mean [mm]", "bias [mm]"});
  for (int k = 0; k < 3; ++k) {
    const std::string experiment = std::to_string(k + 1) + " (" + format(thesis::kTable74Dx[k], 0) +
                                   ", " + format(thesis::kTable74Dy[k], 0) + ")";
    for (const State& s : kStates) {
      const std::string q = experimentPrefix(k) + s.key + ".";
      tableRow(md, {&s == kStates ? experiment : std::string(), s.name,
                    cell(report, q + "sigma_truth_mm", 1), format(s.thesisSigma[k], 1),
                    cell(report, q + "sigma_mean_mm", 1), cell(report, q + "mean_error_mm", 1)});
    }
  }
  md << "\nSmear (occupied area outside the pole's footprint grown by one cell, mean over the "
        "samples) [cm²]: ";
  for (int k = 0; k < 3; ++k) {
    md << (k == 0 ? "" : ", ") << "experiment " << k + 1 << " "
       << cell(report, experimentPrefix(k) + "smear_mean_cm2", 0);
  }
  md << ".\n";
  md << "\n![table 7.4 experiment 1](table-7.4-experiment-1.png)\n\n";
}

}  // namespace eval
