"""Video tracking (the C++ library tracking; only in a build with OpenCV:
``wavetank.have_tracking``). ``track`` follows the buoy through a video as ``wavetank track``
does and returns its trajectory as numpy arrays (``to_dataframe`` for pandas)."""

import os

import numpy as _np

from wavetank._core import tracking as _tk

__all__ = ["Trajectory", "track", "calibration_summary", "two_point_scale"]

calibration_summary = _tk.calibration_summary
two_point_scale = _tk.two_point_scale

_UNITS = {"frame": "", "t": "s", "x_px": "px", "z_px": "px", "radius_px": "px", "x": "m",
          "z": "m", "surge": "m", "heave": "m", "pitch": "rad", "quality": "-",
          "residual": "px", "uncertainty": "m", "status": "", "method": ""}


class Trajectory:
    """The result of :func:`track`: ``samples`` (a dict of per-frame arrays: frame, t [s],
    x_px, z_px, radius_px [px], x, z, surge, heave [m], pitch [rad], quality [-], residual
    [px], uncertainty [m] (standard uncertainty of a centre coordinate; [px] without a scale),
    status ("ok", "reacquired", "lost": lost frames have NaN positions) and method), and the
    run's figures as attributes: video, scale_source, metres_per_px [m/px], diameter_scale,
    rest (x, z) [m], frames, tracked, lost, reacquisitions, seconds, warnings."""

    def __init__(self, d):
        self.samples = d.pop("samples")
        for k, v in d.items():
            setattr(self, k, v)

    def __getitem__(self, name):
        return self.samples[name]

    def __len__(self):
        return len(self.samples["t"])

    def __repr__(self):
        return (f"Trajectory({self.frames} frames, {self.tracked} tracked, {self.lost} lost, "
                f"scale {self.scale_source})")

    def to_dataframe(self):
        """A pandas DataFrame indexed by ``t [s]`` with one ``name [unit]`` column per
        quantity (needs pandas, Debian python3-pandas)."""
        try:
            import pandas as pd
        except ImportError as e:
            raise ImportError("Trajectory.to_dataframe needs pandas (Debian: python3-pandas); "
                              "`samples` holds the same columns as numpy arrays") from e
        cols = {}
        for k, v in self.samples.items():
            if k in ("t",) or (k == "pitch" and not self.has_pitch):
                continue
            u = _UNITS.get(k, "")
            cols[f"{k} [{u}]" if u else k] = _np.asarray(v) if k not in ("status", "method") else v
        return pd.DataFrame(cols, index=pd.Index(_np.asarray(self.samples["t"]), name="t [s]"))


def track(video, *, diameter=None, method="auto", rest=None, rest_xz=None, roi=None,
          colour=None, colour_from=None, pitch=False, calibration=None, capture_fps=None,
          scale_per_frame=False, max_frames=0, progress=None):
    """Tracks the buoy through ``video`` (any file FFmpeg reads) as ``wavetank track``:
    method "outline", "colour", "template" or "auto"; diameter [m] of the buoy (a scale
    without a calibration); rest (t0, t1) [s] a still segment, or rest_xz (x, z) [m] the rest
    position; roi and colour_from (x, y, width, height) [px]; colour a marker colour ("red",
    or "H1-H2,S1-S2,V1-V2"); pitch: track the marker off the centre; calibration: a
    calibration TOML file (docs/tracking.md); capture_fps [1/s] of a slow-motion file;
    max_frames (0: all); progress(frames done, frames announced). The GIL is released while
    it reads and tracks. Returns a :class:`Trajectory`."""
    cal = os.fspath(calibration) if calibration is not None else None
    return Trajectory(_tk.track_video(
        os.fspath(video), diameter=diameter, method=method, rest=rest, rest_xz=rest_xz, roi=roi,
        colour=colour, colour_from=colour_from, pitch=pitch, calibration=cal,
        capture_fps=capture_fps, scale_per_frame=scale_per_frame, max_frames=max_frames,
        progress=progress))
