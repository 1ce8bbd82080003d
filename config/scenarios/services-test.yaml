# The multi-process test of the DDS services (tests/services): three robots of team 1 that
# stand still, each with a pole in front of it, and a ball lying off to the side, so that every
# robot's map has an obstacle it must find and the ground truth does not move. pole-3 stands
# 0.7 m straight behind robot-1, where robot-1's camera can never look (pan limit 1.9 rad plus
# half the opening angle), but 1.5 m in front of robot-3: it reaches robot-1's OccupancyGridMap
# only through robot-3's team share. robot-2 faces away from it too (bearing 2.7 rad), so that
# when robot-3 is killed nothing else keeps pole-3 in robot-1's map (a head left pointing there
# by a killed gaze service once did). robot-4 of team 2 (id 1, like robot-1) is the other team
# on the same network: its own gridgaze-world (--team 2) and mapper must never mix with team 1.
# The world's idealised camera (issue 15): these tests check the services (processes, DDS,
# faults, hostile peers), and their map checks (a robot's pole occupied, a teammate's share
# showing a hidden pole) were derived on the camera whose errors the sensor model assumes; the
# realistic camera's misses and false points would make them about the mapping instead.
# Format: services/world/include/world/scenario.hpp. Units: mm, ms, rad.
name: services-test
camera: idealised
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
    pose: [-2000, -1000, -0.8]
  - name: robot-3
    team: 1
    id: 3
    pose: [-2700, -500, 1.5708]
  - name: robot-4
    team: 2
    id: 1
    pose: [1500, -1200, 3.14159]
objects:
  - {type: pole, name: pole-1, relative-to: robot-1, position: [1300, 0]}
  - {type: pole, name: pole-2, relative-to: robot-2, position: [1300, 200]}
  - {type: pole, name: pole-3, relative-to: robot-3, position: [1500, 0]}
  - {type: pole, name: pole-4, relative-to: robot-4, position: [1300, 0]}
