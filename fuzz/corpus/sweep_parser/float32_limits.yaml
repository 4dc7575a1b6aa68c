name: fuzz-float32
world: ../worlds/greedy_arena.yaml
set: [robot_defaults.max_step=1e39, dt=1e38]
grid:
  obstacles[0].box.angle_deg: [1e308, -1e308]
  bounds: [[-1e8, -1e8, 1e8, 1e8]]
seeds: [4294967296, 0]
