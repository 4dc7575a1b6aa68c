name: lilcs-sim3
description: >-
  LILCS paper, Simulation 3 (Fig. 4-5), adaptability: three LILCS robots. At first only robot
  3 sees the evader (pursue from tick 1); robot 2 finds it at tick 11 and the two
  cooperate (ticks 11-50). At tick 51 the evader is moved by hand to (3, -2), out of every
  robot's sight: robots 2 and 3 predict in vain for step_predict = 20 ticks (51-70) and
  return to search at tick 71. With seed 1 and the exact sensor robot 1 (searching since
  the start) finds it at tick 87 and chases it alone (catch from tick 233); robot 2 finds
  it again at tick 508 and the two capture it at tick 522; robot 3 never sees it again
  (5.2 away at the capture). The paper has all three robots re-find the evader.
# every run is judged against Figs 4-5's story (summary.json narrative); seed 1 does not tell it
narrative: lilcs-sim3
seed: 1
max_steps: 3000
bounds: [-8, -8, 8, 8]
robots:
  - {id: 1, pose: [5.5, -6.0, 278]}
  - {id: 2, pose: [-6.1, 0.8, 313]}
  - {id: 3, pose: [-2.0, 2.8, 235]}
evader:
  pose: [-2.3, 0.5, 270]
  strategy: safety-motion
team:
  strategy: lilcs
events:
  - {at: 51, teleport_evader: [3.0, -2.0]}
