"""wavetank.solver on the smallest bundled SPH case (tests/data/solver/case/dambreak_2d.xml,
5501 particles): the case as `wavetank case --json` and GenCase report it; a run stopped from
Python (stop flag, progress callback, Ctrl-C) that resumes to the same outputs, byte for
byte, as `wavetank run` uninterrupted; the GIL released while it steps."""

import os
import signal
import threading
import time

import numpy as np
import pytest

import wavetank
from wavetank import solver
from conftest import TEST_DATA, cli, cli_json

CASE = TEST_DATA / "solver" / "case" / "dambreak_2d.xml"
T_END = 0.03


@pytest.fixture(scope="module")
def case():
    return solver.read_case(str(CASE))


@pytest.fixture(scope="module")
def cli_run(tmp_path_factory):
    """`wavetank run` uninterrupted to T_END: the C++ result the Python runs must give."""
    out = tmp_path_factory.mktemp("cli_run")
    cli("run", CASE, "-o", out, "--tmax", T_END, "--no-snapshots", "--threads", 2)
    return out


def test_case_counts_match_the_cli_and_gencase(case):
    j = cli_json("case", CASE)
    assert len(case) == j["total"] == 5501  # GenCase: np = 5501
    c = case.counts
    assert c["fixed"] == j["fixed"] == 501 and c["fluid"] == j["fluid"] == 5000
    assert case.two_d and case.dp == pytest.approx(0.02)
    k = case.constants
    assert k["h"] == pytest.approx(j["h"], rel=1e-14)
    assert k["h"] == pytest.approx(2.8284271247e-2, rel=1e-10)  # GenCase's h
    assert k["b"] == pytest.approx(1.1099314286e6, rel=1e-9)  # GenCase's B
    assert k["massfluid"] == pytest.approx(0.4, rel=1e-12)
    assert case.estimate_dt()["dt"] == pytest.approx(j["dt"], rel=1e-14)
    assert case.parameters["time_out"] == pytest.approx(j["time_out"])
    assert [m["count"] for m in case.counts_by_mk] == [m["count"] for m in j["per_mk"]]


def test_particles_are_numpy_views_of_the_case(case):
    pos, kind = case.position, case.kind
    assert pos.shape == (5501, 3) and pos.dtype == np.float64 and not pos.flags.writeable
    fluid = pos[kind == 3]
    assert len(fluid) == 5000
    # the fluid box of the case: x in [0, 1], z in [0, 2] (2D: y = 0)
    assert fluid[:, 0].min() >= 0 and fluid[:, 0].max() <= 1
    assert fluid[:, 2].min() >= 0 and fluid[:, 2].max() <= 2
    assert np.all(pos[:, 1] == 0)
    rho = case.density
    assert rho.shape == (5501,) and np.all((rho >= 1000) & (rho < 1010))  # [kg/m^3]
    # hydrostatic start: the fluid is denser at the bottom than at the top
    fr, fz = rho[kind == 3], fluid[:, 2]
    assert fr[fz < 0.1].mean() > fr[fz > 1.9].mean()
    assert case.velocity.shape == (5501, 3)


def read(path):
    with open(path, "rb") as f:
        return f.read()


def assert_same_outputs(a, b):
    for name in ("gauges.csv", "probes.csv"):
        assert read(os.path.join(a, name)) == read(os.path.join(b, name)), name


def test_stopped_run_resumes_to_the_uninterrupted_result(case, cli_run, tmp_path):
    out = str(tmp_path / "split")
    seen = []

    def progress(p):
        seen.append(p["t"])
        return p["t"] < T_END / 2  # False: stop

    with pytest.raises(wavetank.RunInterrupted) as e:
        solver.run(case, out, t_max=T_END, snapshots=False, progress=progress,
                   progress_seconds=0, poll_seconds=1e-4)
    assert "checkpoint written" in str(e.value) and e.value.signal == signal.SIGINT
    status = solver.read_status(out)
    assert status["status"] == "interrupted" and status["t"] < T_END
    assert seen and all(b >= a for a, b in zip(seen, seen[1:]))
    r = solver.run(case, out, t_max=T_END, snapshots=False, resume=True)
    assert r["t_end"] >= T_END
    assert_same_outputs(out, cli_run)
    o = solver.read_outputs(out)
    assert o["status"]["status"] == "completed"
    assert o["gauges"].time[-1] == pytest.approx(r["t_end"])


