"""The packaged FMU through fmpy: validation, agreement with the Rust core, physics, FMI features
and refusal of bad input. Every check compares against a number computed independently."""

import io
import math

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from conftest import (PAPER, cargo_bin, dominant_frequency, first_frequency, initialize, inputs,
                      pulse_response)


def spinup_signals(omega, period, stop, h):
    t = np.arange(int(round(stop / h)) + 1) * h
    a = 2 * np.pi * t / period
    w = np.where(t <= period, omega / period * (t - period / (2 * np.pi) * np.sin(a)), omega)
    dw = np.where(t <= period, omega / period * (1 - np.cos(a)), 0.0)
    return inputs(t, omega_2=w, domega_2=dw)


def test_validate_fmu_finds_no_problems(fmu_path):
    assert validate_fmu(fmu_path) == []


@pytest.mark.parametrize("omega", [10.0, 20.0])
def test_paper_spinup_matches_rust_core(fmu_path, omega):
    stop, h = 6.0, 0.01
    res = simulate_fmu(fmu_path, stop_time=stop, output_interval=h,
                       input=spinup_signals(omega, 5.0, stop, h), output=["tip_u3"])
    code, out, err = cargo_bin("spinup", "--omega", str(omega), "--period", "5",
                               "--stop-time", str(stop), "--step", str(h))
    assert code == 0, err
    ref = np.loadtxt(io.StringIO(out), delimiter=",", skiprows=1)
    assert len(ref) == len(res)
    np.testing.assert_allclose(res["time"], ref[:, 0], atol=1e-9)
    peak_fmu, peak_core = np.max(res["tip_u3"]), np.max(ref[:, 1])
    assert peak_fmu > 0.0
    assert abs(peak_fmu - peak_core) <= 1e-6 * abs(peak_core)
    assert np.max(np.abs(res["tip_u3"] - ref[:, 1])) <= 1e-6 * abs(peak_core)


def test_pulse_free_vibration_first_frequency(fmu_path):
    res = pulse_response(fmu_path)
    f = dominant_frequency(res["time"], res["tip_u3"])
    expected = first_frequency()  # 12.57 rad/s from lambda = 3.4392
    print(f"pulse test: first frequency {f:.4f} rad/s, closed form {expected:.4f} rad/s")
    # Measured 12.5652 against 12.5682 (-2.4e-4: the 8×4 mesh's +1.5e-4 and the zero-crossing
    # estimate over 10 s at 5 ms); bound 1e-3 (4× margin; it was 5e-3).
    assert abs(f / expected - 1.0) < 1e-3


def test_thickness_start_value_scales_frequency(fmu_path):
    # Areal density is fixed and D = E h^3 / 12(1 - nu^2): omega ∝ sqrt(D) ∝ h^(3/2).
    fine = {"max_internal_step": 0.001}
    f1 = dominant_frequency(*_tip(pulse_response(fmu_path, 6.0, 0.002, fine)))
    f2 = dominant_frequency(*_tip(pulse_response(
        fmu_path, 6.0, 0.002, dict(fine, thickness=2 * PAPER["thickness"]))))
    print(f"thickness x2: {f1:.4f} -> {f2:.4f} rad/s, ratio {f2 / f1:.5f} (2^1.5 = {2 ** 1.5:.5f})")
    # The start value reaches the FMU; the ratio is exact for the discrete model (the test
    # below), so what is left is the zero-crossing estimate: measured -5.4e-4, bound 1.5e-3
    # (2.8× margin; it was 5e-3).
    assert abs((f2 / f1) / 2 ** 1.5 - 1.0) < 1.5e-3


def _tip(res):
    return res["time"], res["tip_u3"]


def test_thickness_scales_the_discrete_bending_frequencies_exactly(tmp_path):
    """The exact form of the check above, on the discrete model: at rest the bending block
    (K ∝ D ∝ h³, mass fixed by the areal density) is uncoupled from the membrane (∝ h), so
    every bending eigenvalue of K x = ω² M x scales by 8 and ω1 by 2^1.5 to round-off. The
    linearize binary's JSON (M and the constant stiffness) at both thicknesses; scipy's
    symmetric-definite solver."""
    import json
    from scipy.linalg import eigh

    def first_frequency_of(thickness):
        path = tmp_path / f"linear-{thickness}.json"
        code, _, err = cargo_bin("linearize", "--thickness", str(thickness), "--out", str(path))
        assert code == 0, err
        with open(path) as f:
            parts = json.load(f)["parts"]
        k, m = np.array(parts["stiffness"]["constant"]), np.array(parts["M"])
        # The largest eigenvalue of m x = μ k x, μ = 1/ω1², is resolved to round-off of
        # itself; ω1² as the smallest of k x = λ m x only to ε λ_max (1e-8 of it here).
        n = len(m)
        return 1.0 / math.sqrt(eigh(m, k, eigvals_only=True, subset_by_index=[n - 1, n - 1])[0])

    h = PAPER["thickness"]
    f1, f2 = first_frequency_of(h), first_frequency_of(2 * h)
    error = (f2 / f1) / 2 ** 1.5 - 1.0
    print(f"linearize: ω1 {f1:.10f} -> {f2:.10f} rad/s, ratio / 2^1.5 - 1 = {error:.1e}")
    # Measured -9.3e-14 (the reviewer: about 1e-10); bound 1e-11.
    assert abs(error) < 1e-11


