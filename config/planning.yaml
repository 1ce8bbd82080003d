# Path planning on the OccupancyGridMap (issue 19; thesis 8, 4.2), read with
# grid::loadPlanningParameterFile(parameters, path, "planning"). Lengths in mm, converted to m once
# at load. An unknown key, a wrong type, a value out of range or an unknown planner refuses the
# whole file with a message naming the key and the allowed range.
# Every value below is the default in libgrid/planning/include/grid/planning_parameters.hpp.
planning:
  # astar | potential-field. astar: A* on 8-connected cells, smoothed by line-of-sight
  # shortcutting; potential-field: steepest descent on distance-to-goal plus a repulsion from
  # obstacles (the team's planner on the sector model, 4.2), for comparison. Default astar: the
  # potential field stops in local minima.
  planner: astar
  # mm [0, 2000]; a cell whose nearest occupied cell's edge is closer is blocked. Default 200,
  # half of teammate-diameter (a KidSize robot's footprint).
  robot-radius: 200
  # mm [0, 5000]; beyond robot-radius the proximity cost falls linearly to 0 over this distance.
  # Default 150: about the free-edge sigma of 7.3 (60-120 mm).
  inflation-margin: 150
  # - [0, 100]; extra cost per metre at the edge of a blocked region (free space costs 1).
  # Default 2.
  proximity-cost: 2
  # - [1, 100]; cost per metre of an unknown cell (free: 1). Default 3: a known detour is taken
  # when shorter than three times the unknown stretch it avoids; unknown space stays passable.
  unknown-cost: 3
  # [0;1] [0, 1]; the previous path is kept unless a new one is cheaper by this fraction of its
  # cost (or it became blocked). Default 0.1: two routes around an obstacle differ by a cell or
  # two as the robot walks.
  replan-margin: 0.1
  # mm [0, 5000]; a goal that moved farther retargets the previous path (its last waypoint
  # becomes the new goal) before it competes with the new one; the potential field counts as
  # arrived this close. Default 100 (two cells).
  goal-tolerance: 100
  # mm [0, 100000]; potential-field repulsion at the blocked edge, in metres of path to the goal.
  # Default 300.
  repulsive-gain: 300
  # mm [1, 10000]; clearance beyond robot-radius where the repulsion ends. Default 300.
  repulsive-range: 300
