#include "grid/sector_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "grid/camera_sensor_model.hpp"

namespace grid {

SectorModelParameters SectorModelParameters::from(const MappingParameters& p) {
  return {.maxAge = p.maxAge, .maxDistance = p.maxObstacleDistance};
}

bool insideFieldOfView(const FieldOfView& fov, const Eigen::Vector2d& point) {
  // The corners go round the image (lower-left, lower-right, upper-right, upper-left), which on
  // the ground is one orientation or the other depending on the camera; inside means on the
  // same side of every edge.
  int positive = 0;
  int negative = 0;
  for (std::size_t i = 0; i < fov.corners.size(); ++i) {
    const Eigen::Vector2d& a = fov.corners[i];
    const Eigen::Vector2d& b = fov.corners[(i + 1) % fov.corners.size()];
    const Eigen::Vector2d e = b - a;
    const Eigen::Vector2d r = point - a;
    const double cross = e.x() * r.y() - e.y() * r.x();
    positive += cross > 0.0 ? 1 : 0;
    negative += cross < 0.0 ? 1 : 0;
  }
  return positive == 0 || negative == 0;
}

SectorModel::SectorModel(const SectorModelParameters& parameters)
    : params_(parameters),
      sectors_(static_cast<std::size_t>(std::max(parameters.sectorCount, 1))),
      scratch_(sectors_.size()) {}

double SectorModel::sectorWidth() const {
  return 2.0 * std::numbers::pi / static_cast<double>(sectors_.size());
}

int SectorModel::sectorOf(const Eigen::Vector2d& pointRobot) const {
  // Sector 0 starts at −π (behind the robot) and the sectors go counter-clockwise.
  const double angle = std::atan2(pointRobot.y(), pointRobot.x()) + std::numbers::pi;
  const int n = static_cast<int>(sectors_.size());
  return std::clamp(static_cast<int>(angle / sectorWidth()), 0, n - 1);
}

double SectorModel::sectorCentre(int index) const {
  return -std::numbers::pi + (index + 0.5) * sectorWidth();
}

void SectorModel::reset() {
  std::fill(sectors_.begin(), sectors_.end(), Sector{});
}

std::vector<Eigen::Vector2d> SectorModel::obstaclePoints() const {
  std::vector<Eigen::Vector2d> points;
  for (const Sector& s : sectors_) {
    if (s.occupied()) {
      points.push_back(s.point);
    }
  }
  return points;
}

std::vector<Eigen::Vector2d> SectorModel::obstacleCoordinates() const {
  std::vector<Eigen::Vector2d> points;
  for (std::size_t i = 0; i < sectors_.size(); ++i) {
    const Sector& s = sectors_[i];
    if (s.occupied()) {
      const double angle = sectorCentre(static_cast<int>(i));
      points.emplace_back(s.distance * std::cos(angle), s.distance * std::sin(angle));
    }
  }
  return points;
}

void SectorModel::update(const CameraFrame& frame, const Eigen::Isometry2d& odometry, double dt) {
  process(&frame, odometry, dt);
}

void SectorModel::update(const Eigen::Isometry2d& odometry, double dt) {
  process(nullptr, odometry, dt);
}

void SectorModel::process(const CameraFrame* frame, const Eigen::Isometry2d& odometry, double dt) {
  if (!std::isfinite(dt) || dt < 0.0 || !odometry.matrix().allFinite() ||
      (frame != nullptr && CameraSensorModel::validate(*frame) != nullptr)) {
    return;
  }
  // Phase 1: aging.
  const double step = params_.maxAge > 0.0 ? dt / params_.maxAge : 1.0;
  for (Sector& s : sectors_) {
    if (!s.occupied()) {
      continue;
    }
    const bool inView = frame != nullptr && insideFieldOfView(frame->fieldOfView, s.point);
    s.confidence -= inView ? params_.inViewAgingFactor * step : step;
    if (s.confidence <= 0.0) {
      s = Sector{};
    }
  }
  // Phase 2: odometry transform and re-sorting.
  std::fill(scratch_.begin(), scratch_.end(), Sector{});
  for (const Sector& s : sectors_) {
    if (!s.occupied()) {
      continue;
    }
    Sector moved = s;
    moved.point = odometry * s.point;
    moved.distance = moved.point.norm();
    Sector& target = scratch_[static_cast<std::size_t>(sectorOf(moved.point))];
    if (!target.occupied() || moved.distance < target.distance) {
      target = moved;
    }
  }
  sectors_.swap(scratch_);
  if (frame == nullptr) {
    return;
  }
  // Phase 3: new obstacle percepts; the nearest per sector of this frame replaces what the
  // sector held (newer information wins over older, 4.2).
  std::fill(scratch_.begin(), scratch_.end(), Sector{});
  for (const ScanlinePercept& p : frame->scanlines) {
    if (p.kind != PerceptClass::Obstacle) {
      continue;
    }
    const double distance = p.point.norm();
    if (distance > params_.maxDistance) {
      continue;
    }
    Sector& fresh = scratch_[static_cast<std::size_t>(sectorOf(p.point))];
    if (!fresh.occupied() || distance < fresh.distance) {
      fresh = Sector{distance, 1.0, p.point};
    }
  }
  for (std::size_t i = 0; i < sectors_.size(); ++i) {
    if (scratch_[i].occupied()) {
      sectors_[i] = scratch_[i];
    }
  }
}

}  // namespace grid
