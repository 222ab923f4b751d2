"""Series analysis (the C++ library analysis): readers of our CSV series, DualSPHysics outputs
(MeasureTool, Gauges*, FloatingInfo, ChronoExchange, MoorDynPlus) and the wavemaker .dat to
:class:`TimeSeries` (numpy views of the channels; ``to_dataframe`` with pandas), and the
methods: reflection, decay, spectra, zero crossings, harmonics, comparison."""

from wavetank._core.analysis import *  # noqa: F401,F403
from wavetank._core.analysis import TimeSeries

import numpy as _np


def _column_name(channel):
    return channel.name + (" [" + channel.unit + "]" if channel.unit else "")


def _to_dict(self):
    """``{"t [s]": time, "NAME [unit]": values, ...}`` of numpy arrays (no copies)."""
    d = {"t [s]": self.time}
    for c in self.channels:
        d[_column_name(c)] = c.values
    return d


def _to_dataframe(self):
    """A pandas DataFrame indexed by ``t [s]``, one column ``NAME [unit]`` per channel.
    Needs pandas (Debian: python3-pandas); the rest of wavetank does not."""
    try:
        import pandas as pd
    except ImportError as e:  # pandas is optional
        raise ImportError("TimeSeries.to_dataframe needs pandas (Debian: python3-pandas); "
                          "to_dict() gives the same columns as numpy arrays") from e
    data = {_column_name(c): _np.asarray(c.values) for c in self.channels}
    return pd.DataFrame(data, index=pd.Index(_np.asarray(self.time), name="t [s]"))


def _getitem(self, spec):
    """``series["eta"]`` or ``series[0]``: the channel's values (numpy view)."""
    return self.channel(str(spec)).values


TimeSeries.to_dict = _to_dict
TimeSeries.to_dataframe = _to_dataframe
TimeSeries.__getitem__ = _getitem
