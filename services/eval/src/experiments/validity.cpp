#include <string>

#include "eval/experiments.hpp"
#include "eval/mapping_experiments.hpp"
#include "eval/markdown.hpp"
#include "eval/thesis_values.hpp"

namespace eval {

namespace {

void defineValidityMetrics(Report& report) {
  defineMetrics(
      report, "validity.",
      {{"grid.max_phantom_cells", "cells",
        "Most occupied cells (p > 0.55) farther than 0.3 m from every obstacle of the truth in "
        "any 500 ms sample after the first 3 s of figure-7.2.yaml.",
        thesis::kGridPhantomsFigure72},
       {"grid.phantom_cells_end", "cells",
        "Occupied cells farther than 0.3 m from every obstacle at the end of the run."},
       {"grid.phantom_sample_percent", "%",
        "Share of the 500 ms samples in which the grid has at least one phantom cell."},
       {"sector.max_phantoms", "sectors",
        "Most sector representatives (4.2) farther than 0.3 m from every obstacle in any 500 ms "
        "sample.",
        thesis::kSectorPhantomsFigure72},
       {"sector.mean_phantoms", "sectors",
        "Phantom sector representatives per 500 ms sample, on average."},
       {"sector.phantom_sample_percent", "%",
        "Share of the 500 ms samples in which the sector model has at least one phantom."},
       {"objects_mapped", "objects",
        "Test objects (three poles, one box) with at least two occupied cells within 0.1 m of "
        "their footprint at the end."},
       {"outliers_injected", "percepts",
        "False obstacle percepts the simulated perceptor produced during the run."},
       {"grid.max_phantom_cells_15cm", "cells",
        "Most occupied cells (p > 0.55) farther than 0.15 m (three cells) from every obstacle of "
        "the truth in any 500 ms sample after the first 3 s."},
       {"grid.phantom_cells_end_15cm", "cells",
        "Occupied cells farther than 0.15 m from every obstacle at the end of the run."},
       {"grid.phantom_sample_percent_15cm", "%",
        "Share of the 500 ms samples in which the grid has an occupied cell farther than 0.15 m "
        "from every obstacle."},
       {"sector.max_phantoms_15cm", "sectors",
        "Most sector representatives farther than 0.15 m from every obstacle in any 500 ms "
        "sample."},
       {"sector.phantom_sample_percent_15cm", "%",
        "Share of the 500 ms samples in which the sector model has a representative farther than "
        "0.15 m from every obstacle."},
       {"grid.smear_mean_cm2", "cm²",
        "Mean over the 500 ms samples of the smear: the area of the occupied cells whose centre "
        "lies outside every obstacle's footprint grown by one cell (5 cm), each cell whole."},
       {"grid.smear_max_cm2", "cm²", "The largest smear of any 500 ms sample."},
       {"grid.smear_end_cm2", "cm²", "The smear at the end of the run."}});
  defineAuditMetrics(report, "validity.", "figure-7.2.yaml");
}

// Percent of `count` in `samples` (0 without samples).
double percentOf(int count, int samples) {
  return samples > 0 ? 100.0 * count / samples : 0.0;
}

void recordValidity(Report& report, const ValidityResult& v) {
  int mapped = 0;
  for (const auto& [name, cells] : v.objectCells) {
    mapped += cells >= 2 ? 1 : 0;
  }
  recordMetrics(
      report, "validity.",
      {{"grid.max_phantom_cells", v.gridMaxPhantoms},
       {"grid.phantom_cells_end", v.gridPhantoms},
       {"grid.phantom_sample_percent", percentOf(v.gridPhantomSamples, v.samples)},
       {"sector.max_phantoms", v.sectorMaxPhantoms},
       {"sector.mean_phantoms", v.sectorMeanPhantoms},
       {"sector.phantom_sample_percent", percentOf(v.sectorPhantomSamples, v.samples)},
       {"objects_mapped", mapped},
       {"outliers_injected", v.outliersInjected},
       {"grid.max_phantom_cells_15cm", v.gridMaxStrictPhantoms},
       {"grid.phantom_cells_end_15cm", v.gridStrictPhantoms},
       {"grid.phantom_sample_percent_15cm", percentOf(v.gridStrictPhantomSamples, v.samples)},
       {"sector.max_phantoms_15cm", v.sectorMaxStrictPhantoms},
       {"sector.phantom_sample_percent_15cm", percentOf(v.sectorStrictPhantomSamples, v.samples)},
       {"grid.smear_mean_cm2", v.smearMean},
       {"grid.smear_max_cm2", v.smearMax},
       {"grid.smear_end_cm2", v.smearEnd}});
  recordAuditMetrics(report, "validity.", v.missed, v.filters);
}

}  // namespace

void runValidityExperiment(const ExperimentContext& context, const world::Scenario& figure72,
                           const std::vector<std::uint64_t>& seeds, double duration) {
  defineValidityMetrics(context.report);
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    ValidityOptions o;
    o.duration = duration;
    o.seed = seeds[i];
    if (i == 0) {
      o.figurePath = (context.out / "figure-7.2-validity.png").string();
    }
    const ValidityResult v = runValidity(figure72, o);
    recordValidity(context.report, v);
    context.progress.done("7.2 validity, seed " + std::to_string(seeds[i]) + ": grid " +
                          std::to_string(v.gridMaxPhantoms) +
                          " phantom cells at most, sector model " +
                          std::to_string(v.sectorMaxPhantoms));
  }
}

