# The RL ecosystem's own conformance suites against hunt's environments: PettingZoo's API,
# seed, max_cycles, render and state tests; Gymnasium's env checker and vector environments;
# SuperSuit's vector wrappers with processes. Gymnasium, PettingZoo and SuperSuit come from an
# installed copy or the source snapshots beside the repository (conftest.py); without either
# these tests skip, and where the snapshots exist a skip fails the run.
import types
import warnings

import numpy as np
import pytest

import hunt
from conftest import ECOSYSTEM_FROM, ECOSYSTEM_MISSING, SOURCE_DIR, sanitizer_for_children

WORLDS = ["worlds/greedy_arena.yaml", "worlds/bcsla_sim1.yaml", "worlds/lilcs_sim2.yaml"]
AGENTS = ["robots", "evader", "all"]


@pytest.fixture
def ecosystem(in_source):
    if ECOSYSTEM_MISSING:
        pytest.skip(ECOSYSTEM_MISSING)
    return ECOSYSTEM_FROM


def no_warnings(record, allowed=()):
    left = [str(w.message) for w in record if not any(a in str(w.message) for a in allowed)]
    assert not left, left


@pytest.mark.parametrize("agents", AGENTS)
@pytest.mark.parametrize("world", WORLDS)
def test_pettingzoo_suites(ecosystem, world, agents, capsys):
    import pettingzoo
    from pettingzoo.test import api_test, max_cycles_test, parallel_api_test, parallel_seed_test, render_test, seed_test
    from pettingzoo.test.state_test import state_test
    from pettingzoo.utils.conversions import parallel_to_aec

    def make(**kw):
        return hunt.ParallelEnv(world, agents=agents, render_size=(48, 48), **kw)

    assert isinstance(make(), pettingzoo.ParallelEnv)
    with warnings.catch_warnings(record=True) as record:
        warnings.simplefilter("always")
        parallel_api_test(make(), num_cycles=1000)
        parallel_seed_test(make)
        api_test(parallel_to_aec(make()), num_cycles=300)
        seed_test(lambda: parallel_to_aec(make()))
        max_cycles_test(types.SimpleNamespace(parallel_env=make, env=lambda **kw: parallel_to_aec(make(**kw))))
        render_test(lambda render_mode=None: parallel_to_aec(make(render_mode=render_mode)))
        state_test(parallel_to_aec(make()), make())
    # The robots' observations and the evader's differ in size (as in PettingZoo's simple_tag,
    # which its suites list as expected to).
    differ = ("Observations are different shapes", "Agents have different observation space sizes")
    no_warnings(record, allowed=differ if agents == "all" else ())
    assert "Passed Parallel API test" in capsys.readouterr().out


@pytest.mark.parametrize("world", WORLDS)
@pytest.mark.parametrize("agent", ["robot_1", "evader_0"])
def test_gymnasium_check_env_on_the_single_agent_adapter(ecosystem, world, agent):
    import gymnasium
    from gymnasium.utils.env_checker import check_env

    with warnings.catch_warnings(record=True) as record:
        warnings.simplefilter("always")
        # Made through the registry, so the checker also builds it in every render mode.
        env = gymnasium.make("hunt.env_single:hunt/SingleAgent-v0", world=world, agent=agent, normalize=True,
                             normalize_actions=True, render_size=(48, 48))
        assert isinstance(env.unwrapped, hunt.SingleAgentEnv) and isinstance(env.unwrapped, gymnasium.Env)
        check_env(env.unwrapped)
        check_env(hunt.SingleAgentEnv(world, agent, action_mode="ideal_point", max_cycles=50))
    # Only Stable-Baselines' advice for the raw-unit action space of the second one.
    no_warnings(record, allowed=("symmetric and normalized", "not having a spec"))


def _single_agent_envs(world, n, **kw):
    return [lambda: hunt.SingleAgentEnv(world, "robot_2", max_cycles=40, **kw) for _ in range(n)]


@pytest.mark.parametrize("mode", ["next_step", "same_step"])
def test_vector_form_steps_as_gymnasiums_sync_vector_env(ecosystem, mode):
    import gymnasium
    from gymnasium.utils.env_checker import data_equivalence

    world, K = hunt.load_world("worlds/lilcs_sim2.yaml"), 4
    ours = hunt.VectorEnv(world, K, agents="robot_2", single_agent=True, max_cycles=40, autoreset_mode=mode,
                          threads=2)
    modes = {"next_step": gymnasium.vector.AutoresetMode.NEXT_STEP, "same_step": gymnasium.vector.AutoresetMode.SAME_STEP}
    theirs = gymnasium.vector.SyncVectorEnv(_single_agent_envs(world, K), autoreset_mode=modes[mode])
    assert isinstance(ours, gymnasium.vector.VectorEnv)
    assert ours.single_observation_space == theirs.single_observation_space
    assert ours.single_action_space == theirs.single_action_space
    assert ours.observation_space == theirs.observation_space and ours.action_space == theirs.action_space
    assert ours.metadata["autoreset_mode"] == theirs.metadata["autoreset_mode"]
    a = ours.reset(seed=21)
    b = theirs.reset(seed=21)
    assert data_equivalence(a, b, exact=True)
    rng = np.random.default_rng(0)
    for t in range(130):  # three episodes and more, robot 2 failing at tick 38 in each
        act = rng.uniform(ours.action_space.low, ours.action_space.high).astype(np.float32)
        a, b = ours.step(act), theirs.step(act)
        assert data_equivalence(a, b, exact=True), t
    ours.reset(seed=[5, None, 7, None], options={"reset_mask": np.array([True, False, True, False])})
    theirs.reset(seed=[5, None, 7, None], options={"reset_mask": np.array([True, False, True, False])})
    act = np.zeros((K, 2), np.float32)
    assert data_equivalence(ours.step(act), theirs.step(act), exact=True)


