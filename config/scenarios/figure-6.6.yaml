# Thesis figures 6.6 and 6.7: a robot looks across the field; a small pylon in the opponent
# goal area stands right behind a big pylon in its line of sight and stays invisible (6.2).
# A teammate and another pylon complete the scene.
# Format: services/world/include/world/scenario.hpp. Units: mm, ms, rad.
name: figure-6.6
seed: 66
duration: 60000
ball:
  position: [-800, -1000]
robots:
  - name: robot-1
    team: 1
    id: 1
    pose: [-500, 400, 0]
    head: {pan: 0, tilt: 0.3}
  - name: robot-2
    team: 1
    id: 2
    pose: [-1800, -900, 0.5]
objects:
  - {type: pylon, name: pylon-near, relative-to: robot-1, position: [1200, 0], radius: 150,
     height: 450}
  - {type: pylon, name: pylon-hidden, relative-to: robot-1, position: [3100, 0], radius: 100,
     height: 300}
  - {type: pylon, name: pylon-own-half, position: [-1500, 1200]}
