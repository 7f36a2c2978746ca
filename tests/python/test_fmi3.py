"""The FMI 3.0 FMU (target/fmu/FlexPlate-fmi3.fmu) through fmpy: validation of both FMUs, the
paper's spin-up against the FMI 2.0 FMU (one core: bit for bit), FMU state and serialization,
reset, two instances, illegal calls and bad input."""

import os
import shutil
import zipfile
from xml.etree import ElementTree

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Model, FMU3Slave
from fmpy.validation import validate_fmu

from conftest import FMU, FMU3, inputs, paper_spin_up

STOP, H = 10.0, 0.01
OUTPUTS = ["tip_u3", "tip_u3_corner_pos", "tip_position_1", "tip_position_3", "root_force_1",
           "root_force_3", "root_moment_2", "root_moment_elastic_2", "strain_energy"]


@pytest.fixture(scope="module")
def md3(fmu3_path):
    return read_model_description(fmu3_path)


@pytest.fixture(scope="module")
def unzip3(fmu3_path):
    d = extract(fmu3_path)
    yield d
    shutil.rmtree(d, ignore_errors=True)


@pytest.fixture(scope="module")
def vr3(md3):
    return {v.name: v.valueReference for v in md3.modelVariables}


class Log:
    """A logMessage callback that records (status, category, message)."""

    def __init__(self):
        self.messages = []

        def record(env, status, category, message):
            self.messages.append((status, category.decode(), message.decode()))

        self.callback = record

    def errors(self):
        return [m for s, _, m in self.messages if s == 3]


@pytest.fixture
def slave3(md3, unzip3):
    """Factory of instantiated FMU3Slave objects (and their logs); all freed at the end."""
    made = []

    def make(name="plate", **kwargs):
        log = Log()
        s = FMU3Slave(guid=md3.guid, unzipDirectory=unzip3,
                      modelIdentifier=md3.coSimulation.modelIdentifier, instanceName=name)
        s.instantiate(logMessage=log.callback, **kwargs)
        s.log = log
        made.append(s)
        return s

    yield make
    for s in made:
        try:
            s.freeInstance()
        except Exception:
            pass


def spin_up_input(stop=STOP, h=H):
    t = np.arange(int(round(stop / h)) + 1) * h
    w, dw = paper_spin_up(t, omega=20.0, period=5.0)
    return inputs(t, omega_2=w, domega_2=dw)


def run3(s, vr, t0, n, h=H, omega=20.0):
    """Steps an initialized FMU3Slave n steps from t0 under the spin-up (inputs set at the
    start of each step, as fmpy does); the OUTPUTS after every step."""
    rows = []
    for k in range(n):
        t = t0 + k * h
        w, dw = paper_spin_up(t, omega=omega)
        s.setFloat64([vr["omega_2"], vr["domega_2"]], [float(w), float(dw)])
        _, terminate, early, last = s.doStep(t, h)
        assert not terminate and not early and last == t + h
        rows.append(s.getFloat64([vr[o] for o in OUTPUTS]))
    return np.array(rows)


STRUCTURAL = ("n_elements_length", "n_elements_width")  # UInt64: they size deflection_u3


def initialize3(s, **params):
    """Structural parameters in Configuration Mode (as FMI 3.0 asks), the rest in
    Initialization Mode."""
    mesh = {k: params.pop(k) for k in STRUCTURAL if k in params}
    if mesh:
        s.enterConfigurationMode()
        s.setUInt64([s.vr[k] for k in mesh], list(mesh.values()))
        s.exitConfigurationMode()
    s.enterInitializationMode(startTime=0.0)
    for k, v in params.items():
        vr = s.vr[k]
        if isinstance(v, bool):
            s.setBoolean([vr], [v])
        elif isinstance(v, int):
            s.setInt32([vr], [v])
        else:
            s.setFloat64([vr], [v])
    s.exitInitializationMode()


def test_validate_fmu_finds_no_problems_in_either_fmu(fmu3_path):
    assert validate_fmu(FMU) == []
    assert validate_fmu(fmu3_path) == []


