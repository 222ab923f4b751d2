"""wavetank.analysis against the C++ results (`wavetank reflection/spectrum/decay/compare
--json` on the same file) and independent values: synthetic partial standing waves of known
K_R, a damped sine of known period and damping, a sine of known Hm0, the sample files' numbers
parsed here with the csv module and numpy."""

import csv
import math

import numpy as np
import pytest

import wavetank
from wavetank import analysis as an
from wavetank import theory as th
from conftest import TEST_DATA, cli, cli_json

AN = TEST_DATA / "analysis"


def write_csv(path, t, cols):
    """A series CSV as the product writes them: header of names and units."""
    with open(path, "w") as f:
        f.write(",".join(["t [s]"] + [f"{n} [m]" for n in cols]) + "\n")
        for i in range(len(t)):
            f.write(",".join(repr(float(v)) for v in [t[i]] + [c[i] for c in cols.values()]) + "\n")


def partial_standing(x, t, a_i, a_r, T, d, phi=0.7):
    k = th.wavenumber(T, d)
    w = 2 * math.pi / T
    return a_i * np.cos(k * x - w * t) + a_r * np.cos(k * x + w * t + phi)


@pytest.mark.parametrize("method,xs", [("goda", [1.0, 1.12]),
                                       ("mansard-funke", [1.0, 1.09, 1.23]),
                                       ("zelt", [1.0, 1.07, 1.19, 1.32]),
                                       ("healy", [1.0, 1.1, 1.2, 1.3, 1.4, 1.5])])
def test_reflection_recovers_a_known_kr_and_matches_the_cli(method, xs, scratch):
    T, d, a_i, a_r = 0.9, 0.13, 0.012, 0.0036  # K_R = 0.3
    t = np.arange(0, 18, 0.01)
    eta = np.array([partial_standing(x, t, a_i, a_r, T, d) for x in xs])
    r = an.reflection(xs, t, eta, depth=d, period=T, method=method)
    assert r.kr == pytest.approx(0.3, abs=0.01)
    assert r.K_R == r.kr
    assert r.incident_height == pytest.approx(2 * a_i, rel=0.03)
    assert r.reflected_height == pytest.approx(2 * a_r, rel=0.05)
    assert isinstance(r.warnings, list)
    path = scratch / "gauges.csv"
    write_csv(path, t, {f"g{i}": e for i, e in enumerate(eta)})
    j = cli_json("reflection", path, "--gauges", ",".join(map(str, xs)), "--depth", d,
                 "--period", T, "--method", method)
    assert r.method == j["method"]
    assert r.kr == pytest.approx(j["kr"], rel=1e-9)
    assert r.incident_height == pytest.approx(j["incident_height"], rel=1e-9)
    # a list of records, each with its own time base, gives the same
    r2 = an.reflection(xs, [t] * len(xs), list(eta), depth=d, period=T, method=method)
    assert r2.kr == pytest.approx(r.kr, rel=1e-12)
    # records of different lengths (one gauge sampled at 50 Hz, the others at 100 Hz)
    ts = [t[::2]] + [t] * (len(xs) - 1)
    es = [eta[0][::2]] + list(eta[1:])
    r3 = an.reflection(xs, ts, es, depth=d, period=T, method=method)
    assert r3.kr == pytest.approx(0.3, abs=0.01)


def test_reflection_mismatched_inputs_name_what_is_wrong():
    t = np.arange(0, 10, 0.01)
    with pytest.raises(wavetank.InputError, match="2 gauge positions x, 3 records"):
        an.reflection([1.0, 1.1], t, [t, t, t], depth=0.13, period=0.9)
    with pytest.raises(wavetank.InputError, match="method"):
        an.reflection([1.0, 1.1], t, [t, t], depth=0.13, period=0.9, method="nope")


