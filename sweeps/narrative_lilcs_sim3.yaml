name: narrative-lilcs-sim3
description: >-
  lilcs Simulation 3 (Figs 4-5): how often does a run tell the paper's story (the evader
  moved by hand at tick 51 is lost by every robot that had it, robot 3 among them; robot 3
  re-finds it first, then robots 1 and 2 find it; all on it at the capture)? The world lilcs_sim3 as shipped (narrative: lilcs-sim3)
  at seeds 1-50; nothing is drawn (no randomize), so what varies per seed is the
  strategies' own random streams: each robot's random search turns (alpha_s_deg) and the
  evader's random walk while it senses nothing. results.csv records narrative.happened (0/1)
  and the capture geometry (robot-evader distances, the evader's clearance from the walls;
  the world has no obstacles, so that column stays empty).
world: ../worlds/lilcs_sim3.yaml
seeds: {from: 1, count: 50}
record: [narrative.happened, narrative.capture_robot_min_distance, narrative.capture_robot_max_distance,
         narrative.evader_wall_clearance, narrative.evader_obstacle_clearance]
