"""The linearize binary's JSON, read with json.load + np.array only, against independent
computations: the Campbell data (the campbell binary), the FMU's directional derivatives at
the steady state, and the FMU's own response to a small smooth hub-acceleration pulse."""

import csv
import json

import numpy as np
import pytest
from scipy.linalg import expm

from conftest import cargo_bin, initialize


def linearize(tmp_path, *args):
    path = tmp_path / "linear.json"
    code, out, err = cargo_bin("linearize", *args, "--out", str(path))
    assert code == 0, err
    with open(path) as f:
        return json.load(f)


def at(x, omega, domega=(0.0, 0.0, 0.0), accel=(0.0, 0.0, 0.0)):
    """X(u) of a part, the formula of the JSON's docs."""
    v = np.array(x["constant"])
    for i in range(3):
        v = v + omega[i] * np.array(x["omega"][i]) + domega[i] * np.array(x["domega"][i]) \
            + accel[i] * np.array(x["accel"][i])
        for j in range(3):
            v = v + omega[i] * omega[j] * np.array(x["omega_omega"][i][j])
    return v


def a_matrix(parts, omega, gyroscopic=True):
    """A(ω) at dω = 0, a0 = 0 from the parts alone."""
    m = np.array(parts["M"])
    k = at(parts["stiffness"], omega)
    c = at(parts["damping"], omega) if gyroscopic else np.array(parts["damping"]["constant"])
    n = len(m)
    return np.block([[np.zeros((n, n)), np.eye(n)],
                     [-np.linalg.solve(m, k), -np.linalg.solve(m, c)]])


def frequencies(a, count=4):
    """Im s > 0 ascending; a real s > 0 as -s (the growth rate), as campbell reports."""
    ev = np.linalg.eigvals(a)
    tol = 1e-9 * max(1.0, np.max(np.abs(ev)))
    f = [z.imag for z in ev if z.imag > tol] + [-z.real for z in ev
                                              if abs(z.imag) <= tol and z.real > 0]
    return np.sort(f)[:count]


def read_csv(text):
    rows = list(csv.reader(text.strip().splitlines()))
    return {n: np.array([float(r[i]) for r in rows[1:]]) for i, n in enumerate(rows[0])}


@pytest.mark.parametrize("axis", [2, 3])
def test_eigenvalues_of_a_are_the_campbell_data(tmp_path, axis):
    code, out, err = cargo_bin("campbell", "--axis", str(axis), "--max-omega", "20",
                               "--points", "3", "--count", "4")
    assert code == 0, err
    campbell = read_csv(out)
    spin = [0.0, 0.0, 0.0]
    spin[axis - 1] = 10.0
    present = linearize(tmp_path, "--omega", *map(str, spin))
    traditional = linearize(tmp_path, "--omega", *map(str, spin), "--no-stiffening")
    # The A of the file at 10 rad/s, and A(ω) rebuilt from its parts at 0, 10 and 20 rad/s:
    # the present model with the gyroscopic coupling, the traditional one without (the
    # Campbell columns present_gyro_k and traditional_k).
    assert np.allclose(np.array(present["A"]), a_matrix(present["parts"], spin), rtol=0,
                       atol=1e-12 * np.max(np.abs(present["A"])))
    worst = 0.0
    for row, w in enumerate(campbell["omega"]):
        omega = [0.0, 0.0, 0.0]
        omega[axis - 1] = w
        for data, name, gyro in ((present, "present_gyro", True),
                                 (traditional, "traditional", False)):
            got = frequencies(a_matrix(data["parts"], omega, gyro))
            want = np.array([campbell[f"{name}_{k}"][row] for k in range(1, 5)])
            rel = np.max(np.abs(got - want) / np.abs(want))
            worst = max(worst, rel)
            assert rel < 5e-6, (name, w, got, want)
    print(f"axis a{axis}: eigenvalues of A(ω) from the JSON parts vs campbell: {worst:.1e}")


def steady_fmu(slave, vr, omega, settle=1.0, **params):
    """The FMU at the steady spin omega about a2 after `settle` s (1 ms internal steps)."""
    s = slave()
    initialize(s, vr, max_internal_step=1e-3, **params)
    s.setReal([vr["omega_2"]], [omega])
    t, h = 0.0, 0.01
    for _ in range(int(round(settle / h))):
        s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
    return s, t


