name: lilcs-robustness-sim3-rays5
description: >-
  The sensitivity of the LILCS robustness table to the sensor model:
  sweeps/lilcs_robustness_sim3.yaml (the same world, strategies, slip, seeds and draws) with
  the sampled sensor, the nearest of 5 rays per 40-degree sector.
world: ../worlds/lilcs_sim3.yaml
set: [sensor.model=rays, sensor.rays=5]
grid:
  team.strategy: [lilcs, bcsla]
  team.params.slip_sigma: [0, 0.05, 0.2]
randomize:
  evader.pose[2]: {uniform: [0, 360]}
  robots[*].pose: {jitter: [0, 0, 10]}
seeds: {from: 1, count: 50}
