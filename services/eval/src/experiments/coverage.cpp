#include <span>

#include "eval/experiments.hpp"
#include "eval/markdown.hpp"
#include "eval/thesis_values.hpp"

namespace eval {

namespace {

// One row of table 7.6 or 7.7: the head behaviour, its key in the report, what it is in words
// and the thesis' ball validity, field and front observed (null: the thesis has no row).
struct Behaviour {
  gaze::HeadBehavior behavior;
  const char* key;
  const char* what;
  const double* thesisValues;
};

// One of 7.4's experiments: its key in the report, its number and scene, its table's rows.
struct Experiment {
  const char* key;
  int number;
  const char* scene;
  std::span<const Behaviour> behaviours;
};

constexpr const char* kSweep = "the localization sweep (look_around)";

const Behaviour kTable76[] = {
    {gaze::HeadBehavior::ActiveGaze, "active", "active gaze", thesis::kTable76Active},
    {gaze::HeadBehavior::LookAround, "localization", kSweep, thesis::kTable76Localization},
    {gaze::HeadBehavior::BallTracking, "ball_tracking", "ball tracking",
     thesis::kTable76BallTracking}};
const Behaviour kTable77[] = {
    {gaze::HeadBehavior::ActiveGaze, "active", "active gaze", thesis::kTable77Active},
    {gaze::HeadBehavior::LookAtBall, "look_at_ball", "look at ball", thesis::kTable77LookAtBall},
    {gaze::HeadBehavior::LookAround, "localization", kSweep, nullptr}};

const Experiment kExperiment1{"exp1", 1, "experiment-1.yaml (robot on the centre circle)",
                              kTable76};
const Experiment kExperiment2{"exp2", 2, "experiment-2.yaml (robot walking around the ball)",
                              kTable77};

std::string prefixOf(const Experiment& e, const Behaviour& b) {
  return std::string("coverage.") + e.key + "." + b.key + ".";
}

// Runs every behaviour of `e` on each seed; keeps the sweep's path of the first seed in `sweep`
// (when given).
void runCoverageTable(const ExperimentContext& context, const Experiment& e,
                      const world::Scenario& scene, const std::vector<std::uint64_t>& seeds,
                      double duration, std::optional<Trajectory>* sweep) {
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    for (const Behaviour& b : e.behaviours) {
      RunOptions o;
      o.behavior = b.behavior;
      o.duration = duration;
      o.seed = seeds[i];
      const RunResult r = runScenario(scene, o);
      recordCoverageMetrics(context.report, prefixOf(e, b), r);
      if (sweep != nullptr && i == 0 && b.behavior == gaze::HeadBehavior::LookAround) {
        *sweep = Trajectory{r.pan, r.tilt};
      }
      context.progress.done("7.4 experiment " + std::to_string(e.number) + ", " + b.what +
                            ", seed " + std::to_string(seeds[i]) + ": ball " +
                            format(100.0 * r.mean.ballValidity, 1) + " %, field " +
                            format(100.0 * r.mean.fieldObserved, 1) + " %, front " +
                            format(100.0 * r.mean.frontObserved, 1) + " %");
    }
  }
}

void writeCoverageTable(std::ostream& md, const Report& report, const Experiment& e) {
  tableHeader(md, {"behaviour", "ball validity [%]", "field observed [%]", "front observed [%]",
                   "staring", "missed obstacles [% of samples]", "thesis (ball / field / front)"});
  for (const Behaviour& b : e.behaviours) {
    const std::string p = prefixOf(e, b);
    const double* t = b.thesisValues;
    tableRow(md,
             {b.what, cell(report, p + "ball_validity", 1), cell(report, p + "field_observed", 1),
              cell(report, p + "front_observed", 1), cell(report, p + "staring", 2),
              cell(report, p + "missed_obstacles.sample_percent", 1),
              t != nullptr ? format(t[0], 2) + " / " + format(t[1], 2) + " / " + format(t[2], 2)
                           : std::string("–")});
  }
}

}  // namespace

