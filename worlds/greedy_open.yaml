name: greedy-open
description: >-
  Engine demo without walls: five greedy robots start grouped 6 units from a
  safety-motion evader among scattered obstacles; robot 2 fails at tick 200 and the
  evader is moved by hand at tick 400.
seed: 3
max_steps: 4000
obstacles:
  - circle: {center: [3, 1.5], radius: 0.6}
  - circle: {center: [5, -2], radius: 0.5}
  - box:    {center: [8, 1], size: [0.6, 2.5]}
robots:
  - {id: 1, pose: [0, 0, 0]}
  - {id: 2, pose: [0, 0.6, 0]}
  - {id: 3, pose: [0, -0.6, 0]}
  - {id: 4, pose: [-0.6, 0.3, 0]}
  - {id: 5, pose: [-0.6, -0.3, 0]}
evader:
  pose: [6, 0, 180]
  strategy: safety-motion
team:
  strategy: greedy
events:
  - {at: 200, fail: 2}
  - {at: 400, teleport_evader: [4, 4]}
