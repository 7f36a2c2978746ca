"""examples/solar_array.py in --quick mode against numbers computed here: the Euler-Bernoulli
cantilever with a tip body (frequency equation solved as a determinant), its Southwell
coefficient (Rayleigh quotient of the centrifugal tension), and the rigid body's inertia and
angular momentum."""

import math
import os
import sys

import numpy as np
from scipy.integrate import quad
from scipy.optimize import brentq

from conftest import ROOT
from test_examples import read_csv, run_example

sys.path.insert(0, os.path.join(ROOT, "examples"))
import solar_array as design  # noqa: E402  (the design's inputs only: faces, core, tip body, hub)


def beam_basis(lam, x, derivative):
    """The derivative-th derivative in ξ of (cos, sin, cosh, sinh)(λξ)."""
    c, s, ch, sh = math.cos(lam * x), math.sin(lam * x), math.cosh(lam * x), math.sinh(lam * x)
    rows = [(c, s, ch, sh), (-s, c, sh, ch), (-c, -s, ch, sh), (s, -c, sh, ch)]
    return lam ** derivative * np.array(rows[derivative])


def boundary_matrix(lam, mu, j):
    """Clamped at ξ = 0; at ξ = 1 a tip body of mass ratio μ = m/(ρWL) and rotary inertia
    ratio j = J/(ρWL³): φ''' = −μλ⁴φ and φ'' = jλ⁴φ' (the boundary terms of Hamilton's
    principle with ½mẇ² + ½Jẇ'² at the tip)."""
    return np.array([beam_basis(lam, 0.0, 0), beam_basis(lam, 0.0, 1),
                     beam_basis(lam, 1.0, 3) + mu * lam ** 4 * beam_basis(lam, 1.0, 0),
                     beam_basis(lam, 1.0, 2) - j * lam ** 4 * beam_basis(lam, 1.0, 1)])


def first_lambda(mu, j):
    f = lambda lam: np.linalg.det(boundary_matrix(lam, mu, j)) / math.cosh(lam) ** 2  # noqa: E731
    grid = np.linspace(0.3, 4.0, 400)
    values = [f(x) for x in grid]
    i = next(k for k in range(len(grid) - 1) if values[k] * values[k + 1] < 0.0)
    return brentq(f, grid[i], grid[i + 1], xtol=1e-14)


def test_frequency_equation():
    # The determinant reproduces the bare cantilever's 1.87510 and, without rotary inertia, the
    # closed-form equation 1 + cos λ cosh λ + μλ(cos λ sinh λ − sin λ cosh λ) = 0.
    assert abs(first_lambda(0.0, 0.0) - 1.875104069) < 1e-8
    lam = first_lambda(0.7, 0.0)
    assert abs(1 + math.cos(lam) * math.cosh(lam) + 0.7 * lam * (
        math.cos(lam) * math.sinh(lam) - math.sin(lam) * math.cosh(lam))) < 1e-10


def southwell(lam, mu, j, r):
    """Rayleigh quotient of the centrifugal tension per Ω² (spin about a2, the wing along a1,
    root at r/L): ∫N φ'² / (∫φ² + μφ(1)² + jφ'(1)²), N(ξ) = r(1 − ξ) + (1 − ξ²)/2 + μ(r + 1)."""
    _, _, vt = np.linalg.svd(boundary_matrix(lam, mu, j))
    shape = vt[-1]

    def phi(x, d):
        return shape @ beam_basis(lam, x, d)
    tension = quad(lambda x: (r * (1 - x) + (1 - x * x) / 2 + mu * (r + 1)) * phi(x, 1) ** 2,
                   0.0, 1.0)[0]
    mass = (quad(lambda x: phi(x, 0) ** 2, 0.0, 1.0)[0] + mu * phi(1.0, 0) ** 2
            + j * phi(1.0, 1) ** 2)
    return tension / mass


def sandwich():
    """D11 [N m] from the face sheets at ±(t_c/2 ... t_c/2 + t_f) (not through the equivalent
    layer) and ρ [kg/m²]: faces, core and what the panel carries."""
    f = design.FACES
    e1, e2, nu = f["face_modulus_1"], f["face_modulus_2"], f["face_poisson_ratio_12"]
    q11 = e1 / (1.0 - nu * nu * e2 / e1)
    tc, tf = f["t_core"], f["t_face"]
    d11 = q11 * ((tc + 2 * tf) ** 3 - tc ** 3) / 12.0
    rho = 2 * tf * design.FACE_DENSITY + tc * design.CORE_DENSITY + design.CARRIED
    return d11, rho


