"""hunt: cooperative multi-robot hunting from Python (docs/python.md).

    import hunt
    world = hunt.load_world("worlds/bcsla_sim1.yaml", overrides={"team.params.r_s": 2.5})
    summary = hunt.run(world, seed=7)            # summary.json's content, as `hunt run` writes it
    sim = hunt.Simulation(world, seed=7)
    while not sim.done:
        sim.step()
    sim.positions(), sim.headings(), sim.states(), sim.render(size=(400, 400))
"""

import csv as _csv
import math as _math
import os as _os

from . import _hunt
from ._hunt import InputError, Simulation, Snapshot, TeamView, UsageError, World

__all__ = ["InputError", "UsageError", "World", "Simulation", "Snapshot", "TeamView", "ParallelEnv",
           "VectorEnv", "SingleAgentEnv",
           "load_world", "run", "register_team_strategy", "batch"]


# The environments import Gymnasium and PettingZoo when those are installed: only when first used.
_ENVS = {"ParallelEnv": "env", "VectorEnv": "env_vector", "SingleAgentEnv": "env_single"}


def __getattr__(name):
    if name in _ENVS:
        import importlib
        return getattr(importlib.import_module("." + _ENVS[name], __name__), name)
    raise AttributeError(f"module 'hunt' has no attribute {name!r}")


def _yaml_value(v):
    """A Python value as the YAML text of an override (the CLI's --set KEY=VALUE)."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if not _math.isfinite(v):
            return ".nan" if _math.isnan(v) else (".inf" if v > 0 else "-.inf")
        return repr(v)
    if isinstance(v, str):
        return v
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_yaml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k}: {_yaml_value(x)}" for k, x in v.items()) + "}"
    raise TypeError(f"override value {v!r}: expected a number, bool, string, list or dict")


def load_world(path, overrides=None):
    """Loads a world file. `overrides`: {"team.params.r_s": 2.5, ...} or ["KEY=VALUE", ...],
    applied like `hunt run --set`. Bad input raises InputError ("file:line:col: key: problem")."""
    if overrides is None:
        sets = []
    elif isinstance(overrides, dict):
        sets = [f"{k}={_yaml_value(v)}" for k, v in overrides.items()]
    else:
        sets = [str(s) for s in overrides]
    return _hunt._load_world(_os.fspath(path), sets)


def _world(world):
    return world if isinstance(world, World) else load_world(world)


def run(world, seed=None, team=None):
    """Runs one episode (the world's seed when `seed` is None) and returns summary.json's content
    as a dict, equal to `hunt run --reproducible`'s. `team`: an object with decide(view) that
    replaces the world's team strategy."""
    return _hunt._run(_world(world), seed, team)


def register_team_strategy(name, factory, summary="", params=None, check=None):
    """Makes a Python team strategy usable by name in world files and sweeps (team.strategy: NAME).
    factory(world) returns an object with decide(view). `params`: {key: default} the world's
    team.params may set (numbers). `check(world)`, when given, returns the (key, text) problems
    the strategy finds in a world beyond its parameters' ranges; a world with one is refused
    (hunt.InputError at the file's line and column of `key`)."""
    _hunt._register_team_strategy(name, factory, summary, dict(params or {}), check)


def batch(sweep_path, out, jobs=0, reproducible=True):
    """Runs a sweep file in this process, as `hunt batch SWEEP --out OUT --jobs JOBS` does
    (strategies registered from Python are known to it), and returns the rows of
    OUT/aggregate.csv as dicts (numbers as floats, empty cells as None)."""
    sweep_path, out = _os.fspath(sweep_path), _os.fspath(out)
    status = _hunt._batch(sweep_path, out, int(jobs), bool(reproducible))
    if status == 130:  # stopped by Ctrl-C (or SIGTERM): the rows so far are kept in OUT
        raise KeyboardInterrupt(f"hunt batch {sweep_path}: interrupted; the results so far are in {out}")
    if status != 0:
        raise RuntimeError(f"hunt batch {sweep_path}: exit status {status}")
    with open(_os.path.join(out, "aggregate.csv"), newline="") as f:
        return [{k: _cell(v) for k, v in row.items()} for row in _csv.DictReader(f)]


def _cell(text):
    if text == "":
        return None
    try:
        return float(text)
    except ValueError:
        return text
