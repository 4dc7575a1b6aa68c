# `pip install .` into a venv, offline (Debian's setuptools, no index): the package builds through
# the project's CMake (setup.py) and imports and runs from the venv, with the engine library
# beside the module. The build tree is ctest's own (HUNT_CMAKE_BUILD_DIR), so nothing is
# compiled twice; setup.py's configure step for a fresh clone is the same CMake call.
import os
import pathlib
import subprocess
import sys

import pytest

from conftest import SANITIZER_PRELOAD, SOURCE_DIR


def test_pip_installs_into_a_venv_offline(tmp_path):
    build = os.environ.get("HUNT_BUILD_DIR")
    if not build:
        pytest.fail("HUNT_BUILD_DIR must name the build tree (ctest sets it)")
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], check=True)
    env = dict(os.environ, HUNT_CMAKE_BUILD_DIR=build, CMAKE=os.environ.get("HUNT_CMAKE", "cmake"),
               PIP_NO_INDEX="1", PIP_DISABLE_PIP_VERSION_CHECK="1")
    env.pop("PYTHONPATH", None)  # the build tree's package must not be what imports
    # What setuptools writes in the clone (build/, hunt.egg-info/) git ignores.
    pip = subprocess.run([str(venv / "bin" / "pip"), "install", "--no-build-isolation", "--no-index", "."],
                         env=env, capture_output=True, text=True, cwd=SOURCE_DIR)
    assert pip.returncode == 0, pip.stdout + pip.stderr
    site = next((venv / "lib").glob("python3*/site-packages"))
    package = site / "hunt"
    assert sorted(p.name for p in package.glob("lib*.so*")) == sorted(
        f"libhunt_{layer}.so.0.1" for layer in ("engine", "output", "io", "recording", "experiments", "render"))
    assert not any(p.is_symlink() for p in package.iterdir())
    code = ("import hunt, sys; assert hunt.__file__.startswith(sys.argv[1]), hunt.__file__; "
            "e = hunt.ParallelEnv('worlds/greedy_arena.yaml'); o, _ = e.reset(seed=1); "
            "print(hunt.run('worlds/greedy_arena.yaml', seed=7)['outcome'], len(o))")
    if SANITIZER_PRELOAD:  # the module is the sanitizer build's: the interpreter needs the runtime
        env["LD_PRELOAD"] = SANITIZER_PRELOAD
    out = subprocess.run([str(venv / "bin" / "python"), "-c", code, str(package)], env=env, capture_output=True,
                         text=True, cwd=SOURCE_DIR)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["captured", "4"]
    assert pathlib.Path(build, "CMakeCache.txt").is_file()
