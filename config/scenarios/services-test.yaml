# The multi-process test of the DDS services (tests/services): three robots of team 1 that
# stand still, each with a pole 1.3 m in front of it, and a ball lying off to the side, so that
# every robot's map has an obstacle it must find and the ground truth does not move.
# Format: services/world/include/world/scenario.hpp. Units: mm, ms, rad.
name: services-test
seed: 7
duration: 600000
ball:
  position: [0, 1500]
robots:
  - name: robot-1
    team: 1
    id: 1
    pose: [-2000, 1000, 0]
  - name: robot-2
    team: 1
    id: 2
    pose: [-2000, -1000, 0]
  - name: robot-3
    team: 1
    id: 3
    pose: [1200, 0, 3.14159]
objects:
  - {type: pole, name: pole-1, relative-to: robot-1, position: [1300, 0]}
  - {type: pole, name: pole-2, relative-to: robot-2, position: [1300, 200]}
  - {type: pole, name: pole-3, relative-to: robot-3, position: [1300, -300]}
