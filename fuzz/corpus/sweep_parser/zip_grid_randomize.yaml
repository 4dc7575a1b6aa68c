name: fuzz-seed
world: ../worlds/greedy_arena.yaml
set: [max_steps=100]
zip:
  evader.pose[0]: [3, 5]
  evader.pose[1]: [4, 6]
grid:
  team.params.tau_deg: [5, 20]
randomize:
  evader.pose[2]: {uniform: [0, 360]}
  robots[*].pose: {jitter: [0.1, 0.1, 5]}
seeds: [1, 2, 3]
