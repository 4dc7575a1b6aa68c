"""hunt.load_world: a world file read as `hunt run` reads it, with overrides as --set gives them."""

import json as _json
import math as _math
import os as _os

from . import _hunt


def _plain(v):
    """A numpy scalar (np.int64, np.float64, np.bool_, a 0-d array) as the Python value it holds;
    anything else as it is. Without importing numpy: import hunt does not need it."""
    if type(v).__module__ == "numpy" and getattr(v, "ndim", None) == 0 and hasattr(v, "item"):
        return v.item()
    return v


def _yaml_value(v):
    """A Python value as the YAML text of an override (the CLI's --set KEY=VALUE): a str is a
    double-quoted YAML string (so "200" stays a string and '#' is data, not a comment)."""
    v = _plain(v)
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if not _math.isfinite(v):
            return ".nan" if _math.isnan(v) else (".inf" if v > 0 else "-.inf")
        return repr(v)
    if isinstance(v, str):
        # JSON's string escapes are YAML's double-quoted ones; non-ASCII text is kept as is.
        return _json.dumps(v, ensure_ascii=False)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_yaml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{_yaml_value(_key(k))}: {_yaml_value(x)}" for k, x in v.items()) + "}"
    raise TypeError(f"override value {v!r}: expected a number, bool, string, list or dict")


def _key(k):
    if not isinstance(k, str):
        raise TypeError(f"override key {k!r}: expected a string")
    return k


def load_world(path, overrides=None):
    """Loads a world file. `overrides`: {"team.params.r_s": 2.5, ...} (values: numbers, numpy
    scalars, bools, strings, lists and dicts of them; a string is always text) or
    ["KEY=VALUE", ...] (VALUE is YAML), applied like `hunt run --set`. Bad input raises
    InputError ("file:line:col: key: problem")."""
    if overrides is None:
        sets = []
    elif isinstance(overrides, dict):
        sets = []
        for k, v in overrides.items():
            if not isinstance(k, str) or not k or "=" in k:
                raise ValueError(f"override key {k!r}: expected a key path such as team.params.r_s")
            sets.append(f"{k}={_yaml_value(v)}")
    else:
        sets = [str(s) for s in overrides]
    return _hunt._load_world(_os.fspath(path), sets)


def _world(world):
    return world if isinstance(world, _hunt.World) else load_world(world)
