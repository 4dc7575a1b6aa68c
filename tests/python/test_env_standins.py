# Without Gymnasium and PettingZoo the environments stand alone, with stand-in spaces of the
# same interface (seed, np_random, ==, sample, contains, pickling). Run in a child interpreter
# in which those packages cannot be imported, whatever this one has.
import os
import subprocess
import sys
import textwrap

from conftest import SANITIZER_PRELOAD

CHILD = textwrap.dedent("""
    import sys
    for name in ("gymnasium", "pettingzoo", "supersuit"):
        sys.modules[name] = None  # import raises ImportError
    import copy, pickle
    import numpy as np
    import hunt
    from hunt.env_spaces import Box

    env = hunt.ParallelEnv("worlds/greedy_arena.yaml", agents="all")
    assert env.__class__.__mro__[1] is object
    space = env.action_space("robot_1")
    assert type(space) is Box and space.shape == (2,) and space.dtype == np.float32
    assert space == Box(space.low, space.high) and space != Box(space.low, space.high * 2)
    assert space.seed(3) == [3]
    a = [space.sample() for _ in range(300)]  # more than one batch
    space.seed(3)
    b = [space.sample() for _ in range(300)]
    assert all(np.array_equal(x, y) for x, y in zip(a, b)) and all(space.contains(x) for x in a)
    assert len({x.tobytes() for x in a}) == 300 and a[0] in space
    assert not space.contains(np.array([9.0, 0.0])) and not space.contains(np.zeros(3)) and not space.contains("x")
    c = pickle.loads(pickle.dumps(space))
    assert c == space and np.array_equal(c.sample(), space.sample())
    space.np_random = np.random.default_rng(1)  # a replaced generator is used from then on
    fresh = Box(space.low, space.high)
    fresh.np_random = np.random.default_rng(1)
    assert np.array_equal(space.sample(), fresh.sample())
    obs, infos = env.reset(seed=2)
    assert env.observation_space("evader_0").contains(obs["evader_0"])
    for _ in range(20):
        obs, rewards, terms, truncs, infos = env.step({n: env.action_space(n).sample() for n in env.agents})
    assert env.state_space.contains(env.state())
    assert np.array_equal(pickle.loads(pickle.dumps(env)).state(), env.state())
    v = hunt.VectorEnv("worlds/greedy_arena.yaml", 3, threads=2)
    o, _ = v.reset(seed=1)
    o, *_ = v.step(v.action_space.sample())
    assert v.observation_space.contains(o)
    s = hunt.SingleAgentEnv("worlds/greedy_arena.yaml", "robot_2", max_cycles=5)
    o, info = s.reset(seed=4)
    assert s.observation_space.contains(o) and info["tick"] == 0
    for _ in range(5):
        o, r, term, trunc, info = s.step(s.action_space.sample())
    assert trunc and not term and r == -1.0
    print("stand-ins ok")
""")


def test_environments_without_gymnasium_and_pettingzoo(in_source):
    env = dict(os.environ)
    if SANITIZER_PRELOAD:
        env["LD_PRELOAD"] = SANITIZER_PRELOAD
    out = subprocess.run([sys.executable, "-c", CHILD], cwd=in_source, env=env, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "stand-ins ok"
