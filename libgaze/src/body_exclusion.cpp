#include "gaze/body_exclusion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace gaze {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Ground distance at which lookAt yields this tilt (tilt = atan2(h, d), d ≥ 1e-6 in lookAt).
double distanceForTilt(double tilt, double height) {
  if (tilt <= 0.0) {
    return kInf;
  }
  if (tilt >= 0.5 * std::numbers::pi) {
    return 0.0;
  }
  return height / std::tan(tilt);
}

}  // namespace

BodyExclusion::BodyExclusion(std::vector<BodyRegion> regions, const grid::CameraParameters& camera)
    : regions_(std::move(regions)), camera_(camera) {
  for (const BodyRegion& r : regions_) {
    // lookAt clamps to the neck limits, so the box is first cut to what the neck can reach;
    // a box side at a limit then covers every ground point beyond it.
    const double minPan = std::max(r.minPan, camera.minPan);
    const double maxPan = std::min(r.maxPan, camera.maxPan);
    const double minTilt = std::max(r.minTilt, camera.minTilt);
    const double maxTilt = std::min(r.maxTilt, camera.maxTilt);
    if (minPan > maxPan || minTilt > maxTilt) {
      continue;
    }
    GroundRegion g{};
    g.minBearing = static_cast<float>(minPan <= camera.minPan ? -std::numbers::pi : minPan);
    g.maxBearing = static_cast<float>(maxPan >= camera.maxPan ? std::numbers::pi : maxPan);
    // Larger tilt means a nearer point: maxTilt gives the near bound, minTilt the far one.
    const double nearest =
        maxTilt >= camera.maxTilt ? 0.0 : distanceForTilt(maxTilt, camera.height);
    const double farthest =
        minTilt <= camera.minTilt ? kInf : distanceForTilt(minTilt, camera.height);
    g.minDistance = static_cast<float>(nearest);
    g.maxDistance = static_cast<float>(std::min(farthest, 1e30));
    ground_.push_back(g);
  }
}

BodyExclusion BodyExclusion::shoulders(double minPan, double minTilt,
                                       const grid::CameraParameters& camera) {
  return BodyExclusion(
      {{"left-shoulder", minPan, std::numbers::pi, minTilt, 0.5 * std::numbers::pi},
       {"right-shoulder", -std::numbers::pi, -minPan, minTilt, 0.5 * std::numbers::pi}},
      camera);
}

bool BodyExclusion::excludes(const grid::PanTilt& head) const {
  return std::any_of(regions_.begin(), regions_.end(), [&](const BodyRegion& r) {
    return head.pan >= r.minPan && head.pan <= r.maxPan && head.tilt >= r.minTilt &&
           head.tilt <= r.maxTilt;
  });
}

}  // namespace gaze
