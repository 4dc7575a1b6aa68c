name: bcsla-fig7-env2
description: >-
  Seed 000 Fig. 7(b): steps to capture against the initial distance d for the four
  approaches in Simulation 2's environment 2. d is the evader's x (evader.pose[0]); the
  evader faces the robots (heading 180). A timeout at max_steps is a failure (a missing
  point in the figure). scripts/bcsla_fig7.sh runs the same experiment with the heading
  also varied by seed.
world: ../worlds/bcsla_sim2_env2.yaml
grid:
  team.strategy: [bcsla, bcslf, dsla, dslf]
  evader.pose[0]: [3, 5, 7, 9, 11, 13, 15]
seeds: {from: 1, count: 20}
