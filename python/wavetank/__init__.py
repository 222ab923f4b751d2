"""wavetank: wave theory, an SPH wave flume, analysis and campaigns for wave-flume laboratories.

Submodules (numpy arrays in and out, SI units throughout):

- ``wavetank.theory``: dispersion, Airy, Stokes 2nd order, stream function, Biesel, Madsen,
  regime, spectra (JONSWAP, Pierson-Moskowitz), the floating sphere.
- ``wavetank.analysis``: series readers (ours, DualSPHysics, wavemaker .dat), reflection,
  decay, spectra, wave statistics, comparison metrics.
- ``wavetank.solver``: DualSPHysics/GenCase XML cases and SPH runs (CPU, CUDA where built).
- ``wavetank.pipeline``: campaigns (theory + SPH + video + gauges -> one report).
- ``wavetank.tracking``: video tracking, when the build has OpenCV.

Errors are ``wavetank.Error`` subclasses carrying the command line's message.
"""

from wavetank._errors import Error, InputError, RunError, RunInterrupted, SimulationError
from wavetank import _core

__version__ = _core.__version__
have_cuda: bool = _core.have_cuda
have_tracking: bool = _core.have_tracking

from wavetank import analysis, pipeline, solver, theory  # noqa: E402

if have_tracking:
    from wavetank import tracking  # noqa: E402,F401

__all__ = [
    "Error",
    "InputError",
    "RunError",
    "RunInterrupted",
    "SimulationError",
    "analysis",
    "have_cuda",
    "have_tracking",
    "pipeline",
    "solver",
    "theory",
]
