# hunt.ParallelEnv: PettingZoo's Parallel API, observations, actions, rewards, episodes, seeding.
# (The ecosystem's own suites run in test_env_conformance.py.)
import numpy as np
import pytest

import hunt

WORLD = "worlds/greedy_arena.yaml"
ROBOTS = ["robot_1", "robot_2", "robot_3", "robot_4"]


def rollout(env, seed, steps, rng_seed=0):
    obs, _ = env.reset(seed=seed)
    seq = [np.concatenate([obs[a] for a in env.possible_agents])]
    rng = np.random.default_rng(rng_seed)
    for _ in range(steps):
        if not env.agents:
            break
        actions = {a: rng.uniform(env.action_space(a).low, env.action_space(a).high) for a in env.agents}
        obs, *_ = env.step(actions)
        seq.append(np.concatenate([obs[a] for a in sorted(obs)]))
    return np.concatenate(seq)


def test_agents_spaces_and_shapes(in_source):
    env = hunt.ParallelEnv(hunt.load_world(WORLD))
    assert env.possible_agents == ROBOTS and env.agents == []
    assert env.max_num_agents == 4 and env.num_agents == 0 and env.unwrapped is env
    assert env.metadata["name"] == "hunt_v1" and "rgb_array" in env.metadata["render_modes"]
    obs, infos = env.reset(seed=3)
    assert env.agents == ROBOTS and set(obs) == set(infos) == set(ROBOTS) and env.num_agents == 4
    labels = env.observation_labels("robot_1")
    assert labels[:2] == ["sectors[0]", "sectors[1]"] and "evader.bearing" in labels and labels[-1] == "tick"
    for a in ROBOTS:
        space = env.observation_space(a)
        assert obs[a].shape == space.shape == (51,) and obs[a].dtype == np.float32
        assert space.contains(obs[a]) and np.all(np.isfinite(space.high))
        assert env.action_space(a).shape == (2,) and env.observation_space(a) is space
    assert infos["robot_1"] == {"tick": 0, "seen": False, "captured": False, "failed": False}
    obs, rewards, terms, truncs, infos = env.step({a: (0.1, 0.05) for a in env.agents})
    assert set(obs) == set(rewards) == set(terms) == set(truncs) == set(infos) == set(ROBOTS)
    assert all(r == -1.0 and type(r) is float for r in rewards.values())
    assert not any(terms.values()) and not any(truncs.values())
    assert all(type(t) is bool for t in terms.values())
    assert infos["robot_2"]["tick"] == 1


def test_sectors_are_the_engines_scan(in_source):
    env = hunt.ParallelEnv(WORLD, features=["sectors", "sector_hits"])
    sim = hunt.Simulation(WORLD, seed=4)
    obs, _ = env.reset(seed=4)
    for i, a in enumerate(ROBOTS):
        scan = sim.scan(i)
        assert np.allclose(obs[a][:9], [s["distance"] for s in scan], atol=1e-6)
        hits = obs[a][9:].reshape(9, 4)
        kinds = ["robot", "evader", "obstacle", "wall"]
        for t, s in enumerate(scan):
            expect = [float(s["hit"] and s["what"] == k) for k in kinds]
            assert list(hits[t]) == expect, (a, t, s)


def test_evader_feature_when_seen(in_source):
    # robot_1 at (-6, -6) facing 45°, the evader put 2 m straight ahead of it.
    w = hunt.load_world(WORLD, {"evader.pose": [-6 + 2**0.5, -6 + 2**0.5, 0]})
    env = hunt.ParallelEnv(w, features=["evader"])
    obs, infos = env.reset()
    seen, dist, bearing = obs["robot_1"]
    assert seen == 1.0 and dist == pytest.approx(2.0, abs=1e-5) and bearing == pytest.approx(0.0, abs=1e-5)
    assert infos["robot_1"]["seen"]
    env = hunt.ParallelEnv(w, features=["evader"], normalize=True)
    seen, dist, bearing = env.reset()[0]["robot_1"]
    assert dist == pytest.approx(2.0 / 3.0, abs=1e-5)  # sensing range 3
    assert env.observation_space("robot_1").low.tolist() == [0, 0, -1]


