# Active gaze control parameters: thesis table 6.2 (6.3.5) under its names and units (mm, rad,
# [0;1], - for switches), then the choices the thesis leaves open. Converted to SI once, at load
# (libgaze/include/gaze/gaze_parameters.hpp); a value out of range or an unknown key refuses the
# whole file with a message naming the key and what is allowed. The table prints
# "Number-of-particles" and "Particle-start-max-dist" capitalised at the start of a table cell;
# the keys are lower case like every other key of tables 6.1 and 6.2.

# --- Table 6.2 ---------------------------------------------------------------------------------
# Default true: the map's own uncertainty (2.20) is the main source of where to look.
add-obstacles-map: true
# Default true: landmarks' entropy, coupled to the self-localization reliability (6.3.1).
add-static-model: true
# Default true: ball and teammates' entropy, coupled to their models' validity (6.3.1).
add-dynamic-model: true
# Default true: without the EntropyGridMap active gaze falls back to look_around.
generate-entropy-map: true
# Default false: inverts localization reliability and ball validity (table 6.2) for a simulator
# whose models are always perfect; gridgaze's world models both, so it stays off.
simulator-mode: false
# Default 10 (1..62; the ball and front particles come on top, 64 candidates at most): FOVE is
# linear in n, 10 leave room for distinct regions at 400 mm spacing; figure 6.11 shows 5.
number-of-particles: 10
# Default 500 mm: seeds lie within a ball's typical position error plus its neighbourhood.
particle-start-max-dist: 500
# Default 1.5 rad (beta_cost, 6.31): a target needing a pan turn of 86 deg or more from the
# current focus has weight 0; the far side is reached in two steps. On the 7.4 experiments it
# keeps the ball in view more often than 2.5 rad (86 vs 85 % and 79 vs 77 % validity) at the
# same coverage.
cost-max-pan-angle: 1.5
# Default 3500 mm (d_cost, 6.30): from the feet to the far end of the search space costs all.
cost-max-tilt-dist: 3500
# Default 400 mm: about two obstacle diameters, so that candidates are different views.
min-particle-dist: 400
# Default 0.02: cells weighted less are not worth a look (and are not offered to particles).
particle-weight-threshold: 0.02
# Default 1: the ball is the most dynamic object (6.3.3).
priority-ball: 1.0
# Default 0.5: landmarks matter when localization degrades, but less than the ball.
priority-landmarks: 0.5
# Default 0.3: teammates are also tracked by their own reports.
priority-teammodel: 0.3
# Default 4000 mm (d_space, 6.26): below the camera's 4.5 m maximum distance.
search-max-viewpoint-dist: 4000
# Default 2.6 rad (beta_space, 6.27): beyond the 1.9 rad pan limit, so that a gaze at the limit
# still counts (weight 0.27), falling linearly to 0.
search-opening-angle: 2.6

# --- Extras ----------------------------------------------------------------------------------
# Default true: entropy 2.20 through the look-up table of 7.1 (false: the exact function, for
# the with/without comparison of table 7.1).
entropy-lookup-table: true
# Default true: rank the candidates by field of view entropy (6.3.4); false reproduces the
# "without FOVE" run of 7.5.
use-fove: true
# Default false: FOVE weight 1 - delta clamped at 0 (6.36 as printed, errata); true: the Gaussian
# exp(-delta^2/2) the text names.
fove-gaussian-weight: false
# Default 0: opponents are "planned for the future" in 6.3.1.
priority-opponents: 0.0
# Default 0.3: the ball counts as "reliable" (6.3.3) while seen within the last ~2 s (the world's
# validity decays linearly over 3 s).
ball-particle-min-validity: 0.3
# Default 600 mm: the particle "in front of the robot" (6.3.3) looks at the next steps; 0: none.
front-particle-distance: 600
# Default 200 mm: the map is offered to the particles as the best cell of each 4 x 4 block (at
# 5 cm), so that the bearing of 6.27/6.31 is computed once per block; the weight changes by a few
# per cent across it. 0 offers every cell, as the thesis does.
particle-block-size: 200
# Default true: negative entropy at used targets, as the end of 6.3.4 proposes.
inhibition-of-return: true
# Default 0.6 bit: a fresh mark cancels most of an unknown cell's 1 bit, not all of it.
ior-entropy: 0.6
# Default 4000 ms: a few target choices (about 2 per second) stay inhibited; decays linearly.
ior-max-age: 4000
# Default 350 mm: one sigma, about the radius of a near field of view.
ior-radius: 350
# Default true: exclude gaze directions that show the robot's shoulders (8.1).
exclude-body: true
# Default 1.2 rad: from this |pan| on a shoulder enters the lower image ...
body-min-pan: 1.2
# Default 0.75 rad: ... and fills it from this tilt on (ground closer than 0.54 m).
body-min-tilt: 0.75
# Default 0.06 rad (3.4 deg): the head has reached a target within this in pan and in tilt.
target-reached-angle: 0.06
# Default 0 ms: the frame whose head angles show the target reached has its image in the map
# already, so the next target is chosen at once. On the 7.4 experiments (gridgaze-eval-sweep,
# 5 seeds each) 0 ms against 100 ms raises ball validity 86.5 -> 90.7 % (experiment 1) and
# 78.4 -> 80.8 % (experiment 2) on every seed, the front 99.0 -> 99.4 % and experiment 2's field
# 68.3 -> 70.0 %, experiment 1's field stays within its spread (64.4 -> 64.1 %); 33 ms lies
# between; 250 ms loses 5 % ball validity and 2 % field coverage.
target-dwell-time: 0
# Default 1500 ms: a target not reached by then is given up.
target-timeout: 1500
# Default 0.3 / 0.5: below 0.3 look_around runs until the reliability is back above 0.5.
localization-lost-reliability: 0.3
localization-recovered-reliability: 0.5
# Default 0.1 / 0.8: below 0.1 look_for_ball runs until the ball is seen again.
ball-lost-validity: 0.1
ball-recovered-validity: 0.8
