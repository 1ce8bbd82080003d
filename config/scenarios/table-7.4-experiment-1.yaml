# Thesis table 7.4, experiment 1 (7.3, accuracy of the occupancy grid map): a pole placed at
# Δx = 1500 mm, Δy = 0 mm relative to a robot that does not move. The head starts looking at
# the pole's base (lookAt of the camera model); the radius is subtracted from the errors.
# Format: services/world/include/world/scenario.hpp. Units: mm, ms, rad.
name: table-7.4-experiment-1
seed: 741
duration: 60000
ball:
  position: [-2500, -1500]
robots:
  - name: robot-1
    team: 1
    id: 1
    pose: [-1500, 0, 0]
    head: {pan: 0, tilt: 0.3218}
objects:
  - {type: pole, name: pole, relative-to: robot-1, position: [1500, 0], radius: 50, height: 600}
