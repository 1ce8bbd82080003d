// gridgaze-eval --out DIR [--quick] [--seeds N] [--seed-set tuning|report]: reruns thesis
// chapter 7 on the simulated world and writes DIR/report.md, DIR/report.json and the PNG figures
// (the top README's "Evaluation" section). Deterministic for the seeds, one process, no DDS. The
// report's tables are over the report seeds (the default); --seed-set tuning runs the same on
// the seeds defaults are tuned on (eval/seeds.hpp).
// gridgaze-eval --bag BAG --out DIR: the metrics that need no ground truth on a recorded run
// (eval/bag_evaluation.hpp).
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "eval/bag_evaluation.hpp"
#include "eval/evaluation.hpp"
#include "eval/seeds.hpp"
#include "service/command_line.hpp"

namespace {

namespace service = gridgaze::service;

int run(int argc, char** argv) {
  service::CommandLineSpec spec;
  spec.program = "gridgaze-eval";
  spec.synopsis =
      "--out DIR [--quick] [--seeds N] [--seed-set tuning|report] [--scenarios DIR] | --bag BAG "
      "--out DIR";
  spec.flags = {
      {"out", true, "where report.md, report.json and the figures go (created)"},
      {"quick", false, "shorter runs, one seed (what CI runs)"},
      {"seeds", true, "seeds per experiment, 1 to 100 (default 5; 1 with --quick)"},
      {"seed-set", true,
       "report (default: seeds 1..N, the report's) or tuning (1001..1000+N, the sweep's)"},
      {"scenarios", true, "scenario files (default: the source tree's config/scenarios)"},
      {"camera", true,
       "realistic or idealised: the world's camera in every scenario (default: as each says)"},
      {"bag", true,
       "a recorded run (gridgaze-record): runtime, staring, shares and map statistics of each "
       "robot replayed offline, with the shipped config/*.yaml"},
      {"config", true, "with --bag: the folder of mapping.yaml, team.yaml, gaze.yaml"}};
  const service::Arguments arguments = service::parseCommandLine(argc, argv, spec);
  eval::EvaluationOptions options;
  options.progress = &std::cerr;
  options.commandLine = "gridgaze-eval";
  for (int i = 1; i < argc; ++i) {
    options.commandLine += std::string(" ") + argv[i];
  }
  const auto out = arguments.value("out");
  if (!out) {
    throw service::UsageError("gridgaze-eval: --out DIR is required\n" + service::usageText(spec));
  }
  options.out = *out;
  if (const auto bag = arguments.value("bag")) {
    eval::BagEvaluationOptions b;
    b.bag = *bag;
    b.out = *out;
    // The shipped configuration: the folder above the scenarios (config/).
    const std::filesystem::path config = arguments.value("config").value_or(
        std::filesystem::path(GRIDGAZE_SCENARIO_DIR).parent_path().string());
    b.mappingYaml = (config / "mapping.yaml").string();
    b.teamYaml = (config / "team.yaml").string();
    b.gazeYaml = (config / "gaze.yaml").string();
    b.commandLine = options.commandLine;
    b.progress = &std::cerr;
    const eval::Report report = eval::evaluateBag(b);
    std::cerr << "gridgaze-eval: wrote " << (b.out / "report.md").string() << " and "
              << (b.out / "report.json").string() << " (" << report.metrics().size()
              << " metrics)\n";
    return 0;
  }
  if (const auto camera = arguments.value("camera")) {
    if (*camera != "realistic" && *camera != "idealised") {
      throw service::UsageError("--camera: expected realistic or idealised, got '" + *camera + "'");
    }
    options.camera = *camera == "idealised" ? world::CameraModelKind::Idealised
                                            : world::CameraModelKind::Realistic;
  }
  options.quick = arguments.has("quick");
  if (arguments.has("seeds")) {
    options.seeds = static_cast<int>(arguments.integer("seeds", 0, 1, eval::kMaxSeeds));
  }
  if (const auto set = arguments.value("seed-set")) {
    const std::optional<eval::SeedSet> named = eval::seedSetNamed(*set);
    if (!named) {
      throw service::UsageError("--seed-set: expected tuning or report, got '" + *set + "'");
    }
    options.seedSet = *named;
  }
  if (const auto dir = arguments.value("scenarios")) {
    options.scenarioDir = *dir;
  }
  const eval::Report report = eval::evaluate(options);
  int missed = 0;
  for (const eval::Target& t : report.targets()) {
    missed += t.met ? 0 : 1;
  }
  std::cerr << "gridgaze-eval: wrote " << (options.out / "report.md").string() << " and "
            << (options.out / "report.json").string() << "; " << report.targets().size() - missed
            << " of " << report.targets().size() << " targets met\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return service::commandLineMain("gridgaze-eval", argc, argv, run);
}
