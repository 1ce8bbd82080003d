// Planning benchmarks (issue 19): one planning call (cost map + search + smoothing) on the
// 7.4 × 5.4 m carpet at 5 cm (148 × 108 cells), A* and the potential field, against two plain
// baselines in the same process (one cv::distanceTransform pass over the grid, one 4-connected
// BFS over it), since only ratios are stable on this machine. Reported, never asserted.
// Run: taskset -c 1 build/bin/planning_bench
#include <benchmark/benchmark.h>

#include <deque>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "grid/field_geometry.hpp"
#include "grid/path_planner.hpp"

namespace {

// A field mid-game: known free ground, a band of unknown cells the gaze has not swept, five
// robot-sized obstacles (0.3 m discs) between the robot and the ball across the field.
grid::OccupancyGridMap scene() {
  const grid::FieldGeometry field;
  grid::OccupancyGridMap map(field.carpetGrid(0.05));
  for (int y = 0; y < map.sizeY(); ++y) {
    for (int x = 0; x < map.sizeX(); ++x) {
      const bool unknown = x > 90 && y < 35;
      map.cell(x, y).setValue(unknown ? 0.5F : 0.2F);
    }
  }
  const int obstacles[5][2] = {{40, 54}, {70, 40}, {70, 70}, {100, 54}, {120, 75}};
  for (const auto& o : obstacles) {
    for (int dy = -3; dy <= 3; ++dy) {
      for (int dx = -3; dx <= 3; ++dx) {
        if (dx * dx + dy * dy <= 9) {
          map.cell(o[0] + dx, o[1] + dy).setValue(0.9F);
        }
      }
    }
  }
  return map;
}

Eigen::Vector2d cellCentre(const grid::OccupancyGridMap& map, int x, int y) {
  return map.cellCentreToWorld({x, y});
}

void BM_PlanningCall(benchmark::State& state) {
  const grid::OccupancyGridMap map = scene();
  grid::PlanningParameters p;
  p.planner = state.range(0) == 0 ? grid::PlanningParameters::Planner::AStar
                                  : grid::PlanningParameters::Planner::PotentialField;
  grid::PathPlanner planner(p);
  const Eigen::Vector2d robot = cellCentre(map, 10, 54);
  const Eigen::Vector2d goal = cellCentre(map, 138, 54);
  for (auto _ : state) {
    const grid::PlannedPath& path = planner.plan(map, robot, goal);
    benchmark::DoNotOptimize(path.length);
  }
  const grid::PlannedPath& path = planner.last();
  state.counters["length_m"] = path.length;
  state.counters["expanded"] = path.expandedCells;
  state.counters["waypoints"] = static_cast<double>(path.waypoints.size());
  state.SetLabel(grid::planStatusName(path.status));
}
BENCHMARK(BM_PlanningCall)
    ->Arg(0)
    ->Arg(1)
    ->ArgNames({"potential_field"})
    ->Unit(benchmark::kMicrosecond);

// The cost map alone (threshold, distanceTransform, costs): the part every call pays.
void BM_CostMapBuild(benchmark::State& state) {
  const grid::OccupancyGridMap map = scene();
  const grid::PlanningParameters p;
  grid::CostMap costs;
  for (auto _ : state) {
    costs.build(map, p);
    benchmark::DoNotOptimize(costs.cost(0, 0));
  }
}
BENCHMARK(BM_CostMapBuild)->Unit(benchmark::kMicrosecond);

// Baseline 1: one cv::distanceTransform pass over a ready 148 × 108 binary image.
void BM_BaselineDistanceTransform(benchmark::State& state) {
  const grid::OccupancyGridMap map = scene();
  cv::Mat image(map.sizeY(), map.sizeX(), CV_8U);
  for (int y = 0; y < map.sizeY(); ++y) {
    for (int x = 0; x < map.sizeX(); ++x) {
      image.at<unsigned char>(y, x) = map.cell(x, y).isOccupied() ? 0 : 255;
    }
  }
  cv::Mat distance(map.sizeY(), map.sizeX(), CV_32F);
  for (auto _ : state) {
    cv::distanceTransform(image, distance, cv::DIST_L2, static_cast<int>(state.range(0)), CV_32F);
    benchmark::DoNotOptimize(distance.data);
  }
}
// The planner uses the exact mask (0: precise, Felzenszwalb); the 5 × 5 chamfer (5) is here
// because one would expect it faster: measured here it is not (about 2× slower).
BENCHMARK(BM_BaselineDistanceTransform)
    ->Arg(cv::DIST_MASK_5)
    ->Arg(cv::DIST_MASK_PRECISE)
    ->ArgNames({"mask"})
    ->Unit(benchmark::kMicrosecond);

// Baseline 2: a plain 4-connected BFS over every non-occupied cell from the robot's cell.
void BM_BaselineBreadthFirst(benchmark::State& state) {
  const grid::OccupancyGridMap map = scene();
  const int nx = map.sizeX();
  const int ny = map.sizeY();
  std::vector<unsigned char> open(map.cellCount());
  for (std::size_t i = 0; i < open.size(); ++i) {
    open[i] = map.cells()[i].isOccupied() ? 0 : 1;
  }
  std::vector<int> depth(map.cellCount());
  std::vector<int> queue(map.cellCount());
  for (auto _ : state) {
    std::fill(depth.begin(), depth.end(), -1);
    std::size_t head = 0;
    std::size_t tail = 0;
    const int start = 54 * nx + 10;
    depth[start] = 0;
    queue[tail++] = start;
    while (head < tail) {
      const int c = queue[head++];
      const int x = c % nx;
      const int y = c / nx;
      const int next[4] = {x > 0 ? c - 1 : -1, x + 1 < nx ? c + 1 : -1, y > 0 ? c - nx : -1,
                           y + 1 < ny ? c + nx : -1};
      for (int n : next) {
        if (n >= 0 && open[n] != 0 && depth[n] < 0) {
          depth[n] = depth[c] + 1;
          queue[tail++] = n;
        }
      }
    }
    benchmark::DoNotOptimize(tail);
  }
}
BENCHMARK(BM_BaselineBreadthFirst)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
