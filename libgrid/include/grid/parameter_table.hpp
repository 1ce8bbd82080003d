// Named, validated parameters (thesis tables 6.1 and 6.2): each has the thesis' name, its unit
// as the thesis gives it (mm, ms, rad, -) with the factor to SI, and an allowed range. A value
// that is unknown, of the wrong type or out of range is refused with a message naming the key
// and what is allowed; the target keeps its value. Used by the YAML loader and by live
// parameter changes over DDS.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace grid {

// A value as it arrives from YAML or from a parameter request.
using ParameterValue = std::variant<bool, std::int64_t, double, std::string>;

struct ParameterInfo {
  enum class Type { Switch, Integer, Number };
  std::string name;
  Type type = Type::Number;
  std::string unit;   // as in the thesis' tables: "mm", "ms", "rad", "[0;1]", "-"
  double toSi = 1.0;  // SI value = thesis value · toSi
  double min = 0.0;   // allowed range in the thesis' unit (inclusive)
  double max = 0.0;
  std::string description;
};

class ParameterTable {
 public:
  // A boolean switch of table 6.1/6.2 (e.g. "do-aging").
  void addSwitch(const std::string& name, bool* target, const std::string& description);
  // An integer within [min, max] (e.g. "number-of-particles").
  void addInteger(const std::string& name, int* target, int min, int max,
                  const std::string& description);
  // A number given in `unit`, stored in SI (`target` = value · toSi), within [min, max] in the
  // given unit (e.g. "max-age" in ms stored in seconds: toSi = 0.001).
  void addNumber(const std::string& name, double* target, const std::string& unit, double toSi,
                 double min, double max, const std::string& description);
  // Called after every accepted change (e.g. to rebuild caches).
  void onChange(std::function<void(const std::string&)> callback) {
    onChange_ = std::move(callback);
  }

  // The reason a value would be refused, or nothing when it is acceptable.
  std::optional<std::string> validate(const std::string& name, const ParameterValue& value) const;
  // Sets one parameter; returns the reason when it is refused (nothing changes then).
  std::optional<std::string> set(const std::string& name, const ParameterValue& value);
  // As set, from text ("true", "250", "0.3") as a command line gives it.
  std::optional<std::string> setFromString(const std::string& name, const std::string& text);

  bool contains(const std::string& name) const { return entries_.count(name) > 0; }
  const ParameterInfo* info(const std::string& name) const;
  // The current value in the thesis' unit, as text.
  std::optional<std::string> valueText(const std::string& name) const;
  std::vector<std::string> names() const;
  // "name: allowed range (unit)" for messages and --help.
  std::string describe(const std::string& name) const;

 private:
  struct Entry {
    ParameterInfo info;
    bool* switchTarget = nullptr;
    int* integerTarget = nullptr;
    double* numberTarget = nullptr;
  };
  void insert(Entry entry);

  std::map<std::string, Entry> entries_;
  std::function<void(const std::string&)> onChange_;
};

}  // namespace grid
