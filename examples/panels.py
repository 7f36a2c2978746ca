"""A honeycomb sandwich panel as the one orthotropic layer FlexPlate takes (docs/PANELS.md).

Two identical face sheets (thickness t_f, engineering constants E_f1, E_f2, G_f12, nu_f12 in the
plate axes b1, b2) on a core of thickness t_c that carries transverse shear only. The sandwich's
membrane and bending stiffness are

    A = 2 t_f Q_f,    D = Q_f ((t_c + 2 t_f)^3 - t_c^3) / 12,

with Q_f the faces' plane-stress stiffness. A layer of thickness h and stiffness Q has A = Q h
and D = Q h^3 / 12, so h = sqrt(12 D11 / A11) and Q = A / h reproduce both; since A and D are
the same multiple of Q_f here, the layer's constants are the faces' scaled by 2 t_f / h (the
Poisson's ratio unchanged). The mass is the sandwich's own: `sandwich_areal_density`.

    python examples/panels.py      # the FMU parameters of an example CFRP/aluminium wing
"""

import math


def reduced_stiffness(e1, e2, g12, nu12):
    """Plane-stress Q of an orthotropic layer: (Q11, Q22, Q12, Q66), nu21 = nu12 E2 / E1."""
    nu21 = nu12 * e2 / e1
    denominator = 1.0 - nu12 * nu21
    q22 = e2 / denominator
    return (e1 / denominator, q22, nu12 * q22, g12)


def sandwich_equivalent_layer(t_face, t_core, face_modulus_1, face_modulus_2,
                              face_shear_modulus_12, face_poisson_ratio_12):
    """The FMU parameters (material, thickness, modulus_1, modulus_2, shear_modulus_12,
    poisson_ratio_12) of the orthotropic layer with the membrane stiffness A and the bending
    stiffness D of the sandwich of two face sheets of thickness `t_face` [m] on a core of
    thickness `t_core` [m] (the core's in-plane stiffness neglected). `areal_density` is not
    among them: it is the sandwich's own (`sandwich_areal_density`)."""
    if not (t_face > 0.0 and t_core >= 0.0):
        raise ValueError(f"need t_face > 0 and t_core >= 0, not {t_face}, {t_core}")
    if face_poisson_ratio_12 ** 2 * face_modulus_2 / face_modulus_1 >= 1.0:
        raise ValueError("face sheets: need nu12^2 E2 / E1 < 1")
    # D / A = ((t_c + 2 t_f)^3 - t_c^3) / (24 t_f) in every direction, so h = sqrt(12 D / A).
    total = t_core + 2.0 * t_face
    h = math.sqrt((total ** 3 - t_core ** 3) / (2.0 * t_face))
    scale = 2.0 * t_face / h  # Q_layer = A / h = scale * Q_face
    return {
        "material": 2,
        "thickness": h,
        "modulus_1": scale * face_modulus_1,
        "modulus_2": scale * face_modulus_2,
        "shear_modulus_12": scale * face_shear_modulus_12,
        "poisson_ratio_12": face_poisson_ratio_12,
    }


def sandwich_areal_density(t_face, t_core, face_density, core_density):
    """Mass per unit area [kg/m^2] of the sandwich (face and core densities in kg/m^3; add the
    adhesive and the inserts as they apply)."""
    return 2.0 * t_face * face_density + t_core * core_density


def main():
    # CFRP face sheets 0.25 mm (stiff along the span b1), 20 mm aluminium honeycomb.
    faces = dict(t_face=0.25e-3, t_core=20e-3, face_modulus_1=1.2e11, face_modulus_2=8e9,
                 face_shear_modulus_12=4.5e9, face_poisson_ratio_12=0.3)
    layer = sandwich_equivalent_layer(**faces)
    layer["areal_density"] = sandwich_areal_density(0.25e-3, 20e-3, 1600.0, 50.0)
    for name, value in layer.items():
        print(f"{name} = {value:.6g}")


if __name__ == "__main__":
    main()
