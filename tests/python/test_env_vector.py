# hunt.VectorEnv: K episodes stepped in C++; the same as K ParallelEnvs, whatever the number of
# threads; autoreset, distinct seeds, bad actions, pickling.
import copy
import pickle

import numpy as np
import pytest

import hunt

WORLD = "worlds/greedy_arena.yaml"


def drawn_actions(env, steps, seed=0):
    rng = np.random.default_rng(seed)
    low, high = env.action_space.low, env.action_space.high
    return [low + (high - low) * rng.random(low.shape) for _ in range(steps)]


def run(env, actions, seed=3):
    out = [env.reset(seed=seed)]
    for a in actions:
        out.append(env.step(a))
    return out


def assert_same(a, b):
    assert len(a) == len(b)
    for x, y in zip(a, b):
        for u, v in zip(x, y):
            if isinstance(u, dict):
                assert u.keys() == v.keys()
                for k in u:
                    assert np.array_equal(u[k], v[k]), k
            else:
                assert np.array_equal(u, v)


def test_shapes_spaces_and_infos(in_source):
    env = hunt.VectorEnv(WORLD, 8, threads=2)
    assert env.num_envs == 8 and env.threads == 2 and env.agents == ["robot_1", "robot_2", "robot_3", "robot_4"]
    assert env.single_observation_space.shape == (4, 51) and env.observation_space.shape == (8, 4, 51)
    assert env.single_action_space.shape == (4, 2) and env.action_space.shape == (8, 4, 2)
    obs, infos = env.reset(seed=1)
    assert obs.shape == (8, 4, 51) and obs.dtype == np.float32 and env.observation_space.contains(obs)
    assert infos["seed"].tolist() == list(range(1, 9)) and infos["reset"].all()
    obs, rewards, terms, truncs, infos = env.step(env.action_space.sample())
    assert rewards.shape == terms.shape == truncs.shape == (8, 4) and rewards.dtype == np.float64
    assert terms.dtype == truncs.dtype == np.bool_ and (rewards == -1.0).all()
    assert infos["tick"].tolist() == [1] * 8 and infos["active"].all() and infos["stepped"].all()
    assert env.state().shape == (8, 26) and env.positions().shape == (8, 5, 2)
    if hasattr(env.metadata["autoreset_mode"], "value"):
        assert env.metadata["autoreset_mode"].value == "NextStep"


def test_each_episode_is_the_parallel_env_of_its_seed(in_source):
    K = 4
    env = hunt.VectorEnv(WORLD, K, agents="all", threads=2, features={"robot": ["sectors", "evader"],
                                                                       "evader": ["sectors", "robots"]})
    actions = drawn_actions(env, 80)
    ours = run(env, actions, seed=10)
    for k in range(K):
        p = hunt.ParallelEnv(WORLD, agents="all", features={"robot": ["sectors", "evader"],
                                                            "evader": ["sectors", "robots"]})
        obs, _ = p.reset(seed=10 + k)
        for i, a in enumerate(p.possible_agents):
            d = obs[a].shape[0]
            assert np.array_equal(ours[0][0][k, i, :d], obs[a]) and not ours[0][0][k, i, d:].any()  # padded
        for t, a in enumerate(actions):
            obs, rewards, terms, truncs, infos = p.step({n: a[k, i] for i, n in enumerate(p.possible_agents)})
            vo, vr, vt, vu, vi = ours[t + 1]
            for i, n in enumerate(p.possible_agents):
                assert np.array_equal(vo[k, i, :obs[n].shape[0]], obs[n]) and vr[k, i] == rewards[n]
                assert vt[k, i] == terms[n] and vu[k, i] == truncs[n] and vi["seen"][k, i] == infos[n]["seen"]


@pytest.mark.parametrize("mode", ["next_step", "same_step"])
def test_results_do_not_depend_on_the_threads(in_source, mode):
    w = hunt.load_world(WORLD, {"robots[3].fail_at": 20})
    runs = []
    for threads in (1, 2, 3):
        env = hunt.VectorEnv(w, 12, threads=threads, max_cycles=60, autoreset_mode=mode)
        runs.append(run(env, drawn_actions(env, 150)))
        positions = env.positions()
        if threads == 1:
            first = positions
        assert np.array_equal(positions, first)
    assert_same(runs[0], runs[1])
    assert_same(runs[0], runs[2])


def test_next_step_autoreset(in_source):
    env = hunt.VectorEnv(WORLD, 3, max_cycles=5)
    env.reset(seed=1)
    z = np.zeros((3, 4, 2))
    for t in range(4):
        obs, rewards, terms, truncs, infos = env.step(z)
        assert not truncs.any()
    obs, rewards, terms, truncs, infos = env.step(z)
    assert truncs.all() and not infos["reset"].any() and (infos["tick"] == 5).all()
    seeds = infos["seed"].copy()
    obs, rewards, terms, truncs, infos = env.step(z)  # this step starts the next episodes
    assert infos["reset"].all() and (infos["tick"] == 0).all() and (rewards == 0).all() and not truncs.any()
    assert not infos["stepped"].any() and infos["active"].all()
    assert len(set(infos["seed"]) | set(seeds)) == 6  # six distinct episodes
    fresh = hunt.ParallelEnv(WORLD)
    fresh_obs, _ = fresh.reset(seed=int(infos["seed"][1]))
    assert np.array_equal(obs[1, 0], fresh_obs["robot_1"])


