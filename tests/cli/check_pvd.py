#!/usr/bin/python3
"""A run's ParaView files as VTK itself reads them (Debian's python3-vtk9).

Runs a short SPH case, resumes it (after planting the entry a killed run leaves for a
snapshot written after its last checkpoint), then reads OUT/snapshots.pvd with VTK's XML
parser (vtkXMLDataParser: the parser under ParaView's PVD reader; VTK 9.1 has no PVD reader of
its own) and every snapshot it lists with vtkXMLUnstructuredGridReader, and checks:
  - every snapshot is listed once, in time order, with the physical time of its row in
    gauges.csv (written at the same instant) and the TimeValue in the file itself;
  - the point data carry DualSPHysics's names (Idp, Vel, Rhop, Press, Type, Mk), the same
    as `wavetank case --vtu`, Vel with 3 components and Type in {0, 1, 2, 3}.
Usage: check_pvd.py WAVETANK CASE WORKDIR. Exit 77 (ctest: skipped) without python3-vtk9.
"""
import csv
import os
import shutil
import subprocess
import sys

try:
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    from vtkmodules.vtkIOXMLParser import vtkXMLDataParser
except ImportError:
    print("SKIPPED: python3-vtk9 is not installed (apt-get install python3-vtk9, or "
          "scripts/install-deps.sh --test)")
    sys.exit(77)

NAMES = {"Idp", "Vel", "Rhop", "Press", "Type", "Mk"}
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def run(*args):
    r = subprocess.run(args, capture_output=True, text=True)
    if r.returncode != 0:
        print(" ".join(args), "\n", r.stderr)
        sys.exit(1)


def read_vtu(path):
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def point_names(grid):
    pd = grid.GetPointData()
    return {pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())}


exe, case, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
out = os.path.join(work, "run")
run(exe, "run", case, "-o", out, "--tmax", "0.03", "--checkpoint-every", "0")
pvd = os.path.join(out, "snapshots.pvd")
# A run killed after writing part_0002 past its checkpoint (at 0.03 s, after 0 and 0.02 s)
# leaves it listed (at another time here, so that the test sees which entry is kept).
first = open(pvd).read()
planted = first.replace("</Collection>", '<DataSet timestep="99" group="" part="0" '
                        'file="snapshots/part_0002.vtu"/>\n</Collection>')
check(planted != first, "the planted entry went into the collection")
open(pvd, "w").write(planted)
run(exe, "run", case, "--resume", out, "--tmax", "0.07")

parser = vtkXMLDataParser()
parser.SetFileName(pvd)
check(parser.Parse() == 1, "vtkXMLDataParser parses snapshots.pvd")
root = parser.GetRootElement()
check(root.GetName() == "VTKFile" and root.GetAttribute("type") == "Collection",
      "the root is <VTKFile type=\"Collection\">")
coll = root.FindNestedElementWithName("Collection")
entries = []
for i in range(coll.GetNumberOfNestedElements()):
    e = coll.GetNestedElement(i)
    check(e.GetName() == "DataSet", "every entry is a <DataSet>")
    entries.append((float(e.GetAttribute("timestep")), e.GetAttribute("file")))

with open(os.path.join(out, "gauges.csv")) as f:
    rows = [float(r[0]) for r in list(csv.reader(f))[1:] if r]
files = sorted(os.listdir(os.path.join(out, "snapshots")))
check(len(entries) == len(files) == len(rows),
      f"one entry per snapshot and per output row: {len(entries)} entries, {len(files)} files, "
      f"{len(rows)} rows")
check(len({f for _, f in entries}) == len(entries), "no snapshot listed twice")
check(all(a[0] < b[0] for a, b in zip(entries, entries[1:])), "times increase")
check(all(t < 1.0 for t, _ in entries), "the planted time 99 s is gone")
for (t, f), trow in zip(entries, rows):
    check(abs(t - trow) <= 1e-8 * max(1.0, abs(t)), f"{f}: time {t} s is gauges.csv's {trow} s")
    grid = read_vtu(os.path.join(out, f))
    check(grid.GetNumberOfPoints() > 0, f"{f}: VTK reads its particles")
    check(point_names(grid) == NAMES, f"{f}: point data {sorted(point_names(grid))}")
    tv = grid.GetFieldData().GetArray("TimeValue")
    check(tv is not None and abs(tv.GetValue(0) - t) <= 1e-12 * max(1.0, t),
          f"{f}: TimeValue is the collection's time {t}")
    vel = grid.GetPointData().GetArray("Vel")
    check(vel is not None and vel.GetNumberOfComponents() == 3, f"{f}: Vel has 3 components")
    kind = grid.GetPointData().GetArray("Type")
    lo, hi = kind.GetRange() if kind else (-1, -1)
    check(0 <= lo and hi <= 3, f"{f}: Type in 0..3 (fixed, moving, floating, fluid)")

initial = os.path.join(work, "initial.vtu")
run(exe, "case", case, "--vtu", initial)
# The case's file has the snapshots' fields (and the mDBC normals where the case has them).
check(NAMES <= point_names(read_vtu(initial)),
      f"case --vtu: point data {sorted(point_names(read_vtu(initial)))} (the snapshots' names)")

shutil.rmtree(work, ignore_errors=True)
print(f"{len(entries)} snapshots checked" if not failures else f"{len(failures)} failures")
sys.exit(1 if failures else 0)
