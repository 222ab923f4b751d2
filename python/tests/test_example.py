"""examples/report_figures.py runs (Agg backend) and redraws the report's reflection and decay
figures from the bundled data; its numbers are the C++ results on the same data (`wavetank
reflection`, `wavetank decay`) and near the synthetic records' known K_R = 0.08 and
T_d = 0.334 s."""

import json
import os
import subprocess
import sys

import pytest

from conftest import DATA, SOURCE, cli_json

EXAMPLE = SOURCE / "examples" / "report_figures.py"


def test_example_redraws_two_report_figures(tmp_path):
    out = tmp_path / "figures"
    env = dict(os.environ, MPLBACKEND="Agg")
    subprocess.run([sys.executable, str(EXAMPLE), "-o", str(out)], env=env, check=True,
                   capture_output=True, text=True)
    for name in ("reflection_waveC.png", "decay.png"):
        png = (out / name).read_bytes()
        assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 10000, name
    n = json.loads((out / "numbers.json").read_text())
    r = n["reflection_waveC"]
    assert r["kr"] == pytest.approx(0.08, abs=0.015)  # written into the synthetic record
    dat = DATA / "nanociem/synthetic/waveC_wavemaker.dat"
    cols = ("time=0,paddle=1:cm*0.01,eta050=2:cm*0.01,eta060=3:cm*0.01,eta070=4:cm*0.01,"
            "eta080=5:cm*0.01,eta090=6:cm*0.01,eta=7:cm*0.01")
    j = cli_json("reflection", dat, "--dat-columns", cols, "--columns",
                 "eta050,eta060,eta070,eta080,eta090,eta", "--gauges",
                 "0.5,0.6,0.7,0.8,0.9,1.035", "--depth", 0.13, "--period", 0.9,
                 "--method", "healy", "--window", "8,16")
    assert r["kr"] == pytest.approx(j["kr"], rel=1e-9)
    assert r["incident_height"] == pytest.approx(j["incident_height"], rel=1e-9)
    d = n["decay"]["experiment (synthetic)"]
    assert d["damped_period"] == pytest.approx(0.334, rel=0.01)  # the synthetic record's T_d
