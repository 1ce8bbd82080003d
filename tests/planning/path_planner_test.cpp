// The planner of issue 19 on hand-made grids: cost map inflation, A*'s shortest path around a
// wall, no path through a gap narrower than the robot, unknown cells avoided at bounded extra
// length, hysteresis (stable, kept against a slightly cheaper route, dropped when blocked or
// beaten by the margin) and the potential field in an open field and in a local minimum.
// Maps have 5 cm cells and mapTworld = identity, so cell (x, y) has its centre at
// ((x + 0.5) · 0.05, (y + 0.5) · 0.05) m.
#include "grid/path_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "grid/bresenham.hpp"

namespace grid {
namespace {

constexpr double kRes = 0.05;
constexpr double kSqrt2 = 1.4142135623730951;
constexpr float kFree = 0.2F;
constexpr float kOccupied = 0.9F;

OccupancyGridMap freeMap(int nx, int ny) {
  OccupancyGridMap map(nx, ny, kRes, Eigen::Isometry2d::Identity());
  for (GridCellBase& c : map.cells()) {
    c.setValue(kFree);
  }
  return map;
}

void fill(OccupancyGridMap& map, int x0, int y0, int x1, int y1, float value) {
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      map.cell(x, y).setValue(value);
    }
  }
}

Eigen::Vector2d centre(int x, int y) {
  return {(x + 0.5) * kRes, (y + 0.5) * kRes};
}

// Parameters with no inflation and no proximity cost: every free cell costs exactly 1 per
// metre, so costs are lengths and can be worked out by hand.
PlanningParameters bare() {
  PlanningParameters p;
  p.robotRadius = 0.0;
  p.inflationMargin = 0.0;
  return p;
}

// Number of unknown cells on the Bresenham lines of a path's segments.
int unknownCellsOnPath(const PathPlanner& planner, const OccupancyGridMap& map,
                       const std::vector<Eigen::Vector2d>& waypoints) {
  int count = 0;
  for (std::size_t i = 0; i + 1 < waypoints.size(); ++i) {
    for (BresenhamLine l(map.worldToCell(waypoints[i]), map.worldToCell(waypoints[i + 1]));
         !l.done(); l.next()) {
      count += planner.costMap().unknown(l.cell().x(), l.cell().y()) ? 1 : 0;
    }
  }
  return count;
}

TEST(CostMap, InflatesTheRobotRadiusAndRampsTheProximityCost) {
  OccupancyGridMap map = freeMap(30, 30);
  map.cell(10, 10).setValue(kOccupied);
  map.cell(20, 20).setValue(kUnknown);
  PlanningParameters p;
  p.robotRadius = 0.1;      // 2 cells
  p.inflationMargin = 0.1;  // 2 cells
  p.proximityCost = 2.0;
  p.unknownCost = 3.0;
  CostMap costs;
  costs.build(map, p);
  // Clearance = (centre distance − half a cell) · 5 cm.
  // (12, 10): d = 2 cells → 0.075 m < 0.1 → blocked.
  EXPECT_TRUE(costs.blocked(12, 10));
  // (12, 11): d = √5 = 2.236 → 0.0868 m < 0.1 → blocked.
  EXPECT_TRUE(costs.blocked(12, 11));
  // (13, 10): d = 3 → 0.125 m, 0.025 m into the margin: 1 + 2 · (1 − 0.025/0.1) = 2.5.
  EXPECT_NEAR(costs.cost(13, 10), 2.5, 1e-5);
  // (13, 11): d = √10 = 3.1623 → 0.13311 m: 1 + 2 · (1 − 0.03311/0.1) = 2.3377.
  EXPECT_NEAR(costs.cost(13, 11), 2.3377, 1e-4);
  // (15, 10): d = 5 → 0.225 m, beyond radius + margin: free, 1.
  EXPECT_FLOAT_EQ(costs.cost(15, 10), 1.0F);
  EXPECT_FLOAT_EQ(costs.clearance(15, 10), 0.225F);
  // The unknown cell: unknown-cost (it is far from the obstacle).
  EXPECT_FLOAT_EQ(costs.cost(20, 20), 3.0F);
  EXPECT_TRUE(costs.blocked(10, 10));
  EXPECT_TRUE(costs.blocked(-1, 0));  // outside
}

