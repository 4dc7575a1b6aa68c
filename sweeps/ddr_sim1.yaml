name: ddr-sim1
description: >-
  DDR paper, Simulation 1 (worlds/ddr_decrease.yaml) at three time steps: the world's
  dt = 1e-4 s and, to show what is left of the time grid, 2e-5 s and 1e-3 s (max_steps
  covers the ~4.1 s of play at each). Records the quantities results-ddr.md tabulates. The
  evader (ddr-optimal) and the DDR draw nothing from the seed: one seed per point.
world: ../worlds/ddr_decrease.yaml
zip:
  dt: [1.0e-4, 2.0e-5, 1.0e-3]
  max_steps: [100000, 300000, 100000]
seeds: [1]
record: [ddr.M_initial, ddr.max_M, ddr.hypotheses, ddr.hypotheses_unclamped, ddr.T_star,
         ddr.align_time, ddr.L_align_min, ddr.L_align_max, ddr.L_align_spread,
         ddr.u2_align_start_deg, ddr.u2_align_end_deg, ddr.u3_align_start, ddr.u3_align_end,
         ddr.u4_align_start, ddr.u4_align_end, ddr.phi_dot_align_start, ddr.phi_dot_align_end,
         ddr.realign_ticks, ddr.band_time, ddr.L_band_entry, ddr.submotions, ddr.L_final,
         ddr.goal_time, ddr.overshoot]