def test_d_is_the_fmu_directional_derivative_at_the_steady_state(tmp_path, slave, vr):
    # The FMU starts undeformed; the bending vibration its start leaves (3e-6 m at the tip)
    # would move the derivatives that vanish at q_s (d root_moment_1 / d omega_1, 1e-3 of
    # its row). Mass-proportional damping (decay rate alpha/2 in every mode) removes it in
    # 4 s; the linear model has the same damping.
    lm = linearize(tmp_path, "--omega", "0", "10", "0", "--rayleigh", "5", "0")
    s, _ = steady_fmu(slave, vr, 10.0, settle=4.0, rayleigh_alpha=5.0)
    d = np.array(lm["D"])
    out_vr = [vr[n] for n in lm["outputs"]]
    fmu = np.array([s.getDirectionalDerivative(out_vr, [vr[n]], [1.0])
                    for n in lm["inputs"]]).T
    scale = np.maximum(np.max(np.abs(fmu), axis=1, keepdims=True), 1e-300)
    err = np.max(np.abs(d - fmu) / scale)
    print(f"D vs fmpy directional derivatives at the steady state, 10 rad/s: {err:.1e} of each row")
    assert err < 1e-6, err
    # Steady outputs: the centrifugal force m Ω² x_c along a1 (x_c = L/2).
    y = dict(zip(lm["outputs"], lm["y_steady"]))
    assert abs(y["root_force_1"] / (7.5 * 0.5 * 100.0 * 0.5) - 1.0) < 1e-4


def pulse(t, amplitude=0.02, duration=0.3):
    t = np.clip(t, 0.0, duration)
    dw = amplitude * np.sin(np.pi * t / duration) ** 2
    w = amplitude * (t / 2 - duration * np.sin(2 * np.pi * t / duration) / (4 * np.pi))
    return w, dw


def test_the_linear_pulse_response_is_the_fmus(tmp_path, slave, vr):
    omega, h, steps = 10.0, 0.01, 300
    lm = linearize(tmp_path, "--omega", "0", str(omega), "0")
    a, b, c, d = (np.array(lm[k]) for k in "ABCD")
    outputs = lm["outputs"]
    out_vr = [vr[n] for n in outputs]
    s, t0 = steady_fmu(slave, vr, omega)
    start = s.getFMUstate()

    def run(amplitude):
        s.setFMUstate(start)
        ys = []
        for k in range(steps):
            t = k * h
            (w0, dw0), (w1, dw1) = pulse(t, amplitude), pulse(t + h, amplitude)
            s.setReal([vr["omega_2"], vr["domega_2"]], [omega + w0, dw0])
            s.setRealInputDerivatives([vr["omega_2"], vr["domega_2"]], [1, 1],
                                      [(w1 - w0) / h, (dw1 - dw0) / h])
            ys.append(s.getReal(out_vr))
            s.doStep(currentCommunicationPoint=t0 + t, communicationStepSize=h)
        return np.array(ys)

    # The difference of runs with and without the pulse removes what is left of the start.
    fmu = run(0.02) - run(0.0)
    # The linear model, exact for inputs linear over a step (first-order hold).
    n, m = a.shape[0], b.shape[1]
    big = np.zeros((n + 2 * m, n + 2 * m))
    big[:n, :n], big[:n, n:n + m], big[n:n + m, n + m:] = a * h, b * h, np.eye(m)
    e = expm(big)
    phi, g0, g1 = e[:n, :n], e[:n, n:n + m], e[:n, n + m:]
    x = np.zeros(n)
    lin = []
    for k in range(steps):
        u = np.zeros(m)
        un = np.zeros(m)
        u[1], u[4] = pulse(k * h)
        un[1], un[4] = pulse((k + 1) * h)
        lin.append(c @ x + d @ u)
        x = phi @ x + g0 @ u + g1 @ (un - u)
    lin = np.array(lin)
    worst = 0.0
    for name in ("tip_u3", "root_force_1", "root_force_3", "root_moment_2"):
        i = outputs.index(name)
        peak = np.max(np.abs(lin[:, i]))
        err = np.max(np.abs(fmu[:, i] - lin[:, i])) / peak
        print(f"{name}: peak {peak:.3e}, linear model vs FMU {err:.2e} of the peak")
        assert peak > 0 and err < 0.01, (name, err)
        worst = max(worst, err)
    s.freeFMUstate(start)
