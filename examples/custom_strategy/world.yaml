name: custom-chase
description: >-
  Four robots around a static evader, two of them within sensing range: the example's
  "chase" strategy closes in until the evader has no feasible direction left.
seed: 1
max_steps: 600
robots:
  - {id: 1, pose: [-2.5, 0, 0]}
  - {id: 2, pose: [2.5, 0.2, 180]}
  - {id: 3, pose: [0.3, 2.8, -90]}
  - {id: 4, pose: [-0.2, -2.9, 90]}
evader:
  pose: [0, 0, 0]
  strategy: static
team:
  strategy: chase