def test_spawned_async_vector_env_is_distinct_and_deterministic(ecosystem):
    import gymnasium
    from gymnasium.utils.env_checker import data_equivalence

    world, K = hunt.load_world("worlds/greedy_arena.yaml"), 4
    sync = gymnasium.vector.SyncVectorEnv(_single_agent_envs(world, K))
    with sanitizer_for_children():
        spawned = gymnasium.vector.AsyncVectorEnv(_single_agent_envs(world, K), context="spawn")
    try:
        rng = np.random.default_rng(1)
        a, b = sync.reset(seed=3), spawned.reset(seed=3)
        assert data_equivalence(a, b, exact=True)
        seeds = []
        for t in range(130):
            if t % 41 == 0:  # each episode's first step (the next-step autoreset starts it)
                seeds += [e.episode_seed for e in sync.get_attr("parallel_env")]
            act = rng.uniform(sync.action_space.low, sync.action_space.high).astype(np.float32)
            a, b = sync.step(act), spawned.step(act)
            assert data_equivalence(a, b, exact=True), t
        assert len(seeds) == 4 * K and len(set(seeds)) == 4 * K  # every episode a distinct one
    finally:
        spawned.close()


def _supersuit_vec(world, copies, max_cycles=None):
    import supersuit as ss

    env = ss.normalize_obs_v0(ss.black_death_v3(hunt.ParallelEnv(world, max_cycles=max_cycles)))
    return ss.concat_vec_envs_v1(ss.pettingzoo_env_to_vec_env_v1(env), copies, num_cpus=2, base_class="gymnasium")


def _supersuit_run(world, copies, steps, seed, max_cycles=None):
    vec = _supersuit_vec(world, copies, max_cycles)
    try:
        rng = np.random.default_rng(2)
        obs, _ = vec.reset(seed=seed)
        out = [obs]
        for t in range(steps):
            act = np.stack([rng.uniform(vec.action_space.low, vec.action_space.high) for _ in range(vec.num_envs)])
            obs, rewards, terms, truncs, _ = vec.step(act)
            out.append(obs)
            assert obs.min() >= 0.0 and obs.max() <= 1.0  # normalize_obs_v0 on finite bounds
        return np.stack(out)
    finally:
        vec.close()


@pytest.mark.parametrize("world", WORLDS)
def test_supersuit_vector_envs_with_processes(ecosystem, world):
    runs = [_supersuit_run(world, 3, 50, 11) for _ in range(2)]
    assert np.array_equal(runs[0], runs[1])
    # Copy c's episode is seed 11 + c; its agents in order, normalized by the observation space.
    n = len(hunt.load_world(world).robot_ids)
    for c in range(3):
        p = hunt.ParallelEnv(world)
        obs, _ = p.reset(seed=11 + c)
        space = p.observation_space("robot_1")
        for i, a in enumerate(p.possible_agents):
            expect = (obs[a] - space.low) / (space.high - space.low)
            assert np.allclose(runs[0][0][c * n + i], expect, atol=1e-6)


def test_supersuit_copies_are_distinct_episodes(ecosystem, tmp_path):
    # A world whose robots start with headings drawn per seed, so that episodes differ at once.
    # Two processes of one copy each (SuperSuit seeds process p's copy c with seed + p + c), and
    # their automatic resets after 3 ticks: four distinct episodes.
    path = tmp_path / "arena.yaml"
    path.write_text((SOURCE_DIR / "worlds/greedy_arena.yaml").read_text()
                    + "randomize:\n  robots[*].pose[2]: {uniform: [0, 360]}\n")
    run = _supersuit_run(str(path), 2, 3, 5, max_cycles=3).reshape(4, 2, 4, -1)
    starts = {run[0, c].tobytes() for c in range(2)} | {run[3, c].tobytes() for c in range(2)}
    assert len(starts) == 4


def test_spaces_are_gymnasium_boxes_that_compose(ecosystem):
    import pickle

    import gymnasium

    env = hunt.ParallelEnv("worlds/greedy_arena.yaml", agents="all")
    # What RLlib's PettingZoo wrapper does with them: one Dict of the agents' spaces.
    obs_space = gymnasium.spaces.Dict({a: env.observation_space(a) for a in env.possible_agents})
    act_space = gymnasium.spaces.Dict({a: env.action_space(a) for a in env.possible_agents})
    obs_space.seed(4)
    act_space.seed(4)
    assert obs_space.contains(obs_space.sample()) and act_space.contains(act_space.sample())
    obs, _ = env.reset(seed=1)
    assert obs_space.contains(obs)
    space = env.action_space("robot_1")
    plain = gymnasium.spaces.Box(space.low, space.high, dtype=np.float32)
    assert space == plain and plain == space and space != env.observation_space("robot_1")
    assert gymnasium.spaces.flatdim(obs_space) == sum(env.observation_space(a).shape[0] for a in env.possible_agents)
    assert pickle.loads(pickle.dumps(obs_space)) == obs_space
