# Team strategies written in Python: passed to run/Simulation, or registered by name.
import numpy as np
import pytest

import hunt


class HeadForEvader:
    """Every robot heads for the evader once any robot sees it; until then each goes straight on."""

    def __init__(self):
        self.views = 0

    def decide(self, view):
        self.views += 1
        assert view.positions.shape == (len(view.ids), 2) and view.headings.shape == (len(view.ids),)
        if view.evader is not None:
            return np.tile(np.asarray(view.evader, dtype=float), (len(view.ids), 1))
        ahead = np.stack([np.cos(view.headings), np.sin(view.headings)], axis=1)
        return view.positions + ahead


def test_head_for_evader_captures_without_collisions(in_source):
    team = HeadForEvader()
    s = hunt.run(hunt.load_world("worlds/greedy_arena.yaml"), seed=7, team=team)
    assert s["collisions"] == 0
    assert s["outcome"] == "captured"
    assert team.views == s["steps"]


def test_nan_row_stays(in_source):
    class StayAll:
        def decide(self, view):
            return np.full((len(view.ids), 2), np.nan)

    sim = hunt.Simulation(hunt.load_world("worlds/greedy_arena.yaml"), seed=7, team=StayAll())
    start = sim.positions()
    sim.step(30)
    assert np.array_equal(sim.positions()[:-1], start[:-1])  # the robots; the evader moves
    assert not np.array_equal(sim.positions()[-1], start[-1])


def test_wrong_shape_is_a_value_error(in_source):
    class Bad:
        def decide(self, view):
            return np.zeros((1, 3))

    sim = hunt.Simulation(hunt.load_world("worlds/greedy_arena.yaml"), team=Bad())
    with pytest.raises(ValueError, match="shape"):
        sim.step()


def test_infinite_row_is_a_value_error(in_source):
    class Inf:
        def decide(self, view):
            p = view.positions.copy()
            p[0, 1] = np.inf
            return p

    with pytest.raises(ValueError, match="infinite"):
        hunt.Simulation(hunt.load_world("worlds/greedy_arena.yaml"), team=Inf()).step()


def test_team_without_decide_or_factory_not_callable(in_source):
    with pytest.raises(TypeError, match="decide"):
        hunt.Simulation(hunt.load_world("worlds/greedy_arena.yaml"), team=object())
    with pytest.raises(TypeError, match="callable"):
        hunt.register_team_strategy("py-not-callable", 3)


def test_registering_a_taken_or_bad_name_is_refused():
    with pytest.raises(ValueError, match="greedy"):
        hunt.register_team_strategy("greedy", lambda w: HeadForEvader())
    with pytest.raises(ValueError, match="finite"):
        hunt.register_team_strategy("py-nan-param", lambda w: HeadForEvader(), params={"g": float("nan")})
    with pytest.raises(ValueError):
        hunt.register_team_strategy("", lambda w: HeadForEvader())


def test_exception_in_decide_reaches_the_caller(in_source):
    class Raises:
        def decide(self, view):
            raise KeyError("from decide")

    with pytest.raises(KeyError, match="from decide"):
        hunt.run(hunt.load_world("worlds/greedy_arena.yaml"), team=Raises())


def test_registered_strategy_runs_by_name_in_worlds_and_sweeps(in_source, tmp_path):
    made = []

    def factory(world):
        made.append(world.team_params["gain"])
        return HeadForEvader()

    hunt.register_team_strategy("py-head", factory, summary="head for the evader", params={"gain": 1.0})
    with pytest.raises(ValueError, match="py-head"):
        hunt.register_team_strategy("py-head", factory)
    arena = (in_source / "worlds/greedy_arena.yaml").read_text()
    team_block = arena[arena.index("team:"):]
    world_file = tmp_path / "py_arena.yaml"
    world_file.write_text(arena.replace(team_block, "team:\n  strategy: py-head\n  params: {gain: 2.0}\n"))
    by_name = hunt.run(hunt.load_world(str(world_file)), seed=7)
    assert made == [2.0]
    assert by_name["strategy"] == "py-head"
    direct = hunt.run(hunt.load_world("worlds/greedy_arena.yaml"), seed=7, team=HeadForEvader())
    # The same motion (the fingerprint differs: it covers the robots' state name, here the
    # registered name instead of "python").
    assert {k: by_name[k] for k in ("steps", "collisions", "min_clearance", "capture")} == \
           {k: direct[k] for k in ("steps", "collisions", "min_clearance", "capture")}
    # A team key the registered schema does not list is refused like any other.
    with pytest.raises(hunt.InputError, match="team.params.gian"):
        hunt.load_world(str(world_file), {"team.params.gian": 2.0})

    sweep = tmp_path / "sweep.yaml"
    sweep.write_text(f"name: py-sweep\nworld: {world_file}\n"
                     "grid:\n  team.params.gain: [1.0, 3.0]\nseeds: {from: 1, count: 3}\n")
    made.clear()
    rows = hunt.batch(sweep, out=tmp_path / "out", jobs=2)
    assert sorted(made) == [1.0] * 3 + [3.0] * 3
    assert sorted(r["team.params.gain"] for r in rows) == [1.0, 3.0]
    assert all(r["runs"] == 3 for r in rows), rows


class _Reenters:
    """A team whose decide() calls back into the simulation that is ticking it."""

    def __init__(self, action):
        self.sim = None
        self.snap = None
        self.action = action

    def decide(self, view):
        if self.action == "step":
            self.sim.step()
        elif self.action == "run":
            self.sim.run()
        elif self.action == "restore":
            self.sim.restore(self.snap)
        elif self.action == "snapshot":
            self.sim.snapshot()
        return view.positions


@pytest.mark.parametrize("action", ["step", "run", "restore", "snapshot"])
def test_decide_that_reenters_its_simulation_is_a_runtime_error(in_source, action):
    world = hunt.load_world("worlds/greedy_arena.yaml")
    team = _Reenters(action)
    sim = hunt.Simulation(world, seed=7, team=team)
    team.sim = sim
    team.snap = hunt.Simulation(world, seed=7).snapshot()
    with pytest.raises(RuntimeError, match="while this simulation is ticking"):
        sim.step(3)
    # The tick it was in is half done: the simulation says so rather than go on from there.
    team.action = None
    with pytest.raises(RuntimeError, match="middle of a tick"):
        sim.step()


def test_restore_of_another_team_kind_is_refused(in_source):
    world = hunt.load_world("worlds/greedy_arena.yaml")
    own = hunt.Simulation(world, seed=7)
    own.step(5)
    py = hunt.Simulation(world, seed=7, team=HeadForEvader())
    with pytest.raises(RuntimeError, match="same kind of team"):
        py.restore(own.snapshot())
    py.step(5)  # still the Python team's episode
    assert py.tick == 5