def test_same_table_same_names_and_value_references(md3):
    md2 = read_model_description(FMU)
    v2 = {v.name: (v.valueReference, v.causality, v.variability) for v in md2.modelVariables}
    v3 = {v.name: (v.valueReference, v.causality, v.variability) for v in md3.modelVariables
          if v.name not in ("time", "deflection_u3", "root_edge_moment")}
    # The mesh sizes the arrays: FMI 3's structural parameters, FMI 2's parameters.
    for k in STRUCTURAL:
        assert v3[k][1] == "structuralParameter"
        v3[k] = (v3[k][0], "parameter", v3[k][2])
    assert v2 == v3
    time = [v for v in md3.modelVariables if v.causality == "independent"]
    assert [v.name for v in time] == ["time"]
    types = {v.name: v.type for v in md3.modelVariables}
    assert types["discretization"] == "Enumeration"
    assert types["n_elements_length"] == "UInt64"
    assert types["n_modes"] == "Int32"
    assert types["dynamic_stiffening"] == "Boolean"
    assert types["tip_u3"] == "Float64"
    # The capabilities as written (fmpy keeps FMI 2 spellings for some of them).
    with zipfile.ZipFile(FMU3) as z:
        cs = ElementTree.fromstring(z.read("modelDescription.xml")).find("CoSimulation")
    assert cs.get("canHandleVariableCommunicationStepSize") == "true"
    assert cs.get("canGetAndSetFMUState") == "true" and cs.get("canSerializeFMUState") == "true"
    assert cs.get("providesDirectionalDerivatives") == "true"
    assert cs.get("providesAdjointDerivatives") == "true"
    assert cs.get("hasEventMode") == "false"
    with zipfile.ZipFile(FMU3) as z:
        assert "binaries/x86_64-linux/FlexPlate.so" in z.namelist()
        assert "documentation/index.html" in z.namelist()


def test_paper_spin_up_equals_the_fmi2_fmu_bit_for_bit(fmu3_path):
    sig = spin_up_input()
    r2 = simulate_fmu(FMU, stop_time=STOP, output_interval=H, input=sig, output=OUTPUTS)
    r3 = simulate_fmu(fmu3_path, stop_time=STOP, output_interval=H, input=sig, output=OUTPUTS)
    assert len(r2) == len(r3) == int(round(STOP / H)) + 1
    np.testing.assert_array_equal(r2["time"], r3["time"])
    worst = max(np.max(np.abs(r3[o] - r2[o])) for o in OUTPUTS)
    print(f"FMI 3 vs FMI 2, {len(r3)} samples of {len(OUTPUTS)} outputs: max |diff| = {worst}")
    for o in OUTPUTS:
        np.testing.assert_array_equal(r3[o], r2[o], err_msg=o)
    assert np.max(r3["tip_u3"]) > 0.0


def test_fmu3slave_run_equals_fmu2slave_run(slave3, vr3, slave, vr):
    # The same master calls through both APIs (simulate_fmu's own communication points differ
    # from k * h by round-off, so a hand-made loop is compared with a hand-made loop).
    n = 200
    s = slave3()
    s.vr = vr3
    initialize3(s)
    rows3 = run3(s, vr3, 0.0, n)
    s2 = slave()
    s2.setupExperiment(startTime=0.0)
    s2.enterInitializationMode()
    s2.exitInitializationMode()
    rows2 = []
    for k in range(n):
        t = k * H
        w, dw = paper_spin_up(t, omega=20.0)
        s2.setReal([vr["omega_2"], vr["domega_2"]], [float(w), float(dw)])
        s2.doStep(t, H)
        rows2.append(s2.getReal([vr[o] for o in OUTPUTS]))
    np.testing.assert_array_equal(rows3, np.array(rows2))