def test_spectrum_of_a_sine_gives_its_hm0_and_matches_the_cli(scratch):
    A, f0 = 0.01, 1.0 / 0.9
    t = np.arange(0, 90, 0.01)
    x = A * np.sin(2 * np.pi * f0 * t)
    sp = an.welch(t, x)
    p = sp.parameters()
    assert p["m0"] == pytest.approx(A**2 / 2, rel=0.02)
    assert p["hm0"] == pytest.approx(4 * math.sqrt(A**2 / 2), rel=0.01)
    assert p["tp"] == pytest.approx(0.9, rel=0.01)
    path = scratch / "sine.csv"
    write_csv(path, t, {"eta": x})
    j = cli_json("spectrum", path, "--column", "eta")
    assert p["hm0"] == pytest.approx(j["hm0"], rel=1e-9)
    assert p["tp"] == pytest.approx(j["tp"], rel=1e-9)
    assert sp.method == j["method"]
    pg = an.periodogram(t, x)
    assert np.sum(pg.density) * pg.df == pytest.approx(np.var(x), rel=1e-6)  # Parseval
    zc = an.zero_crossing(t, x)
    assert zc.h13 == pytest.approx(2 * A, rel=1e-3)
    assert zc.tz == pytest.approx(0.9, rel=1e-3)
    h = an.harmonic_fit(t, x + 0.003 * np.cos(4 * np.pi * f0 * t), f0, 2)
    assert h["harmonics"][0]["amplitude"] == pytest.approx(A, rel=1e-9)
    assert h["harmonics"][1]["amplitude"] == pytest.approx(0.003, rel=1e-9)


def test_decay_recovers_a_known_damped_sine_and_matches_the_cli(scratch):
    Td, zeta = 0.34, 0.05
    wd = 2 * np.pi / Td
    wn = wd / math.sqrt(1 - zeta**2)
    t = np.arange(0, 3, 0.002)
    x = 0.01 * np.exp(-zeta * wn * t) * np.cos(wd * t) + 0.13
    r = an.decay(t, x, mass=0.06)
    assert r.damped_period == pytest.approx(Td, rel=1e-3)
    assert r.damping_ratio == pytest.approx(zeta, rel=0.01)
    assert r.natural_period == pytest.approx(2 * np.pi / wn, rel=1e-3)
    assert r.equilibrium == pytest.approx(0.13, abs=1e-4)
    assert r.stiffness == pytest.approx(0.06 * wn**2, rel=0.01)
    assert an.decay(t, x).stiffness is None
    path = scratch / "heave.csv"
    write_csv(path, t, {"z": x})
    j = cli_json("decay", path, "--column", "z")
    assert r.damped_period == pytest.approx(j["damped_period"], rel=1e-9)
    assert r.damping_ratio == pytest.approx(j["damping_ratio"], rel=1e-9)


def test_compare_finds_a_known_lag_and_ratio_and_matches_the_cli(scratch):
    T = 0.9
    t = np.arange(0, 20, 0.01)
    ref = 0.01 * np.sin(2 * np.pi * t / T)
    model = 0.8 * 0.01 * np.sin(2 * np.pi * (t - 0.05) / T)
    m = an.compare(t, ref, t, model, t0=5, t1=5 + 11 * T)  # whole periods
    assert m.lag == pytest.approx(0.05, abs=2e-3)
    assert m.amplitude_ratio == pytest.approx(0.8, rel=1e-3)
    assert m.phase_error_deg == pytest.approx(360 * 0.05 / T, abs=0.5)
    write_csv(scratch / "a.csv", t, {"ref": ref})
    write_csv(scratch / "b.csv", t, {"model": model})
    j = cli_json("compare", f"{scratch / 'a.csv'}:ref", f"{scratch / 'b.csv'}:model",
                 "--window", f"5,{5 + 11 * T}")
    p = j["pairs"][0]
    assert m.lag == pytest.approx(p["lag"], rel=1e-9)
    assert m.skill == pytest.approx(p["skill"], rel=1e-9)


def semicolon_table(path):
    with open(path) as f:
        return list(csv.reader(f, delimiter=";"))


def test_dualsphysics_gauge_swl_reads_as_the_file_says():
    ts = an.read_dualsphysics(str(AN / "GaugesSWL_wg1.csv"))
    rows = semicolon_table(AN / "GaugesSWL_wg1.csv")
    np.testing.assert_array_equal(ts.time, [float(r[0]) for r in rows[1:]])
    np.testing.assert_array_equal(ts["swlz"], [float(r[3]) for r in rows[1:]])
    assert ts.channel("swlz").unit == "m"
    assert ts.format == "gauge_swl"
    assert not ts.time.flags.writeable  # a view of the C++ vector


