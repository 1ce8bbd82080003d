// A peer on the same work: OctoMap (Hornung et al., the Debian liboctomap-dev) inserting the
// percept rays a played scene produced at the grid's resolution, timed beside gridgaze's beam
// updates (GridMapDrawingBeam, 6.1.4) in one run. Speed is reported, never asserted.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "grid/grid_map.hpp"

namespace eval {

// One percept ray as the camera sensor model drew it (world frame): free cells from start to
// end, the end cell occupied when the percept was an obstacle.
struct PerceptRay {
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  Eigen::Vector2d end = Eigen::Vector2d::Zero();
  bool obstacle = false;
};

struct RayFrame {
  Eigen::Vector2d robot = Eigen::Vector2d::Zero();  // where the robot stood (6.9's d_r)
  std::vector<PerceptRay> rays;
};

struct OctomapComparison {
  long long rays = 0;                 // rays inserted per pass
  int passes = 0;                     // each implementation ran this many times, interleaved
  double gridSeconds = 0.0;           // fastest pass of our beams
  double octomapSeconds = 0.0;        // fastest pass of OctoMap, the faster of its two ways
  double octomapPerRaySeconds = 0.0;  // fastest pass of OctoMap ray by ray (insertRay)
  double octomapPerRayRaysPerSecond = 0.0;
  double gridRaysPerSecond = 0.0;
  double octomapRaysPerSecond = 0.0;
  double ratio = 0.0;  // gridRaysPerSecond / octomapRaysPerSecond
  long long gridCellsUpdated = 0;
  std::size_t octomapLeafs = 0;  // leaf nodes of the tree after a pass
};

// Both insert every frame's rays, frame by frame, into a fresh map per pass:
// - ours: an ObstacleGridMap of `geometry`, a beam per ray with the sensor model's settings
//   (MergeCount, one count, 6.9's distance weight, UpdateIndex per frame);
// - OctoMap: an OcTree at the same resolution, the rays at the height of the first voxel layer's
//   centre, with OctoMap's default sensor model, in two ways, of which the faster counts:
//   frame by frame as insertPointCloud does (the frame's keys in KeySets, each voxel updated once
//   per frame, occupied over free, lazy_eval and one updateInnerOccupancy at the end), and ray by
//   ray as insertRay does (computeRayKeys updated free, the end voxel occupied for obstacles).
// The fastest of `passes` interleaved passes counts for each, so that a busy machine disturbs
// both alike.
OctomapComparison compareWithOctomap(const std::vector<RayFrame>& frames,
                                     const grid::GridMapBase& geometry, int passes);

}  // namespace eval
