// Maps built in code for the gaze tests: the carpet grid at 5 cm with chosen occupancy values.
#pragma once

#include <Eigen/Geometry>
#include <functional>
#include <random>

#include "grid/field_geometry.hpp"
#include "grid/maps.hpp"

namespace gaze::test {

inline grid::GridMapBase carpet(double resolution = 0.05) {
  return grid::FieldGeometry{}.carpetGrid(resolution);
}

// Every cell set to p(world centre).
inline grid::ObstacleGridMap mapOf(const std::function<float(const Eigen::Vector2d&)>& p,
                                   const grid::GridMapBase& geometry = carpet()) {
  grid::ObstacleGridMap map(geometry);
  for (int y = 0; y < map.sizeY(); ++y) {
    for (int x = 0; x < map.sizeX(); ++x) {
      map.cell(x, y).setValue(p(map.cellCentreToWorld({x, y})));
    }
  }
  return map;
}

inline grid::ObstacleGridMap uniformMap(float p, const grid::GridMapBase& geometry = carpet()) {
  return mapOf([p](const Eigen::Vector2d&) { return p; }, geometry);
}

// A plausible mid-game map: known free ground near a robot at the origin, unknown far away,
// two obstacles with blurred edges and noise (for benchmarks and property tests).
inline grid::ObstacleGridMap realisticMap(std::uint32_t seed = 7,
                                          const grid::GridMapBase& geometry = carpet()) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> noise(-0.08F, 0.08F);
  return mapOf(
      [&](const Eigen::Vector2d& w) {
        const double r = w.norm();
        float p = r < 2.5 ? 0.05F : (r < 3.2 ? 0.3F : 0.5F);
        for (const Eigen::Vector2d& o : {Eigen::Vector2d(1.4, 0.6), Eigen::Vector2d(-0.8, -1.5)}) {
          const double d = (w - o).norm();
          if (d < 0.12) {
            p = 0.95F;
          } else if (d < 0.25) {
            p = 0.6F;
          }
        }
        return std::clamp(p + noise(rng), 0.0F, 1.0F);
      },
      geometry);
}

}  // namespace gaze::test
