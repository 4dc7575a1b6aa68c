"""The Python module's speed, as ratios measured in one run (not a test: no timed assertions).

    PYTHONPATH=BUILD/python /usr/bin/python3 tests/python/bench_speed.py [SOURCE_DIR]

1. A Python step loop (`while not sim.done: sim.step()`) against the C++ loop (`hunt.run`,
   the episode run to the end in C++) on a five-robot world: the overhead ratio.
2. ParallelEnv.step for four robots and the evader: env-steps per second on one core.
"""
import os
import sys
import time

import numpy as np

import hunt


def best_of(k, f):
    best = float("inf")
    for _ in range(k):
        t0 = time.perf_counter()
        out = f()
        best = min(best, time.perf_counter() - t0)
    return best, out


def main():
    os.chdir(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", ".."))
    five = hunt.load_world("worlds/greedy_open.yaml")  # 5 robots, runs its 4000 steps
    t_cpp, summary = best_of(5, lambda: hunt.run(five))

    def py_loop():
        sim = hunt.Simulation(five)
        while not sim.done:
            sim.step()
        return sim.tick

    t_py, ticks = best_of(5, py_loop)
    assert ticks == summary["steps"]
    print(f"N=5 {five.name}: {ticks} ticks; C++ loop {1e6 * t_cpp / ticks:.2f} us/tick, "
          f"Python step loop {1e6 * t_py / ticks:.2f} us/tick: ratio {t_py / t_cpp:.3f}")

    env = hunt.ParallelEnv("worlds/greedy_arena.yaml", render_size=(64, 64))  # 4 robots + evader
    actions = {a: (0.05, 0.1) for a in env.possible_agents}
    steps = 0

    def env_loop():
        nonlocal steps
        steps = 0
        env.reset(seed=1)
        while env.agents and steps < 20000:
            env.step(actions)
            steps += 1
        return steps

    t_env, n = best_of(3, env_loop)
    print(f"ParallelEnv.step, 4 robots + evader: {n / t_env:,.0f} env-steps/s ({1e6 * t_env / n:.1f} us/step, {n} steps)")


if __name__ == "__main__":
    main()
