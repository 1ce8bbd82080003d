// Small statistics of the evaluation (thesis chapter 7): the spread of recorded errors (7.3's
// σ) and the summary of one metric over seeds or frames (min, max, mean, standard deviation).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

namespace eval {

// Running sums of recorded errors.
struct Spread {
  int n = 0;
  double sum = 0.0;
  double sumSquares = 0.0;
  void add(double e) {
    ++n;
    sum += e;
    sumSquares += e * e;
  }
  double mean() const { return n > 0 ? sum / n : 0.0; }
  // Standard deviation about the mean: the statistic "standard deviation σ" names.
  double sigma() const {
    return n > 1 ? std::sqrt(std::max(0.0, sumSquares / n - mean() * mean())) : 0.0;
  }
  // Deviation about the truth (error 0): what 7.3's σ of "errors ... computed as the distance to
  // the real obstacle position" also reads as; it includes a bias such as the sector model's (its
  // representative sits in the sector's centre direction).
  double rms() const { return n > 0 ? std::sqrt(sumSquares / n) : 0.0; }
};

// min, max, mean and (population) standard deviation of a sample.
struct Summary {
  int n = 0;
  double min = 0.0;
  double max = 0.0;
  double mean = 0.0;
  double sd = 0.0;
};

inline Summary summarize(std::span<const double> values) {
  Summary s;
  if (values.empty()) {
    return s;
  }
  s.n = static_cast<int>(values.size());
  s.min = std::numeric_limits<double>::infinity();
  s.max = -std::numeric_limits<double>::infinity();
  double sum = 0.0;
  for (const double v : values) {
    s.min = std::min(s.min, v);
    s.max = std::max(s.max, v);
    sum += v;
  }
  s.mean = sum / s.n;
  double squares = 0.0;
  for (const double v : values) {
    squares += (v - s.mean) * (v - s.mean);
  }
  s.sd = s.n > 1 ? std::sqrt(squares / s.n) : 0.0;
  return s;
}

}  // namespace eval
