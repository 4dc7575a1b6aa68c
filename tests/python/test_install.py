# `cmake --install` puts an importable package under PREFIX/lib/python3/dist-packages/hunt.
import os
import subprocess
import sys

import pytest

from conftest import SANITIZER_PRELOAD


def test_installed_package_imports_and_runs(tmp_path, in_source):
    build, cmake = os.environ.get("HUNT_BUILD_DIR"), os.environ.get("HUNT_CMAKE", "cmake")
    if not build:
        pytest.fail("HUNT_BUILD_DIR must name the build tree (ctest sets it)")
    prefix = tmp_path / "prefix"
    subprocess.run([cmake, "--install", build, "--prefix", str(prefix)], check=True, capture_output=True)
    site = prefix / "lib/python3/dist-packages"
    assert (site / "hunt/__init__.py").is_file()
    code = ("import hunt, sys; assert hunt.__file__.startswith(sys.argv[1]), hunt.__file__; "
            "print(hunt.run('worlds/greedy_arena.yaml', seed=7)['outcome'])")
    env = dict(os.environ, PYTHONPATH=str(site))
    if SANITIZER_PRELOAD:  # the installed module is the sanitizer build's: the interpreter needs the runtime
        env["LD_PRELOAD"] = SANITIZER_PRELOAD
    out = subprocess.run([sys.executable, "-c", code, str(site)], env=env, check=True,
                         capture_output=True, text=True, cwd=in_source)
    assert out.stdout.strip() == "captured"