def test_same_step_autoreset(in_source):
    env = hunt.VectorEnv(WORLD, 2, max_cycles=3, autoreset_mode="same_step")
    env.reset(seed=1)
    z = np.zeros((2, 4, 2))
    env.step(z), env.step(z)
    obs, rewards, terms, truncs, infos = env.step(z)
    assert truncs.all() and infos["reset"].all() and (rewards == -1).all()
    assert (infos["tick"] == 0).all() and (infos["final_tick"] == 3).all()
    assert not np.array_equal(obs, infos["final_obs"])


def test_distinct_seeds_per_episode_and_reset_forms(in_source):
    env = hunt.VectorEnv(WORLD, 4)
    _, infos = env.reset()
    assert infos["seed"].tolist() == [7, 8, 9, 10]  # the world's seed + k
    _, infos = env.reset()
    assert len(set(infos["seed"].tolist()) | {7, 8, 9, 10}) == 8
    _, infos = env.reset(seed=[5, None, 5, 6])
    assert infos["seed"][0] == infos["seed"][2] == 5 and infos["seed"][3] == 6
    before = env.step(np.zeros((4, 4, 2)))[4]["tick"]
    _, infos = env.reset(seed=[40, 41, 42, 43], options={"reset_mask": np.array([False, True, False, False])})
    assert infos["reset"].tolist() == [False, True, False, False] and infos["tick"].tolist() == [1, 0, 1, 1]
    with pytest.raises(ValueError, match="reset_mask"):
        env.reset(options={"reset_mask": np.zeros(4, bool)})
    with pytest.raises(ValueError, match="4 seeds"):
        env.reset(seed=[1, 2])


def test_bad_actions_change_nothing(in_source):
    env = hunt.VectorEnv(WORLD, 3)
    with pytest.raises(ValueError, match="reset"):
        env.step(np.zeros((3, 4, 2)))
    env.reset(seed=1)
    bad = np.zeros((3, 4, 2))
    bad[2, 1, 0] = np.nan
    for a, why in [(np.zeros((3, 4)), "shape"), (np.zeros((2, 4, 2)), "shape"), (bad, r"actions\[2, 1\] \(robot_2\)"),
                   (np.zeros((3, 4, 2), complex), "real dtype"), (np.full((3, 4, 2), "x"), "real dtype")]:
        with pytest.raises(ValueError, match=why):
            env.step(a)
    assert (env.step(np.zeros((3, 4, 2), np.int32))[4]["tick"] == 1).all()  # nothing stepped before
    with pytest.raises(ValueError, match="num_envs"):
        hunt.VectorEnv(WORLD, 0)
    with pytest.raises(ValueError, match="threads"):
        hunt.VectorEnv(WORLD, 2, threads=0)
    with pytest.raises(ValueError, match="autoreset_mode"):
        hunt.VectorEnv(WORLD, 2, autoreset_mode="never")
    with pytest.raises(ValueError, match="exactly one"):
        hunt.VectorEnv(WORLD, 2, single_agent=True)


def test_failed_robot_rows(in_source):
    env = hunt.VectorEnv(hunt.load_world(WORLD, {"robots[3].fail_at": 3}), 2)
    env.reset(seed=1)
    env.step(np.zeros((2, 4, 2)))
    obs, rewards, terms, truncs, infos = env.step(np.zeros((2, 4, 2)))
    assert terms[:, 3].all() and infos["failed"][:, 3].all() and not infos["active"][:, 3].any()
    obs, rewards, terms, truncs, infos = env.step(np.zeros((2, 4, 2)))
    assert not obs[:, 3].any() and (rewards[:, 3] == 0).all() and not infos["stepped"][:, 3].any()
    assert (rewards[:, :3] == -1).all()


def test_reward_fn_gets_the_batch(in_source):
    def reward(env, obs, infos):
        assert obs.shape == (3, 4, 51) and infos["seen"].shape == (3, 4)
        return -np.linalg.norm(env.positions()[:, :4] - env.positions()[:, 4:], axis=2)

    env = hunt.VectorEnv(WORLD, 3, reward_fn=reward)
    env.reset(seed=2)
    _, rewards, *_ = env.step(np.zeros((3, 4, 2)))
    pos = env.positions()
    assert rewards[0, 0] == -np.linalg.norm(pos[0, 0] - pos[0, 4]) and rewards[0, 0] < -14  # robot_1 far from it
    env = hunt.VectorEnv(WORLD, 3, reward_fn=lambda env, obs, infos: np.zeros(3))
    env.reset(seed=2)
    with pytest.raises(ValueError, match="shape"):
        env.step(np.zeros((3, 4, 2)))


def test_single_agent_form(in_source):
    env = hunt.VectorEnv(WORLD, 3, agents="evader", single_agent=True)
    assert env.single_observation_space.shape == (54,) and env.single_action_space.shape == (2,)
    obs, infos = env.reset(seed=1)
    assert obs.shape == (3, 54) and set(infos) == {"tick", "_tick", "seen", "_seen", "captured", "_captured",
                                                    "failed", "_failed"}
    obs, rewards, terms, truncs, infos = env.step(np.zeros((3, 2)))
    assert rewards.shape == terms.shape == (3,) and (rewards == 1.0).all()


def test_vector_env_pickles_mid_run(in_source):
    env = hunt.VectorEnv(hunt.load_world(WORLD, {"robots[3].fail_at": 10}), 5, max_cycles=30, threads=2)
    actions = drawn_actions(env, 100, seed=4)
    env.reset(seed=3)
    for a in actions[:45]:
        env.step(a)
    copies = [pickle.loads(pickle.dumps(env)), copy.deepcopy(env)]
    theirs = [[c.step(a) for a in actions[45:]] for c in copies]
    ours = [env.step(a) for a in actions[45:]]
    for t in theirs:
        assert_same(t, ours)
