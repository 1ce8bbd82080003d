// Command line of every gridgaze service: the common --team, --robot, --config and --domain (the
// ones a binary takes) and the service's own flags, on the conventions of command_line.hpp.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "service/command_line.hpp"

namespace gridgaze::service {

// Which common flags a binary takes: gridgaze-team has no single robot and no one parameter
// file, gridgaze-world no robot (it serves all, or --only-robot).
struct CommonFlags {
  bool team = true;
  bool robot = true;
  bool config = true;
  bool domain = true;
};

struct ServiceOptions : Arguments {
  std::uint16_t team = 1;
  std::uint16_t robot = 1;
  std::string config;  // YAML parameter file; empty: built-in defaults
  // DDS domain; CYCLONEDDS_URI picks the transport. Default 0, or GRIDGAZE_DOMAIN.
  std::uint32_t domain = 0;
};

// The highest DDS domain id a service joins: RTPS maps domain d to UDP ports 7400 + 250 d plus
// offsets and two per participant (9.6.1.1), which leave the 16-bit range soon above 230.
inline constexpr std::int64_t kMaxDomainId = 230;

// Parses argv (see parseCommandLine for what it throws): the common flags before `own`'s.
ServiceOptions parseServiceOptions(int argc, char** argv, CommandLineSpec own,
                                   CommonFlags common = {});
ServiceOptions parseServiceOptions(int argc, char** argv, const std::string& program,
                                   const std::vector<FlagSpec>& ownFlags, CommonFlags common = {});

// Absolute path of a file of the source tree's config/ folder as installed next to build/bin
// (the binaries find config/ at ../../config relative to themselves), or `name` as given when
// it is absolute or exists.
std::string configPath(const std::string& name);

}  // namespace gridgaze::service
