// Path planning on the OccupancyGridMap (issue 19; thesis 8: free space "can be used for more
// robust path-planning", 4.2: the team's potential-field planner). CostMap turns the occupancy
// grid into per-cell costs with the robot's radius inflated (cv::distanceTransform); PathPlanner
// plans from the robot's position to a goal each call, by A* with line-of-sight smoothing or by
// the potential field, and keeps its previous path unless a new one is cheaper by a margin.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "grid/maps.hpp"
#include "grid/planning_parameters.hpp"

namespace grid {

// Cost per metre of each cell: 1 free, unknown-cost unknown, plus the proximity cost near
// obstacles; +inf where the robot's disc would overlap an occupied cell. Rebuilt from the map on
// every plan (the map changes every frame).
class CostMap {
 public:
  static constexpr float kBlocked = std::numeric_limits<float>::infinity();

  void build(const OccupancyGridMap& map, const PlanningParameters& parameters);

  int sizeX() const { return sizeX_; }
  int sizeY() const { return sizeY_; }
  double resolution() const { return resolution_; }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < sizeX_ && y < sizeY_; }
  float cost(int x, int y) const { return cost_[index(x, y)]; }
  const float* costs() const { return cost_.data(); }  // row-major, as the map
  bool blocked(int x, int y) const { return !contains(x, y) || cost(x, y) == kBlocked; }
  bool unknown(int x, int y) const { return unknown_[index(x, y)] != 0; }
  bool occupied(int x, int y) const { return occupiedImage_[index(x, y)] == 0; }
  // Distance (m) from the cell centre to the nearest edge of an occupied cell (+inf without any).
  float clearance(int x, int y) const { return clearance_[index(x, y)]; }
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(sizeX_) +
           static_cast<std::size_t>(x);
  }
  // Cost of the straight segment between two cell centres: its length (m) times the mean cost of
  // its Bresenham cells; +inf when one of them is blocked or outside.
  double lineCost(const CellIndex& from, const CellIndex& to) const;

 private:
  int sizeX_ = 0;
  int sizeY_ = 0;
  double resolution_ = 1.0;
  std::vector<float> cost_;
  std::vector<float> clearance_;
  std::vector<std::uint8_t> unknown_;
  std::vector<std::uint8_t> occupiedImage_;  // scratch: 0 occupied, 255 else (distanceTransform)
  std::vector<float> distance_;              // scratch: distanceTransform's output, cells
};

enum class PlanStatus {
  Planned,       // a new path, replacing the previous one (or the first)
  Kept,          // the previous path, still clear and not beaten by replan-margin
  GoalReached,   // robot and goal in one cell: a path of the two points
  NoPath,        // A*: no route of unblocked cells
  LocalMinimum,  // potential field: stuck before the goal (waypoints end there)
  StartBlocked,  // the robot's cell is occupied, or no unblocked cell within robot-radius
  GoalBlocked,   // the same for the goal's cell
  OutsideMap,    // robot or goal outside the map
  BadInput,      // robot or goal not finite
  NoGoal,        // (PlanningStage) no goal this step, e.g. the ball lost: stop
};
std::string planStatusName(PlanStatus status);
// Whether `status` carries a path to follow.
inline bool hasPath(PlanStatus s) {
  return s == PlanStatus::Planned || s == PlanStatus::Kept || s == PlanStatus::GoalReached;
}

struct PlannedPath {
  PlanStatus status = PlanStatus::NoPath;
  // World coordinates, the robot's position first, the goal last (for LocalMinimum: where the
  // descent stopped). Empty when there is no path.
  std::vector<Eigen::Vector2d> waypoints;
  double length = 0.0;  // m, along the waypoints
  double cost = 0.0;    // CostMap::lineCost summed over the segments (free metres)
  // Of this call's search (also when the previous path was kept):
  double rawCost = 0.0;  // A*'s cost of the cell path before smoothing (step length · cell cost)
  int rawCells = 0;      // cells of that path
  int expandedCells = 0;
  bool replanBlocked = false;  // the previous path became blocked this call
  // The robot stood within robot-radius of an obstacle (start) or the goal lay there (goal): the
  // search started / ended at the nearest unblocked cell instead.
  bool startMoved = false;
  bool goalMoved = false;
};

class PathPlanner {
 public:
  explicit PathPlanner(const PlanningParameters& parameters = {});

  // Plans from `robot` to `goal` (world, m) on `map`, replacing or keeping the previous path
  // (hysteresis, replan-margin). The result stays valid until the next call.
  const PlannedPath& plan(const OccupancyGridMap& map, const Eigen::Vector2d& robot,
                          const Eigen::Vector2d& goal);
  // Forgets the previous path (a new goal, a localization jump).
  void reset() { previous_.clear(); }

  const PlanningParameters& parameters() const { return parameters_; }
  void setParameters(const PlanningParameters& parameters) {
    parameters_ = parameters;
    reset();
  }
  const CostMap& costMap() const { return costMap_; }
  const PlannedPath& last() const { return result_; }

 private:
  // The searches fill cells_ / cellCosts_ (cumulative cost at each path cell) from start to
  // goal and return their status.
  PlanStatus searchAStar(const CellIndex& start, const CellIndex& goal);
  PlanStatus descendPotential(const CellIndex& start, const CellIndex& goal,
                              const Eigen::Vector2d& goalWorld);
  // Line-of-sight shortcutting of cells_: a straight segment replaces a stretch of the path when
  // it is clear and no dearer than that stretch.
  std::vector<CellIndex> smooth() const;
  double polylineCost(const std::vector<Eigen::Vector2d>& points) const;
  // The nearest unblocked cell within robot-radius plus a cell of a blocked, unoccupied cell
  // (a robot next to an obstacle, a ball beside a goal post), or nothing.
  std::optional<CellIndex> nearestUnblocked(const CellIndex& cell) const;
  // The previous path from the robot on: the robot, then the waypoints after the segment
  // nearest to it.
  std::vector<Eigen::Vector2d> remainingPrevious(const Eigen::Vector2d& robot) const;

  PlanningParameters parameters_;
  CostMap costMap_;
  GridMapBase geometry_{1, 1, 1.0, Eigen::Isometry2d::Identity()};
  PlannedPath result_;
  std::vector<Eigen::Vector2d> previous_;
  Eigen::Vector2d previousGoal_ = Eigen::Vector2d::Zero();

  std::vector<CellIndex> cells_;
  std::vector<double> cellCosts_;
  // A* scratch, reused between calls; the stamp marks this call's open and closed cells.
  struct Node {
    float g = 0.0F;  // cells · cost
    std::int32_t parent = -1;
    std::uint32_t stamp = 0;
  };
  std::vector<Node> nodes_;
  std::uint32_t stamp_ = 0;
  std::vector<std::uint64_t> heap_;  // f's bits << 32 | cell index
};

}  // namespace grid
