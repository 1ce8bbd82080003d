#include "eval/report.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace eval {

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (ch) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (c < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
          out += buffer;
        } else {
          out += ch;  // UTF-8 passes through unchanged
        }
    }
  }
  return out + "\"";
}

std::string jsonNumber(double v) {
  if (!std::isfinite(v)) {
    return "null";
  }
  if (v == std::floor(v) && std::abs(v) < 1e15) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.0f", v);
    return buffer;
  }
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

Metric& Report::define(const std::string& key, const std::string& unit,
                       const std::string& definition, std::optional<double> thesis) {
  for (Metric& m : metrics_) {
    if (m.key == key) {
      return m;
    }
  }
  metrics_.push_back(Metric{key, unit, definition, thesis, {}});
  return metrics_.back();
}

void Report::record(const std::string& key, double value) {
  for (Metric& m : metrics_) {
    if (m.key == key) {
      m.values.push_back(value);
      return;
    }
  }
  throw std::logic_error("metric not defined: " + key);
}

const Metric* Report::find(const std::string& key) const {
  for (const Metric& m : metrics_) {
    if (m.key == key) {
      return &m;
    }
  }
  return nullptr;
}

double Report::mean(const std::string& key) const {
  const Metric* m = find(key);
  return m != nullptr ? m->summary().mean : 0.0;
}

const Target& Report::target(const std::string& name, const std::string& metric, bool atLeast,
                             double bound) {
  Target t{name, metric, atLeast, bound, mean(metric), false};
  t.met = find(metric) != nullptr && (atLeast ? t.value >= bound : t.value <= bound);
  targets_.push_back(t);
  return targets_.back();
}

void defineMetrics(Report& report, const std::string& prefix,
                   std::initializer_list<MetricSpec> specs) {
  for (const MetricSpec& spec : specs) {
    report.define(prefix + spec.key, spec.unit, spec.definition, spec.thesis);
  }
}

void recordMetrics(Report& report, const std::string& prefix,
                   std::initializer_list<std::pair<std::string_view, double>> values) {
  for (const auto& [key, value] : values) {
    report.record(prefix + std::string(key), value);
  }
}

void Report::setting(const std::string& key, const std::string& value) {
  settings_.emplace_back(key, jsonString(value));
}

void Report::setting(const std::string& key, double value) {
  settings_.emplace_back(key, jsonNumber(value));
}

void Report::writeJson(std::ostream& out) const {
  out << "{\n  \"schema\": \"gridgaze-eval/1\",\n  \"run\": {";
  for (std::size_t i = 0; i < settings_.size(); ++i) {
    out << (i == 0 ? "\n" : ",\n") << "    " << jsonString(settings_[i].first) << ": "
        << settings_[i].second;
  }
  out << "\n  },\n  \"metrics\": {";
  for (std::size_t i = 0; i < metrics_.size(); ++i) {
    const Metric& m = metrics_[i];
    const Summary s = m.summary();
    out << (i == 0 ? "\n" : ",\n") << "    " << jsonString(m.key)
        << ": {\"unit\": " << jsonString(m.unit) << ", \"mean\": " << jsonNumber(s.mean)
        << ", \"sd\": " << jsonNumber(s.sd) << ", \"min\": " << jsonNumber(s.min)
        << ", \"max\": " << jsonNumber(s.max) << ", \"n\": " << s.n << ", \"values\": [";
    for (std::size_t k = 0; k < m.values.size(); ++k) {
      out << (k == 0 ? "" : ", ") << jsonNumber(m.values[k]);
    }
    out << "], \"thesis\": " << (m.thesis ? jsonNumber(*m.thesis) : std::string("null"))
        << ", \"definition\": " << jsonString(m.definition) << "}";
  }
  out << "\n  },\n  \"targets\": [";
  for (std::size_t i = 0; i < targets_.size(); ++i) {
    const Target& t = targets_[i];
    out << (i == 0 ? "\n" : ",\n") << "    {\"name\": " << jsonString(t.name)
        << ", \"metric\": " << jsonString(t.metric)
        << ", \"comparison\": " << jsonString(t.atLeast ? ">=" : "<=")
        << ", \"bound\": " << jsonNumber(t.bound) << ", \"value\": " << jsonNumber(t.value)
        << ", \"met\": " << (t.met ? "true" : "false") << "}";
  }
  out << "\n  ]\n}\n";
}

}  // namespace eval
