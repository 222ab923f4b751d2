#!/usr/bin/env python3
"""The local executor shares the GPUs of a machine, one run per GPU (issue: campaigns).

A sweep of 2 waves (A, C) of the coarse 2D nanoCIEM flume (data/flume2d at dp 0.02 m, 0.5 s of
flume each) runs with `wavetank pipeline --device cuda --jobs 2` on a machine with two or more
CUDA devices. Checked from each run's run_status.json, whose "device" names the CUDA device
ordinal the run used: the two runs ran on two different devices (0 and 1), both completed, and
the report was written.
Usage: check_gpu_pool.py WAVETANK SOURCE_DIR WORK_DIR   (exit 77: fewer than two GPUs)
"""
import glob
import json
import os
import shutil
import subprocess
import sys

sys.dont_write_bytecode = True  # nothing written into the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import flume_sweep  # noqa: E402

WAVETANK, SRC, WORK = sys.argv[1], sys.argv[2], sys.argv[3]

CAMPAIGN = """title = "GPU pool test"
""" + flume_sweep.FLUME + """[profile.quick]
dp = "0.02"
tmax = 0.5
[sweep]
wave = ["A", "C"]
""" + flume_sweep.waves(0.5)


def fail(msg):
    print("FAIL: " + msg, flush=True)
    sys.exit(1)


def gpus():
    try:
        r = subprocess.run(["nvidia-smi", "-L"], capture_output=True, text=True, timeout=60)
    except (OSError, subprocess.TimeoutExpired):
        return 0
    return sum(1 for line in r.stdout.splitlines() if line.startswith("GPU "))


def main():
    n = gpus()
    if n < 2:
        print("skipped: %d CUDA device(s), the test needs two" % n)
        sys.exit(77)
    shutil.rmtree(WORK, ignore_errors=True)
    err = flume_sweep.write_cases(SRC, WORK, "0.02")
    if err:
        fail(err)
    campaign = os.path.join(WORK, "campaign.toml")
    with open(campaign, "w") as f:
        f.write(CAMPAIGN)
    out = os.path.join(WORK, "out")
    r = subprocess.run([WAVETANK, "pipeline", campaign, "-o", out, "--device", "cuda",
                        "--jobs", "2"], capture_output=True, text=True, timeout=500)
    print(r.stdout[-3000:], r.stderr[-3000:], flush=True)
    if r.returncode != 0:
        fail("wavetank pipeline: exit %d" % r.returncode)
    statuses = sorted(glob.glob(os.path.join(out, "**", "run_status.json"), recursive=True))
    if len(statuses) != 2:
        fail("expected 2 run_status.json under %s, found %s" % (out, statuses))
    devices = []
    for path in statuses:
        with open(path) as f:
            st = json.load(f)
        if st.get("status") != "completed":
            fail("%s: status %s" % (path, st.get("status")))
        devices.append(st.get("device", ""))
        print(path, "->", devices[-1], flush=True)
    ordinals = sorted(d[d.find("(CUDA device "):] for d in devices)
    if ordinals != ["(CUDA device 0)", "(CUDA device 1)"]:
        fail("the runs' devices were %s, expected CUDA devices 0 and 1" % devices)
    if not os.path.exists(os.path.join(out, "index.html")):
        fail("no report at %s" % os.path.join(out, "index.html"))
    print("ok: two runs on two GPUs")


main()
