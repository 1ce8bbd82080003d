# Occupancy grid map generation of one robot (thesis 6.2, table 6.1), read by the mapper service
# with grid::loadParameterFile(table, path, "mapping"). Names and units are the thesis' (mm, ms);
# gridgaze converts them to SI once, at load. An unknown key, a wrong type or a value out of range
# refuses the whole file with a message naming the key and the allowed range.
# Every value below is the default in libgrid/include/grid/mapping_parameters.hpp.
mapping:
  # --- Table 6.1 ---------------------------------------------------------------------------
  # enables adding DynamicMapObjectList into OccupancyGridMap (Bayes, 6.2). Default true.
  add-dynamic-model: true
  # enables adding ObstacleGridMap into OccupancyGridMap (the copy that starts it). Default true;
  # off, the OccupancyGridMap starts at unknown (0.5) and shows the object lists only.
  add-obstacles-map: true
  # enables adding StaticMapObjectList (goals, poles) into OccupancyGridMap, written over it.
  # Default true.
  add-static-model: true
  # enables updating ObstacleGridMap from obstacle percepts. Default true.
  generate-obstacles-map: true
  # enables generating OccupancyGridMap every frame; off, it keeps its last content. Default true.
  generate-occupancy-map: true
  # ms [0, 600000]; max age of data from teammates (poses, shared grids, opponents) in the
  # DynamicMapObjectList. Default 3000: team messages come at 2-5 Hz, so about ten lost messages.
  max-teammodel-age: 3000
  # enables clearing ObstacleGridMap before each update (only the current frame, as figure 6.5c).
  # Default false.
  clear-before-update: false
  # enables aging of cells not updated in a frame (6.2). Default true.
  do-aging: true
  # mm [0, 10000]; an obstacle percept is drawn only when the preceding scanline's obstacle
  # percept lies within this distance (outlier filter, 6.1.6); 0 switches the filter off.
  # Default 200: neighbouring scanlines on one object are a few cm apart, an outlier of figure
  # 5.1a lands at least 0.5 m behind its object.
  filter-max-obstacle-within-distance: 200
  # keep ObstacleGridMap as it is (not updated, not aged) while generate-obstacles-map is off;
  # false clears it instead. Default true.
  keep-last-state: true
  # ms [1, 600000]; t_max of 6.2: a cell not updated for this long is reset to unknown.
  # Default 5000: an active gaze sweeps the surroundings in 2-3 s (7.4). Kept on the sweep's
  # evidence: 8000 adds only 1 point of field observed for the standing robot of table 7.6 (the
  # thesis' static scene) and 9 for the walking one of 7.7 (at max-beam-length 3500), at the
  # cost of obstacles 60 % staler: an opponent walking 0.3 m/s moves 2.4 m in 8 s.
  max-age: 5000
  # mm [0, 20000]; cells farther from the robot are not updated as free. Default 3500, equal to
  # max-obstacle-distance: free space reaches as far as an obstacle would still be drawn to
  # contradict it; a pixel covers two to three 5 cm cells there. Evidence (gridgaze-eval-sweep
  # on the report's 5 seeds, 60 s runs, max-age 5000): 3000 -> 3500 raises field observed of
  # active gaze 64 -> 74 % (table 7.6) and 70 -> 78 % (7.7), the team's union 81 -> 88 %, with
  # 7.3's occupied and free sigma within 1 mm (seed spread 5-12 mm) and no phantom (7.2); ball
  # validity of active gaze drops 1-2 points (within about one seed sd). 4000 would see more
  # (78 / 82 / 94 %) but mark free the noisy base points of obstacles beyond
  # max-obstacle-distance, which nothing contradicts.
  max-beam-length: 3500
  # mm [0, 20000]; obstacle percepts farther away are not drawn as occupied (their free beam
  # still is). Default 3500: at 3.5 m, 0.3 deg of tilt error moves a base point by 0.35 m.
  max-obstacle-distance: 3500

  # --- Extra keys (the thesis leaves these open) -----------------------------------------------
  # mm [10, 500]; cell edge of ObstacleGridMap and OccupancyGridMap. Default 50 (7.1-7.3);
  # the carpet of 7.4 m x 5.4 m is then 148 x 108 cells.
  map-resolution: 50
  # - [0.1, 1000]; c_max of CountGridCell (6.5). Default 10: a cell flips after about a third
  # of a second of contrary evidence at 30 Hz.
  max-count: 10
  # use the CountGridCell of the thesis exactly: occupancy (6.3) is the ratio of the counts (one
  # faint count makes a cell certain) and any update restores full reliability. For reproducing
  # the thesis' experiments. Default true for now (the Beta-prior cell of prior-count slowed a
  # restarted mapper's recovery from 1.6 s to 9-12 s; see MappingParameters): false selects it.
  thesis-occupancy: true
  # - [0.01, 1000]; counts (the unit of max-count, free-count, occupied-count): the pseudo-count
  # the Beta prior adds to each counter, p = rel (c_occ + a)/(c_free + c_occ + 2a) + (1 - rel)/2,
  # with the reliability raised by each update's count w: rel' = rel + min(1, w)(1 - rel).
  # Default 1 (uniform prior): about one full-weight observation makes a cell read free (1/3) or
  # occupied (2/3); a glimpse of count 0.05 leaves it at 0.4994; max-count bounds it to
  # [1/12, 11/12].
  prior-count: 1
  # mm [1, 50000]; d_max of the beam's linear measurement reliability (6.9). Default 5000, so a
  # free cell at max-beam-length still counts 0.4.
  max-trusted-distance: 5000
  # - [0, 100]; count a beam adds to a free cell at the robot, before 6.9 and the localization
  # reliability. Default 1.
  free-count: 1
  # - [0, 100]; count at the mean of an obstacle percept's Gaussian. Default 1.
  occupied-count: 1
  # [0;1] [0.01, 0.9999]; chi-square(2) probability of the drawn Gaussian ellipse (6.21).
  # Default 0.95: out to 2.45 sigma, where the weight has fallen to 0.05.
  gaussian-quantile: 0.95
  # mm [1, 1000]; floor of both sigma of an obstacle Gaussian: a head at rest has sigma ~ 0 and
  # the covariance would be singular. Default 25 (half a cell).
  min-std-dev: 25
  # mm [1, 1000]; Gaussians wider than this (geometric mean of their sigma) get a lower peak,
  # sigma_ref^2 / (sigma1 sigma2): on fast head movements a smeared percept spreads its evidence
  # instead of building a wall (6.1.6, 4.2). Default 50 (one cell): a percept of a head at rest
  # keeps the full count out to 2.4 m.
  reference-std-dev: 50
  # a free beam's cell d from the robot counts min(1, reference-std-dev / (d tan sigma_pan)), as
  # an obstacle Gaussian's peak falls with its width: the beams of an image turned by a fast pan
  # must not clear a thin obstacle whose own percepts that image could not place. Default true.
  free-beam-lateral-scaling: true
  # - [0, 100]; least Gaussian evidence (count, after scaling by the localization reliability) a
  # cell takes as occupied; a percept whose peak is below it draws no Gaussian. Default 0.2: a
  # sharp Gaussian reaches out to 1.8 sigma; a percept with sigma1 sigma2 > 5 sigma_ref^2 draws
  # none. The prior-count keeps one faint count from making a cell occupied, but faint tails of a
  # pole seen at 30 Hz still add up over frames: at 0, table 7.5's occupied sigma grows
  # 47 -> 56 mm (experiment 2) and the free-edge sigma by 17-31 mm, whatever the prior.
  min-occupied-count: 0.2
  # ms [0, 60000]; after a localization jump, map updates wait until the pose has been
  # consistent this long (6.2.1). Default 1000.
  pose-settle-time: 1000
  # mm [1, 100000]; a frame-to-frame pose change beyond this counts as a localization jump even
  # when not flagged. Default 300 (walking is 1 cm per frame).
  pose-jump-distance: 300
  # rad [0.001, 6.3]; the same for the heading. Default 0.5.
  pose-jump-angle: 0.5
  # draw the ball model into the OccupancyGridMap. Default false: the thesis' dynamic list draws
  # teammates (figure 6.7c); the ball is in it for its entropy (6.3.1) either way.
  draw-ball: false
  # mm [10, 2000]; footprint of a teammate drawn into the OccupancyGridMap. Default 400.
  teammate-diameter: 400
