# Registering Python strategies by name: what the loader then checks, and every refusal.
import numpy as np
import pytest

import hunt


class Still:
    def decide(self, view):
        return np.full((len(view.ids), 2), np.nan)


def world_with(tmp_path, team):
    # Another team in the file: the world's narrative (of the lilcs team) goes too, else the
    # loader refuses the pairing.
    text = open("worlds/lilcs_sim1.yaml").read().replace("team:\n  strategy: lilcs", team)
    text = "\n".join(l for l in text.split("\n") if not l.startswith("narrative:"))
    f = tmp_path / "w.yaml"
    f.write_text(text)
    return f


def test_parameters_get_the_kind_of_their_default(in_source, tmp_path):
    got = []
    hunt.register_team_strategy("py-kinds", lambda w: got.append(dict(w.team_params)) or Still(),
                                params={"n": 3, "on": False, "gain": hunt.Param(0.5, lo=0, hi=1, hi_open=True)})
    hunt.run(hunt.load_world(world_with(tmp_path, "team:\n  strategy: py-kinds\n  params: {n: 4, on: true}"),
                             {"max_steps": 2}))
    assert got == [{"n": 4, "on": True, "gain": 0.5}]
    assert {k: type(v) for k, v in got[0].items()} == {"n": int, "on": bool, "gain": float}
    for bad, said in (("{n: 2.5}", "team.params.n"), ("{on: 2}", "team.params.on"),
                      ("{gain: 1}", "team.params.gain"), ("{gain: -0.1}", "team.params.gain"),
                      ("{gian: 0.1}", "did you mean 'gain'")):
        with pytest.raises(hunt.InputError, match=said):
            hunt.load_world(world_with(tmp_path, f"team:\n  strategy: py-kinds\n  params: {bad}"))


@pytest.mark.parametrize("kw,error,message", [
    ({"name": "has space"}, ValueError, "letters, digits"),
    ({"name": "x" * 33}, ValueError, "1 to 32 characters"),
    ({"name": "-lead"}, ValueError, "starts with a letter or digit"),
    ({"name": "python:mine"}, ValueError, "letters, digits"),
    ({"params": {"g": "a"}}, TypeError, "is not a number or a bool"),
    ({"params": {3: 1.0}}, TypeError, "expected a string"),
    ({"params": {"g": hunt.Param(True, lo=0)}}, ValueError, "a bool takes no range"),
    ({"params": {"g": hunt.Param(1.0, lo="a")}}, TypeError, "lo 'a' is not a number"),
    ({"params": {"g": hunt.Param(5.0, lo=0, hi=1)}}, ValueError, "outside its own range"),
    ({"params": {"g": float("inf")}}, ValueError, "finite"),
    ({"params": {"g": 1e12}}, ValueError, "beyond the loader's bound"),
    ({"params": {"": 1.0}}, ValueError, "a key is empty"),
    ({"min_robots": 0}, ValueError, "min_robots"),
    ({"kinematics": []}, ValueError, "at least one kinematics"),
    ({"kinematics": ["legs"]}, ValueError, "kinematics 'legs'"),
])
def test_a_bad_registration_is_refused_and_leaves_the_name_free(kw, error, message):
    name = kw.pop("name", "py-refused")
    with pytest.raises(error, match=message):
        hunt.register_team_strategy(name, lambda w: Still(), **kw)
    assert name not in hunt._hunt._team_factories


def test_a_refused_registration_takes_nothing(in_source, tmp_path):
    with pytest.raises(ValueError):
        hunt.register_team_strategy("py-second-try", lambda w: Still(), params={"g": hunt.Param(5.0, lo=0, hi=1)})
    assert "py-second-try" not in hunt._hunt._team_factories
    hunt.register_team_strategy("py-second-try", lambda w: Still(), params={"g": 0.5})
    s = hunt.run(hunt.load_world(world_with(tmp_path, "team:\n  strategy: py-second-try"), {"max_steps": 2}))
    assert s["strategy"] == "py-second-try" and s["team_params"] == {"g": 0.5}


def test_robot_counts_and_kinematics_are_checked_by_the_loader(in_source, tmp_path):
    hunt.register_team_strategy("py-pair", lambda w: Still(), min_robots=1, max_robots=2)
    with pytest.raises(hunt.InputError, match="py-pair"):
        hunt.load_world(world_with(tmp_path, "team:\n  strategy: py-pair"))  # four robots
    hunt.register_team_strategy("py-wheels", lambda w: Still(), kinematics=["differential"])
    with pytest.raises(hunt.InputError, match="py-wheels"):
        hunt.load_world(world_with(tmp_path, "team:\n  strategy: py-wheels"))  # step robots


def test_a_factory_that_returns_no_strategy_is_a_type_error(in_source, tmp_path):
    hunt.register_team_strategy("py-returns-none", lambda w: None)
    with pytest.raises(TypeError, match="py-returns-none.*decide"):
        hunt.run(hunt.load_world(world_with(tmp_path, "team:\n  strategy: py-returns-none")))
