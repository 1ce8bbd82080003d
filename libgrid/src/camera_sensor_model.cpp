#include "grid/camera_sensor_model.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "grid/bresenham.hpp"
#include "grid/drawing_beam.hpp"
#include "grid/drawing_gaussian.hpp"

namespace grid {
namespace {

// A merge into the evidence scratch map: keeps the largest weight a cell receives from any of
// this frame's Gaussians and records each cell once, so that the scratch can be applied and
// cleared without walking the whole map.
struct MergeMaxRecording {
  std::vector<std::uint32_t>* touched;
  const WrapperCell<float>* base;
  float minimum;  // min-occupied-count: fainter evidence is dropped

  static float scale(float value, float scaling) { return scaleTowardsZero(value, scaling); }
  void operator()(WrapperCell<float>& to, float value) const {
    if (!(value > 0.0F) || value < minimum) {
      return;
    }
    if (to.getValue() <= 0.0F) {
      touched->push_back(static_cast<std::uint32_t>(&to - base));
      to.setValue(value);
    } else if (value > to.getValue()) {
      to.setValue(value);
    }
  }
};

bool finite(const Eigen::Vector2d& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y());
}

}  // namespace

CameraSensorModelParameters CameraSensorModelParameters::from(const MappingParameters& p) {
  return {.filterMaxObstacleWithinDistance = p.filterMaxObstacleWithinDistance,
          .maxBeamLength = p.maxBeamLength,
          .maxObstacleDistance = p.maxObstacleDistance,
          .maxTrustedDistance = p.maxTrustedDistance,
          .freeCount = static_cast<float>(p.freeCount),
          .occupiedCount = static_cast<float>(p.occupiedCount),
          .gaussianQuantile = p.gaussianQuantile,
          .minStdDev = p.minStdDev,
          .referenceStdDev = p.referenceStdDev,
          .freeBeamLateralScaling = p.freeBeamLateralScaling,
          .minOccupiedCount = static_cast<float>(p.minOccupiedCount)};
}

const char* toString(PerceptUse use) {
  switch (use) {
    case PerceptUse::Obstacle:
      return "obstacle";
    case PerceptUse::Free:
      return "free";
    case PerceptUse::Outlier:
      return "outlier";
    case PerceptUse::Partial:
      return "partial";
    case PerceptUse::TooFar:
      return "too-far";
    case PerceptUse::Hidden:
      return "hidden";
    case PerceptUse::Uncertain:
      return "uncertain";
  }
  return "unknown";
}

SensorUpdateStats& SensorUpdateStats::operator+=(const SensorUpdateStats& o) {
  obstaclePercepts += o.obstaclePercepts;
  freePercepts += o.freePercepts;
  outliersFiltered += o.outliersFiltered;
  partialPercepts += o.partialPercepts;
  tooFar += o.tooFar;
  hidden += o.hidden;
  uncertain += o.uncertain;
  beamsDrawn += o.beamsDrawn;
  beamsShaded += o.beamsShaded;
  cellsOccupied += o.cellsOccupied;
  cellsFree += o.cellsFree;
  return *this;
}

bool clipBeamToRange(const Eigen::Vector2d& start, Eigen::Vector2d& end, double range) {
  if (!(start.norm() < range)) {
    return false;
  }
  if (end.norm() <= range) {
    return true;
  }
  // |s + t·d| = range for t in (0, 1): t² d·d + 2t s·d + s·s − range² = 0, the positive root
  // (s lies inside, so the constant term is negative and exactly one root is positive).
  const Eigen::Vector2d d = end - start;
  const double a = d.squaredNorm();
  const double b = 2.0 * start.dot(d);
  const double c = start.squaredNorm() - range * range;
  const double t = (-b + std::sqrt(b * b - 4.0 * a * c)) / (2.0 * a);
  end = start + std::clamp(t, 0.0, 1.0) * d;
  return true;
}

CameraSensorModel::CameraSensorModel(const CameraModel& camera,
                                     const CameraSensorModelParameters& parameters)
    : camera_(camera), params_(parameters) {}

