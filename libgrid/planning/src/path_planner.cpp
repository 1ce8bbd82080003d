#include "grid/path_planner.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <opencv2/imgproc.hpp>

#include "grid/bresenham.hpp"

namespace grid {

namespace {

constexpr double kSqrt2 = 1.4142135623730951;

struct Step {
  int dx;
  int dy;
  double length;  // cells
};
constexpr Step kSteps[8] = {{1, 0, 1.0},    {-1, 0, 1.0},    {0, 1, 1.0},     {0, -1, 1.0},
                            {1, 1, kSqrt2}, {1, -1, kSqrt2}, {-1, 1, kSqrt2}, {-1, -1, kSqrt2}};

double distancePointSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                            const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace

std::string planStatusName(PlanStatus status) {
  switch (status) {
    case PlanStatus::Planned:
      return "planned";
    case PlanStatus::Kept:
      return "kept";
    case PlanStatus::GoalReached:
      return "goal-reached";
    case PlanStatus::NoPath:
      return "no-path";
    case PlanStatus::LocalMinimum:
      return "local-minimum";
    case PlanStatus::StartBlocked:
      return "start-blocked";
    case PlanStatus::GoalBlocked:
      return "goal-blocked";
    case PlanStatus::OutsideMap:
      return "outside-map";
    case PlanStatus::BadInput:
      return "bad-input";
    case PlanStatus::NoGoal:
      return "no-goal";
  }
  return "unknown";
}

void CostMap::build(const OccupancyGridMap& map, const PlanningParameters& p) {
  sizeX_ = map.sizeX();
  sizeY_ = map.sizeY();
  resolution_ = map.resolution();
  const std::size_t n = map.cellCount();
  cost_.resize(n);
  clearance_.resize(n);
  unknown_.resize(n);
  occupiedImage_.resize(n);
  distance_.resize(n);
  const auto cells = map.cells();
  bool anyOccupied = false;
  for (std::size_t i = 0; i < n; ++i) {
    const bool occupied = cells[i].isOccupied();
    anyOccupied = anyOccupied || occupied;
    occupiedImage_[i] = occupied ? 0 : 255;
    // Neither free nor occupied, NaN included: unknown, so a broken cell never reads as free.
    unknown_[i] = !occupied && !cells[i].isFree() ? 1 : 0;
  }
  // Distance (cells) of each cell centre to the nearest occupied cell centre; the precise mask
  // is exact Euclidean (Felzenszwalb), so a straight wall's distances are whole cells.
  cv::Mat image(sizeY_, sizeX_, CV_8U, occupiedImage_.data());
  cv::Mat distance(sizeY_, sizeX_, CV_32F, distance_.data());
  if (anyOccupied) {
    cv::distanceTransform(image, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  }
  const auto res = static_cast<float>(resolution_);
  const auto radius = static_cast<float>(p.robotRadius);
  const auto margin = static_cast<float>(p.inflationMargin);
  const auto proximity = static_cast<float>(p.proximityCost);
  const auto unknownCost = static_cast<float>(p.unknownCost);
  for (std::size_t i = 0; i < n; ++i) {
    // The occupied cell's near edge lies half a cell before its centre.
    const float c = anyOccupied ? (distance_[i] - 0.5F) * res : kBlocked;
    clearance_[i] = c;
    if (occupiedImage_[i] == 0 || c < radius) {
      cost_[i] = kBlocked;
      continue;
    }
    float cost = unknown_[i] != 0 ? unknownCost : 1.0F;
    if (margin > 0.0F && c - radius < margin) {
      cost += proximity * (1.0F - (c - radius) / margin);
    }
    cost_[i] = cost;
  }
}

double CostMap::lineCost(const CellIndex& from, const CellIndex& to) const {
  double sum = 0.0;
  for (BresenhamLine line(from, to); !line.done(); line.next()) {
    const CellIndex c = line.cell();
    if (blocked(c.x(), c.y())) {
      return std::numeric_limits<double>::infinity();
    }
    sum += cost(c.x(), c.y());
  }
  const BresenhamLine line(from, to);
  return (to - from).cast<double>().norm() * resolution_ * sum / line.size();
}

PathPlanner::PathPlanner(const PlanningParameters& parameters) : parameters_(parameters) {}

PlanStatus PathPlanner::searchAStar(const CellIndex& start, const CellIndex& goal) {
  const int nx = costMap_.sizeX();
  const int ny = costMap_.sizeY();
  const std::size_t n = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  if (nodes_.size() != n) {
    nodes_.assign(n, Node{});
    stamp_ = 0;
  }
  if (stamp_ >= std::numeric_limits<std::uint32_t>::max() - 2) {  // wrapped: clear once
    std::fill(nodes_.begin(), nodes_.end(), Node{});
    stamp_ = 0;
  }
  // Two stamps per call: seen (open or closed) and closed, so that no pass clears the arrays.
  stamp_ += 2;
  const std::uint32_t open = stamp_ - 1;
  const std::uint32_t closed = stamp_;
  const float* cost = costMap_.costs();
  // Costs in cells (step length · cost per metre / resolution); scaled to metres at the end.
  const auto heuristic = [&](int x, int y) {
    const int dx = std::abs(x - goal.x());
    const int dy = std::abs(y - goal.y());
    return static_cast<float>(kSqrt2 - 1.0) * static_cast<float>(std::min(dx, dy)) +
           static_cast<float>(std::max(dx, dy));
  };
  // A key orders by f, then by cell index: non-negative floats order as their bit patterns.
  const auto key = [](float f, std::int32_t index) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &f, sizeof bits);
    return (static_cast<std::uint64_t>(bits) << 32U) | static_cast<std::uint32_t>(index);
  };
  const auto startIndex = static_cast<std::int32_t>(costMap_.index(start.x(), start.y()));
  const auto goalIndex = static_cast<std::int32_t>(costMap_.index(goal.x(), goal.y()));
  heap_.clear();
  nodes_[startIndex] = Node{0.0F, -1, open};
  heap_.push_back(key(heuristic(start.x(), start.y()), startIndex));
  const std::int32_t offsets[8] = {1, -1, nx, -nx, nx + 1, -nx + 1, nx - 1, -nx - 1};
  const auto greater = std::greater<>();
  int expanded = 0;
  bool found = false;
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), greater);
    const auto current = static_cast<std::int32_t>(heap_.back() & 0xffffffffU);
    heap_.pop_back();
    Node& node = nodes_[current];
    if (node.stamp == closed) {
      continue;  // a stale entry: the cell was reached more cheaply since
    }
    node.stamp = closed;
    ++expanded;
    if (current == goalIndex) {
      found = true;
      break;
    }
    const int cx = current % nx;
    const int cy = current / nx;
    const bool interior = cx > 0 && cy > 0 && cx + 1 < nx && cy + 1 < ny;
    for (int k = 0; k < 8; ++k) {
      const Step& s = kSteps[k];
      if (!interior && !costMap_.contains(cx + s.dx, cy + s.dy)) {
        continue;
      }
      const std::int32_t next = current + offsets[k];
      if (cost[next] == CostMap::kBlocked) {
        continue;
      }
      // No corner cutting: a diagonal step needs both cells beside it unblocked (they are
      // inside the map when the diagonal one is).
      if (k >= 4 && (cost[current + s.dx] == CostMap::kBlocked ||
                     cost[current + s.dy * nx] == CostMap::kBlocked)) {
        continue;
      }
      Node& to = nodes_[next];
      if (to.stamp == closed) {
        continue;
      }
      const float g = node.g + static_cast<float>(s.length) * cost[next];
      if (to.stamp != open || g < to.g) {
        to = Node{g, current, open};
        heap_.push_back(key(g + heuristic(cx + s.dx, cy + s.dy), next));
        std::push_heap(heap_.begin(), heap_.end(), greater);
      }
    }
  }
  result_.expandedCells = expanded;
  if (!found) {
    return PlanStatus::NoPath;
  }
  cells_.clear();
  cellCosts_.clear();
  const double res = costMap_.resolution();
  for (std::int32_t i = goalIndex; i >= 0; i = nodes_[i].parent) {
    cells_.emplace_back(i % nx, i / nx);
    cellCosts_.push_back(static_cast<double>(nodes_[i].g) * res);
  }
  std::reverse(cells_.begin(), cells_.end());
  std::reverse(cellCosts_.begin(), cellCosts_.end());
  return PlanStatus::Planned;
}

