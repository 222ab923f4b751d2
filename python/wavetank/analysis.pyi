# Type stubs of wavetank.analysis (the C++ analysis library).
from typing import Any, Sequence

import numpy as np
import numpy.typing as npt

from wavetank.theory import FloatingSphere

_A = npt.ArrayLike

class Channel:
    name: str
    unit: str
    @property
    def values(self) -> np.ndarray: ...
    @property
    def position(self) -> np.ndarray: ...

class TimeSeries:
    source: str
    @property
    def time(self) -> np.ndarray: ...
    @property
    def channels(self) -> list[Channel]: ...
    notes: list[str]
    format: str
    def __len__(self) -> int: ...
    def channel(self, spec: str) -> Channel: ...
    def __getitem__(self, spec: str | int) -> np.ndarray: ...
    def to_dict(self) -> dict[str, np.ndarray]: ...
    def to_dataframe(self) -> Any: ...  # pandas.DataFrame

def read_csv(path: str, *, delimiter: str | None = None, time_column: str = "",
             columns: Sequence[str] = ..., units_row: str = "detect",
             time_scale: float = 1.0) -> TimeSeries: ...
def read_csv_text(text: str, *, name: str = "<text>", delimiter: str | None = None,
                  time_column: str = "", columns: Sequence[str] = ...,
                  units_row: str = "detect", time_scale: float = 1.0) -> TimeSeries: ...
def read_dualsphysics(path: str, kind: str = "detect") -> TimeSeries: ...
def read_wavemaker_dat(path: str, columns: str, *, time_scale: float = 1.0,
                       decimal: str = "detect") -> TimeSeries: ...
def read_series(path: str, *, format: str = "auto", dat_columns: str = "",
                time_column: str = "") -> TimeSeries: ...
def window(t: _A, x: _A, t0: float, t1: float) -> tuple[np.ndarray, np.ndarray]: ...

class FrequencyComponent:
    frequency: float
    incident_amplitude: float
    reflected_amplitude: float
    kr: float

class ReflectionResult:
    method: str
    kr: float
    @property
    def K_R(self) -> float: ...
    incident_height: float
    reflected_height: float
    period: float
    wavelength: float
    regular: bool
    per_frequency: list[FrequencyComponent]
    gauge_heights: list[float]
    hmax: float
    hmin: float
    kr_raw: float
    kr_fit: float
    envelope_x: list[float]
    envelope_h: list[float]
    validity: list[str]
    warnings: list[str]

def reflection(x: Sequence[float], t: _A | Sequence[_A], eta: _A | Sequence[_A], *,
               depth: float, period: float | None = None, method: str = "auto",
               gravity: float = 9.81, energy_fraction: float = 0.01,
               healy_raw: bool = False) -> ReflectionResult: ...

class Extremum:
    t: float
    x: float
    maximum: bool

class FitParameter:
    value: float
    ci95: float

class DampedSineFit:
    t0: float
    amplitude: FitParameter
    decay_rate: FitParameter
    omega_d: FitParameter
    phase: FitParameter
    offset: FitParameter
    damped_period: FitParameter
    damping_ratio: FitParameter
    natural_period: FitParameter
    rms_residual: float
    iterations: int
    converged: bool

class DecayResult:
    equilibrium: float
    extrema: list[Extremum]
    crossings: list[float]
    period_peaks: float
    period_crossings: float
    period_fit: float
    damped_period: float
    log_decrement: float
    damping_ratio_logdec: float
    damping_ratio: float
    natural_period: float
    fit: DampedSineFit
    total_mass: float | None
    critical_damping: float | None
    damping_coefficient: float | None
    stiffness: float | None
    warnings: list[str]

def decay(t: _A, x: _A, *, mass: float | None = None,
          added_mass: float | None = None) -> DecayResult: ...
def sphere_release_decay(sphere: FloatingSphere, release: float, times: _A, *,
                         mass: float | None = None, added_mass: float | None = None
                         ) -> tuple[np.ndarray, np.ndarray, DecayResult]: ...

class Spectrum:
    @property
    def frequency(self) -> np.ndarray: ...
    @property
    def density(self) -> np.ndarray: ...
    df: float
    dt: float
    method: str
    @property
    def window(self) -> str: ...
    segments: int
    resampled: bool
    warnings: list[str]
    def parameters(self, fmin: float = 0.0, fmax: float = ...) -> dict[str, float]: ...

def periodogram(t: _A, x: _A, window: str = "rectangular") -> Spectrum: ...
def welch(t: _A, x: _A, segment_length: int = 0, window: str = "hann",
          overlap: float = 0.5) -> Spectrum: ...

class WaveStatistics:
    @property
    def crossing(self) -> str: ...
    level: float
    @property
    def start_times(self) -> np.ndarray: ...
    @property
    def heights(self) -> np.ndarray: ...
    @property
    def periods(self) -> np.ndarray: ...
    count: int
    mean_height: float
    h_rms: float
    h13: float
    hmax: float
    tz: float
    t13: float
    warnings: list[str]

def zero_crossing(t: _A, x: _A, crossing: str = "up") -> WaveStatistics: ...
def harmonic_fit(t: _A, x: _A, frequency: float, orders: int = 3) -> dict[str, Any]: ...

class ComparisonMetrics:
    t0: float
    t1: float
    samples: int
    period: float
    lag: float
    amplitude_ratio: float
    phase_error_deg: float
    phase_error_fraction: float
    rmse: float
    nrmse: float
    correlation: float
    skill: float
    drift_rate_reference: float
    drift_rate_model: float
    resampled: bool
    warnings: list[str]

def compare(t_ref: _A, x_ref: _A, t_model: _A, x_model: _A, *, t0: float | None = None,
            t1: float | None = None, period: float | None = None,
            max_lag: float | None = None) -> ComparisonMetrics: ...
