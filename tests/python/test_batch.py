# hunt.batch: the `hunt batch` code path in-process, giving the CLI's files.
import csv
import subprocess

import pytest

import hunt


def test_batch_equals_cli(in_source, hunt_exe, tmp_path):
    sweep = tmp_path / "sweep.yaml"
    sweep.write_text(f"name: py-batch\nworld: {in_source / 'worlds/greedy_arena.yaml'}\n"
                     "grid:\n  team.params.tau_deg: [10, 20]\nseeds: {from: 1, count: 2}\n")
    rows = hunt.batch(str(sweep), out=tmp_path / "py", jobs=2)
    subprocess.run([hunt_exe, "batch", str(sweep), "--out", str(tmp_path / "cli"), "--jobs", "2",
                    "--reproducible", "--quiet"], check=True)
    for name in ("aggregate.csv", "results.csv"):
        assert (tmp_path / "py" / name).read_text() == (tmp_path / "cli" / name).read_text()
    with open(tmp_path / "cli" / "aggregate.csv", newline="") as f:
        cli_rows = list(csv.DictReader(f))
    assert [r["team.params.tau_deg"] for r in rows] == [10.0, 20.0]
    assert [r["runs"] for r in rows] == [float(r["runs"]) for r in cli_rows] == [2.0, 2.0]


def test_bad_sweep_is_an_input_error(tmp_path):
    sweep = tmp_path / "bad.yaml"
    sweep.write_text("name: bad\nworld: nowhere.yaml\nseeds: {from: 1, count: 2}\n")
    with pytest.raises(ValueError, match="bad.yaml:2"):
        hunt.batch(sweep, out=tmp_path / "out")


def _dispositions():
    """The C-level handler of SIGINT, SIGTERM and SIGHUP (signal.getsignal shows only Python's)."""
    import ctypes
    import signal as sig

    class Sigaction(ctypes.Structure):  # glibc's struct sigaction on Linux
        _fields_ = [("handler", ctypes.c_void_p), ("mask", ctypes.c_ulong * 16),
                    ("flags", ctypes.c_int), ("restorer", ctypes.c_void_p)]

    libc = ctypes.CDLL(None, use_errno=True)
    out = {}
    for s in (sig.SIGINT, sig.SIGTERM, sig.SIGHUP):
        old = Sigaction()
        assert libc.sigaction(int(s), None, ctypes.byref(old)) == 0
        out[int(s)] = (old.handler, old.flags)
    return out


def test_batch_leaves_the_signal_dispositions_as_it_found_them(in_source, tmp_path):
    sweep = tmp_path / "sweep.yaml"
    sweep.write_text(f"name: py-signals\nworld: {in_source / 'worlds/greedy_arena.yaml'}\n"
                     "seeds: {from: 1, count: 2}\n")
    before = _dispositions()
    hunt.batch(str(sweep), out=tmp_path / "out", jobs=2)
    assert _dispositions() == before
    hunt.batch(str(sweep), out=tmp_path / "out2", jobs=1)  # a second call: nothing piles up
    assert _dispositions() == before