PlanStatus PathPlanner::descendPotential(const CellIndex& start, const CellIndex& goal,
                                         const Eigen::Vector2d& goalWorld) {
  const double res = costMap_.resolution();
  const double radius = parameters_.robotRadius;
  const double range = parameters_.repulsiveRange;
  const double gain = parameters_.repulsiveGain;
  // U = distance to the goal (m) + the repulsion inside repulsive-range beyond the robot's
  // radius; +inf on blocked cells.
  const auto potential = [&](const CellIndex& c) {
    if (costMap_.blocked(c.x(), c.y())) {
      return std::numeric_limits<double>::infinity();
    }
    double u = (geometry_.cellCentreToWorld(c) - goalWorld).norm();
    const double clearance = static_cast<double>(costMap_.clearance(c.x(), c.y())) - radius;
    if (clearance < range) {
      const double r = 1.0 - clearance / range;
      u += gain * r * r;
    }
    return u;
  };
  cells_.assign(1, start);
  cellCosts_.assign(1, 0.0);
  CellIndex current = start;
  double u = potential(current);
  int expanded = 1;
  // U falls strictly on every step, so no cell repeats; the bound is a guard only.
  const std::size_t maxSteps = static_cast<std::size_t>(costMap_.sizeX()) * costMap_.sizeY();
  while (current != goal && cells_.size() < maxSteps) {
    if ((geometry_.cellCentreToWorld(current) - goalWorld).norm() <= parameters_.goalTolerance) {
      break;  // arrived: the last waypoint is the goal itself
    }
    CellIndex best = current;
    double bestU = u;
    double bestLength = 0.0;
    for (const Step& s : kSteps) {
      const CellIndex next(current.x() + s.dx, current.y() + s.dy);
      if (s.dx != 0 && s.dy != 0 &&
          (costMap_.blocked(current.x() + s.dx, current.y()) ||
           costMap_.blocked(current.x(), current.y() + s.dy))) {
        continue;
      }
      const double un = potential(next);
      ++expanded;
      if (un < bestU) {
        bestU = un;
        best = next;
        bestLength = s.length;
      }
    }
    if (best == current) {
      result_.expandedCells = expanded;
      return PlanStatus::LocalMinimum;
    }
    current = best;
    u = bestU;
    cells_.push_back(current);
    cellCosts_.push_back(cellCosts_.back() +
                         bestLength * res * costMap_.cost(current.x(), current.y()));
  }
  result_.expandedCells = expanded;
  return PlanStatus::Planned;
}

