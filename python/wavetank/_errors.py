"""The exceptions of wavetank: every C++ error reaches Python as one of these, its message the
one the command line prints after ``wavetank: error:`` (file, line, column, element or option,
what was expected)."""


class Error(Exception):
    """Base of every error raised by wavetank's libraries."""


class InputError(Error, ValueError):
    """Bad input: a malformed file (its name, line and column in the message), an element or
    parameter that is not supported, a value out of range (C++ std::invalid_argument,
    std::domain_error, std::out_of_range)."""


class RunError(Error, RuntimeError):
    """A failure while working: I/O, a method that did not converge (C++ std::runtime_error)."""


class SimulationError(RunError):
    """An SPH run stopped on a numerical fault (NaN, too many excluded particles, collapsed
    time step); the outputs and, unless the state went non-finite, a checkpoint are written."""


class RunInterrupted(RunError):
    """An SPH run stopped on request (``stop``) with its checkpoint and outputs written;
    ``wavetank.solver.run(..., resume=True)`` continues it. ``signal`` is the signal number
    (2 for SIGINT) the stop was requested with."""

    signal: int = 0
