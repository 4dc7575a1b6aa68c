# hunt.run(out=DIR) writes what `hunt run --out DIR` writes; summary.json names what drove the
# robots; hunt.batch takes the CLI's resume, traces, shards and byte budget.
import csv
import json
import subprocess

import numpy as np
import pytest

import hunt

from conftest import python_hunt


def cli_run(hunt_exe, out, *args):
    subprocess.run([hunt_exe, "run", *map(str, args), "--out", str(out), "--reproducible", "-q"], check=True)


def test_the_run_directory_is_the_clis(in_source, hunt_exe, tmp_path):
    hunt.run("worlds/bcsla_sim1.yaml", seed=5, out=tmp_path / "py")
    cli_run(hunt_exe, tmp_path / "cli", "worlds/bcsla_sim1.yaml", "--seed", "5")
    hunt.run(hunt.load_world("worlds/greedy_arena.yaml", {"max_steps": 50}), out=tmp_path / "pys", trace_sensors=True)
    cli_run(hunt_exe, tmp_path / "clis", "worlds/greedy_arena.yaml", "--set", "max_steps=50", "--trace-sensors")
    for a, b in (("py", "cli"), ("pys", "clis")):
        for f in ("summary.json", "trace.csv", "world.yaml"):
            assert (tmp_path / a / f).read_bytes() == (tmp_path / b / f).read_bytes(), (a, f)
    # Without the trace: summary.json and world.yaml, and no trace of an earlier run beside them.
    s = hunt.run("worlds/bcsla_sim1.yaml", seed=6, out=tmp_path / "py", trace=False)
    assert not (tmp_path / "py/trace.csv").exists()
    assert json.loads((tmp_path / "py/summary.json").read_text()) == s and s["seed"] == 6
    timed = hunt.run("worlds/greedy_arena.yaml", out=tmp_path / "timed", reproducible=False)
    assert timed["wall_seconds"] > 0


def test_run_refusals_write_nothing(in_source, tmp_path):
    out = tmp_path / "out"
    for kw, error, message in (
            ({"max_bytes": 10}, hunt.UsageError, "bytes"),
            ({"max_bytes": "lots"}, hunt.UsageError, "max_bytes"),
            ({"max_bytes": True}, TypeError, "max_bytes"),
            ({"trace": False, "trace_sensors": True}, hunt.UsageError, "trace_sensors needs trace=True")):
        with pytest.raises(error, match=message):
            hunt.run("worlds/greedy_arena.yaml", out=out, **kw)
        assert not out.exists(), kw
    with pytest.raises(hunt.UsageError, match="needs out=DIR"):
        hunt.run("worlds/greedy_arena.yaml", max_bytes="1M")
    (tmp_path / "file").write_text("")
    with pytest.raises(hunt.UsageError, match="cannot create the output directory"):
        hunt.run("worlds/greedy_arena.yaml", out=tmp_path / "file" / "run")
    assert issubclass(hunt.OutputBudgetError, hunt.UsageError) and issubclass(hunt.UsageError, ValueError)


class H:
    """Heads for the evader when seen, else straight on."""

    def decide(self, view):
        if view.evader is None:
            return view.positions + np.stack([np.cos(view.headings), np.sin(view.headings)], 1)
        return np.tile(view.evader, (len(view.ids), 1))


def test_summary_json_names_what_drove_the_robots(in_source, tmp_path, ring):
    s = hunt.run("worlds/lilcs_sim1.yaml", team=H(), out=tmp_path / "h")
    assert s["strategy"] == "python:test_run_dir.H" and s["team_params"] == {}
    assert "strategy: python:test_run_dir.H" in (tmp_path / "h/world.yaml").read_text()
    lilcs = hunt.run("worlds/lilcs_sim1.yaml")
    assert lilcs["strategy"] == "lilcs" and s["steps"] != lilcs["steps"]
    assert hunt.Episode("worlds/lilcs_sim1.yaml", team=H()).summary()["strategy"] == "python:test_run_dir.H"
    # A registered strategy: its name and the parameters it was given, in their kinds.
    r = hunt.run(hunt.load_world("worlds/lilcs_sim1.yaml", {"team.strategy": "ring", "team.params.gap": 0.7}),
                 out=tmp_path / "ring")
    assert r["strategy"] == "ring" and r["team_params"] == {"gap": 0.7, "tau_deg": 10}
    assert r["ring"]["first_seen_at"] == 1
    header = (tmp_path / "ring/trace.csv").read_text().splitlines()[0]
    assert header.endswith(",slot_distance")
    v = python_hunt("--import", ring.__file__, "view", tmp_path / "ring", "-q")
    assert v.returncode == 0, v.stderr
    page = (tmp_path / "ring/view.html").read_text()
    assert '"strategy":"ring"' in page and '["ring","#' in page  # its state, with its colour


def sweep(tmp_path, in_source, count=4):
    f = tmp_path / "s.yaml"
    f.write_text(f"name: s\nworld: {in_source / 'worlds/lilcs_sim1.yaml'}\n"
                 "grid:\n  team.strategy: [ring, lilcs]\nseeds: {from: 1, count: %d}\n" % count)
    return f