def test_traditional_model_above_first_frequency_raises_fmi_error(fmu_path):
    stop, h = 6.0, 0.01
    with pytest.raises(FMICallException) as e:
        simulate_fmu(fmu_path, stop_time=stop, output_interval=h,
                     input=spinup_signals(20.0, 5.0, stop, h),
                     start_values={"dynamic_stiffening": False}, output=["tip_u3"])
    assert "fmi2DoStep" in str(e.value)
    # The process survives and the present model runs the same case fine.
    res = simulate_fmu(fmu_path, stop_time=stop, output_interval=h,
                       input=spinup_signals(20.0, 5.0, stop, h), output=["tip_u3"])
    assert np.all(np.isfinite(res["tip_u3"])) and 0 < np.max(res["tip_u3"]) < 0.1


def _run(s, vr, t0, n, h=0.01):
    out = []
    for k in range(n):
        t = t0 + k * h
        s.setReal([vr["omega_2"], vr["domega_2"]], [2.0 * t, 2.0])
        s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        out.append(s.getReal([vr["tip_u3"], vr["root_moment_2"]]))
    return np.array(out)


def test_get_set_fmu_state_replays_bit_identically(slave, vr):
    s = slave()
    initialize(s, vr)
    _run(s, vr, 0.0, 50)
    state = s.getFMUstate()
    first = _run(s, vr, 0.5, 50)
    s.setFMUstate(state)
    again = _run(s, vr, 0.5, 50)
    assert np.array_equal(first, again)
    blob = s.serializeFMUstate(state)
    s.freeFMUstate(state)
    restored = s.deSerializeFMUstate(blob)
    s.setFMUstate(restored)
    assert np.array_equal(first, _run(s, vr, 0.5, 50))
    s.freeFMUstate(restored)


@pytest.mark.parametrize("name, value, valid", [
    ("poisson_ratio", 0.7, "(-1, 0.5)"), ("thickness", 0.0, "(0, inf)"),
    ("n_elements_width", 3, "an even number"), ("damping_ratio", 1.0, "[0, 1)")],
    ids=lambda v: str(v))
def test_bad_parameter_is_refused_at_initialization_naming_it(fmu_path, name, value, valid):
    """The refusal comes from initialization (never a step: fmi_call_logger sees no
    fmi2DoStep) and the logged message names the parameter and its valid range."""
    messages, calls = [], []

    def logger(env, instance, status, category, message):
        messages.append((status, message.decode()))

    with pytest.raises(FMICallException) as e:
        simulate_fmu(fmu_path, stop_time=0.1, output_interval=0.01, start_values={name: value},
                     output=["tip_u3"], logger=logger, fmi_call_logger=calls.append)
    print(f"{name} = {value}: {e.value}; logged {messages}")
    assert not any(c.startswith("fmi2DoStep") for c in calls), calls
    errors = [m for st, m in messages if st == 3]
    assert errors, messages
    assert name in errors[-1] and valid in errors[-1], errors[-1]


def test_nan_input_raises_fmi_error(slave, vr):
    s = slave()
    initialize(s, vr)
    with pytest.raises(FMICallException):
        s.setReal([vr["domega_2"]], [float("nan")])
    # fmi2Error leaves the instance in the error state (FMI 2.0 §4.2.4): no more steps ...
    with pytest.raises(FMICallException):
        _run(s, vr, 0.0, 1)
    # ... until fmi2Reset.
    s.reset()
    initialize(s, vr)
    assert np.all(np.isfinite(_run(s, vr, 0.0, 5)))


SPINUP_OUTPUTS = ["tip_u3", "tip_u3_corner_pos", "root_force_1", "root_moment_2", "strain_energy"]
# Every kind of parameter the state must carry: a material one, the mesh (the state's size) and
# the integrator's (tests/python/test_masters.py ran the same case once more; merged here).
NON_DEFAULT = {"thickness": 0.003, "n_elements_length": 6, "n_elements_width": 2,
               "spectral_radius": 0.5}


