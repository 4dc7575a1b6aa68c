name: ddr-increase
description: "DDR paper, Simulation 2: the DDR increases the distance from L = 2 to L_goal = 3.0 (epsilon 0.2) against the paper's evader (u2* while the DDR aligns, then approaching radially)"
# the run is judged against Simulation 2's story (summary.json narrative); it tells it, whatever the seed
narrative: ddr-sim2
seed: 1
dt: 0.0001                # s per tick: the paper gives none (C8 in docs/decisions.md); runs at 1e-3 and 2e-5 s agree with it to within a 1e-3 s tick (docs/results-ddr.md), and 1e-4 s times the alignment and the band to 0.1 ms
max_steps: 100000         # 10 s
robots:
  # L = 2, phi = 0, theta_p = 40 deg, so delta = 40 deg; sensing_range: the paper assumes full observation
  - {id: 1, pose: [3.0, 0.0, 40], kinematics: differential, v_max: 1.0, b: 1.0, radius: 0.2, sensing_range: 100}
evader:
  pose: [1.0, 0.0, 0]
  kinematics: omni
  v_max: 0.5
  radius: 0.2
  sensing_range: 100
  strategy: ddr-optimal
  params: {radial: -1}    # toward the DDR (u2 = phi) while it moves
team:
  strategy: ddr-bounded
  params: {L_goal: 3.0, epsilon: 0.2, stop_tolerance: 0.001}
