# hunt.SingleAgentEnv: one learner, Gymnasium's Env API, the others on the world's strategies.
# (Gymnasium's check_env runs in test_env_conformance.py.)
import numpy as np
import pytest

import hunt

WORLD = "worlds/greedy_arena.yaml"


def test_one_robot_learns_the_others_hunt(in_source):
    env = hunt.SingleAgentEnv(WORLD, "robot_3", max_cycles=50)
    assert env.agent == "robot_3" and env.observation_space.shape == (51,) and env.action_space.shape == (2,)
    obs, info = env.reset(seed=2)
    assert env.observation_space.contains(obs) and info == {"tick": 0, "seen": False, "captured": False, "failed": False}
    start = env.parallel_env.positions()
    for t in range(50):
        obs, reward, terminated, truncated, info = env.step(np.array([0.0, 0.0], np.float32))
        assert reward == -1.0 and type(terminated) is bool and not terminated
    assert truncated and info["tick"] == 50
    pos = env.parallel_env.positions()
    assert np.array_equal(pos[2], start[2])  # robot_3 stayed, as told
    assert not np.array_equal(pos[0], start[0])  # robot_1 follows the world's greedy strategy
    with pytest.raises(ValueError, match="ended"):
        env.step((0.0, 0.0))


def test_the_first_robot_by_default_and_the_evader(in_source):
    assert hunt.SingleAgentEnv(WORLD).agent == "robot_1"
    env = hunt.SingleAgentEnv(WORLD, "evader_0", reward_fn=lambda env, obs, info: 2.5 * info["tick"])
    env.reset(seed=1)
    assert env.step((0.0, 0.0))[1] == 2.5
    with pytest.raises(ValueError, match="one agent's name"):
        hunt.SingleAgentEnv(WORLD, "robots")
    with pytest.raises(ValueError, match="agent="):
        hunt.SingleAgentEnv(WORLD, agents="all")
    bad = hunt.SingleAgentEnv(WORLD, reward_fn=lambda env, obs, info: None)
    bad.reset(seed=1)
    with pytest.raises(ValueError, match="robot_1: expected a number"):
        bad.step((0.0, 0.0))


def test_a_failed_learner_ends_its_episode(in_source):
    env = hunt.SingleAgentEnv(hunt.load_world(WORLD, {"robots[0].fail_at": 4}))
    env.reset(seed=1)
    for _ in range(2):
        assert not env.step((0.0, 0.1))[2]
    obs, reward, terminated, truncated, info = env.step((0.0, 0.1))
    assert terminated and not truncated and info["failed"]


def test_seeding_is_parallel_envs(in_source):
    env = hunt.SingleAgentEnv(WORLD)
    env.reset(seed=5)
    rng = env.np_random
    assert rng is env.parallel_env.np_random
    seeds = [env.parallel_env.episode_seed] + [env.reset() and env.parallel_env.episode_seed for _ in range(3)]
    env.reset(seed=5)
    again = [env.parallel_env.episode_seed] + [env.reset() and env.parallel_env.episode_seed for _ in range(3)]
    assert seeds == again and seeds[0] == 5 and len(set(seeds)) == 4
