#include "eval/evaluation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <opencv2/core.hpp>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "eval/coverage.hpp"
#include "eval/mapping_experiments.hpp"
#include "eval/octomap_comparison.hpp"
#include "eval/plot.hpp"
#include "eval/team_experiment.hpp"
#include "eval/thesis_values.hpp"
#include "grid/field_geometry.hpp"
#include "grid/map_rendering.hpp"
#include "grid/mapping_parameters.hpp"
#include "world/scenario.hpp"

namespace eval {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kPi = 3.14159265358979323846;
constexpr double kFrameMs = 1000.0 / thesis::kFrameRate;
// Passes of the OctoMap comparison; the fastest counts, so that other work on the machine
// disturbs the ratio less (each pass takes milliseconds).
constexpr int kOctomapPasses = 7;

// How long each experiment runs (s). Full runs take the thesis' 60 s where it names a duration
// (7.4); 7.2 and 7.3 name none.
struct Durations {
  double runtime = 60.0;
  double validity = 10.0;
  double accuracy = 20.0;
  double coverage = 60.0;
  double team = 60.0;
};

Durations durationsFor(bool quick) {
  Durations d;
  if (quick) {
    d.runtime = 20.0;
    d.coverage = 30.0;
    d.team = 30.0;
  }
  return d;
}

std::string format(double v, int precision) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", precision, v);
  return buffer;
}

// Progress: one line per run with its number, the elapsed time and what it was.
class Progress {
 public:
  Progress(std::ostream* out, int total) : out_(out), total_(total), start_(Clock::now()) {}
  void done(const std::string& what) {
    ++count_;
    if (out_ != nullptr) {
      const double t = std::chrono::duration<double>(Clock::now() - start_).count();
      *out_ << "[" << count_ << "/" << total_ << " " << format(t, 1) << " s] " << what << std::endl;
    }
  }
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  std::ostream* out_;
  int total_;
  int count_ = 0;
  Clock::time_point start_;
};

// "mean ± sd" of a metric (just the mean for one value), "n/a" when it has none.
std::string cell(const Report& report, const std::string& key, int precision) {
  const Metric* m = report.find(key);
  if (m == nullptr || m->values.empty()) {
    return "n/a";
  }
  const Summary s = m->summary();
  if (s.n == 1) {
    return format(s.mean, precision);
  }
  return format(s.mean, precision) + " ± " + format(s.sd, precision);
}

std::string thesisCell(double v, int precision) {
  return format(v, precision);
}

std::string seedList(const std::vector<std::uint64_t>& seeds) {
  std::string s;
  for (const std::uint64_t seed : seeds) {
    s += (s.empty() ? "" : ", ") + std::to_string(seed);
  }
  return s;
}

struct ComponentTimes {
  std::vector<double> obstacle, occupancy, gaze, occupancyTotal, total;
};

ComponentTimes split(const std::vector<FrameTiming>& timings) {
  ComponentTimes c;
  for (const FrameTiming& t : timings) {
    c.obstacle.push_back(t.obstacle);
    c.occupancy.push_back(t.occupancy);
    c.gaze.push_back(t.gaze);
    c.occupancyTotal.push_back(t.obstacle + t.occupancy);
    c.total.push_back(t.obstacle + t.occupancy + t.gaze);
  }
  return c;
}

const char* kBehaviourKeys[] = {"active", "localization", "ball_tracking", "look_at_ball"};

}  // namespace

