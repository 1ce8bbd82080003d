// A hand-built world for the team tests and benchmark: disc obstacles, robots that look with a
// camera-like fan of rays, and the ObstacleGridMap they build with libgrid's beam drawing and
// CountGridCell aging (6.1.4, 6.1.6, 6.2). Much simpler than the simulated world of issue 3 (no
// head kinematics, no percept noise), so that the expected maps can be reasoned about.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <span>
#include <vector>

#include "grid/drawing_beam.hpp"
#include "grid/field_geometry.hpp"
#include "grid/maps.hpp"

namespace team::testing {

struct Disc {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0.2;
};

// Distance along the unit ray (origin, direction) to the first disc, or infinity.
inline double castRay(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                      std::span<const Disc> discs) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const Disc& d : discs) {
    const Eigen::Vector2d m = origin - d.centre;
    const double b = m.dot(direction);
    const double c = m.squaredNorm() - d.radius * d.radius;
    const double disc = b * b - c;
    if (disc < 0.0) {
      continue;
    }
    const double t = -b - std::sqrt(disc);
    if (t > 0.0 && t < nearest) {
      nearest = t;
    }
  }
  return nearest;
}

struct Camera {
  double fieldOfView = 60.0 * std::numbers::pi / 180.0;  // rad, horizontal
  double range = 3.0;                                    // m (max-beam-length)
  double nearDistance = 0.2;                             // m, the first ground point in view
  int rays = 60;                                         // scanlines
};

// One camera frame: a beam per ray, free cells along it and the first disc's surface cell
// occupied, one update per cell per frame (UpdateIndex), like the camera sensor model.
inline void observe(grid::ObstacleGridMap& map, const Eigen::Vector2d& position, double heading,
                    std::span<const Disc> discs, const Camera& camera = {}) {
  grid::DrawOptions options;
  options.updateIndex = map.beginFrame();
  grid::BeamParameters beam;
  beam.robotPosition = position;
  beam.maxTrustedDistance = 5.0;
  for (int i = 0; i < camera.rays; ++i) {
    const double a = heading - 0.5 * camera.fieldOfView +
                     camera.fieldOfView * (i + 0.5) / static_cast<double>(camera.rays);
    const Eigen::Vector2d direction(std::cos(a), std::sin(a));
    const double hit = castRay(position, direction, discs);
    beam.isObstacle = hit < camera.range;
    const double length = beam.isObstacle ? hit + 0.01 : camera.range;
    if (length <= camera.nearDistance) {
      continue;
    }
    grid::drawBeam(map, position + camera.nearDistance * direction, position + length * direction,
                   beam, grid::MergeCount{}, options);
  }
}

// A head sweep: `frames` frames at 30 Hz panning from heading − sweep/2 to heading + sweep/2,
// the cells not seen in a frame aged (6.2, t_max = maxAge).
inline void sweep(grid::ObstacleGridMap& map, const Eigen::Vector2d& position, double heading,
                  double sweepAngle, int frames, std::span<const Disc> discs,
                  const Camera& camera = {}, double maxAge = 5.0) {
  for (int f = 0; f < frames; ++f) {
    const double t = frames > 1 ? static_cast<double>(f) / (frames - 1) : 0.5;
    observe(map, position, heading - 0.5 * sweepAngle + sweepAngle * t, discs, camera);
    map.ageNotUpdated(1.0F / 30.0F, static_cast<float>(maxAge));
  }
}

// Ground truth: a cell is occupied when its centre lies inside a disc.
inline std::vector<std::uint8_t> truth(const grid::GridMapBase& geometry,
                                       std::span<const Disc> discs) {
  std::vector<std::uint8_t> occupied(geometry.cellCount(), 0);
  for (int y = 0; y < geometry.sizeY(); ++y) {
    for (int x = 0; x < geometry.sizeX(); ++x) {
      const Eigen::Vector2d c = geometry.cellCentreToWorld({x, y});
      for (const Disc& d : discs) {
        if ((c - d.centre).norm() <= d.radius) {
          occupied[geometry.linearIndex(x, y)] = 1;
        }
      }
    }
  }
  return occupied;
}

// Cells a map knows: classified free (< 0.45) or occupied (> 0.55).
template <class Map>
std::vector<std::uint8_t> knownCells(const Map& map) {
  std::vector<std::uint8_t> known(map.cellCount(), 0);
  const auto cells = map.cells();
  for (std::size_t i = 0; i < cells.size(); ++i) {
    known[i] = cells[i].isFree() || cells[i].isOccupied() ? 1 : 0;
  }
  return known;
}

// Fraction of the cells selected by `mask` whose class matches the truth; a cell that is
// neither free nor occupied counts as wrong. NaN when the mask selects nothing.
template <class Map>
double accuracy(const Map& map, const std::vector<std::uint8_t>& truthCells,
                const std::vector<std::uint8_t>& mask) {
  const auto cells = map.cells();
  std::size_t right = 0;
  std::size_t total = 0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (mask[i] == 0) {
      continue;
    }
    ++total;
    right += (truthCells[i] != 0 ? cells[i].isOccupied() : cells[i].isFree()) ? 1 : 0;
  }
  return total == 0 ? std::numeric_limits<double>::quiet_NaN()
                    : static_cast<double>(right) / static_cast<double>(total);
}

// The realistic map of the tests and benchmark: a robot at (−1.5, 0.3) facing the opponent goal
// sweeps its head ±60° for 3 s among five robot-sized obstacles and two poles.
inline std::vector<Disc> realisticObstacles() {
  return {{{-0.4, 0.6}, 0.2}, {{0.3, -0.5}, 0.2}, {{0.9, 0.9}, 0.2}, {{-0.8, -1.0}, 0.2},
          {{1.2, -0.1}, 0.2}, {{0.0, 2.4}, 0.1},  {{0.0, -2.4}, 0.1}};
}

inline grid::ObstacleGridMap realisticMap(const Eigen::Vector2d& position = {-1.5, 0.3},
                                          double heading = 0.0) {
  grid::ObstacleGridMap map(grid::FieldGeometry().carpetGrid(0.05));
  const std::vector<Disc> discs = realisticObstacles();
  sweep(map, position, heading, 120.0 * std::numbers::pi / 180.0, 90, discs);
  return map;
}

}  // namespace team::testing
