# Type stubs of wavetank.tracking (built with OpenCV only).
import os
from typing import Any, Callable, Sequence

import numpy as np

class Trajectory:
    samples: dict[str, Any]
    video: dict[str, Any]
    scale_source: str
    metres_per_px: float
    diameter_scale: float | None
    diameter_scale_spread: float
    rest: tuple[float, float]
    has_pitch: bool
    frames: int
    tracked: int
    lost: int
    reacquisitions: int
    seconds: float
    warnings: list[str]
    def __getitem__(self, name: str) -> Any: ...
    def __len__(self) -> int: ...
    def to_dataframe(self) -> Any: ...  # pandas.DataFrame

def track(video: str | os.PathLike[str], *, diameter: float | None = None, method: str = "auto",
          rest: tuple[float, float] | None = None, rest_xz: tuple[float, float] | None = None,
          roi: Sequence[int] | None = None, colour: str | None = None,
          colour_from: Sequence[int] | None = None, pitch: bool = False,
          calibration: str | os.PathLike[str] | None = None, capture_fps: float | None = None,
          scale_per_frame: bool = False, max_frames: int = 0,
          progress: Callable[[int, int], None] | None = None) -> Trajectory: ...
def calibration_summary(path: str) -> dict[str, Any]: ...
def two_point_scale(a: tuple[float, float], b: tuple[float, float], length: float) -> float: ...
