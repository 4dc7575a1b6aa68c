# Shared setup of the Python module's tests (run by ctest's python_module test, which sets
# PYTHONPATH to the build tree's package, HUNT_SOURCE_DIR and HUNT_EXE).
import os
import pathlib

import pytest

# Under the sanitizers ctest preloads the ASan runtime into this (uninstrumented) interpreter;
# the `hunt` binaries the tests start carry their own, and a second one makes them exit 1.
# A child interpreter that loads the module needs it back (SANITIZER_PRELOAD).
SANITIZER_PRELOAD = os.environ.pop("LD_PRELOAD", None)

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