def test_robots_feature_nearest_first_in_the_local_frame(in_source):
    env = hunt.ParallelEnv(WORLD, features=["robots"], k_robots=4)
    obs, _ = env.reset(seed=1)
    o = obs["robot_1"].reshape(4, 3)  # robot_1 at (-6, -6) heading 45°; 2, 3 one metre away, 4 at √2
    assert o[:, 0].tolist() == [1, 1, 1, 0]
    d = np.hypot(o[:3, 1], o[:3, 2])
    assert d == pytest.approx([1, 1, 2**0.5], abs=1e-6)
    assert o[2, 1:] == pytest.approx([2**0.5, 0.0], abs=1e-6)  # robot_4 straight ahead
    assert np.all(o[3] == 0)


def test_velocity_and_tick(in_source):
    env = hunt.ParallelEnv(WORLD, features=["velocity", "tick"], normalize=True, max_cycles=100)
    env.reset(seed=1)
    obs, *_ = env.step({"robot_1": (0.0, 0.1)})  # a full step straight ahead
    assert obs["robot_1"] == pytest.approx([1.0, 0.0, 0.01], abs=1e-5)
    assert obs["robot_2"] == pytest.approx([0.0, 0.0, 0.01], abs=1e-6)


def test_unknown_feature_and_evader_observing_itself_are_refused(in_source):
    with pytest.raises(ValueError, match="unknown observation feature 'lidar'"):
        hunt.ParallelEnv(WORLD, features=["lidar"])
    with pytest.raises(ValueError, match="cannot observe 'evader'"):
        hunt.ParallelEnv(WORLD, agents="evader", features=["sectors", "evader"])
    with pytest.raises(ValueError, match="twice"):
        hunt.ParallelEnv(WORLD, features=["tick", "tick"])
    with pytest.raises(ValueError, match="k_robots"):
        hunt.ParallelEnv(WORLD, k_robots=0)


def test_turn_is_clipped_to_pi_and_step_to_max_step(in_source):
    env = hunt.ParallelEnv(WORLD)
    env.reset(seed=1)
    h0, start = env.headings()[0], env.positions()
    env.step({"robot_1": np.array([10.0, 0.0])})  # clipped to a half turn
    assert (env.headings()[0] - h0) % (2 * np.pi) == pytest.approx(np.pi, abs=1e-6)
    env.reset(seed=1)
    env.step({"robot_1": (0.0, 5.0)})  # robot_1 at (-6, -6), heading 45°; max_step 0.1
    moved = env.positions()[0] - start[0]
    assert np.allclose(moved, 0.1 * np.array([np.cos(np.pi / 4), np.sin(np.pi / 4)]), atol=1e-6)
    assert np.array_equal(env.positions()[1:4], start[1:4])  # no action: they stay


