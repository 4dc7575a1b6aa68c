"""Trains four pursuers on worlds/greedy_arena.yaml through hunt.VectorEnv, with numpy only,
and compares what they learned with a random policy and with the bcsla paper's strategy on the
same seeds (capture rate and Kaplan-Meier median capture time).

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/train_pursuers.py [--generations N]

The policy is one small linear map shared by the robots (six numbers): from what a robot sees
of the evader (whether, and where in its own frame) to an ideal point in its own frame, which the
engine's direction optimization turns into a safe step around walls, obstacles and the other
robots (bcsla §4.6). It is trained by an evolution strategy (OpenAI-ES: antithetic Gaussian
perturbations, centred ranks, Adam): every candidate runs on the same few seeds each generation,
all of them at once in one VectorEnv. The reward, chosen in Python (reward_fn), is the robots'
distance to the evader each tick plus a bonus at the capture, so that getting closer pays before
any capture does. Starting from "go straight ahead", it learns to turn toward the evader and
close in once it sees it.
"""
import argparse
import os
import time

import numpy as np

import hunt

WORLD = "worlds/greedy_arena.yaml"
FEATURES = ["evader"]  # normalized: seen, distance / sensing range, bearing / π
INPUTS = 4


def policy_inputs(obs):
    """(..., 3) observations -> (..., 4) policy inputs: a bias, the evader seen, and its position
    in the robot's frame (distance × cos and × sin of the bearing; 0 when unseen)."""
    seen, dist, bearing = obs[..., 0], obs[..., 1], obs[..., 2] * np.pi
    return np.stack([np.ones_like(seen), seen, dist * np.cos(bearing), dist * np.sin(bearing)], axis=-1)


# The parameters: all four weights of the ideal point's x (ahead) and the two evader weights of
# its y (to the left). Its y has no bias and no `seen` weight: an ideal point off to the side
# turns the robot by atan(y / x) every tick, so any constant y would make every robot circle
# in place, and a policy that should search would have to find y = 0 exactly.
PARAMS = INPUTS + 2


def weights_of(theta):
    """(..., PARAMS) parameters -> (..., 2, INPUTS) weights."""
    w = np.zeros(theta.shape[:-1] + (2, INPUTS))
    w[..., 0, :] = theta[..., :INPUTS]
    w[..., 1, 2:] = theta[..., INPUTS:]
    return w


def act(weights, obs):
    """weights (K, 2, INPUTS), obs (K, robots, 3) -> normalized ideal points (K, robots, 2)."""
    return np.tanh(np.einsum("kai,kri->kra", weights, policy_inputs(obs)))


def shaped_reward(env, obs, infos):
    """Each robot: minus a hundredth of its distance to the evader each tick, +10 at the capture."""
    pos = env.positions()
    dist = np.linalg.norm(pos[:, :-1] - pos[:, -1:], axis=2)
    return -0.01 * dist + 10.0 * infos["captured"][:, None]


def episode_returns(env, weights, seeds):
    """The first episode of each slot: its summed shaped reward (mean over robots)."""
    obs, _ = env.reset(seed=list(seeds))
    total = np.zeros(env.num_envs)
    running = np.ones(env.num_envs, bool)
    while running.any():
        obs, rewards, terms, truncs, infos = env.step(act(weights, obs))
        total += np.where(running, rewards.mean(axis=1), 0.0)
        running &= infos["active"].any(axis=1)  # an episode is over when no robot is left in it
    return total


class Adam:
    def __init__(self, size, lr):
        self.m, self.v, self.t, self.lr = np.zeros(size), np.zeros(size), 0, lr

    def step(self, grad):
        self.t += 1
        self.m = 0.9 * self.m + 0.1 * grad
        self.v = 0.999 * self.v + 0.001 * grad ** 2
        mhat, vhat = self.m / (1 - 0.9 ** self.t), self.v / (1 - 0.999 ** self.t)
        return self.lr * mhat / (np.sqrt(vhat) + 1e-8)


def centred_ranks(x):
    r = np.empty(len(x))
    r[np.argsort(x)] = np.arange(len(x))
    return r / (len(x) - 1) - 0.5