def test_stop_flag_and_ctrl_c_stop_with_a_checkpoint(case, cli_run, tmp_path):
    ev = threading.Event()
    ev.set()
    with pytest.raises(wavetank.RunInterrupted):
        solver.run(case, str(tmp_path / "flag"), t_max=T_END, snapshots=False, stop=ev,
                   poll_seconds=1e-4)
    assert os.path.exists(tmp_path / "flag" / "checkpoint.bin")
    # Ctrl-C: SIGINT from another thread while the run steps without the GIL; Python's
    # handler runs at the next poll (PyErr_CheckSignals) and the run stops cleanly.
    out = str(tmp_path / "sigint")
    stepping = os.path.join(out, "run_status.json")  # written as the time loop starts

    def interrupt():
        for _ in range(3000):
            if os.path.exists(stepping):
                break
            time.sleep(0.01)
        time.sleep(0.05)
        os.kill(os.getpid(), signal.SIGINT)

    th = threading.Thread(target=interrupt)
    th.start()
    try:
        with pytest.raises(KeyboardInterrupt, match="checkpoint written"):
            solver.run(case, out, t_max=T_END, snapshots=False)
    finally:
        th.join()
    assert solver.read_status(out)["status"] == "interrupted"
    solver.run(case, out, t_max=T_END, snapshots=False, resume=True)
    assert_same_outputs(out, cli_run)


def test_the_gil_is_released_while_the_run_steps(case, tmp_path):
    ticks = []
    running = threading.Event()
    done = threading.Event()

    def counter():
        while not done.is_set():
            if running.is_set():
                ticks.append(time.perf_counter())
            time.sleep(0.001)

    th = threading.Thread(target=counter)
    th.start()
    running.set()
    t0 = time.perf_counter()
    # no callback during the run (poll every 60 s): only a released GIL lets `counter` run
    solver.run(case, str(tmp_path / "gil"), t_max=0.01, snapshots=False, poll_seconds=60)
    t1 = time.perf_counter()
    done.set()
    th.join()
    inside = [t for t in ticks if t0 < t < t1]
    assert t1 - t0 > 0.2
    # Holding the GIL, the run would let `counter` tick at most once or twice (around the
    # call); released, it ticks every millisecond or so even on a loaded machine.
    assert len(inside) >= 20, len(inside)


def test_cuda_device_runs_or_says_why_not(case, cli_run, tmp_path):
    out = str(tmp_path / "cuda")
    try:
        r = solver.run(case, out, t_max=T_END, device="cuda", snapshots=False)
    except wavetank.RunError as e:
        # A build without CUDA, or one with it on a machine without a usable device: the
        # backend's own message, as `wavetank run --device cuda` prints it.
        assert str(e).startswith("CUDA backend: ")
        code, _, err = cli("run", CASE, "-o", tmp_path / "cli", "--tmax", T_END, "--device",
                           "cuda", "--no-snapshots", check=False)
        # The command checks --device itself first (a usage error, exit 2, its own words);
        # both say the same thing.
        assert code != 0 and "CUDA" in err
        if not wavetank.have_cuda:
            assert "no CUDA backend" in str(e) and "no CUDA backend" in err
        return
    assert wavetank.have_cuda and r["t_end"] >= T_END
    # The GPU's gauge series against the CPU's (float interactions: not bitwise)
    gpu = solver.read_outputs(out)["gauges"]
    cpu = solver.read_outputs(cli_run)["gauges"]
    np.testing.assert_allclose(gpu.time, cpu.time, atol=1e-4)
    np.testing.assert_allclose(gpu.channels[0].values, cpu.channels[0].values, atol=2e-3)


def test_bad_device_and_bad_case_are_errors_with_the_cli_message(case, tmp_path):
    with pytest.raises(wavetank.InputError, match="device"):
        solver.run(case, str(tmp_path / "x"), device="tpu")
    bad = tmp_path / "bad.xml"
    bad.write_text(CASE.read_text().replace('<rhop0 value="1000" />', '<rhop0 valu="1000" />'))
    with pytest.raises(wavetank.Error) as e:
        solver.read_case(str(bad))
    code, _, err = cli("case", bad, check=False)
    assert code == 1 and err.strip().splitlines()[-1] == "wavetank: error: " + str(e.value)
    assert "bad.xml:10:7: <rhop0>" in str(e.value)
