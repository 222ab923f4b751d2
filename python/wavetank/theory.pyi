# Type stubs of wavetank.theory (the C++ wavetheory library). ArrayLike arguments broadcast
# against each other (numpy-vectorised); a call on scalars returns a float.
from typing import overload

import numpy as np
import numpy.typing as npt

_F = float | np.ndarray
_A = npt.ArrayLike

GRAVITY: float
RHO_WATER: float
MADSEN_LIMIT: float

class LinearWave:
    period: float  # [s]
    depth: float  # [m]
    omega: float  # [rad/s]
    k: float  # [rad/m]
    wavelength: float  # [m]
    kd: float  # [-]
    celerity: float  # [m/s]
    group_celerity: float  # [m/s]

def wavenumber(period: _A, depth: _A, gravity: _A = ...) -> _F: ...
def linear_wave(period: float, depth: float, gravity: float = ...) -> LinearWave: ...
def deep_water_wavelength(period: _A, gravity: _A = ...) -> _F: ...

class Airy:
    wave: LinearWave
    height: float  # [m]
    def eta(self, x: _A, t: _A) -> _F: ...
    def u(self, x: _A, z: _A, t: _A) -> _F: ...
    def w(self, x: _A, z: _A, t: _A) -> _F: ...
    def dynamic_pressure(self, x: _A, z: _A, t: _A, rho: _A = ..., gravity: _A = ...) -> _F: ...

def airy(height: float, period: float, depth: float, gravity: float = ...) -> Airy: ...

class Stokes2:
    wave: LinearWave
    height: float  # [m]
    second_amp: float  # [m]
    def eta(self, x: _A, t: _A) -> _F: ...
    def u(self, x: _A, z: _A, t: _A) -> _F: ...
    def w(self, x: _A, z: _A, t: _A) -> _F: ...
    def crest(self) -> float: ...
    def trough(self) -> float: ...
    def stokes_drift(self, z: _A) -> _F: ...
    def return_current(self, gravity: float = ...) -> float: ...

def stokes2(height: float, period: float, depth: float, gravity: float = ...) -> Stokes2: ...

class StreamFunctionWave:
    height: float
    depth: float
    gravity: float
    period: float
    wavelength: float
    k: float
    celerity: float
    mean_speed: float
    eulerian_current: float
    mass_transport_velocity: float
    volume_flux: float
    bernoulli: float
    crest: float
    trough: float
    modes: int
    iterations: int
    residual: float
    @property
    def B(self) -> np.ndarray: ...
    @property
    def E(self) -> np.ndarray: ...
    warnings: list[str]
    def eta(self, x: _A, t: _A) -> _F: ...
    def u(self, x: _A, z: _A, t: _A) -> _F: ...
    def w(self, x: _A, z: _A, t: _A) -> _F: ...

def stream_function(height: float, period: float, depth: float, *, modes: int = 16,
                    height_steps: int = 0, criterion: str = "eulerian", current: float = 0.0,
                    gravity: float = ...) -> StreamFunctionWave: ...
def stream_function_length(height: float, wavelength: float, depth: float, *, modes: int = 16,
                           height_steps: int = 0, criterion: str = "eulerian",
                           current: float = 0.0, gravity: float = ...) -> StreamFunctionWave: ...
def highest_wave_height_ratio(length_over_depth: _A) -> _F: ...

def biesel_piston(kd: _A) -> _F: ...
def biesel_flap(kd: _A) -> _F: ...
def biesel_ratio(paddle: str, kd: _A) -> _F: ...

class MadsenPiston:
    stroke: float  # [m]
    height: float  # [m]
    period: float  # [s]
    depth: float  # [m]
    omega: float
    k: float
    biesel: float
    second_amp: float  # [m]
    phase: float  # [rad]
    ramp_periods: float
    second_order: bool
    validity: float
    valid: bool
    def displacement(self, t: _A) -> _F: ...
    def velocity(self, t: _A) -> _F: ...
    def ramp(self, t: _A) -> _F: ...

def madsen_from_height(height: float, period: float, depth: float, phase: float = 0.0,
                       ramp_periods: float = 0.0, second_order: bool = True,
                       gravity: float = ...) -> MadsenPiston: ...
def madsen_from_stroke(stroke: float, period: float, depth: float, phase: float = 0.0,
                       ramp_periods: float = 0.0, second_order: bool = True,
                       gravity: float = ...) -> MadsenPiston: ...

class Regime:
    ursell: float
    relative_depth: float
    depth_regime: str
    mccowan_limit_height: float
    miche_limit_height: float
    breaking_limit_height: float
    breaking: bool
    recommended_theory: str
    warnings: list[str]

def regime(height: float, period: float, depth: float, gravity: float = ...) -> Regime: ...
def le_mehaute_boundaries(depth_param: float) -> dict[str, float]: ...

class Spectrum:
    @property
    def kind(self) -> str: ...
    hm0: float
    tp: float
    gamma: float
    sigma_a: float
    sigma_b: float
    alpha: float
    def density(self, f: _A) -> _F: ...
    def peak_frequency(self) -> float: ...
    def moment(self, n: int, f_min: float = 0.0, f_max: float = ...) -> float: ...
    def tm01(self) -> float: ...
    def tm02(self) -> float: ...

def pierson_moskowitz(hm0: float, tp: float) -> Spectrum: ...
def jonswap(hm0: float, tp: float, gamma: float = 3.3, sigma_a: float = 0.07,
            sigma_b: float = 0.09) -> Spectrum: ...
def irregular_piston_signal(spectrum: Spectrum, *, depth: float, duration: float, dt: float,
                            seed: int = 1, random_amplitudes: bool = False,
                            f_min_ratio: float = 0.5, f_max_ratio: float = 4.0,
                            x_target: float = 0.0, gravity: float = ...) -> dict: ...

def spherical_cap_volume(radius: _A, s: _A) -> _F: ...
def sphere_draft(radius: _A, mass: _A, rho: _A = ...) -> _F: ...
def hulme_hemisphere_heave(kr: _A) -> tuple[np.ndarray, np.ndarray]: ...

class FloatingSphere:
    radius: float
    mass: float
    rho: float
    gravity: float
    draft: float
    submerged_volume: float
    waterplane_area: float
    stiffness: float
    added_mass_low_freq: float
    added_mass_high_freq: float
    natural_frequency: float
    natural_period: float
    kr: float
    added_mass: float
    radiation_damping: float
    damping_ratio: float
    damped_frequency: float
    damped_period: float
    warnings: list[str]
    def release_heave(self, release: float, t_end: float, dt: float,
                      with_damping: bool = True) -> tuple[np.ndarray, np.ndarray]: ...

def floating_sphere(radius: float, mass: float, rho: float = ...,
                    gravity: float = ...) -> FloatingSphere: ...
