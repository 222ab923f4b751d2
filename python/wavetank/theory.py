"""Wave theory (the C++ library wavetheory): pure functions, numpy-vectorised over x [m],
z [m] (up from still water), t [s] and the other scalar arguments. Sources are cited in each
docstring and in docs/wavetheory.md."""

from wavetank._core.theory import *  # noqa: F401,F403
from wavetank._core.theory import (  # noqa: F401
    GRAVITY,
    MADSEN_LIMIT,
    RHO_WATER,
)