def test_floatinginfo_and_moordyn_read_as_the_files_say():
    fi = an.read_dualsphysics(str(AN / "floatinginfo.csv"))
    rows = semicolon_table(AN / "floatinginfo.csv")
    col = rows[0].index("Heave [m]")
    np.testing.assert_array_equal(fi["Heave"], [float(r[col]) for r in rows[1:]])
    assert fi.format == "floating_info"
    md = an.read_dualsphysics(str(AN / "MoorDynPlus_tension.csv"))
    rows = semicolon_table(AN / "MoorDynPlus_tension.csv")
    np.testing.assert_array_equal(md["Fairlead_L0"], [float(r[3]) for r in rows[1:]])
    assert md.channel("Fairlead_L0").unit == "N"
    assert [c.name for c in md.channels] == ["Anchor_L0", "Fairlead_L0"]  # dt is bookkeeping


def test_measuretool_positions_and_dataframe():
    mt = an.read_series(str(AN / "measuretool_elevation.csv"))
    assert mt.format == "measuretool_elevation"
    np.testing.assert_allclose([c.position[0] for c in mt.channels], [1.035, 1.135, 1.235])
    d = mt.to_dict()
    assert list(d)[0] == "t [s]" and "Elevation_1 [m]" in d
    pd = pytest.importorskip("pandas")
    df = mt.to_dataframe()
    assert isinstance(df, pd.DataFrame)
    assert df.index.name == "t [s]"
    np.testing.assert_array_equal(df["Elevation_2 [m]"].to_numpy(), mt["Elevation_2"])


def test_wavemaker_dat_both_decimal_marks_read_alike():
    ref = np.loadtxt(AN / "wavemaker_point.dat")
    a = an.read_wavemaker_dat(str(AN / "wavemaker_point.dat"), "time=0,paddle=1:m,eta=2:m")
    b = an.read_wavemaker_dat(str(AN / "wavemaker_comma.dat"), "time=0,paddle=1:m,eta=2:m")
    np.testing.assert_array_equal(a.time, ref[:, 0])
    np.testing.assert_array_equal(a["eta"], ref[:, 2])
    with open(AN / "wavemaker_comma.dat") as f:
        comma = np.array([[float(v.replace(",", ".")) for v in line.split()]
                          for line in f.read().splitlines()[2:] if line.strip()])
    np.testing.assert_array_equal(b.time, comma[:, 0])
    np.testing.assert_array_equal(b["paddle"], comma[:, 1])
    c = an.read_series(str(AN / "wavemaker_point.dat"), dat_columns="time=0,eta=2:cm*0.01")
    np.testing.assert_allclose(c["eta"], ref[:, 2] * 0.01)


def test_reader_errors_carry_the_file_and_line():
    with pytest.raises(wavetank.Error) as e:
        an.read_dualsphysics(str(AN / "GaugesMaxZ_nodata.csv"))
    assert "GaugesMaxZ_nodata.csv:" in str(e.value)
    # the command line's message, word for word
    code, _, err = cli("spectrum", AN / "GaugesMaxZ_nodata.csv", check=False)
    assert code == 1 and err.strip() == "wavetank: error: " + str(e.value)
    with pytest.raises(wavetank.Error):
        an.read_csv("/nonexistent/file.csv")
    ts = an.read_csv(str(AN / "generic_units_row.csv"))
    with pytest.raises(wavetank.InputError, match="available|channel"):
        ts.channel("no_such_channel")


def test_sphere_release_decay_matches_the_cli_and_the_linear_theory():
    R, M, rel = 0.030795, 0.06078, 0.002
    sphere = th.floating_sphere(R, M)
    j = cli_json("sphere", "--radius", R, "--mass", M, "--release", rel, "--tmax", 2.0,
                 "--sample", 0.002)
    t = np.arange(0, 1001) * 0.002
    tt, z, d = an.sphere_release_decay(sphere, rel, t, mass=M, added_mass=sphere.added_mass)
    assert z[0] == pytest.approx(rel, rel=1e-6)
    rm = j["release_model"]
    assert d.damped_period == pytest.approx(rm["damped_period"], rel=1e-9)
    assert d.damping_ratio == pytest.approx(rm["damping_ratio"], rel=1e-9)
    # a small release (2 mm, a tenth of the draft) is the linear oscillator: T_d and zeta of
    # the linear theory (Hulme's a and b at w_n)
    assert d.damped_period == pytest.approx(sphere.damped_period, rel=5e-3)
    assert d.damping_ratio == pytest.approx(sphere.damping_ratio, rel=0.05)