TEST(CostMap, NotANumberCellIsUnknownNeverFree) {
  OccupancyGridMap map = freeMap(5, 5);
  map.cell(2, 2).setValue(std::nanf(""));
  PlanningParameters p = bare();
  CostMap costs;
  costs.build(map, p);
  EXPECT_TRUE(costs.unknown(2, 2));
  EXPECT_FLOAT_EQ(costs.cost(2, 2), static_cast<float>(p.unknownCost));
  // No occupied cell at all: clearance is infinite everywhere.
  EXPECT_TRUE(std::isinf(costs.clearance(0, 0)));
}

// Wall x = 10, y = 0..15 in a 21 × 25 map; start (5, 10), goal (15, 10). The only way round is
// over the wall's end (10, 16). Without corner cutting a diagonal step next to a wall cell is
// refused, so (9, 15) → (10, 16) is not allowed and the cell path must run (9, 16) → (10, 16) →
// (11, 16): A*'s cost = (5,10)→(9,16) [dx 4, dy 6: 4√2 + 2] + 1 + 1 + (11,16)→(15,10) [4√2 + 2]
// = 8√2 + 6 = 17.3137 cells = 0.86569 m. Smoothed: through the centre of (10, 16) the two
// segments are 2 · √(5² + 6²) = 2√61 = 15.6205 cells = 0.78102 m; the taut string round the wall's
// corners, (5.5, 10.5) → (10, 16) → (11, 16) → (15.5, 10.5), is 2 · √(4.5² + 5.5²) + 1 =
// 15.213 cells = 0.76064 m, the lower bound for any path through cell centres.
TEST(PathPlanner, ShortestPathAroundAWall) {
  OccupancyGridMap map = freeMap(21, 25);
  fill(map, 10, 0, 11, 16, kOccupied);
  PathPlanner planner(bare());
  const PlannedPath& path = planner.plan(map, centre(5, 10), centre(15, 10));
  ASSERT_EQ(path.status, PlanStatus::Planned) << planStatusName(path.status);
  EXPECT_NEAR(path.rawCost, (8.0 * kSqrt2 + 6.0) * kRes, 1e-5);
  // The two segments over the centre of (10, 16), above the taut-string bound.
  EXPECT_NEAR(path.length, 2.0 * std::sqrt(61.0) * kRes, 1e-9);
  EXPECT_GE(path.length, 15.213 * kRes);
  ASSERT_EQ(path.waypoints.size(), 3U);
  EXPECT_TRUE(path.waypoints[1].isApprox(centre(10, 16)));
  EXPECT_LE(path.cost, path.rawCost + 1e-9);  // smoothing never makes a path dearer
  EXPECT_TRUE(path.waypoints.front().isApprox(centre(5, 10)));
  EXPECT_TRUE(path.waypoints.back().isApprox(centre(15, 10)));
  EXPECT_TRUE(std::isfinite(path.cost));  // no segment crosses the wall
}

// A wall across the map (row y = 15) with a gap of w cells; robot radius 200 mm = 4 cells.
// For w = 9 the gap holds cells 1..9 between wall cells 0 and 10: cell 5 is 5 cells from both,
// clearance (5 − 0.5) · 5 cm = 0.225 m ≥ 0.2 → passable. For w = 8 (walls 0 and 9) the best cell is
// 4 cells from a wall: 0.175 m < 0.2 → blocked. So 0.45 m passes a 0.4 m robot and 0.40 m does not
// (the half cell is the grid's resolution).
OccupancyGridMap gapMap(int width) {
  OccupancyGridMap map = freeMap(40, 30);
  fill(map, 0, 15, 40, 16, kOccupied);
  fill(map, 15, 15, 15 + width, 16, kFree);
  return map;
}

