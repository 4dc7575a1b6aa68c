"""hunt.load_world: a world file read as `hunt run` reads it, with overrides as --set gives them."""

import math as _math
import os as _os

from . import _hunt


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
    return world if isinstance(world, _hunt.World) else load_world(world)