std::vector<CellIndex> PathPlanner::smooth() const {
  std::vector<CellIndex> kept;
  if (cells_.empty()) {
    return kept;
  }
  kept.push_back(cells_.front());
  std::size_t anchor = 0;
  while (anchor + 1 < cells_.size()) {
    std::size_t best = anchor + 1;
    for (std::size_t j = anchor + 2; j < cells_.size(); ++j) {
      const double stretch = cellCosts_[j] - cellCosts_[anchor];
      // The relative slack absorbs float rounding of the cumulative costs.
      if (costMap_.lineCost(cells_[anchor], cells_[j]) <= stretch * (1.0 + 1e-6)) {
        best = j;
      } else {
        break;  // string pulling: the first refused segment ends the stretch
      }
    }
    kept.push_back(cells_[best]);
    anchor = best;
  }
  // String pulling stops at the first refused segment, which may leave a corner just past an
  // obstacle (a line of the cell path can clip the obstacle where a later one would not): a
  // waypoint goes when the segment over it is clear and no dearer than the two it replaces.
  for (std::size_t i = 0; i + 2 < kept.size();) {
    const double direct = costMap_.lineCost(kept[i], kept[i + 2]);
    if (direct <=
        (costMap_.lineCost(kept[i], kept[i + 1]) + costMap_.lineCost(kept[i + 1], kept[i + 2])) *
            (1.0 + 1e-6)) {
      kept.erase(kept.begin() + static_cast<std::ptrdiff_t>(i) + 1);
    } else {
      ++i;
    }
  }
  return kept;
}

