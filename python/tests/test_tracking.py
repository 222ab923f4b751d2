"""wavetank.tracking (registered only in a build with OpenCV) on the bundled synthetic clip:
the trajectory against the clip's true one (data/tracking/*.truth.csv, from the renderer)
and against `wavetank track` on the same clip."""

import csv

import numpy as np
import pytest

import wavetank
from wavetank import tracking
from conftest import DATA, cli

CLIP = DATA / "tracking" / "nanociem_waveC_synthetic.mp4"
TRUTH = DATA / "tracking" / "nanociem_waveC_synthetic.truth.csv"


@pytest.fixture(scope="module")
def traj():
    assert wavetank.have_tracking
    calls = []
    r = tracking.track(CLIP, method="outline", diameter=0.06159, rest=(0.0, 0.9),
                       progress=lambda done, total: calls.append(done))
    assert calls and calls[-1] <= len(r)
    return r


def test_trajectory_matches_the_truth(traj):
    with open(TRUTH) as f:
        rows = list(csv.DictReader(f))
    heave = np.array([float(r["heave [m]"]) for r in rows])
    surge = np.array([float(r["surge [m]"]) for r in rows])
    s = traj.samples
    assert len(traj) == len(rows) and traj.lost == 0
    assert set(s["status"]) <= {"ok", "reacquired"}
    assert np.sqrt(np.mean((s["heave"] - heave) ** 2)) < 5e-4  # [m], 1.3 cm amplitude
    assert np.sqrt(np.mean((s["surge"] - surge) ** 2)) < 5e-4
    assert np.all(s["uncertainty"] > 0) and np.all(s["uncertainty"] < 1e-3)
    assert traj.scale_source == "diameter"
    assert traj.diameter_scale == pytest.approx(1 / 2500, rel=0.01)  # the clip's 2500 px/m


def test_trajectory_matches_the_cli(traj, tmp_path):
    out = tmp_path / "traj.csv"
    cli("track", CLIP, "--method", "outline", "--diameter", 0.06159, "--rest", "0,0.9", "-o", out)
    with open(out) as f:
        rows = list(csv.DictReader(f))
    np.testing.assert_allclose(traj["heave"], [float(r["heave [m]"]) for r in rows], atol=1e-8)
    assert list(traj["status"]) == [r["status"] for r in rows]
    pd = pytest.importorskip("pandas")
    df = traj.to_dataframe()
    assert isinstance(df, pd.DataFrame) and "heave [m]" in df and df.index.name == "t [s]"


def test_bad_options_name_the_option():
    with pytest.raises(wavetank.InputError, match="method"):
        tracking.track(CLIP, method="psychic")
    with pytest.raises(wavetank.InputError, match="roi"):
        tracking.track(CLIP, roi=[1, 2, 3])
