"""`pip install --no-build-isolation .`: builds the Python module with this source tree's CMake
and installs the package wavetank (docs/python.md). Debian 12: scripts/install-deps.sh first
(pybind11-dev, python3-dev, python3-numpy, python3-setuptools, python3-pip), and a virtual
environment that sees Debian's numpy (python3 -m venv --system-site-packages), since Debian's
own python3 refuses pip installs outside one (PEP 668).

Environment:
  WAVETANK_BUILD_DIR   an already configured CMake build folder: only its target
                       wavetank_python is built (no configure step), its package installed
  WAVETANK_PIP_BUILD   the CMake build folder otherwise (default build/pip), configured with
                       WAVETANK_WITH_PYTHON=ON and no tests or benchmarks
  WAVETANK_JOBS        parallel build jobs (default: the number of cores)
"""

import os
import re
import shutil
import subprocess
import sys

from setuptools import Distribution, setup
from setuptools.command.build_ext import build_ext
from setuptools.command.egg_info import egg_info

ROOT = os.path.dirname(os.path.abspath(__file__))
PIP_BUILD = os.environ.get("WAVETANK_PIP_BUILD", os.path.join(ROOT, "build", "pip"))


def version():
    with open(os.path.join(ROOT, "CMakeLists.txt"), encoding="utf-8") as f:
        return re.search(r"project\(wavetank VERSION ([0-9.]+)", f.read()).group(1)


def cmake(*args):
    print("setup.py: cmake " + " ".join(args), flush=True)
    subprocess.run(["cmake", *args], check=True)


class CMakeBuild(build_ext):
    """Builds wavetank_python with CMake and takes the package it assembles
    (BUILD/python/wavetank: the extension, the .py and .pyi files). A build_ext, so that it
    runs for a distribution of extensions only (BinaryDistribution)."""

    def run(self):
        build = os.environ.get("WAVETANK_BUILD_DIR")
        if not build:
            build = PIP_BUILD
            gen = ["-G", "Ninja"] if shutil.which("ninja") else []
            cmake("-S", ROOT, "-B", build, *gen, "-DCMAKE_BUILD_TYPE=Release",
                  "-DWAVETANK_WITH_PYTHON=ON", "-DWAVETANK_BUILD_TESTS=OFF",
                  "-DWAVETANK_BUILD_BENCH=OFF", f"-DPython3_EXECUTABLE={sys.executable}")
        jobs = os.environ.get("WAVETANK_JOBS", str(os.cpu_count() or 1))
        cmake("--build", build, "--target", "wavetank_python", "-j", jobs)
        package = os.path.join(build, "python", "wavetank")
        if not os.path.isfile(os.path.join(package, "__init__.py")):
            sys.exit(f"setup.py: {package} holds no package: is {build} configured with "
                     "WAVETANK_WITH_PYTHON=ON?")
        dest = os.path.join(self.build_lib, "wavetank")
        if os.path.isdir(dest):
            shutil.rmtree(dest)
        shutil.copytree(package, dest, ignore=shutil.ignore_patterns("__pycache__"))


class EggInfo(egg_info):
    """The .egg-info folder beside the CMake build, not in the source tree."""

    def initialize_options(self):
        super().initialize_options()
        os.makedirs(PIP_BUILD, exist_ok=True)
        self.egg_base = os.path.relpath(PIP_BUILD, ROOT)


class BinaryDistribution(Distribution):
    """A wheel for this platform and interpreter (the package holds an extension)."""

    def has_ext_modules(self):
        return True


setup(
    name="wavetank",
    version=version(),
    description="Wave-flume toolkit: wave theory, SPH flume, video tracking, analysis",
    python_requires=">=3.9",
    install_requires=["numpy"],
    extras_require={"pandas": ["pandas"]},
    packages=[],
    cmdclass={"build_ext": CMakeBuild, "egg_info": EggInfo},
    distclass=BinaryDistribution,
    options={"build": {"build_base": os.path.relpath(os.path.join(PIP_BUILD, "setuptools"), ROOT)}},
    zip_safe=False,
)
