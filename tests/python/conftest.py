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


RING = SOURCE_DIR / "examples/python_strategy/ring.py"


def python_hunt(*args, cwd=None, check=False, **kw):
    """`python3 -m hunt ARGS...` in a child interpreter (this one's package, PYTHONPATH)."""
    import subprocess
    import sys
    env = dict(os.environ)
    if SANITIZER_PRELOAD:
        env["LD_PRELOAD"] = SANITIZER_PRELOAD
    env.update(kw.pop("env", {}))
    return subprocess.run([sys.executable, "-m", "hunt", *map(str, args)], cwd=cwd or SOURCE_DIR,
                          env=env, capture_output=True, text=True, check=check, **kw)


@pytest.fixture(scope="session")
def ring():
    """examples/python_strategy/ring.py imported into this process (it registers `ring`)."""
    import importlib.util
    import sys
    if "ring" not in sys.modules:
        spec = importlib.util.spec_from_file_location("ring", RING)
        module = importlib.util.module_from_spec(spec)
        sys.modules["ring"] = module
        spec.loader.exec_module(module)
    return sys.modules["ring"]
