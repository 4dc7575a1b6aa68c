"""What a Python strategy's decide() returns (docs/python.md "What a strategy returns").

A command's `kind` says what its target is:
  "position"   an ideal position; the engine moves toward it through direction optimization
               (obstacle and wall avoidance, the step limit), as for the C++ strategies
  "direction"  an ideal direction of any length, with an optional step (at most max_step)
  "motion"     (turn in radians, step): executed as it is, no optimization
  "controls"   (c1, c2): the kinematic controls of omni (u1, u2) and differential (u3, u4) agents
"""


class TeamDecision:
    """A team strategy's decision for the robots of its TeamView, row i for view.ids[i].

    targets     n×2, in the world frame; a row holding a NaN keeps that robot still
    kind        what the targets are (above)
    steps       n, for "direction": each robot's step
    states      n state names (trace.csv's `state`; default: the strategy's name)
    ideal       n×2 ideal points to draw and trace (default: the targets of "position");
                a NaN row draws none
    extra       n×k values of the strategy's extra_columns()
    team_state  the group's state name; leader: a robot id (0: none)
    circles     [(x, y, radius[, label])...], lines: [(x1, y1, x2, y2[, label])...]:
                debug geometry, world frame, drawn by frames and `hunt view` (overlay circles)
    end         None, or "goal_reached" / "escaped" to end the episode before this tick moves
    """

    __slots__ = ("targets", "kind", "steps", "states", "ideal", "extra", "team_state", "leader",
                 "circles", "lines", "end")

    def __init__(self, targets, kind="position", *, steps=None, states=None, ideal=None,
                 extra=None, team_state="", leader=0, circles=(), lines=(), end=None):
        self.targets, self.kind, self.steps, self.states = targets, kind, steps, states
        self.ideal, self.extra, self.team_state, self.leader = ideal, extra, team_state, leader
        self.circles, self.lines, self.end = circles, lines, end


class RobotDecision:
    """One robot's decision (a per-robot controller of a local team), in the robot's own frame.

    target  (x, y) for "position" / "direction", (turn, step) for "motion", (c1, c2) for
            "controls"; None: stay
    step    for "direction"; state: its state name; ideal: (x, y) to draw (own frame; default
            the target of "position"); extra: the team's extra_columns() values
    """

    __slots__ = ("target", "kind", "step", "state", "ideal", "extra")

    def __init__(self, target=None, kind="position", *, step=None, state=None, ideal=None,
                 extra=None):
        self.target, self.kind, self.step, self.state = target, kind, step, state
        self.ideal, self.extra = ideal, extra


class EvaderDecision:
    """The evader's decision; target as RobotDecision's but in the world frame.

    directions  world angles (radians) to draw as its candidate fan (overlay fan)
    """

    __slots__ = ("target", "kind", "step", "state", "directions", "extra")

    def __init__(self, target=None, kind="position", *, step=None, state=None, directions=(),
                 extra=None):
        self.target, self.kind, self.step, self.state = target, kind, step, state
        self.directions, self.extra = directions, extra
