"""Strategies registered from Python by name (docs/python.md "Strategies by name").

After register_team_strategy("ring", factory, params={...}), world files and sweeps loaded in
this process may name `team: {strategy: ring}`, with the parameters declared here (checked and
defaulted by the loader as a built-in's are); every episode asks factory(world) for a new
object. `python3 -m hunt --import MODULE COMMAND ...` imports a module that registers, then
runs any command of the command line with it.
"""

import numbers as _numbers

from . import _hunt
from .world import _plain


class Param:
    """A parameter a strategy declares: its default, whose type gives its kind (a bool: true or
    false; an int: whole numbers only; a float: any number), the range [lo, hi] the loader
    enforces (lo_open / hi_open: the bound itself is refused) and a line of help."""

    def __init__(self, default, lo=None, hi=None, *, lo_open=False, hi_open=False, help=""):
        self.default, self.lo, self.hi = default, lo, hi
        self.lo_open, self.hi_open, self.help = lo_open, hi_open, help


def _param(name, spec):
    p = spec if isinstance(spec, Param) else Param(spec)
    if not isinstance(name, str):
        raise TypeError(f"params: key {name!r}: expected a string")
    out = _hunt._Param()
    out.name = name
    d = _plain(p.default)  # np.bool_, np.int64, np.float64 as bool, int, float
    if isinstance(d, bool):
        out.type = "bool"
    elif isinstance(d, _numbers.Integral):
        out.type = "integer"
    elif isinstance(d, _numbers.Real):
        out.type = "number"
    else:
        raise TypeError(f"params: {name}: the default {d!r} is not a number or a bool")
    out.default = float(d)
    for bound in ("lo", "hi"):
        v = _plain(getattr(p, bound))
        if v is not None:
            if isinstance(v, bool) or not isinstance(v, _numbers.Real):
                raise TypeError(f"params: {name}: {bound} {v!r} is not a number")
            setattr(out, bound, float(v))
            setattr(out, "has_" + bound, True)
    out.lo_open, out.hi_open, out.help = bool(p.lo_open), bool(p.hi_open), str(p.help)
    return out


def _info(name, summary, params, kinematics, min_robots=1, max_robots=None, capture_applies=True):
    info = _hunt._StrategyInfo()
    info.name = name
    info.summary = summary
    info.params = [_param(k, v) for k, v in dict(params or {}).items()]
    info.kinematics = [kinematics] if isinstance(kinematics, str) else list(kinematics)
    info.min_robots = int(min_robots)
    info.max_robots = 0 if max_robots is None else int(max_robots)
    info.capture_applies = bool(capture_applies)
    return info


def register_team_strategy(name, factory, summary="", params=None, kinematics=("step",),
                           min_robots=1, max_robots=None, capture_applies=True, check=None):
    """Makes a Python team strategy usable by name in world files and sweeps (team.strategy:
    NAME). factory(world) gets the episode's hunt.World and returns an object with
    decide(view) (a team with one view) or make_controller(robot_id) (a local team of per-robot
    controllers). `params`: {key: default or hunt.Param} the world's team.params may set.
    `kinematics`: the robots' kinds it drives (step, omni, differential). `check(world)`, when
    given, returns the (key, text) problems the strategy finds in a world beyond its
    parameters' ranges; a world with one is refused (hunt.InputError at the file's line and
    column of `key`). A taken or bad name is a ValueError, a check that is not callable a
    TypeError."""
    _hunt._register_team_strategy(
        _info(name, summary, params, kinematics, min_robots, max_robots, capture_applies), factory,
        check)


def register_evader_strategy(name, factory, summary="", params=None, kinematics=("step",)):
    """Makes a Python evader strategy usable by name (evader.strategy: NAME): factory(world)
    returns an object with decide(view) and, optionally, captured(view)."""
    _hunt._register_evader_strategy(_info(name, summary, params, kinematics), factory)
