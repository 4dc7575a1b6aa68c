name: narrative-bcsla-sim1
description: >-
  bcsla Simulation 1 (Fig. 5): how often does a run tell the paper's story (search,
  surround at the first sighting, robot 4 failing mid-pursuit while the others besiege
  (surround or predict, none in catch yet), the others besieging and shrinking to catch,
  capture)? The world bcsla_sim1 as shipped
  (narrative: bcsla-sim1) at seeds 1-50; nothing is drawn (no randomize), so what varies
  per seed is the strategies' own random streams: the robots' random search turns (tau_deg)
  and the evader's random walk while it senses nothing. Robot 4 still fails at tick 420, so
  the seed decides which stage of the hunt the failure falls in. results.csv records
  narrative.happened (0/1) and the capture geometry (robot-evader distances over the robots
  not failed, the evader's clearance from the walls and the obstacles).
world: ../worlds/bcsla_sim1.yaml
seeds: {from: 1, count: 50}
record: [narrative.happened, narrative.capture_robot_min_distance, narrative.capture_robot_max_distance,
         narrative.evader_wall_clearance, narrative.evader_obstacle_clearance]
