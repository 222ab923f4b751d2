"""`cmake --install BUILD --component python` installs a package that imports and works from
its install folder alone (DESTDIR into a scratch folder, the interpreter started elsewhere)."""

import os
import pathlib
import subprocess
import sys

import pytest


def test_cmake_install_gives_an_importable_package(tmp_path):
    build, cmake = os.environ.get("WAVETANK_BUILD_DIR"), os.environ.get("WAVETANK_CMAKE")
    if not build or not cmake:
        pytest.fail("WAVETANK_BUILD_DIR / WAVETANK_CMAKE not set: run the suites through ctest")
    dest = tmp_path / "dest"
    env = dict(os.environ, DESTDIR=str(dest))
    subprocess.run([cmake, "--install", build, "--component", "python"], env=env, check=True,
                   capture_output=True)
    inits = list(dest.rglob("wavetank/__init__.py"))
    assert len(inits) == 1, inits
    site = inits[0].parent.parent
    assert list(site.glob("wavetank/_core*.so")) and (site / "wavetank" / "theory.pyi").exists()
    code = ("import wavetank, wavetank.theory as th; "
            "print(wavetank.__file__); print(repr(float(th.wavenumber(0.9, 0.13))))")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)
    p = subprocess.run([sys.executable, "-c", code], env=env, cwd=tmp_path, capture_output=True,
                       text=True, check=True)
    where, k = p.stdout.split()
    assert pathlib.Path(where).is_relative_to(site)
    assert float(k) == pytest.approx(6.931, abs=1e-3)  # L = 0.9065 m (nanoCIEM wave C)
