# Pickling and copy.deepcopy of hunt.World, hunt.Snapshot and the environments: a copy goes on
# exactly as the original does, in this process and in another one (spawned: nothing shared).
import copy
import multiprocessing
import pickle

import numpy as np
import pytest

import hunt
from conftest import sanitizer_for_children

WORLD = "worlds/greedy_arena.yaml"


def actions_for(env, rng):
    return {a: env.action_space(a).low + (env.action_space(a).high - env.action_space(a).low) * rng.random(2)
            for a in env.agents}


def trajectory(env, steps, rng_seed):
    rng, out = np.random.default_rng(rng_seed), []
    for _ in range(steps):
        if not env.agents:
            env.reset()
        obs, rewards, terms, truncs, infos = env.step(actions_for(env, rng))
        out.append((sorted(obs), np.concatenate([obs[a] for a in sorted(obs)]), rewards, terms, infos,
                    env.positions()))
    return out


def same(a, b):
    assert len(a) == len(b)
    for x, y in zip(a, b):
        assert x[0] == y[0] and np.array_equal(x[1], y[1]) and x[2:5] == y[2:5] and np.array_equal(x[5], y[5])


def test_world_pickles_as_its_yaml(in_source, tmp_path):
    w = hunt.load_world(WORLD, {"max_steps": 50, "team.params.tau_deg": 20})
    for c in (pickle.loads(pickle.dumps(w)), copy.deepcopy(w)):
        assert (c.name, c.seed, c.max_steps, c.path, c.overrides) == (w.name, w.seed, 50, w.path, w.overrides)
        assert c.team_params == w.team_params
        assert hunt.run(c, seed=3) == hunt.run(w, seed=3)
    # A randomized world draws the same per seed after the trip, with no file to read.
    path = tmp_path / "random.yaml"
    path.write_text((in_source / WORLD).read_text() + "randomize:\n  evader.pose[1]: {uniform: [1, 6]}\n")
    r = hunt.load_world(str(path))
    data = pickle.dumps(r)
    path.unlink()
    back = pickle.loads(data)
    for seed in (1, 2, 9):
        assert hunt.run(back, seed=seed) == hunt.run(r, seed=seed)


def test_snapshot_pickles_and_restores(in_source):
    sim = hunt.Simulation(WORLD, seed=5)
    sim.step(120)
    snap = sim.snapshot()
    sim.run()
    for s in (pickle.loads(pickle.dumps(snap)), copy.deepcopy(snap)):
        assert s.tick == 120
        other = hunt.Simulation(WORLD, seed=5)
        other.restore(s)
        other.run()
        assert other.summary_json() == sim.summary_json()


def test_parallel_env_pickled_mid_episode_goes_on_the_same(in_source):
    env = hunt.ParallelEnv(hunt.load_world(WORLD, {"robots[3].fail_at": 30}), action_mode="ideal_point",
                           max_cycles=200, normalize=True)
    env.reset(seed=4)
    trajectory(env, 60, 1)  # robot_4 has failed by now
    assert env.agents == ["robot_1", "robot_2", "robot_3"]
    copies = [pickle.loads(pickle.dumps(env)), copy.deepcopy(env)]
    for c in copies:
        assert c.agents == env.agents and c.tick == env.tick and np.array_equal(c.positions(), env.positions())
        assert np.array_equal(c.state(), env.state())
    theirs = [trajectory(c, 300, 2) for c in copies]  # through resets: the seed sequence travels too
    ours = trajectory(env, 300, 2)
    for t in theirs:
        same(t, ours)
    # Sampling goes on as it would have: the spaces' generators travel too.
    env.action_space("robot_1").seed(8)
    env.action_space("robot_1").sample()
    c = pickle.loads(pickle.dumps(env))
    assert np.array_equal(c.action_space("robot_1").sample(), env.action_space("robot_1").sample())


def test_unstarted_and_finished_envs_pickle(in_source):
    env = hunt.ParallelEnv(WORLD, agents="evader")
    c = pickle.loads(pickle.dumps(env))
    assert c.agents == [] and c.possible_agents == ["evader_0"]
    assert c.reset(seed=2)[0]["evader_0"].tolist() == env.reset(seed=2)[0]["evader_0"].tolist()


def _spawned(data, steps):
    # In a spawned process: nothing is shared with the parent but the pickle.
    env = pickle.loads(data)
    return pickle.dumps(trajectory(env, steps, 3))


def test_a_pickled_env_goes_on_the_same_in_another_process(in_source):
    env = hunt.ParallelEnv(WORLD, agents="all")
    env.reset(seed=9)
    trajectory(env, 40, 1)
    data = pickle.dumps(env)
    with sanitizer_for_children(), multiprocessing.get_context("spawn").Pool(1) as pool:
        there = pickle.loads(pool.apply(_spawned, (data, 200)))
    same(there, trajectory(env, 200, 3))


def test_a_reward_fn_that_cannot_be_pickled_says_so(in_source):
    env = hunt.ParallelEnv(WORLD, reward_fn=lambda env, agent, obs, info: 0.0)
    with pytest.raises((pickle.PicklingError, AttributeError, TypeError)):
        pickle.dumps(env)