def test_derivatives_equal_the_fmi2_ones_and_the_adjoint_is_their_transpose(slave3, vr3, slave,
                                                                          vr):
    # After the same 50 steps through both APIs, at a general input: fmi3GetDirectionalDerivative
    # equals fmi2GetDirectionalDerivative (one core, bit for bit), and fmi3GetAdjointDerivative
    # with seed e_i returns row i of the same Jacobian.
    ins = ["omega_1", "omega_2", "domega_3", "accel_1", "accel_3"]
    outs = ["root_force_1", "root_force_3", "root_moment_2", "tip_u3"]
    inputs = {"omega_1": 0.4, "omega_3": -0.7, "domega_3": 1.1, "accel_1": 0.3, "accel_3": -0.6}
    s = slave3()
    s.vr = vr3
    initialize3(s)
    run3(s, vr3, 0.0, 50)
    s.setFloat64([vr3[k] for k in inputs], list(inputs.values()))
    s2 = slave()
    s2.setupExperiment(startTime=0.0)
    s2.enterInitializationMode()
    s2.exitInitializationMode()
    for k in range(50):
        w, dw = paper_spin_up(k * H, omega=20.0)
        s2.setReal([vr["omega_2"], vr["domega_2"]], [float(w), float(dw)])
        s2.doStep(k * H, H)
    s2.setReal([vr[k] for k in inputs], list(inputs.values()))
    jacobian3 = np.array([s.getDirectionalDerivative([vr3[o] for o in outs], [vr3[i]], [1.0])
                          for i in ins]).T
    jacobian2 = np.array([s2.getDirectionalDerivative([vr[o] for o in outs], [vr[i]], [1.0])
                          for i in ins]).T
    np.testing.assert_array_equal(jacobian3, jacobian2)
    assert np.abs(jacobian3[:3]).max() > 0.0 and np.all(jacobian3[3] == 0.0)  # tip: no feedthrough
    for r, o in enumerate(outs):
        row = s.getAdjointDerivative([vr3[o]], [vr3[i] for i in ins], [1.0], nSensitivity=len(ins))
        np.testing.assert_array_equal(row, jacobian3[r])


