# A Python team of per-robot controllers (make_controller / decide(local_view)), as LILCS is:
# each sees only its hunt.LocalView, which holds no world coordinate. The proof is LILCS's
# frame-invariance test (tests/strategies/lilcs/test_frame_invariance.cpp) in Python:
# rotating and translating a whole world changes no view any controller receives and no
# decision it makes.
import math

import numpy as np
import pytest

import hunt

VIEW_FIELDS = {"tick", "dt", "self", "scan", "scan_what", "scan_ids", "robot_ids", "robot_positions",
               "robot_headings", "evader", "evader_heading", "radius", "max_step", "sensing_range",
               "last_beta", "last_step"}


class Homing:
    """One robot: pursues the evader it sees, else searches with random turns of its own."""

    def __init__(self, log):
        self.log = log
        self.ticks = 0
        self.states = set()

    def decide(self, view):
        self.ticks += 1
        self.log.append({k: (np.array(v) if isinstance(v, (tuple, np.ndarray)) else v)
                         for k in VIEW_FIELDS for v in [getattr(view, k)]})
        if view.evader is not None:
            d = hunt.RobotDecision(view.evader, state="pursue", extra=[float(len(view.robot_ids))])
        elif view.scan[3:6].min() < 0.5:
            d = hunt.RobotDecision((0.6 * (1 if view.random() < 0.5 else -1), 0.0), kind="motion",
                                   state="avoid", extra=[0.0])
        else:
            turn = 0.3 * (2 * view.random() - 1)
            d = hunt.RobotDecision((math.cos(turn), math.sin(turn)), kind="direction", step=0.08,
                                   state="search", ideal=(1.0, 0.0), extra=[0.0])
        self.states.add(d.state)
        return d


class HomingTeam:
    def __init__(self):
        self.logs = {}
        self.controllers = {}

    def extra_columns(self):
        return ["seen_robots"]

    def make_controller(self, robot_id):
        self.logs[robot_id] = []
        self.controllers[robot_id] = Homing(self.logs[robot_id])
        return self.controllers[robot_id]

    def summary_block(self, controllers):
        return ("homing", {"ticks": sum(c.ticks for c in controllers.values())})


def world_text(deg=0.0, t=(0.0, 0.0), pillar=(1.0, 2.4)):
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))

    def p(x, y):
        return f"[{c * x - s * y + t[0]!r}, {s * x + c * y + t[1]!r}]"

    def pose(x, y, h):
        return p(x, y)[:-1] + f", {h + deg!r}]"

    robots = [(-2.8, -0.5, 10.0), (0.6, -2.9, 80.0), (1.0, 3.6, 270.0), (-6.8, 3.9, 300.0)]
    return "\n".join([
        "name: local-frame", "seed: 4", "max_steps: 300", "obstacles:",
        f"  - circle: {{center: {p(*pillar)}, radius: 0.5}}",
        f"  - box: {{center: {p(-2.5, -2.0)}, size: [1.2, 0.6], angle_deg: {25.0 + deg!r}}}",
        f"  - polygon: {{points: [{p(3.0, -1.5)}, {p(4.2, -1.2)}, {p(3.4, -0.2)}]}}",
        "robots:", *[f"  - {{id: {i + 1}, pose: {pose(*r)}}}" for i, r in enumerate(robots)],
        f"evader: {{pose: {pose(0.2, 0.1, 100.0)}, strategy: safety-motion}}",
        "team: {strategy: lilcs}", ""])


def run(tmp_path, name, text):
    f = tmp_path / f"{name}.yaml"
    f.write_text(text)
    team = HomingTeam()
    ep = hunt.Episode(hunt.load_world(f), team=team)
    ep.run()
    return team, ep


ANGLES = {"robot_headings", "evader_heading", "last_beta"}


def apart(key, u, v):
    """How far apart two logged values of a view field are (inf: not comparable at all)."""
    if u is None or v is None:
        return 0.0 if u is v else math.inf
    a, b = np.asarray(u), np.asarray(v)
    if a.shape != b.shape:
        return math.inf
    if a.dtype.kind != "f":  # ids, hit kinds, tick: exactly equal
        return 0.0 if np.array_equal(a, b) else math.inf
    d = np.abs(a - b)
    if key in ANGLES:
        d = np.abs((d + math.pi) % (2 * math.pi) - math.pi)
    return float(d.max()) if d.size else 0.0