TEST(PathPlanner, NoPathThroughAGapNarrowerThanTheRobot) {
  PlanningParameters p;
  p.robotRadius = 0.2;
  PathPlanner planner(p);
  const OccupancyGridMap narrow = gapMap(8);
  EXPECT_EQ(planner.plan(narrow, centre(19, 5), centre(19, 25)).status, PlanStatus::NoPath);
  EXPECT_TRUE(planner.last().waypoints.empty());
  const OccupancyGridMap wide = gapMap(9);
  const PlannedPath& path = planner.plan(wide, centre(19, 5), centre(19, 25));
  ASSERT_EQ(path.status, PlanStatus::Planned) << planStatusName(path.status);
  // Through the gap's middle cell (19, 15) (gap cells 15..23, wall cells 14 and 24): from
  // (19, 5) straight up, 20 cells = 1.0 m.
  EXPECT_NEAR(path.length, 1.0, 1e-9);
}

// Unknown block x 20..39, y 10..29 in a 60 × 40 map; start (5, 20), goal (55, 20);
// unknown-cost 3, no inflation. Straight through: 30 free + 20 unknown cells = 30 + 60 = 90
// cells of cost. Round the block (over y = 30 or under y = 9, mirror images): (5,20)→(20,30)
// [10√2 + 5] + 19 + (39,30)→(55,20) [10√2 + 6] = 20√2 + 30 = 58.284 cells = 2.9142 m, so the
// known detour wins. Its smoothed length lies between the taut string round the block's
// corners, √(14.5² + 9.5²) + 20 + √(15.5² + 9.5²) = 55.52 cells, and the raw 58.28 cells: at
// most 17 % longer than the straight 50 cells.
TEST(PathPlanner, AvoidsUnknownCellsWhenAKnownRouteExistsAtBoundedExtraLength) {
  OccupancyGridMap map = freeMap(60, 40);
  fill(map, 20, 10, 40, 30, kUnknown);
  PlanningParameters p = bare();
  p.unknownCost = 3.0;
  PathPlanner planner(p);
  const PlannedPath& path = planner.plan(map, centre(5, 20), centre(55, 20));
  ASSERT_EQ(path.status, PlanStatus::Planned);
  EXPECT_NEAR(path.rawCost, (20.0 * kSqrt2 + 30.0) * kRes, 1e-5);
  EXPECT_GE(path.length, 55.52 * kRes);
  EXPECT_LE(path.length, 58.29 * kRes);
  EXPECT_EQ(unknownCellsOnPath(planner, map, path.waypoints), 0);

  // Unknown as dear as free: straight through, 50 cells = 2.5 m, over 20 unknown cells.
  p.unknownCost = 1.0;
  PathPlanner indifferent(p);
  const PlannedPath& straight = indifferent.plan(map, centre(5, 20), centre(55, 20));
  EXPECT_NEAR(straight.length, 2.5, 1e-9);
  EXPECT_EQ(unknownCellsOnPath(indifferent, map, straight.waypoints), 20);

  // No known route (unknown band over the full height): unknown stays passable, straight on.
  OccupancyGridMap band = freeMap(60, 40);
  fill(band, 20, 0, 40, 40, kUnknown);
  PathPlanner through(bare());
  const PlannedPath& crossing = through.plan(band, centre(5, 20), centre(55, 20));
  ASSERT_EQ(crossing.status, PlanStatus::Planned);
  EXPECT_NEAR(crossing.length, 2.5, 1e-9);
}

// A block x 25..34, y 10..30 in a 60 × 41 map, mirror-symmetric about row 20: start (5, 20) and
// goal (55, 20) have two routes of equal cost, over and under.
OccupancyGridMap twoRoutes() {
  OccupancyGridMap map = freeMap(60, 41);
  fill(map, 25, 10, 35, 31, kOccupied);
  return map;
}

