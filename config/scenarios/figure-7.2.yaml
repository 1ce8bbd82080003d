# Thesis figure 7.2 (7.2, validity of the occupancy grid map): three poles and a box as ground
# truth in front of a robot that stands and observes them.
# Format: services/world/include/world/scenario.hpp. Units: mm, ms, rad.
name: figure-7.2
seed: 72
duration: 60000
ball:
  position: [1500, -1500]
robots:
  - name: robot-1
    team: 1
    id: 1
    pose: [-1500, 0, 0]
    head: {pan: 0, tilt: 0.35}
objects:
  - {type: pole, name: pole-1, relative-to: robot-1, position: [1200, 500]}
  - {type: pole, name: pole-2, relative-to: robot-1, position: [1800, -300]}
  - {type: pole, name: pole-3, relative-to: robot-1, position: [2400, 700]}
  - {type: box, name: box-1, relative-to: robot-1, position: [1600, -1100], size: [500, 300],
     heading: 0.4, height: 300}
