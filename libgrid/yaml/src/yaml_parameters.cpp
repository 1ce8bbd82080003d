#include "grid/yaml_parameters.hpp"

#include <yaml-cpp/yaml.h>

#include <map>
#include <set>

namespace grid {
namespace {

std::string joinLines(const std::vector<std::string>& lines) {
  std::string all;
  for (const std::string& l : lines) {
    all += (all.empty() ? "" : "\n") + l;
  }
  return all;
}

}  // namespace

ParameterError::ParameterError(const std::vector<std::string>& problems)
    : std::runtime_error(joinLines(problems)), problems_(problems) {}

ParameterValue parameterValueFromYaml(const YAML::Node& scalar) {
  const std::string text = scalar.Scalar();
  if (text == "true" || text == "false") {
    return text == "true";
  }
  std::int64_t integer = 0;
  if (YAML::convert<std::int64_t>::decode(scalar, integer) &&
      text.find_first_of(".eE") == std::string::npos) {
    return integer;
  }
  double number = 0.0;
  if (YAML::convert<double>::decode(scalar, number)) {
    return number;
  }
  return text;
}

void applyParameters(ParameterTable& table, const YAML::Node& mapping, const std::string& source) {
  std::vector<std::string> problems;
  if (!mapping.IsMap()) {
    throw ParameterError({source + ": expected a mapping of parameter names to values"});
  }
  // Everything is validated before anything is applied: all or nothing.
  std::vector<std::pair<std::string, ParameterValue>> accepted;
  for (const auto& item : mapping) {
    const std::string key = item.first.as<std::string>();
    if (!table.contains(key)) {
      problems.push_back(source + ": unknown key '" + key + "'");
      continue;
    }
    if (!item.second.IsScalar()) {
      problems.push_back(source + ": wrong type for '" + key + "': expected " +
                         table.describe(key));
      continue;
    }
    accepted.emplace_back(key, parameterValueFromYaml(item.second));
  }
  for (const auto& [key, value] : accepted) {
    if (std::optional<std::string> error = table.validate(key, value)) {
      problems.push_back(source + ": " + *error);
    }
  }
  if (!problems.empty()) {
    throw ParameterError(problems);
  }
  for (const auto& [key, value] : accepted) {
    table.set(key, value);
  }
}

void loadParameterFile(ParameterTable& table, const std::string& path, const std::string& section) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ParameterError({path + ": " + e.what()});
  }
  if (section.empty()) {
    applyParameters(table, root, path);
    return;
  }
  const YAML::Node part = root[section];
  if (!part) {
    throw ParameterError({path + ": missing section '" + section + "'"});
  }
  applyParameters(table, part, path + " [" + section + "]");
}

}  // namespace grid
