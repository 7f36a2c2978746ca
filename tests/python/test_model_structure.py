"""The ModelStructure as a master that solves loops from fmi2GetDirectionalDerivative sees it:
the declared output dependencies are exactly the inputs with non-zero partial derivatives
(docs/COUPLING.md), for FlexPlate and FlexSpacecraft. A declared dependency that is zero at a generic state, or a non-zero
derivative that is not declared, would make such a master build a wrong loop."""

import math

import re

import numpy as np
import pytest

from conftest import initialize

INPUTS = [f"{q}_{i}" for q in ("omega", "domega", "accel") for i in (1, 2, 3)]
# Recovered from the clamp's reactions (they read q'' and feed through); the assumed modes,
# which have no clamped DOF, take them from their functions at the root, functions of q alone:
# declared as for the other variants (one ModelStructure for all), zero there.
ROOT_STRESS = {"root_edge_moment_max", "root_edge_force_mean", "root_strain_max",
               "root_stress_max"}


def declared(md):
    """{output name: set of input names} from <ModelStructure><Outputs>."""
    out = {}
    for u in md.outputs:
        out[u.variable.name] = {d.name for d in (u.dependencies or [])}
    return out


@pytest.mark.parametrize("discretization", [1, 2, 3])
def test_declared_dependencies_are_the_nonzero_derivatives(md, slave, vr, discretization):
    deps = declared(md)
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    assert set(deps) == set(outputs)
    s = slave()
    # A generic state: a mount turned about all three axes and offset, all nine inputs non-zero
    # and ramped, a few steps in (deflected, moving).
    initialize(s, vr, mount_position_1=0.3, mount_position_2=-0.1, mount_position_3=0.05,
               mount_yaw=0.4, mount_pitch=-0.3, mount_roll=0.2, discretization=discretization)
    u = dict(zip(INPUTS, [0.3, 0.7, -0.4, 0.5, -0.9, 0.6, 0.2, -0.3, 0.4]))
    t, h = 0.0, 0.01
    for _ in range(20):
        s.setReal([vr[n] for n in INPUTS], list(u.values()))
        s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
    scale = {}
    for o in outputs:
        scale[o] = max(1.0, abs(s.getReal([vr[o]])[0]))
    wrong = []
    for o in outputs:
        for i in INPUTS:
            d = s.getDirectionalDerivative([vr[o]], [vr[i]], [1.0])[0]
            assert math.isfinite(d)
            nonzero = abs(d) > 1e-12 * scale[o]
            if discretization == 2 and o in ROOT_STRESS:
                assert d == 0.0, (o, i, d)
                continue
            if nonzero != (i in deps[o]):
                wrong.append(f"d{o}/d{i} = {d:.3e}, declared: {i in deps[o]}")
    assert not wrong, "\n".join(wrong)
    # Deflections and energies have no feedthrough; the root loads depend on all nine inputs.
    assert all(not deps[o] for o in outputs if o.startswith(("tip_", "strain")))
    assert all(deps[o] == set(INPUTS) for o in outputs if o.startswith("root_"))


def test_directional_derivative_predicts_the_output_after_the_next_step_s_input(md, slave, vr):
    """The examples' loop uses M(dω_new) = M_after_doStep + G (dω_new − dω_held). Checked
    against a second instance driven identically, which is then given the new input and read
    (a getReal after a setReal: used here as a measurement, not as a master's call sequence)."""
    a, b = slave("a"), slave("b")
    for s in (a, b):
        initialize(s, vr)
    names = ["omega_2", "domega_2"]
    t, h = 0.0, 0.01
    for k in range(30):
        w, dw = 0.1 * k * h, 0.5 + 0.3 * math.sin(k)
        for s in (a, b):
            s.setReal([vr[n] for n in names], [w, dw])
            s.setRealInputDerivatives([vr["omega_2"]], [1], [0.1])
            s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
    m_held = a.getReal([vr["root_moment_2"]])[0]
    g = a.getDirectionalDerivative([vr["root_moment_2"]], [vr["domega_2"]], [1.0])[0]
    dw_new = -1.7
    b.setReal([vr["domega_2"]], [dw_new])
    m_new = b.getReal([vr["root_moment_2"]])[0]
    predicted = m_held + g * (dw_new - dw)
    assert abs(predicted - m_new) < 1e-9 * max(1.0, abs(m_new)), (predicted, m_new)
    assert np.isfinite(g) and g != 0.0


def test_spacecraft_declared_dependencies_are_the_nonzero_derivatives(spacecraft_fmu_path):
    # At a generic state (tumbling, deflected, all nine inputs non-zero): the accelerations and
    # the plates' loads (summed and each plate's) and each plate's root stress and strain
    # depend on all nine inputs (the wheels' momentum through its gyroscopic term), the angular
    # momentum on the wheels' momentum alone, the rest on none.
    from test_spacecraft_derivatives import INPUTS as SC_INPUTS
    from test_spacecraft_derivatives import Model, declared as sc_declared, general_state, jacobian
    m = Model(spacecraft_fmu_path)
    try:
        general_state(m)
        exact = jacobian(m)
        values = m.get(m.outputs)
    finally:
        m.free()
    deps = sc_declared(m.md)
    assert set(deps) == set(m.outputs)
    wrong = []
    # The per-plate outputs of plates beyond n_plates (2 here) are defined as 0: declared as
    # their plate's, derivative zero.
    absent = re.compile(r"^(plate_(force|moment)_[34]_\d|root_st(ress|rain)_max_[34]|tip_u3_corner_(pos|neg)_[34])$")
    for o, out in enumerate(m.outputs):
        # Relative to the output's own size (a root strain is about 1e-5).
        scale = max(abs(values[o]), np.max(np.abs(exact[o, :])))
        if absent.match(out):
            assert not np.any(exact[o, :]), out
            continue
        for k, name in enumerate(SC_INPUTS):
            nonzero = abs(exact[o, k]) > 1e-12 * scale
            if nonzero != (name in deps[out]):
                wrong.append(f"d{out}/d{name} = {exact[o, k]:.3e}, declared: {name in deps[out]}")
    assert not wrong, "\n".join(wrong)
    wheels = {f"wheel_momentum_{i}" for i in (1, 2, 3)}
    for out in m.outputs:
        if out.startswith(("domega_", "accel_", "plates_", "plate_", "root_st")):
            assert deps[out] == set(SC_INPUTS), out
        elif out.startswith("angular_momentum_"):
            assert deps[out] == wheels, out
        else:
            assert not deps[out], out