const char* CameraSensorModel::validate(const CameraFrame& frame) {
  if (!std::isfinite(frame.time)) {
    return "camera frame time is not finite";
  }
  const HeadState& h = frame.head;
  if (!std::isfinite(h.pan) || !std::isfinite(h.tilt) || !std::isfinite(h.panVelocity) ||
      !std::isfinite(h.tiltVelocity)) {
    return "head angles or speeds are not finite";
  }
  if (!(h.panStdDev >= 0.0) || !(h.tiltStdDev >= 0.0) || !std::isfinite(h.panStdDev) ||
      !std::isfinite(h.tiltStdDev)) {
    return "head angle deviations must be finite and not negative";
  }
  for (const Eigen::Vector2d& corner : frame.fieldOfView.corners) {
    if (!finite(corner)) {
      return "field of view corner is not finite";
    }
  }
  if (frame.scanlines.size() > kMaxScanlines) {
    static const std::string tooMany =
        "too many scanlines in one frame (at most " + std::to_string(kMaxScanlines) + ")";
    return tooMany.c_str();
  }
  for (const ScanlinePercept& s : frame.scanlines) {
    if (s.kind != PerceptClass::Obstacle && s.kind != PerceptClass::Partial &&
        s.kind != PerceptClass::Free) {
      return "scanline percept of unknown class";
    }
    if (!finite(s.start) || !finite(s.point)) {
      return "scanline percept start or point is not finite";
    }
  }
  return nullptr;
}

Eigen::Vector2d CameraSensorModel::perceptStdDev(const Eigen::Vector2d& pointRobot,
                                                 const HeadState& head) const {
  const Eigen::Vector2d sigma = camera_.groundStdDev(pointRobot, head.panStdDev, head.tiltStdDev);
  return sigma.cwiseMax(params_.minStdDev);
}

Eigen::Matrix2d CameraSensorModel::perceptCovariance(const Eigen::Vector2d& pointRobot,
                                                     const HeadState& head,
                                                     double robotHeading) const {
  const Eigen::Vector2d sigma = perceptStdDev(pointRobot, head);
  const double bearing = std::atan2(pointRobot.y(), pointRobot.x());
  // 6.22 with d = 1 and (a, b) = (σ_radial, σ_lateral), 6.23, 6.24 (corrected).
  return covarianceFromShape(1.0, sigma.x(), sigma.y(), robotHeading + bearing);
}

float CameraSensorModel::perceptPeak(const Eigen::Vector2d& stdDev) const {
  const double area = stdDev.x() * stdDev.y();
  const double reference = params_.referenceStdDev * params_.referenceStdDev;
  return params_.occupiedCount * static_cast<float>(std::min(1.0, reference / area));
}

void CameraSensorModel::outlierFilter(std::span<const ScanlinePercept> scanlines,
                                      double maxDistance, std::vector<bool>& accepted) {
  accepted.assign(scanlines.size(), false);
  for (std::size_t i = 0; i < scanlines.size(); ++i) {
    if (scanlines[i].kind != PerceptClass::Obstacle) {
      continue;
    }
    if (maxDistance <= 0.0) {
      accepted[i] = true;  // filter switched off
      continue;
    }
    accepted[i] = i > 0 && scanlines[i - 1].kind == PerceptClass::Obstacle &&
                  (scanlines[i].point - scanlines[i - 1].point).norm() <= maxDistance;
  }
}

void CameraSensorModel::prepareScratch(const GridMapBase& geometry) {
  if (evidence_.empty() || !evidence_.front().sameGeometry(geometry)) {
    evidence_.clear();
    evidence_.emplace_back(geometry);
    touched_.clear();
    touched_.reserve(geometry.cellCount());
  }
}

SensorUpdateStats CameraSensorModel::update(ObstacleGridMap& map, const CameraFrame& frame,
                                            const Pose2& worldTrobot, float valueScaling) {
  SensorUpdateStats stats;
  classifyPercepts(frame.scanlines, worldTrobot, stats);
  drawObstacleGaussians(map, frame, worldTrobot, valueScaling, stats);
  // Without any trust in the pose there are no beams to draw (and cells stamped with zero
  // updates would skip this frame's aging).
  if (valueScaling > 0.0F) {
    drawBeams(map, frame, worldTrobot, valueScaling, stats);
  }
  return stats;
}

double CameraSensorModel::quantileBound() const {
  return std::sqrt(chiSquare2Quantile(params_.gaussianQuantile));
}

