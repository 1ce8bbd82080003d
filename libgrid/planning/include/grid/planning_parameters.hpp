// Parameters of path planning on the OccupancyGridMap (issue 19; thesis 8: free space "can be
// used for more robust path-planning", and the potential-field planner of 4.2 and 8) with their
// defaults, and the ParameterTable binding them to names and units (mm) as tables 6.1/6.2.
#pragma once

#include <optional>
#include <string>

#include "grid/parameter_table.hpp"

namespace grid {

// SI units inside (m); the table converts from mm. Cell classes come from the OccupancyGridMap's
// thresholds (grid_cell.hpp: occupied above 0.55, free below 0.45, unknown between).
struct PlanningParameters {
  enum class Planner { AStar, PotentialField };
  // planner: astar (A* on 8-connected cells, smoothed) or potential-field (steepest descent on
  // an attractive + repulsive potential, the planner the thesis' team uses on the sector model,
  // 4.2). Default astar: the potential field stops in local minima (a U-shaped obstacle).
  Planner planner = Planner::AStar;
  // robot-radius: a cell whose nearest occupied cell's edge is closer than this is blocked (the
  // robot's disc centred there would overlap it). 200 mm: half of teammate-diameter (400 mm), the
  // footprint a KidSize robot has in the DynamicMapObjectList.
  double robotRadius = 0.2;  // m
  // inflation-margin: beyond robot-radius the cost falls linearly from proximity-cost to 0 over
  // this distance, so a path keeps clear of obstacles where it can. 150 mm: three cells, about
  // the free-edge σ of 7.3 (60-120 mm), so the path stays out of the band where an obstacle's
  // edge may really be.
  double inflationMargin = 0.15;  // m
  // proximity-cost: extra cost per metre of a cell at the blocked edge (a free cell costs 1 per
  // metre). 2: a path accepts a detour of up to twice its length inside the margin to leave it.
  double proximityCost = 2.0;
  // unknown-cost: cost per metre of an unknown cell (free: 1). 3: a known detour is taken when
  // it is shorter than three times the unknown stretch it avoids; unknown space stays passable,
  // since most of the field is unknown before the gaze has swept it.
  double unknownCost = 3.0;
  // replan-margin: the path of the previous call is kept unless the new one is cheaper by this
  // fraction of the old one's cost (or the old one became blocked). 0.1: two
  // routes around an obstacle differ by a cell or two (2-3 %) as the robot walks; a real
  // shortcut (an obstacle gone) saves far more.
  double replanMargin = 0.1;  // [0;1]
  // goal-tolerance: a goal that moved farther than this since the previous call retargets the
  // previous path (its last waypoint becomes the new goal) before it competes with the new one;
  // the potential field counts as arrived this close. 100 mm: two cells.
  double goalTolerance = 0.1;  // m
  // repulsive-gain: potential at the blocked edge of the potential field, in metres of path to
  // the goal (U = distance to goal + gain (1 - c/range)^2 for a clearance c < range beyond
  // robot-radius). 300 mm: the robot keeps out of the margin unless it saves more than 0.3 m.
  double repulsiveGain = 0.3;  // m
  // repulsive-range: clearance beyond robot-radius where the repulsive potential ends. 300 mm.
  double repulsiveRange = 0.3;  // m
};

// "astar" / "potential-field".
std::string plannerName(PlanningParameters::Planner planner);
std::optional<PlanningParameters::Planner> plannerFromName(const std::string& name);

// Binds every numeric field of `parameters` to its name and unit with the allowed range (the
// table stores pointers into `parameters`, which must outlive it). `planner` is a name, not a
// number, and is read by loadPlanningParameters.
ParameterTable planningParameterTable(PlanningParameters& parameters);

// Loads `section` ("planning") of a YAML file / text into `parameters`: the key `planner`
// (astar | potential-field) and every key of planningParameterTable. All or nothing: a bad key,
// type, value or planner name throws grid::ParameterError listing every problem, and
// `parameters` keeps its values.
void loadPlanningParameterFile(PlanningParameters& parameters, const std::string& path,
                               const std::string& section = "planning");
void loadPlanningParameterText(PlanningParameters& parameters, const std::string& text,
                               const std::string& section = "planning",
                               const std::string& source = "text");

}  // namespace grid
