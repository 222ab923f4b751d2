#!/usr/bin/env python3
"""The moored buoy's line snaps: each peak against an elastic impact of the buoy on its line.

For each record moored_wave{A,B,C}_dp0.0065_dbc_gpu/ (bodies.csv, mooring.csv), or with
`nopen` the records moored_wave{A,B,C}_dp0.0065_nopen_gpu/ (the true draft, mDBC), finds the
samples where the fairlead-anchor distance reaches the line's length L (the line comes taut
from slack), and compares the largest fairlead tension of that interval with an elastic impact:
a mass m_eff arriving at speed v_r on a spring k = EA / L peaks at F = v_r sqrt(k m_eff). m_eff
is the buoy's mass M and pitch inertia I seen from the fairlead along the line direction n,
1 / m_eff = 1 / M + |r x n|^2 / I (r: centre to fairlead), with I = 2/5 M R_d^2 of the uniform
sphere the case draws (R_d = R - dp/2 in the DBC records, 0.030137 m in the mDBC ones); added
mass and the line's damping are
left out. v_r is the fairlead's outward speed along n at the last sample before taut
(bodies.csv every 0.02 s), kept when that sample lies within 3 mm of L.

  python3 data/buoy3d/recorded/snap_tensions.py [nopen]
"""
import csv
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
L = 0.075                                    # line length [m] (the case's <length>)
EA = 1.59e9 * math.pi / 4 * 0.002 ** 2       # [N] (REFERENCE.md on <e>: E times the section)
K = EA / L                                   # the taut line's axial stiffness [N/m]
M = 0.06078                                  # buoy mass [kg]
# The record sets: folder pattern, drawn radius [m], waves.
SETS = {"dbc": ("moored_wave%s_dp0.0065_dbc_gpu", 0.030795 - 0.0065 / 2, "ABC"),
        "nopen": ("moored_wave%s_dp0.0065_nopen_gpu", 0.030137, "ABC")}
ANCHOR = (0.925, 0.0, -0.1)                  # <fixconnection> [m]
FAIRLEAD0 = (0.925, 0.0, -0.0368)            # <vesselconnection> at t = 0 [m]


def read(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    head = rows[0]
    return head, [[float(x) for x in r] for r in rows[1:] if r]


def col(head, prefix):
    return next(i for i, h in enumerate(head) if h.startswith(prefix))


def rotate(q, v):
    w, x, y, z = q
    m = [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
         [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
         [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]
    return [sum(m[i][j] * v[j] for j in range(3)) for i in range(3)]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def snaps(folder, wave, I):
    d = os.path.join(HERE, folder % wave)
    hb, body = read(os.path.join(d, "bodies.csv"))
    hm, line = read(os.path.join(d, "mooring.csv"))
    ix, iv, iw, iq = col(hb, "x("), col(hb, "vx("), col(hb, "wx("), col(hb, "qw(")
    ipk = col(hm, "line0_fairlead_peak")
    off0 = [FAIRLEAD0[k] - body[0][ix + k] for k in range(3)]
    samples = []
    for r in body:
        o = rotate(r[iq:iq + 4], off0)
        f = [r[ix + k] + o[k] for k in range(3)]
        vf = [r[iv + k] + c for k, c in enumerate(cross(r[iw:iw + 3], o))]
        a = [f[k] - ANCHOR[k] for k in range(3)]
        dist = math.sqrt(sum(x * x for x in a))
        n = [x / dist for x in a]
        rxn = cross(o, n)
        m_eff = 1.0 / (1.0 / M + sum(x * x for x in rxn) / I)
        samples.append((r[0], dist, sum(n[k] * vf[k] for k in range(3)), m_eff))
    out, i = [], 0
    while i < len(samples) - 1:
        t0, d0, v0, m0 = samples[i]
        t1, d1 = samples[i + 1][:2]
        if t0 >= 1.0 and d0 < L - 5e-5 <= d1:
            peak = max(r[ipk] for r in line if t0 - 1e-6 < r[0] <= t1 + 0.021)
            if d0 > L - 3e-3 and v0 > 0:
                out.append((t1, v0, m0, v0 * math.sqrt(K * m0), peak))
        i += 1
    return out


def main():
    name = sys.argv[1] if len(sys.argv) > 1 else "dbc"
    if name not in SETS:
        sys.exit("snap_tensions.py: unknown record set '%s' (dbc or nopen)" % name)
    folder, r_d, waves = SETS[name]
    I = 0.4 * M * r_d ** 2  # pitch inertia of the drawn sphere [kg m^2]
    print("EA = %.1f N, k = EA/L = %.0f N/m, M = %.5f kg, I = %.3g kg m^2" % (EA, K, M, I))
    print("wave,t [s],v_r [m/s],m_eff [kg],impact peak [N],recorded peak [N],recorded/impact")
    for wave in waves:
        for t, v, m, f, p in snaps(folder, wave, I):
            print("%s,%.2f,%.3f,%.4f,%.2f,%.2f,%.2f" % (wave, t, v, m, f, p, p / f))


if __name__ == "__main__":
    main()
