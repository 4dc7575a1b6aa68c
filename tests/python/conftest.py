# Shared setup of the Python module's tests (run by ctest's python_module test, which sets
# PYTHONPATH to the build tree's package, HUNT_SOURCE_DIR and HUNT_EXE).
import contextlib
import os
import pathlib

import pytest

# Under the sanitizers ctest preloads the ASan runtime into this (uninstrumented) interpreter;
# the `hunt` binaries the tests start carry their own, and a second one makes them exit 1.
# A child interpreter that loads the module needs it back (SANITIZER_PRELOAD).
SANITIZER_PRELOAD = os.environ.pop("LD_PRELOAD", None)

@contextlib.contextmanager
def sanitizer_for_children():
    """While it lasts, child interpreters started from os.environ (spawned processes) get the
    sanitizer runtimes again, which the module of a sanitizer build needs."""
    if not SANITIZER_PRELOAD:
        yield
        return
    os.environ["LD_PRELOAD"] = SANITIZER_PRELOAD
    try:
        yield
    finally:
        os.environ.pop("LD_PRELOAD", None)


SOURCE_DIR = pathlib.Path(os.environ.get("HUNT_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
HUNT_EXE = os.environ.get("HUNT_EXE", "")


@pytest.fixture
def in_source(monkeypatch):
    """Runs the test in the source tree, so world paths read as the CLI's (summary.json's world_file)."""
    monkeypatch.chdir(SOURCE_DIR)
    return SOURCE_DIR


@pytest.fixture
def hunt_exe():
    assert HUNT_EXE and os.access(HUNT_EXE, os.X_OK), "HUNT_EXE must name the built hunt binary"
    return HUNT_EXE


# The RL ecosystem's own conformance suites (test_env_conformance.py): Gymnasium, PettingZoo
# and SuperSuit from an installed copy, else from the source snapshots beside the repository
# (../shared/third_party/python, as CI lays it out), else the conformance tests skip and say why.
# They must be importable before hunt's environments are first imported (hunt.ParallelEnv picks
# its base class then), so this runs before any test module.
THIRD_PARTY = SOURCE_DIR.parent / "shared" / "third_party" / "python"
ECOSYSTEM = ("gymnasium", "pettingzoo", "supersuit")


def _find_ecosystem():
    import importlib
    import sys

    def importable():
        try:
            for name in ECOSYSTEM:
                importlib.import_module(name)
            return None
        except ImportError as e:
            return e

    missing = importable()
    if missing is None:
        return "installed", None
    if THIRD_PARTY.is_dir():
        sys.path.insert(0, str(THIRD_PARTY))
        for name in list(sys.modules):
            if name.split(".")[0] in ECOSYSTEM:
                del sys.modules[name]
        missing = importable()
        if missing is None:
            return str(THIRD_PARTY), None
        return None, f"{THIRD_PARTY} is there but does not import: {missing}"
    return None, (f"Gymnasium, PettingZoo and SuperSuit are neither installed nor in {THIRD_PARTY} "
                  f"({missing})")


ECOSYSTEM_FROM, ECOSYSTEM_MISSING = _find_ecosystem()
_conformance_skipped = []


def pytest_runtest_logreport(report):
    if report.skipped and "test_env_conformance" in report.nodeid:
        _conformance_skipped.append(report.nodeid)


def pytest_sessionfinish(session, exitstatus):
    # CI has the snapshots: a conformance test that skipped there has not run, which is a failure.
    if _conformance_skipped and THIRD_PARTY.is_dir():
        print(f"\nconformance tests skipped although {THIRD_PARTY} exists: {len(_conformance_skipped)} "
              f"(first: {_conformance_skipped[0]}; {ECOSYSTEM_MISSING or 'see the skip reasons'})")
        session.exitstatus = 1