void CameraSensorModel::classifyPercepts(std::span<const ScanlinePercept> scanlines,
                                         const Pose2& worldTrobot, SensorUpdateStats& stats) {
  const Eigen::Isometry2d worldT = worldTrobot.transform();
  decisions_.assign(scanlines.size(), ScanlineDecision{});
  outlierFilter(scanlines, params_.filterMaxObstacleWithinDistance, accepted_);
  for (std::size_t i = 0; i < scanlines.size(); ++i) {
    const ScanlinePercept& s = scanlines[i];
    ScanlineDecision& d = decisions_[i];
    d.point = worldT * s.point;
    switch (s.kind) {
      case PerceptClass::Partial:
        d.use = PerceptUse::Partial;
        ++stats.partialPercepts;
        break;
      case PerceptClass::Free:
        d.use = PerceptUse::Free;
        ++stats.freePercepts;
        break;
      case PerceptClass::Obstacle:
        if (!accepted_[i]) {
          d.use = PerceptUse::Outlier;
          ++stats.outliersFiltered;
        } else if (s.point.norm() > params_.maxObstacleDistance) {
          d.use = PerceptUse::TooFar;
          ++stats.tooFar;
        } else {
          d.use = PerceptUse::Obstacle;
          ++stats.obstaclePercepts;
        }
        break;
    }
  }
}

void CameraSensorModel::sortObstaclesNearestFirst(std::span<const ScanlinePercept> scanlines) {
  order_.clear();
  for (std::size_t i = 0; i < scanlines.size(); ++i) {
    if (decisions_[i].use == PerceptUse::Obstacle) {
      order_.push_back(static_cast<std::uint32_t>(i));
    }
  }
  std::sort(order_.begin(), order_.end(), [&](std::uint32_t a, std::uint32_t b) {
    return scanlines[a].point.squaredNorm() < scanlines[b].point.squaredNorm();
  });
}

void CameraSensorModel::drawObstacleGaussians(ObstacleGridMap& map, const CameraFrame& frame,
                                              const Pose2& worldTrobot, float valueScaling,
                                              SensorUpdateStats& stats) {
  prepareScratch(map);
  EvidenceMap& evidence = evidence_.front();
  const std::span<const ScanlinePercept> scanlines = frame.scanlines;
  const double bound = quantileBound();
  const MergeMaxRecording recording{&touched_, evidence.cells().data(), params_.minOccupiedCount};
  touched_.clear();
  sortObstaclesNearestFirst(scanlines);
  // How far before its own Gaussian's radial extent a percept's line of sight must be clear.
  const double gapBeyondOwnExtent =
      std::max(params_.filterMaxObstacleWithinDistance, map.resolution());
  // A percept that draws no Gaussian after all is counted where it went instead.
  auto refuse = [&](ScanlineDecision& d, PerceptUse use, int& counter) {
    d.use = use;
    --stats.obstaclePercepts;
    ++counter;
  };
  for (const std::uint32_t i : order_) {
    ScanlineDecision& d = decisions_[i];
    const Eigen::Vector2d& p = scanlines[i].point;
    const Eigen::Vector2d sigma = perceptStdDev(p, frame.head);
    // The evidence at the mean, after ValueScaling: min-occupied-count is compared with what a
    // cell would actually receive.
    const float peak = perceptPeak(sigma) * valueScaling;
    if (!(peak > 0.0F) || peak < params_.minOccupiedCount) {
      refuse(d, PerceptUse::Uncertain, stats.uncertain);
      continue;
    }
    const double clearUpTo = (p.norm() - bound * sigma.x() - gapBeyondOwnExtent) / map.resolution();
    if (lineOfSightBlocked(map, worldTrobot, d.point, clearUpTo)) {
      refuse(d, PerceptUse::Hidden, stats.hidden);
      continue;
    }
    const double bearing = std::atan2(p.y(), p.x());
    const GaussianParameters gaussian{
        d.point, covarianceFromShape(1.0, sigma.x(), sigma.y(), worldTrobot.theta + bearing),
        params_.gaussianQuantile};
    drawGaussian(evidence, gaussian, peak, recording);
  }
  applyEvidence(map, stats);
}

