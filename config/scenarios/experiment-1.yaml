# Thesis 7.4, experiment 1 (figure 7.4, table 7.6): the robot stands on the centre circle and
# observes; one obstacle and the ball are placed at random on the field (drawn from the seed,
# so each seed is one placement). Compare head behaviours over 60 s. The robot is "observing the
# scenario" (figure 7.4): the ball is drawn only in front of it and outside every object's shadow
# as seen from it (placement: in-front-unshadowed, world::BallPlacementRule), a rule stated before
# the run, so that every seed is used.
# Format: services/world/include/world/scenario.hpp. Units: mm, ms, rad.
name: experiment-1
seed: 741
duration: 60000
placement-clearance: 300
ball:
  random-region: [-2700, -1800, 2700, 1800]
  placement: in-front-unshadowed
  seen-from: robot-1
robots:
  - name: robot-1
    team: 1
    id: 1
    pose: [-600, 0, 0]
objects:
  - {type: pole, name: obstacle, random-region: [-2700, -1800, 2700, 1800], radius: 100,
     height: 600}
