// gridgaze-eval --out DIR [--quick] [--seeds N]: reruns thesis chapter 7 on the simulated world
// and writes DIR/report.md, DIR/report.json and the PNG figures (services/eval/README in the top
// README's "Evaluation" section). Deterministic for the seeds, one process, no DDS.
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>

#include "eval/evaluation.hpp"

namespace {

void usage(std::ostream& out) {
  out << "usage: gridgaze-eval --out DIR [--quick] [--seeds N] [--scenarios DIR]\n"
         "  --out DIR        where report.md, report.json and the figures go (created)\n"
         "  --quick          shorter runs, one seed (what CI runs)\n"
         "  --seeds N        seeds per experiment (default 5; 1 with --quick)\n"
         "  --scenarios DIR  scenario files (default: the source tree's config/scenarios)\n";
}

}  // namespace

int main(int argc, char** argv) {
  eval::EvaluationOptions options;
  options.progress = &std::cerr;
  options.commandLine = "gridgaze-eval";
  bool haveOut = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    options.commandLine += " " + a;
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "gridgaze-eval: " << a << " needs a value\n";
        usage(std::cerr);
        std::exit(2);
      }
      options.commandLine += std::string(" ") + argv[i + 1];
      return argv[++i];
    };
    if (a == "--out") {
      options.out = value();
      haveOut = true;
    } else if (a == "--quick") {
      options.quick = true;
    } else if (a == "--seeds") {
      const std::string v = value();
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (end == v.c_str() || *end != '\0' || n < 1 || n > 100) {
        std::cerr << "gridgaze-eval: --seeds wants a number from 1 to 100, not '" << v << "'\n";
        return 2;
      }
      options.seeds = static_cast<int>(n);
    } else if (a == "--scenarios") {
      options.scenarioDir = value();
    } else if (a == "--help" || a == "-h") {
      usage(std::cout);
      return 0;
    } else {
      std::cerr << "gridgaze-eval: unknown argument '" << a << "'\n";
      usage(std::cerr);
      return 2;
    }
  }
  if (!haveOut) {
    usage(std::cerr);
    return 2;
  }
  try {
    const eval::Report report = eval::evaluate(options);
    int missed = 0;
    for (const eval::Target& t : report.targets()) {
      missed += t.met ? 0 : 1;
    }
    std::cerr << "gridgaze-eval: wrote " << (options.out / "report.md").string() << " and "
              << (options.out / "report.json").string() << "; " << report.targets().size() - missed
              << " of " << report.targets().size() << " targets met\n";
  } catch (const std::exception& e) {
    std::cerr << "gridgaze-eval: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
