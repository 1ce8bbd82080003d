#include "world/detection_errors.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace world {

CameraState CameraState::draw(const CameraParameters& parameters, Random& rng) {
  CameraState s;
  s.mounting =
      Eigen::Vector3d(rng.normal(parameters.mountingStdDev), rng.normal(parameters.mountingStdDev),
                      rng.normal(parameters.mountingStdDev));
  s.gaitPhase = rng.uniform();
  return s;
}

Sway gaitSway(const CameraParameters& p, const CameraState& state, bool walking,
              double turnFraction, double now) {
  Sway sway;
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  if (walking) {
    const double gain = 1.0 + p.turnSwayGain * std::clamp(turnFraction, 0.0, 1.0);
    sway.roll = gain * p.swayRollAmplitude * std::sin(kTwoPi * state.gaitPhase);
    sway.pitch = gain * p.swayPitchAmplitude * std::sin(2.0 * kTwoPi * state.gaitPhase);
  }
  const double sinceKick = now - state.kickStart;
  if (p.kickDuration > 0.0 && sinceKick >= 0.0 && sinceKick <= p.kickDuration) {
    sway.pitch += p.kickSwayPitch * std::sin(std::numbers::pi * sinceKick / p.kickDuration);
  }
  return sway;
}

double missProbability(const CameraParameters& p, double distance, bool partlyHidden) {
  const double f = p.maxDistance > 0.0 ? std::clamp(distance / p.maxDistance, 0.0, 1.0) : 0.0;
  const double rate = p.missRateNear + (p.missRateFar - p.missRateNear) * f +
                      (partlyHidden ? p.missRateHidden : 0.0);
  return std::clamp(rate, 0.0, 1.0);
}

double blurExcess(const CameraParameters& p, double panSpeed) {
  return std::max(std::abs(panSpeed) - p.blurSpeedThreshold, 0.0);
}

std::optional<double> discEntry(const Eigen::Vector2d& start, const Eigen::Vector2d& direction,
                                double length, const Eigen::Vector2d& centre, double radius) {
  // |start + s·d − c|² = r²: s² + 2 b s + (|start − c|² − r²) = 0 with b = d·(start − c).
  const Eigen::Vector2d rel = start - centre;
  const double b = direction.dot(rel);
  const double c = rel.squaredNorm() - radius * radius;
  if (c <= 0.0) {
    return 0.0;  // starts inside
  }
  const double disc = b * b - c;
  if (disc < 0.0) {
    return std::nullopt;
  }
  const double s = -b - std::sqrt(disc);
  if (s < 0.0 || s > length) {
    return std::nullopt;
  }
  return s;
}

}  // namespace world
