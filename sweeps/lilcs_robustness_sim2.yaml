name: lilcs-robustness-sim2
description: >-
  Seed 001 robustness table (docs/results-lilcs.md), world lilcs_sim2: capture rate and
  median steps over 50 seeds for LILCS (local frames, no communication) and, for
  contrast, the global-frame BCSLA, without and with wheel slip. The same runs as
  scripts/lilcs_robustness.sh --seeds 50 --slip "0 0.05 0.2".
world: ../worlds/lilcs_sim2.yaml
grid:
  team.strategy: [lilcs, bcsla]
  team.params.slip_sigma: [0, 0.05, 0.2]
seeds: {from: 1, count: 50}
