# ring (ring.py, beside this file) against bcsla on bcsla's Simulation 1, the evader's heading
# drawn per seed; ring's summary fact recorded (`?`: bcsla's grid point writes no ring block).
#   python3 -m hunt --import examples/python_strategy/ring.py batch examples/python_strategy/ring-vs-bcsla.yaml
name: ring-vs-bcsla
world: ../../worlds/bcsla_sim1.yaml
grid:
  team.strategy: [ring, bcsla]
randomize:
  evader.pose[2]: {uniform: [0, 360]}
seeds: {from: 1, count: 10}
record: ["ring.first_seen_at?"]