def test_state_round_trip_and_serialization_replay_bit_for_bit(slave3, vr3):
    s = slave3()
    s.vr = vr3
    initialize3(s, n_elements_length=6, n_elements_width=2)
    run3(s, vr3, 0.0, 50)
    state = s.getFMUState()
    blob = s.serializeFMUState(state)
    first = run3(s, vr3, 0.5, 50)
    # In the same instance.
    s.setFMUState(state)
    np.testing.assert_array_equal(run3(s, vr3, 0.5, 50), first)
    s.freeFMUState(state)
    # In a fresh instance with default parameters: the state carries its parameters and its
    # phase (Step Mode), so it continues stepping without initialization.
    t = slave3("fresh")
    t.vr = vr3
    restored = t.deserializeFMUState(blob)
    t.setFMUState(restored)
    assert t.getUInt64([vr3["n_elements_length"]]) == [6]
    assert t.getFloat64([vr3["time"]]) == [0.5]
    np.testing.assert_array_equal(run3(t, vr3, 0.5, 50), first)
    # A corrupt blob is refused with a message.
    bad = bytearray(blob)
    bad[len(bad) // 2] ^= 0x5A
    with pytest.raises(FMICallException):
        t.deserializeFMUState(bytes(bad))
    assert any("FMU state" in m for m in t.log.errors()), t.log.messages


def test_reset_replays_the_run(slave3, vr3):
    s = slave3()
    s.vr = vr3
    initialize3(s, thickness=0.003)
    first = run3(s, vr3, 0.0, 60)
    s.terminate()
    s.reset()
    assert s.getFloat64([vr3["thickness"]]) == [0.0025]
    initialize3(s, thickness=0.003)
    np.testing.assert_array_equal(run3(s, vr3, 0.0, 60), first)


def test_two_instances_interleaved(slave3, vr3):
    a, b = slave3("a"), slave3("b")
    for s in (a, b):
        s.vr = vr3
    initialize3(a)
    initialize3(b, dynamic_stiffening=False)
    ra, rb = [], []
    for k in range(40):
        ra.append(run3(a, vr3, k * H, 1)[0])
        rb.append(run3(b, vr3, k * H, 1, omega=10.0)[0])
    c = slave3("c")
    c.vr = vr3
    initialize3(c)
    np.testing.assert_array_equal(run3(c, vr3, 0.0, 40), np.array(ra))
    assert not np.array_equal(np.array(ra), np.array(rb))


def test_illegal_calls_terminate_and_reset_recovers(slave3, vr3):
    s = slave3()
    s.vr = vr3
    with pytest.raises(FMICallException):
        s.doStep(0.0, H)
    assert any("fmi3DoStep: illegal call sequence (the instance is in Instantiated)" in m
               for m in s.log.errors()), s.log.messages
    # fmi3Error enters Terminated: getters still work, setters do not.
    assert s.getFloat64([vr3["omega_1"]]) == [0.0]
    with pytest.raises(FMICallException):
        s.setFloat64([vr3["omega_1"]], [1.0])
    s.reset()
    initialize3(s)
    run3(s, vr3, 0.0, 2)
    # Event Mode, Configuration Mode misuse, Model Exchange and clocks are refused with a
    # reason.
    with pytest.raises(FMICallException):
        s.enterEventMode()
    assert "no Event Mode" in s.log.errors()[-1]
    # Configuration Mode: only from Instantiated, and only the structural parameters in it.
    s.reset()
    initialize3(s)
    with pytest.raises(FMICallException):
        s.enterConfigurationMode()
    assert "fmi3EnterConfigurationMode: illegal call sequence" in s.log.errors()[-1], \
        s.log.messages
    s.reset()
    s.enterConfigurationMode()
    with pytest.raises(FMICallException):
        s.setFloat64([vr3["thickness"]], [0.003])
    assert "thickness is not a structural parameter" in s.log.errors()[-1], s.log.messages
    # Clocks: none, said so.
    s.reset()
    initialize3(s)
    with pytest.raises(FMICallException):
        s.fmi3GetIntervalDecimal(s.component, None, 0, None, None)
    assert "no clocks" in s.log.errors()[-1], s.log.messages
    # Model Exchange: instantiation refused (NULL), with the reason logged.
    log = Log()
    me = FMU3Model(guid=s.guid, unzipDirectory=s.unzipDirectory,
                   modelIdentifier=s.modelIdentifier, instanceName="me")
    with pytest.raises(Exception, match="Failed to instantiate"):
        me.instantiate(logMessage=log.callback)
    assert "Co-Simulation FMU only" in log.errors()[-1], log.messages


def test_bad_input_is_refused_with_a_message(slave3, vr3, md3, unzip3):
    s = slave3()
    s.vr = vr3
    initialize3(s)
    with pytest.raises(FMICallException):
        s.setFloat64([vr3["omega_2"]], [float("nan")])
    assert "omega_2" in s.log.errors()[-1]
    s.reset()
    # Types: the enumeration goes through Int64, not Int32; Int32 variables not through Int64.
    with pytest.raises(FMICallException):
        s.getInt32([vr3["discretization"]])
    assert "fmi3GetInt64" in s.log.errors()[-1]
    s.reset()
    assert s.getInt64([vr3["discretization"]]) == [1]
    s.setInt64([vr3["discretization"]], [2])
    assert s.getInt64([vr3["discretization"]]) == [2]
    with pytest.raises(FMICallException):
        s.getFloat32([vr3["tip_u3"]])
    assert "Float64" in s.log.errors()[-1]
    s.reset()
    with pytest.raises(FMICallException):
        s.setFloat64([vr3["time"]], [1.0])
    s.reset()
    # A parameter out of range fails at fmi3ExitInitializationMode, naming it.
    s.enterInitializationMode(startTime=0.0)
    s.setFloat64([vr3["poisson_ratio"]], [0.7])
    with pytest.raises(FMICallException):
        s.exitInitializationMode()
    assert "poisson_ratio" in s.log.errors()[-1]
    # Derivatives: the knowns must be inputs.
    s.reset()
    initialize3(s)
    with pytest.raises(FMICallException):
        s.getDirectionalDerivative([vr3["root_force_1"]], [vr3["thickness"]], [1.0])
    assert "not an input" in s.log.errors()[-1]
    # A wrong instantiation token and Event Mode requests are refused at instantiation.
    bad = FMU3Slave(guid="{not-the-token}", unzipDirectory=unzip3,
                    modelIdentifier=md3.coSimulation.modelIdentifier, instanceName="bad")
    log = Log()
    with pytest.raises(Exception):
        bad.instantiate(logMessage=log.callback)
    assert "instantiationToken" in log.errors()[-1]
    log2 = Log()
    with pytest.raises(Exception):
        slave3_event = FMU3Slave(guid=md3.guid, unzipDirectory=unzip3,
                                 modelIdentifier=md3.coSimulation.modelIdentifier,
                                 instanceName="events")
        slave3_event.instantiate(logMessage=log2.callback, eventModeUsed=True)
    assert "Event Mode" in log2.errors()[-1]


def test_deflection_u3_is_the_deformed_plate_on_the_configured_mesh(slave3, vr3, md3):
    """The array output through fmpy: sized by the structural parameters set in Configuration
    Mode, its corners at the tip are the tip outputs, the root is clamped, and simulate_fmu
    records it with the shape of the default mesh."""
    (array,) = [v for v in md3.modelVariables if v.name == "deflection_u3"]
    assert array.shape == (8, 4, 4)
    s = slave3()
    s.vr = vr3
    nx, ny = 6, 2
    initialize3(s, n_elements_length=nx, n_elements_width=ny)
    run3(s, vr3, 0.0, 50)
    values = s.getFloat64([vr3["tip_u3_corner_pos"], array.valueReference,
                           vr3["tip_u3_corner_neg"]], nValues=4 * nx * ny + 2)
    u3 = np.array(values[1:-1]).reshape(nx, ny, 4)
    assert values[0] != 0.0
    assert u3[nx - 1, ny - 1, 2] == values[0] and u3[nx - 1, 0, 1] == values[-1]
    assert np.all(u3[0, :, 0] == 0.0) and np.all(u3[0, :, 3] == 0.0)
    # The node grid from the corners: each element's first corner, plus the far edges.
    grid = np.zeros((nx + 1, ny + 1))
    grid[:nx, :ny] = u3[:, :, 0]
    grid[nx, :ny] = u3[nx - 1, :, 1]
    grid[:, ny] = np.append(u3[:, ny - 1, 3], u3[nx - 1, ny - 1, 2])
    np.testing.assert_array_equal(grid[1:, 1:], u3[:, :, 2])
    result = simulate_fmu(FMU3, stop_time=0.2, output_interval=0.1,
                          output=["tip_u3_corner_pos", "deflection_u3"])
    assert result["deflection_u3"].shape == (3, 8, 4, 4)
    np.testing.assert_array_equal(result["deflection_u3"][:, 7, 3, 2],
                                  result["tip_u3_corner_pos"])


def test_simulate_fmu_sets_the_mesh_in_instantiated_as_fmi2_does():
    """fmpy's simulate_fmu sets every start value right after instantiation, without
    Configuration Mode: the structural parameters are taken there, and the run equals the FMI 2
    FMU's with the same mesh bit for bit. Recording deflection_u3 on that mesh is refused with
    its size (fmpy sizes it from the description's start values)."""
    mesh = {"n_elements_length": 6, "n_elements_width": 2}
    sig = spin_up_input(stop=1.0)
    outs = ["tip_u3", "root_moment_2"]
    r2 = simulate_fmu(FMU, stop_time=1.0, output_interval=H, input=sig, output=outs,
                      start_values=mesh)
    r3 = simulate_fmu(FMU3, stop_time=1.0, output_interval=H, input=sig, output=outs,
                      start_values=mesh)
    assert np.abs(r3["tip_u3"]).max() > 0.0
    for o in outs:
        np.testing.assert_array_equal(r3[o], r2[o])
    with pytest.raises(FMICallException):
        simulate_fmu(FMU3, stop_time=0.02, output_interval=H, start_values=mesh)