@pytest.mark.parametrize("h", [1 / 64, 0.01], ids=["dyadic interval", "interval 0.01"])
def test_simulate_fmu_continues_a_serialized_state_of_other_parameters(fmu_path, slave, h):
    """fmpy's simulate_fmu(fmu_state=blob) instantiates with the default parameters, sets the
    state and steps on: the run saved with non-default parameters must continue as if it had
    not been interrupted. With the dyadic interval 1/64 the restarted run's communication
    points t_save + k h are the uninterrupted run's k' h to the bit, so the same steps with the
    same inputs are taken and the outputs are equal bit for bit. With 0.01 the points differ
    in the last bit (0.5 + 0.01 k is not 0.01 (50 + k) for every k), so do the step sizes and
    the inputs. The effective matrix depends on the step, so the restarted run refines its
    solves (to 1e-6 of each step's change of acceleration) where the uninterrupted one reused
    exact factors: the outputs agree to 1e-11 of their peak (deflections, strain energy) and
    5e-10 (root_force_1, which carries the accelerations), not to the bit; 1e-8 is asserted,
    inside the solver's tolerance and far below any parameter or state mix-up."""
    stop, t_save = 1.0, 0.5
    sig = spinup_signals(10.0, 5.0, stop, h)
    fmu = slave("uninterrupted")
    saved = {}

    def save_at_t_save(time, recorder):
        if math.isclose(time, t_save, rel_tol=0.0, abs_tol=1e-12):
            state = fmu.getFMUstate()
            saved["blob"] = fmu.serializeFMUstate(state)
            fmu.freeFMUstate(state)
        return True

    full = simulate_fmu(fmu_path, stop_time=stop, output_interval=h, input=sig,
                        start_values=NON_DEFAULT, output=SPINUP_OUTPUTS, fmu_instance=fmu,
                        step_finished=save_at_t_save)
    rest = simulate_fmu(fmu_path, start_time=t_save, stop_time=stop, output_interval=h,
                        input=sig, output=SPINUP_OUTPUTS, fmu_state=saved["blob"])
    tail = full[full["time"] >= t_save - 1e-12]
    assert len(rest) == len(tail) == round((stop - t_save) / h) + 1
    assert np.max(np.abs(tail["tip_u3"])) > 1e-4  # the plate is really deflecting
    for name in ["time"] + SPINUP_OUTPUTS:
        if h == 1 / 64:
            assert np.array_equal(rest[name], tail[name]), name
        else:
            np.testing.assert_allclose(rest[name], tail[name], rtol=1e-8,
                                       atol=1e-8 * np.max(np.abs(tail[name])), err_msg=name)


def test_simulate_fmu_state_carries_its_parameters(fmu_path, slave, vr):
    """The instance's parameters read back as the state's after fmi2SetFMUstate."""
    s = slave("saved")
    initialize(s, vr, thickness=0.003, n_elements_length=6, n_elements_width=2)
    _run(s, vr, 0.0, 10)
    state = s.getFMUstate()
    blob = s.serializeFMUstate(state)
    s.freeFMUstate(state)
    fresh = slave("fresh")
    restored = fresh.deSerializeFMUstate(blob)
    fresh.setFMUstate(restored)
    fresh.freeFMUstate(restored)
    assert fresh.getReal([vr["thickness"]]) == [0.003]
    assert fresh.getInteger([vr["n_elements_length"], vr["n_elements_width"]]) == [6, 2]
    assert np.array_equal(_run(fresh, vr, 0.1, 10), _run(s, vr, 0.1, 10))


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), -float("inf")], ids=str)
def test_non_finite_input_mid_run_is_refused_and_the_process_survives(fmu_path, bad):
    """simulate_fmu with omega_2 non-finite from t = 0.05 s: fmi2SetReal returns fmi2Error
    with a message naming omega_2 (no NaN output, no crash), and the same process then runs
    the clean signal to its closed-form-consistent end."""
    stop, h = 0.1, 0.01
    sig = spinup_signals(10.0, 5.0, stop, h)
    sig["omega_2"][sig["time"] >= 0.05 - 1e-12] = bad
    messages = []

    def logger(env, instance, status, category, message):
        messages.append((status, message.decode()))

    with pytest.raises(FMICallException) as e:
        simulate_fmu(fmu_path, stop_time=stop, output_interval=h, input=sig, output=["tip_u3"],
                     logger=logger)
    assert "fmi2SetReal" in str(e.value)
    errors = [m for st, m in messages if st == 3]
    assert errors and "omega_2" in errors[-1], messages
    res = simulate_fmu(fmu_path, stop_time=stop, output_interval=h,
                       input=spinup_signals(10.0, 5.0, stop, h), output=["tip_u3"])
    assert len(res) == 11 and np.all(np.isfinite(res["tip_u3"]))
    assert np.max(res["tip_u3"]) > 0.0  # the tip lags during the spin-up (u3 > 0)
