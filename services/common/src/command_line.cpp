#include "service/command_line.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <exception>
#include <iostream>
#include <sstream>

#include "grid/yaml_parameters.hpp"

namespace gridgaze::service {
namespace {

std::string rangeText(double low, double high) {
  std::ostringstream text;
  text << "a finite number";
  if (low > std::numeric_limits<double>::lowest() || high < std::numeric_limits<double>::max()) {
    text << " in [";
    if (low > std::numeric_limits<double>::lowest()) {
      text << low;
    } else {
      text << "-inf";
    }
    text << ", ";
    if (high < std::numeric_limits<double>::max()) {
      text << high << "]";
    } else {
      text << "inf)";
    }
  }
  return text.str();
}

const FlagSpec* findFlag(const CommandLineSpec& spec, const std::string& name) {
  const auto it = std::find_if(spec.flags.begin(), spec.flags.end(),
                               [&](const FlagSpec& f) { return f.name == name; });
  return it == spec.flags.end() ? nullptr : &*it;
}

}  // namespace

std::string versionText(const std::string& program) {
  return program + " (gridgaze) " + GRIDGAZE_VERSION;
}

std::int64_t parseIntegerArgument(const std::string& flag, const std::string& text,
                                  std::int64_t low, std::int64_t high) {
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || v < low || v > high) {
    throw UsageError("--" + flag + ": expected an integer in [" + std::to_string(low) + ", " +
                     std::to_string(high) + "], got '" + text + "'");
  }
  return v;
}

double parseNumberArgument(const std::string& flag, const std::string& text, double low,
                           double high) {
  double v = 0.0;
  // from_chars takes "nan" and "inf" too: refused below with every other non-finite value. It
  // refuses a leading '+', which people write for an offset.
  const char* begin = text.data() + (text.size() > 1 && text[0] == '+' ? 1 : 0);
  const auto [end, ec] = std::from_chars(begin, text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v) ||
      v < low || v > high) {
    throw UsageError("--" + flag + ": expected " + rangeText(low, high) + ", got '" + text + "'");
  }
  return v;
}

std::optional<std::string> Arguments::value(const std::string& flag) const {
  const auto it = values_.find(flag);
  return it == values_.end() ? std::nullopt : std::optional<std::string>(it->second.back());
}

std::vector<std::string> Arguments::values(const std::string& flag) const {
  const auto it = values_.find(flag);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

bool Arguments::has(const std::string& flag) const {
  return values_.count(flag) > 0 ||
         std::find(switches_.begin(), switches_.end(), flag) != switches_.end();
}

double Arguments::number(const std::string& flag, double fallback, double low, double high) const {
  const std::optional<std::string> text = value(flag);
  return text ? parseNumberArgument(flag, *text, low, high) : fallback;
}

std::int64_t Arguments::integer(const std::string& flag, std::int64_t fallback, std::int64_t low,
                                std::int64_t high) const {
  const std::optional<std::string> text = value(flag);
  return text ? parseIntegerArgument(flag, *text, low, high) : fallback;
}

std::string usageText(const CommandLineSpec& spec) {
  std::string text = "usage: " + spec.program + " " + spec.synopsis + "\n";
  std::size_t width = std::string("--version").size();
  for (const FlagSpec& f : spec.flags) {
    width = std::max(width, f.name.size() + 2 + (f.takesValue ? 6 : 0));
  }
  const auto line = [&](const std::string& left, const std::string& help) {
    text += "  " + left + std::string(width + 2 - left.size(), ' ') + help + "\n";
  };
  for (const FlagSpec& f : spec.flags) {
    line("--" + f.name + (f.takesValue ? " VALUE" : ""), f.help);
  }
  line("--help", "print this on stdout and exit 0");
  line("--version", "print the version and exit 0");
  if (!spec.epilogue.empty()) {
    text += spec.epilogue;
    if (text.back() != '\n') {
      text += "\n";
    }
  }
  return text;
}

Arguments parseCommandLine(int argc, char** argv, const CommandLineSpec& spec) {
  Arguments arguments;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      throw InformationRequested(usageText(spec));
    }
    if (arg == "--version") {
      throw InformationRequested(versionText(spec.program) + "\n");
    }
    if (arg.rfind("--", 0) != 0) {
      if (arguments.positional_.size() >= spec.maxPositional) {
        throw UsageError(spec.program + ": unexpected argument '" + arg + "'\n" + usageText(spec));
      }
      arguments.positional_.push_back(arg);
      continue;
    }
    // --flag=value is the same as --flag value.
    std::string name = arg.substr(2);
    std::optional<std::string> inlineValue;
    if (const auto eq = name.find('='); eq != std::string::npos) {
      inlineValue = name.substr(eq + 1);
      name.resize(eq);
    }
    const FlagSpec* flag = findFlag(spec, name);
    if (flag == nullptr) {
      throw UsageError(spec.program + ": unknown option '--" + name + "'\n" + usageText(spec));
    }
    if (!flag->takesValue) {
      if (inlineValue) {
        throw UsageError(spec.program + ": option '--" + name + "' takes no value");
      }
      arguments.switches_.push_back(name);
      continue;
    }
    if (!inlineValue && i + 1 >= argc) {
      throw UsageError(spec.program + ": option '--" + name + "' needs a value");
    }
    arguments.values_[name].push_back(inlineValue ? *inlineValue : std::string(argv[++i]));
  }
  return arguments;
}

int commandLineMain(const char* program, int argc, char** argv, int (*run)(int, char**)) {
  try {
    return run(argc, argv);
  } catch (const InformationRequested& e) {
    std::cout << e.what();
    return 0;
  } catch (const UsageError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const grid::ParameterError& e) {
    std::cerr << program << ": refused parameters:\n" << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return 1;
  }
}

}  // namespace gridgaze::service