def test_action_modes(in_source):
    start = hunt.Simulation(WORLD, seed=1).positions()
    heading = np.pi / 4
    # velocity: (vx, vy) in the robot's frame, per second (dt = 1): turn toward it, step |v|.
    env = hunt.ParallelEnv(WORLD, action_mode="velocity")
    env.reset(seed=1)
    env.step({"robot_1": (0.0, 0.05)})
    assert env.headings()[0] == pytest.approx(heading + np.pi / 2, abs=1e-6)
    assert np.linalg.norm(env.positions()[0] - start[0]) == pytest.approx(0.05, abs=1e-6)
    # ideal_point: direction optimization moves it at most max_step toward the point.
    env = hunt.ParallelEnv(WORLD, action_mode="ideal_point")
    env.reset(seed=1)
    env.step({"robot_1": (0.0, 0.0)})  # its own position: it stays
    assert np.allclose(env.positions()[0], start[0])
    env.step({"robot_1": (2.0, 0.0)})  # two metres ahead, free space
    assert env.positions()[0] - start[0] == pytest.approx(0.1 * np.array([np.cos(heading), np.sin(heading)]), abs=1e-6)
    # normalized: every number in [-1, 1]; step -1 is none, +1 max_step.
    env = hunt.ParallelEnv(WORLD, normalize_actions=True)
    assert env.action_space("robot_1").low.tolist() == [-1, -1] and env.action_space("robot_1").high.tolist() == [1, 1]
    env.reset(seed=1)
    env.step({"robot_1": (0.5, 1.0)})
    assert env.headings()[0] == pytest.approx(heading + np.pi / 2, abs=1e-6)
    assert np.linalg.norm(env.positions()[0] - start[0]) == pytest.approx(0.1, abs=1e-6)
    with pytest.raises(ValueError, match="action_mode"):
        hunt.ParallelEnv(WORLD, action_mode="force")


def test_ideal_point_goes_through_direction_optimization(in_source):
    # robot_1 always wants a point 3 m ahead: it keeps moving a full step a tick, turning away
    # from the walls and the robots so that no sector reads closer than D_safe (0.3, bcsla §4.6).
    env = hunt.ParallelEnv(WORLD, action_mode="ideal_point", features=["sectors"])
    env.reset(seed=1)
    path, nearest, last = 0.0, np.inf, env.positions()[0]
    for _ in range(150):
        obs, *_ = env.step({"robot_1": (3.0, 0.0), "robot_2": (0.0, 0.0), "robot_3": (0.0, 0.0), "robot_4": (0.0, 0.0)})
        p = env.positions()[0]
        path, last = path + np.linalg.norm(p - last), p
        nearest = min(nearest, obs["robot_1"].min())
    assert path == pytest.approx(15.0, abs=0.3) and nearest >= 0.3


@pytest.mark.parametrize("bad, why", [
    (0.5, "expected an array of shape \\(2,\\) or two numbers, got float"),
    ((1.0, 2.0, 3.0), "expected two numbers, got 3"),
    (np.zeros(3), "expected shape \\(2,\\), got \\(3,\\)"),
    (np.zeros((1, 2)), "expected shape \\(2,\\), got \\(1, 2\\)"),
    (np.array(["a", "b"]), "expected a real dtype"),
    (np.array([1 + 2j, 0]), "expected a real dtype"),
    (("a", 1.0), "expected real numbers, got str"),
    ((True, 1.0), "expected real numbers, got bool"),
    (None, "got NoneType"),
    ((np.nan, 0.0), "must be finite"),
    ((0.0, np.inf), "must be finite"),
])
def test_bad_actions_are_value_errors(in_source, bad, why):
    env = hunt.ParallelEnv(WORLD)
    env.reset(seed=1)
    before = env.positions()
    with pytest.raises(ValueError, match=why):
        env.step({"robot_1": bad})
    assert env.tick == 0 and np.array_equal(env.positions(), before)  # nothing happened
    env.step({"robot_1": np.array([0, 1], np.int64), "robot_2": [np.float32(0.1), 0.05]})  # ints, numpy scalars
    assert env.tick == 1


def test_unknown_and_finished_agents_are_refused(in_source):
    env = hunt.ParallelEnv(hunt.load_world(WORLD, {"robots[3].fail_at": 3}))
    env.reset(seed=1)
    with pytest.raises(ValueError, match="'robot_9' is not an agent"):
        env.step({"robot_9": (0, 0)})
    with pytest.raises(ValueError, match="'evader_0' is not an agent"):
        env.step({"evader_0": (0, 0)})  # the evader is not learning here
    with pytest.raises(ValueError, match="1 is not an agent"):
        env.step({1: (0, 0)})
    env.step({}), env.step({})
    assert "robot_4" not in env.agents
    with pytest.raises(ValueError, match="robot_4 is not an agent any more"):
        env.step({"robot_4": (0, 0)})


