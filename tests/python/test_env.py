# hunt.ParallelEnv: PettingZoo Parallel API conventions, shapes, dtypes, rewards, determinism.
import numpy as np
import pytest

import hunt

WORLD = "worlds/greedy_arena.yaml"


def rollout(env, seed, steps):
    obs, _ = env.reset(seed=seed)
    seq = [np.stack([obs[a] for a in env.possible_agents])]
    rng = np.random.default_rng(0)
    for _ in range(steps):
        actions = {a: env.action_space(a).sample(rng) for a in env.agents}
        obs, *_ = env.step(actions)
        seq.append(np.stack([obs[a] for a in env.possible_agents]))
    return np.stack(seq)


def test_agents_spaces_and_shapes(in_source):
    env = hunt.ParallelEnv(hunt.load_world(WORLD))
    assert env.possible_agents == ["robot_1", "robot_2", "robot_3", "robot_4"]
    assert env.agents == []
    obs, infos = env.reset(seed=3)
    assert env.agents == env.possible_agents and set(obs) == set(infos) == set(env.agents)
    for a in env.agents:
        assert obs[a].shape == (12,) and obs[a].dtype == np.float32
        assert env.observation_space(a).contains(obs[a])
        assert env.action_space(a).shape == (2,)
    obs, rewards, terms, truncs, infos = env.step({a: (0.1, 0.05) for a in env.agents})
    assert set(obs) == set(rewards) == set(terms) == set(truncs) == set(infos) == set(env.agents)
    assert all(r == -1.0 for r in rewards.values())
    assert not any(terms.values()) and not any(truncs.values())
    assert obs["robot_1"].dtype == np.float32


def test_same_seed_same_episode(in_source):
    env = hunt.ParallelEnv(WORLD)
    a, b = rollout(env, 5, 60), rollout(env, 5, 60)
    assert np.array_equal(a, b)


def test_turn_is_clipped_to_pi_and_bad_actions_refused(in_source):
    env = hunt.ParallelEnv(WORLD)
    env.reset(seed=1)
    h0 = env.headings()[0]
    env.step({"robot_1": (10.0, 0.0)})  # clipped to a half turn (10 rad unclipped would differ)
    turned = (env.headings()[0] - h0) % (2 * np.pi)
    assert turned == pytest.approx(np.pi, abs=1e-9)
    with pytest.raises(ValueError, match="finite"):
        env.step({"robot_1": (np.nan, 0.0)})
    with pytest.raises(ValueError, match="shape|sequence"):
        env.step({"robot_1": (1.0, 2.0, 3.0)})


def test_clipped_step_moves_max_step(in_source):
    env = hunt.ParallelEnv(WORLD)
    env.reset(seed=1)
    start = env.positions()
    env.step({"robot_1": (0.0, 5.0)})  # robot_1 at (-6, -6), heading 45°; max_step 0.1
    moved = env.positions()[0] - start[0]
    assert np.allclose(moved, 0.1 * np.array([np.cos(np.pi / 4), np.sin(np.pi / 4)]), atol=1e-6)
    assert np.array_equal(env.positions()[1:4], start[1:4])  # no action: they stay
    frame = env.render()
    assert frame.shape == (400, 400, 3) and frame.dtype == np.uint8


def test_truncation_at_max_steps_and_capture_reward(in_source):
    env = hunt.ParallelEnv(hunt.load_world(WORLD, {"max_steps": 3}), step_reward=-0.5, capture_reward=7.0)
    env.reset()
    for t in range(3):
        obs, rewards, terms, truncs, infos = env.step({})
    assert all(truncs.values()) and not any(terms.values())
    assert env.agents == [] and env.outcome == "timeout"
    assert all(r == -0.5 for r in rewards.values())
    with pytest.raises(ValueError):
        env.step({})
    # Capture: every robot gets the capture reward on that tick, and terminations are True.
    env = hunt.ParallelEnv(WORLD, capture_reward=7.0)
    env.reset(seed=7)
    team, last = _Chaser(), None
    while env.agents:
        last, rewards, terms, truncs, _ = env.step(team.act(env, last))
    assert env.outcome == "captured", env.outcome
    assert all(terms.values()) and all(r == -1.0 + 7.0 for r in rewards.values())


class _Chaser:
    """Turns toward the evader's bearing when seen, else wanders; full steps."""

    def __init__(self):
        self.rng = np.random.default_rng(1)

    def act(self, env, obs):
        out = {}
        for a in env.agents:
            o = None if obs is None else obs[a]
            if o is not None and o[9] > 0.5:
                out[a] = (float(o[11]), 0.1)
            else:
                # Away from the nearest reading, a little at random.
                turn = 0.0 if o is None else (float(np.argmax(o[:9])) - 4.0) * (2 * np.pi / 9) * 0.5
                out[a] = (turn + self.rng.normal(0, 0.2), 0.1)
        return out


def test_step_before_reset_is_refused(in_source):
    env = hunt.ParallelEnv(WORLD)
    with pytest.raises(ValueError, match="reset"):
        env.step({})
    with pytest.raises(ValueError, match="reset"):
        env._core.step(np.zeros((4, 2)))


def test_non_step_world_is_refused(in_source):
    with pytest.raises(ValueError, match="step robot"):
        hunt.ParallelEnv("worlds/ddr_increase.yaml")
