#!/usr/bin/env python3
"""Writes the wave-generation validation flumes (DualSPHysics/GenCase XML): the 2D nanoCIEM
flume of data/flume2d with each of the wave paddles, water's viscosity (laminar + SPS) and a
damping zone strong enough for its swash. waves_{kind}_dp{dp}.xml in this folder.

The flume (geometry, beach, piston box, gauge at x = 1.035 m) is data/flume2d's, taken from its
make_cases.py; see README.md for what is changed and why.
Usage: python3 make_cases.py [--out DIR]
"""
import argparse
import importlib.util
import os

HERE = os.path.dirname(os.path.abspath(__file__))
_spec = importlib.util.spec_from_file_location(
    "flume2d", os.path.join(HERE, "..", "flume2d", "make_cases.py"))
flume2d = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(flume2d)

DPS = ["0.02", "0.01", "0.005", "0.002"]
WAVE_C = flume2d.WAVES["C"]  # H [m], T [s] (seed Table 6.2)
D = flume2d.fmt(flume2d.DEPTH)

# Each paddle's <wavepaddles> child, and the physical time the run needs [s].
PADDLES = {
    # Wave C from the piston: Madsen's second-order law (the seed's).
    "piston": (f"""        <piston>
          <mkbound value="10" />
          <waveorder value="2" comment="Madsen (1971) 2nd-order piston motion" />
          <depth value="{D}" />
          <pistondir x="1" y="0" z="0" />
          <waveheight value="{WAVE_C[0]}" />
          <waveperiod value="{WAVE_C[1]}" />
          <ramp value="1" />
        </piston>""", 8.0),
    # Wave C from a flap hinged at the bed under the paddle's face (Biesel's flap law).
    "flap": (f"""        <flap>
          <mkbound value="10" />
          <waveorder value="1" />
          <depth value="{D}" />
          <variabledraft value="0" />
          <flapaxis0 x="0" y="-1" z="-{D}" />
          <flapaxis1 x="0" y="1" z="-{D}" />
          <waveheight value="{WAVE_C[0]}" />
          <waveperiod value="{WAVE_C[1]}" />
          <ramp value="1" />
        </flap>""", 8.0),
    # A 2 cm solitary wave (H/d = 0.154), Boussinesq's profile (Goring 1978 paddle law).
    "solitary": (f"""        <piston_solitary>
          <mkbound value="10" />
          <theory value="2" comment="Boussinesq" />
          <depth value="{D}" />
          <pistondir x="1" y="0" z="0" />
          <waveheight value="0.02" />
        </piston_solitary>""", 3.0),
    # A NewWave group (JONSWAP, Tp 1 s) focused 0.8 m from the paddle at t = 6 s.
    "focused": (f"""        <piston_focused>
          <mkbound value="10" />
          <depth value="{D}" />
          <pistondir x="1" y="0" z="0" />
          <spectrum value="jonswap" />
          <waveheight value="0.03" />
          <waveperiod value="1.0" />
          <peakcoef value="3.3" />
          <waves value="60" />
          <focusx value="0.8" />
          <focustime value="6" />
          <amplitude value="0.015" />
        </piston_focused>""", 7.5),
    # A JONSWAP sea state, Hm0 2 cm, Tp 1 s, gamma 3.3: 100 peak periods after the ramp.
    "jonswap": (f"""        <piston_spectrum>
          <mkbound value="10" />
          <depth value="{D}" />
          <pistondir x="1" y="0" z="0" />
          <spectrum value="jonswap" />
          <discretization value="stretched" />
          <waveorder value="1" />
          <waveheight value="0.02" />
          <waveperiod value="1.0" />
          <peakcoef value="3.3" />
          <waves value="100" />
          <randomseed value="3" />
          <ramptime value="2" />
        </piston_spectrum>""", 112.0),
}
# Free-surface gauges [m from the paddle's face]: near the paddle, the seed's 1.035 m, and the
# reflection array of data/flume2d.
GAUGE_X = [0.05, 0.10, 0.20, 0.30, 0.40, 0.50, 0.60, 0.65, 0.70, 0.80, 0.90]

PISTON_BLOCK_START = "        <piston>\n"
PISTON_BLOCK_END = "        </piston>\n"


def swap(text, old, new):
    if text.count(old) != 1:
        raise SystemExit(f"make_cases.py: the flume template does not hold {old!r} once")
    return text.replace(old, new)


def flume(kind, dp):
    paddle, tmax = PADDLES[kind]
    gauges = "\n".join(f"""        <swl name="eta_x{x:.2f}">
          <pointdp coefdp="0.5" />
          <point0 x="{x:.2f}" y="0" z="-0.10" />
          <point2 x="{x:.2f}" y="0" z="0.08" />
        </swl>""" for x in GAUGE_X)
    f = flume2d
    text = f.TEMPLATE.format(
        wave=kind, H=WAVE_C[0], T=WAVE_C[1], dp=dp, depth=D, slope=f.SLOPE,
        xback=f.fmt(f.X_BACK), xbeach=f.fmt(f.X_BEACH), xend=f.fmt(f.X_END), ztop=f.fmt(f.Z_TOP),
        xmax=f.fmt(f.X_END + 0.5), xmax1=f.fmt(f.X_END + 1.5), gx=f.fmt(f.GAUGE_X),
        pz=f.fmt(f.PROBE_Z), xdamp0=f.fmt(f.X_BEACH + (f.DEPTH - 0.04) * f.SLOPE),
        xshore=f.fmt(f.X_SHORE), reflection_gauges=gauges, layers="0,-1,-2,-3,-4", nlayers=5)
    start = text.index(PISTON_BLOCK_START)
    end = text.index(PISTON_BLOCK_END) + len(PISTON_BLOCK_END)
    text = text[:start] + paddle + "\n" + text[end:]
    text = swap(text, f"  2D numerical flume of the nanoCIEM study, wave {kind} (H = {WAVE_C[0]} m, "
                      f"T = {WAVE_C[1]} s, d = {D} m),\n  dp = {dp} m. Written by "
                      "data/flume2d/make_cases.py; see data/flume2d/README.md for the sources\n"
                      "  (seed sec. 5-6, Table 6.2) and what is our own choice.",
                f"  Wave-generation validation flume: the 2D nanoCIEM flume (d = {D} m) with the "
                f"{kind} paddle,\n  dp = {dp} m. Written by data/waves/make_cases.py from "
                "data/flume2d/make_cases.py; see\n  data/waves/README.md.")
    # Water's viscosity: the artificial viscosity of data/flume2d takes about 8 % of the
    # height per metre (data/waves/README.md).
    text = swap(text, '<parameter key="ViscoTreatment" value="1" comment="Artificial" />',
                '<parameter key="ViscoTreatment" value="2" comment="Laminar + SPS" />')
    text = swap(text, '<parameter key="Visco" value="0.01" />',
                '<parameter key="Visco" value="1e-6" comment="water, m^2/s" />')
    # The laminar swash on the upper beach needs ten times the damping of data/flume2d.
    text = swap(text, '<redumax value="10" />', '<redumax value="100" />')
    text = swap(text, '<parameter key="TimeMax" value="12" units_comment="seconds" />',
                f'<parameter key="TimeMax" value="{tmax:g}" units_comment="seconds" />')
    return text


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=HERE, help="output folder")
    args = ap.parse_args()
    for kind in PADDLES:
        for dp in DPS:
            name = os.path.join(args.out, f"waves_{kind}_dp{dp}.xml")
            with open(name, "w") as out:
                out.write(flume(kind, dp))
            print(name)


if __name__ == "__main__":
    main()
