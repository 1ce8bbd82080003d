// Every gridgaze binary on the command-line conventions (issue 18 item 6), as a user runs them:
// --help on stdout with exit 0, --version, a bad value refused with exit 2 and a message on
// stderr naming the flag, an unknown flag refused. No binary here joins DDS: each stops while
// parsing.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "team_harness.hpp"

namespace gridgaze::test {
namespace {

namespace fs = std::filesystem;

struct Outcome {
  int exit = -1;
  std::string out;
  std::string err;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

Outcome run(const std::string& binary, const std::string& arguments) {
  const fs::path dir = fs::temp_directory_path() / ("gridgaze-cli-" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path out = dir / "out";
  const fs::path err = dir / "err";
  const std::string command = (kBin / binary).string() + " " + arguments + " >" + out.string() +
                              " 2>" + err.string() + " </dev/null";
  const int status = std::system(command.c_str());
  Outcome r;
  r.exit = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  fs::remove_all(dir);
  return r;
}

struct Binary {
  std::string name;
  // A flag with a value its meaning refuses, and the flag's name the message must carry.
  std::string badValue;
  std::string flag;
};

const std::vector<Binary> kBinaries{
    {"gridgaze-world", "--seconds nan", "--seconds"},
    {"gridgaze-mapper", "--occupancy-rate -2", "--occupancy-rate"},
    {"gridgaze-gaze", "--robot 17", "--robot"},
    {"gridgaze-team", "--robots 0", "--robots"},
    {"gridgaze-inspect", "--seconds inf rates", "--seconds"},
    {"gridgaze-param", "--timeout nan --service gaze a 1", "--timeout"},
    {"gridgaze-eval", "--out /tmp/x --seeds 1.5", "--seeds"},
    {"gridgaze-eval-sweep", "exp1 --seeds 0", "--seeds"},
    {"gridgaze-demo", "--seconds -1", "--seconds"},
    {"gridgaze-view", "--port 70000", "--port"},
    {"gridgaze-record", "--out /tmp/x --max-seconds nan", "--max-seconds"},
    {"gridgaze-replay", "bag --rate 0", "--rate"},
};

TEST(CliConventions, HelpGoesToStdoutWithExitZero) {
  for (const Binary& b : kBinaries) {
    const Outcome r = run(b.name, "--help");
    EXPECT_EQ(r.exit, 0) << b.name << "\n" << r.err;
    EXPECT_EQ(r.out.rfind("usage: " + b.name + " ", 0), 0U) << b.name << ":\n" << r.out;
    EXPECT_NE(r.out.find("--version"), std::string::npos) << b.name;
    EXPECT_TRUE(r.err.empty()) << b.name << ":\n" << r.err;
  }
}

TEST(CliConventions, VersionNamesTheProgramAndTheProject) {
  for (const Binary& b : kBinaries) {
    const Outcome r = run(b.name, "--version");
    EXPECT_EQ(r.exit, 0) << b.name;
    EXPECT_EQ(r.out.rfind(b.name + " (gridgaze) ", 0), 0U) << b.name << ": " << r.out;
  }
}

TEST(CliConventions, ABadValueIsRefusedNamingTheFlag) {
  for (const Binary& b : kBinaries) {
    const Outcome r = run(b.name, b.badValue);
    EXPECT_EQ(r.exit, 2) << b.name << " " << b.badValue << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find(b.flag + ": expected"), std::string::npos)
        << b.name << " " << b.badValue << ":\n"
        << r.err;
    EXPECT_TRUE(r.out.empty()) << b.name << ":\n" << r.out;
  }
}

TEST(CliConventions, AnUnknownFlagIsRefused) {
  for (const Binary& b : kBinaries) {
    const Outcome r = run(b.name, "--no-such-flag");
    EXPECT_EQ(r.exit, 2) << b.name;
    EXPECT_NE(r.err.find("unknown option '--no-such-flag'"), std::string::npos) << b.name << ":\n"
                                                                                << r.err;
  }
  // gridgaze-team runs a whole team: a single robot or parameter file means nothing there.
  for (const std::string flag : {"--robot 1", "--config x.yaml"}) {
    EXPECT_EQ(run("gridgaze-team", flag).exit, 2) << flag;
  }
}

// The evaluation's seed sets (issue 15): both binaries name --seed-set in their usage and refuse
// a set that is neither tuning nor report before running anything.
TEST(CliConventions, TheEvaluationsSeedSetIsTuningOrReport) {
  for (const std::string binary : {"gridgaze-eval", "gridgaze-eval-sweep"}) {
    const Outcome help = run(binary, "--help");
    EXPECT_NE(help.out.find("--seed-set"), std::string::npos) << binary << ":\n" << help.out;
    const std::string arguments =
        binary == "gridgaze-eval" ? "--out /tmp/x --seed-set training" : "exp1 --seed-set training";
    const Outcome r = run(binary, arguments);
    EXPECT_EQ(r.exit, 2) << binary << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find("--seed-set: expected tuning or report, got 'training'"),
              std::string::npos)
        << binary << ":\n"
        << r.err;
    EXPECT_TRUE(r.out.empty()) << binary << ":\n" << r.out;
  }
}

// The evaluation's camera (issue 15): realistic or idealised, anything else refused before a run.
TEST(CliConventions, TheEvaluationsCameraIsRealisticOrIdealised) {
  const Outcome r = run("gridgaze-eval", "--out /tmp/x --camera ideal");
  EXPECT_EQ(r.exit, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("--camera: expected realistic or idealised, got 'ideal'"), std::string::npos)
      << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

}  // namespace
}  // namespace gridgaze::test