void defineCoverageMetrics(Report& report, const std::string& prefix, const std::string& what,
                           const double* thesisValues) {
  const auto thesis = [&](int i) {
    return thesisValues != nullptr ? std::optional<double>(thesisValues[i]) : std::nullopt;
  };
  defineMetrics(
      report, prefix,
      {{"ball_validity", "%",
        "Mean over the 500 ms samples of the ball model's validity, " + what + ".", thesis(0)},
       {"field_observed", "%",
        "Mean over the 500 ms samples of the share of soccer-field cells whose ObstacleGridMap "
        "value differs from 0.5, " +
            what + ".",
        thesis(1)},
       {"front_observed", "%",
        "Mean over the 500 ms samples of the share of cells within 1 m and ±60° of the robot's "
        "true pose whose value differs from 0.5, " +
            what + ".",
        thesis(2)},
       {"staring", "",
        "Largest share of frames whose head pan lies within one 20° window (7.5's staring "
        "measure: 1 = the head never left 20°), " +
            what + "."},
       {"pan_entropy", "bit",
        "Entropy of the histogram of head pan in 10° bins (how evenly the gaze spreads), " + what +
            "."}});
  defineAuditMetrics(report, prefix, what);
}

void recordCoverageMetrics(Report& report, const std::string& prefix, const RunResult& run) {
  recordMetrics(report, prefix,
                {{"ball_validity", 100.0 * run.mean.ballValidity},
                 {"field_observed", 100.0 * run.mean.fieldObserved},
                 {"front_observed", 100.0 * run.mean.frontObserved},
                 {"staring", staringShare(run.pan)},
                 {"pan_entropy", panEntropy(run.pan)}});
  recordAuditMetrics(report, prefix, run.missed, run.filters);
}

std::optional<Trajectory> runCoverageExperiment(const ExperimentContext& context,
                                                const world::Scenario& exp1,
                                                const std::vector<std::uint64_t>& exp1Seeds,
                                                const world::Scenario& exp2,
                                                const std::vector<std::uint64_t>& exp2Seeds,
                                                double duration) {
  for (const Experiment* e : {&kExperiment1, &kExperiment2}) {
    for (const Behaviour& b : e->behaviours) {
      defineCoverageMetrics(context.report, prefixOf(*e, b),
                            std::string(b.what) + " in " + e->scene, b.thesisValues);
    }
  }
  std::optional<Trajectory> sweep;
  runCoverageTable(context, kExperiment1, exp1, exp1Seeds, duration, &sweep);
  runCoverageTable(context, kExperiment2, exp2, exp2Seeds, duration, nullptr);
  return sweep;
}

void writeCoverageSection(std::ostream& md, const Report& report, double duration) {
  md << "## 7.4 Observation coverage (tables 7.6 and 7.7)\n\n"
     << "A cell counts as observed while its ObstacleGridMap value differs from 0.5; the front "
        "is the cone of 120° and 1 m before the robot's true pose; each behaviour runs "
     << duration << " s, sampled every 500 ms.\n\n"
     << "Missed obstacles: the share of (object, sample) pairs in which the camera saw the "
        "object's base within max-obstacle-distance for at least 1 s in total within the last "
        "max-age (5 s) and the OccupancyGridMap holds no occupied cell within 0.15 m of it.\n\n"
     << "Experiment 1 (table 7.6): the robot stands on the centre circle, ball and obstacle at "
        "random; the scenario draws the ball in front of the robot and outside every object's "
        "shadow as seen from it (ball placement in-front-unshadowed, stated before the run), and "
        "every seed of the set is used.\n\n";
  writeCoverageTable(md, report, kExperiment1);
  md << "\nExperiment 2 (table 7.7): the robot walks a rectangle around the ball, two obstacles "
        "at random.\n\n";
  writeCoverageTable(md, report, kExperiment2);
  md << "\n";
}

}  // namespace eval
