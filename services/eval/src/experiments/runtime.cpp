#include <array>
#include <string>

#include "eval/build_info.hpp"
#include "eval/coverage.hpp"
#include "eval/experiments.hpp"
#include "eval/markdown.hpp"
#include "eval/plot.hpp"
#include "eval/thesis_values.hpp"
#include "grid/map_rendering.hpp"

namespace eval {

namespace {

constexpr double kFrameMs = 1000.0 / thesis::kFrameRate;
constexpr const char* kPlayed = "the goalie (robot-1) of team.yaml under active gaze";

// The parts a frame's time is told in (table 7.3's rows and ours), in the report's order.
struct Component {
  const char* key;
  const char* what;
  double (*ms)(const FrameTiming&);
};

constexpr Component kComponents[] = {
    {"obstacle_map", "ObstacleGridMap update (sensor model and aging, 6.1.6, 6.2)",
     [](const FrameTiming& t) { return t.obstacle; }},
    {"occupancy_map", "OccupancyGridMap composition (6.2)",
     [](const FrameTiming& t) { return t.occupancy; }},
    {"entropy_gaze", "EntropyGridMap, particles, FOVE and the gaze choice (6.3)",
     [](const FrameTiming& t) { return t.gaze; }},
    {"occupancy_total", "obstacle and occupancy map together (the thesis' 'occupancy grid map')",
     [](const FrameTiming& t) { return t.obstacle + t.occupancy; }},
    {"total", "all three components",
     [](const FrameTiming& t) { return t.obstacle + t.occupancy + t.gaze; }}};
constexpr std::size_t kEntropyGaze = 2;
constexpr std::size_t kTotal = 4;

void defineRuntimeMetrics(Report& report) {
  for (const char* lut : {"lut", "exact"}) {
    const std::string p = std::string("runtime.") + lut + ".";
    const std::string how = std::string(lut) == "lut" ? "with the entropy look-up table"
                                                      : "with the exact log2 entropy";
    for (const Component& c : kComponents) {
      for (const char* stat : {"min", "max", "mean"}) {
        report.define(p + c.key + "." + stat + "_ms", "ms",
                      std::string(stat) + " over the frames of " + kPlayed +
                          " of the time per frame of the " + c.what + ", " + how +
                          ", steady clock, one core.");
      }
      report.define(p + c.key + ".cpu_percent", "%",
                    std::string("Mean time per frame of the ") + c.what + ", " + how +
                        ", as a share of the 33.3 ms a 30 Hz frame has.");
    }
  }
  report.define("runtime.lut_speedup_entropy", "",
                "Mean entropy-and-gaze time per frame with the exact log2 over the same with the "
                "look-up table (7.1).");
}

// Records min, max, mean and CPU share of each component's time per frame under `prefix`;
// returns the components' mean times (ms) in kComponents' order.
std::array<double, std::size(kComponents)> recordComponentTimes(
    Report& report, const std::string& prefix, const std::vector<FrameTiming>& timings) {
  std::array<double, std::size(kComponents)> means{};
  for (std::size_t i = 0; i < std::size(kComponents); ++i) {
    std::vector<double> ms;
    ms.reserve(timings.size());
    for (const FrameTiming& t : timings) {
      ms.push_back(kComponents[i].ms(t));
    }
    const Summary s = summarize(ms);
    recordMetrics(report, prefix + kComponents[i].key + ".",
                  {{"min_ms", s.min},
                   {"max_ms", s.max},
                   {"mean_ms", s.mean},
                   {"cpu_percent", 100.0 * s.mean / kFrameMs}});
    means[i] = s.mean;
  }
  return means;
}

// Figure 7.1: the time per frame of the occupancy maps and of entropy and gaze over the run.
void writeFigure71(const std::vector<FrameTiming>& timings, std::uint64_t seed,
                   const std::filesystem::path& file) {
  Series occupancy{"obstacle + occupancy map", {}, {}, cv::Scalar(200, 80, 0)};
  Series entropy{"entropy map + gaze choice", {}, {}, cv::Scalar(0, 0, 220)};
  for (const FrameTiming& t : timings) {
    occupancy.x.push_back(t.time);
    occupancy.y.push_back(t.obstacle + t.occupancy);
    entropy.x.push_back(t.time);
    entropy.y.push_back(t.gaze);
  }
  PlotOptions po;
  po.title = std::string("figure 7.1: execution time per frame, ") + kPlayed + ", seed " +
             std::to_string(seed);
  po.xLabel = "time [s]";
  po.yLabel = "[ms]";
  const Series both[] = {occupancy, entropy};
  grid::writeImage(linePlot(both, po), file.string());
}

}  // namespace

std::vector<std::vector<RayFrame>> runRuntimeExperiment(const ExperimentContext& context,
                                                        const world::Scenario& team,
                                                        const std::vector<std::uint64_t>& seeds,
                                                        double duration) {
  defineRuntimeMetrics(context.report);
  std::vector<std::vector<RayFrame>> rays;
  std::vector<FrameTiming> figure71;
  for (const std::uint64_t seed : seeds) {
    double entropyMean[2] = {0.0, 0.0};
    for (int exact = 0; exact < 2; ++exact) {
      RunOptions o;
      o.duration = duration;
      o.seed = seed;
      o.timing = true;
      o.recordRays = exact == 0;
      o.parameters.entropyLookupTable = exact == 0;
      RunResult r = runScenario(team, o);
      const auto means = recordComponentTimes(
          context.report, exact == 0 ? "runtime.lut." : "runtime.exact.", r.timings);
      entropyMean[exact] = means[kEntropyGaze];
      if (exact == 0) {
        rays.push_back(std::move(r.rays));
        if (figure71.empty()) {
          figure71 = r.timings;
        }
      }
      context.progress.done("7.1 runtime " + std::string(exact == 0 ? "with" : "without") +
                            " look-up table, seed " + std::to_string(seed) + ": total " +
                            format(means[kTotal], 2) + " ms per frame");
    }
    context.report.record("runtime.lut_speedup_entropy",
                          entropyMean[0] > 0.0 ? entropyMean[1] / entropyMean[0] : 0.0);
  }
  writeFigure71(figure71, seeds.front(), context.out / "figure-7.1-runtime.png");
  return rays;
}

namespace {

// Table 7.3: our times per component beside the thesis' (min, max, mean, CPU share; none for
// the rows the thesis does not split out).
void writeTable73(std::ostream& md, const Report& report) {
  struct Row {
    const char* name;
    const char* key;
    std::array<double, 4> thesis;  // min, max, mean, CPU [%]; zeros: the thesis has no row
  };
  const Row rows[] = {{"obstacle map (sensor model, aging)", "obstacle_map", {}},
                      {"occupancy map (composition)", "occupancy_map", {}},
                      {"occupancy grid map (both, the thesis' row)",
                       "occupancy_total",
                       {thesis::kTable73OccupancyMin, thesis::kTable73OccupancyMax,
                        thesis::kTable73OccupancyMean, thesis::kTable73OccupancyCpu}},
                      {"entropy map + gaze choice",
                       "entropy_gaze",
                       {thesis::kTable73EntropyMin, thesis::kTable73EntropyMax,
                        thesis::kTable73EntropyMean, thesis::kTable73EntropyCpu}},
                      {"total",
                       "total",
                       {thesis::kTable73TotalMin, thesis::kTable73TotalMax,
                        thesis::kTable73TotalMean, thesis::kTable73TotalCpu}}};
  tableHeader(md, {"component", "min", "max", "mean", "CPU at 30 Hz [%]", "thesis min",
                   "thesis max", "thesis mean", "thesis CPU [%]"});
  for (const Row& row : rows) {
    const std::string p = std::string("runtime.lut.") + row.key + ".";
    const auto ours = [&](const char* stat, int precision) {
      return cell(report, p + stat, precision);
    };
    const auto theirs = [&](std::size_t i) {
      return row.thesis[2] > 0.0 ? format(row.thesis[i], 2) : std::string("–");
    };
    tableRow(md, {row.name, ours("min_ms", 3), ours("max_ms", 3), ours("mean_ms", 3),
                  ours("cpu_percent", 2), theirs(0), theirs(1), theirs(2), theirs(3)});
  }
}

// Table 7.1: the CPU shares with and without the look-up table, ours beside the thesis'.
void writeTable71(std::ostream& md, const Report& report) {
  struct Row {
    const char* name;
    const char* key;
    double thesisWithout;
    double thesisWith;
  };
  const Row rows[] = {
      {"occupancy grid map", "occupancy_total", thesis::kTable71OccupancyWithoutLut,
       thesis::kTable71OccupancyWithLut},
      {"entropy grid map", "entropy_gaze", thesis::kTable71EntropyWithoutLut,
       thesis::kTable71EntropyWithLut},
      {"total", "total", thesis::kTable71TotalWithoutLut, thesis::kTable71TotalWithLut}};
  tableHeader(md, {"component", "ours without LUT [%]", "ours with LUT [%]",
                   "thesis without LUT [%]", "thesis with LUT [%]"});
  for (const Row& row : rows) {
    const std::string share = std::string(".") + row.key + ".cpu_percent";
    tableRow(md, {row.name, cell(report, "runtime.exact" + share, 2),
                  cell(report, "runtime.lut" + share, 2), format(row.thesisWithout, 2),
                  format(row.thesisWith, 2)});
  }
}

}  // namespace

void writeRuntimeSection(std::ostream& md, const Report& report, bool timed) {
  md << "## 7.1 Runtime (tables 7.3 and 7.1, figure 7.1)\n\n";
  if (!timed) {
    md << kNotTimed << " (" << buildInfo().compiler << ", `" << buildInfo().flags
       << "`): the sanitizers' checks cost several times the code's own time, so no time of this "
          "binary says anything of the code's. Run gridgaze-eval from a Release build for "
          "7.1.\n\n";
    return;
  }
  md << "Built " << buildInfo().buildType << " with " << buildInfo().compiler
     << ". Played scene: " << kPlayed
     << ", one core of this machine (the thesis: a 1.6 GHz Atom running the whole robot "
        "software). Times per frame in ms; CPU share = mean / 33.3 ms.\n\n";
  writeTable73(md, report);
  md << "\nTable 7.1 (the thesis' shares are of the whole robot application under Valgrind; ours "
        "are of a 30 Hz frame, so compare the change between the columns, not the levels):\n\n";
  writeTable71(md, report);
  md << "\nEntropy and gaze with the exact log2 take "
     << cell(report, "runtime.lut_speedup_entropy", 2)
     << " times as long as with the look-up table.\n\n"
     << "![figure 7.1](figure-7.1-runtime.png)\n\n";
}

}  // namespace eval
