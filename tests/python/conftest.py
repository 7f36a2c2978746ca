"""Shared fixtures of the fmpy suite: the packaged FMU (target/fmu/FlexPlate.fmu) and helpers."""

import math
import os
import shutil
import subprocess

import numpy as np
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TARGET = os.environ.get("CARGO_TARGET_DIR") or os.path.join(ROOT, "target")
FMU = os.path.join(TARGET, "fmu", "FlexPlate.fmu")
FMU3 = os.path.join(TARGET, "fmu", "FlexPlate-fmi3.fmu")
SPACECRAFT_FMU = os.path.join(TARGET, "fmu", "FlexSpacecraft.fmu")
SPACECRAFT_FMU3 = os.path.join(TARGET, "fmu", "FlexSpacecraft-fmi3.fmu")

# The paper plate's parameters (Jiang & Li), for closed forms that do not go through the FMU.
PAPER = dict(length=1.0, width=0.5, thickness=0.0025, youngs_modulus=7.0e10,
             poisson_ratio=0.3, areal_density=7.5)
# The converged Kirchhoff plate (docs/VERIFICATION.md), lambda = omega L^2 sqrt(rho/D).
LAMBDA_1 = 3.4392


def first_frequency(p=PAPER):
    d = p["youngs_modulus"] * p["thickness"] ** 3 / (12.0 * (1.0 - p["poisson_ratio"] ** 2))
    return LAMBDA_1 / p["length"] ** 2 * math.sqrt(d / p["areal_density"])


@pytest.fixture(scope="session")
def fmu_path():
    if not os.path.isfile(FMU):
        pytest.fail(f"{FMU} is missing: build it first with packaging/build_fmu.sh "
                    "(scripts/test.sh does)", pytrace=False)
    return FMU


@pytest.fixture(scope="session")
def fmu3_path():
    if not os.path.isfile(FMU3):
        pytest.fail(f"{FMU3} is missing: build it first with packaging/build_fmu.sh",
                    pytrace=False)
    return FMU3


def _built(path):
    if not os.path.isfile(path):
        pytest.fail(f"{path} is missing: build it first with packaging/build_fmu.sh",
                    pytrace=False)
    return path


@pytest.fixture(scope="session")
def spacecraft_fmu_path():
    return _built(SPACECRAFT_FMU)


@pytest.fixture(scope="session")
def spacecraft_fmu3_path():
    return _built(SPACECRAFT_FMU3)


@pytest.fixture(scope="session")
def md(fmu_path):
    from fmpy import read_model_description
    return read_model_description(fmu_path)


@pytest.fixture(scope="session")
def unzipdir(fmu_path):
    from fmpy import extract
    d = extract(fmu_path)
    yield d
    shutil.rmtree(d, ignore_errors=True)


@pytest.fixture
def slave(md, unzipdir):
    """Factory of instantiated FMU2Slave objects; all are freed at the end of the test."""
    from fmpy.fmi2 import FMU2Slave
    made = []

    def make(name="plate"):
        s = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        s.instantiate()
        made.append(s)
        return s

    yield make
    for s in made:
        try:
            s.freeInstance()
        except Exception:
            pass


@pytest.fixture(scope="session")
def vr(md):
    return {v.name: v.valueReference for v in md.modelVariables}


def inputs(t, **signals):
    """Structured input array with every FMU input (zero unless given) at times t."""
    names = [f"{q}_{i}" for q in ("omega", "domega", "accel") for i in (1, 2, 3)]
    a = np.zeros(len(t), dtype=[("time", np.float64)] + [(n, np.float64) for n in names])
    a["time"] = t
    for k, v in signals.items():
        a[k] = v
    return a


def pulse_response(fmu, stop_time=10.0, interval=0.005, start_values=None):
    """Free vibration of the plate at rest after a 0.05 s pulse of domega_2 = 1 rad/s^2."""
    from fmpy import simulate_fmu
    t = np.arange(int(round(stop_time / interval)) + 1) * interval
    sig = inputs(t, domega_2=np.where(t < 0.05 - 1e-12, 1.0, 0.0))
    return simulate_fmu(fmu, stop_time=stop_time, output_interval=interval, input=sig,
                        start_values=start_values or {}, output=["tip_u3"])


def dominant_frequency(t, u, t_from=0.2):
    """Frequency [rad/s] from the mean period between upward zero crossings (linear interp.)."""
    m = t >= t_from
    t, u = t[m], u[m] - np.mean(u[m])
    i = np.nonzero((u[:-1] < 0.0) & (u[1:] >= 0.0))[0]
    tc = t[i] - u[i] * (t[i + 1] - t[i]) / (u[i + 1] - u[i])
    assert len(tc) >= 5, "too few oscillations to measure a frequency"
    return 2.0 * math.pi * (len(tc) - 1) / (tc[-1] - tc[0])


def cargo_bin(name, *args):
    """Runs a Rust binary of the crate (release) and returns (exit code, stdout, stderr)."""
    p = subprocess.run(["cargo", "run", "--quiet", "--release", "--bin", name, "--", *args],
                       cwd=ROOT, capture_output=True, text=True, timeout=900)
    return p.returncode, p.stdout, p.stderr


def paper_spin_up(t, omega=20.0, period=5.0):
    """The paper's spin-up about a2 at times t: omega_2 = (Ω/T)(t - (T/2π) sin(2πt/T)) up to T,
    Ω after, and its derivative domega_2. Returns (omega_2, domega_2)."""
    t = np.asarray(t, dtype=float)
    a = 2.0 * np.pi * t / period
    w = np.where(t <= period, omega / period * (t - period / (2.0 * np.pi) * np.sin(a)), omega)
    dw = np.where(t <= period, omega / period * (1.0 - np.cos(a)), 0.0)
    return w, dw


def initialize(s, vr, **params):
    """An instantiated (or reset) FMU2Slave through initialization at t = 0 with the given
    parameters; bool -> setBoolean, int -> setInteger, float -> setReal."""
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    for k, v in params.items():
        if isinstance(v, bool):
            s.setBoolean([vr[k]], [v])
        elif isinstance(v, int):
            s.setInteger([vr[k]], [v])
        else:
            s.setReal([vr[k]], [v])
    s.exitInitializationMode()


_KEEP_ALIVE = []  # ctypes callbacks registered with fmpy's process-wide logger proxy


@pytest.fixture(autouse=True)
def fmpy_default_logger_afterwards():
    """fmpy's native proxy that formats messages keeps ONE process-wide Python logger (the
    last one passed to simulate_fmu(logger=...) or addLoggerProxy), and every instance's
    messages go to it, also those of instances with fmpy's default callbacks. Once the run that
    registered a logger has returned, that ctypes thunk is freed, and the next message any FMU
    logs (warnings are always logged) segfaults the process. So fmpy's own printer is
    registered again after every test."""
    yield
    from ctypes import byref
    from fmpy.fmi2 import fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, printLogMessage
    from fmpy.logging import addLoggerProxy
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(printLogMessage)
    addLoggerProxy(byref(callbacks))
    _KEEP_ALIVE.append(callbacks)
