# What Python strategies see: hunt.TeamView carries what the C++ TeamView carries, checked
# against the episode's own state at the tick being decided.
import numpy as np
import pytest

import hunt

WORLD = "worlds/greedy_arena.yaml"


class Watcher:
    """Heads for the evader when seen; checks every view against the running episode."""

    def __init__(self):
        self.episode = None
        self.checked = 0
        self.saw_failed = self.saw_evader = False
        self.previous_evader = None
        self.kept_view = None

    def decide(self, view):
        ep = self.episode
        n_all = len(ep.ids) - 1
        alive = [i for i in range(n_all) if ep.ids[i] not in set(view.failed.tolist())]
        assert view.tick == ep.tick + 1 and view.dt == ep.world.dt
        assert view.ids.tolist() == [ep.ids[i] for i in alive]
        assert np.array_equal(view.positions, ep.positions()[alive])
        assert np.array_equal(view.headings, ep.headings()[alive])
        for k, i in enumerate(alive):
            scan = ep.scan(i)
            assert view.scans[k].tolist() == [r["distance"] for r in scan]
            assert view.scan_what[k].tolist() == [r["what"] for r in scan]
            assert view.scan_ids[k].tolist() == [r["id"] if r["hit"] else -1 for r in scan]
            assert bool(view.sees_evader[k]) == (k in [view.ids.tolist().index(j) for j in view.evader_seen_by])
        assert view.radius.tolist() == [0.2] * len(alive) and view.max_step.tolist() == [0.1] * len(alive)
        assert view.kinematics == ["step"] * len(alive) and view.sensing_range.tolist() == [3.0] * len(alive)
        assert view.world.bounds == (-8.0, -8.0, 8.0, 8.0)
        assert [o["kind"] for o in view.world.obstacles] == ["box", "circle", "polygon"]
        evader_now = ep.positions()[-1]
        if view.evader is not None:
            self.saw_evader = True
            assert np.allclose(view.evader, evader_now)
            assert view.evader_heading == pytest.approx(ep.headings()[-1])
            if self.previous_evader is not None:  # its velocity over the last tick
                assert np.allclose(view.evader_velocity, (evader_now - self.previous_evader) / view.dt)
            assert len(view.evader_seen_by) >= 1
        else:
            assert view.evader_velocity is None and len(view.evader_seen_by) == 0
        assert view.evader_radius == 0.2 and view.evader_v_max == pytest.approx(0.1)
        self.previous_evader = evader_now.copy()
        self.saw_failed |= len(view.failed) > 0
        self.checked += 1
        self.kept_view = view
        if view.evader is None:
            return view.positions + np.stack([np.cos(view.headings), np.sin(view.headings)], 1)
        return np.tile(view.evader, (len(view.ids), 1))


def test_team_view_is_the_episodes_state(in_source):
    w = hunt.load_world(WORLD, {"robots[3].fail_at": 40})
    watcher = Watcher()
    ep = hunt.Episode(w, seed=7, team=watcher)
    watcher.episode = ep
    ep.run()
    assert watcher.checked == ep.tick > 100
    assert watcher.saw_failed and watcher.saw_evader
    assert watcher.kept_view.failed.tolist() == [4]
    assert repr(watcher.kept_view).startswith("<hunt.TeamView tick")
    assert not hasattr(watcher.kept_view, "step")  # the C++ name, tick, only
    assert hunt.Simulation is hunt.Episode  # the class's first name, kept as an alias


def test_random_streams_are_the_robots_own_and_only_during_decide(in_source):
    class Draws:
        def __init__(self):
            self.draws, self.view = [], None

        def decide(self, view):
            self.draws.append([view.random(int(i)) for i in view.ids] + [view.normal(int(view.ids[0]))])
            self.view = view
            return np.full((len(view.ids), 2), np.nan)

    runs = []
    for seed in (7, 7, 8):
        d = Draws()
        ep = hunt.Episode(WORLD, seed=seed, team=d)
        ep.step(20)
        runs.append(np.array(d.draws))
    assert np.array_equal(runs[0], runs[1]) and not np.array_equal(runs[0], runs[2])
    assert len(set(runs[0][0][:4])) == 4  # each robot its own stream
    assert ((runs[0][:, :4] >= 0) & (runs[0][:, :4] < 1)).all()
    with pytest.raises(ValueError, match="only while its decide"):
        d.view.random(1)
    ep2 = hunt.Episode(WORLD, seed=7, team=type("Bad", (), {
        "decide": lambda self, view: view.random(99)})())
    with pytest.raises(ValueError, match=r"random\(99\): not a robot of the view"):
        ep2.step()


def test_the_world_carries_the_static_geometry(in_source):
    w = hunt.load_world(WORLD)
    box, circle, poly = w.obstacles
    assert box["center"] == (2.0, 2.0) and box["size"] == (1.0, 3.0)
    assert box["angle"] == pytest.approx(np.radians(30)) and len(box["points"]) == 4
    assert circle == {"kind": "circle", "center": (-3.0, 3.0), "radius": 0.8}
    assert poly["points"] == [(-2.0, -4.0), (0.0, -4.0), (-1.0, -2.5)]
    assert [r["id"] for r in w.robots] == [1, 2, 3, 4] and w.robots[3]["fail_at"] == 1500
    assert w.evader["position"] == (4.0, 4.0) and w.evader["kinematics"] == "step"
    # Parameters in their declared kinds (Q is a whole number).
    assert w.evader_params["Q"] == 24 and isinstance(w.evader_params["Q"], int)
    assert isinstance(w.team_params["tau_deg"], float)
    assert hunt.load_world("worlds/bcsla_sim1.yaml").team_params["catch_exit"] is False


def test_robot_sightings_only_for_a_strategy_that_asks(in_source):
    class Looks:
        def __init__(self, asks):
            self.asks, self.seen = asks, []

        def needs_robot_visibility(self):
            return self.asks

        def decide(self, view):
            self.seen.append([list(s) for s in view.sees_robots])
            return np.full((len(view.ids), 2), np.nan)

    asks, not_asked = Looks(True), Looks(False)
    for team in (asks, not_asked):
        hunt.Episode(WORLD, seed=7, team=team).step(3)
    # The four robots start a metre apart: each sees the other three.
    assert asks.seen[0] == [[2, 3, 4], [1, 3, 4], [1, 2, 4], [1, 2, 3]]
    assert not_asked.seen[0] == [[], [], [], []]
