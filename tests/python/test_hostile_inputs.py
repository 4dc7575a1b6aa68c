# Hostile input through the Python entry points (issue 29): override values as load_world takes
# them (numpy scalars, strings that are text, '#' as data), names checked after YAML's escapes,
# strategy and parameter names as a world file can write them, and property tests that throw
# seeded random values at load_world's overrides and ParallelEnv.step's actions.
import math
import random
import re

import numpy as np
import pytest

import hunt

WORLD = "worlds/greedy_arena.yaml"


# -- override values ---------------------------------------------------------------------------

def test_numpy_scalars_are_override_values(in_source):
    w = hunt.load_world("worlds/bcsla_sim1.yaml", {"max_steps": np.int64(50), "team.params.r_s": np.float64(2.5),
                                                   "team.params.catch_exit": np.bool_(False),
                                                   "evader.pose": [np.int32(1), np.float32(2.5), 0]})
    assert w.max_steps == 50 and w.team_params["r_s"] == 2.5 and w.team_params["catch_exit"] is False
    assert w.overrides[0] == "max_steps=50"


def test_a_hash_in_a_string_is_data_not_a_comment(in_source):
    assert hunt.load_world(WORLD, {"name": "run #2"}).name == "run #2"
    assert hunt.load_world(WORLD, {"name": "a: b, [c] {d} 'e' \"f\" \u00e9\u00a0"}).name == "a: b, [c] {d} 'e' \"f\" \u00e9\u00a0"


def test_a_string_is_text_where_a_number_is_read(in_source):
    with pytest.raises(hunt.InputError, match=r"max_steps: expected a number, got the string '200'"):
        hunt.load_world(WORLD, {"max_steps": "200"})
    with pytest.raises(hunt.InputError, match=r"tagged !!str"):
        hunt.load_world(WORLD, ["max_steps=!!str 200"])


def test_override_keys_are_key_paths(in_source):
    for bad in ("", "max_steps=1", 3):
        with pytest.raises(ValueError, match="override key"):
            hunt.load_world(WORLD, {bad: 1})


def test_escapes_that_are_not_utf8_are_input_errors(in_source):
    # yaml-cpp reads \N as the byte 0x85: world.name raised UnicodeDecodeError.
    for text in ('name="a\\Nb"', 'name="a\\_b"', 'description="\\N"'):
        with pytest.raises(hunt.InputError, match="is not UTF-8"):
            hunt.load_world(WORLD, [text])
    with pytest.raises(hunt.InputError, match="control character U\\+0085"):
        hunt.load_world(WORLD, {"name": "a\u0085b"})
    with pytest.raises(hunt.InputError, match="more than one YAML document"):
        hunt.load_world(WORLD, ["max_steps=200\n---\n300"])


# -- registrations -----------------------------------------------------------------------------

class _Still:
    def decide(self, view):
        return np.full((len(view.ids), 2), np.nan)


@pytest.mark.parametrize("params,message", [
    ({"a.b": 1.0}, "letters, digits and '_' only"),
    ({"a b": 1.0}, "letters, digits and '_' only"),
    ({"x=1": 1.0}, "letters, digits and '_' only"),
    ({"1st": 1.0}, "does not start with a digit"),
    ({"g": hunt.Param(np.int64(5), lo=0, hi=np.int64(3))}, "outside its own range"),
])
def test_parameter_names_and_defaults_are_checked(params, message):
    with pytest.raises(ValueError, match=message):
        hunt.register_team_strategy("py-hostile-params", lambda w: _Still(), params=params)
    assert "py-hostile-params" not in hunt._hunt._team_factories


def test_numpy_defaults_keep_their_kind(in_source, tmp_path):
    got = []
    hunt.register_team_strategy("py-numpy-defaults", lambda w: got.append(dict(w.team_params)) or _Still(),
                                params={"on": np.bool_(True), "n": np.int64(3), "g": np.float64(0.5)})
    text = open("worlds/lilcs_sim1.yaml").read().replace("team:\n  strategy: lilcs", "team:\n  strategy: py-numpy-defaults")
    text = re.sub(r"(?m)^narrative:.*\n", "", text)  # the paper's narrative tells of its lilcs team
    f = tmp_path / "w.yaml"
    f.write_text(text)
    hunt.run(hunt.load_world(f, {"max_steps": 2}))
    assert got == [{"on": True, "n": 3, "g": 0.5}]
    assert {k: type(v) for k, v in got[0].items()} == {"on": bool, "n": int, "g": float}


