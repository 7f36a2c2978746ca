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
    assert abs(f / expected - 1.0) < 0.005


def test_thickness_start_value_scales_frequency(fmu_path):
    # Areal density is fixed and D = E h^3 / 12(1 - nu^2): omega ∝ sqrt(D) ∝ h^(3/2).
    fine = {"max_internal_step": 0.001}
    f1 = dominant_frequency(*_tip(pulse_response(fmu_path, 6.0, 0.002, fine)))
    f2 = dominant_frequency(*_tip(pulse_response(
        fmu_path, 6.0, 0.002, dict(fine, thickness=2 * PAPER["thickness"]))))
    print(f"thickness x2: {f1:.4f} -> {f2:.4f} rad/s, ratio {f2 / f1:.5f} (2^1.5 = {2 ** 1.5:.5f})")
    assert abs((f2 / f1) / 2 ** 1.5 - 1.0) < 0.005


def _tip(res):
    return res["time"], res["tip_u3"]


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


def test_two_instances_in_one_process(slave, vr):
    a, b = slave("a"), slave("b")
    initialize(a, vr)
    initialize(b, vr, thickness=2 * PAPER["thickness"])
    ra, rb = [], []
    for k in range(100):  # interleaved
        ra.append(_run(a, vr, k * 0.01, 1)[0])
        rb.append(_run(b, vr, k * 0.01, 1)[0])
    c = slave("c")
    initialize(c, vr)
    alone = _run(c, vr, 0.0, 100)
    assert np.array_equal(np.array(ra), alone)
    # The thicker plate is stiffer (8x D): it deflects clearly less under the same motion.
    assert np.max(np.abs(np.array(rb)[:, 0])) < 0.5 * np.max(np.abs(alone[:, 0]))


@pytest.mark.parametrize("params", [{"poisson_ratio": 0.7}, {"thickness": 0.0},
                                    {"n_elements_width": 3}], ids=lambda p: str(p))
def test_bad_parameter_raises_fmi_error(slave, vr, params):
    s = slave()
    with pytest.raises(FMICallException):
        initialize(s, vr, **params)
        _run(s, vr, 0.0, 1)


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
NON_DEFAULT = {"thickness": 0.003, "n_elements_length": 8, "n_elements_width": 4}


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


def test_warnings_reach_a_simulate_fmu_user_with_logging_off(fmu_path):
    """A returned fmi2Warning has called the logger (FMI 2.0 §2.1.3), also with fmpy's default
    debug_logging=False; events are not logged then."""
    messages = []

    def logger(env, name, status, category, message):
        messages.append((status, category.decode(), message.decode()))

    stop, h = 6.0, 0.01
    with pytest.raises(FMICallException):
        simulate_fmu(fmu_path, stop_time=stop, output_interval=h,
                     input=spinup_signals(20.0, 5.0, stop, h),
                     start_values={"dynamic_stiffening": False}, output=["tip_u3"],
                     logger=logger)
    warnings = [m for s, c, m in messages if (s, c) == (1, "logStatusWarning")]
    assert any("the traditional model (dynamic_stiffening = false) is unstable there" in m
               for m in warnings), messages
    errors = [m for s, c, m in messages if (s, c) == (3, "logStatusError")]
    assert any(m.startswith("fmi2DoStep: solution diverged") for m in errors), messages
    assert all(s in (1, 3) for s, _, _ in messages), messages


def test_process_survives_bad_inputs(fmu_path):
    res = simulate_fmu(fmu_path, stop_time=0.1, output_interval=0.01,
                       input=spinup_signals(10.0, 5.0, 0.1, 0.01), output=["tip_u3"])
    assert np.all(np.isfinite(res["tip_u3"]))


def test_closed_forms_are_consistent():
    # The independent reference itself: lambda = 3.4392 gives 12.57 rad/s (SPEC §4).
    assert abs(first_frequency() - 12.57) < 0.01
    assert math.isclose(2 ** 1.5, 2.8284271, rel_tol=1e-7)