def train(generations, pairs, episodes, horizon, threads, rng):
    size = PARAMS
    theta = np.zeros(size)
    theta[0] = 0.5  # a first guess: the point ahead (x = tanh(0.5)·range), so that they move
    opt = Adam(size, lr=0.1)
    sigma = 0.5
    K = 2 * pairs * episodes
    env = hunt.VectorEnv(WORLD, K, threads=threads, features=FEATURES, normalize=True, normalize_actions=True,
                         action_mode="ideal_point", max_cycles=horizon, reward_fn=shaped_reward)
    for g in range(generations):
        eps = rng.standard_normal((pairs, size))
        cands = np.concatenate([theta + sigma * eps, theta - sigma * eps])  # (2·pairs, size)
        seeds = rng.integers(0, 2**31, episodes)
        weights = weights_of(np.repeat(cands, episodes, axis=0))
        fitness = episode_returns(env, weights, np.tile(seeds, 2 * pairs)).reshape(2 * pairs, episodes).mean(axis=1)
        ranks = centred_ranks(fitness)
        grad = ((ranks[:pairs] - ranks[pairs:])[:, None] * eps).sum(axis=0) / (2 * pairs * sigma)
        theta += opt.step(grad)
        if g % 10 == 0 or g == generations - 1:
            print(f"  generation {g:3d}: mean fitness {fitness.mean():8.2f}, best {fitness.max():8.2f}", flush=True)
    return theta


def capture_times(policy, seeds, threads):
    """(captured, steps) per seed over whole episodes (the world's max_steps)."""
    env = hunt.VectorEnv(WORLD, len(seeds), threads=threads, features=FEATURES, normalize=True,
                         normalize_actions=True, action_mode="ideal_point")
    obs, _ = env.reset(seed=list(seeds))
    captured = np.zeros(len(seeds), bool)
    steps = np.zeros(len(seeds), int)
    running = np.ones(len(seeds), bool)
    while running.any():
        obs, rewards, terms, truncs, infos = env.step(policy(obs))
        ended = running & ~infos["active"].any(axis=1)
        captured[ended] = infos["captured"][ended]
        steps[ended] = infos["tick"][ended]
        running &= ~ended
    return captured, steps


def km_median(captured, steps):
    """Kaplan-Meier median capture time, a timeout censoring its episode; None when the survival
    curve never falls to one half."""
    order = np.argsort(steps, kind="stable")
    at_risk, survival = len(steps), 1.0
    for t in np.unique(steps[order]):
        here = steps == t
        events = int((captured & here).sum())
        if events:
            survival *= 1.0 - events / at_risk
            if survival <= 0.5:
                return int(t)
        at_risk -= int(here.sum())
    return None


def report(name, captured, steps):
    median = km_median(captured, steps)
    text = f"{median}" if median is not None else "not reached"
    print(f"{name:<16} capture rate {captured.mean():6.1%}   KM median capture step {text}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--generations", type=int, default=40)
    ap.add_argument("--pairs", type=int, default=16, help="antithetic pairs per generation")
    ap.add_argument("--episodes", type=int, default=8, help="seeds each candidate runs per generation")
    ap.add_argument("--horizon", type=int, default=600, help="ticks of a training episode")
    ap.add_argument("--eval-seeds", type=int, default=100)
    ap.add_argument("--threads", type=int, default=os.cpu_count() or 1)
    args = ap.parse_args()
    os.chdir(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
    t0 = time.perf_counter()
    rng = np.random.default_rng(2024)
    print(f"training on {WORLD}: {args.generations} generations of {2 * args.pairs} candidates × "
          f"{args.episodes} seeds, {args.horizon} ticks each")
    theta = train(args.generations, args.pairs, args.episodes, args.horizon, args.threads, rng)
    t_train = time.perf_counter() - t0
    w = weights_of(theta)
    print(f"learned: ahead = tanh({w[0, 0]:.2f} + {w[0, 1]:.2f}·seen + {w[0, 2]:.2f}·dx + {w[0, 3]:.2f}·dy), "
          f"left = tanh({w[1, 2]:.2f}·dx + {w[1, 3]:.2f}·dy) (× the sensing range; dx, dy: the evader)")
    seeds = np.arange(1000, 1000 + args.eval_seeds)  # not seen in training (those are drawn)
    weights = np.broadcast_to(weights_of(theta), (len(seeds), 2, INPUTS))
    print(f"evaluation on seeds {seeds[0]}..{seeds[-1]}, whole episodes ({hunt.load_world(WORLD).max_steps} ticks):")
    report("learned", *capture_times(lambda obs: act(weights, obs), seeds, args.threads))
    noise = np.random.default_rng(7)
    report("random", *capture_times(lambda obs: noise.uniform(-1, 1, obs.shape[:2] + (2,)), seeds, args.threads))
    bcsla = hunt.load_world(WORLD, {"team.strategy": "bcsla"})
    runs = [hunt.run(bcsla, seed=int(s)) for s in seeds]
    report("bcsla", np.array([r["captured"] for r in runs]), np.array([r["steps"] for r in runs]))
    print(f"wall time: training {t_train:.0f} s, all {time.perf_counter() - t0:.0f} s")


if __name__ == "__main__":
    main()