bool goesOver(const PlannedPath& path) {
  double sum = 0.0;
  for (const Eigen::Vector2d& w : path.waypoints) {
    sum += w.y() - centre(0, 20).y();
  }
  return sum > 0.0;
}

TEST(PathPlanner, ReplanningOnAnUnchangedMapGivesTheSamePath) {
  const OccupancyGridMap map = twoRoutes();
  PathPlanner planner(bare());
  const std::vector<Eigen::Vector2d> first =
      planner.plan(map, centre(5, 20), centre(55, 20)).waypoints;
  ASSERT_EQ(planner.last().status, PlanStatus::Planned);
  const PlannedPath& second = planner.plan(map, centre(5, 20), centre(55, 20));
  EXPECT_EQ(second.status, PlanStatus::Kept);
  ASSERT_EQ(second.waypoints.size(), first.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_TRUE(second.waypoints[i].isApprox(first[i])) << i;
  }
  // A planner without history finds the same path (the search is deterministic).
  PathPlanner fresh(bare());
  const PlannedPath& again = fresh.plan(map, centre(5, 20), centre(55, 20));
  ASSERT_EQ(again.waypoints.size(), first.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_TRUE(again.waypoints[i].isApprox(first[i])) << i;
  }
}

// The robot steps 2 cells towards the route it did not take: from (5, 18) the lower corner
// (24, 9) is [dx 19, dy 9: 9√2 + 10 = 22.73] away, the upper (24, 31) [dx 19, dy 13: 13√2 + 6
// = 24.38], so the other route is about 1.6 cells cheaper out of about 65 (2.5 %), less than
// replan-margin 10 %: the old path is kept, while a planner without history switches.
TEST(PathPlanner, HysteresisKeepsThePathAgainstASlightlyCheaperRoute) {
  const OccupancyGridMap map = twoRoutes();
  PathPlanner planner(bare());
  const bool over = goesOver(planner.plan(map, centre(5, 20), centre(55, 20)));
  const Eigen::Vector2d moved = centre(5, over ? 18 : 22);
  PathPlanner fresh(bare());
  ASSERT_NE(goesOver(fresh.plan(map, moved, centre(55, 20))), over);
  const PlannedPath& kept = planner.plan(map, moved, centre(55, 20));
  EXPECT_EQ(kept.status, PlanStatus::Kept);
  EXPECT_EQ(goesOver(kept), over);
  EXPECT_TRUE(kept.waypoints.front().isApprox(moved));  // it starts at the robot
  // With no margin the cheaper route wins at once.
  PlanningParameters eager = bare();
  eager.replanMargin = 0.0;
  PathPlanner noHysteresis(eager);
  noHysteresis.plan(map, centre(5, 20), centre(55, 20));
  EXPECT_NE(goesOver(noHysteresis.plan(map, moved, centre(55, 20))), over);
}

// The ball rolls 4 cells (0.2 m, beyond goal-tolerance 0.1 m) from (55, 20) towards the side the
// path takes, to (55, 16) or (55, 24): the previous path with its end moved there is no dearer
// than before (its last leg shortens from √(10² + 10²) = 14.1 to √(10² + 6²) = 11.7 cells), and
// no new path is 10 % cheaper than about 55 cells: it is kept, retargeted.
TEST(PathPlanner, AMovingGoalRetargetsTheKeptPath) {
  const OccupancyGridMap map = twoRoutes();
  PathPlanner planner(bare());
  const bool over = goesOver(planner.plan(map, centre(5, 20), centre(55, 20)));
  const Eigen::Vector2d rolled = centre(55, over ? 24 : 16);
  const PlannedPath& moved = planner.plan(map, centre(5, 20), rolled);
  EXPECT_EQ(moved.status, PlanStatus::Kept);
  EXPECT_EQ(goesOver(moved), over);
  EXPECT_TRUE(moved.waypoints.back().isApprox(rolled));
  // A goal that jumps behind the robot: the retargeted old path is far dearer than the new.
  const PlannedPath& jumped = planner.plan(map, centre(5, 20), centre(2, 20));
  EXPECT_EQ(jumped.status, PlanStatus::Planned);
  EXPECT_NEAR(jumped.length, 3.0 * kRes, 1e-9);
}