bool CameraSensorModel::lineOfSightBlocked(const ObstacleGridMap& map, const Pose2& worldTrobot,
                                           const Eigen::Vector2d& pointWorld,
                                           double clearUpTo) const {
  if (!(clearUpTo > 0.0)) {
    return false;
  }
  const EvidenceMap& evidence = evidence_.front();
  const CellIndex robotCell = map.worldToCell(worldTrobot.position());
  const Eigen::Vector2d robotMapCells = map.worldToMapCells(worldTrobot.position());
  const double limit2 = clearUpTo * clearUpTo;
  for (BresenhamLine line(robotCell, map.worldToCell(pointWorld)); !line.done(); line.next()) {
    const CellIndex c = line.cell();
    const Eigen::Vector2d offset = c.cast<double>() + Eigen::Vector2d(0.5, 0.5) - robotMapCells;
    if (offset.squaredNorm() > limit2) {
      return false;
    }
    if (map.contains(c) && (evidence.cell(c).getValue() > 0.0F || map.cell(c).isOccupied())) {
      return true;
    }
  }
  return false;
}

void CameraSensorModel::applyEvidence(ObstacleGridMap& map, SensorUpdateStats& stats) {
  const int updateIndex = map.currentUpdateIndex();
  const std::span<CountGridCell> cells = map.cells();
  const std::span<WrapperCell<float>> scratch = evidence_.front().cells();
  const MergeOptions stamp{std::nullopt, updateIndex};
  for (const std::uint32_t index : touched_) {
    CountGridCell& cell = cells[index];
    const float weight = scratch[index].getValue();
    scratch[index].setValue(0.0F);
    if (cell.getUpdateIndex() == updateIndex) {
      continue;  // only when the caller drew into this frame before
    }
    mergeCell(cell, weight, MergeCount{}, stamp);  // ValueScaling is in the weight already
    ++stats.cellsOccupied;
  }
  touched_.clear();
}

std::optional<Eigen::Vector2d> CameraSensorModel::freeBeamEnd(const ScanlinePercept& percept,
                                                              PerceptUse use,
                                                              const HeadState& head) const {
  switch (use) {
    case PerceptUse::Partial:
    case PerceptUse::Outlier:
      return std::nullopt;
    case PerceptUse::TooFar:
    case PerceptUse::Hidden:
    case PerceptUse::Uncertain: {
      // The free space before a far or hidden obstacle percept is still seen; its own
      // neighbourhood (the Gaussian it would have had) is not cleared.
      const Eigen::Vector2d along = percept.point - percept.start;
      const double length = along.norm();
      const double keep = quantileBound() * perceptStdDev(percept.point, head).x();
      if (length <= keep) {
        return std::nullopt;
      }
      return Eigen::Vector2d(percept.start + along * ((length - keep) / length));
    }
    case PerceptUse::Obstacle:
    case PerceptUse::Free:
      break;
  }
  return percept.point;
}

void CameraSensorModel::drawBeams(ObstacleGridMap& map, const CameraFrame& frame,
                                  const Pose2& worldTrobot, float valueScaling,
                                  SensorUpdateStats& stats) {
  const Eigen::Isometry2d worldT = worldTrobot.transform();
  BeamParameters beam;
  beam.robotPosition = worldTrobot.position();
  beam.maxTrustedDistance = params_.maxTrustedDistance;
  beam.isObstacle = false;
  beam.freeValue = -params_.freeCount;
  if (params_.freeBeamLateralScaling) {
    // As CameraModel::groundStdDev's lateral σ (the camera above the robot's position).
    beam.lateralSlope = std::tan(std::min(std::abs(frame.head.panStdDev), 1.5));
    beam.lateralReference = params_.referenceStdDev;
  }
  DrawOptions options;
  options.valueScaling = valueScaling;
  options.updateIndex = map.currentUpdateIndex();
  for (std::size_t i = 0; i < frame.scanlines.size(); ++i) {
    ScanlineDecision& d = decisions_[i];
    const ScanlinePercept& s = frame.scanlines[i];
    d.beamStart = worldT * s.start;
    d.beamEnd = d.beamStart;
    std::optional<Eigen::Vector2d> end = freeBeamEnd(s, d.use, frame.head);
    if (!end || !clipBeamToRange(s.start, *end, params_.maxBeamLength)) {
      continue;
    }
    d.beamEnd = worldT * *end;
    const BeamResult r = drawBeam(map, d.beamStart, d.beamEnd, beam, MergeCount{}, options);
    d.beamDrawn = true;
    d.shaded = r.shaded;
    if (r.shaded) {
      d.beamEnd = map.cellCentreToWorld(r.stopCell);  // as drawn: up to the obstacle
    }
    ++stats.beamsDrawn;
    stats.beamsShaded += r.shaded ? 1 : 0;
    stats.cellsFree += r.cellsUpdated;
  }
}

}  // namespace grid
