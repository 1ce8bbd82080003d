# The default world of the three-robot team on loopback: team 1 (goalie, striker, defender)
# against three scripted opponents (team 2, not perceiving), with a ball that is moving at the
# start and gets kicked by both strikers and cleared by both goalies.
# Format: services/world/include/world/scenario.hpp. Units: mm, ms, rad.
name: team
seed: 1
duration: 600000
ball:
  position: [0, 0]
  velocity: [600, 300]
robots:
  - name: robot-1
    team: 1
    id: 1
    pose: [-2750, 0, 0]
    motion: {type: goalie, goal: own}
  - name: robot-2
    team: 1
    id: 2
    pose: [-1500, 800, 0]
    motion: {type: curve-approach, goal: own}
  - name: robot-3
    team: 1
    id: 3
    pose: [-1200, -900, 0]
    motion: {type: random-walk, region: [-2600, -1800, -300, 1800]}
  - name: opponent-1
    team: 2
    id: 1
    pose: [2750, 0, 3.14159]
    perceive: false
    motion: {type: goalie, goal: opponent}
  - name: opponent-2
    team: 2
    id: 2
    pose: [1200, -600, 3.14159]
    perceive: false
    motion: {type: curve-approach, goal: opponent, pause-after-kick: 4000}
  - name: opponent-3
    team: 2
    id: 3
    pose: [1500, 1000, 3.14159]
    perceive: false
    motion: {type: random-walk, region: [300, -1800, 2600, 1800]}
