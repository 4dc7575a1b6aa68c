# What Python strategies return: hunt.TeamDecision's states, ideal points, commands, extra
# trace columns, debug geometry and summary block reach the trace, frames and summary.json;
# every malformed decision is refused naming its field.
import csv
import math

import numpy as np
import pytest

import hunt

ARENA = "worlds/greedy_arena.yaml"


def trace_rows(directory):
    with open(directory / "trace.csv", newline="") as f:
        return list(csv.DictReader(f))


class Labelled:
    """Stays still, naming states per robot, an ideal point, a leader and extra columns."""

    def extra_columns(self):
        return ["gain", "phase"]

    def summary_block(self):
        return ("labelled", {"ticks": self.ticks, "half": 0.5, "flag": True, "never": None})

    def __init__(self):
        self.ticks = 0

    def decide(self, view):
        self.ticks += 1
        n = len(view.ids)
        return hunt.TeamDecision(
            np.full((n, 2), np.nan), states=[f"s{i}" for i in view.ids], team_state="hold",
            ideal=view.positions + 1.0, extra=np.stack([view.ids * 1.5, np.full(n, view.tick)], 1),
            leader=int(view.ids[1]), circles=[(0.0, 0.0, 1.5, "r")], lines=[(0, 0, 1, 1)])


def test_states_ideal_extra_and_summary_block_are_written(in_source, tmp_path):
    w = hunt.load_world(ARENA, {"max_steps": 12})
    s = hunt.run(w, seed=7, team=Labelled(), out=tmp_path / "run")
    rows = trace_rows(tmp_path / "run")
    assert list(rows[0])[-2:] == ["gain", "phase"]
    tick3 = [r for r in rows if r["step"] == "3"]
    robots = [r for r in tick3 if r["role"] == "robot"]
    assert [r["state"] for r in robots] == ["s1", "s2", "s3", "s4"]
    assert all(r["leader"] == "2" for r in robots)
    assert [float(r["gain"]) for r in robots] == [1.5, 3.0, 4.5, 6.0]
    assert all(r["phase"] == "3" for r in robots)
    assert float(robots[0]["ideal_x"]) == pytest.approx(float(robots[0]["x"]) + 1.0, abs=1e-5)
    evader = [r for r in tick3 if r["role"] == "evader"][0]
    assert evader["gain"] == "" and evader["phase"] == ""
    assert s["labelled"] == {"ticks": 12, "half": 0.5, "flag": 1, "never": None}
    # The debug geometry, every tick, for `hunt view` and `hunt render` (shapes.csv).
    shapes = list(csv.DictReader(open(tmp_path / "run/shapes.csv", newline="")))
    assert len(shapes) == 24 and [r["step"] for r in shapes[:2]] == ["1", "1"]
    assert shapes[0] == {"step": "1", "shape": "circle", "x": "0", "y": "0", "radius": "1.5", "x2": "", "y2": "", "label": "r"}
    assert shapes[1] == {"step": "1", "shape": "line", "x": "0", "y": "0", "radius": "", "x2": "1", "y2": "1", "label": ""}
    assert (tmp_path / "run/summary.json").read_text().count('"ticks": 12') == 1


def test_circles_and_lines_are_drawn_in_frames(in_source):
    w = hunt.load_world(ARENA)

    def frame(circles, lines):
        class Draws:
            def decide(self, view):
                return hunt.TeamDecision(np.full((len(view.ids), 2), np.nan), circles=circles, lines=lines)
        ep = hunt.Episode(w, seed=7, team=Draws())
        ep.step(2)
        return ep.render(size=(200, 200), overlays=["circles"])

    none = frame([], [])
    ring = frame([(0.0, 0.0, 3.0)], [])
    line = frame([], [(-6.0, 6.0, 6.0, -6.0, "diagonal")])
    assert (ring != none).any() and (line != none).any() and (ring != line).any()


def robot_after(decision, world=ARENA, overrides=None):
    """Robot 1's pose after one tick of `decision(view)` (the others stay)."""
    class One:
        def decide(self, view):
            return decision(view)
    ep = hunt.Episode(hunt.load_world(world, overrides or {}), seed=7, team=One())
    ep.step(0)
    before = ep.positions()[0].copy(), ep.headings()[0]
    ep.step(1)
    return before, (ep.positions()[0], ep.headings()[0])


def stay_others(n, row, kind="position"):
    t = np.full((n, 2), np.nan)
    t[0] = row
    return t


