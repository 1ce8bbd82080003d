// gridgaze-eval-sweep: reruns one experiment of gridgaze-eval (7.4 experiment 1 or 2, the team,
// 7.2 validity or 7.3 accuracy) with gaze or mapping parameters overridden on the command line,
// so that a parameter change is judged on the same runs and seeds as the report before it
// becomes a default. Prints the mean and the per-seed values. It runs the tuning seeds by
// default (eval/seeds.hpp), so that a default is never chosen on the seeds the report shows.
//   gridgaze-eval-sweep (exp1|exp2|team|validity|accuracy) [--seeds N] [--seed-set tuning|report]
//                       [--duration S]
//                       [--behavior active|localization|ball_tracking|look_at_ball]
//                       [--solo-gaze] [key=value ...]
// key=value: a gaze parameter of config/gaze.yaml (e.g. number-of-particles=20), a mapping
// parameter of config/mapping.yaml (e.g. max-age=8000) or a team parameter of config/team.yaml
// (the team experiment; e.g. team-gaze-weight=0.5), in the file's unit. --duration defaults
// to the report's full runs (60 s; validity 10 s, accuracy 20 s).
#include <algorithm>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "eval/coverage.hpp"
#include "eval/mapping_experiments.hpp"
#include "eval/seeds.hpp"
#include "eval/team_experiment.hpp"
#include "gaze/gaze_parameters.hpp"
#include "grid/mapping_parameters.hpp"
#include "grid/parameter_table.hpp"
#include "service/command_line.hpp"
#include "world/scenario.hpp"

