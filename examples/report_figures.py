#!/usr/bin/env python3
"""Two figures of the campaign report (`wavetank pipeline data/nanociem/campaign.toml`), redrawn
with matplotlib from the bundled data through the Python module:

1. reflection_waveC: the wave-height envelope along the flume for wave C (Healy 1953), from the
   six gauges of the bundled synthetic wavemaker record (data/nanociem/synthetic/, written
   with a reflected wave of K_R = 0.08 from x = 2 m);
2. decay: the heave decay test, the synthetic experiment (T_d = 0.334 s), our recorded GPU run
   (data/decay/recorded/decay_dp0.004_gpu) and the large-amplitude sphere model (Hulme 1982's
   added mass and damping, the spherical cap's buoyancy), each with its damped-sine fit.

    python3 examples/report_figures.py -o figures     # figures/*.png and the numbers as JSON

Needs the module on the path (PYTHONPATH=build/python after a build, or an installed one),
numpy and matplotlib (Debian: python3-matplotlib). Draws with the Agg backend (no display).
"""

import argparse
import json
import os
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import wavetank  # noqa: E402
from wavetank import analysis, theory  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
DATA = ROOT / "data"
# The campaign's flume and buoy (data/nanociem/campaign.toml).
DEPTH, PERIOD = 0.13, 0.9  # [m], [s]
GAUGES = [0.5, 0.6, 0.7, 0.8, 0.9, 1.035]  # [m from the paddle]
RADIUS, MASS, RELEASE = 0.030795, 0.06078, 0.02  # [m], [kg], [m]
DAT_COLUMNS = ("time=0,paddle=1:cm*0.01,eta050=2:cm*0.01,eta060=3:cm*0.01,eta070=4:cm*0.01,"
               "eta080=5:cm*0.01,eta090=6:cm*0.01,eta=7:cm*0.01")
# The analysis window on the record's own clock [s]: after the reflection from x = 2 m has
# come back to the gauges (the record starts the paddle at t = 2 s).
WINDOW = (8.0, 16.0)


def reflection_figure(out):
    rec = analysis.read_wavemaker_dat(str(DATA / "nanociem/synthetic/waveC_wavemaker.dat"),
                                      DAT_COLUMNS)
    names = ["eta050", "eta060", "eta070", "eta080", "eta090", "eta"]
    t, etas = None, []
    for n in names:
        t, e = analysis.window(rec.time, rec[n], *WINDOW)
        etas.append(e)
    r = analysis.reflection(GAUGES, t, etas, depth=DEPTH, period=PERIOD, method="healy")
    fig, ax = plt.subplots(figsize=(8, 4.2))
    ax.plot(GAUGES, r.gauge_heights, "o", label="measured (2 x first harmonic)")
    ax.plot(r.envelope_x, r.envelope_h, "-", label="least-squares envelope")
    ax.set(xlabel="x [m]", ylabel="H [m]",
           title=f"Wave-height envelope along the flume, wave C (Healy 1953): "
                 f"K_R = {r.kr:.3f}")
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "reflection_waveC.png", dpi=100)
    plt.close(fig)
    return {"kr": r.kr, "kr_raw": r.kr_raw, "incident_height": r.incident_height,
            "reflected_height": r.reflected_height, "window": WINDOW, "warnings": r.warnings}


def fitted(t, d):
    f = d.fit
    tt = t - f.t0
    return f.offset.value + f.amplitude.value * np.exp(-f.decay_rate.value * tt) * np.cos(
        f.omega_d.value * tt + f.phase.value)


def from_release(t, z):
    """The record from its highest point (the release), time from there [s]."""
    i = int(np.argmax(z))
    return t[i:] - t[i], z[i:]


def decay_figure(out):
    # The synthetic record opens with '#' lines saying what it is; the reader takes the rest.
    path = DATA / "nanociem/synthetic/decay_experiment.csv"
    text = "".join(line for line in open(path) if not line.startswith("#"))
    exp = analysis.read_csv_text(text, name=str(path))
    sph = analysis.read_csv(str(DATA / "decay/recorded/decay_dp0.004_gpu/bodies.csv"))
    records = {"experiment (synthetic)": from_release(exp.time, exp["heave"]),
               "SPH (recorded GPU run, dp 0.004 m)": from_release(sph.time, sph["z(mk50)"])}
    sphere = theory.floating_sphere(RADIUS, MASS)
    t_model = np.arange(0.0, 1.5, 0.002)
    tm, zm, dm = analysis.sphere_release_decay(sphere, RELEASE, t_model, mass=MASS)
    fig, ax = plt.subplots(figsize=(8, 4.2))
    result = {}
    for label, (t, z) in records.items():
        d = analysis.decay(t, z, mass=MASS)
        ax.plot(t, z, label=label)
        ax.plot(t, fitted(t, d), "--", lw=0.8, label=label + " damped-sine fit")
        result[label] = {"damped_period": d.damped_period, "damping_ratio": d.damping_ratio}
    ax.plot(tm, zm, label="sphere model (Hulme 1982, cap buoyancy)")
    result["sphere model"] = {"damped_period": dm.damped_period,
                              "damping_ratio": dm.damping_ratio,
                              "linear_damped_period": sphere.damped_period}
    ax.set(xlabel="t [s]", ylabel="heave [m]", title="Heave decay test", xlim=(0, 1.5))
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "decay.png", dpi=100)
    plt.close(fig)
    return result


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("-o", "--out", default="figures", help="output folder (default: figures)")
    a = p.parse_args()
    out = pathlib.Path(a.out)
    os.makedirs(out, exist_ok=True)
    numbers = {"wavetank": wavetank.__version__, "reflection_waveC": reflection_figure(out),
               "decay": decay_figure(out)}
    (out / "numbers.json").write_text(json.dumps(numbers, indent=2) + "\n")
    print(json.dumps(numbers, indent=2))


if __name__ == "__main__":
    main()
