#include "eval/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace eval {

namespace {

// A tick step of 1, 2 or 5 times a power of ten giving about five ticks over `range`.
double tickStep(double range) {
  if (!(range > 0.0)) {
    return 1.0;
  }
  const double raw = range / 5.0;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0}) {
    if (m * power >= raw) {
      return m * power;
    }
  }
  return 10.0 * power;
}

std::string label(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", std::abs(v) < 1e-12 ? 0.0 : v);
  return buffer;
}

}  // namespace

cv::Mat linePlot(std::span<const Series> series, const PlotOptions& options) {
  cv::Mat image(options.height, options.width, CV_8UC3, cv::Scalar(255, 255, 255));
  double x0 = std::numeric_limits<double>::infinity();
  double x1 = -x0;
  double y0 = x0;
  double y1 = -x0;
  for (const Series& s : series) {
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]);
      y1 = std::max(y1, s.y[i]);
    }
  }
  if (!std::isfinite(x0)) {
    x0 = 0.0;
    x1 = 1.0;
    y0 = 0.0;
    y1 = 1.0;
  }
  if (y0 > 0.0) {
    y0 = 0.0;
  }
  x0 = options.xMin.value_or(x0);
  x1 = options.xMax.value_or(x1);
  y0 = options.yMin.value_or(y0);
  y1 = options.yMax.value_or(y1);
  if (x1 <= x0) {
    x1 = x0 + 1.0;
  }
  if (y1 <= y0) {
    y1 = y0 + 1.0;
  }
  const int left = 70;
  const int right = 20;
  const int top = 40;
  const int bottom = 50;
  const int w = options.width - left - right;
  const int h = options.height - top - bottom;
  const auto px = [&](double x) {
    return left + static_cast<int>(std::lround((x - x0) / (x1 - x0) * w));
  };
  const auto py = [&](double y) {
    return top + h - static_cast<int>(std::lround((y - y0) / (y1 - y0) * h));
  };
  const cv::Scalar grey(200, 200, 200);
  const cv::Scalar black(0, 0, 0);
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  const double xStep = tickStep(x1 - x0);
  for (double t = std::ceil(x0 / xStep) * xStep; t <= x1 + 1e-9; t += xStep) {
    cv::line(image, {px(t), top}, {px(t), top + h}, grey, 1);
    cv::putText(image, label(t), {px(t) - 12, top + h + 18}, font, 0.45, black, 1, cv::LINE_AA);
  }
  const double yStep = tickStep(y1 - y0);
  for (double t = std::ceil(y0 / yStep) * yStep; t <= y1 + 1e-9; t += yStep) {
    cv::line(image, {left, py(t)}, {left + w, py(t)}, grey, 1);
    cv::putText(image, label(t), {5, py(t) + 5}, font, 0.45, black, 1, cv::LINE_AA);
  }
  cv::rectangle(image, {left, top}, {left + w, top + h}, black, 1);
  cv::putText(image, options.title, {left, 25}, font, 0.6, black, 1, cv::LINE_AA);
  cv::putText(image, options.xLabel, {left + w / 2 - 40, options.height - 12}, font, 0.5, black, 1,
              cv::LINE_AA);
  cv::putText(image, options.yLabel, {5, top - 8}, font, 0.45, black, 1, cv::LINE_AA);
  int legend = 0;
  for (const Series& s : series) {
    std::vector<cv::Point> points;
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      points.emplace_back(px(s.x[i]), py(std::clamp(s.y[i], y0, y1)));
    }
    if (points.size() > 1) {
      cv::polylines(image, points, false, s.colour, 1, cv::LINE_AA);
    }
    if (series.size() > 1) {  // one series is named by the title
      const cv::Point at(left + w - 260, top + 18 + 18 * legend++);
      cv::line(image, at, at + cv::Point(25, 0), s.colour, 2);
      cv::putText(image, s.label, at + cv::Point(32, 5), font, 0.45, black, 1, cv::LINE_AA);
    }
  }
  return image;
}

}  // namespace eval