def test_solar_array_quick(spacecraft_fmu_path, fmu_path, tmp_path):
    out = run_example("solar_array.py", "--fmu", spacecraft_fmu_path, "--plate-fmu", fmu_path,
                      "--out", str(tmp_path))
    assert "present - traditional" in out
    d11, rho = sandwich()
    length, width, tip = design.SPAN, design.WIDTH, design.TIP_BODY
    ratios = {"tip": (tip["tip_mass"] / (rho * width * length),
                      tip["tip_inertia_2"] / (rho * width * length ** 3)),
              "bare": (0.0, 0.0)}
    beam = {body: first_lambda(*ratios[body]) ** 2 / length ** 2 * math.sqrt(d11 / rho)
            for body in ratios}
    f = read_csv(tmp_path / "solar_array_frequencies.csv")
    fmu = {"tip" if flag else "bare": w
           for flag, w in zip(f["tip_body"], f["first_frequency_rad_s"])}
    # The wing clamped (FlexPlate, 8 x 4): within the plate effect of its 1 m width of the
    # Euler-Bernoulli beam of the sandwich's D11 (measured: -1.3 % with the 3 kg point body,
    # -0.6 % bare; 16 x 8 and 32 x 8 move them by 0.05 %); the tip body's share, the ratio of
    # the two (the beam's 0.516; a body the FMU ignored would give 1), to 0.64 %.
    for body in beam:
        assert abs(fmu[body] / beam[body] - 1.0) < 0.025, (body, fmu[body], beam[body])
    ratio = (fmu["tip"] / fmu["bare"]) / (beam["tip"] / beam["bare"])
    assert abs(ratio - 1.0) < 0.01, ratio

    angle = math.radians(30.0)
    for body in ("tip", "bare"):
        runs = {m: read_csv(tmp_path / f"solar_array_{m}_{body}.csv")
                for m in ("present", "traditional")}
        p, t = runs["present"], runs["traditional"]
        # Present against traditional for this slow slew: their stiffnesses differ by the
        # centrifugal tension's, K_s Ω² against ω1², K_s the Southwell coefficient computed here
        # (1.71 with the tip body, 1.82 bare, root at r/L = 0.4), Ω up to the slew's peak rate
        # 2 angle / T, ω1 the beam's. Measured: peak |Δ tip_u3| / peak |tip_u3| = 1.04 and
        # 1.29 K_s (Ω/ω1)² (5.4e-4 and 1.9e-4): nonzero, and of that order (the ringing's
        # frequencies differ by it, so the dynamic difference exceeds the quasi-static one).
        spin = 2.0 * angle / 10.0
        assert abs(np.max(np.abs(p["omega_2"])) / spin - 1.0) < 1e-3
        k_s = southwell(first_lambda(*ratios[body]), *ratios[body], design.MOUNT / length)
        expected = k_s * (spin / beam[body]) ** 2
        diff = np.max(np.abs(p["tip_u3_1"] - t["tip_u3_1"])) / np.max(np.abs(p["tip_u3_1"]))
        assert 0.5 * expected < diff < 2.0 * expected, (body, diff, expected)
        # The rigid body: the hub reaches the commanded 30 degrees, and its total inertia is
        # the closed form's. With no external torque but u, the angular momentum about a2 is
        # ∫u dt; integrated once more, J_tot θ(T) + (the wings' first moment of u3, below 1e-5
        # of it at T = 20 s) = ∫∫u: J_tot = 300 + 2 (ρW((r+L)³ − r³)/3 + m (r+x)² + J2) to 1e-5
        # (measured 1e-6; the tip body's rotary inertia J2 alone is 1.3e-4 of it).
        theta_end = angle + p["attitude_error"][-1]
        assert abs(theta_end / angle - 1.0) < 1e-4
        h, time = 0.01, p["time"]
        double = np.sum(p["torque_2"][:-1] * h * (time[-1] - time[:-1] - h / 2))
        r0, r1 = design.MOUNT, design.MOUNT + length
        j_wing = rho * width * (r1 ** 3 - r0 ** 3) / 3.0
        if body == "tip":
            j_wing += tip["tip_mass"] * (design.MOUNT + tip["tip_x"]) ** 2 + tip["tip_inertia_2"]
        j_tot = design.HUB["hub_inertia_22"] + 2.0 * j_wing
        assert abs(double / theta_end / j_tot - 1.0) < 1e-5, (body, double / theta_end, j_tot)
    assert (tmp_path / "solar_array.png").stat().st_size > 10_000
    assert "peak |err|" in (tmp_path / "solar_array_summary.txt").read_text()