namespace {

struct Sample {
  double ball = 0.0;
  double field = 0.0;
  double front = 0.0;
};

void print(const std::string& label, const std::vector<Sample>& samples) {
  Sample mean;
  for (const Sample& s : samples) {
    mean.ball += s.ball / static_cast<double>(samples.size());
    mean.field += s.field / static_cast<double>(samples.size());
    mean.front += s.front / static_cast<double>(samples.size());
  }
  std::cout << label << " mean ball " << 100.0 * mean.ball << " field " << 100.0 * mean.field
            << " front " << 100.0 * mean.front << "\n";
}

namespace service = gridgaze::service;

int run(int argc, char** argv) {
  service::CommandLineSpec spec;
  spec.program = "gridgaze-eval-sweep";
  spec.synopsis = "(exp1|exp2|team|validity|accuracy) [options] [key=value ...]";
  spec.flags = {
      {"seeds", true, "seeds, 1 to 100 (default 5)"},
      {"seed-set", true,
       "tuning (default: seeds 1001..1000+N) or report (1..N, the report's: look, do not tune)"},
      {"duration", true, "seconds per run (default: the report's, 60; validity 10, accuracy 20)"},
      {"behavior", true, "active (default), localization, ball_tracking or look_at_ball"},
      {"solo-gaze", false, "the team experiment without team-aware gaze"}};
  // The experiment and any number of key=value overrides.
  spec.maxPositional = 1000;
  spec.epilogue =
      "key=value: a gaze (config/gaze.yaml), mapping (config/mapping.yaml) or team\n"
      "(config/team.yaml) parameter in the file's unit, e.g. max-age=8000.\n";
  const service::Arguments arguments = service::parseCommandLine(argc, argv, spec);
  const std::vector<std::string>& positional = arguments.positional();
  const std::vector<std::string> experiments{"exp1", "exp2", "team", "validity", "accuracy"};
  if (positional.empty() ||
      std::find(experiments.begin(), experiments.end(), positional[0]) == experiments.end()) {
    throw service::UsageError(
        "gridgaze-eval-sweep: the first argument is the experiment: exp1, "
        "exp2, team, validity or accuracy\n" +
        service::usageText(spec));
  }
  const std::string experiment = positional[0];
  const int seedCount = static_cast<int>(arguments.integer("seeds", 5, 1, eval::kMaxSeeds));
  const std::string setName = arguments.value("seed-set").value_or("tuning");
  const std::optional<eval::SeedSet> seedSet = eval::seedSetNamed(setName);
  if (!seedSet) {
    throw service::UsageError("--seed-set: expected tuning or report, got '" + setName + "'");
  }
  const std::vector<std::uint64_t> seeds = eval::seedsOf(*seedSet, seedCount);
  std::cout << "seed set " << eval::toString(*seedSet) << "\n";
  const double duration = arguments.number("duration",
                                           experiment == "validity"   ? 10.0
                                           : experiment == "accuracy" ? 20.0
                                                                      : 60.0,
                                           0.1, 3600.0);
  const bool soloGaze = arguments.has("solo-gaze");
  const std::map<std::string, gaze::HeadBehavior> behaviors{
      {"active", gaze::HeadBehavior::ActiveGaze},
      {"localization", gaze::HeadBehavior::LookAround},
      {"ball_tracking", gaze::HeadBehavior::BallTracking},
      {"look_at_ball", gaze::HeadBehavior::LookAtBall}};
  const auto chosen = behaviors.find(arguments.value("behavior").value_or("active"));
  if (chosen == behaviors.end()) {
    throw service::UsageError(
        "--behavior: expected active, localization, ball_tracking or look_at_ball, got '" +
        *arguments.value("behavior") + "'");
  }
  const gaze::HeadBehavior behavior = chosen->second;
  gaze::GazeParameters parameters;
  grid::ParameterTable table;
  gaze::addGazeParameters(table, parameters);
  grid::MappingParameters mapping;
  grid::ParameterTable mappingTable = grid::mappingParameterTable(mapping);
  team::TeamParameters teamParameters;
  grid::ParameterTable teamTable = team::teamParameterTable(teamParameters);
  for (std::size_t i = 1; i < positional.size(); ++i) {
    const std::string& a = positional[i];
    const auto eq = a.find('=');
    if (eq == std::string::npos) {
      throw service::UsageError("gridgaze-eval-sweep: expected key=value, got '" + a + "'");
    }
    const std::string key = a.substr(0, eq);
    grid::ParameterTable& owner = mappingTable.contains(key) ? mappingTable
                                  : teamTable.contains(key)  ? teamTable
                                                             : table;
    if (const auto bad = owner.setFromString(key, a.substr(eq + 1))) {
      throw service::UsageError("gridgaze-eval-sweep: " + *bad);
    }
  }
  const std::filesystem::path dir = GRIDGAZE_SCENARIO_DIR;
  std::vector<Sample> samples;
  if (experiment == "team") {
    const world::Scenario scene = world::loadScenario(dir / "team.yaml");
    for (const std::uint64_t seed : seeds) {
      eval::TeamOptions o;
      o.duration = duration;
      o.seed = seed;
      o.gaze = parameters;
      o.mapping = mapping;
      o.team = teamParameters;
      o.teamAware = !soloGaze;
      const eval::TeamResult t = eval::runTeam(scene, o);
      Sample worst{1.0, t.unionObserved, 1.0};
      std::cout << "seed " << seed << ": union " << 100.0 * t.unionObserved << " reachable "
                << 100.0 * t.unionReachable;
      for (const eval::TeamRobotResult& r : t.robots) {
        worst.ball = std::min(worst.ball, r.own.ballValidity);
        worst.front = std::min(worst.front, r.own.frontObserved);
        std::cout << " | robot " << r.id << " ball " << 100.0 * r.own.ballValidity << " reach "
                  << 100.0 * r.ballInReach << " dist " << r.ballDistance << " front "
                  << 100.0 * r.own.frontObserved << " own field " << 100.0 * r.own.fieldObserved;
      }
      std::cout << "\n";
      samples.push_back(worst);
    }
    print("team (min ball, union field, min front)", samples);
    return 0;
  }
  if (experiment == "validity") {
    const world::Scenario scene = world::loadScenario(dir / "figure-7.2.yaml");
    int worst = 0;
    for (const std::uint64_t seed : seeds) {
      eval::ValidityOptions o;
      o.duration = duration;
      o.seed = seed;
      o.mapping = mapping;
      const eval::ValidityResult v = eval::runValidity(scene, o);
      int mapped = 0;
      for (const auto& [name, cells] : v.objectCells) {
        mapped += cells >= 2 ? 1 : 0;
      }
      std::cout << "seed " << seed << ": grid max phantoms " << v.gridMaxPhantoms << " (at 0.15 m "
                << v.gridMaxStrictPhantoms << ") phantoms at end " << v.gridPhantoms
                << " smear mean " << v.smearMean << " cm² objects mapped " << mapped << " missed "
                << v.missed.missedPercent() << " % min-occupied-count drops "
                << v.filters.minOccupiedPercent() << " % line-of-sight drops "
                << v.filters.lineOfSightPercent() << " %\n";
      worst = std::max(worst, v.gridMaxPhantoms);
    }
    std::cout << "validity max grid phantoms " << worst << "\n";
    return 0;
  }
  if (experiment == "accuracy") {
    for (int k = 1; k <= 3; ++k) {
      const world::Scenario scene =
          world::loadScenario(dir / ("table-7.4-experiment-" + std::to_string(k) + ".yaml"));
      double occupied = 0.0;
      double free = 0.0;
      for (const std::uint64_t seed : seeds) {
        eval::AccuracyOptions o;
        o.duration = duration;
        o.seed = seed;
        o.mapping = mapping;
        const eval::AccuracyResult a = eval::runAccuracy(scene, o);
        occupied += 1000.0 * a.occupied.rms() / static_cast<double>(seeds.size());
        free += 1000.0 * a.free.rms() / static_cast<double>(seeds.size());
      }
      std::cout << "accuracy experiment " << k << " mean sigma (mm) occupied " << occupied
                << " free " << free << "\n";
    }
    return 0;
  }
  const bool first = experiment == "exp1";
  const world::Scenario scene =
      world::loadScenario(dir / (first ? "experiment-1.yaml" : "experiment-2.yaml"));
  for (const std::uint64_t seed : seeds) {
    eval::RunOptions o;
    o.behavior = behavior;
    o.parameters = parameters;
    o.mapping = mapping;
    o.duration = duration;
    o.seed = seed;
    const eval::RunResult r = eval::runScenario(scene, o);
    std::cout << "seed " << seed << ": ball " << 100.0 * r.mean.ballValidity << " field "
              << 100.0 * r.mean.fieldObserved << " front " << 100.0 * r.mean.frontObserved
              << " missed obstacles " << r.missed.missedPercent() << " % min-occupied-count drops "
              << r.filters.minOccupiedPercent() << " % line-of-sight drops "
              << r.filters.lineOfSightPercent() << " %\n";
    samples.push_back({r.mean.ballValidity, r.mean.fieldObserved, r.mean.frontObserved});
  }
  print(experiment, samples);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return service::commandLineMain("gridgaze-eval-sweep", argc, argv, run);
}
