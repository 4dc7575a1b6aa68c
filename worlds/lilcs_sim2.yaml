name: lilcs-sim2
description: >-
  Seed 001, Simulation 2 (Fig. 3), robustness: three LILCS robots. Robots 1 and 2 see the
  evader and pursue from tick 1; robot 3 starts 6.7 away and searches. Robot 2 becomes
  dysfunctional at tick 38 and stays for good at P1 = (-0.32, 0.21); robot 1 chases the
  evader alone (ticks 38-137) until robot 3 finds it at tick 138. Robots 1 and 3 close in
  (catch from ticks 288 and 290) and capture it at tick 299 (seed 1), far from P1.
seed: 1
max_steps: 3000
bounds: [-8, -8, 8, 8]
obstacles:
  - circle: {center: [-5.0, 2.6], radius: 0.9}
robots:
  - {id: 1, pose: [0.8, -4.1, 280]}
  - {id: 2, pose: [2.0, -2.5, 144], fail_at: 38}
  - {id: 3, pose: [6.5, -3.2, 338]}
evader:
  pose: [0, -1.6, 0]
  strategy: safety-motion
team:
  strategy: lilcs
