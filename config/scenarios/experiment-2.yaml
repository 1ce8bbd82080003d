# Thesis 7.4, experiment 2 (table 7.7): the ball lies at the centre of the field, two obstacles
# are placed at random (one in each half, clear of the robot's path, drawn from the seed) and
# the robot walks a rectangle around the ball. Compare head behaviours over 60 s.
# Format: services/world/include/world/scenario.hpp. Units: mm, ms, rad.
name: experiment-2
seed: 742
duration: 60000
ball:
  position: [0, 0]
robots:
  - name: robot-1
    team: 1
    id: 1
    pose: [-1000, -800, 0]
    motion: {type: rectangle-around-ball, size: [2000, 1600]}
objects:
  - {type: pole, name: obstacle-1, random-region: [1400, -1700, 2600, 1700], radius: 100,
     height: 600}
  - {type: pole, name: obstacle-2, random-region: [-2600, -1700, -1400, 1700], radius: 100,
     height: 600}
