name: bcsla-sim1
description: >-
  BCSLA paper, Simulation 1 (Fig. 5, robustness): four BCSLA robots start grouped in the
  lower-left corner of a walled 20x20 arena with three obstacles; the safety-motion evader
  starts in the upper-right corner, out of sight. The robots disperse and search; robot 4
  becomes dysfunctional at tick 420 (fail_at), stops and becomes a static obstacle. The
  paper narrates this failure in the middle of the pursuit; with the shipped seed 7 and
  the exact sensor the team is still searching at tick 420: the three others find the
  evader at tick 1149, surround it, lose it once (predict, then search), find it again,
  shrink to catch from tick 1835 and capture it at tick 2049. Other seeds change the
  search, so the failure falls at another stage of the hunt.
# every run is judged against Fig. 5's story (summary.json narrative); seed 7 does not tell it
narrative: bcsla-sim1
seed: 7
max_steps: 4000
dt: 1.0
bounds: [-10, -10, 10, 10]
obstacles:
  - box:     {center: [2, 3], size: [1.0, 3.0], angle_deg: 20}
  - circle:  {center: [-3, 4], radius: 0.8}
  - polygon: {points: [[-1, -5], [1, -5], [0, -3.5]]}
robot_defaults: {radius: 0.2, max_step: 0.1, sensing_range: 3.0}
robots:
  - {id: 1, pose: [-8, -8, 45]}
  - {id: 2, pose: [-7, -8, 90]}
  - {id: 3, pose: [-8, -7, 0]}
  - {id: 4, pose: [-7, -7, 45], fail_at: 420}
evader:
  pose: [5, 5, 180]
  strategy: safety-motion
  params: {Q: 24, L_safe: 0.39}
team:
  strategy: bcsla
  params: {tau_deg: 10, r_s: 2.0, r_c: 0.5, k_d: 0.75, k_as: 0.9, n_prediction: 20,
           zeta_rmax_deg: 90, d_safe: 0.3}
