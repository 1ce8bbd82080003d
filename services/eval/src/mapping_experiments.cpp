#include "eval/mapping_experiments.hpp"

#include <array>
#include <cmath>

#include "eval/mapped_robot.hpp"
#include "grid/map_rendering.hpp"

namespace eval {

namespace {

// The end state as figure 7.2 compares it: the OccupancyGridMap, the truth's outlines, and the
// sector model's representatives (blue on an obstacle, magenta for a phantom), with the robot and
// ball (estimate and truth), a scale bar and a legend.
void writeFigure(MappedRobot& r, const std::string& path, const std::string& caption) {
  if (path.empty()) {
    return;
  }
  grid::MapImage image = grid::renderMap(r.occupancyMap(), grid::GreyScale{}, 4);
  grid::drawFieldLines(image, r.modeling().field());
  const int self = r.world().robot(r.robot()).object;
  for (const world::WorldObject& o : r.world().objects()) {
    if (!o.obstacle || o.id == self) {
      continue;
    }
    if (o.footprint.shape == world::Shape::Circle) {
      grid::drawCircle(image, o.footprint.centre, o.footprint.radius, grid::colours::kTruth, 1);
    } else {
      const std::array<Eigen::Vector2d, 4> corners = o.footprint.corners();
      grid::drawPolygon(image, corners, grid::colours::kTruth, 1);
    }
  }
  for (const Eigen::Vector2d& p : r.sectorPointsInWorld()) {
    const bool phantom = r.distanceToObstacles(p) > kPhantomDistance;
    grid::drawPoint(image, p, phantom ? grid::colours::kOutlier : cv::Scalar(255, 0, 0), 4);
  }
  // The robot's pose estimate and truth, the ball's estimate and truth (issue 18 item 4).
  grid::RobotOverlay overlay;
  overlay.estimate = r.frame().state.pose;
  overlay.truth = r.frame().truth.pose;
  if (r.frame().ballModel.validity > 0.0) {
    overlay.ball = r.frame().ballModel.position;
  }
  overlay.ballTruth = r.world().ball().position;
  grid::drawRobotOverlay(image, overlay);
  grid::drawScaleBar(image);
  grid::drawCaption(image, caption);
  grid::writeImage(grid::withLegend(image, grid::ColourBar::Occupancy, 1.0F, overlay), path);
}

}  // namespace

ValidityResult runValidity(const world::Scenario& scenario, const ValidityOptions& options) {
  MappedRobot r(scenario, scenario.robots.front().name, options.seed, options.mapping);
  MissedObstacles missed(r.world(), r.robot(), options.mapping);
  ValidityResult v;
  double nextSample = options.learnTime;
  int sectorPhantomSum = 0;
  double smearSum = 0.0;
  const int total = static_cast<int>(std::lround(options.duration / r.world().stepDuration()));
  for (int i = 0; i < total; ++i) {
    sweepHead(r, -0.25, 0.45, 1.5, 0.4);
    r.step();
    missed.frame(r.world());
    if (r.world().time() < options.learnTime) {
      continue;
    }
    ++v.frames;
    const int sectorNow = sectorPhantoms(r);
    v.sectorPhantomFrames += sectorNow > 0 ? 1 : 0;
    if (r.world().time() + 1e-9 >= nextSample) {
      nextSample += options.sampleInterval;
      ++v.samples;
      const grid::OccupancyGridMap& map = r.occupancyMap();
      const MapCheck g = checkGrid(r, map);
      v.gridPhantomSamples += g.phantoms > 0 ? 1 : 0;
      v.gridMaxPhantoms = std::max(v.gridMaxPhantoms, g.phantoms);
      v.gridStrictPhantomSamples += g.strictPhantoms > 0 ? 1 : 0;
      v.gridMaxStrictPhantoms = std::max(v.gridMaxStrictPhantoms, g.strictPhantoms);
      smearSum += g.smearArea;
      v.smearMax = std::max(v.smearMax, g.smearArea);
      v.sectorPhantomSamples += sectorNow > 0 ? 1 : 0;
      v.sectorMaxPhantoms = std::max(v.sectorMaxPhantoms, sectorNow);
      const int sectorStrict = sectorPhantoms(r, kStrictPhantomDistance);
      v.sectorStrictPhantomSamples += sectorStrict > 0 ? 1 : 0;
      v.sectorMaxStrictPhantoms = std::max(v.sectorMaxStrictPhantoms, sectorStrict);
      sectorPhantomSum += sectorNow;
      missed.sample(map, r.world());
    }
  }
  const grid::OccupancyGridMap& map = r.occupancyMap();
  for (const world::ObjectSpec& o : scenario.objects) {
    v.objectCells[o.name] = occupiedCellsOn(map, r.object(o.name).footprint);
  }
  const MapCheck g = checkGrid(r, map);
  v.gridOccupied = g.occupied;
  v.gridPhantoms = g.phantoms;
  v.gridStrictPhantoms = g.strictPhantoms;
  v.smearEnd = g.smearArea;
  v.smearMean = v.samples > 0 ? smearSum / v.samples : 0.0;
  v.sectorMeanPhantoms = v.samples > 0 ? static_cast<double>(sectorPhantomSum) / v.samples : 0.0;
  v.outliersInjected = r.outliersInjected();
  v.outliersFiltered = r.modeling().counters().sensor.outliersFiltered;
  v.missed = missed.summary();
  v.filters = r.filterAudit();
  writeFigure(r, options.figurePath, "figure 7.2: grid, truth, sectors (magenta: phantom)");
  return v;
}

AccuracyResult runAccuracy(const world::Scenario& scenario, const AccuracyOptions& options) {
  const world::RobotSpec& spec = scenario.robots.front();
  MappedRobot r(scenario, spec.name, options.seed, options.mapping);
  const world::WorldObject& pole = r.object("pole");
  const Eigen::Vector2d centre = pole.footprint.centre;
  const double radius = pole.footprint.radius;
  const grid::Pose2 placed = spec.placement.position
                                 ? grid::Pose2{spec.placement.position->x(),
                                               spec.placement.position->y(), spec.placement.heading}
                                 : grid::Pose2{};
  AccuracyResult a;
  const Eigen::Vector2d relativeWorld = centre - placed.position();
  a.relative = Eigen::Rotation2Dd(-placed.theta) * relativeWorld;
  const double bearing = std::atan2(relativeWorld.y(), relativeWorld.x()) - placed.theta;
  const double tilt = std::atan2(world::WorldParameters{}.camera.height, relativeWorld.norm());
  // The bound. An occupied cell's centre lies within the drawn part of some percept's Gaussian:
  // at most sqrt(2 ln(occupied-count / min-occupied-count)) σ_radial from a base point (peak 1
  // for a head at rest, σ₁σ₂ < σ_ref²), and a base point lies on the pole's surface; the cell
  // centre adds at most half a cell diagonal. σ_radial is the camera model's for the world's tilt
  // deviation (servo plus base-point detection), at least min-std-dev.
  const grid::MappingParameters& mapping = options.mapping;
  const double tiltStdDev = std::hypot(scenario.parameters.headNoise.tiltStdDev,
                                       scenario.parameters.obstaclePerceptor.basePointStdDev);
  const double sigmaRadial = std::max(
      mapping.minStdDev, r.world().camera().groundStdDev(relativeWorld, 0.0, tiltStdDev).x());
  a.bound =
      std::sqrt(2.0 * std::log(mapping.occupiedCount / mapping.minOccupiedCount)) * sigmaRadial +
      0.5 * std::sqrt(2.0) * mapping.resolution;
  double nextSample = options.learnTime;
  double smearSum = 0.0;
  int samples = 0;
  const int frames = static_cast<int>(std::lround(options.duration / r.world().stepDuration()));
  for (int i = 0; i < frames; ++i) {
    sweepHead(r, bearing, 0.35, 3.0, tilt);
    r.step();
    if (r.world().time() + 1e-9 < nextSample) {
      continue;
    }
    nextSample += options.sampleInterval;
    const grid::OccupancyGridMap& map = r.occupancyMap();
    smearSum += checkGrid(r, map).smearArea;
    ++samples;
    for (int y = 0; y < map.sizeY(); ++y) {
      for (int x = 0; x < map.sizeX(); ++x) {
        const grid::GridCellBase& cell = map.cell(x, y);
        const bool occupied = cell.isOccupied();
        const bool free = cell.isFree();
        if (!occupied && !free) {
          continue;
        }
        const Eigen::Vector2d w = map.cellCentreToWorld({x, y});
        int nearest = -1;
        const double surface = r.distanceToObstacles(w, &nearest);
        if (nearest != pole.id) {
          continue;
        }
        if (occupied) {
          a.occupied.add((w - centre).norm() - radius);
          continue;
        }
        if (surface > 0.3) {
          continue;
        }
        bool edge = false;
        constexpr int kNeighbours[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
        for (const auto& d : kNeighbours) {
          const grid::CellIndex n(x + d[0], y + d[1]);
          edge = edge || (map.contains(n) && !map.cell(n).isFree());
        }
        if (edge) {
          a.free.add((w - centre).norm() - radius);
        }
      }
    }
    for (const Eigen::Vector2d& p : r.sectorPointsInWorld()) {
      int nearest = -1;
      r.distanceToObstacles(p, &nearest);
      if (nearest == pole.id) {
        a.sector.add((p - centre).norm() - radius);
      }
    }
  }
  a.smearMean = samples > 0 ? smearSum / samples : 0.0;
  a.filters = r.filterAudit();
  writeFigure(r, options.figurePath, scenario.name + ": occupancy grid and sector model");
  return a;
}

}  // namespace eval