TEST(PathPlanner, ReplansWhenTheOldPathIsBlockedOrBeatenByTheMargin) {
  OccupancyGridMap map = twoRoutes();
  PathPlanner planner(bare());
  const bool over = goesOver(planner.plan(map, centre(5, 20), centre(55, 20)));
  // Close the taken side: a wall from the block to the map edge.
  if (over) {
    fill(map, 29, 31, 31, 41, kOccupied);
  } else {
    fill(map, 29, 0, 31, 10, kOccupied);
  }
  const PlannedPath& blocked = planner.plan(map, centre(5, 20), centre(55, 20));
  EXPECT_EQ(blocked.status, PlanStatus::Planned);
  EXPECT_TRUE(blocked.replanBlocked);
  EXPECT_NE(goesOver(blocked), over);
  // The block gone: the straight 50 cells (2.5 m) beat a detour of about 60 by far more than
  // 10 %, so the new path replaces the kept one.
  const OccupancyGridMap open = freeMap(60, 41);
  const PlannedPath& straight = planner.plan(open, centre(5, 20), centre(55, 20));
  EXPECT_EQ(straight.status, PlanStatus::Planned);
  EXPECT_FALSE(straight.replanBlocked);
  EXPECT_NEAR(straight.length, 2.5, 1e-9);
}

// Open 50 × 40 field, start (10, 10), goal (40, 30), robot radius 200 mm (no obstacle, so no
// repulsion). Steepest descent on the distance to the goal always prefers the diagonal while
// dy > 0 (diagonal to (a−1, b−1) is nearer than (a−1, b) or (a, b−1)): 20 diagonal steps to
// (30, 30), then straight; goal-tolerance 100 mm stops it 2 cells early at (38, 30): 28 steps,
// raw cost 20√2 + 8 = 36.28 cells = 1.8142 m. Smoothed to one segment ending at the goal:
// √(30² + 20²) = 36.056 cells = 1.8028 m.
TEST(PotentialField, ReachesTheGoalInAnOpenField) {
  const OccupancyGridMap map = freeMap(50, 40);
  PlanningParameters p;
  p.planner = PlanningParameters::Planner::PotentialField;
  PathPlanner planner(p);
  const PlannedPath& path = planner.plan(map, centre(10, 10), centre(40, 30));
  ASSERT_EQ(path.status, PlanStatus::Planned) << planStatusName(path.status);
  EXPECT_EQ(path.rawCells, 29);
  EXPECT_NEAR(path.rawCost, (20.0 * kSqrt2 + 8.0) * kRes, 1e-9);
  ASSERT_EQ(path.waypoints.size(), 2U);
  EXPECT_NEAR(path.length, std::sqrt(30.0 * 30.0 + 20.0 * 20.0) * kRes, 1e-9);
}

// A cup open away from the robot: walls x = 30 (y 10..30) with arms along y = 10 and y = 30
// back to x = 20. From (22, 20) towards (45, 20) every neighbour of the cup's bottom is farther
// or blocked: the descent stops inside (local minimum), A* walks out and round.
TEST(PotentialField, StopsInALocalMinimumWhereAStarFindsTheWayOut) {
  OccupancyGridMap map = freeMap(50, 41);
  fill(map, 30, 10, 31, 31, kOccupied);
  fill(map, 20, 10, 31, 11, kOccupied);
  fill(map, 20, 30, 31, 31, kOccupied);
  PlanningParameters p;
  p.robotRadius = 0.1;
  p.planner = PlanningParameters::Planner::PotentialField;
  PathPlanner field(p);
  const PlannedPath& stuck = field.plan(map, centre(22, 20), centre(45, 20));
  EXPECT_EQ(stuck.status, PlanStatus::LocalMinimum);
  ASSERT_FALSE(stuck.waypoints.empty());
  EXPECT_LT(stuck.waypoints.back().x(), centre(30, 20).x());  // still in the cup
  p.planner = PlanningParameters::Planner::AStar;
  PathPlanner astar(p);
  EXPECT_EQ(astar.plan(map, centre(22, 20), centre(45, 20)).status, PlanStatus::Planned);
}