def test_batch_resumes_shards_and_keeps_traces(in_source, tmp_path, ring, hunt_exe, monkeypatch):
    s = sweep(tmp_path, in_source)
    whole = hunt.batch(s, out=tmp_path / "whole")
    assert [r["runs"] for r in whole] == [4.0, 4.0]
    with pytest.raises(hunt.UsageError, match="pass resume=True"):
        hunt.batch(s, out=tmp_path / "whole")
    assert hunt.batch(s, out=tmp_path / "whole", resume=True) == whole
    hunt.batch(s, out=tmp_path / "a", shard=(0, 2), traces=True, max_bytes="20M")
    hunt.batch(s, out=tmp_path / "b", shard=(1, 2))
    assert sorted(p.name for p in (tmp_path / "a/traces").iterdir()) == ["p0_s1", "p0_s3", "p1_s1", "p1_s3"]
    subprocess.run([hunt_exe, "batch", "--merge", tmp_path / "a", tmp_path / "b", "--out", tmp_path / "m", "-q"],
                   check=True)
    assert (tmp_path / "m/results.csv").read_text() == (tmp_path / "whole/results.csv").read_text()
    # The default out: out/<the sweep's name>, as `hunt batch` has it.
    monkeypatch.chdir(tmp_path)
    assert hunt.batch(s, jobs=1) == whole
    assert (tmp_path / "out/s/results.csv").read_text() == (tmp_path / "whole/results.csv").read_text()


def test_batch_refusals(in_source, tmp_path, ring):
    s = sweep(tmp_path, in_source, count=2)
    for kw, error, message in (
            ({"shard": (2, 2)}, hunt.UsageError, r"shard=\(2, 2\): need 0 <= i < n"),
            ({"shard": (0,)}, TypeError, "expected \\(i, n\\)"),
            ({"shard": ("0", "2")}, TypeError, "two whole numbers"),
            ({"max_bytes": "1M"}, hunt.UsageError, "max_bytes needs traces=True"),
            ({"traces": True, "max_bytes": "x"}, hunt.UsageError, "max_bytes"),
            ({"jobs": -1}, hunt.UsageError, "jobs"),
            ({"traces": True, "max_bytes": 100}, hunt.UsageError, "more than the 100 bytes")):
        with pytest.raises(error, match=message):
            hunt.batch(s, out=tmp_path / "out", **kw)
    bad = tmp_path / "bad.yaml"
    bad.write_text(s.read_text().replace("ring, lilcs", "ring, lilcz"))
    with pytest.raises(hunt.InputError, match="bad.yaml:4:.*lilcz"):
        hunt.batch(bad, out=tmp_path / "bad")
    assert not (tmp_path / "bad").exists()


def test_a_failing_strategy_fails_its_batch_as_runtime_error(in_source, tmp_path):
    import cli_strategies  # noqa: F401  (registers raises-at-5)
    s = tmp_path / "s.yaml"
    s.write_text(f"name: s\nworld: {in_source / 'worlds/lilcs_sim1.yaml'}\n"
                 "grid:\n  team.strategy: [raises-at-5]\nseeds: {from: 1, count: 2}\n")
    with pytest.raises(RuntimeError, match="an episode failed: KeyError: 'raised by the strategy at tick 5'"):
        hunt.batch(s, out=tmp_path / "out")


INTERRUPTED = r"""
import os, pathlib, signal, sys, threading, time
import hunt
import cli_strategies  # registers slow-chase
sweep, out = sys.argv[1], pathlib.Path(sys.argv[2])

def rows():
    f = out / "results.csv"
    return len(f.read_text().splitlines()) - 1 if f.exists() else 0

def interrupt():
    while rows() < 1:
        time.sleep(0.005)
    os.kill(os.getpid(), signal.SIGINT)

threading.Thread(target=interrupt, daemon=True).start()
try:
    hunt.batch(sweep, out=out, jobs=1)
    print("not interrupted")
except KeyboardInterrupt as e:
    print("interrupted after", rows(), "rows:", e)
print("resumed", [r["runs"] for r in hunt.batch(sweep, out=out, jobs=1, resume=True)])
try:  # Python's own Ctrl-C is back
    os.kill(os.getpid(), signal.SIGINT)
    time.sleep(5)
    print("no KeyboardInterrupt")
except KeyboardInterrupt:
    print("Ctrl-C is Python's again")
"""


def test_ctrl_c_stops_a_batch_keeping_its_rows(in_source, tmp_path):
    import os
    import sys
    from conftest import SANITIZER_PRELOAD
    sweep = tmp_path / "s.yaml"
    sweep.write_text(f"name: s\nworld: {in_source / 'worlds/lilcs_sim1.yaml'}\n"
                     "grid:\n  team.strategy: [slow-chase]\nseeds: {from: 1, count: 6}\n")
    (tmp_path / "interrupted.py").write_text(INTERRUPTED)
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([os.environ.get("PYTHONPATH", ""), str(in_source / "tests/python")]))
    if SANITIZER_PRELOAD:
        env["LD_PRELOAD"] = SANITIZER_PRELOAD
    r = subprocess.run([sys.executable, str(tmp_path / "interrupted.py"), str(sweep), str(tmp_path / "out")],
                       capture_output=True, text=True, env=env, cwd=in_source, timeout=300)
    lines = r.stdout.splitlines()
    assert r.returncode == 0, r.stderr
    assert lines[0].startswith("interrupted after") and "resume=True" in lines[0], r.stdout
    assert 1 <= int(lines[0].split()[2]) < 6
    assert lines[1:] == ["resumed [6.0]", "Ctrl-C is Python's again"], r.stdout