double PathPlanner::polylineCost(const std::vector<Eigen::Vector2d>& points) const {
  double cost = 0.0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const CellIndex a = geometry_.worldToCell(points[i]);
    const CellIndex b = geometry_.worldToCell(points[i + 1]);
    if (!geometry_.contains(a) || !geometry_.contains(b)) {
      return std::numeric_limits<double>::infinity();
    }
    if (i == 0 && a != b && costMap_.blocked(a.x(), a.y()) && !costMap_.occupied(a.x(), a.y()) &&
        !costMap_.blocked(b.x(), b.y()) &&
        (points[1] - points[0]).norm() <= parameters_.robotRadius + 2.0 * geometry_.resolution()) {
      // The robot stepping out of an obstacle's inflation: that first segment is unavoidable,
      // charged at the dearest unblocked cost.
      cost += (points[1] - points[0]).norm() * (1.0 + parameters_.proximityCost);
      continue;
    }
    cost += costMap_.lineCost(a, b);
  }
  return cost;
}

std::optional<CellIndex> PathPlanner::nearestUnblocked(const CellIndex& cell) const {
  if (costMap_.occupied(cell.x(), cell.y())) {
    return std::nullopt;  // the map has an obstacle here: nothing to step out of
  }
  const int reach =
      static_cast<int>(std::ceil(parameters_.robotRadius / costMap_.resolution())) + 1;
  std::optional<CellIndex> best;
  int bestSquared = reach * reach + 1;
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const int squared = dx * dx + dy * dy;
      if (squared < bestSquared && !costMap_.blocked(cell.x() + dx, cell.y() + dy)) {
        bestSquared = squared;
        best = CellIndex(cell.x() + dx, cell.y() + dy);
      }
    }
  }
  return best;
}

std::vector<Eigen::Vector2d> PathPlanner::remainingPrevious(const Eigen::Vector2d& robot) const {
  std::vector<Eigen::Vector2d> rest;
  if (previous_.size() < 2) {
    return rest;
  }
  std::size_t nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < previous_.size(); ++i) {
    const double d = distancePointSegment(robot, previous_[i], previous_[i + 1]);
    if (d < best) {
      best = d;
      nearest = i;
    }
  }
  rest.push_back(robot);
  rest.insert(rest.end(), previous_.begin() + static_cast<std::ptrdiff_t>(nearest) + 1,
              previous_.end());
  return rest;
}