def worst_difference(a, b):
    """The largest difference between the views two teams' controllers received."""
    if a.logs.keys() != b.logs.keys() or any(len(a.logs[r]) != len(b.logs[r]) for r in a.logs):
        return math.inf
    return max(apart(k, x[k], y[k]) for r in a.logs for x, y in zip(a.logs[r], b.logs[r])
               for k in VIEW_FIELDS)


def test_a_local_view_holds_no_world_coordinate(tmp_path):
    base, ep = run(tmp_path, "base", world_text())
    assert ep.tick > 50
    # Every branch of the controller ran, so each was compared.
    assert {s for c in base.controllers.values() for s in c.states} == {"pursue", "avoid", "search"}
    # Every field of a LocalView is one of these, and none of them is a world coordinate.
    some_view = base.logs[1][0]
    assert set(some_view) == VIEW_FIELDS
    view_attrs = {a for a in dir(hunt.LocalView) if not a.startswith("_")} - {"random", "normal"}
    assert view_attrs == VIEW_FIELDS
    for deg, t in ((33.3, (7.5, -4.25)), (-121.0, (-15.0, 9.0)), (90.0, (0.0, 0.0))):
        moved, ep2 = run(tmp_path, f"moved{deg}", world_text(deg, t))
        assert ep2.tick == ep.tick and ep2.outcome == ep.outcome
        # Box2D keeps positions in float: the runs drift apart by rounding only.
        assert worst_difference(base, moved) < 1e-3, deg
        assert ep2.states() == ep.states()
    # The comparison can fail: one obstacle moved by 0.3 changes what the robots see.
    other, _ = run(tmp_path, "other", world_text(pillar=(1.3, 2.4)))
    assert worst_difference(base, other) > 1e-3


def test_controllers_decide_alone_and_their_team_reports(in_source, tmp_path):
    team, ep = run(tmp_path, "base", world_text())
    assert sorted(team.controllers) == [1, 2, 3, 4]
    s = ep.summary()
    assert s["homing"]["ticks"] == sum(len(log) for log in team.logs.values())
    seen = {st for st in ep.states()}
    assert seen <= {"pursue", "avoid", "search", "failed"} | {ep.states()[-1]}
    out = hunt.run(hunt.load_world(tmp_path / "base.yaml"), team=HomingTeam(), out=tmp_path / "run")
    assert out["strategy"] == "python:test_local_team.HomingTeam"
    header = (tmp_path / "run/trace.csv").read_text().splitlines()[0]
    assert header.endswith(",seen_robots")


BAD_ROBOT_DECISIONS = [
    (lambda v: (1.0, 2.0), "expected a hunt.RobotDecision, got tuple"),
    (lambda v: hunt.RobotDecision((1.0,)), "target: expected 2 numbers"),
    (lambda v: hunt.RobotDecision((1.0, float("inf"))), "not finite"),
    (lambda v: hunt.RobotDecision((1.0, 0.0), kind="controls"), "controls command for a step agent"),
    (lambda v: hunt.RobotDecision((1.0, 0.0), step=0.1), "only a direction decision has a step"),
    (lambda v: hunt.RobotDecision((1.0, 0.0), state=""), "not empty"),
    (lambda v: hunt.RobotDecision((1.0, 0.0), extra=[1.0, 2.0]), "expected 0 numbers"),
]


@pytest.mark.parametrize("decide,message", BAD_ROBOT_DECISIONS)
def test_a_malformed_robot_decision_is_refused(in_source, decide, message):
    class Team:
        def make_controller(self, robot_id):
            return type("C", (), {"decide": lambda self, view: decide(view)})()

    ep = hunt.Episode("worlds/lilcs_sim1.yaml", team=Team())
    with pytest.raises(ValueError, match=message):
        ep.step(2)


def test_a_controller_needs_decide(in_source):
    class Team:
        def make_controller(self, robot_id):
            return object()

    with pytest.raises(TypeError, match=r"make_controller\(1\) must return an object with decide"):
        hunt.Episode("worlds/lilcs_sim1.yaml", team=Team()).step(1)
