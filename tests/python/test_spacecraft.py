"""FlexSpacecraft's FMUs (target/fmu/FlexSpacecraft.fmu, -fmi3.fmu) through fmpy: validated,
simulated with a held torque, and driven step by step with FMU2Slave."""

import shutil

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

# Two 4x2 plates: fast enough for a test, the same model.
SMALL = {"n_elements_length": 4, "n_elements_width": 2}
FEEDTHROUGH = ({f"{g}_{i}" for g in ("domega", "accel", "plates_force", "plates_moment")
                for i in (1, 2, 3)}
               | {f"plate_{g}_{k}_{i}" for g in ("force", "moment") for k in (1, 2, 3, 4)
                  for i in (1, 2, 3)}
               | {f"{g}_{k}" for g in ("root_stress_max", "root_strain_max")
                  for k in (1, 2, 3, 4)})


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


# --- As users drive it: simulate_fmu with held inputs from a table (no input derivatives),
# step sizes that are differences of communication points (start 0, output_interval 0.01:
# h jitters by up to 5e-17 around 0.01), loggingOn false (fmpy's default), states restored
# into fresh instances.

FMUS = ["spacecraft_fmu_path", "spacecraft_fmu3_path"]
PLATE_MASS = 1.0 * 0.5 * 7.5          # length x width x areal_density (the defaults) [kg]
HUB_J = 5.0                           # hub_inertia_11 = _22 = _33 (defaults) [kg m2]


def plates_inertia(axis, n_plates=2, length=1.0, width=0.5):
    """The rigid plates' inertia about the hub's axis `axis` (1..3), by hand: each plate a
    uniform rectangle with its root edge on the axis through O (hub_radius 0, mounts at O),
    in the a1-a2 plane, along +a1 and -a1 for two plates. About a3 (the normal):
    m (L^2/3 + w^2/12); about a2 (along the root edge): m L^2/3; about a1: m w^2/12."""
    m = PLATE_MASS
    per_plate = {1: m * width ** 2 / 12, 2: m * length ** 2 / 3,
                 3: m * (length ** 2 / 3 + width ** 2 / 12)}[axis]
    return n_plates * per_plate


def held(times, **columns):
    """An fmpy input table; a time given twice is a step (held values between)."""
    names = list(columns)
    rows = [(t, *(columns[n][k] for n in names)) for k, t in enumerate(times)]
    return np.array(rows, dtype=[("time", float)] + [(n, float) for n in names])


def test_the_communication_grid_jitters():
    # The premise of the tests below: fmpy's step sizes on this grid are not all 0.01. (It
    # checks the grid's floating-point arithmetic, not the FMU.)
    points = [k * 0.01 for k in range(38)]
    assert len({b - a for a, b in zip(points, points[1:])}) > 3


@pytest.mark.parametrize("which", FMUS)
@pytest.mark.parametrize("axis", [3, 2])
def test_stiff_plates_spin_up_under_a_held_torque_like_the_rigid_body(which, axis, request):
    # From rest, torque tau held on one axis, plates 1e4 times stiffer: omega = tau t / J with
    # J = hub + the rectangular plates (plates_inertia), rigid-body numbers by hand. About a3
    # the plates move in their plane, about a2 they bend; both principal axes, so the other
    # rates stay zero. The torque's step excites the plates' (stiff, unresolved at 10 ms)
    # elastic modes: the hub rate alternates about the rigid line from step to step, damped
    # by spectral_radius 0.7 per step (measured: 1e-2 after the first step, below 2e-5 from
    # 0.2 s, 3e-8 (a3) and 1e-6 (a2) at 0.37 s). The bound for stiff plates is 1e-4.
    path = request.getfixturevalue(which)
    tau, stop = 2.0, 0.37
    j_total = HUB_J + plates_inertia(axis)
    r = simulate_fmu(path, start_time=0.0, stop_time=stop, output_interval=0.01,
                     input=held([0.0, stop], **{f"torque_{axis}": [tau, tau]}),
                     start_values={**SMALL, "youngs_modulus": 7.0e14},
                     output=["omega_1", "omega_2", "omega_3", f"angular_momentum_{axis}"])
    t = r["time"]
    assert len(t) == 38 and t[-1] == pytest.approx(stop, abs=1e-12)
    rigid = tau * t / j_total
    rel = np.abs(r[f"omega_{axis}"][1:] - rigid[1:]) / rigid[1:]
    settled = t[1:] >= 0.2 - 1e-9
    assert rel[~settled].max() > 1e-3          # the elastic start is there (not a rigid model)
    assert rel[settled].max() < 1e-4, rel[settled].max()
    assert rel[-1] < 1e-5, rel[-1]
    others = [r[f"omega_{i}"] for i in (1, 2, 3) if i != axis]
    assert np.max(np.abs(others)) < 1e-9 * rigid[-1]
    # A sharper, separate check of the loads: the angular momentum about the fixed axis is
    # the torque's impulse.
    assert np.max(np.abs(r[f"angular_momentum_{axis}"] - tau * t)) < 1e-9 * tau * stop


