// Line plots for the report's figures (thesis figure 7.1: runtime over time; figure 7.5: head
// trajectories), drawn with OpenCV: axes with round ticks, one polyline per series, a legend.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace eval {

struct Series {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;
  cv::Scalar colour{0, 0, 0};  // BGR
};

struct PlotOptions {
  std::string title;
  std::string xLabel;
  std::string yLabel;
  int width = 900;
  int height = 420;
  // Axis ranges; unset: the data's (the y axis from 0 when all values are positive).
  std::optional<double> xMin, xMax, yMin, yMax;
};

cv::Mat linePlot(std::span<const Series> series, const PlotOptions& options);

}  // namespace eval