void writeValiditySection(std::ostream& md, const Report& report) {
  md << "## 7.2 Validity (figure 7.2)\n\n"
     << "Three poles and a box (figure-7.2.yaml); the head sweeps over them at up to 1.9 rad/s, "
        "the world injects false obstacle percepts. A phantom is an occupied cell or a sector "
        "representative farther than 0.3 m from every obstacle.\n\n";
  tableHeader(md, {"measure", "sector model", "occupancy grid", "thesis (sector / grid)"});
  tableRow(md, {"most phantoms in a 500 ms sample", cell(report, "validity.sector.max_phantoms", 1),
                cell(report, "validity.grid.max_phantom_cells", 1),
                "≥ " + format(thesis::kSectorPhantomsFigure72, 0) + " / " +
                    format(thesis::kGridPhantomsFigure72, 0)});
  tableRow(md,
           {"samples with a phantom [%]", cell(report, "validity.sector.phantom_sample_percent", 1),
            cell(report, "validity.grid.phantom_sample_percent", 1), "–"});
  tableRow(md, {"phantoms per sample (sector) / at the end (grid)",
                cell(report, "validity.sector.mean_phantoms", 2),
                cell(report, "validity.grid.phantom_cells_end", 1), "–"});
  tableRow(md, {"most phantoms in a 500 ms sample, at 0.15 m",
                cell(report, "validity.sector.max_phantoms_15cm", 1),
                cell(report, "validity.grid.max_phantom_cells_15cm", 1), "–"});
  tableRow(md, {"samples with a phantom at 0.15 m [%]",
                cell(report, "validity.sector.phantom_sample_percent_15cm", 1),
                cell(report, "validity.grid.phantom_sample_percent_15cm", 1), "–"});
  tableRow(md, {"phantom cells at the end, at 0.15 m", "–",
                cell(report, "validity.grid.phantom_cells_end_15cm", 1), "–"});
  tableRow(md, {"smear: mean / most / at the end [cm²]", "–",
                cell(report, "validity.grid.smear_mean_cm2", 0) + " / " +
                    cell(report, "validity.grid.smear_max_cm2", 0) + " / " +
                    cell(report, "validity.grid.smear_end_cm2", 0),
                "–"});
  tableRow(md, {"missed obstacles: samples [%] / objects", "–",
                cell(report, "validity.missed_obstacles.sample_percent", 1) + " / " +
                    cell(report, "validity.missed_obstacles.objects", 1),
                "–"});
  md << "\nStricter than 7.2 (issue 15): a phantom at 0.15 m (three cells) as well as 0.3 m; the "
        "smear is the occupied area outside every obstacle's footprint grown by one cell; an "
        "obstacle is missed in a sample when the camera saw its base within max-obstacle-distance "
        "for at least 1 s in total within the last max-age (5 s) and the grid holds no occupied "
        "cell within 0.15 m of it.\n\n"
     << "Objects in the grid (of 4): " << cell(report, "validity.objects_mapped", 1)
     << "; false percepts injected: " << cell(report, "validity.outliers_injected", 0) << ".\n\n"
     << "![figure 7.2](figure-7.2-validity.png)\n\n";
}

}  // namespace eval