// Wall x = 10 (all rows) in a 30 × 20 map, robot radius 200 mm (4 cells): cells x 6..14 are
// blocked ((d − 0.5) · 5 cm < 0.2 for d ≤ 4). A robot at (12, 10), 2 cells right of the wall,
// stands inside the inflation: it steps out to the nearest unblocked cell, (15, 10) (3 cells
// away, nearer than any other: (15, 9) is √10), then walks on to the goal (25, 10): waypoints
// robot, (15, 10), goal; length 3 + 10 cells = 0.65 m. A goal at (8, 5), left of the wall and
// inside its inflation, is approached as near as the robot fits: the search ends at (5, 5), 3
// cells away.
TEST(PathPlanner, StepsOutOfAnObstaclesInflationAndApproachesAGoalInside) {
  OccupancyGridMap map = freeMap(30, 20);
  fill(map, 10, 0, 11, 20, kOccupied);
  PlanningParameters p;
  p.robotRadius = 0.2;
  p.inflationMargin = 0.0;
  PathPlanner planner(p);
  const PlannedPath& out = planner.plan(map, centre(12, 10), centre(25, 10));
  ASSERT_EQ(out.status, PlanStatus::Planned) << planStatusName(out.status);
  EXPECT_TRUE(out.startMoved);
  ASSERT_EQ(out.waypoints.size(), 3U);
  EXPECT_TRUE(out.waypoints[1].isApprox(centre(15, 10)));
  EXPECT_NEAR(out.length, 13.0 * kRes, 1e-9);
  EXPECT_TRUE(std::isfinite(out.cost));
  // The same call again keeps that path (its cost is finite although it starts blocked).
  EXPECT_EQ(planner.plan(map, centre(12, 10), centre(25, 10)).status, PlanStatus::Kept);

  PathPlanner approach(p);
  const PlannedPath& near = approach.plan(map, centre(2, 5), centre(8, 5));
  ASSERT_EQ(near.status, PlanStatus::Planned) << planStatusName(near.status);
  EXPECT_TRUE(near.goalMoved);
  EXPECT_TRUE(near.waypoints.back().isApprox(centre(5, 5)));
  EXPECT_NEAR(near.length, 3.0 * kRes, 1e-9);
}

TEST(PathPlanner, RefusesBadInputWithItsReason) {
  OccupancyGridMap map = freeMap(20, 20);
  map.cell(15, 15).setValue(kOccupied);
  PathPlanner planner(bare());
  EXPECT_EQ(planner.plan(map, {std::nan(""), 0.1}, centre(5, 5)).status, PlanStatus::BadInput);
  EXPECT_EQ(planner.plan(map, centre(1, 1), {5.0, 0.1}).status, PlanStatus::OutsideMap);
  EXPECT_EQ(planner.plan(map, centre(1, 1), centre(15, 15)).status, PlanStatus::GoalBlocked);
  EXPECT_EQ(planner.plan(map, centre(15, 15), centre(1, 1)).status, PlanStatus::StartBlocked);
  EXPECT_EQ(planner.plan(map, centre(1, 1), centre(1, 1)).status, PlanStatus::GoalReached);
  EXPECT_EQ(planStatusName(PlanStatus::StartBlocked), "start-blocked");
  // The map is read only: the refused calls left it as it was.
  EXPECT_FLOAT_EQ(map.cell(15, 15).getValue(), kOccupied);
}

}  // namespace
}  // namespace grid
