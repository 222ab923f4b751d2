"""What the pipeline's sweep checks share (check_slurm_sweep.py, check_gpu_pool.py): the
campaign's [flume] table, the [[wave]] tables of waves A and C of the 2D nanoCIEM flume, and
the flume's cases from data/flume2d written with their dp replaced."""
import os

FLUME = """[flume]
depth = 0.13
gauge_x = 1.035
probe_z = -0.05
"""


def waves(t_end):
    """The [[wave]] tables of waves A and C, compared over 0.1 or 0.3 s to t_end [s]."""
    t0 = 0.3 if t_end >= 1.0 else 0.1
    return "".join(
        """[[wave]]
name = "%s"
period = %s
height = %s
window = [%s, %s]
  [wave.sph]
  case = "cases/flume2d_wave%s.xml"
""" % (w, period, height, t0, t_end, w)
        for w, period, height in (("A", 0.7, 0.0422), ("C", 0.9, 0.0267)))


def write_cases(src, work, dp):
    """cases/flume2d_waveA.xml and ..C.xml under work from data/flume2d at dp 0.01, with
    dp="<dp>" (a number, or "{dp}" for a swept template). Returns an error text or None."""
    os.makedirs(os.path.join(work, "cases"), exist_ok=True)
    for w in "AC":
        with open(os.path.join(src, "data/flume2d/flume2d_wave%s_dp0.01.xml" % w)) as f:
            text = f.read()
        if text.count('dp="0.01"') != 1:
            return "flume2d_wave%s_dp0.01.xml: expected one dp=\"0.01\"" % w
        with open(os.path.join(work, "cases/flume2d_wave%s.xml" % w), "w") as f:
            f.write(text.replace('dp="0.01"', 'dp="%s"' % dp))
    return None
