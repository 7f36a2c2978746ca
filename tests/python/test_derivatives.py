"""fmi2GetDirectionalDerivative through fmpy against central differences of setReal/getReal.

At a general state (after 0.3 s of a smooth 3-axis hub motion, mount pose and Rayleigh damping
set) and a general operating point (all nine inputs non-zero). Setting an input makes the
plate's acceleration consistent with it, so every probe starts from the same FMU state
(getFMUstate/setFMUstate). At a given state the outputs are quadratic in the inputs: the
central difference has no truncation error, only round-off."""

import numpy as np

from conftest import initialize

INPUTS = [f"{q}_{i}" for q in ("omega", "domega", "accel") for i in (1, 2, 3)]
OPERATING_POINT = [0.8, -1.5, 2.1, 0.6, -0.9, 1.3, 0.4, -2.0, 1.1]
MOUNT = dict(mount_position_1=0.2, mount_position_2=-0.1, mount_position_3=0.05,
             mount_yaw=0.3, mount_pitch=-0.4, mount_roll=0.7,
             rayleigh_alpha=0.1, rayleigh_beta=1e-4)


def general_state(s, vr, **params):
    initialize(s, vr, **MOUNT, **params)
    h = 0.01
    for k in range(30):
        t = k * h
        u = [(1.0 + 0.2 * i) * np.sin(3.0 * t + 0.7 * i) for i in range(9)]
        s.setReal([vr[n] for n in INPUTS], u)
        s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
    s.setReal([vr[n] for n in INPUTS], OPERATING_POINT)


def test_directional_derivatives_equal_central_differences(md, slave, vr):
    assert md.coSimulation.providesDirectionalDerivative
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    out_vr = [vr[n] for n in outputs]
    for params in ({}, {"dynamic_stiffening": False}, {"discretization": 3}):
        s = slave()
        general_state(s, vr, **params)
        exact = np.array([s.getDirectionalDerivative(out_vr, [vr[n]], [1.0]) for n in INPUTS]).T
        state = s.getFMUstate()
        fd = np.zeros_like(exact)
        for k, name in enumerate(INPUTS):
            step = 1e-3 * max(1.0, abs(OPERATING_POINT[k]))
            ys = []
            for sign in (1.0, -1.0):
                s.setFMUstate(state)
                s.setReal([vr[name]], [OPERATING_POINT[k] + sign * step])
                ys.append(np.array(s.getReal(out_vr)))
            s.setFMUstate(state)
            fd[:, k] = (ys[0] - ys[1]) / (2.0 * step)
        s.freeFMUstate(state)
        scale = np.max(np.abs(fd), axis=1)
        zero = scale == 0.0
        # Deflections, tip position, strain energy: no dependence on the inputs at a state.
        assert np.all(exact[zero] == 0.0), [o for o, z in zip(outputs, zero) if z]
        assert {o for o, z in zip(outputs, zero) if z} == {
            "tip_u3", "tip_u3_corner_pos", "tip_u3_corner_neg", "tip_position_1",
            "tip_position_2", "tip_position_3", "strain_energy"}
        err = np.max(np.abs(exact[~zero] - fd[~zero]) / scale[~zero, None])
        print(f"{params or 'FE present'}: fmpy directional derivatives vs central differences "
              f"{err:.2e} of each row's largest entry")
        assert err < 1e-7, err
        # A seed vector over several knowns is the Jacobian times the seed.
        seed = np.array([0.5, -2.0, 1.5])
        knowns = ["accel_2", "omega_3", "domega_1"]
        got = s.getDirectionalDerivative(out_vr, [vr[n] for n in knowns], list(seed))
        want = exact[:, [INPUTS.index(n) for n in knowns]] @ seed
        assert np.allclose(got, want, rtol=1e-12, atol=1e-14 * np.max(np.abs(want)))
