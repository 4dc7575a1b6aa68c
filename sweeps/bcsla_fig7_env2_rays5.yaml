name: bcsla-fig7-env2-rays5
description: >-
  The sensitivity of Fig. 7(b) to the sensor model: sweeps/bcsla_fig7_env2.yaml (the same
  worlds, approaches, d and heading draws, on its first 20 seeds: the sampled sensor costs
  about four times the exact one) with the sampled sensor, the nearest of 5
  rays per 40-degree sector, instead of the exact sector distance.
world: ../worlds/bcsla_sim2_env2.yaml
set: [sensor.model=rays, sensor.rays=5]
grid:
  team.strategy: [bcsla, bcslf, dsla, dslf]
  evader.pose[0]: [3, 5, 7, 9, 11, 13, 15]
randomize:
  evader.pose[2]: {uniform: [0, 360]}
seeds: {from: 1, count: 20}
record: [capture.robot_min_distance, capture.robot_max_distance, capture.evader_wall_clearance, capture.evader_obstacle_clearance]
