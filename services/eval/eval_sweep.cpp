// gridgaze-eval-sweep: reruns one experiment of gridgaze-eval (7.4 experiment 1 or 2, the team,
// 7.2 validity or 7.3 accuracy) with gaze or mapping parameters overridden on the command line,
// so that a parameter change is judged on the same runs and seeds as the report before it
// becomes a default. Prints the mean and the per-seed values.
//   gridgaze-eval-sweep (exp1|exp2|team|validity|accuracy) [--seeds N] [--duration S]
//                       [--behavior active|localization|ball_tracking|look_at_ball]
//                       [--solo-gaze] [key=value ...]
// key=value: a gaze parameter of config/gaze.yaml (e.g. number-of-particles=20), a mapping
// parameter of config/mapping.yaml (e.g. max-age=8000) or a team parameter of config/team.yaml
// (the team experiment; e.g. team-gaze-weight=0.5), in the file's unit. --duration defaults
// to the report's full runs (60 s; validity 10 s, accuracy 20 s).
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "eval/coverage.hpp"
#include "eval/mapping_experiments.hpp"
#include "eval/team_experiment.hpp"
#include "gaze/gaze_parameters.hpp"
#include "grid/mapping_parameters.hpp"
#include "grid/parameter_table.hpp"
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

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: gridgaze-eval-sweep (exp1|exp2|team|validity|accuracy) [--seeds N] "
                 "[--duration S] [--behavior active|localization|ball_tracking|look_at_ball] "
                 "[--solo-gaze] [key=value ...]\n";
    return 2;
  }
  const std::string experiment = argv[1];
  int seedCount = 5;
  double duration = experiment == "validity" ? 10.0 : experiment == "accuracy" ? 20.0 : 60.0;
  bool soloGaze = false;
  gaze::HeadBehavior behavior = gaze::HeadBehavior::ActiveGaze;
  gaze::GazeParameters parameters;
  grid::ParameterTable table;
  gaze::addGazeParameters(table, parameters);
  grid::MappingParameters mapping;
  grid::ParameterTable mappingTable = grid::mappingParameterTable(mapping);
  team::TeamParameters teamParameters;
  grid::ParameterTable teamTable = team::teamParameterTable(teamParameters);
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--seeds" && i + 1 < argc) {
      seedCount = std::atoi(argv[++i]);
    } else if (a == "--duration" && i + 1 < argc) {
      duration = std::atof(argv[++i]);
    } else if (a == "--solo-gaze") {
      soloGaze = true;
    } else if (a == "--behavior" && i + 1 < argc) {
      const std::string b = argv[++i];
      if (b == "active") {
        behavior = gaze::HeadBehavior::ActiveGaze;
      } else if (b == "localization") {
        behavior = gaze::HeadBehavior::LookAround;
      } else if (b == "ball_tracking") {
        behavior = gaze::HeadBehavior::BallTracking;
      } else if (b == "look_at_ball") {
        behavior = gaze::HeadBehavior::LookAtBall;
      } else {
        std::cerr << "gridgaze-eval-sweep: unknown behavior '" << b << "'\n";
        return 2;
      }
    } else if (const auto eq = a.find('='); eq != std::string::npos) {
      const std::string key = a.substr(0, eq);
      grid::ParameterTable& owner = mappingTable.contains(key) ? mappingTable
                                    : teamTable.contains(key)  ? teamTable
                                                               : table;
      if (const auto bad = owner.setFromString(key, a.substr(eq + 1))) {
        std::cerr << "gridgaze-eval-sweep: " << *bad << "\n";
        return 2;
      }
    } else {
      std::cerr << "gridgaze-eval-sweep: unknown argument '" << a << "'\n";
      return 2;
    }
  }
  const std::filesystem::path dir = GRIDGAZE_SCENARIO_DIR;
  std::vector<Sample> samples;
  if (experiment == "team") {
    const world::Scenario scene = world::loadScenario(dir / "team.yaml");
    for (const std::uint64_t seed : eval::pickSeeds(scene, seedCount)) {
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
    for (const std::uint64_t seed : eval::pickSeeds(scene, seedCount)) {
      eval::ValidityOptions o;
      o.duration = duration;
      o.seed = seed;
      o.mapping = mapping;
      const eval::ValidityResult v = eval::runValidity(scene, o);
      int mapped = 0;
      for (const auto& [name, cells] : v.objectCells) {
        mapped += cells >= 2 ? 1 : 0;
      }
      std::cout << "seed " << seed << ": grid max phantoms " << v.gridMaxPhantoms
                << " phantoms at end " << v.gridPhantoms << " objects mapped " << mapped << "\n";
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
      const std::vector<std::uint64_t> seeds = eval::pickSeeds(scene, seedCount);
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
  const std::vector<std::uint64_t> seeds =
      first ? eval::pickSeeds(scene, seedCount,
                              [&](std::uint64_t seed) { return eval::ballObservable(scene, seed); })
            : eval::pickSeeds(scene, seedCount);
  for (const std::uint64_t seed : seeds) {
    eval::RunOptions o;
    o.behavior = behavior;
    o.parameters = parameters;
    o.mapping = mapping;
    o.duration = duration;
    o.seed = seed;
    const eval::RunResult r = eval::runScenario(scene, o);
    std::cout << "seed " << seed << ": ball " << 100.0 * r.mean.ballValidity << " field "
              << 100.0 * r.mean.fieldObserved << " front " << 100.0 * r.mean.frontObserved << "\n";
    samples.push_back({r.mean.ballValidity, r.mean.fieldObserved, r.mean.frontObserved});
  }
  print(experiment, samples);
  return 0;
}
