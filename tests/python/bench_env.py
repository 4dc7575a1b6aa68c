"""The environments' speed, measured in one run (not a test: no timed assertions).

    PYTHONPATH=BUILD/python /usr/bin/python3 tests/python/bench_env.py [SOURCE_DIR]

On greedy_arena (4 robots + the evader, exact sensing), actions drawn before the clock starts:
1. hunt.VectorEnv, K = 256 episodes, 1 and 2 threads, measured alternately: env-steps per second
   and the 2-thread / 1-thread ratio (each the median of its rounds);
2. one hunt.ParallelEnv stepped with a dict of pre-drawn actions: env-steps per second;
3. a random-policy rollout of the same ParallelEnv: the share of its time spent in
   action_space(agent).sample() (timed around the sampling and the stepping separately).
"""
import os
import statistics
import sys
import time

import numpy as np

import hunt

WORLD = "worlds/greedy_arena.yaml"


def vector_rate(threads, K=256, steps=200, seed=0):
    env = hunt.VectorEnv(WORLD, K, threads=threads)
    rng = np.random.default_rng(seed)
    low, high = env.action_space.low, env.action_space.high
    actions = [low + (high - low) * rng.random(low.shape) for _ in range(steps)]
    env.reset(seed=1)
    for a in actions[:10]:  # the episodes' memory touched once before timing
        env.step(a)
    t0 = time.perf_counter()
    for a in actions:
        env.step(a)
    return K * steps / (time.perf_counter() - t0)


def parallel_rate(steps=20000):
    env = hunt.ParallelEnv(WORLD)
    rng = np.random.default_rng(0)
    drawn = [{a: rng.uniform(env.action_space(a).low, env.action_space(a).high).astype(np.float32)
              for a in env.possible_agents} for _ in range(256)]
    env.reset(seed=1)
    t0 = time.perf_counter()
    for t in range(steps):
        if not env.agents:
            env.reset()
        a = drawn[t & 255]
        env.step(a if len(env.agents) == 4 else {n: a[n] for n in env.agents})
    return steps / (time.perf_counter() - t0)


def sample_share(steps=20000):
    env = hunt.ParallelEnv(WORLD)
    for a in env.possible_agents:
        env.action_space(a).seed(1)
    env.reset(seed=1)
    clock, t_sample, t_step = time.perf_counter, 0.0, 0.0
    for _ in range(steps):
        if not env.agents:
            env.reset()
        t0 = clock()
        actions = {a: env.action_space(a).sample() for a in env.agents}
        t1 = clock()
        env.step(actions)
        t_step += clock() - t1
        t_sample += t1 - t0
    return t_sample / (t_sample + t_step), steps / (t_sample + t_step)


def main():
    os.chdir(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", ".."))
    one, two = [], []
    for _ in range(5):
        one.append(vector_rate(1))
        two.append(vector_rate(2))
    r1, r2 = statistics.median(one), statistics.median(two)
    print(f"VectorEnv K=256, 4 robots + evader, exact sensing, pre-drawn actions: "
          f"1 thread {r1:,.0f} env-steps/s, 2 threads {r2:,.0f} env-steps/s, ratio {r2 / r1:.2f} "
          f"(medians of 5 alternating rounds; 2-thread rounds {min(two):,.0f}..{max(two):,.0f})")
    rates = [parallel_rate() for _ in range(3)]
    print(f"ParallelEnv.step, pre-drawn actions: {statistics.median(rates):,.0f} env-steps/s (median of 3)")
    share, rate = sample_share()
    print(f"random rollout: {rate:,.0f} env-steps/s, action_space.sample() {share:.1%} of its time")


if __name__ == "__main__":
    main()
