"""SPH cases and runs (the C++ library solver). ``read_case`` gives a Case whose particles
are numpy views; ``run`` runs it like ``wavetank run`` (Ctrl-C stops it with a checkpoint,
``resume=True`` continues it); ``read_outputs`` reads a run folder back."""

import json
import os

from wavetank._core.solver import Case, read_case, read_case_text, request_stop, run  # noqa: F401
from wavetank import analysis as _analysis

__all__ = ["Case", "read_case", "read_case_text", "request_stop", "run", "read_outputs",
           "read_status"]

_SERIES = ("gauges", "probes", "bodies", "mooring")


def read_status(out):
    """run_status.json of the run folder ``out`` as a dict: ``status`` (running, completed,
    interrupted or failed), ``t`` and ``t_end`` [s], ``steps``, ``reason``."""
    path = os.path.join(os.fspath(out), "run_status.json")
    if not os.path.exists(path):
        raise FileNotFoundError(path + ": not a run folder (no run_status.json)")
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def read_outputs(out):
    """The outputs of a run folder ``out``: a dict with ``status`` (run_status.json as a
    dict) and one :class:`wavetank.analysis.TimeSeries` per series file present (``gauges``,
    ``probes``, ``bodies``, ``mooring``: t [s] and the channels with units). A series of fewer
    than two rows (a run stopped at its first output) raises RunError from the reader;
    :func:`read_status` reads any run folder."""
    out = os.fspath(out)
    result = {"status": read_status(out)}
    for name in _SERIES:
        path = os.path.join(out, name + ".csv")
        # A series without a channel (gauges.csv of a case without gauges) has only a time
        # column: nothing to read as a series.
        if os.path.exists(path) and _has_channels(path):
            result[name] = _analysis.read_csv(path)
    return result


def _has_channels(path):
    with open(path, encoding="utf-8") as f:
        header = f.readline()
    return "," in header.strip()
