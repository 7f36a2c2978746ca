"""Root strain and stress through the packaged FMUs (fmpy): FlexPlate's scalar outputs (FMI 2.0)
and its root_edge_moment array (FMI 3.0) against beam theory and the clamped plate's
centreline moment, settled under a held transverse acceleration by a long damped run; and
FlexSpacecraft's per-plate outputs against its summed loads."""

import shutil

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi3 import FMU3Slave

A3, RHO, L, E, H = 2.0, 7.5, 1.0, 7.0e10, 0.0025
BEAM = RHO * A3 * L ** 2 / 2.0  # m_x of the cantilever under rho a0_3 [N m/m]
# Mass-proportional damping: every mode decays like exp(-alpha t / 2), e^-30 after 12 s.
SETTLE = {"rayleigh_alpha": 5.0, "accel_3": A3}
STOP, STEP = 12.0, 0.01
ROOT = ["root_edge_moment_max", "root_edge_force_mean", "root_strain_max", "root_stress_max"]


def test_fmi2_beam_limit_of_the_root_outputs(fmu_path):
    r = simulate_fmu(fmu_path, stop_time=STOP, output_interval=STEP,
                     start_values=dict(SETTLE, poisson_ratio=0.0), output=ROOT)
    last = r[-1]
    # Settled: the last second moves the moment by round-off only.
    tail = r["root_edge_moment_max"][r["time"] > STOP - 1.0]
    assert np.ptp(tail) < 1e-9 * BEAM, np.ptp(tail)
    # Beam theory on the default 8x4 mesh: within 1 % (measured 1.5e-3 at the
    # centreline, where the largest is).
    m = last["root_edge_moment_max"]
    assert abs(m / BEAM - 1.0) < 0.01, m / BEAM
    # nu = 0: strain 6 m / (E h^2), stress E strain, to round-off; no membrane force.
    strain = 6.0 * m / (E * H ** 2)
    assert abs(last["root_strain_max"] / strain - 1.0) < 1e-12
    assert abs(last["root_stress_max"] / (E * strain) - 1.0) < 1e-12
    assert abs(last["root_edge_force_mean"]) < 1e-9 * BEAM / L


@pytest.fixture(scope="module")
def fmi3(fmu3_path):
    md = read_model_description(fmu3_path)
    d = extract(fmu3_path)
    yield md, d
    shutil.rmtree(d, ignore_errors=True)


def settled_root_moment(fmi3, nx, ny, nu):
    """m_x at the root nodes (from the array, two per root element) and the scalar outputs,
    after the damped run under the held a0_3 on an nx x ny mesh configured in Configuration
    Mode."""
    md, unzipdir = fmi3
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s = FMU3Slave(guid=md.guid, unzipDirectory=unzipdir,
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="root")
    s.instantiate()
    try:
        s.enterConfigurationMode()
        s.setUInt64([vr["n_elements_length"], vr["n_elements_width"]], [nx, ny])
        s.exitConfigurationMode()
        s.enterInitializationMode(startTime=0.0)
        s.setFloat64([vr["poisson_ratio"], vr["rayleigh_alpha"], vr["accel_3"]],
                     [nu, SETTLE["rayleigh_alpha"], A3])
        s.exitInitializationMode()
        for k in range(int(round(STOP / STEP))):
            s.doStep(k * STEP, STEP)
        pairs = np.array(s.getFloat64([vr["root_edge_moment"]], nValues=2 * ny)).reshape(ny, 2)
        scalars = dict(zip(ROOT, s.getFloat64([vr[n] for n in ROOT])))
        s.terminate()
    finally:
        s.freeInstance()
    # A node shared by two root elements is the same value in both.
    np.testing.assert_array_equal(pairs[1:, 0], pairs[:-1, 1])
    nodes = np.append(pairs[:, 0], pairs[-1, 1])
    assert np.max(np.abs(nodes)) == scalars["root_edge_moment_max"]
    return nodes, scalars


def test_fmi3_root_edge_moment_is_the_beam_s_at_every_node(fmi3):
    # Within 1 % on 8x4 and 0.2 % on 16x8 at every node (measured 2.7e-3 and 1.2e-3,
    # the corners).
    for nx, ny, tol in ((8, 4, 0.01), (16, 8, 0.002)):
        nodes, _ = settled_root_moment(fmi3, nx, ny, 0.0)
        worst = np.max(np.abs(nodes / BEAM - 1.0))
        print(f"{nx}x{ny}: worst node {worst:.2e}")
        assert nodes.shape == (ny + 1,)
        assert worst < tol, nodes / BEAM


def test_fmi3_plate_moment_peaks_at_the_centreline(fmi3):
    # nu = 0.3: the clamped plate's m_x rises from the corners to the centreline, 1.11 times
    # the beam's there (an independent computation; 1.1105 on 16x8, 1.1103 on 32x16).
    nodes, _ = settled_root_moment(fmi3, 16, 8, 0.3)
    ratio = nodes / BEAM
    print("16x8, nu = 0.3:", np.round(ratio, 4))
    assert int(np.argmax(ratio)) == 4
    assert np.all(np.diff(ratio[:5]) > 0) and np.allclose(ratio, ratio[::-1], rtol=1e-9)
    assert abs(ratio[4] - 1.11) < 0.005
    # The edge carries the rigid plate's moment about the root line: int m_x dy = rho a W L^2/2.
    dy = 0.5 / 8
    assert abs(np.sum(0.5 * (nodes[1:] + nodes[:-1])) * dy / (BEAM * 0.5) - 1.0) < 1e-8


@pytest.mark.parametrize("which", ["spacecraft_fmu_path", "spacecraft_fmu3_path"])
def test_spacecraft_per_plate_outputs_sum_to_the_plates_loads(which, request):
    path = request.getfixturevalue(which)
    names = ([f"plates_{g}_{i}" for g in ("force", "moment") for i in (1, 2, 3)]
             + [f"plate_{g}_{k}_{i}" for g in ("force", "moment") for k in (1, 2, 3, 4)
                for i in (1, 2, 3)]
             + [f"{g}_{k}" for g in ("root_stress_max", "root_strain_max", "tip_u3_corner_pos",
                                      "tip_u3_corner_neg") for k in (1, 2, 3, 4)])
    u = np.array([(0.0, 0.5, -1.0, 2.0), (0.5, 0.5, -1.0, 2.0)],
                 dtype=[("time", float), ("torque_1", float), ("torque_2", float),
                        ("force_3", float)])
    r = simulate_fmu(path, stop_time=0.5, output_interval=0.01, input=u, output=names,
                     start_values={"n_plates": 3, "n_elements_length": 4,
                                   "n_elements_width": 2})
    for g in ("force", "moment"):
        for i in (1, 2, 3):
            total = r[f"plates_{g}_{i}"]
            parts = sum(r[f"plate_{g}_{k}_{i}"] for k in (1, 2, 3))
            assert np.all(np.abs(parts - total) <= 1e-12 * max(1.0, np.max(np.abs(total))))
            assert np.all(r[f"plate_{g}_4_{i}"] == 0.0)
    for k in (1, 2, 3):
        assert np.max(r[f"root_stress_max_{k}"]) > 0.0
        assert np.max(np.abs(r[f"tip_u3_corner_pos_{k}"])) > 0.0
    assert np.all(r["root_stress_max_4"] == 0.0) and np.all(r["tip_u3_corner_neg_4"] == 0.0)
