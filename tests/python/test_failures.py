"""FlexSpacecraft's refusals as docs/FAILURES.md lists them, seen from fmpy's FMU3Slave with a
logger: a bad hub parameter names its variable, a non-finite torque is refused and leaves the
instance in the error state with its outputs readable, a FlexPlate state is not taken."""

import math
import shutil

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi3 import FMU3Slave

from conftest import FMU3, SPACECRAFT_FMU3


class Log:
    def __init__(self):
        self.messages = []
        self.callback = lambda env, status, category, message: self.messages.append(
            (status, message.decode()))

    def errors(self):
        return [m for s, m in self.messages if s == 3]  # fmi3Error


@pytest.fixture
def make(spacecraft_fmu3_path, fmu3_path):
    made, dirs = [], []

    def instance(path=SPACECRAFT_FMU3):
        md = read_model_description(path)
        d = extract(path)
        dirs.append(d)
        s = FMU3Slave(guid=md.instantiationToken, unzipDirectory=d,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="failures")
        s.log = Log()
        s.instantiate(logMessage=s.log.callback)
        s.vr = {v.name: v.valueReference for v in md.modelVariables}
        made.append(s)
        return s

    yield instance
    for s in made:
        try:
            s.freeInstance()
        except Exception:
            pass
    for d in dirs:
        shutil.rmtree(d, ignore_errors=True)


def initialize(s, **reals):
    s.enterInitializationMode(startTime=0.0)
    for name, value in reals.items():
        s.setFloat64([s.vr[name]], [value])
    s.exitInitializationMode()


def test_a_hub_inertia_that_is_not_positive_definite_is_named(make):
    s = make()
    with pytest.raises(Exception):
        initialize(s, hub_inertia_12=6.0)  # J11 = J22 = 5: J11 J22 - J12^2 < 0
    (message,) = [m for m in s.log.errors() if "hub_inertia" in m]
    assert "hub_inertia_22" in message and "positive definite" in message
    s.reset()
    initialize(s)  # the defaults are valid


def test_a_non_finite_torque_is_refused_and_the_outputs_stay_readable(make):
    s = make()
    initialize(s)
    for k in range(10):
        s.setFloat64([s.vr["torque_2"]], [1.0])
        s.doStep(currentCommunicationPoint=0.01 * k, communicationStepSize=0.01)
    before = s.getFloat64([s.vr["omega_2"], s.vr["tip_u3_1"]])
    with pytest.raises(Exception):
        s.setFloat64([s.vr["torque_2"]], [math.nan])
    assert any("torque_2" in m and "finite" in m for m in s.log.errors()), s.log.messages
    # The error state: getters give the plate as it was; stepping is refused; reset leaves it.
    assert s.getFloat64([s.vr["omega_2"], s.vr["tip_u3_1"]]) == before
    with pytest.raises(Exception):
        s.doStep(currentCommunicationPoint=0.1, communicationStepSize=0.01)
    s.reset()
    initialize(s)


def test_a_flexplate_state_is_not_taken(make, fmu3_path):
    plate = make(FMU3)
    initialize(plate)
    blob = plate.serializeFMUState(plate.getFMUState())
    s = make()
    initialize(s)
    with pytest.raises(Exception):
        s.deserializeFMUState(blob)
    assert any("not a serialized FlexSpacecraft FMU state" in m for m in s.log.errors()), \
        s.log.messages
