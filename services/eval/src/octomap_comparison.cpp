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

// OctoMap as OcTree::insertRay does it: every ray's keys updated at once, inner nodes kept
// up to date after each update.
double octomapPerRayPass(const std::vector<RayFrame>& frames, double resolution,
                         std::size_t& leafs) {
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

// OctoMap as OccupancyOcTreeBase::insertPointCloud does it for a scan (computeUpdate): the
// frame's free and occupied keys collected in KeySets so that each voxel is updated once per
// frame (as our UpdateIndex does), occupied winning over free, then updated with lazy_eval (no
// inner-node update per voxel); updateInnerOccupancy once at the end of the pass, timed too.
// Unlike insertPointCloud, the end voxel of a free ray is updated free, as our beam's is.
double octomapPerFramePass(const std::vector<RayFrame>& frames, double resolution,
                           std::size_t& leafs) {
  octomap::OcTree tree(resolution);
  octomap::KeyRay keys;
  octomap::KeySet freeCells;
  octomap::KeySet occupiedCells;
  const auto z = static_cast<float>(0.5 * resolution);
  const Clock::time_point start = Clock::now();
  for (const RayFrame& f : frames) {
    freeCells.clear();
    occupiedCells.clear();
    for (const PerceptRay& r : f.rays) {
      const octomap::point3d from(static_cast<float>(r.start.x()), static_cast<float>(r.start.y()),
                                  z);
      const octomap::point3d to(static_cast<float>(r.end.x()), static_cast<float>(r.end.y()), z);
      if (tree.computeRayKeys(from, to, keys)) {
        freeCells.insert(keys.begin(), keys.end());
      }
      octomap::OcTreeKey end;
      if (tree.coordToKeyChecked(to, end)) {
        (r.obstacle ? occupiedCells : freeCells).insert(end);
      }
    }
    for (const octomap::OcTreeKey& k : freeCells) {
      if (occupiedCells.find(k) == occupiedCells.end()) {
        tree.updateNode(k, false, true);
      }
    }
    for (const octomap::OcTreeKey& k : occupiedCells) {
      tree.updateNode(k, true, true);
    }
  }
  tree.updateInnerOccupancy();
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
  c.octomapPerRaySeconds = std::numeric_limits<double>::infinity();
  for (int i = 0; i < c.passes; ++i) {
    c.gridSeconds = std::min(c.gridSeconds, gridPass(frames, geometry, c.gridCellsUpdated));
    c.octomapSeconds = std::min(c.octomapSeconds,
                                octomapPerFramePass(frames, geometry.resolution(), c.octomapLeafs));
    std::size_t leafs = 0;
    c.octomapPerRaySeconds =
        std::min(c.octomapPerRaySeconds, octomapPerRayPass(frames, geometry.resolution(), leafs));
  }
  // OctoMap is judged by the faster of its two ways.
  c.octomapPerRayRaysPerSecond =
      c.octomapPerRaySeconds > 0.0 ? static_cast<double>(c.rays) / c.octomapPerRaySeconds : 0.0;
  c.octomapSeconds = std::min(c.octomapSeconds, c.octomapPerRaySeconds);
  c.gridRaysPerSecond = c.gridSeconds > 0.0 ? static_cast<double>(c.rays) / c.gridSeconds : 0.0;
  c.octomapRaysPerSecond =
      c.octomapSeconds > 0.0 ? static_cast<double>(c.rays) / c.octomapSeconds : 0.0;
  c.ratio = c.octomapRaysPerSecond > 0.0 ? c.gridRaysPerSecond / c.octomapRaysPerSecond : 0.0;
  return c;
}

}  // namespace eval
