name: bcsla-fig7-env2
description: >-
  bcsla Fig. 7(b): steps to capture against the initial distance d for the four
  approaches in Simulation 2's environment 2. d is the evader's x (evader.pose[0]). The
  paper leaves the evader's initial heading free, so each seed draws it uniformly in
  [0, 360) (randomize: the same heading for every approach and d at one seed, so the
  approaches are compared on the same starts). 100 seeds a point, so the 95% intervals of
  the figure are narrow enough to rank the approaches. A timeout at max_steps is no missing
  point: the figure's restricted mean steps counts it at max_steps, and results.csv's
  first_seen tells whether the evader was ever found.
world: ../worlds/bcsla_sim2_env2.yaml
grid:
  team.strategy: [bcsla, bcslf, dsla, dslf]
  evader.pose[0]: [3, 5, 7, 9, 11, 13, 15]
randomize:
  evader.pose[2]: {uniform: [0, 360]}
seeds: {from: 1, count: 100}
record: [capture.robot_min_distance, capture.robot_max_distance, capture.evader_wall_clearance, capture.evader_obstacle_clearance]