def test_step_before_reset_and_after_the_end(in_source):
    env = hunt.ParallelEnv(hunt.load_world(WORLD, {"max_steps": 2}))
    with pytest.raises(ValueError, match="reset"):
        env.step({})
    with pytest.raises(ValueError, match="reset"):
        env.state()
    env.reset()
    env.step({}), env.step({})
    assert env.agents == []
    with pytest.raises(ValueError, match="ended"):
        env.step({})


def test_a_failed_robot_is_terminated_that_tick_and_leaves(in_source):
    # fail_at 5: robot_4 stops before tick 5's decisions, so tick 4 is the last it acts in.
    env = hunt.ParallelEnv(hunt.load_world(WORLD, {"robots[3].fail_at": 5}))
    env.reset(seed=2)
    for t in range(1, 4):
        *_, terms, _, infos = env.step({a: (0.0, 0.1) for a in env.agents})
        assert not terms["robot_4"] and not infos["robot_4"]["failed"]
    obs, rewards, terms, truncs, infos = env.step({a: (0.0, 0.1) for a in env.agents})
    assert terms["robot_4"] and not truncs["robot_4"] and infos["robot_4"]["failed"]
    assert not any(terms[a] for a in ROBOTS[:3]) and "robot_4" in obs
    assert env.agents == ROBOTS[:3]
    stopped = env.positions()[3]
    obs, *_ = env.step({a: (0.0, 0.1) for a in env.agents})
    assert set(obs) == set(ROBOTS[:3]) and np.array_equal(env.positions()[3], stopped)
    assert env.state()[3 * 5 + 4] == 1.0  # its `failed` in the global state


def test_truncation_at_max_steps_and_max_cycles(in_source):
    env = hunt.ParallelEnv(hunt.load_world(WORLD, {"max_steps": 3}), step_reward=-0.5)
    env.reset()
    for t in range(3):
        obs, rewards, terms, truncs, infos = env.step({})
    assert all(truncs.values()) and not any(terms.values()) and env.agents == [] and env.outcome == "timeout"
    assert all(r == -0.5 for r in rewards.values())
    env = hunt.ParallelEnv(WORLD, max_cycles=4)
    env.reset(seed=1)
    for t in range(4):
        assert env.agents
        *_, truncs, _ = env.step({})
    assert all(truncs.values()) and env.agents == [] and env.outcome == "running"
    env.max_cycles = 2  # read at the next reset
    env.reset(seed=1)
    env.step({}), env.step({})
    assert env.agents == []
    with pytest.raises(ValueError, match="max_cycles"):
        env.max_cycles = 0


def test_capture_rewards_and_terminations(in_source):
    env = hunt.ParallelEnv(WORLD, capture_reward=7.0, action_mode="ideal_point")
    env.reset(seed=7)
    chaser = _Chaser()
    while env.agents:
        last, rewards, terms, truncs, infos = env.step(chaser.act(env))
    assert env.outcome == "captured", env.outcome
    assert all(terms.values()) and all(r == -1.0 + 7.0 for r in rewards.values())
    assert all(i["captured"] for i in infos.values())


class _Chaser:
    """Heads for the evader's position as the robots perceive it, else ahead; through the
    ideal-point action (direction optimization does the avoiding)."""

    def __init__(self):
        self.rng = np.random.default_rng(1)
        self.obs = None

    def act(self, env):
        out = {}
        for i, a in enumerate(env.agents):
            pos, head = env.positions(), env.headings()
            k = env.possible_agents.index(a)
            rel = pos[-1] - pos[k]
            c, s = np.cos(head[k]), np.sin(head[k])
            local = np.array([c * rel[0] + s * rel[1], -s * rel[0] + c * rel[1]])
            out[a] = local if np.linalg.norm(local) < 3 else (1.0, self.rng.normal(0, 0.5))
        return out


