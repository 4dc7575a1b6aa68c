# chase beside bcsla on the bcsla paper's Simulation 1 world: the same seeds for both, so
# `hunt stats --paired team.strategy=bcsla,chase` compares them episode by episode. Swapping the
# strategy leaves out bcsla's parameters that chase does not declare (a note on stderr says so).
name: chase-against-bcsla
description: the example's chase strategy against bcsla, 10 seeds each
world: ../../worlds/bcsla_sim1.yaml
grid:
  team.strategy: [bcsla, chase]
seeds: {from: 1, count: 10}
