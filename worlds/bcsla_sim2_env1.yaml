name: bcsla-sim2-env1
description: >-
  BCSLA paper, Simulation 2 (Figs 6-7), environment 1, no boundary: sparse clutter: 100 small obstacles (circles and boxes, radius 0.3-1.0) scattered over the 50x50 square around the start, about 4% of its area.
  Obstacles were placed once by a seeded uniform draw with gaps of at least 0.7 (wide
  enough for a robot) and are fixed in this file; the strip |y| < 0.9, -2 < x < 17 is kept
  clear. Four robots start grouped around the origin facing +x; the evader starts at
  distance d from the group's centre on the +x axis: sweep d with
  --set evader.pose=[d,0,H] (the shipped pose is d = 6, H = 180, facing the robots;
  sweeps/bcsla_fig7_env1.yaml uses d = 3..15 and draws H per seed). There are
  no walls, so an evader that breaks away into the open may never be caught: the run then
  ends as a timeout at max_steps (the step cap that counts as a failure, A13 in docs/decisions.md).
seed: 1
max_steps: 4000
dt: 1.0
obstacles:
  - box:    {center: [-2.38, 2.99], size: [1.33, 0.56], angle_deg: 160}
  - circle: {center: [-15.77, 0.60], radius: 0.74}
  - circle: {center: [14.65, -20.29], radius: 0.51}
  - box:    {center: [-20.47, 15.48], size: [1.10, 0.79], angle_deg: 43}
  - circle: {center: [-22.91, 24.11], radius: 0.98}
  - circle: {center: [7.70, 5.78], radius: 0.41}
  - box:    {center: [-24.25, 1.42], size: [0.48, 0.19], angle_deg: 47}
  - circle: {center: [-15.49, -12.90], radius: 0.32}
  - circle: {center: [-1.80, -2.97], radius: 0.89}
  - box:    {center: [0.96, 7.01], size: [0.91, 0.52], angle_deg: 150}
  - circle: {center: [8.12, -2.13], radius: 0.49}
  - circle: {center: [24.88, 24.78], radius: 0.89}
  - box:    {center: [10.39, -9.24], size: [0.65, 0.27], angle_deg: 142}
  - circle: {center: [-10.55, -21.49], radius: 0.84}
  - circle: {center: [-4.98, 17.33], radius: 0.57}
  - box:    {center: [22.90, 17.37], size: [0.42, 0.29], angle_deg: 73}
  - circle: {center: [-14.51, 20.51], radius: 0.63}
  - circle: {center: [24.02, -5.13], radius: 0.35}
  - box:    {center: [6.47, 13.93], size: [0.68, 0.31], angle_deg: 3}
  - circle: {center: [-20.64, -8.37], radius: 0.97}
  - circle: {center: [12.90, -19.10], radius: 0.47}
  - box:    {center: [-19.95, -22.01], size: [1.20, 0.98], angle_deg: 123}
  - circle: {center: [-16.12, 2.96], radius: 0.61}
  - circle: {center: [-15.47, 11.59], radius: 0.39}
  - box:    {center: [7.19, -19.17], size: [0.83, 0.35], angle_deg: 174}
  - circle: {center: [15.17, -9.79], radius: 0.92}
  - circle: {center: [-14.46, -5.29], radius: 0.90}
  - box:    {center: [-8.55, -10.18], size: [0.49, 0.36], angle_deg: 91}
  - circle: {center: [-20.49, 4.14], radius: 0.47}
  - circle: {center: [5.06, -6.41], radius: 0.62}
  - box:    {center: [22.96, -0.81], size: [0.98, 0.69], angle_deg: 91}
  - circle: {center: [18.33, -15.86], radius: 0.41}
  - circle: {center: [20.42, 15.89], radius: 0.47}
  - box:    {center: [5.18, -3.93], size: [0.52, 0.20], angle_deg: 34}
  - circle: {center: [10.23, -12.15], radius: 0.88}
  - circle: {center: [4.82, -10.33], radius: 0.42}
  - box:    {center: [11.02, -21.56], size: [0.64, 0.24], angle_deg: 19}
  - circle: {center: [2.97, 17.62], radius: 0.73}
  - circle: {center: [-10.99, 20.87], radius: 0.44}
  - box:    {center: [-24.17, -11.54], size: [0.86, 0.53], angle_deg: 99}
  - circle: {center: [-21.98, -16.19], radius: 0.56}
  - circle: {center: [3.61, -18.42], radius: 0.55}
  - box:    {center: [19.55, 24.02], size: [1.06, 0.46], angle_deg: 102}
  - circle: {center: [9.56, 4.22], radius: 0.40}
  - circle: {center: [-23.25, -24.11], radius: 0.94}
  - box:    {center: [10.05, 23.14], size: [0.44, 0.20], angle_deg: 33}
  - circle: {center: [-9.05, 24.97], radius: 0.35}
  - circle: {center: [2.30, 11.85], radius: 0.93}
  - box:    {center: [11.85, 10.18], size: [1.20, 1.02], angle_deg: 151}
  - circle: {center: [20.75, -7.41], radius: 0.78}
  - circle: {center: [20.04, 18.56], radius: 0.59}
  - box:    {center: [14.53, 18.17], size: [0.98, 0.40], angle_deg: 167}
  - circle: {center: [5.44, -20.99], radius: 0.75}
  - circle: {center: [24.67, 18.99], radius: 0.81}
  - box:    {center: [-5.58, 11.75], size: [0.99, 0.82], angle_deg: 11}
  - circle: {center: [-2.97, 16.92], radius: 0.36}
  - circle: {center: [12.51, -23.51], radius: 0.72}
  - box:    {center: [-0.95, -13.49], size: [1.10, 0.82], angle_deg: 83}
  - circle: {center: [-12.21, -24.43], radius: 0.51}
  - circle: {center: [8.91, -14.87], radius: 0.42}
  - box:    {center: [20.29, 8.00], size: [0.85, 0.50], angle_deg: 59}
  - circle: {center: [-0.18, 16.85], radius: 0.89}
  - circle: {center: [-16.54, -2.47], radius: 0.49}
  - box:    {center: [-0.31, -9.23], size: [1.24, 0.71], angle_deg: 93}
  - circle: {center: [24.10, -2.38], radius: 0.35}
  - circle: {center: [-23.43, 18.64], radius: 0.33}
  - box:    {center: [14.58, -24.04], size: [0.55, 0.20], angle_deg: 108}
  - circle: {center: [-2.26, -23.76], radius: 0.88}
  - circle: {center: [-13.13, -17.96], radius: 0.33}
  - box:    {center: [-16.07, -24.46], size: [0.88, 0.69], angle_deg: 126}
  - circle: {center: [10.71, -16.05], radius: 0.49}
  - circle: {center: [-7.71, 9.87], radius: 0.66}
  - box:    {center: [14.60, 20.31], size: [0.51, 0.30], angle_deg: 33}
  - circle: {center: [21.63, 11.12], radius: 0.39}
  - circle: {center: [-2.32, 6.28], radius: 0.94}
  - box:    {center: [-6.16, 3.44], size: [1.28, 0.72], angle_deg: 133}
  - circle: {center: [14.84, 22.21], radius: 0.62}
  - circle: {center: [15.92, 7.08], radius: 0.80}
  - box:    {center: [23.87, 1.85], size: [1.19, 0.53], angle_deg: 35}
  - circle: {center: [-8.98, 20.50], radius: 0.90}
  - circle: {center: [-7.57, -20.86], radius: 0.61}
  - box:    {center: [-23.58, 15.46], size: [0.48, 0.18], angle_deg: 92}
  - circle: {center: [14.99, -16.36], radius: 0.53}
  - circle: {center: [14.40, -17.97], radius: 0.40}
  - box:    {center: [22.46, -20.70], size: [0.64, 0.48], angle_deg: 161}
  - circle: {center: [3.00, -9.42], radius: 0.57}
  - circle: {center: [17.26, 20.03], radius: 0.45}
  - box:    {center: [3.65, -14.95], size: [0.95, 0.74], angle_deg: 127}
  - circle: {center: [0.16, 5.26], radius: 0.32}
  - circle: {center: [15.05, 3.14], radius: 0.64}
  - box:    {center: [-4.31, 22.84], size: [1.32, 0.74], angle_deg: 113}
  - circle: {center: [-11.54, -1.34], radius: 0.39}
  - circle: {center: [5.89, 21.26], radius: 0.39}
  - box:    {center: [-13.64, 9.35], size: [0.74, 0.45], angle_deg: 108}
  - circle: {center: [-7.23, 5.99], radius: 0.37}
  - circle: {center: [-12.47, -15.11], radius: 0.67}
  - box:    {center: [-3.16, -6.21], size: [0.83, 0.63], angle_deg: 177}
  - circle: {center: [1.47, -17.01], radius: 0.44}
  - circle: {center: [-13.37, 12.04], radius: 0.87}
  - box:    {center: [21.14, -14.09], size: [1.40, 1.14], angle_deg: 46}
robot_defaults: {radius: 0.2, max_step: 0.1, sensing_range: 3.0}
robots:
  - {id: 1, pose: [0, 0.6, 0]}
  - {id: 2, pose: [0, -0.6, 0]}
  - {id: 3, pose: [-0.6, 0, 0]}
  - {id: 4, pose: [0.6, 0, 0]}
evader:
  pose: [6, 0, 180]
  strategy: safety-motion
  params: {Q: 24, L_safe: 0.39}
team:
  strategy: bcsla
  params: {tau_deg: 10, r_s: 2.0, r_c: 0.5, k_d: 0.75, k_as: 0.9, n_prediction: 20,
           zeta_rmax_deg: 90, d_safe: 0.3}
