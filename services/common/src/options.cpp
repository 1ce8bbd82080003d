#include "service/options.hpp"

#include <cstdlib>
#include <filesystem>
#include <utility>

#include "dds/qos.hpp"

namespace gridgaze::service {

static_assert(kMaxRobotNumber == dds::kMaxTeamRobots,
              "the command line's robot range is the one the readers' key filters admit");

ServiceOptions parseServiceOptions(int argc, char** argv, const std::string& program,
                                   const std::vector<FlagSpec>& ownFlags, CommonFlags common) {
  CommandLineSpec spec;
  spec.program = program;
  spec.flags = ownFlags;
  return parseServiceOptions(argc, argv, std::move(spec), common);
}

ServiceOptions parseServiceOptions(int argc, char** argv, CommandLineSpec own, CommonFlags common) {
  CommandLineSpec spec = std::move(own);
  const std::vector<FlagSpec> ownFlags = std::move(spec.flags);
  spec.flags.clear();
  if (common.team) {
    spec.flags.push_back({"team", true, "team number, 1 to 99 (default 1)"});
  }
  if (common.robot) {
    spec.flags.push_back({"robot", true, "robot number, 1 to 16 (default 1)"});
  }
  if (common.config) {
    spec.flags.push_back({"config", true, "YAML parameters (default: the built-in ones)"});
  }
  if (common.domain) {
    spec.flags.push_back(
        {"domain", true, "DDS domain id, 0 to 230 (default $GRIDGAZE_DOMAIN, else 0)"});
  }
  spec.flags.insert(spec.flags.end(), ownFlags.begin(), ownFlags.end());
  ServiceOptions options;
  static_cast<Arguments&>(options) = parseCommandLine(argc, argv, spec);
  options.team = static_cast<std::uint16_t>(
      options.integer("team", options.team, kMinTeamNumber, kMaxTeamNumber));
  options.robot = static_cast<std::uint16_t>(
      options.integer("robot", options.robot, kMinRobotNumber, kMaxRobotNumber));
  options.config = options.value("config").value_or("");
  if (const char* domain = std::getenv("GRIDGAZE_DOMAIN"); domain != nullptr) {
    options.domain =
        static_cast<std::uint32_t>(parseIntegerArgument("domain", domain, 0, kMaxDomainId));
  }
  options.domain =
      static_cast<std::uint32_t>(options.integer("domain", options.domain, 0, kMaxDomainId));
  return options;
}

std::string configPath(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path given(name);
  if (given.is_absolute() || fs::exists(given)) {
    return given.string();
  }
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path candidate = self.parent_path() / ".." / ".." / "config" / given;
    if (fs::exists(candidate)) {
      return fs::weakly_canonical(candidate).string();
    }
  }
  return given.string();
}

}  // namespace gridgaze::service
