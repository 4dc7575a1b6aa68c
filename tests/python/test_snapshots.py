# Snapshots of episodes driven by Python strategies: a strategy with snapshot()/restore(), or
# any picklable one, is copied with its memory; one that cannot be copied says so.
import copy
import pickle

import numpy as np
import pytest

import hunt

WORLD = "worlds/greedy_arena.yaml"


class Zigzag:
    """Its motion depends on what it remembers: the heading flips every `period` decisions."""

    def __init__(self, period=23):
        self.period, self.count = period, 0

    def decide(self, view):
        self.count += 1
        sign = 1 if (self.count // self.period) % 2 == 0 else -1
        h = view.headings + sign * 0.3
        if view.evader is not None:
            return np.tile(view.evader, (len(view.ids), 1))
        return view.positions + np.stack([np.cos(h), np.sin(h)], 1)


class ZigzagWithState(Zigzag):
    def __init__(self):
        super().__init__()
        self.stream = (i for i in range(3))  # a generator: not picklable

    def snapshot(self):
        return self.count

    def restore(self, count):
        self.count = count


class ForgetfulZigzag(ZigzagWithState):
    def snapshot(self):
        return 0  # loses its memory: a restored run goes another way


def continues_identically(team):
    ep = hunt.Episode(WORLD, seed=7, team=team)
    ep.step(60)
    snap = ep.snapshot()
    ep.run()
    first = ep.summary_json()
    ep.restore(snap)
    ep.run()
    other = hunt.Episode(WORLD, seed=7, team=type(team)())  # the same world: the same team class
    other.restore(snap)
    other.run()
    return first, ep.summary_json(), other.summary_json()


@pytest.mark.parametrize("team", [Zigzag, ZigzagWithState], ids=["picklable", "snapshot-restore"])
def test_a_python_team_is_snapshotted_with_its_memory(in_source, team):
    first, again, other = continues_identically(team())
    assert first == again == other


def test_the_check_sees_a_strategy_that_forgets(in_source):
    first, again, _ = continues_identically(ForgetfulZigzag())
    assert first != again


def test_a_strategy_that_cannot_be_copied_says_so(in_source):
    class Holds(Zigzag):
        def __init__(self):
            super().__init__()
            self.stream = (i for i in range(3))

    ep = hunt.Episode(WORLD, seed=7, team=Holds())
    ep.step(3)
    with pytest.raises(TypeError, match=r"python:test_snapshots\..*Holds cannot be snapshotted: "
                                        r"give it snapshot\(\) and restore\(state\) methods, or make it picklable"):
        ep.snapshot()
    ep.run()  # the episode goes on unharmed
    assert ep.done


def test_local_teams_and_evaders_by_name_are_snapshotted(in_source, tmp_path):
    class Wander:
        def __init__(self):
            self.n = 0

        def decide(self, view):
            self.n += 1
            turn = 0.5 if (self.n // 17) % 2 else -0.5
            return hunt.RobotDecision((turn, view.max_step * view.random()), kind="motion", state="wander")

    class Team:
        def make_controller(self, robot_id):
            return Wander()

    class Drift:
        def __init__(self):
            self.n = 0

        def decide(self, view):
            self.n += 1
            return hunt.EvaderDecision((0.2 if self.n % 40 < 20 else -0.2, 0.05), kind="motion", state="drift")

    hunt.register_evader_strategy("py-drift", lambda w: Drift())
    world = tmp_path / "w.yaml"
    world.write_text(open(WORLD).read().replace("strategy: safety-motion", "strategy: py-drift")
                     .replace("params: {Q: 24, L_safe: 0.39}", "params: {}"))
    ep = hunt.Episode(hunt.load_world(world, {"max_steps": 300}), seed=3, team=Team())
    ep.step(70)
    snap = ep.snapshot()
    ep.run()
    first = ep.summary_json()
    ep.restore(snap)
    ep.run()
    assert ep.summary_json() == first
    # A snapshot stays in its process: what it holds of a Python strategy does not pickle.
    with pytest.raises(TypeError, match="with a Python team cannot be pickled"):
        pickle.dumps(snap)
    world_only = hunt.Episode(hunt.load_world(world, {"max_steps": 300}), seed=3)
    world_only.step(5)
    with pytest.raises(TypeError, match="with a Python evader cannot be pickled"):
        pickle.dumps(world_only.snapshot())
    global_team = hunt.Episode(WORLD, seed=7, team=Zigzag())
    global_team.step(5)
    with pytest.raises(TypeError, match="with a Python team cannot be pickled"):
        copy.deepcopy(global_team.snapshot())
    # The world's own strategies: it pickles (rebuilt by replaying its world to its tick).
    own = hunt.Episode(WORLD, seed=7)
    own.step(5)
    assert pickle.loads(pickle.dumps(own.snapshot())) is not None
