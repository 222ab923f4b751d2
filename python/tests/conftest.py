"""Shared helpers of the Python suites: the `wavetank` executable of the same build (its
--json output is the C++ result every binding is checked against), the source tree's data and
a scratch folder. ctest sets the environment (python/tests/CMakeLists.txt)."""

import json
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("WAVETANK_SOURCE_DIR",
                                     pathlib.Path(__file__).resolve().parents[2]))
TEST_DATA = SOURCE / "tests" / "data"
DATA = SOURCE / "data"


def cli(*args, check=True):
    """Runs `wavetank ARGS...`; returns (exit code, stdout, stderr)."""
    exe = os.environ.get("WAVETANK_CLI")
    if not exe:
        pytest.fail("WAVETANK_CLI is not set: run the suites through ctest")
    p = subprocess.run([exe, *map(str, args)], capture_output=True, text=True, check=False)
    if check and p.returncode != 0:
        pytest.fail(f"wavetank {' '.join(map(str, args))}: exit {p.returncode}: {p.stderr}")
    return p.returncode, p.stdout, p.stderr


def cli_json(*args):
    """`wavetank ARGS... --json` as a dict."""
    return json.loads(cli(*args, "--json")[1])


@pytest.fixture
def scratch(tmp_path):
    return tmp_path
