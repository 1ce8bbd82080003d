#include "grid/parameter_table.hpp"

#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace grid {
namespace {

std::string formatNumber(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace

void ParameterTable::insert(Entry entry) {
  const std::string name = entry.info.name;
  if (!entries_.emplace(name, std::move(entry)).second) {
    throw std::logic_error("parameter declared twice: " + name);
  }
}

void ParameterTable::addSwitch(const std::string& name, bool* target,
                               const std::string& description) {
  Entry e;
  e.info = {name, ParameterInfo::Type::Switch, "-", 1.0, 0.0, 1.0, description};
  e.switchTarget = target;
  insert(std::move(e));
}

void ParameterTable::addInteger(const std::string& name, int* target, int min, int max,
                                const std::string& description) {
  Entry e;
  e.info = {name,       ParameterInfo::Type::Integer, "-",
            1.0,        static_cast<double>(min),     static_cast<double>(max),
            description};
  e.integerTarget = target;
  insert(std::move(e));
}

void ParameterTable::addNumber(const std::string& name, double* target, const std::string& unit,
                               double toSi, double min, double max,
                               const std::string& description) {
  Entry e;
  e.info = {name, ParameterInfo::Type::Number, unit, toSi, min, max, description};
  e.numberTarget = target;
  insert(std::move(e));
}

const ParameterInfo* ParameterTable::info(const std::string& name) const {
  const auto it = entries_.find(name);
  return it == entries_.end() ? nullptr : &it->second.info;
}

std::vector<std::string> ParameterTable::names() const {
  std::vector<std::string> all;
  for (const auto& [name, entry] : entries_) {
    all.push_back(name);
  }
  return all;
}

std::string ParameterTable::describe(const std::string& name) const {
  const ParameterInfo* i = info(name);
  if (i == nullptr) {
    return name + ": unknown";
  }
  switch (i->type) {
    case ParameterInfo::Type::Switch:
      return name + ": true or false";
    case ParameterInfo::Type::Integer:
      return name + ": an integer in [" + formatNumber(i->min) + ", " + formatNumber(i->max) + "]";
    case ParameterInfo::Type::Number:
      return name + ": a number in [" + formatNumber(i->min) + ", " + formatNumber(i->max) + "] " +
             i->unit;
  }
  return name;
}

std::optional<std::string> ParameterTable::valueText(const std::string& name) const {
  const auto it = entries_.find(name);
  if (it == entries_.end()) {
    return std::nullopt;
  }
  const Entry& e = it->second;
  switch (e.info.type) {
    case ParameterInfo::Type::Switch:
      return *e.switchTarget ? std::string("true") : std::string("false");
    case ParameterInfo::Type::Integer:
      return std::to_string(*e.integerTarget);
    case ParameterInfo::Type::Number:
      return formatNumber(*e.numberTarget / e.info.toSi);
  }
  return std::nullopt;
}

std::optional<std::string> ParameterTable::validate(const std::string& name,
                                                    const ParameterValue& value) const {
  const auto it = entries_.find(name);
  if (it == entries_.end()) {
    return "unknown parameter '" + name + "'";
  }
  const ParameterInfo& i = it->second.info;
  const std::string wrongType = "wrong type for '" + name + "': expected " + describe(name);
  switch (i.type) {
    case ParameterInfo::Type::Switch:
      if (!std::holds_alternative<bool>(value)) {
        return wrongType;
      }
      return std::nullopt;
    case ParameterInfo::Type::Integer: {
      const std::int64_t* n = std::get_if<std::int64_t>(&value);
      if (n == nullptr) {
        return wrongType;
      }
      if (static_cast<double>(*n) < i.min || static_cast<double>(*n) > i.max) {
        return "out of range for '" + name + "': " + std::to_string(*n) + "; allowed " +
               describe(name);
      }
      return std::nullopt;
    }
    case ParameterInfo::Type::Number: {
      double v = 0.0;
      if (const double* d = std::get_if<double>(&value)) {
        v = *d;
      } else if (const std::int64_t* n = std::get_if<std::int64_t>(&value)) {
        v = static_cast<double>(*n);
      } else {
        return wrongType;
      }
      if (!std::isfinite(v) || v < i.min || v > i.max) {
        return "out of range for '" + name + "': " + formatNumber(v) + "; allowed " +
               describe(name);
      }
      return std::nullopt;
    }
  }
  return wrongType;
}

std::optional<std::string> ParameterTable::set(const std::string& name,
                                               const ParameterValue& value) {
  if (std::optional<std::string> error = validate(name, value)) {
    return error;
  }
  Entry& e = entries_.at(name);
  switch (e.info.type) {
    case ParameterInfo::Type::Switch:
      *e.switchTarget = std::get<bool>(value);
      break;
    case ParameterInfo::Type::Integer:
      *e.integerTarget = static_cast<int>(std::get<std::int64_t>(value));
      break;
    case ParameterInfo::Type::Number: {
      const double* d = std::get_if<double>(&value);
      const double v = d != nullptr ? *d : static_cast<double>(std::get<std::int64_t>(value));
      *e.numberTarget = v * e.info.toSi;
      break;
    }
  }
  if (onChange_) {
    onChange_(name);
  }
  return std::nullopt;
}

std::optional<std::string> ParameterTable::setFromString(const std::string& name,
                                                         const std::string& text) {
  const ParameterInfo* i = info(name);
  if (i == nullptr) {
    return "unknown parameter '" + name + "'";
  }
  switch (i->type) {
    case ParameterInfo::Type::Switch:
      if (text == "true" || text == "on" || text == "1") {
        return set(name, true);
      }
      if (text == "false" || text == "off" || text == "0") {
        return set(name, false);
      }
      return "wrong type for '" + name + "': '" + text + "', expected " + describe(name);
    case ParameterInfo::Type::Integer: {
      std::int64_t n = 0;
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
      if (ec != std::errc() || end != text.data() + text.size()) {
        return "wrong type for '" + name + "': '" + text + "', expected " + describe(name);
      }
      return set(name, n);
    }
    case ParameterInfo::Type::Number: {
      std::size_t used = 0;
      double v = 0.0;
      try {
        v = std::stod(text, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != text.size()) {
        return "wrong type for '" + name + "': '" + text + "', expected " + describe(name);
      }
      return set(name, v);
    }
  }
  return "unknown parameter '" + name + "'";
}

}  // namespace grid
