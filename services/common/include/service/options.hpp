// Command line of every gridgaze service: --robot, --team, --config, --domain and the
// service's own flags, with a clear error for anything unknown or malformed.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace gridgaze::service {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ServiceOptions {
  std::uint16_t team = 1;
  std::uint16_t robot = 1;
  std::string config;  // YAML parameter file; empty: built-in defaults
  // DDS domain; CYCLONEDDS_URI picks the transport. Default 0, or GRIDGAZE_DOMAIN.
  std::uint32_t domain = 0;
  std::map<std::string, std::string> values;  // the service's own --flag value pairs
  std::vector<std::string> switches;          // the service's own --flag switches present

  std::optional<std::string> value(const std::string& flag) const;
  bool has(const std::string& flag) const;
  double number(const std::string& flag, double fallback) const;
};

struct FlagSpec {
  std::string name;  // without the dashes
  bool takesValue = true;
  std::string help;
};

// Parses argv. Throws UsageError naming the offending argument. `--help` throws UsageError with
// the usage text.
ServiceOptions parseServiceOptions(int argc, char** argv, const std::string& program,
                                   const std::vector<FlagSpec>& ownFlags);

// Absolute path of a file of the source tree's config/ folder as installed next to build/bin
// (the binaries find config/ at ../../config relative to themselves), or `name` as given when
// it is absolute or exists.
std::string configPath(const std::string& name);

}  // namespace gridgaze::service
