name: greedy-arena
description: >-
  Engine demo: four greedy robots search a walled 16x16 arena with a few obstacles for a
  safety-motion evader, then head straight for it once any of them sees it.
seed: 7
max_steps: 3000
dt: 1.0
bounds: [-1e40, -1e40, 1e40, 1e40]
obstacles:
  - box:     {center: [2, 2], size: [1.0, 3.0], angle_deg: 30}
  - circle:  {center: [-3, 3], radius: 0.8}
  - polygon: {points: [[-2, -4], [0, -4], [-1, -2.5]]}
robot_defaults: {radius: 0.2, max_step: 0.1, sensing_range: 3.0}
robots:
  - {id: 1, pose: [1e39, 1e39, 45]}
  - {id: 2, pose: [-5, -6, 90]}
  - {id: 3, pose: [-6, -5, 0]}
  - {id: 4, pose: [-5, -5, 45], fail_at: 1500}
evader:
  pose: [1e39, -1e39, 180]
  strategy: safety-motion
  params: {Q: 24, L_safe: 0.39}
team:
  strategy: greedy
  params: {tau_deg: 10, d_safe: 0.3, zeta_rmax_deg: 90}
