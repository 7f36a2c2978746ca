"""examples/panels.py: a sandwich panel's equivalent orthotropic layer, against the sandwich's
closed-form stiffness and, through FlexPlate.fmu, against the cantilever beam's frequency."""

import math
import os
import subprocess
import sys

import pytest
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException

from conftest import ROOT, dominant_frequency, pulse_response

sys.path.insert(0, os.path.join(ROOT, "examples"))
from panels import sandwich_areal_density, sandwich_equivalent_layer  # noqa: E402

BETA1 = 1.875104068711961  # first root of cos b cosh b = -1


def q_of(e1, e2, g12, nu12):
    """The orthotropic layer's Q (docs/PANELS.md), written out again here: (Q11, Q22, Q12, Q66)."""
    d = 1.0 - nu12 * nu12 * e2 / e1
    return (e1 / d, e2 / d, nu12 * e2 / d, g12)


def layer_q(layer):
    return q_of(layer["modulus_1"], layer["modulus_2"], layer["shear_modulus_12"],
                layer["poisson_ratio_12"])


@pytest.mark.parametrize("faces", [
    # CFRP faces on a thick core; aluminium faces (isotropic, G = E / 2.6) on a thin one.
    (0.25e-3, 20e-3, 1.2e11, 8e9, 4.5e9, 0.3),
    (0.5e-3, 5e-3, 7e10, 7e10, 7e10 / 2.6, 0.3),
])
def test_equivalent_layer_has_the_sandwich_a_and_d(faces):
    t_f, t_c, e1, e2, g12, nu12 = faces
    layer = sandwich_equivalent_layer(*faces)
    assert layer["material"] == 2
    h = layer["thickness"]
    q_face = q_of(e1, e2, g12, nu12)
    q_layer = layer_q(layer)
    for i, name in enumerate(("11", "22", "12", "66")):
        a_sandwich = 2.0 * q_face[i] * t_f
        d_sandwich = q_face[i] * ((t_c + 2.0 * t_f) ** 3 - t_c ** 3) / 12.0
        a_layer, d_layer = q_layer[i] * h, q_layer[i] * h ** 3 / 12.0
        assert abs(a_layer / a_sandwich - 1.0) < 1e-12, (name, a_layer, a_sandwich)
        assert abs(d_layer / d_sandwich - 1.0) < 1e-12, (name, d_layer, d_sandwich)
    # Thin faces: h → sqrt(3) t_c (faces at ±t_c/2 carry all the bending).
    assert t_c * math.sqrt(3.0) < h < (t_c + 2 * t_f) * math.sqrt(3.0)


def test_refuses_what_is_not_a_sandwich():
    with pytest.raises(ValueError):
        sandwich_equivalent_layer(0.0, 0.02, 1e11, 1e10, 5e9, 0.3)
    with pytest.raises(ValueError):
        sandwich_equivalent_layer(1e-3, 0.02, 1e10, 1e11, 5e9, 0.5)  # nu12^2 E2/E1 = 2.5


def test_areal_density_is_faces_and_core():
    assert abs(sandwich_areal_density(0.25e-3, 20e-3, 1600.0, 50.0) - (0.8 + 1.0)) < 1e-12


def test_example_prints_the_fmu_parameters():
    p = subprocess.run([sys.executable, os.path.join(ROOT, "examples", "panels.py")],
                       capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    names = [line.split(" = ")[0] for line in p.stdout.splitlines()]
    assert names == ["material", "thickness", "modulus_1", "modulus_2", "shear_modulus_12",
                     "poisson_ratio_12", "areal_density"]


def test_sandwich_wing_first_frequency_is_the_d11_beam(fmu_path):
    # ν12 = 0 (the beam limit: the cylindrical mode is exact for any D22, D66), CFRP-like faces
    # stiff along the span, a 3 m × 1 m wing: ω1 = 1.87510² sqrt(D11 / (ρ L⁴)) with the
    # sandwich's own D11 = E_f1 ((t_c + 2 t_f)³ - t_c³) / 12 and areal density.
    t_f, t_c, e_f1 = 0.25e-3, 20e-3, 1.2e11
    layer = sandwich_equivalent_layer(t_f, t_c, e_f1, 8e9, 4.5e9, 0.0)
    rho = sandwich_areal_density(t_f, t_c, 1600.0, 50.0)
    length = 3.0
    d11 = e_f1 * ((t_c + 2 * t_f) ** 3 - t_c ** 3) / 12.0
    expected = BETA1 ** 2 * math.sqrt(d11 / (rho * length ** 4))
    start = dict(layer, areal_density=rho, length=length, width=1.0, max_internal_step=0.002)
    res = pulse_response(fmu_path, 10.0, 0.005, start)
    f = dominant_frequency(res["time"], res["tip_u3"])
    print(f"sandwich wing: h = {layer['thickness']:.5f} m, E1 = {layer['modulus_1']:.4e} Pa; "
          f"first frequency {f:.4f} rad/s, D11 beam {expected:.4f} rad/s ({f / expected - 1:+.1e})")
    # Measured -1.7e-4 (the 8x4 mesh and the zero-crossing estimate); bound 1e-3.
    assert abs(f / expected - 1.0) < 1e-3


@pytest.mark.parametrize("name, start, valid", [
    # nu12^2 E2/E1 = 2.5: |nu12| < sqrt(E1/E2) = 0.316...
    ("poisson_ratio_12", dict(material=2, modulus_1=1e10, modulus_2=1e11, poisson_ratio_12=0.5),
     "(-0.31622776601683794, 0.31622776601683794), |poisson_ratio_12| < "
     "sqrt(modulus_1 / modulus_2)"),
    ("shear_modulus_12", dict(material=2, shear_modulus_12=0.0), "(0, inf) Pa"),
], ids=["poisson_ratio_12", "shear_modulus_12"])
def test_fmu_refuses_an_impossible_layer_naming_it(fmu_path, name, start, valid):
    """Refused at initialization, the message naming the variable and its valid range."""
    messages = []

    def logger(env, instance, status, category, message):
        messages.append((status, message.decode()))

    with pytest.raises(FMICallException):
        simulate_fmu(fmu_path, stop_time=0.1, output_interval=0.01, start_values=start,
                     output=["tip_u3"], logger=logger)
    errors = [m for st, m in messages if st == 3]
    assert errors, messages
    print(errors[-1])
    assert f"parameter {name} " in errors[-1] and valid in errors[-1], errors[-1]
