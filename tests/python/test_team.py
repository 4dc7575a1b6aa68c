# Team strategies written in Python: passed to run/Episode, or registered by name.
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


def test_a_registered_strategys_own_check_refuses_worlds_like_a_built_ins(in_source):
    # check(world) is the strategy's StrategyInfo::check: the loader reports its problems at the
    # file's place of the key, as it does the DDR's goal band.
    seen = []

    def pairs_only(world):
        seen.append(world.robot_ids)
        return [] if len(world.robot_ids) == 2 else [("robots", "this team hunts in pairs")]

    hunt.register_team_strategy("py-pairs", lambda w: HeadForEvader(), check=pairs_only)
    with pytest.raises(hunt.InputError,
                       match=r"greedy_arena\.yaml:\d+:\d+: robots: this team hunts in pairs"):
        hunt.load_world("worlds/greedy_arena.yaml", {"team": {"strategy": "py-pairs"}})
    assert seen == [[1, 2, 3, 4]]
    two = [{"id": 1, "pose": [-6, -6, 45]}, {"id": 2, "pose": [-5, -6, 90]}]
    world = hunt.load_world("worlds/greedy_arena.yaml", {"team": {"strategy": "py-pairs"}, "robots": two})
    assert world.robot_ids == [1, 2]
    assert hunt.run(world, seed=7)["strategy"] == "py-pairs"

    with pytest.raises(TypeError, match="check"):
        hunt.register_team_strategy("py-bad-check", lambda w: HeadForEvader(), check=3)

    def raises(world):
        raise KeyError("from check")

    hunt.register_team_strategy("py-raising-check", lambda w: HeadForEvader(), check=raises)
    with pytest.raises(KeyError, match="from check"):
        hunt.load_world("worlds/greedy_arena.yaml", {"team": {"strategy": "py-raising-check"}})


class _Reenters:
    """A team whose decide() calls back into the episode that is ticking it."""

    def __init__(self, action):
        self.episode = None
        self.snap = None
        self.action = action

    def decide(self, view):
        if self.action == "step":
            self.episode.step()
        elif self.action == "run":
            self.episode.run()
        elif self.action == "restore":
            self.episode.restore(self.snap)
        elif self.action == "snapshot":
            self.episode.snapshot()
        return view.positions


@pytest.mark.parametrize("action", ["step", "run", "restore", "snapshot"])
def test_decide_that_reenters_its_episode_is_a_runtime_error(in_source, action):
    world = hunt.load_world("worlds/greedy_arena.yaml")
    team = _Reenters(action)
    episode = hunt.Episode(world, seed=7, team=team)
    team.episode = episode
    team.snap = hunt.Episode(world, seed=7).snapshot()
    with pytest.raises(RuntimeError, match=rf"Episode\.{action}\(\) called while this episode is ticking"):
        episode.step(3)
    # The tick it was in is half done: the episode says so rather than go on from there.
    team.action = None
    with pytest.raises(RuntimeError, match=r"Episode\.step\(\): .* middle of a tick"):
        episode.step()
    with pytest.raises(RuntimeError, match="middle of a tick"):
        episode.snapshot()
    # Only restore goes on, from a snapshot of the same kind of team.
    fresh = hunt.Episode(world, seed=7, team=_Reenters(None))
    fresh.step(2)
    episode.restore(fresh.snapshot())
    episode.step(3)
    assert episode.tick == 5


def test_the_first_name_reenters_alike(in_source):
    world = hunt.load_world("worlds/greedy_arena.yaml")
    team = _Reenters("step")
    team.episode = hunt.Simulation(world, seed=7, team=team)  # hunt.Episode's first name
    with pytest.raises(RuntimeError, match="while this episode is ticking"):
        team.episode.run()


class _Forward:
    def decide(self, view):
        return hunt.RobotDecision((0.5, 0.0), state="forward")


class _ForwardTeam:
    """A team of per-robot controllers (make_controller)."""

    def make_controller(self, robot_id):
        return _Forward()


def _north(world):
    class North:
        def decide(self, view):
            return hunt.EvaderDecision(np.asarray(view.position) + (0.0, 5.0), state="north")
    return North()


hunt.register_evader_strategy("py-north-kinds", _north)


def _python_evader_world(tmp_path):
    text = open("worlds/greedy_arena.yaml").read()
    text = text.replace("  strategy: safety-motion\n  params: {Q: 24, L_safe: 0.39}",
                        "  strategy: py-north-kinds\n")
    assert "py-north-kinds" in text
    f = tmp_path / "python_evader.yaml"
    f.write_text(text)
    return hunt.load_world(f)


@pytest.mark.parametrize("taken,into", [
    ("world", "global"), ("global", "world"), ("global", "local"), ("local", "global"),
    ("world", "local"), ("evader", "world"), ("world", "evader")])
def test_restore_across_kinds_is_refused(in_source, tmp_path, taken, into):
    world = hunt.load_world("worlds/greedy_arena.yaml")

    def make(kind):
        if kind == "evader":
            return hunt.Episode(_python_evader_world(tmp_path), seed=7)
        team = {"world": None, "global": HeadForEvader(), "local": _ForwardTeam()}[kind]
        return hunt.Episode(world, seed=7, team=team)

    source = make(taken)
    source.step(5)
    target = make(into)
    with pytest.raises(RuntimeError, match="same kind of team and evader"):
        target.restore(source.snapshot())
    target.step(5)  # still its own episode, untouched
    assert target.tick == 5


def test_restore_of_the_same_kind_goes_on(in_source, tmp_path):
    ep = hunt.Episode(_python_evader_world(tmp_path), seed=7, team=_ForwardTeam())
    ep.step(4)
    s = ep.snapshot()
    ep.step(6)
    after = ep.positions()
    ep.restore(s)
    assert ep.tick == 4
    ep.step(6)
    assert np.array_equal(ep.positions(), after)
