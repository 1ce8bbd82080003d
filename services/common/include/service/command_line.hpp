// One command-line convention for every gridgaze binary (issue 18 item 6): `--help` prints the
// usage on stdout and exits 0, `--version` prints the version and exits 0, and a value is checked
// against what its flag means (a finite number in a range, an integer in a range) and refused with
// a message naming the flag and the accepted range, exit 2.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace gridgaze::service {

// A malformed command line: the message names the argument; the binary exits 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// --help or --version: what() is the text for stdout; the binary exits 0.
class InformationRequested : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The one range of team and robot numbers on every command line. Robots are
// 1..dds::kMaxTeamRobots (the readers' key filters admit no other; options.cpp asserts they agree,
// this library itself knows no DDS); team numbers follow the Humanoid League's, two digits.
inline constexpr std::int64_t kMinTeamNumber = 1;
inline constexpr std::int64_t kMaxTeamNumber = 99;
inline constexpr std::int64_t kMinRobotNumber = 1;
inline constexpr std::int64_t kMaxRobotNumber = 16;

// The version every binary prints for --version (the CMake project's).
std::string versionText(const std::string& program);

struct FlagSpec {
  std::string name;  // without the dashes
  bool takesValue = true;
  std::string help;
};

struct CommandLineSpec {
  std::string program;
  // What follows the program name in the usage line, e.g. "[options] list|echo TOPIC".
  std::string synopsis = "[options]";
  std::vector<FlagSpec> flags;
  // Arguments without dashes the program takes (commands, topic names); beyond: a UsageError.
  std::size_t maxPositional = 0;
  // Lines after the flags in --help (commands, examples, exit statuses).
  std::string epilogue;
};

// The parsed command line, with typed and range-checked access to the values.
class Arguments {
 public:
  // The flag's value (the last one when it was given more than once).
  std::optional<std::string> value(const std::string& flag) const;
  // Every value of a flag that may repeat (gridgaze-replay --set k=v --set k2=v2), in order.
  std::vector<std::string> values(const std::string& flag) const;
  bool has(const std::string& flag) const;
  // A finite number in [low, high] (NaN, infinities and trailing text refused), or `fallback`
  // when the flag is absent.
  double number(const std::string& flag, double fallback,
                double low = std::numeric_limits<double>::lowest(),
                double high = std::numeric_limits<double>::max()) const;
  // An integer in [low, high] (a fraction, an exponent or trailing text refused).
  std::int64_t integer(const std::string& flag, std::int64_t fallback, std::int64_t low,
                       std::int64_t high) const;
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  friend Arguments parseCommandLine(int argc, char** argv, const CommandLineSpec& spec);
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> switches_;
  std::vector<std::string> positional_;
};

// Throws InformationRequested for --help/-h and --version, UsageError for an unknown flag, a
// missing value or too many positional arguments.
Arguments parseCommandLine(int argc, char** argv, const CommandLineSpec& spec);
std::string usageText(const CommandLineSpec& spec);

// Checks `text` as an integer in [low, high] for `flag`: the one message of every binary.
std::int64_t parseIntegerArgument(const std::string& flag, const std::string& text,
                                  std::int64_t low, std::int64_t high);
double parseNumberArgument(const std::string& flag, const std::string& text, double low,
                           double high);

// Runs `run` and turns what it throws into the conventions' output and exit status:
// InformationRequested on stdout, exit 0; UsageError (and grid::ParameterError) on stderr, exit
// 2; any other exception on stderr, exit 1.
int commandLineMain(const char* program, int argc, char** argv, int (*run)(int, char**));

}  // namespace gridgaze::service
