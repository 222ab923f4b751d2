"""wavetank.pipeline: a trimmed campaign (wave C from the bundled synthetic wavemaker .dat,
no SPH) run from Python gives the summary `wavetank pipeline` writes for it, the theory's
height from Biesel's formula and the .dat's known 2 s offset; a bad campaign file raises
InputError with the command line's message."""

import json
import math

import pytest

import wavetank
from wavetank import pipeline
from conftest import DATA, cli

CAMPAIGN = """title = "Python test campaign: wave C without SPH"
[flume]
depth = 0.13
gauge_x = 1.035
probe_z = -0.05
reflection_gauges = [0.5, 0.6, 0.7, 0.8, 0.9, 1.035]
length = 2.0
[buoy]
radius = 0.030795
mass = 0.06078
x = 0.9065
[[wave]]
name = "C"
period = 0.9
stroke = 0.03
  [wave.experiment]
  synthetic = true
  dat = "{data}/nanociem/synthetic/waveC_wavemaker.dat"
  dat_columns = "time=0,paddle=1:cm*0.01,eta050=2:cm*0.01,eta060=3:cm*0.01,eta070=4:cm*0.01,eta080=5:cm*0.01,eta090=6:cm*0.01,eta=7:cm*0.01"
  reflection_columns = ["eta050", "eta060", "eta070", "eta080", "eta090", "eta"]
  dat_offset = 2.0
"""


def strip_timings(x):
    """The summary without what differs between two runs (wall times, the tool's name)."""
    if isinstance(x, dict):
        return {k: strip_timings(v) for k, v in x.items() if k not in ("seconds", "tool_version")}
    if isinstance(x, list):
        return [strip_timings(v) for v in x]
    return x


def test_campaign_summary_matches_the_cli_and_theory(tmp_path):
    c = tmp_path / "campaign.toml"
    c.write_text(CAMPAIGN.format(data=DATA))
    events = []
    r = pipeline.run(c, tmp_path / "py", progress=events.append)
    assert r["ok"], r["stages"]
    assert [s["state"] for s in r["stages"]] == ["done"] * len(r["stages"])
    assert any(e["finished"] for e in events) and events[-1]["stage"] == "report"
    cli("pipeline", c, "-o", tmp_path / "cli")
    with open(tmp_path / "cli" / "summary.json") as f:
        ref = json.load(f)
    assert strip_timings(r["summary"]) == strip_timings(ref)
    # the theory's height: the stroke times Biesel's piston ratio, evaluated here
    T, d, S0 = 0.9, 0.13, 0.03
    k = float(wavetank.theory.wavenumber(T, d))
    kd = k * d
    m1 = 2 * math.sinh(kd) ** 2 / (math.sinh(kd) * math.cosh(kd) + kd)
    wc = r["summary"]["waves"]["C"]
    assert wc["theory"]["height"] == pytest.approx(S0 * m1, rel=1e-9)
    assert wc["theory"]["wavelength"] == pytest.approx(2 * math.pi / k, rel=1e-12)
    # the synthetic .dat was written 2 s late (dat_offset): alignment finds it
    off = r["offsets"][0]
    assert off["offset"] == pytest.approx(2.0, abs=max(3 * off["uncertainty"], 0.01))


def test_bad_campaign_raises_the_cli_message(tmp_path):
    c = tmp_path / "bad.toml"
    c.write_text(CAMPAIGN.format(data=DATA).replace("depth = 0.13", 'depth = "deep"'))
    with pytest.raises(wavetank.InputError) as e:
        pipeline.run(c, tmp_path / "out")
    assert "bad.toml:3:9: key 'flume.depth'" in str(e.value)
    code, _, err = cli("pipeline", c, "-o", tmp_path / "cli", check=False)
    assert code == 1 and err.strip().splitlines()[-1] == "wavetank: error: " + str(e.value)