def test_each_command_kind_moves_as_the_engine_says(in_source):
    # motion: the turn and step exactly (no optimization), from a start far from anything.
    (p0, h0), (p1, h1) = robot_after(lambda v: hunt.TeamDecision(stay_others(len(v.ids), (0.25, 0.05)), kind="motion"))
    assert h1 == pytest.approx(h0 + 0.25, abs=1e-12)
    assert p1 == pytest.approx(p0 + 0.05 * np.array([math.cos(h1), math.sin(h1)]), abs=1e-6)
    # direction with a step: along that direction (through direction optimization), that far.
    (p0, h0), (p1, h1) = robot_after(lambda v: hunt.TeamDecision(
        stay_others(len(v.ids), (1.0, 1.0)), kind="direction", steps=np.full(len(v.ids), 0.04)))
    assert np.linalg.norm(p1 - p0) == pytest.approx(0.04, abs=1e-6)
    assert h1 == pytest.approx(math.pi / 4, abs=1e-9)
    # position: toward the point, at most max_step.
    (p0, h0), (p1, h1) = robot_after(lambda v: hunt.TeamDecision(stay_others(len(v.ids), (-6.0, 0.0))))
    assert np.linalg.norm(p1 - p0) == pytest.approx(0.1, abs=1e-6)
    assert h1 == pytest.approx(math.pi / 2, abs=1e-9)


def test_a_team_may_end_its_episode_or_hold_its_timeout(in_source):
    class Ends:
        def decide(self, view):
            return hunt.TeamDecision(np.full((len(view.ids), 2), np.nan), end="goal_reached" if view.tick == 4 else None)

    s = hunt.run(ARENA, seed=7, team=Ends())
    assert (s["outcome"], s["steps"]) == ("goal_reached", 3)

    class Holds:
        def decide(self, view):
            return np.full((len(view.ids), 2), np.nan)

        def on_timeout(self):
            return "goal_reached"

        def capture_applies(self):
            return False

    s = hunt.run(hunt.load_world(ARENA, {"max_steps": 5}), seed=7, team=Holds())
    assert (s["outcome"], s["steps"]) == ("goal_reached", 5) and "capture" not in s


def run_one(strategy, world=ARENA, ticks=2):
    ep = hunt.Episode(hunt.load_world(world), seed=7, team=strategy)
    ep.step(ticks)
    return ep


def deciding(fn, **hooks):
    return type("Strategy", (), {"decide": lambda self, view: fn(view), **hooks})()


def nan(v):
    return np.full((len(v.ids), 2), np.nan)


BAD_DECISIONS = [
    (lambda v: hunt.TeamDecision(nan(v), kind="jump"), "kind 'jump'"),
    (lambda v: hunt.TeamDecision(nan(v), states=["a"]), "states: expected 4 names"),
    (lambda v: hunt.TeamDecision(nan(v), states=["a,b"] * 4), "no comma"),
    (lambda v: hunt.TeamDecision(nan(v), states=["x" * 33] * 4), "at most 32"),
    (lambda v: hunt.TeamDecision(nan(v), states=[3] * 4), r"states\[0\]: expected a string"),
    (lambda v: hunt.TeamDecision(nan(v), extra=np.zeros((4, 1))), "declares no extra_columns"),
    (lambda v: hunt.TeamDecision(nan(v), circles=[(0, 0)]), r"circles\[0\]"),
    (lambda v: hunt.TeamDecision(nan(v), circles=[(0, 0, -1)]), "radius must be >= 0"),
    (lambda v: hunt.TeamDecision(nan(v), circles=[(0, 0, float("nan"))]), "not finite"),
    (lambda v: hunt.TeamDecision(nan(v), circles=[(0, 0, 1, "a\nb")]), "control character"),
    (lambda v: hunt.TeamDecision(nan(v), circles="abc"), "circles: expected a list"),
    (lambda v: hunt.TeamDecision(nan(v), lines=[(0, 0, 1)]), r"lines\[0\]"),
    (lambda v: hunt.TeamDecision(nan(v), circles=[(0, 0, 1)] * 257), "at most 256"),
    (lambda v: hunt.TeamDecision(nan(v), leader=99), "leader 99: not a robot"),
    (lambda v: hunt.TeamDecision(nan(v), end="captured"), "end 'captured'"),
    (lambda v: hunt.TeamDecision(nan(v), steps=np.ones(4)), "only a direction decision has steps"),
    (lambda v: hunt.TeamDecision(np.ones((4, 2)), kind="direction", steps=-np.ones(4)), "finite number >= 0"),
    (lambda v: hunt.TeamDecision(np.tile([0.1, -0.5], (4, 1)), kind="motion"), "step .* must be >= 0"),
    (lambda v: hunt.TeamDecision(np.ones((4, 2)), kind="controls"), "a controls command for a step agent"),
    (lambda v: hunt.TeamDecision(np.ones((3, 2))), r"expected shape \(4, 2\)"),
    (lambda v: hunt.TeamDecision("north"), "targets: expected an array of numbers"),
    (lambda v: np.full((4, 2), np.inf), "is infinite"),
    (lambda v: hunt.TeamDecision(nan(v), team_state="a,b"), "team_state"),
]


