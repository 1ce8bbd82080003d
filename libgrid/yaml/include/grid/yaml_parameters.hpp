// Loads a ParameterTable (tables 6.1, 6.2) from YAML with yaml-cpp. Kept out of libgrid proper,
// which depends on Eigen only.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "grid/parameter_table.hpp"

namespace YAML {
class Node;
}

namespace grid {

// Every problem of a parameter file, one line per key.
class ParameterError : public std::runtime_error {
 public:
  explicit ParameterError(const std::vector<std::string>& problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

// Applies a YAML mapping of parameter name → value. Values are applied all or nothing: when any
// key is unknown, of the wrong type or out of range, nothing is applied and ParameterError lists
// every problem with its key and the allowed range.
void applyParameters(ParameterTable& table, const YAML::Node& mapping,
                     const std::string& source = "parameters");
// Loads `section` (e.g. "mapping") of a YAML file, or the whole file when section is empty.
void loadParameterFile(ParameterTable& table, const std::string& path,
                       const std::string& section = "");
// As loadParameterFile, from YAML text already in memory (a parameter set that arrived over the
// network, a test, a fuzz input); `source` names the text in the messages.
void loadParameterText(ParameterTable& table, const std::string& text,
                       const std::string& section = "", const std::string& source = "text");
// Converts one YAML scalar to a ParameterValue (bool, integer, number or string).
ParameterValue parameterValueFromYaml(const YAML::Node& scalar);

}  // namespace grid
