name: narrative-lilcs-sim2
description: >-
  lilcs Simulation 2 (Fig. 3): how often does a run tell the paper's story (robot 2
  fails, robot 1 chases the evader alone, robot 3 finds it and joins, robots 1 and 3 on the
  evader at the capture)? The world lilcs_sim2 as shipped (narrative: lilcs-sim2) at seeds
  1-50; nothing is drawn (no randomize), so what varies per seed is the strategies' own
  random streams: each robot's random search turns (alpha_s_deg) and the evader's random
  walk while it senses nothing. results.csv records narrative.happened (0/1) and the capture
  geometry (robot-evader distances over the robots not failed, the evader's clearance from
  the walls and the obstacle).
world: ../worlds/lilcs_sim2.yaml
seeds: {from: 1, count: 50}
record: [narrative.happened, narrative.capture_robot_min_distance, narrative.capture_robot_max_distance,
         narrative.evader_wall_clearance, narrative.evader_obstacle_clearance]
