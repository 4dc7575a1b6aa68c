"""hunt.run and hunt.batch: an episode and a sweep run in this process, as `hunt run` and
`hunt batch` run them, with the strategies registered from Python known to both."""

import os as _os

from . import _hunt
from .world import _world


def run(world, seed=None, team=None, out=None, trace=True, trace_sensors=False, max_bytes=None,
        reproducible=True):
    """Runs one episode (the world's seed when `seed` is None) and returns summary.json's
    content as a dict, equal to `hunt run --reproducible`'s. `team`: an object that drives the
    robots instead of the world's team strategy (as a registered one would: decide(view) or
    make_controller(robot_id)); summary.json then names it python:<module>.<qualname> with no
    parameters. `out=DIR` writes the run directory `hunt run --out DIR` writes (summary.json,
    world.yaml, trace.csv; trace=False leaves the trace out, trace_sensors adds s0..s8;
    max_bytes as --max-bytes). reproducible=False records the wall time."""
    return _hunt._run(_world(world), seed, team, None if out is None else _os.fspath(out),
                      bool(trace), bool(trace_sensors), max_bytes, bool(reproducible))


def batch(sweep_path, out=None, jobs=0, resume=False, traces=False, shard=None, max_bytes=None,
          reproducible=True, quiet=True):
    """Runs a sweep file in this process as `hunt batch SWEEP --out OUT --jobs JOBS` does
    (strategies registered from Python are known to it), and returns the rows of
    OUT/aggregate.csv as dicts (numbers as floats, empty cells as None). resume, traces,
    shard=(i, n), max_bytes and reproducible as --resume, --traces, --shard i/n, --max-bytes
    and --reproducible; quiet=False prints the progress on stderr. `out` defaults to
    out/<sweep name>. Interrupted (Ctrl-C), the episodes done are kept and KeyboardInterrupt
    is raised: resume=True goes on."""
    sweep_path = _os.fspath(sweep_path)
    out = "" if out is None else _os.fspath(out)
    if shard is not None:
        shard = tuple(shard)
        if len(shard) != 2 or not all(isinstance(x, int) and not isinstance(x, bool) for x in shard):
            raise TypeError(f"shard={shard!r}: expected (i, n), two whole numbers")
    status = _hunt._batch(sweep_path, out, int(jobs), bool(resume), bool(traces), shard,
                          max_bytes, bool(reproducible), bool(quiet))
    if status == 130:
        raise KeyboardInterrupt(f"hunt.batch {sweep_path}: interrupted; resume=True goes on")
    if not out:
        out = str(_hunt._sweep_results_dir(sweep_path))
    path = _os.path.join(out, "aggregate.csv")
    if not _os.path.exists(path):  # a sweep of no episodes (this shard) aggregates nothing
        return []
    with open(path, newline="") as f:
        import csv  # here, not at the top: it imports re and enum, a third of `import hunt` else

        return [{k: _cell(v) for k, v in row.items()} for row in csv.DictReader(f)]


def _cell(text):
    if text == "":
        return None
    try:
        return float(text)
    except ValueError:
        return text
