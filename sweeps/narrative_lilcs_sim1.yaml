name: narrative-lilcs-sim1
description: >-
  lilcs Simulation 1 (Figs 1-2): how often does a run tell the paper's story (robot 4
  searches while robots 1-3 pursue, robot 3 loses the evader behind the pillar and pursues
  again, then all four pursue, capture)? The world lilcs_sim1 as shipped (narrative:
  lilcs-sim1) at seeds 1-50; nothing is drawn (no randomize), so what varies per seed is the
  strategies' own random streams: each robot's random search turns (alpha_s_deg) and the
  evader's random walk while it senses nothing. results.csv records narrative.happened (0/1)
  and the capture geometry (robot-evader distances, the evader's clearance from the walls
  and the obstacle).
world: ../worlds/lilcs_sim1.yaml
seeds: {from: 1, count: 50}
record: [narrative.happened, narrative.capture_robot_min_distance, narrative.capture_robot_max_distance,
         narrative.evader_wall_clearance, narrative.evader_obstacle_clearance]