def test_free_after_a_pulse_the_momenta_are_constant(spacecraft_fmu_path):
    # A 0.1 s torque and force pulse on all three axes (held, stepping to zero), then free to
    # 1 s: the plates vibrate and the hub nutates, and the inertial-frame angular and linear
    # momentum (outputs angular_momentum_*, linear_momentum_*) must not move. The issue's
    # bound at 10 ms steps is 1e-4 of the norm over 100 s. The scheme (trapezoidal:
    # spectral_radius 1, no damping) keeps them to its own error, not to round-off: measured
    # here (jittered 10 ms steps) 1.1e-6 of |H| and 1.6e-6 of |p| at most, bounded (the same
    # 1e-6 over 10 s) and falling as h^2 (1e-7 at 5 ms, 5e-9 at 1 ms); the energy 8.4e-7.
    on, stop = 0.1, 1.0
    pulse = held([0.0, on, on, stop], torque_1=[0.5, 0.5, 0, 0], torque_2=[1.0, 1.0, 0, 0],
                 torque_3=[-0.7, -0.7, 0, 0], force_1=[3.0, 3.0, 0, 0],
                 force_2=[-2.0, -2.0, 0, 0], force_3=[1.0, 1.0, 0, 0])
    out = [f"{g}_{i}" for g in ("angular_momentum", "linear_momentum") for i in (1, 2, 3)]
    attitude = [f"attitude_q{i}" for i in range(4)]
    r = simulate_fmu(spacecraft_fmu_path, start_time=0.0, stop_time=stop, output_interval=0.01,
                     input=pulse, start_values={**SMALL, "spectral_radius": 1.0},
                     output=out + attitude + ["total_energy", "tip_u3_1", "omega_2"])
    free = r["time"] >= on + 1e-9
    assert free.sum() >= 85
    assert np.ptp(r["tip_u3_1"][free]) > 1e-4    # the plates do vibrate
    for g in ("angular_momentum", "linear_momentum"):
        m = np.stack([r[f"{g}_{i}"][free] for i in (1, 2, 3)])
        norm = np.linalg.norm(m[:, 0])
        assert norm > 0.05
        drift = np.max(np.abs(m - m[:, :1])) / norm
        assert drift < 1e-5, (g, drift)
    e = r["total_energy"][free]
    assert np.ptp(e) / e[0] < 1e-5, np.ptp(e) / e[0]
    # The linear momentum is the force's inertial impulse, integral of R(q(t)) f dt over the
    # pulse (f held in hub components), here by the trapezoidal rule on the recorded attitude
    # (its error a few 1e-6 of the impulse): per component, measured 4.4e-6 of |impulse|. The
    # hub turns by about 1e-3 rad meanwhile, which moves the components by some 2e-4 of it
    # (f t in hub components, the rotation left out, is that far off).
    force = np.array([3.0, -2.0, 1.0])
    pulse_on = r["time"] <= on + 1e-9
    t_on = r["time"][pulse_on]
    turned = np.array([rotation(q) @ force for q in
                       np.stack([r[name][pulse_on] for name in attitude], axis=1)])
    inertial = 0.5 * np.sum((turned[1:] + turned[:-1]) * np.diff(t_on)[:, None], axis=0)
    p = np.array([r[f"linear_momentum_{i}"][-1] for i in (1, 2, 3)])
    impulse = on * np.linalg.norm(force)
    error = np.max(np.abs(p - inertial)) / impulse
    unturned = np.max(np.abs(p - on * force)) / impulse
    norm = abs(np.linalg.norm(p) - impulse) / impulse
    print(f"linear momentum against the inertial impulse {error:.1e}, against f t {unturned:.1e}, "
          f"its norm {norm:.1e}")
    assert t_on[-1] == pytest.approx(on, abs=1e-9)
    assert norm < 2e-3                           # the norm, the earlier check (acceptance)
    assert norm < 1e-7, norm                     # measured 3.1e-8
    assert error < 1.5e-5, error
    assert unturned > 1e-4, unturned             # the rotation is seen