# -- property tests: seeded random inputs ------------------------------------------------------

def _random_text(rng):
    pool = ["a", "Z", "0", " ", "#", ":", "-", "'", '"', "\\", "/", "{", "}", "[", "]", ",", "&", "*", "!", "|",
            ">", "%", "@", "`", "\n", "\t", "\r", "\x00", "\x7f", "\u0085", "\u00a0", "\u00e9", "\u2028", "\U0001F40D",
            "null", "true", "~", "---", "...", "..", "."]
    return "".join(rng.choice(pool) for _ in range(rng.randint(0, 8)))


def _name_is_fine(s):
    """The rule of a name (docs/worlds.md): what load_world must accept, and nothing else."""
    if not s or len(s.encode()) > 255 or s in (".", "..") or "/" in s or "\\" in s:
        return False
    return not any(ord(c) < 0x20 or 0x7f <= ord(c) <= 0x9f for c in s)


def _random_number(rng):
    return rng.choice([
        lambda: rng.randint(-5, 5000), lambda: rng.uniform(-10, 10), lambda: np.int64(rng.randint(1, 900)),
        lambda: np.float64(rng.uniform(0, 1)), lambda: np.int8(rng.randint(1, 100)), lambda: np.bool_(rng.random() < 0.5),
        lambda: rng.random() < 0.5, lambda: float("nan"), lambda: float("inf"), lambda: 1e308, lambda: str(rng.randint(1, 9)),
        lambda: [rng.randint(0, 3)], lambda: None, lambda: {"x": 1},
    ])()


def test_property_load_world_overrides(in_source):
    rng = random.Random(29)
    for _ in range(300):
        name = _random_text(rng)
        try:
            w = hunt.load_world(WORLD, {"name": name})
        except hunt.InputError as e:
            assert not _name_is_fine(name), (name, str(e))
            assert str(e).startswith('--set name='), str(e)
        else:
            assert _name_is_fine(name), name
            assert w.name == name  # byte for byte: a str is text
        v = _random_number(rng)
        try:
            w = hunt.load_world(WORLD, {"max_steps": v})
        except (hunt.InputError, TypeError) as e:
            ok = (isinstance(v, (int, np.integer)) and not isinstance(v, (bool, np.bool_)) and 1 <= int(v) <= 10**7)
            assert not ok, (v, str(e))
        else:
            assert isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, (bool, np.bool_))
            assert not isinstance(v, str)
            assert w.max_steps == v


def _random_action(rng):
    return rng.choice([
        lambda: (rng.uniform(-1, 1), rng.uniform(-1, 1)), lambda: np.array([rng.uniform(-1, 1), 0.0]),
        lambda: np.zeros(2, np.int32), lambda: rng.uniform(-1, 1), lambda: np.float64(0.5), lambda: np.zeros(3),
        lambda: np.zeros((1, 2)), lambda: (1.0,), lambda: (True, 0.0), lambda: ("a", 0.0), lambda: None,
        lambda: (float("nan"), 0.0), lambda: [0.0, float("inf")], lambda: np.array([1 + 1j, 0]), lambda: {"x": 1},
    ])()


def _action_is_fine(a):
    if isinstance(a, np.ndarray):
        return a.shape == (2,) and a.dtype.kind in "fiu" and bool(np.all(np.isfinite(a)))
    if isinstance(a, (tuple, list)) and len(a) == 2:
        return all(isinstance(x, (int, float, np.integer, np.floating)) and not isinstance(x, (bool, np.bool_))
                   and math.isfinite(x) for x in a)
    return False


def test_property_parallel_env_step(in_source):
    rng = random.Random(2929)
    env = hunt.ParallelEnv(WORLD)
    env.reset(seed=3)
    for _ in range(400):
        if not env.agents:
            env.reset(seed=rng.randint(0, 100))
        names = list(env.agents) + ["robot_99", "evader_0", "", 7]
        actions = {rng.choice(names): _random_action(rng) for _ in range(rng.randint(0, 4))}
        fine = all(k in env.agents and _action_is_fine(a) for k, a in actions.items())
        tick, before = env.tick, env.positions()
        try:
            obs, rewards, terms, truncs, infos = env.step(actions)
        except ValueError as e:
            assert not fine, (actions, str(e))
            assert env.tick == tick and np.array_equal(env.positions(), before)  # nothing happened
        else:
            assert fine, actions
            assert env.tick == tick + 1
            assert set(obs) == set(rewards) == set(terms) == set(truncs) == set(infos)