Report evaluate(const EvaluationOptions& options) {
  const int seedCount = options.seeds > 0 ? options.seeds : (options.quick ? 1 : 5);
  const Durations durations = durationsFor(options.quick);
  std::filesystem::create_directories(options.out);
  const auto scenario = [&](const std::string& name) {
    return world::loadScenario(options.scenarioDir / name);
  };
  const world::Scenario teamScene = scenario("team.yaml");
  const world::Scenario figure72 = scenario("figure-7.2.yaml");
  const world::Scenario exp1 = scenario("experiment-1.yaml");
  const world::Scenario exp2 = scenario("experiment-2.yaml");
  std::vector<world::Scenario> table74;
  for (int k = 1; k <= 3; ++k) {
    table74.push_back(scenario("table-7.4-experiment-" + std::to_string(k) + ".yaml"));
  }
  const std::vector<std::uint64_t> runtimeSeeds = pickSeeds(teamScene, seedCount);
  const std::vector<std::uint64_t> validitySeeds = pickSeeds(figure72, seedCount);
  const std::vector<std::uint64_t> exp1Seeds =
      pickSeeds(exp1, seedCount, [&](std::uint64_t seed) { return ballObservable(exp1, seed); });
  const std::vector<std::uint64_t> exp2Seeds = pickSeeds(exp2, seedCount);
  // Runs: runtime ×2 and OctoMap, validity, accuracy ×3, experiment 1 ×5 (three behaviours,
  // two without inhibition marks), experiment 2 ×3, team.
  Progress progress(options.progress, seedCount * 16);

  // The machine's load when the run began: timings (7.1, OctoMap) are of a shared machine.
  double load = -1.0;
  if (std::ifstream loadavg("/proc/loadavg"); loadavg) {
    loadavg >> load;
  }
  Report report;
  report.setting("load_average_1min", load);
  report.setting("quick", options.quick ? 1.0 : 0.0);
  report.setting("seeds_per_experiment", seedCount);
  report.setting("command", options.commandLine);
  report.setting("duration_runtime_s", durations.runtime);
  report.setting("duration_validity_s", durations.validity);
  report.setting("duration_accuracy_s", durations.accuracy);
  report.setting("duration_coverage_s", durations.coverage);
  report.setting("duration_team_s", durations.team);
  report.setting("sample_interval_s", 0.5);
  report.setting("seeds_runtime_team", seedList(runtimeSeeds));
  report.setting("seeds_validity", seedList(validitySeeds));
  report.setting("seeds_experiment_1", seedList(exp1Seeds));
  report.setting("seeds_experiment_2", seedList(exp2Seeds));

  // --- 7.1 runtime, and OctoMap on the same rays --------------------------------------------
  const std::string played = "the goalie (robot-1) of team.yaml under active gaze";
  for (const char* lut : {"lut", "exact"}) {
    const std::string p = std::string("runtime.") + lut + ".";
    const std::string how = std::string(lut) == "lut" ? "with the entropy look-up table"
                                                      : "with the exact log2 entropy";
    const std::pair<const char*, const char*> components[] = {
        {"obstacle_map", "ObstacleGridMap update (sensor model and aging, 6.1.6, 6.2)"},
        {"occupancy_map", "OccupancyGridMap composition (6.2)"},
        {"entropy_gaze", "EntropyGridMap, particles, FOVE and the gaze choice (6.3)"},
        {"occupancy_total",
         "obstacle and occupancy map together (the thesis' 'occupancy grid map')"},
        {"total", "all three components"}};
    for (const auto& [key, what] : components) {
      for (const char* stat : {"min", "max", "mean"}) {
        report.define(p + key + "." + stat + "_ms", "ms",
                      std::string(stat) + " over the frames of " + played +
                          " of the time per frame of the " + what + ", " + how +
                          ", steady clock, one core.");
      }
      report.define(p + key + ".cpu_percent", "%",
                    std::string("Mean time per frame of the ") + what + ", " + how +
                        ", as a share of the 33.3 ms a 30 Hz frame has.");
    }
  }
  report.define("runtime.lut_speedup_entropy", "",
                "Mean entropy-and-gaze time per frame with the exact log2 over the same with the "
                "look-up table (7.1).");
  report.define("octomap.rays", "",
                "Percept rays inserted per pass (the beams the sensor model drew in the runtime "
                "run with the look-up table).");
  report.define("octomap.grid_rays_per_s", "rays/s",
                "Rays per second of our beam drawing (GridMapDrawingBeam, MergeCount, UpdateIndex) "
                "into a fresh 5 cm ObstacleGridMap, fastest of seven passes.");
  report.define("octomap.octomap_rays_per_s", "rays/s",
                "Rays per second of OctoMap (OcTree at 5 cm, OctoMap's default sensor model) on "
                "the same rays, fastest of seven passes of the faster of its two ways: frame by "
                "frame as insertPointCloud (KeySets, each voxel once a frame, lazy_eval, one "
                "updateInnerOccupancy) or ray by ray as insertRay.");
  report.define("octomap.octomap_per_ray_rays_per_s", "rays/s",
                "Rays per second of OctoMap ray by ray as insertRay does it (computeRayKeys + "
                "updateNode free, end voxel occupied for obstacle rays, inner nodes updated each "
                "time), fastest of seven passes.");
  report.define("octomap.ratio", "",
                "Our rays per second over OctoMap's on the same rays in the same run.");
  std::vector<FrameTiming> figure71;
  for (const std::uint64_t seed : runtimeSeeds) {
    std::vector<RayFrame> rays;
    double entropyMean[2] = {0.0, 0.0};
    for (int exact = 0; exact < 2; ++exact) {
      RunOptions o;
      o.duration = durations.runtime;
      o.seed = seed;
      o.timing = true;
      o.recordRays = exact == 0;
      o.parameters.entropyLookupTable = exact == 0;
      RunResult r = runScenario(teamScene, o);
      const ComponentTimes c = split(r.timings);
      const std::string p = exact == 0 ? "runtime.lut." : "runtime.exact.";
      const std::pair<const char*, const std::vector<double>*> parts[] = {
          {"obstacle_map", &c.obstacle},
          {"occupancy_map", &c.occupancy},
          {"entropy_gaze", &c.gaze},
          {"occupancy_total", &c.occupancyTotal},
          {"total", &c.total}};
      for (const auto& [key, values] : parts) {
        const Summary s = summarize(*values);
        report.record(p + key + ".min_ms", s.min);
        report.record(p + key + ".max_ms", s.max);
        report.record(p + key + ".mean_ms", s.mean);
        report.record(p + key + ".cpu_percent", 100.0 * s.mean / kFrameMs);
      }
      entropyMean[exact] = summarize(c.gaze).mean;
      if (exact == 0) {
        rays = std::move(r.rays);
        if (figure71.empty()) {
          figure71 = r.timings;
        }
      }
      progress.done("7.1 runtime " + std::string(exact == 0 ? "with" : "without") +
                    " look-up table, seed " + std::to_string(seed) + ": total " +
                    format(summarize(c.total).mean, 2) + " ms per frame");
    }
    report.record("runtime.lut_speedup_entropy",
                  entropyMean[0] > 0.0 ? entropyMean[1] / entropyMean[0] : 0.0);
    // The geometry the mapping pipeline used: the carpet at the default resolution.
    const OctomapComparison oc =
        compareWithOctomap(rays,
                           grid::FieldGeometry(teamScene.parameters.field)
                               .carpetGrid(grid::MappingParameters{}.resolution),
                           kOctomapPasses);
    report.record("octomap.rays", static_cast<double>(oc.rays));
    report.record("octomap.grid_rays_per_s", oc.gridRaysPerSecond);
    report.record("octomap.octomap_rays_per_s", oc.octomapRaysPerSecond);
    report.record("octomap.octomap_per_ray_rays_per_s", oc.octomapPerRayRaysPerSecond);
    report.record("octomap.ratio", oc.ratio);
    progress.done("OctoMap beside our beams, seed " + std::to_string(seed) + ": " +
                  std::to_string(oc.rays) + " rays, ratio " + format(oc.ratio, 1));
  }
  {
    Series occupancy{"obstacle + occupancy map", {}, {}, cv::Scalar(200, 80, 0)};
    Series entropy{"entropy map + gaze choice", {}, {}, cv::Scalar(0, 0, 220)};
    for (const FrameTiming& t : figure71) {
      occupancy.x.push_back(t.time);
      occupancy.y.push_back(t.obstacle + t.occupancy);
      entropy.x.push_back(t.time);
      entropy.y.push_back(t.gaze);
    }
    PlotOptions po;
    po.title = "figure 7.1: execution time per frame, " + played + ", seed " +
               std::to_string(runtimeSeeds.front());
    po.xLabel = "time [s]";
    po.yLabel = "[ms]";
    const Series both[] = {occupancy, entropy};
    grid::writeImage(linePlot(both, po), (options.out / "figure-7.1-runtime.png").string());
  }

  // --- 7.2 validity ----------------------------------------------------------------------------
  report.define(
      "validity.grid.max_phantom_cells", "cells",
      "Most occupied cells (p > 0.55) farther than 0.3 m from every obstacle of the truth "
      "in any 500 ms sample after the first 3 s of figure-7.2.yaml.",
      thesis::kGridPhantomsFigure72);
  report.define("validity.grid.phantom_cells_end", "cells",
                "Occupied cells farther than 0.3 m from every obstacle at the end of the run.");
  report.define("validity.grid.phantom_sample_percent", "%",
                "Share of the 500 ms samples in which the grid has at least one phantom cell.");
  report.define("validity.sector.max_phantoms", "sectors",
                "Most sector representatives (4.2) farther than 0.3 m from every obstacle in any "
                "500 ms sample.",
                thesis::kSectorPhantomsFigure72);
  report.define("validity.sector.mean_phantoms", "sectors",
                "Phantom sector representatives per 500 ms sample, on average.");
  report.define("validity.sector.phantom_sample_percent", "%",
                "Share of the 500 ms samples in which the sector model has at least one phantom.");
  report.define("validity.objects_mapped", "objects",
                "Test objects (three poles, one box) with at least two occupied cells within 0.1 m "
                "of their footprint at the end.");
  report.define("validity.outliers_injected", "percepts",
                "False obstacle percepts the simulated perceptor produced during the run.");
  for (std::size_t i = 0; i < validitySeeds.size(); ++i) {
    ValidityOptions o;
    o.duration = durations.validity;
    o.seed = validitySeeds[i];
    if (i == 0) {
      o.figurePath = (options.out / "figure-7.2-validity.png").string();
    }
    const ValidityResult v = runValidity(figure72, o);
    report.record("validity.grid.max_phantom_cells", v.gridMaxPhantoms);
    report.record("validity.grid.phantom_cells_end", v.gridPhantoms);
    report.record("validity.grid.phantom_sample_percent",
                  v.samples > 0 ? 100.0 * v.gridPhantomSamples / v.samples : 0.0);
    report.record("validity.sector.max_phantoms", v.sectorMaxPhantoms);
    report.record("validity.sector.mean_phantoms", v.sectorMeanPhantoms);
    report.record("validity.sector.phantom_sample_percent",
                  v.samples > 0 ? 100.0 * v.sectorPhantomSamples / v.samples : 0.0);
    int mapped = 0;
    for (const auto& [name, cells] : v.objectCells) {
      mapped += cells >= 2 ? 1 : 0;
    }
    report.record("validity.objects_mapped", mapped);
    report.record("validity.outliers_injected", v.outliersInjected);
    progress.done("7.2 validity, seed " + std::to_string(validitySeeds[i]) + ": grid " +
                  std::to_string(v.gridMaxPhantoms) + " phantom cells at most, sector model " +
                  std::to_string(v.sectorMaxPhantoms));
  }

  // --- 7.3 accuracy ----------------------------------------------------------------------------
  for (int k = 0; k < 3; ++k) {
    const std::string p = "accuracy.exp" + std::to_string(k + 1) + ".";
    const std::string where = "table-7.4-experiment-" + std::to_string(k + 1) + ".yaml";
    const std::pair<const char*, const char*> states[] = {
        {"sector", "the sector representatives (4.2) whose nearest obstacle is the pole"},
        {"occupied", "the occupied cells (p > 0.55) whose nearest obstacle is the pole"},
        {"free", "the free cells (p < 0.45) that border a not-free cell within 0.3 m of the pole"}};
    const double* thesisSigma[] = {thesis::kTable75Sector, thesis::kTable75Occupied,
                                   thesis::kTable75Free};
    for (int s = 0; s < 3; ++s) {
      const std::string state = states[s].first;
      report.define(p + state + ".sigma_truth_mm", "mm",
                    std::string("Deviation about the truth (root mean square) of the errors of ") +
                        states[s].second + ", every 500 ms, " + where +
                        "; the error is the distance to the pole's centre minus its radius.",
                    thesisSigma[s][k]);
      report.define(p + state + ".sigma_mean_mm", "mm",
                    std::string("Standard deviation about their mean of the same errors of ") +
                        states[s].second + ", " + where + ".");
      report.define(p + state + ".mean_error_mm", "mm",
                    std::string("Mean error (bias) of ") + states[s].second + ", " + where + ".");
    }
    report.define(p + "occupied.bound_mm", "mm",
                  "Largest error an occupied cell can have under the camera model: sqrt(2 ln(1 / "
                  "min-occupied-count)) σ_radial plus half a cell diagonal, " +
                      where + ".");
    report.define(p + "occupied.samples", "cells",
                  "Occupied-cell errors recorded over the run, " + where + ".");
    const std::vector<std::uint64_t> seeds =
        pickSeeds(table74[static_cast<std::size_t>(k)], seedCount);
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      AccuracyOptions o;
      o.duration = durations.accuracy;
      o.seed = seeds[i];
      if (i == 0) {
        o.figurePath =
            (options.out / ("table-7.4-experiment-" + std::to_string(k + 1) + ".png")).string();
      }
      const AccuracyResult a = runAccuracy(table74[static_cast<std::size_t>(k)], o);
      const std::pair<const char*, const Spread*> spreads[] = {
          {"sector", &a.sector}, {"occupied", &a.occupied}, {"free", &a.free}};
      for (const auto& [state, spread] : spreads) {
        report.record(p + state + ".sigma_truth_mm", 1000.0 * spread->rms());
        report.record(p + state + ".sigma_mean_mm", 1000.0 * spread->sigma());
        report.record(p + state + ".mean_error_mm", 1000.0 * spread->mean());
      }
      report.record(p + "occupied.bound_mm", 1000.0 * a.bound);
      report.record(p + "occupied.samples", a.occupied.n);
      progress.done("7.3 accuracy experiment " + std::to_string(k + 1) + ", seed " +
                    std::to_string(seeds[i]) + ": occupied σ " +
                    format(1000.0 * a.occupied.rms(), 1) + " mm, sector σ " +
                    format(1000.0 * a.sector.rms(), 1) + " mm");
    }
  }

  // --- 7.4 observation coverage and 7.5 inhibition of return ------------------------------------
  const auto defineCoverage = [&](const std::string& p, const std::string& what,
                                  const double* thesisValues) {
    report.define(p + "ball_validity", "%",
                  "Mean over the 500 ms samples of the ball model's validity, " + what + ".",
                  thesisValues ? std::optional<double>(thesisValues[0]) : std::nullopt);
    report.define(p + "field_observed", "%",
                  "Mean over the 500 ms samples of the share of soccer-field cells whose "
                  "ObstacleGridMap value differs from 0.5, " +
                      what + ".",
                  thesisValues ? std::optional<double>(thesisValues[1]) : std::nullopt);
    report.define(p + "front_observed", "%",
                  "Mean over the 500 ms samples of the share of cells within 1 m and ±60° of the "
                  "robot's true pose whose value differs from 0.5, " +
                      what + ".",
                  thesisValues ? std::optional<double>(thesisValues[2]) : std::nullopt);
    report.define(p + "staring", "",
                  "Largest share of frames whose head pan lies within one 20° window (7.5's "
                  "staring measure: 1 = the head never left 20°), " +
                      what + ".");
    report.define(
        p + "pan_entropy", "bit",
        "Entropy of the histogram of head pan in 10° bins (how evenly the gaze spreads), " + what +
            ".");
  };
  const auto recordCoverage = [&](const std::string& p, const RunResult& r) {
    report.record(p + "ball_validity", 100.0 * r.mean.ballValidity);
    report.record(p + "field_observed", 100.0 * r.mean.fieldObserved);
    report.record(p + "front_observed", 100.0 * r.mean.frontObserved);
    report.record(p + "staring", staringShare(r.pan));
    report.record(p + "pan_entropy", panEntropy(r.pan));
  };
  struct Run {
    gaze::HeadBehavior behavior;
    const char* key;
    const char* what;
    const double* thesisValues;
  };
  const Run exp1Runs[] = {
      {gaze::HeadBehavior::ActiveGaze, kBehaviourKeys[0], "active gaze", thesis::kTable76Active},
      {gaze::HeadBehavior::LookAround, kBehaviourKeys[1], "the localization sweep (look_around)",
       thesis::kTable76Localization},
      {gaze::HeadBehavior::BallTracking, kBehaviourKeys[2], "ball tracking",
       thesis::kTable76BallTracking}};
  const Run exp2Runs[] = {
      {gaze::HeadBehavior::ActiveGaze, kBehaviourKeys[0], "active gaze", thesis::kTable77Active},
      {gaze::HeadBehavior::LookAtBall, kBehaviourKeys[3], "look at ball",
       thesis::kTable77LookAtBall},
      {gaze::HeadBehavior::LookAround, kBehaviourKeys[1], "the localization sweep (look_around)",
       nullptr}};
  for (const Run& run : exp1Runs) {
    defineCoverage(std::string("coverage.exp1.") + run.key + ".",
                   std::string(run.what) + " in experiment-1.yaml (robot on the centre circle)",
                   run.thesisValues);
  }
  for (const Run& run : exp2Runs) {
    defineCoverage(std::string("coverage.exp2.") + run.key + ".",
                   std::string(run.what) + " in experiment-2.yaml (robot walking around the ball)",
                   run.thesisValues);
  }
  defineCoverage("ior.fove.", "active gaze with FOVE and without inhibition marks (7.5 c)",
                 nullptr);
  defineCoverage("ior.no_fove.", "active gaze without FOVE and without inhibition marks (7.5 b)",
                 nullptr);
  std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> trajectories;
  for (std::size_t i = 0; i < exp1Seeds.size(); ++i) {
    for (const Run& run : exp1Runs) {
      RunOptions o;
      o.behavior = run.behavior;
      o.duration = durations.coverage;
      o.seed = exp1Seeds[i];
      const RunResult r = runScenario(exp1, o);
      recordCoverage(std::string("coverage.exp1.") + run.key + ".", r);
      if (i == 0 && run.behavior == gaze::HeadBehavior::LookAround) {
        trajectories["(a) fixed trajectory (look_around)"] = {r.pan, r.tilt};
      }
      progress.done("7.4 experiment 1, " + std::string(run.what) + ", seed " +
                    std::to_string(exp1Seeds[i]) + ": ball " +
                    format(100.0 * r.mean.ballValidity, 1) + " %, field " +
                    format(100.0 * r.mean.fieldObserved, 1) + " %, front " +
                    format(100.0 * r.mean.frontObserved, 1) + " %");
    }
    for (const bool fove : {false, true}) {
      RunOptions o;
      o.duration = durations.coverage;
      o.seed = exp1Seeds[i];
      o.parameters.inhibitionOfReturn = false;  // as in 7.5: FOVE alone
      o.parameters.useFove = fove;
      const RunResult r = runScenario(exp1, o);
      recordCoverage(fove ? "ior.fove." : "ior.no_fove.", r);
      if (i == 0) {
        trajectories[fove ? "(c) active gaze with FOVE" : "(b) active gaze without FOVE"] = {
            r.pan, r.tilt};
      }
      progress.done("7.5 active gaze " + std::string(fove ? "with" : "without") + " FOVE, seed " +
                    std::to_string(exp1Seeds[i]) + ": staring " + format(staringShare(r.pan), 2));
    }
  }
  {
    std::vector<cv::Mat> panels;
    for (const auto& [name, path] : trajectories) {
      Series s{name, {}, {}, cv::Scalar(180, 60, 0)};
      for (std::size_t k = 0; k < path.first.size(); ++k) {
        s.x.push_back(path.first[k] * 180.0 / kPi);
        s.y.push_back(-path.second[k] * 180.0 / kPi);  // up in the picture is up for the camera
      }
      PlotOptions po;
      po.title = name;
      po.xLabel = "pan [deg]";
      po.yLabel = "-tilt";
      po.width = 480;
      po.height = 360;
      po.xMin = -115.0;
      po.xMax = 115.0;
      po.yMin = -60.0;
      po.yMax = 10.0;
      const Series one[] = {s};
      panels.push_back(linePlot(one, po));
    }
    if (!panels.empty()) {
      cv::Mat figure;
      cv::hconcat(panels, figure);
      grid::writeImage(figure, (options.out / "figure-7.5-trajectories.png").string());
    }
  }
  for (std::size_t i = 0; i < exp2Seeds.size(); ++i) {
    for (const Run& run : exp2Runs) {
      RunOptions o;
      o.behavior = run.behavior;
      o.duration = durations.coverage;
      o.seed = exp2Seeds[i];
      const RunResult r = runScenario(exp2, o);
      recordCoverage(std::string("coverage.exp2.") + run.key + ".", r);
      progress.done("7.4 experiment 2, " + std::string(run.what) + ", seed " +
                    std::to_string(exp2Seeds[i]) + ": ball " +
                    format(100.0 * r.mean.ballValidity, 1) + " %, field " +
                    format(100.0 * r.mean.fieldObserved, 1) + " %, front " +
                    format(100.0 * r.mean.frontObserved, 1) + " %");
    }
  }

  // --- Team ------------------------------------------------------------------------------------
  report.define("team.solo.field_observed", "%",
                "Mean over the team's robots and the 500 ms samples of the share of field cells "
                "the robot's own ObstacleGridMap has observed (one robot alone).");
  report.define("team.solo.accuracy", "%",
                "Share of the known field cells of the own ObstacleGridMap that agree with the "
                "truth (occupied within 0.1 m of an obstacle, free touching none), mean over "
                "robots and samples.");
  report.define("team.union.field_observed", "%",
                "Mean over the 500 ms samples of the share of field cells at least one of the "
                "three robots has observed.");
  report.define("team.fused.field_observed", "%",
                "Mean over robots and samples of the share of field cells the robot's fused "
                "OccupancyGridMap (own map with the teammates' shares) knows.");
  report.define("team.fused.min_field_observed", "%",
                "The lowest per-robot mean of the fused map's known share of the field.");
  report.define("team.fused.accuracy", "%",
                "Share of the known field cells of the fused OccupancyGridMap that agree with the "
                "truth, mean over robots and samples.");
  report.define("team.min_ball_validity", "%",
                "The lowest per-robot mean ball validity of the team's robots.");
  report.define("team.min_front_observed", "%",
                "The lowest per-robot mean share of the robot's front (1 m, ±60°) its own map has "
                "observed.");
  report.define("team.union.reachable", "%",
                "Mean over the 500 ms samples of the share of field cells within max(max-beam-"
                "length, max-obstacle-distance) of at least one team robot's true position: the "
                "most team.union.field_observed could be.");
  report.define("team.bytes_per_s", "B/s",
                "Mean over the robots of the share bytes each sent per second (XCDR1 wire size).");
  for (const std::uint64_t seed : runtimeSeeds) {
    TeamOptions o;
    o.duration = durations.team;
    o.seed = seed;
    const TeamResult t = runTeam(teamScene, o);
    double soloField = 0.0;
    double soloAccuracy = 0.0;
    double fusedField = 0.0;
    double fusedMin = 1.0;
    double fusedAccuracy = 0.0;
    double minBall = 1.0;
    double minFront = 1.0;
    double bytes = 0.0;
    for (const TeamRobotResult& r : t.robots) {
      const std::string p = "team.robot" + std::to_string(r.id) + ".";
      report.define(p + "ball_validity", "%",
                    "Mean ball validity of team robot " + std::to_string(r.id) + ".");
      report.define(p + "front_observed", "%",
                    "Mean share of team robot " + std::to_string(r.id) +
                        "'s front its own map has observed.");
      report.define(
          p + "fused_field_observed", "%",
          "Mean share of the field team robot " + std::to_string(r.id) + "'s fused map knows.");
      report.define(p + "ball_in_reach", "%",
                    "Share of samples in which the true ball lay within team robot " +
                        std::to_string(r.id) +
                        "'s camera reach (nearer than the camera's maximum distance, bearing "
                        "within the pan limit plus half the opening angle; occlusion not "
                        "counted).");
      report.define(p + "ball_distance", "m",
                    "Mean distance from team robot " + std::to_string(r.id) + " to the ball.");
      report.record(p + "ball_validity", 100.0 * r.own.ballValidity);
      report.record(p + "ball_in_reach", 100.0 * r.ballInReach);
      report.record(p + "ball_distance", r.ballDistance);
      report.record(p + "front_observed", 100.0 * r.own.frontObserved);
      report.record(p + "fused_field_observed", 100.0 * r.fusedObserved);
      soloField += r.own.fieldObserved / static_cast<double>(t.robots.size());
      soloAccuracy += r.ownAccuracy / static_cast<double>(t.robots.size());
      fusedField += r.fusedObserved / static_cast<double>(t.robots.size());
      fusedAccuracy += r.fusedAccuracy / static_cast<double>(t.robots.size());
      fusedMin = std::min(fusedMin, r.fusedObserved);
      minBall = std::min(minBall, r.own.ballValidity);
      minFront = std::min(minFront, r.own.frontObserved);
      bytes += r.bytesPerSecond / static_cast<double>(t.robots.size());
    }
    report.record("team.solo.field_observed", 100.0 * soloField);
    report.record("team.solo.accuracy", 100.0 * soloAccuracy);
    report.record("team.union.field_observed", 100.0 * t.unionObserved);
    report.record("team.union.reachable", 100.0 * t.unionReachable);
    report.record("team.fused.field_observed", 100.0 * fusedField);
    report.record("team.fused.min_field_observed", 100.0 * fusedMin);
    report.record("team.fused.accuracy", 100.0 * fusedAccuracy);
    report.record("team.min_ball_validity", 100.0 * minBall);
    report.record("team.min_front_observed", 100.0 * minFront);
    report.record("team.bytes_per_s", bytes);
    progress.done("team of three, seed " + std::to_string(seed) + ": union " +
                  format(100.0 * t.unionObserved, 1) + " % of the field, fused " +
                  format(100.0 * fusedField, 1) + " %, alone " + format(100.0 * soloField, 1) +
                  " %, " + format(bytes, 0) + " B/s per robot");
  }

  // --- Targets ---------------------------------------------------------------------------------
  report.target("7.2: no phantom obstacles in the grid", "validity.grid.max_phantom_cells", false,
                0.0);
  for (int k = 0; k < 3; ++k) {
    report.target(
        "7.3: occupied-state σ no worse than the thesis', experiment " + std::to_string(k + 1),
        "accuracy.exp" + std::to_string(k + 1) + ".occupied.sigma_truth_mm", false,
        thesis::kTable75Occupied[k]);
  }
  const char* columns[] = {"ball_validity", "field_observed", "front_observed"};
  const char* columnNames[] = {"ball validity", "field observed", "front observed"};
  for (int c = 0; c < 3; ++c) {
    report.target(std::string("7.4 table 7.6: active gaze ") + columnNames[c] +
                      " at least the thesis' active gaze",
                  std::string("coverage.exp1.active.") + columns[c], true,
                  thesis::kTable76Active[c]);
  }
  for (int c = 0; c < 3; ++c) {
    report.target(std::string("7.4 table 7.7: active gaze ") + columnNames[c] +
                      " at least the thesis' active gaze",
                  std::string("coverage.exp2.active.") + columns[c], true,
                  thesis::kTable77Active[c]);
  }
  report.target("team: three robots observe at least 95 % of the field",
                "team.union.field_observed", true, 95.0);
  report.target("team: every robot keeps ball validity at least 90 %", "team.min_ball_validity",
                true, 90.0);
  report.target("team: every robot observes its front at least 99 %", "team.min_front_observed",
                true, 99.0);
  report.target("OctoMap: our beam updates at least 10 times OctoMap's", "octomap.ratio", true,
                10.0);

  // --- report.json, report.md ------------------------------------------------------------------
  const double wall = progress.elapsed();
  report.setting("wall_time_s", wall);
  {
    std::ofstream json(options.out / "report.json");
    report.writeJson(json);
  }
  std::ostringstream md;
  md << "# gridgaze evaluation: thesis chapter 7 on the simulated world\n\n"
     << "Generated by `" << (options.commandLine.empty() ? "gridgaze-eval" : options.commandLine)
     << "` in " << format(wall, 1) << " s" << (options.quick ? " (quick run: shorter runs)" : "")
     << ". Every figure below is computed in this run; the thesis' figures (Stumpf 2010, real "
        "DD2010 robot, 1.6 GHz Atom, lab field) are its tables' constants. Ours: mean ± standard "
        "deviation over "
     << seedCount << " seed(s) per experiment (seeds: 7.1/team " << seedList(runtimeSeeds)
     << "; 7.2 " << seedList(validitySeeds) << "; 7.4 experiment 1 " << seedList(exp1Seeds)
     << "; experiment 2 " << seedList(exp2Seeds) << "). Runs: 7.1 " << durations.runtime
     << " s, 7.2 " << durations.validity << " s, 7.3 " << durations.accuracy << " s, 7.4/7.5 "
     << durations.coverage << " s, team " << durations.team
     << " s; samples every 500 ms. Deterministic for the seeds (timings aside; the machine's "
        "1-minute load average was "
     << (load >= 0.0 ? format(load, 2) : std::string("unknown"))
     << " when the run began). All numbers with "
        "their stable names are in `report.json`; each is defined in one sentence at the end.\n\n";

  md << "## Targets\n\n| target | ours | bound | met |\n| --- | --- | --- | --- |\n";
  int missed = 0;
  for (const Target& t : report.targets()) {
    missed += t.met ? 0 : 1;
    md << "| " << t.name << " | " << format(t.value, 2) << " | " << (t.atLeast ? "≥ " : "≤ ")
       << format(t.bound, 2) << " | " << (t.met ? "yes" : "**NO**") << " |\n";
  }
  md << "\n"
     << (missed == 0 ? std::string("Every target is met.")
                     : std::to_string(missed) + " of " + std::to_string(report.targets().size()) +
                           " targets are not met (marked **NO**); the sections below "
                           "say where we fall short.")
     << "\n\n";

  md << "## 7.1 Runtime (tables 7.3 and 7.1, figure 7.1)\n\n"
     << "Played scene: " << played
     << ", one core of this machine (the thesis: a 1.6 GHz Atom running the whole robot "
        "software). Times per frame in ms; CPU share = mean / 33.3 ms.\n\n"
     << "| component | min | max | mean | CPU at 30 Hz [%] | thesis min | thesis max | thesis "
        "mean | thesis CPU [%] |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  const auto runtimeRow = [&](const std::string& name, const std::string& key, double tMin,
                              double tMax, double tMean, double tCpu) {
    const std::string p = "runtime.lut." + key + ".";
    md << "| " << name << " | " << cell(report, p + "min_ms", 3) << " | "
       << cell(report, p + "max_ms", 3) << " | " << cell(report, p + "mean_ms", 3) << " | "
       << cell(report, p + "cpu_percent", 2) << " | ";
    if (tMean > 0.0) {
      md << thesisCell(tMin, 2) << " | " << thesisCell(tMax, 2) << " | " << thesisCell(tMean, 2)
         << " | " << thesisCell(tCpu, 2) << " |\n";
    } else {
      md << "– | – | – | – |\n";
    }
  };
  runtimeRow("obstacle map (sensor model, aging)", "obstacle_map", 0, 0, 0, 0);
  runtimeRow("occupancy map (composition)", "occupancy_map", 0, 0, 0, 0);
  runtimeRow("occupancy grid map (both, the thesis' row)", "occupancy_total",
             thesis::kTable73OccupancyMin, thesis::kTable73OccupancyMax,
             thesis::kTable73OccupancyMean, thesis::kTable73OccupancyCpu);
  runtimeRow("entropy map + gaze choice", "entropy_gaze", thesis::kTable73EntropyMin,
             thesis::kTable73EntropyMax, thesis::kTable73EntropyMean, thesis::kTable73EntropyCpu);
  runtimeRow("total", "total", thesis::kTable73TotalMin, thesis::kTable73TotalMax,
             thesis::kTable73TotalMean, thesis::kTable73TotalCpu);
  md << "\nTable 7.1 (the thesis' shares are of the whole robot application under Valgrind; ours "
        "are of a 30 Hz frame, so compare the change between the columns, not the levels):\n\n"
     << "| component | ours without LUT [%] | ours with LUT [%] | thesis without LUT [%] | thesis "
        "with LUT [%] |\n| --- | --- | --- | --- | --- |\n"
     << "| occupancy grid map | " << cell(report, "runtime.exact.occupancy_total.cpu_percent", 2)
     << " | " << cell(report, "runtime.lut.occupancy_total.cpu_percent", 2) << " | "
     << thesisCell(thesis::kTable71OccupancyWithoutLut, 2) << " | "
     << thesisCell(thesis::kTable71OccupancyWithLut, 2) << " |\n"
     << "| entropy grid map | " << cell(report, "runtime.exact.entropy_gaze.cpu_percent", 2)
     << " | " << cell(report, "runtime.lut.entropy_gaze.cpu_percent", 2) << " | "
     << thesisCell(thesis::kTable71EntropyWithoutLut, 2) << " | "
     << thesisCell(thesis::kTable71EntropyWithLut, 2) << " |\n"
     << "| total | " << cell(report, "runtime.exact.total.cpu_percent", 2) << " | "
     << cell(report, "runtime.lut.total.cpu_percent", 2) << " | "
     << thesisCell(thesis::kTable71TotalWithoutLut, 2) << " | "
     << thesisCell(thesis::kTable71TotalWithLut, 2) << " |\n\n"
     << "Entropy and gaze with the exact log2 take "
     << cell(report, "runtime.lut_speedup_entropy", 2)
     << " times as long as with the look-up table.\n\n"
     << "![figure 7.1](figure-7.1-runtime.png)\n\n";

  md << "### OctoMap beside our beam updates\n\n"
     << "| rays per pass | ours [rays/s] | OctoMap [rays/s] | ratio | target |\n| --- | --- | --- "
        "| --- | --- |\n| "
     << cell(report, "octomap.rays", 0) << " | " << cell(report, "octomap.grid_rays_per_s", 0)
     << " | " << cell(report, "octomap.octomap_rays_per_s", 0) << " | "
     << cell(report, "octomap.ratio", 1) << " | ≥ 10 |\n\n"
     << "The same percept rays (the beams the sensor model drew in the 7.1 run with the look-up "
        "table), frame by frame, into a fresh map per pass at 5 cm: ours a 2D ObstacleGridMap, "
        "OctoMap a 3D OcTree with the rays in its first voxel layer, the faster of its two ways "
        "(frame by frame as insertPointCloud: each voxel once a frame, lazy inner nodes; ray by "
        "ray as insertRay: "
     << cell(report, "octomap.octomap_per_ray_rays_per_s", 0)
     << " rays/s). OctoMap does more per ray "
        "(an octree of depth 16, log-odds with clamping and pruning); that is the price of "
        "its generality, and the reason a 2D grid suits a humanoid's ground plane.\n\n";

  md << "## 7.2 Validity (figure 7.2)\n\n"
     << "Three poles and a box (figure-7.2.yaml); the head sweeps over them at up to 1.9 rad/s, "
        "the world injects false obstacle percepts. A phantom is an occupied cell or a sector "
        "representative farther than 0.3 m from every obstacle.\n\n"
     << "| measure | sector model | occupancy grid | thesis (sector / grid) |\n| --- | --- | --- | "
        "--- |\n"
     << "| most phantoms in a 500 ms sample | " << cell(report, "validity.sector.max_phantoms", 1)
     << " | " << cell(report, "validity.grid.max_phantom_cells", 1) << " | ≥ "
     << thesisCell(thesis::kSectorPhantomsFigure72, 0) << " / "
     << thesisCell(thesis::kGridPhantomsFigure72, 0) << " |\n"
     << "| samples with a phantom [%] | "
     << cell(report, "validity.sector.phantom_sample_percent", 1) << " | "
     << cell(report, "validity.grid.phantom_sample_percent", 1) << " | – |\n"
     << "| phantoms per sample (sector) / at the end (grid) | "
     << cell(report, "validity.sector.mean_phantoms", 2) << " | "
     << cell(report, "validity.grid.phantom_cells_end", 1) << " | – |\n\n"
     << "Objects in the grid (of 4): " << cell(report, "validity.objects_mapped", 1)
     << "; false percepts injected: " << cell(report, "validity.outliers_injected", 0) << ".\n\n"
     << "![figure 7.2](figure-7.2-validity.png)\n\n";

  md << "## 7.3 Accuracy (tables 7.4 and 7.5)\n\n"
     << "A pole at the placements of table 7.4; every 500 ms the error of every occupied cell "
        "(p > 0.55), free-edge cell (p < 0.45) and sector representative nearest the pole: the "
        "distance to its centre minus its radius. σ is the deviation of these errors about the "
        "truth (error 0, so a bias counts: 7.3 measures \"the distance to the real obstacle "
        "position\", and only so do the sector model's large σ make sense); the standard "
        "deviation about the errors' own mean and the mean (bias) are given beside it. The free "
        "state's cells are our reading (7.3 does not say which free cells): free cells bordering "
        "a not-free cell within 0.3 m of the pole, error = distance to the surface.\n\n"
     << "| experiment (Δx, Δy mm) | state | σ [mm] | thesis σ [mm] | about the mean [mm] | bias "
        "[mm] |\n| --- | --- | --- | --- | --- | --- |\n";
  for (int k = 0; k < 3; ++k) {
    const std::string p = "accuracy.exp" + std::to_string(k + 1) + ".";
    const double* thesisSigma[] = {thesis::kTable75Sector, thesis::kTable75Occupied,
                                   thesis::kTable75Free};
    const char* states[] = {"sector", "occupied", "free"};
    const char* names[] = {"sector model", "occupied state", "free state"};
    for (int s = 0; s < 3; ++s) {
      const std::string q = p + states[s] + ".";
      md << "| "
         << (s == 0 ? std::to_string(k + 1) + " (" + thesisCell(thesis::kTable74Dx[k], 0) + ", " +
                          thesisCell(thesis::kTable74Dy[k], 0) + ")"
                    : std::string())
         << " | " << names[s] << " | " << cell(report, q + "sigma_truth_mm", 1) << " | "
         << thesisCell(thesisSigma[s][k], 1) << " | " << cell(report, q + "sigma_mean_mm", 1)
         << " | " << cell(report, q + "mean_error_mm", 1) << " |\n";
    }
  }
  md << "\n![table 7.4 experiment 1](table-7.4-experiment-1.png)\n\n";

  const auto coverageTable = [&](const std::string& experiment, const Run* runs, int count) {
    md << "| behaviour | ball validity [%] | field observed [%] | front observed [%] | staring | "
          "thesis (ball / field / front) |\n| --- | --- | --- | --- | --- | --- |\n";
    for (int i = 0; i < count; ++i) {
      const std::string p = "coverage." + experiment + "." + runs[i].key + ".";
      md << "| " << runs[i].what << " | " << cell(report, p + "ball_validity", 1) << " | "
         << cell(report, p + "field_observed", 1) << " | " << cell(report, p + "front_observed", 1)
         << " | " << cell(report, p + "staring", 2) << " | ";
      if (runs[i].thesisValues != nullptr) {
        md << thesisCell(runs[i].thesisValues[0], 2) << " / "
           << thesisCell(runs[i].thesisValues[1], 2) << " / "
           << thesisCell(runs[i].thesisValues[2], 2) << " |\n";
      } else {
        md << "– |\n";
      }
    }
  };
  md << "## 7.4 Observation coverage (tables 7.6 and 7.7)\n\n"
     << "A cell counts as observed while its ObstacleGridMap value differs from 0.5; the front "
        "is the cone of 120° and 1 m before the robot's true pose; each behaviour runs "
     << durations.coverage << " s, sampled every 500 ms.\n\n"
     << "Experiment 1 (table 7.6): the robot stands on the centre circle, ball and obstacle at "
        "random (seeds whose ball lies in front of the robot and is not hidden by the "
        "obstacle).\n\n";
  coverageTable("exp1", exp1Runs, 3);
  md << "\nExperiment 2 (table 7.7): the robot walks a rectangle around the ball, two obstacles "
        "at random.\n\n";
  coverageTable("exp2", exp2Runs, 3);

  md << "\n## 7.5 Inhibition of return (figure 7.5)\n\n"
     << "Experiment 1's set-up. Staring: the largest share of frames whose head pan lies within "
        "one 20° window; pan entropy: bits of the pan histogram in 10° bins.\n\n"
     << "| head control | staring | pan entropy [bit] | ball validity [%] | field observed [%] "
        "|\n| --- | --- | --- | --- | --- |\n";
  const std::pair<const char*, const char*> iorRows[] = {
      {"(a) fixed trajectory (look_around)", "coverage.exp1.localization."},
      {"(b) active gaze without FOVE", "ior.no_fove."},
      {"(c) active gaze with FOVE", "ior.fove."},
      {"active gaze with FOVE and inhibition marks (our default)", "coverage.exp1.active."}};
  for (const auto& [name, p] : iorRows) {
    const std::string k = p;
    md << "| " << name << " | " << cell(report, k + "staring", 2) << " | "
       << cell(report, k + "pan_entropy", 2) << " | " << cell(report, k + "ball_validity", 1)
       << " | " << cell(report, k + "field_observed", 1) << " |\n";
  }
  md << "\n![figure 7.5](figure-7.5-trajectories.png)\n\n";

  md << "## Team: one robot against three sharing maps\n\n"
     << "team.yaml: goalie, striker and defender of team 1 against three scripted opponents, each "
        "with active gaze, sharing its ObstacleGridMap at the rate its 1250 B/s budget allows "
        "and fusing the others' (8.1), in one process without DDS, as the services run it: "
        "teammates' poses become teammate objects of the gaze's DynamicMapObjectList, and their "
        "grids the team coverage (team-coverage-weight 0.5, recomputed with each share and "
        "every 100 ms) that lowers the entropy of cells they observe.\n\n"
     << "| measure | one robot (own map) | team (fused / union) |\n| --- | --- | --- |\n"
     << "| field observed [%] | " << cell(report, "team.solo.field_observed", 1) << " | "
     << cell(report, "team.fused.field_observed", 1) << " / "
     << cell(report, "team.union.field_observed", 1) << " |\n"
     << "| accuracy of known field cells [%] | " << cell(report, "team.solo.accuracy", 1) << " | "
     << cell(report, "team.fused.accuracy", 1) << " |\n"
     << "| bytes sent per robot [B/s] | 0 | " << cell(report, "team.bytes_per_s", 0) << " |\n\n"
     << "The field cells within reach of some robot (max-beam-length "
     << format(grid::MappingParameters{}.maxBeamLength, 1) << " m, max-obstacle-distance "
     << format(grid::MappingParameters{}.maxObstacleDistance, 1)
     << " m) bound the union: " << cell(report, "team.union.reachable", 1)
     << " %. Team 1 keeps to its own half (goalie, defender's region x ≤ −0.3 m), so the far "
        "corners of the opponents' half lie beyond every robot's reach: where the reach stays "
        "below 95 % of the field, so does the union.\n\n"
     << "| robot | role | ball validity [%] | ball in reach [%] | distance to ball [m] | front "
        "observed [%] | fused field [%] |\n| --- | --- | --- | --- | --- | --- | --- |\n";
  for (int id = 1; id <= 3; ++id) {
    const std::string p = "team.robot" + std::to_string(id) + ".";
    if (report.find(p + "ball_validity") != nullptr) {
      static const char* const kRoles[] = {"goalie", "striker", "defender (random walk)"};
      md << "| " << id << " | " << kRoles[id - 1] << " | " << cell(report, p + "ball_validity", 1)
         << " | " << cell(report, p + "ball_in_reach", 1) << " | "
         << cell(report, p + "ball_distance", 2) << " | " << cell(report, p + "front_observed", 1)
         << " | " << cell(report, p + "fused_field_observed", 1) << " |\n";
    }
  }

  md << "\nBall validity can only be as high as the ball is within a robot's reach: the goalie "
        "stays in its goal, about 3 m from a ball played around the centre, and the defender "
        "walks at random with the ball behind or beyond 4.5 m for much of the time, so the "
        "per-robot 90 % target asks of them what their camera cannot give. Only the striker "
        "(robot 2) has the ball within reach nearly always; its validity is what its gaze makes "
        "of the trade-off between ball and map (7.4).\n";
  md << "\n## Where we fall short\n\n";
  if (missed == 0) {
    md << "Nowhere: every target is met.\n";
  }
  for (const Target& t : report.targets()) {
    if (!t.met) {
      md << "- " << t.name << ": ours " << format(t.value, 2) << ", the target "
         << (t.atLeast ? "≥ " : "≤ ") << format(t.bound, 2) << ".\n";
    }
  }

  md << "\n## Definitions\n\n| name | unit | thesis | definition |\n| --- | --- | --- | --- |\n";
  for (const Metric& m : report.metrics()) {
    md << "| `" << m.key << "` | " << (m.unit.empty() ? "–" : m.unit) << " | "
       << (m.thesis ? thesisCell(*m.thesis, 2) : std::string("–")) << " | " << m.definition
       << " |\n";
  }
  std::ofstream(options.out / "report.md") << md.str();
  return report;
}

}  // namespace eval
