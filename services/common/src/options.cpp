#include "service/options.hpp"

#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <limits>

namespace gridgaze::service {
namespace {

template <class T>
T parseInteger(const std::string& flag, const std::string& text, T low, T high) {
  long long v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || v < static_cast<long long>(low) ||
      v > static_cast<long long>(high)) {
    throw UsageError("--" + flag + ": expected an integer in [" + std::to_string(low) + ", " +
                     std::to_string(high) + "], got '" + text + "'");
  }
  return static_cast<T>(v);
}

std::string usageText(const std::string& program, const std::vector<FlagSpec>& ownFlags) {
  std::string text = "usage: " + program + " [--team T] [--robot R] [--config FILE] [--domain D]";
  for (const FlagSpec& f : ownFlags) {
    text += " [--" + f.name + (f.takesValue ? " VALUE]" : "]");
  }
  text +=
      "\n  --team T       team number (default 1)\n  --robot R      robot number (default 1)"
      "\n  --config FILE  YAML parameters\n  --domain D     DDS domain id (default 0 or "
      "$GRIDGAZE_DOMAIN)";
  for (const FlagSpec& f : ownFlags) {
    text += "\n  --" + f.name + "  " + f.help;
  }
  return text;
}

}  // namespace

std::optional<std::string> ServiceOptions::value(const std::string& flag) const {
  const auto it = values.find(flag);
  return it == values.end() ? std::nullopt : std::optional<std::string>(it->second);
}

bool ServiceOptions::has(const std::string& flag) const {
  for (const std::string& s : switches) {
    if (s == flag) {
      return true;
    }
  }
  return values.count(flag) > 0;
}

double ServiceOptions::number(const std::string& flag, double fallback) const {
  const std::optional<std::string> text = value(flag);
  if (!text) {
    return fallback;
  }
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(*text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text->size()) {
    throw UsageError("--" + flag + ": expected a number, got '" + *text + "'");
  }
  return v;
}

ServiceOptions parseServiceOptions(int argc, char** argv, const std::string& program,
                                   const std::vector<FlagSpec>& ownFlags) {
  ServiceOptions options;
  if (const char* domain = std::getenv("GRIDGAZE_DOMAIN")) {
    options.domain = parseInteger<std::uint32_t>("domain", domain, 0, 230);
  }
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      throw UsageError(usageText(program, ownFlags));
    }
    if (arg.rfind("--", 0) != 0) {
      throw UsageError("unexpected argument '" + arg + "'\n" + usageText(program, ownFlags));
    }
    const std::string flag = arg.substr(2);
    const FlagSpec* spec = nullptr;
    for (const FlagSpec& f : ownFlags) {
      if (f.name == flag) {
        spec = &f;
      }
    }
    const bool common = flag == "team" || flag == "robot" || flag == "config" || flag == "domain";
    if (!common && spec == nullptr) {
      throw UsageError("unknown option '" + arg + "'\n" + usageText(program, ownFlags));
    }
    if (spec != nullptr && !spec->takesValue) {
      options.switches.push_back(flag);
      continue;
    }
    if (i + 1 >= argc) {
      throw UsageError("option '" + arg + "' needs a value");
    }
    const std::string value = argv[++i];
    if (flag == "team") {
      options.team = parseInteger<std::uint16_t>(flag, value, 1, 99);
    } else if (flag == "robot") {
      options.robot = parseInteger<std::uint16_t>(flag, value, 1, 99);
    } else if (flag == "config") {
      options.config = value;
    } else if (flag == "domain") {
      options.domain = parseInteger<std::uint32_t>(flag, value, 0, 230);
    } else {
      options.values[flag] = value;
    }
  }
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