def test_evader_as_the_agent(in_source):
    env = hunt.ParallelEnv(WORLD, agents="evader")
    assert env.possible_agents == ["evader_0"]
    obs, infos = env.reset(seed=3)
    assert obs["evader_0"].shape == (9 + 36 + 6 + 2 + 1,)
    assert env.observation_labels("evader_0")[45] == "robots[0].seen"
    start = env.positions()[-1]
    for _ in range(5):
        obs, rewards, *_ = env.step({"evader_0": (0.0, 0.0)})
    assert np.array_equal(env.positions()[-1], start)  # it does what it is told
    assert rewards == {"evader_0": 1.0}  # the opposite of a robot's -1
    assert not np.array_equal(env.positions()[0], hunt.Simulation(WORLD, seed=3).positions()[0])  # robots hunt


def test_all_learn_and_rewards_are_opposite_at_capture(in_source):
    # The evader stays in a corner; three robots close in on it through ideal points.
    w = hunt.load_world(WORLD, {"evader.pose": [7.6, 7.6, 0], "robots[0].pose": [6.6, 7.6, 0],
                                "robots[1].pose": [7.6, 6.6, 90], "robots[2].pose": [6.9, 6.9, 45]})
    env = hunt.ParallelEnv(w, agents="all", capture_reward=10.0, action_mode="ideal_point")
    assert env.possible_agents == ROBOTS + ["evader_0"]
    env.reset()
    for _ in range(30):
        pos, head = env.positions(), env.headings()
        actions = {"evader_0": (0.0, 0.0)}
        for k, a in enumerate(ROBOTS):
            rel, c, s = pos[-1] - pos[k], np.cos(head[k]), np.sin(head[k])
            actions[a] = (c * rel[0] + s * rel[1], -s * rel[0] + c * rel[1])
        _, rewards, terms, _, _ = env.step(actions)
        if not env.agents:
            break
        assert rewards["evader_0"] == -rewards["robot_1"] == 1.0
    assert env.outcome == "captured" and all(terms.values())
    assert rewards["evader_0"] == -9.0 and all(rewards[a] == 9.0 for a in ROBOTS)


def test_reward_fn_per_agent(in_source):
    seen = []

    def reward(env, agent, obs, info):
        seen.append((agent, info["tick"], obs.shape))
        return float(env.positions()[env.possible_agents.index(agent)][0])

    env = hunt.ParallelEnv(WORLD, reward_fn=reward)
    env.reset(seed=1)
    _, rewards, *_ = env.step({})
    assert rewards == {"robot_1": -6.0, "robot_2": -5.0, "robot_3": -6.0, "robot_4": -5.0}
    assert seen[0] == ("robot_1", 1, (51,))
    env = hunt.ParallelEnv(WORLD, reward_fn=lambda *a: float("nan"))
    env.reset(seed=1)
    with pytest.raises(ValueError, match="finite"):
        env.step({})
    with pytest.raises(ValueError, match="callable"):
        hunt.ParallelEnv(WORLD, reward_fn=3)


def test_same_seed_same_episode_and_the_seed_sequence(in_source):
    env = hunt.ParallelEnv(WORLD)
    a, b = rollout(env, 5, 60), rollout(env, 5, 60)
    assert np.array_equal(a, b)
    evader = env.positions()[-1]
    rollout(env, 6, 60)
    assert not np.array_equal(evader, env.positions()[-1])  # another seed, another evader
    # reset() continues the sequence the last seeded reset started: distinct episodes, the
    # same sequence from the same seed.
    env.reset(seed=11)
    first = [env.episode_seed]
    for _ in range(4):
        env.reset()
        first.append(env.episode_seed)
    env.reset(seed=11)
    again = [env.episode_seed] + [env.reset() and env.episode_seed for _ in range(4)]
    assert first == again and first[0] == 11 and len(set(first)) == 5
    # The first reset without a seed is the world's own episode, as `hunt run` runs it.
    fresh = hunt.ParallelEnv(WORLD)
    fresh.reset()
    assert fresh.episode_seed == 7 == fresh.world.seed
    with pytest.raises(ValueError, match="seed"):
        fresh.reset(seed=-1)