@pytest.mark.parametrize("decide,message", BAD_DECISIONS)
def test_a_malformed_decision_is_refused_naming_its_field(in_source, decide, message):
    with pytest.raises(ValueError, match=message):
        run_one(deciding(decide))


BAD_HOOKS = [
    ({"extra_columns": lambda self: ["x"]}, ValueError, "'x' is taken"),
    ({"extra_columns": lambda self: ["s4"]}, ValueError, "'s4' is taken"),
    ({"extra_columns": lambda self: ["a", "a"]}, ValueError, "'a' is taken"),
    ({"extra_columns": lambda self: ["a,b"]}, ValueError, "letters, digits"),
    ({"extra_columns": lambda self: "ab"}, TypeError, "list of column names"),
    ({"capture_applies": lambda self: 1}, TypeError, "True or False"),
]


@pytest.mark.parametrize("hooks,error,message", BAD_HOOKS)
def test_malformed_team_hooks_are_refused(in_source, hooks, error, message):
    with pytest.raises(error, match=message):
        hunt.Episode(ARENA, team=deciding(nan, **hooks))


BAD_BLOCKS = [
    (lambda self: {"a": 1}, TypeError, r"None or \(name"),
    (lambda self: ("steps", {"a": 1}), ValueError, "a key of summary.json itself"),
    (lambda self: ("mine", {"a": "text"}), TypeError, "a number, a bool or None"),
    (lambda self: ("mine", {"a": float("inf")}), ValueError, "is finite"),
    (lambda self: ("mine", {"a b": 1}), ValueError, "letters, digits"),
]


@pytest.mark.parametrize("block,error,message", BAD_BLOCKS)
def test_a_malformed_summary_block_is_refused(in_source, block, error, message):
    with pytest.raises(error, match=message):
        hunt.run(hunt.load_world(ARENA, {"max_steps": 3}), team=deciding(nan, summary_block=block))


def test_a_bad_timeout_outcome_is_refused(in_source):
    with pytest.raises(ValueError, match="on_timeout"):
        hunt.run(hunt.load_world(ARENA, {"max_steps": 3}), team=deciding(nan, on_timeout=lambda self: "won"))


def test_a_registered_strategys_summary_block_is_recordable(in_source, tmp_path):
    class Counts:
        def __init__(self):
            self.seen = None

        def summary_block(self):
            return ("counts", {"first_seen": self.seen})

        def decide(self, view):
            if view.evader is not None and self.seen is None:
                self.seen = view.tick
            if view.evader is None:
                return view.positions + np.stack([np.cos(view.headings), np.sin(view.headings)], 1)
            return np.tile(view.evader, (len(view.ids), 1))

    hunt.register_team_strategy("py-counts", lambda w: Counts())
    sweep = tmp_path / "s.yaml"
    sweep.write_text(f"name: counts\nworld: {in_source / 'worlds/lilcs_sim1.yaml'}\n"
                     "grid:\n  team.strategy: [py-counts, lilcs]\nseeds: {from: 1, count: 2}\n"
                     "record: [\"counts.first_seen?\"]\n")
    hunt.batch(sweep, out=tmp_path / "out")
    rows = list(csv.DictReader(open(tmp_path / "out/results.csv")))
    assert [r["counts.first_seen"] for r in rows] == ["1", "1", "", ""]
    bad = tmp_path / "bad.yaml"
    bad.write_text(sweep.read_text().replace("counts.first_seen?", "counts.first_sen"))
    with pytest.raises(hunt.InputError, match="did you mean 'counts.first_seen'"):
        hunt.batch(bad, out=tmp_path / "bad")