def rotation(q):
    """R(q) of the unit quaternion q = (q0, q1, q2, q3), scalar first: a to e components."""
    w, x, y, z = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def _instantiate(path):
    from fmpy import extract, instantiate_fmu
    md = read_model_description(path)
    d = extract(path)
    return md, d, instantiate_fmu(d, md, fmi_type="CoSimulation")


@pytest.mark.parametrize("which", FMUS)
def test_a_state_serialized_at_t1_continues_bit_for_bit_in_a_fresh_instance(which, request):
    # One instance runs 0 -> t1 -> stop without interruption (two simulate_fmu calls on it:
    # no stopTime set, initialize=False and no state set for the second); at t1 its state is got and
    # serialized, and a FRESH instance (fmpy instantiates it with the defaults: the state
    # carries the parameters) continues from the blob over the same communication points:
    # every output, bit for bit. t1 falls inside a torque step, with the plates moving.
    path = request.getfixturevalue(which)
    t1, stop = 0.23, 0.37
    u = held([0.0, 0.1, 0.1, 0.3, 0.3, stop], torque_2=[1.0, 1.0, -0.5, -0.5, 0.0, 0.0],
             force_3=[0.0, 0.0, 4.0, 4.0, 4.0, 4.0])
    names = ["omega_1", "omega_2", "omega_3", "domega_2", "attitude_q0", "attitude_q2",
             "position_3", "tip_u3_1", "tip_u3_2", "plates_moment_2", "total_energy"]
    md, d, fmu = _instantiate(path)
    fmi3 = md.fmiVersion.startswith("3")
    try:
        first = simulate_fmu(path, start_time=0.0, stop_time=t1, output_interval=0.01, input=u,
                             start_values={**SMALL, "omega_start_3": 0.5}, output=names,
                             fmu_instance=fmu, terminate=False, model_description=md,
                             set_stop_time=False)
        assert first["time"][-1] == pytest.approx(t1, abs=1e-12)
        if fmi3:
            s = fmu.getFMUState()
            blob = fmu.serializeFMUState(s)
            fmu.freeFMUState(s)
        else:
            s = fmu.getFMUstate()
            blob = fmu.serializeFMUstate(s)
            fmu.freeFMUstate(s)
        blob = bytes(blob)
        rest = simulate_fmu(path, start_time=t1, stop_time=stop, output_interval=0.01, input=u,
                            output=names, fmu_instance=fmu, initialize=False,
                            model_description=md)
    finally:
        fmu.freeInstance()
        shutil.rmtree(d, ignore_errors=True)
    again = simulate_fmu(path, start_time=t1, stop_time=stop, output_interval=0.01, input=u,
                         output=names, fmu_state=blob)
    assert len(rest) == len(again) == 15
    assert np.array_equal(rest["time"], again["time"])
    for n in names:
        assert np.array_equal(rest[n], again[n]), n
    assert np.abs(rest["tip_u3_1"]).max() > 1e-5 and np.ptp(rest["omega_2"]) > 0


@pytest.mark.parametrize("which", FMUS)
def test_with_logging_off_an_error_is_still_a_status_and_a_message(which, request):
    # loggingOn false (fmpy's default): a hub inertia that is not positive definite fails
    # the initialization with fmi2Error / fmi3Error, and the logger still gets the error.
    from fmpy.fmi1 import FMICallException
    path = request.getfixturevalue(which)
    fmi3 = which.endswith("3_path")
    seen = []

    if fmi3:
        def logger(env, status, category, message):
            seen.append((status, message.decode()))
    else:
        def logger(env, name, status, category, message):
            seen.append((status, message.decode()))
    with pytest.raises(FMICallException) as e:
        simulate_fmu(path, stop_time=0.1, output_interval=0.01, debug_logging=False,
                     logger=logger, start_values={**SMALL, "hub_inertia_12": 6.0})
    assert e.value.status == 3 and "ExitInitializationMode" in e.value.function
    assert [s for s, _ in seen] == [3], seen
    if fmi3:   # fmpy's FMI 2 logger gets the format ("%s"), FMI 3 the message itself
        assert "hub_inertia_22" in seen[0][1] and "positive definite" in seen[0][1], seen
    # and the same FMU with logging off runs a good experiment
    r = simulate_fmu(path, stop_time=0.05, output_interval=0.01, debug_logging=False,
                     logger=logger, start_values=SMALL, output=["omega_1"])
    assert len(r) == 6 and len(seen) == 1
