"""FlexSpacecraft's FMUs (target/fmu/FlexSpacecraft.fmu, -fmi3.fmu) through fmpy: validated,
simulated with a held torque, and driven step by step with FMU2Slave."""

import shutil

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

# Two 4x2 plates: fast enough for a test, the same model.
SMALL = {"n_elements_length": 4, "n_elements_width": 2}
FEEDTHROUGH = {f"{g}_{i}" for g in ("domega", "accel", "plates_force", "plates_moment")
               for i in (1, 2, 3)}


@pytest.mark.parametrize("which", ["spacecraft_fmu_path", "spacecraft_fmu3_path"])
def test_fmpy_validates_both_fmus(which, request):
    path = request.getfixturevalue(which)
    assert validate_fmu(path) == []
    md = read_model_description(path, validate=True)
    assert md.modelName == "FlexSpacecraft"
    assert md.coSimulation.modelIdentifier == "FlexSpacecraft"
    names = {v.name for v in md.modelVariables}
    for name in ("torque_3", "force_1", "hub_inertia_12", "n_plates", "omega_start_2",
                 "length", "spectral_radius", "attitude_q0", "tip_u3_4", "total_energy"):
        assert name in names, name
    # Exactly the feedthrough outputs depend on the inputs.
    inputs = {v for v in md.modelVariables if v.causality == "input"}
    for out in md.outputs:
        depends = set(out.dependencies or [])
        assert (depends == inputs) == (out.variable.name in FEEDTHROUGH), out.variable.name
        assert depends <= inputs


def test_a_held_torque_spins_the_hub_up_and_its_impulse_is_the_angular_momentum(
        spacecraft_fmu_path):
    t = np.array([0.0, 1.0])
    u = np.array([(0.0, 2.0), (1.0, 2.0)], dtype=[("time", float), ("torque_3", float)])
    r = simulate_fmu(spacecraft_fmu_path, stop_time=1.0, output_interval=0.01, input=u,
                     start_values=SMALL,
                     output=["omega_3", "angular_momentum_3", "attitude_q0", "attitude_q3",
                             "domega_3", "total_energy", "tip_u3_1"])
    assert r["time"][0] == 0.0 and abs(r["time"][-1] - t[-1]) < 1e-9
    # The whole system's angular momentum is the torque's impulse.
    assert np.allclose(r["angular_momentum_3"], 2.0 * r["time"], rtol=0, atol=1e-9)
    assert np.all(np.diff(r["omega_3"]) > 0)
    assert r["domega_3"][0] > 0  # feedthrough: the torque reaches the acceleration at once
    q = np.stack([r["attitude_q0"], r["attitude_q3"]])
    assert np.allclose(np.hypot(*q), 1.0, atol=1e-9)  # a rotation about a3 only
    assert np.all(np.abs(r["tip_u3_1"]) < 1e-6)  # spun about the normal: no bending


def test_fmu2slave_drives_torque_steps_and_replays_from_a_state(spacecraft_fmu_path):
    from fmpy import extract
    from fmpy.fmi2 import FMU2Slave
    md = read_model_description(spacecraft_fmu_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    d = extract(spacecraft_fmu_path)
    s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier="FlexSpacecraft",
                  instanceName="sc")
    try:
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.setInteger([vr["n_elements_length"], vr["n_elements_width"]], [4, 2])
        s.enterInitializationMode()
        s.exitInitializationMode()
        h, t, impulse = 0.01, 0.0, 0.0
        saved = None
        rows = []
        for k in range(60):
            torque = [0.0, 1.0, -0.5][k // 20]   # steps at 0.2 s and 0.4 s
            s.setReal([vr["torque_2"]], [torque])
            if k == 30:
                saved = s.getFMUstate()
            s.doStep(t, h)  # raises unless fmi2OK
            t += h
            impulse += torque * h
            rows.append(s.getReal([vr["omega_2"], vr["angular_momentum_2"], vr["tip_u3_1"]]))
        rows = np.array(rows)
        assert np.allclose(rows[:, 1], np.cumsum([[0.0, 1.0, -0.5][k // 20] * h
                                                  for k in range(60)]), atol=1e-9)
        assert abs(rows[-1, 1] - impulse) < 1e-9
        assert rows[19, 0] == 0.0 and rows[39, 0] > 0.0   # at rest until the first step
        assert np.abs(rows[39, 2]) > 0.0                  # spun about a2 the plates bend
        # Back to the state at 0.3 s: the same steps give the same bits.
        s.setFMUstate(saved)
        again = []
        t = 0.3
        for k in range(30, 60):
            s.setReal([vr["torque_2"]], [[0.0, 1.0, -0.5][k // 20]])
            s.doStep(t, h)  # raises unless fmi2OK
            t += h
            again.append(s.getReal([vr["omega_2"], vr["angular_momentum_2"], vr["tip_u3_1"]]))
        assert np.array_equal(np.array(again), rows[30:])
        s.freeFMUstate(saved)
        s.terminate()
    finally:
        s.freeInstance()
        shutil.rmtree(d, ignore_errors=True)


def test_fmi3_simulates_the_fmi2_run(spacecraft_fmu_path, spacecraft_fmu3_path):
    u = np.array([(0.0, 1.5), (0.5, 1.5)], dtype=[("time", float), ("torque_1", float)])
    out = ["omega_1", "angular_momentum_1", "plates_moment_1"]
    r2 = simulate_fmu(spacecraft_fmu_path, stop_time=0.5, output_interval=0.01, input=u,
                      start_values=SMALL, output=out)
    r3 = simulate_fmu(spacecraft_fmu3_path, stop_time=0.5, output_interval=0.01, input=u,
                      start_values=SMALL, output=out)
    for name in out:
        assert np.array_equal(r2[name], r3[name]), name