def test_random_conditions_are_drawn_per_episode(in_source, tmp_path):
    text = (in_source / WORLD).read_text() + "randomize:\n  evader.pose[0]: {uniform: [1, 6]}\n"
    path = tmp_path / "random_arena.yaml"
    path.write_text(text)
    env = hunt.ParallelEnv(str(path))
    xs = []
    env.reset(seed=1)
    for _ in range(4):
        xs.append(env.positions()[-1][0])
        env.reset()
    assert len(set(xs)) == 4 and all(1 <= x <= 6 for x in xs)
    env.reset(seed=3)
    sim = hunt.Simulation(str(path), seed=3)  # as `hunt run --seed 3` draws it
    assert env.positions()[-1][0] == sim.positions()[-1][0]


def test_state_and_state_space(in_source):
    env = hunt.ParallelEnv(WORLD)
    env.reset(seed=1)
    s = env.state()
    assert s.shape == env.state_space.shape == (5 * 5 + 1,) and env.state_space.contains(s)
    assert s[:5].tolist() == pytest.approx([-6, -6, np.cos(np.pi / 4), np.sin(np.pi / 4), 0], abs=1e-6)
    assert env.state_space.low[0] == -8 and env.state_space.high[1] == 8  # the walls
    norm = hunt.ParallelEnv(WORLD, normalize=True)
    norm.reset(seed=1)
    assert norm.state()[:2].tolist() == pytest.approx([-0.75, -0.75])


def test_render_modes(in_source, capsys):
    env = hunt.ParallelEnv(WORLD, render_mode="rgb_array", render_size=(120, 90))
    env.reset(seed=1)
    frame = env.render()
    assert frame.shape == (90, 120, 3) and frame.dtype == np.uint8
    env = hunt.ParallelEnv(WORLD, render_mode="ansi")
    env.reset(seed=1)
    text = env.render()
    assert text.splitlines()[0] == "greedy-arena: tick 0, running" and "robot_1" in text and "evader_0" in text
    env = hunt.ParallelEnv(WORLD, render_mode="human")
    env.reset(seed=1)
    assert env.render() is None and "robot_4" in capsys.readouterr().out
    env = hunt.ParallelEnv(WORLD)
    env.reset(seed=1)
    with pytest.warns(UserWarning, match="render_mode is None"):
        assert env.render() is None
    with pytest.raises(ValueError, match="render_mode"):
        hunt.ParallelEnv(WORLD, render_mode="window")


def test_non_step_world_is_refused(in_source):
    with pytest.raises(ValueError, match="only step agents"):
        hunt.ParallelEnv("worlds/ddr_increase.yaml")
    with pytest.raises(ValueError, match="unknown agent 'robot_7'"):
        hunt.ParallelEnv(WORLD, agents=["robot_7"])
    with pytest.raises(ValueError, match="neither"):
        hunt.ParallelEnv(WORLD, agents="team")


def test_environments_step_in_python_threads_without_the_gil(in_source):
    # Each thread its own environment: the same episodes as one after the other.
    import threading

    def episode(seed, out):
        env = hunt.ParallelEnv(WORLD, max_cycles=300)
        out[seed] = rollout(env, seed, 300, rng_seed=seed)

    alone, together = {}, {}
    for s in (1, 2, 3):
        episode(s, alone)
    threads = [threading.Thread(target=episode, args=(s, together)) for s in (1, 2, 3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(np.array_equal(alone[s], together[s]) for s in (1, 2, 3))
