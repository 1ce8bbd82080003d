#include "eval/octomap_comparison.hpp"

#include <octomap/octomap.h>

#include <algorithm>
#include <chrono>
#include <limits>

#include "grid/drawing_beam.hpp"
#include "grid/maps.hpp"

namespace eval {

namespace {

using Clock = std::chrono::steady_clock;

double gridPass(const std::vector<RayFrame>& frames, const grid::GridMapBase& geometry,
                long long& cells) {
  grid::ObstacleGridMap map(geometry);
  grid::BeamParameters beam;
  beam.maxTrustedDistance = 5.0;  // max-trusted-distance of table 6.1 as we set it
  grid::DrawOptions options;
  cells = 0;
  const Clock::time_point start = Clock::now();
  for (const RayFrame& f : frames) {
    options.updateIndex = map.beginFrame();
    beam.robotPosition = f.robot;
    for (const PerceptRay& r : f.rays) {
      beam.isObstacle = r.obstacle;
      cells += grid::drawBeam(map, r.start, r.end, beam, grid::MergeCount{}, options).cellsUpdated;
    }
  }
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double octomapPass(const std::vector<RayFrame>& frames, double resolution, std::size_t& leafs) {
  octomap::OcTree tree(resolution);
  octomap::KeyRay keys;
  const auto z = static_cast<float>(0.5 * resolution);
  const Clock::time_point start = Clock::now();
  for (const RayFrame& f : frames) {
    for (const PerceptRay& r : f.rays) {
      const octomap::point3d from(static_cast<float>(r.start.x()), static_cast<float>(r.start.y()),
                                  z);
      const octomap::point3d to(static_cast<float>(r.end.x()), static_cast<float>(r.end.y()), z);
      if (tree.computeRayKeys(from, to, keys)) {
        for (const octomap::OcTreeKey& k : keys) {
          tree.updateNode(k, false);
        }
      }
      if (r.obstacle) {
        tree.updateNode(to, true);
      }
    }
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  leafs = tree.getNumLeafNodes();
  return seconds;
}

}  // namespace

OctomapComparison compareWithOctomap(const std::vector<RayFrame>& frames,
                                     const grid::GridMapBase& geometry, int passes) {
  OctomapComparison c;
  for (const RayFrame& f : frames) {
    c.rays += static_cast<long long>(f.rays.size());
  }
  c.passes = std::max(1, passes);
  c.gridSeconds = std::numeric_limits<double>::infinity();
  c.octomapSeconds = std::numeric_limits<double>::infinity();
  for (int i = 0; i < c.passes; ++i) {
    c.gridSeconds = std::min(c.gridSeconds, gridPass(frames, geometry, c.gridCellsUpdated));
    c.octomapSeconds =
        std::min(c.octomapSeconds, octomapPass(frames, geometry.resolution(), c.octomapLeafs));
  }
  c.gridRaysPerSecond = c.gridSeconds > 0.0 ? static_cast<double>(c.rays) / c.gridSeconds : 0.0;
  c.octomapRaysPerSecond =
      c.octomapSeconds > 0.0 ? static_cast<double>(c.rays) / c.octomapSeconds : 0.0;
  c.ratio = c.octomapRaysPerSecond > 0.0 ? c.gridRaysPerSecond / c.octomapRaysPerSecond : 0.0;
  return c;
}

}  // namespace eval