const PlannedPath& PathPlanner::plan(const OccupancyGridMap& map, const Eigen::Vector2d& robot,
                                     const Eigen::Vector2d& goal) {
  result_ = PlannedPath{};
  if (!robot.allFinite() || !goal.allFinite()) {
    result_.status = PlanStatus::BadInput;
    return result_;
  }
  geometry_ = static_cast<const GridMapBase&>(map);
  costMap_.build(map, parameters_);
  CellIndex start = map.worldToCell(robot);
  CellIndex goalCell = map.worldToCell(goal);
  if (!map.contains(start) || !map.contains(goalCell)) {
    result_.status = PlanStatus::OutsideMap;
    return result_;
  }
  // A robot within robot-radius of an obstacle steps out first (the cell path starts at the
  // nearest unblocked cell); a goal there is approached as near as the robot fits.
  if (costMap_.blocked(start.x(), start.y())) {
    const std::optional<CellIndex> out = nearestUnblocked(start);
    if (!out) {
      result_.status = PlanStatus::StartBlocked;
      return result_;
    }
    start = *out;
    result_.startMoved = true;
  }
  Eigen::Vector2d target = goal;
  if (costMap_.blocked(goalCell.x(), goalCell.y())) {
    const std::optional<CellIndex> near = nearestUnblocked(goalCell);
    if (!near) {
      result_.status = PlanStatus::GoalBlocked;
      return result_;
    }
    goalCell = *near;
    target = map.cellCentreToWorld(goalCell);
    result_.goalMoved = true;
  }
  if (start == goalCell) {
    result_.status = PlanStatus::GoalReached;
    result_.waypoints = {robot, target};
    result_.length = (target - robot).norm();
    result_.cost = result_.length * costMap_.cost(start.x(), start.y());
    previous_.clear();
    return result_;
  }
  const PlanStatus status = parameters_.planner == PlanningParameters::Planner::AStar
                                ? searchAStar(start, goalCell)
                                : descendPotential(start, goalCell, target);
  std::vector<Eigen::Vector2d> fresh;
  if (status == PlanStatus::Planned || status == PlanStatus::LocalMinimum) {
    result_.rawCost = cellCosts_.back();
    result_.rawCells = static_cast<int>(cells_.size());
    const std::vector<CellIndex> kept = smooth();
    fresh.push_back(robot);
    if (result_.startMoved && kept.size() > 1) {
      fresh.push_back(map.cellCentreToWorld(kept.front()));  // out of the inflated zone first
    }
    for (std::size_t i = 1; i + 1 < kept.size(); ++i) {
      fresh.push_back(map.cellCentreToWorld(kept[i]));
    }
    fresh.push_back(status == PlanStatus::Planned ? target : map.cellCentreToWorld(kept.back()));
  }
  // Hysteresis: the previous path to the same goal stays while it is clear and the new one is
  // not cheaper by replan-margin, so that two nearly equal routes do not alternate.
  // A goal that moved farther than goal-tolerance (a rolling ball) retargets the previous path:
  // its last waypoint becomes the new goal, and that path competes as the old one does.
  if (!previous_.empty()) {
    const bool sameGoal = (goal - previousGoal_).norm() <= parameters_.goalTolerance;
    std::vector<Eigen::Vector2d> rest = remainingPrevious(robot);
    if (!sameGoal && !rest.empty()) {
      rest.back() = target;
    }
    const double oldCost = polylineCost(rest);
    if (std::isfinite(oldCost)) {
      const double newCost = status == PlanStatus::Planned
                                 ? polylineCost(fresh)
                                 : std::numeric_limits<double>::infinity();
      if (!(newCost < oldCost * (1.0 - parameters_.replanMargin))) {
        result_.status = PlanStatus::Kept;
        result_.waypoints = std::move(rest);
        result_.cost = oldCost;
      }
    } else {
      result_.replanBlocked = sameGoal;
    }
  }
  if (result_.status != PlanStatus::Kept) {
    result_.status = status;
    result_.waypoints = std::move(fresh);
    result_.cost = polylineCost(result_.waypoints);
  }
  for (std::size_t i = 0; i + 1 < result_.waypoints.size(); ++i) {
    result_.length += (result_.waypoints[i + 1] - result_.waypoints[i]).norm();
  }
  if (hasPath(result_.status)) {
    previous_ = result_.waypoints;
    previousGoal_ = goal;
  } else {
    previous_.clear();
  }
  return result_;
}

}  // namespace grid
