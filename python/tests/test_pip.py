"""`pip install --no-build-isolation .` with Debian's pip and setuptools (setup.py drives
CMake): into a --target folder, from this build folder (WAVETANK_BUILD_DIR: only the module's
target is brought up to date), giving a package that imports and works from there."""

import os
import pathlib
import subprocess
import sys

import pytest

from conftest import SOURCE


def test_pip_install_builds_and_installs_the_package(tmp_path):
    build = os.environ.get("WAVETANK_BUILD_DIR")
    if not build:
        pytest.fail("WAVETANK_BUILD_DIR not set: run the suites through ctest")
    site = tmp_path / "site"
    env = dict(os.environ, WAVETANK_BUILD_DIR=build, WAVETANK_PIP_BUILD=str(tmp_path / "b"),
               PIP_NO_INDEX="1")
    subprocess.run([sys.executable, "-m", "pip", "install", "--no-build-isolation", "--no-deps",
                    "--no-cache-dir", "--target", str(site), str(SOURCE)],
                   env=env, check=True, capture_output=True, text=True)
    assert list(site.glob("wavetank-*.dist-info"))
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)
    code = ("import wavetank; print(wavetank.__file__); "
            "print(wavetank.theory.linear_wave(0.9, 0.13).wavelength)")
    p = subprocess.run([sys.executable, "-c", code], env=env, cwd=tmp_path, capture_output=True,
                       text=True, check=True)
    where, L = p.stdout.split()
    assert pathlib.Path(where).is_relative_to(site)
    assert float(L) == pytest.approx(0.9065, abs=2e-4)  # nanoCIEM wave C (thesis: 0.9065 m)
    assert not (SOURCE / "wavetank.egg-info").exists()  # nothing written into the source tree
