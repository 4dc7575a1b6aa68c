name: ddr-turn-rate
description: >-
  ddr Fig. 12: the paper has the evader's u2 end the alignment (step i) "close to
  pi/2"; with ddr-bounded turning at eq. 14's full bound it ends at 123.9 degrees. The paper
  gives no turn law, so this sweeps the fraction of the bound the alignment may use
  (team.params.turn_rate) in Simulation 1 (worlds/ddr_decrease.yaml) and records the u2 at
  the alignment's last tick and the alignment time. The evader (ddr-optimal) and the DDR
  are deterministic: one seed per point.
world: ../worlds/ddr_decrease.yaml
grid:
  team.params.turn_rate: [0.6, 0.65, 0.7, 0.75, 0.76, 0.77, 0.78, 0.79, 0.8, 0.85, 0.9, 0.95, 1]
seeds: [1]
record: [ddr.u2_align_end_deg, ddr.align_time, ddr.goal_time]
