#include "world/obstacle_perceptor.hpp"

#include <algorithm>
#include <cmath>

namespace world {

ObstaclePerceptor::ObstaclePerceptor(const grid::CameraModel& camera,
                                     const ObstaclePerceptorParameters& parameters)
    : camera_(camera),
      params_(parameters),
      tanHalfVertical_(std::tan(0.5 * camera.parameters().verticalOpeningAngle)) {}

double ObstaclePerceptor::scanlineU(int index) const {
  const int n = std::max(params_.scanlineCount, 1);
  return -1.0 + (2.0 * index + 1.0) / n;
}

void ObstaclePerceptor::perceive(const grid::PanTilt& trueHead, const grid::PanTilt& measuredHead,
                                 const OcclusionScene& scene, Random& rng,
                                 std::vector<grid::ScanlinePercept>& percepts,
                                 std::vector<ScanlineTruth>* truth) const {
  percepts.clear();
  if (truth != nullptr) {
    truth->clear();
  }
  const double maxDistance = camera_.parameters().maxDistance;
  const double cameraHeight = camera_.parameters().height;
  for (int i = 0; i < params_.scanlineCount; ++i) {
    const double u = scanlineU(i);
    grid::ScanlinePercept percept;
    ScanlineTruth known;
    percept.start = camera_.groundPointClipped(measuredHead, u, -1.0);

    // The scanline's ground line under the true head angles: from the image's lower edge S
    // towards the upper edge, cut at the maximum distance.
    const std::optional<Eigen::Vector2d> bottom = camera_.groundIntersection(trueHead, u, -1.0);
    if (!bottom || bottom->norm() >= maxDistance) {
      // No ground within reach in this column: nothing to report but an empty free beam.
      percept.kind = grid::PerceptClass::Free;
      percept.point = percept.start;
      percepts.push_back(percept);
      if (truth != nullptr) {
        truth->push_back(known);
      }
      continue;
    }
    const Eigen::Vector2d s0 = *bottom;
    Eigen::Vector2d direction;
    double length = 0.0;
    bool topOnGround = false;
    const std::optional<Eigen::Vector2d> top = camera_.groundIntersection(trueHead, u, 1.0);
    if (top && top->norm() <= maxDistance && (*top - s0).norm() > 1e-9) {
      direction = (*top - s0).normalized();
      length = (*top - s0).norm();
      topOnGround = true;
    } else {
      // The column's rays span a plane through the camera; its ground line runs towards the
      // horizon ray of that plane, the mix of the lower and upper edge rays with zero height.
      const Eigen::Vector3d r1 = camera_.rayDirection(trueHead, u, -1.0);
      const Eigen::Vector3d r2 = camera_.rayDirection(trueHead, u, 1.0);
      const double lambda = r1.z() / (r1.z() - r2.z());
      const Eigen::Vector3d horizon = r1 + lambda * (r2 - r1);
      direction = Eigen::Vector2d(horizon.x(), horizon.y()).normalized();
      const double b = s0.dot(direction);
      length = -b + std::sqrt(b * b - s0.squaredNorm() + maxDistance * maxDistance);
    }

    const ShadowHit hit = scene.firstHit(s0, direction, length);
    if (hit.kind == ShadowHit::Kind::Inside) {
      const Occluder& o = scene.occluders()[static_cast<std::size_t>(hit.occluder)];
      percept.kind = grid::PerceptClass::Partial;
      percept.point = percept.start;
      known.object = o.object;
      known.groundPoint = s0;
    } else if (hit.kind == ShadowHit::Kind::Entry) {
      const Occluder& o = scene.occluders()[static_cast<std::size_t>(hit.occluder)];
      const Eigen::Vector2d g = s0 + hit.s * direction;
      known.object = o.object;
      known.groundPoint = g;
      known.onBase = o.footprint.contact(g).distance <= 1e-6;
      double z = 0.0;
      if (params_.outlierRate > 0.0 && rng.bernoulli(params_.outlierRate)) {
        known.outlier = true;
        z = rng.uniform(params_.outlierMinHeight, params_.outlierMaxHeight) *
            std::min(o.height, cameraHeight);
      }
      const std::optional<Eigen::Vector2d> pixel =
          camera_.projectToImage(trueHead, Eigen::Vector3d(g.x(), g.y(), z));
      double v = pixel ? pixel->y() : -1.0;
      // dv/dθ = (1 + (v·tan(φ/2))²) / tan(φ/2) turns the angular jitter into image units.
      const double slope = (1.0 + v * v * tanHalfVertical_ * tanHalfVertical_) / tanHalfVertical_;
      v = std::clamp(v + slope * rng.normal(params_.basePointStdDev), -1.0, 1.0);
      percept.kind = grid::PerceptClass::Obstacle;
      percept.point = camera_.groundPointClipped(measuredHead, u, v);
    } else {
      percept.kind = grid::PerceptClass::Free;
      if (topOnGround) {
        percept.point = camera_.groundPointClipped(measuredHead, u, 1.0);
        known.groundPoint = *top;
      } else {
        const Eigen::Vector2d end = s0 + length * direction;
        const std::optional<Eigen::Vector2d> pixel =
            camera_.projectToImage(trueHead, Eigen::Vector3d(end.x(), end.y(), 0.0));
        percept.point = camera_.groundPointClipped(measuredHead, u, pixel ? pixel->y() : 1.0);
        known.groundPoint = end;
      }
    }
    percepts.push_back(percept);
    if (truth != nullptr) {
      truth->push_back(known);
    }
  }
}

}  // namespace world
