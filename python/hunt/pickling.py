"""What a pickled hunt.World or hunt.Snapshot is rebuilt by (python/src/pickling.h): plain
Python functions, which pickle by name (the compiled module's functions do not)."""

from . import _hunt


def world(text, source, path, overrides):
    """The world of its resolved YAML, path and overrides."""
    return _hunt._world_from_state(text, source, path, overrides)


def snapshot(text, tick, started):
    """The snapshot of the episode of that world after `tick` ticks."""
    return _hunt._snapshot_from_state(text, tick, started)
