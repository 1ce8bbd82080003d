# Thesis 7.4, experiment 1 (figure 7.4, table 7.6): the robot stands on the centre circle and
# observes; one obstacle and the ball are placed at random on the field (drawn from the seed,
# so each seed is one placement). Compare head behaviours over 60 s.
# Format: services/world/include/world/scenario.hpp. Units: mm, ms, rad.
name: experiment-1
seed: 741
duration: 60000
placement-clearance: 300
ball:
  random-region: [-2700, -1800, 2700, 1800]
robots:
  - name: robot-1
    team: 1
    id: 1
    pose: [-600, 0, 0]
objects:
  - {type: pole, name: obstacle, random-region: [-2700, -1800, 2700, 1800], radius: 100,
     height: 600}
