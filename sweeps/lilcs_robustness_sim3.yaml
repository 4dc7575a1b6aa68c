name: lilcs-robustness-sim3
description: >-
  lilcs robustness table (docs/results-lilcs.md), world lilcs_sim3: capture rate and
  median steps over 50 seeds for LILCS (local frames, no communication) and, for
  contrast, the global-frame BCSLA, without and with wheel slip. The positions are the
  paper's layout; what it leaves free is drawn per seed (randomize): the evader's initial
  heading, uniform in [0, 360), and each robot's initial heading, within 10 degrees of the
  world's. Both approaches and every slip see the same draws at one seed.
world: ../worlds/lilcs_sim3.yaml
grid:
  team.strategy: [lilcs, bcsla]
  team.params.slip_sigma: [0, 0.05, 0.2]
randomize:
  evader.pose[2]: {uniform: [0, 360]}
  robots[*].pose: {jitter: [0, 0, 10]}
seeds: {from: 1, count: 50}
