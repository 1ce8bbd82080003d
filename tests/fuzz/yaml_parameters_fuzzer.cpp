// libFuzzer target for the YAML parameter loader (grid_yaml, loadParameterText) on the three
// tables the services load: mapping (tables 6.1, as config/mapping.yaml with its "mapping"
// section), gaze (table 6.2) and team (8.1). DESIGN.md: a bad YAML value or an unknown key is
// rejected with a clear message. Beyond "no crash, no sanitizer report" it aborts when:
// - anything but grid::ParameterError escapes (the loader's promise to its callers);
// - a refused text changed any parameter (all or nothing);
// - an accepted text left a parameter outside its range or not finite;
// - a ParameterError carries no problem, or an empty one.
// Input: byte 0 picks the table (and whether the mapping section is used), the rest is YAML.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <string>

#include "gaze/gaze_parameters.hpp"
#include "grid/mapping_parameters.hpp"
#include "grid/yaml_parameters.hpp"
#include "team/team_parameters.hpp"

namespace {

void check(bool condition) {
  if (!condition) {
    std::abort();
  }
}

std::map<std::string, std::string> snapshot(const grid::ParameterTable& table) {
  std::map<std::string, std::string> values;
  for (const std::string& name : table.names()) {
    values[name] = table.valueText(name).value_or("?");
  }
  return values;
}

// Every value within its declared range, in the thesis' unit (valueText's unit).
void checkRanges(const grid::ParameterTable& table) {
  for (const std::string& name : table.names()) {
    const grid::ParameterInfo* info = table.info(name);
    check(info != nullptr);
    const std::optional<std::string> text = table.valueText(name);
    check(text.has_value());
    if (info->type == grid::ParameterInfo::Type::Switch) {
      check(*text == "true" || *text == "false");
      continue;
    }
    char* end = nullptr;
    const double value = std::strtod(text->c_str(), &end);
    check(end != text->c_str() && std::isfinite(value));
    // valueText prints the SI → thesis conversion with 6 significant digits: allow for that.
    const double slack = 1e-5 * std::max({1.0, std::abs(info->min), std::abs(info->max)});
    check(value >= info->min - slack && value <= info->max + slack);
  }
}

// One table per kind, built once: building a table costs more than most inputs. Its parameters
// go back to their defaults before each input, so "unchanged" means "still the defaults".
template <class Parameters>
struct Fixture {
  Parameters parameters;
  grid::ParameterTable table;
  std::map<std::string, std::string> defaults;
  template <class Make>
  explicit Fixture(Make make) : table(make(parameters)), defaults(snapshot(table)) {}

  void load(const std::string& text, const std::string& section) {
    parameters = Parameters{};  // the table points into `parameters`, which stays where it is
    try {
      grid::loadParameterText(table, text, section, "fuzz");
    } catch (const grid::ParameterError& e) {
      check(!e.problems().empty());
      for (const std::string& problem : e.problems()) {
        check(!problem.empty());
      }
      check(snapshot(table) == defaults);
      return;
    }
    // Anything else escaping is a crash for libFuzzer (std::terminate), as it would be for a
    // service that catches only ParameterError.
    checkRanges(table);
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) {
    return 0;
  }
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  static Fixture<grid::MappingParameters> mapping(
      [](grid::MappingParameters& p) { return grid::mappingParameterTable(p); });
  static Fixture<gaze::GazeParameters> gazeTable([](gaze::GazeParameters& p) {
    grid::ParameterTable table;
    gaze::addGazeParameters(table, p);
    return table;
  });
  static Fixture<team::TeamParameters> teamTable(
      [](team::TeamParameters& p) { return team::teamParameterTable(p); });
  switch (data[0] % 4) {
    case 0:
      mapping.load(text, "mapping");
      break;
    case 1:
      mapping.load(text, "");
      break;
    case 2:
      gazeTable.load(text, "");
      break;
    default:
      teamTable.load(text, "");
      break;
  }
  return 0;
}
