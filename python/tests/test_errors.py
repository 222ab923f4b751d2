"""C++ exceptions reach Python as wavetank.Error subclasses with the command line's message;
pybind11's own errors (a wrong argument type) stay Python's."""

import numpy as np
import pytest

import wavetank
from wavetank import analysis, theory
from conftest import TEST_DATA, cli


def test_the_hierarchy():
    assert issubclass(wavetank.InputError, wavetank.Error)
    assert issubclass(wavetank.InputError, ValueError)
    assert issubclass(wavetank.RunError, RuntimeError)
    assert issubclass(wavetank.SimulationError, wavetank.RunError)
    assert issubclass(wavetank.RunInterrupted, wavetank.RunError)
    assert wavetank._core.InputError is wavetank.InputError


def test_domain_errors_are_input_errors_with_the_library_message():
    with pytest.raises(wavetank.InputError, match="period"):
        theory.wavenumber(-1.0, 0.13)
    with pytest.raises(ValueError):  # an InputError is a ValueError
        theory.sphere_draft(0.03, 1.0)  # sinks: heavier than its buoyancy
    with pytest.raises(wavetank.InputError):
        theory.stream_function(0.2, 0.9, 0.13)  # beyond the highest wave
    with pytest.raises(wavetank.InputError, match="criterion"):
        theory.stream_function(0.01, 0.9, 0.13, criterion="lagrangian")


def test_a_vectorised_call_raises_for_the_bad_element():
    with pytest.raises(wavetank.InputError):
        theory.wavenumber(np.array([0.9, 0.0, 1.1]), 0.13)


def test_pybind11_errors_stay_python_errors():
    with pytest.raises(TypeError):
        theory.linear_wave("0.9", 0.13)
    with pytest.raises(TypeError):
        analysis.read_csv(42)


def test_the_message_is_the_command_lines(tmp_path):
    bad = tmp_path / "ragged.csv"
    bad.write_text("t [s],eta [m]\n0,0.1\n0.1\n0.2,0.3\n")
    with pytest.raises(wavetank.Error) as e:
        analysis.read_csv(str(bad))
    assert str(e.value).startswith(str(bad) + ":3:")
    code, _, err = cli("spectrum", bad, "--column", "eta", check=False)
    assert code == 1
    assert err.strip().splitlines()[-1] == "wavetank: error: " + str(e.value)
