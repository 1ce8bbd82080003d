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
    // A key that is a mapping or a sequence ("? {a: 1}") is no parameter name; as<std::string>
    // would throw yaml-cpp's BadConversion instead of the ParameterError callers expect.
    if (!item.first.IsScalar()) {
      const char* kind = item.first.IsMap()        ? "a mapping"
                         : item.first.IsSequence() ? "a sequence"
                                                   : "empty";
      problems.push_back(source + ": a key must be a parameter name, this one is " + kind);
      continue;
    }
    const std::string key = item.first.Scalar();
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

namespace {

// The part of a parsed document that holds the parameters: the root, or its `section`.
void applyDocument(ParameterTable& table, const YAML::Node& root, const std::string& section,
                   const std::string& source) {
  if (section.empty()) {
    applyParameters(table, root, source);
    return;
  }
  // Only a mapping has sections (a subscript on a scalar would throw yaml-cpp's BadSubscript).
  if (!root.IsMap() || !root[section]) {
    throw ParameterError({source + ": missing section '" + section + "'"});
  }
  applyParameters(table, root[section], source + " [" + section + "]");
}

}  // namespace

void loadParameterFile(ParameterTable& table, const std::string& path, const std::string& section) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ParameterError({path + ": " + e.what()});
  }
  applyDocument(table, root, section, path);
}

void loadParameterText(ParameterTable& table, const std::string& text, const std::string& section,
                       const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ParameterError({source + ": " + e.what()});
  }
  applyDocument(table, root, section, source);
}

}  // namespace grid
