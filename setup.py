"""`pip install .`: the Python module `hunt` built by the project's own CMake build and installed
with the engine library beside it (docs/python.md "Install with pip"). No network is needed:

    python3 -m venv --system-site-packages VENV
    VENV/bin/pip install --no-build-isolation --no-index .

CMake configures build/pip in the clone the first time (HUNT_CMAKE_BUILD_DIR names another tree,
e.g. an existing build); later installs only rebuild what changed.
"""
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent


def version():
    return re.search(r"project\(hunt VERSION ([0-9.]+)", (ROOT / "CMakeLists.txt").read_text()).group(1)


class CMakeBuild(build_ext):
    """Builds the target hunt_python and takes the compiled files of `cmake --install
    --component python_package` (the module and the layers' libraries, which it finds beside itself)."""

    def build_extension(self, ext):
        cmake = os.environ.get("CMAKE", "cmake")
        build = pathlib.Path(os.environ.get("HUNT_CMAKE_BUILD_DIR") or ROOT / "build" / "pip").resolve()
        if not (build / "CMakeCache.txt").exists():
            generator = ["-G", "Ninja"] if shutil.which("ninja") else []
            subprocess.run([cmake, "-S", str(ROOT), "-B", str(build), *generator, "-DCMAKE_BUILD_TYPE=Release",
                            "-DHUNT_BUILD_TESTS=OFF", "-DHUNT_BUILD_BENCH=OFF",
                            f"-DPython3_EXECUTABLE={sys.executable}"], check=True)
        subprocess.run([cmake, "--build", str(build), "--target", "hunt_python", "-j", str(os.cpu_count() or 1)],
                       check=True)
        dest = pathlib.Path(self.get_ext_fullpath(ext.name)).parent
        dest.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryDirectory() as stage:
            subprocess.run([cmake, "--install", str(build), "--component", "python_package", "--prefix", stage],
                           check=True, stdout=subprocess.DEVNULL)
            files = [p for p in (pathlib.Path(stage) / "hunt").iterdir() if p.suffix != ".py"]
            # The library under the name the module asks for (its soname link), once.
            linked = {p.resolve() for p in files if p.is_symlink()}
            for p in files:
                if p.is_symlink() or p.resolve() not in linked:
                    shutil.copyfile(p.resolve(), dest / p.name)


setup(
    version=version(),
    packages=["hunt"],
    package_dir={"hunt": "python/hunt"},
    ext_modules=[Extension("hunt._hunt", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
)
