// gridgaze-eval-sweep: reruns one experiment of gridgaze-eval (7.4 experiment 1 or 2, or the
// team) with gaze parameters overridden on the command line, so that a parameter change is
// judged on the same runs and seeds as the report before it becomes a default. Prints the mean
// and the per-seed values.
//   gridgaze-eval-sweep (exp1|exp2|team) [--seeds N] [--duration S] [--solo-gaze] [key=value ...]
// key=value: a gaze parameter of config/gaze.yaml in its unit (e.g. number-of-particles=20).
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "eval/coverage.hpp"
#include "eval/team_experiment.hpp"
#include "gaze/gaze_parameters.hpp"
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
    std::cerr << "usage: gridgaze-eval-sweep (exp1|exp2|team) [--seeds N] [--duration S] "
                 "[--solo-gaze] [key=value ...]\n";
    return 2;
  }
  const std::string experiment = argv[1];
  int seedCount = 5;
  double duration = 60.0;
  bool soloGaze = false;
  gaze::GazeParameters parameters;
  grid::ParameterTable table;
  gaze::addGazeParameters(table, parameters);
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--seeds" && i + 1 < argc) {
      seedCount = std::atoi(argv[++i]);
    } else if (a == "--duration" && i + 1 < argc) {
      duration = std::atof(argv[++i]);
    } else if (a == "--solo-gaze") {
      soloGaze = true;
    } else if (const auto eq = a.find('='); eq != std::string::npos) {
      if (const auto bad = table.setFromString(a.substr(0, eq), a.substr(eq + 1))) {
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
  const bool first = experiment == "exp1";
  const world::Scenario scene =
      world::loadScenario(dir / (first ? "experiment-1.yaml" : "experiment-2.yaml"));
  const std::vector<std::uint64_t> seeds =
      first ? eval::pickSeeds(scene, seedCount,
                              [&](std::uint64_t seed) { return eval::ballObservable(scene, seed); })
            : eval::pickSeeds(scene, seedCount);
  for (const std::uint64_t seed : seeds) {
    eval::RunOptions o;
    o.parameters = parameters;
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
