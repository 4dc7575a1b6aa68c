# Evader strategies written in Python (hunt.register_evader_strategy): their views, world-frame
# targets, state names, capture test and parameters.
import csv

import numpy as np
import pytest

import hunt


class Dodger:
    """Runs from the mean of the robots it sees; wanders when it sees none."""

    def __init__(self, world):
        self.world = world

    def extra_columns(self):
        return ["seen"]

    def decide(self, view):
        assert view.world.bounds == self.world.bounds
        p = np.asarray(view.position)
        if len(view.robot_ids) == 0:
            turn = 0.4 * (2 * view.random() - 1)
            h = view.heading + turn
            return hunt.EvaderDecision(p + np.array([np.cos(h), np.sin(h)]), state="wander", extra=[0.0],
                                       directions=[h])
        away = p - view.robot_positions.mean(axis=0)
        return hunt.EvaderDecision(p + away, state="dodge", extra=[float(len(view.robot_ids))])


class North:
    def decide(self, view):
        return hunt.EvaderDecision(np.asarray(view.position) + (0.0, 5.0), state="north")


class CaughtAt10:
    def decide(self, view):
        return hunt.EvaderDecision(None, state="still")

    def captured(self, view):  # asked after each tick: view.tick is the next one's
        return view.tick > 10


hunt.register_evader_strategy("py-dodger", Dodger, summary="runs from the robots it sees",
                              params={"Q": 24, "L_safe": 0.39})
hunt.register_evader_strategy("py-north", lambda w: North())
hunt.register_evader_strategy("py-caught-at-10", lambda w: CaughtAt10())


def arena(tmp_path, evader, params=""):
    text = open("worlds/greedy_arena.yaml").read()
    text = text.replace("  strategy: safety-motion\n  params: {Q: 24, L_safe: 0.39}",
                        f"  strategy: {evader}\n" + (f"  params: {{{params}}}\n" if params else ""))
    f = tmp_path / f"{evader}.yaml"
    f.write_text(text)
    return f


def test_a_python_evader_runs_by_name(in_source, tmp_path):
    s = hunt.run(arena(tmp_path, "py-dodger"), seed=7, out=tmp_path / "run")
    assert s["evader_strategy"] == "py-dodger" and s["evader_params"] == {"Q": 24, "L_safe": 0.39}
    rows = list(csv.DictReader(open(tmp_path / "run/trace.csv")))
    evader_states = {r["state"] for r in rows if r["role"] == "evader"}
    assert {"wander", "dodge"} <= evader_states
    assert rows[0].keys() >= {"seen"}
    assert any(r["seen"] not in ("", "0") for r in rows if r["role"] == "evader")
    assert s["outcome"] in ("captured", "timeout")
    # The same seed, the same run (its random stream is the evader's own).
    assert hunt.run(arena(tmp_path, "py-dodger"), seed=7)["fingerprint"] == s["fingerprint"]


def test_its_targets_are_in_the_world_frame(in_source, tmp_path):
    ep = hunt.Episode(arena(tmp_path, "py-north"), seed=7)
    ep.step(1)
    before = ep.positions()[-1].copy()
    ep.step(1)
    assert ep.headings()[-1] == pytest.approx(np.pi / 2, abs=1e-9)
    assert ep.positions()[-1] - before == pytest.approx([0.0, 0.1], abs=1e-6)
    assert ep.states()[-1] == "north"


def test_its_capture_test_and_parameters(in_source, tmp_path):
    s = hunt.run(arena(tmp_path, "py-caught-at-10"), seed=7)
    assert (s["outcome"], s["capture_step"]) == ("captured", 10)
    # Without captured(): the papers' test with the declared Q and L_safe. A huge L_safe makes
    # every direction infeasible as soon as anything is sensed.
    cautious = hunt.run(arena(tmp_path, "py-dodger", "L_safe: 50"), seed=7)
    assert cautious["outcome"] == "captured" and cautious["steps"] < hunt.run(arena(tmp_path, "py-dodger"), seed=7)["steps"]
    with pytest.raises(hunt.InputError, match="evader.params.Q_safe"):
        hunt.load_world(arena(tmp_path, "py-dodger", "Q_safe: 3"))


@pytest.mark.parametrize("decide,message", [
    (lambda self, v: (1.0, 2.0), "expected a hunt.EvaderDecision"),
    (lambda self, v: hunt.EvaderDecision((0.0, 1.0), kind="controls"), "controls command for a step agent"),
    (lambda self, v: hunt.EvaderDecision((0.0, 1.0), state="a,b"), "no comma"),
    (lambda self, v: hunt.EvaderDecision((0.0, 1.0), directions=[float("nan")]), "finite"),
])
def test_a_malformed_evader_decision_is_refused(in_source, tmp_path, decide, message):
    name = f"py-bad-{abs(hash(message)) % 10**8}"
    hunt.register_evader_strategy(name, lambda w: type("E", (), {"decide": decide})())
    with pytest.raises(ValueError, match=message):
        hunt.Episode(arena(tmp_path, name), seed=7).step(2)


def test_registration_refusals():
    with pytest.raises(ValueError, match="safety-motion"):
        hunt.register_evader_strategy("safety-motion", lambda w: North())
    with pytest.raises(ValueError, match="py-north' is already registered"):
        hunt.register_evader_strategy("py-north", lambda w: North())
    with pytest.raises(TypeError, match="callable"):
        hunt.register_evader_strategy("py-evader-x", None)
    with pytest.raises(ValueError, match="kinematics 'wheels'"):
        hunt.register_evader_strategy("py-evader-y", lambda w: North(), kinematics=["wheels"])


def test_a_capture_test_must_answer_true_or_false(in_source, tmp_path):
    hunt.register_evader_strategy("py-evader-z", lambda w: type("E", (), {
        "decide": lambda self, v: hunt.EvaderDecision(None), "captured": lambda self, v: 1})())
    with pytest.raises(TypeError, match=r"captured\(view\) must return True or False"):
        hunt.Episode(arena(tmp_path, "py-evader-z"), seed=7).step(2)
