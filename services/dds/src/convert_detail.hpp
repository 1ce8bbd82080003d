// What the conversions of the DDS edge share (convert.cpp, gaze_feed.cpp): the field checks
// behind every validate(), each naming the field it refuses and the reason key (convert.hpp) it
// is counted under, and the vector conversions.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>

#include "dds/convert.hpp"

namespace gridgaze::dds::detail {

inline Rejection reject(std::string_view why, std::string detail) {
  return {why, std::move(detail)};
}

// The first non-finite of the named values, if any.
inline Validation finite(std::initializer_list<std::pair<std::string_view, double>> values) {
  for (const auto& [name, value] : values) {
    if (!std::isfinite(value)) {
      return reject(reason::kNonFinite, std::string(name) + " is " + std::to_string(value));
    }
  }
  return std::nullopt;
}

inline Validation checkKey(std::uint16_t robot, std::string_view what) {
  if (robot == 0) {
    return reject(reason::kBadRobotId, std::string(what) + ": robot 0 is no robot");
  }
  return std::nullopt;
}

inline Validation checkTime(double time) {
  if (!std::isfinite(time)) {
    return reject(reason::kNonFinite, "source_time is " + std::to_string(time));
  }
  if (time < 0.0) {
    return reject(reason::kNegativeTime, "source_time is " + std::to_string(time));
  }
  return std::nullopt;
}

// The first checks of every robot's sample: who sent it, and when its data is from.
inline Validation checkSender(std::uint16_t robot, double time, std::string_view what) {
  if (auto bad = checkKey(robot, what)) {
    return bad;
  }
  return checkTime(time);
}

inline Validation checkUnitInterval(double value, std::string_view name) {
  if (!std::isfinite(value)) {
    return reject(reason::kNonFinite, std::string(name) + " is " + std::to_string(value));
  }
  if (value < 0.0 || value > 1.0) {
    return reject(reason::kReliabilityOutOfRange,
                  std::string(name) + " = " + std::to_string(value) + " is not in [0, 1]");
  }
  return std::nullopt;
}

// An n x n covariance (row-major): finite, symmetric, non-negative variances.
inline Validation checkCovariance(const double* c, int n, std::string_view name) {
  for (int i = 0; i < n * n; ++i) {
    if (!std::isfinite(c[i])) {
      return reject(reason::kNonFinite,
                    std::string(name) + "[" + std::to_string(i) + "] is " + std::to_string(c[i]));
    }
  }
  for (int i = 0; i < n; ++i) {
    if (c[i * n + i] < 0.0) {
      return reject(reason::kBadCovariance, std::string(name) + " has a negative variance");
    }
    for (int j = i + 1; j < n; ++j) {
      const double a = c[i * n + j];
      const double b = c[j * n + i];
      if (std::abs(a - b) > 1e-9 * std::max({1.0, std::abs(a), std::abs(b)})) {
        return reject(reason::kBadCovariance, std::string(name) + " is not symmetric");
      }
    }
  }
  return std::nullopt;
}

inline Validation checkVector(const gridgaze_Vector2& v, std::string_view name) {
  return finite({{std::string(name) + ".x", v.x}, {std::string(name) + ".y", v.y}});
}

inline Validation checkPose(const gridgaze_Pose2& p, std::string_view name) {
  const std::string n(name);
  return finite({{n + ".x", p.x}, {n + ".y", p.y}, {n + ".theta", p.theta}});
}

template <std::size_t N>
Validation checkName(const char (&member)[N], std::string_view name, bool mayBeEmpty = false) {
  const std::size_t length = strnlen(member, N);
  if (length == N) {
    return reject(reason::kBadString, std::string(name) + " is not terminated");
  }
  if (length == 0 && !mayBeEmpty) {
    return reject(reason::kBadString, std::string(name) + " is empty");
  }
  return std::nullopt;
}

inline Validation checkHead(const gridgaze_HeadState& h) {
  if (auto bad = finite({{"head.pan", h.pan},
                         {"head.tilt", h.tilt},
                         {"head.pan_std_dev", h.pan_std_dev},
                         {"head.tilt_std_dev", h.tilt_std_dev},
                         {"head.pan_velocity", h.pan_velocity},
                         {"head.tilt_velocity", h.tilt_velocity}})) {
    return bad;
  }
  if (h.pan_std_dev < 0.0 || h.tilt_std_dev < 0.0) {
    return reject(reason::kOutOfRange, "a head angle standard deviation is negative");
  }
  return std::nullopt;
}

inline gridgaze_Vector2 toVector(const Eigen::Vector2d& v) {
  return {v.x(), v.y()};
}
inline Eigen::Vector2d fromVector(const gridgaze_Vector2& v) {
  return {v.x, v.y};
}

}  // namespace gridgaze::dds::detail
