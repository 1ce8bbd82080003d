// The evaluation report (issue 8): every number under a stable name with its unit, a one-sentence
// definition, its values over seeds and, where the thesis has one, the thesis' value; targets
// read against them; written as report.json (a small writer of our own) and report.md.
#pragma once

#include <initializer_list>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "eval/stats.hpp"

namespace eval {

struct Metric {
  std::string key;         // stable name, dot separated: "coverage.exp1.active.field_observed"
  std::string unit;        // "%", "mm", "ms", "cells", "B/s", "bit", "" (a share or a count)
  std::string definition;  // one sentence, so that a reader can check it
  std::optional<double> thesis;  // the thesis' value for the same measure
  std::vector<double> values;    // one per seed (or per run)

  Summary summary() const { return summarize(values); }
};

// A target of the issue read against a metric's mean.
struct Target {
  std::string name;     // what the issue asks, in words
  std::string metric;   // key of the metric
  bool atLeast = true;  // value >= bound (else value <= bound)
  double bound = 0.0;
  double value = 0.0;
  bool met = false;
};

class Report {
 public:
  // Declares a metric (once; a second call with the same key returns the first).
  Metric& define(const std::string& key, const std::string& unit, const std::string& definition,
                 std::optional<double> thesis = std::nullopt);
  // Appends a value; the metric must be defined.
  void record(const std::string& key, double value);
  const Metric* find(const std::string& key) const;
  // The mean of a metric (0 when unknown or empty).
  double mean(const std::string& key) const;
  const std::vector<Metric>& metrics() const { return metrics_; }

  // Reads a target against a metric's mean and keeps it.
  const Target& target(const std::string& name, const std::string& metric, bool atLeast,
                       double bound);
  const std::vector<Target>& targets() const { return targets_; }

  // Settings of the run (seeds, durations, quick), written into the JSON's "run" object.
  void setting(const std::string& key, const std::string& value);
  void setting(const std::string& key, double value);

  void writeJson(std::ostream& out) const;

 private:
  std::vector<Metric> metrics_;
  std::vector<Target> targets_;
  std::vector<std::pair<std::string, std::string>> settings_;  // value as JSON text
};

// One metric of a list an experiment declares together (key relative to the list's prefix).
struct MetricSpec {
  std::string key;
  std::string unit;
  std::string definition;
  std::optional<double> thesis = std::nullopt;
};

// Declares each metric of `specs` as `prefix` + key, in the list's order (the order of
// report.json and of report.md's definitions).
void defineMetrics(Report& report, const std::string& prefix,
                   std::initializer_list<MetricSpec> specs);

// Records one value of each metric `prefix` + key of `values`.
void recordMetrics(Report& report, const std::string& prefix,
                   std::initializer_list<std::pair<std::string_view, double>> values);

// JSON text of a string and of a number (17 significant digits; null when not finite).
std::string jsonString(const std::string& s);
std::string jsonNumber(double v);

}  // namespace eval
