"""Smoke tests of the three examples in --quick mode: they run and their outputs make physical
sense (compared against closed forms, not against stored results)."""

import csv
import math
import os
import subprocess
import sys

import numpy as np

from conftest import FMU, ROOT, first_frequency


def run_example(name, *args):
    p = subprocess.run([sys.executable, os.path.join(ROOT, "examples", name), "--quick", *args],
                       cwd=ROOT, capture_output=True, text=True, timeout=900,
                       env=dict(os.environ, MPLBACKEND="Agg"))
    assert p.returncode == 0, p.stdout + p.stderr
    return p.stdout


def read_csv(path):
    with open(path) as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    return {n: np.array([float(r[i]) for r in rows[1:]]) for i, n in enumerate(rows[0])}


def test_paper_spinup_quick(fmu_path, tmp_path):
    out = run_example("paper_spinup.py", "--fmu", fmu_path, "--out", str(tmp_path))
    assert "DIVERGED" in out  # traditional model at Omega = 20 rad/s
    for o in (10, 20):
        d = read_csv(tmp_path / f"spinup_{o}_present.csv")
        # The tip lags during the spin-up (u3 > 0) and stays small against the length.
        assert 0.0 < np.max(d["tip_u3"]) < 0.1
        # Root moment close to the rigid-plate value -J22 domega_2 (J22 = rho W L^3 / 3).
        j22 = 7.5 * 0.5 * 1.0 ** 3 / 3.0
        assert np.max(np.abs(d["root_moment_2"] - d["rigid"])) < 0.05 * j22 * 2 * o / 5.0
    with open(tmp_path / "spinup_20_traditional.csv") as f:
        assert f.readline().startswith("# run ended early")
        # The root stress peaks at the spin-up's largest angular acceleration (t = T/2) near
        # its quasi-static value 6 (1.11 rho L^3 (2 Omega / T) / 3) / h^2 (the clamped plate's
        # centreline factor; measured +2.2 % and +1.8 %).
        k = int(np.argmax(d["root_stress_max"]))
        assert abs(d["time"][k] - 2.5) < 0.1
        assert abs(d["root_stress_max"][k] / d["quasi_static"][0] - 1.0) < 0.05
        qs = 6.0 * 1.11 * 7.5 * (2.0 * o / 5.0) / 3.0 / 0.0025 ** 2
        assert abs(d["quasi_static"][0] / qs - 1.0) < 1e-12
    # The traditional model's root stress grows to divergence at Omega = 20 (quick run: to
    # 3.5 s), past ten times the present model's peak.
    trad = read_csv(tmp_path / "spinup_20_traditional.csv")
    present = read_csv(tmp_path / "spinup_20_present.csv")
    assert trad["root_stress_max"][-1] > 10.0 * np.max(present["root_stress_max"])
    for png in ("fig3_4_tip_present_vs_traditional.png", "fig5_6_fe_vs_assumed_modes.png",
                "root_moment.png", "root_stress.png", "deformed_plate.png"):
        assert (tmp_path / png).stat().st_size > 10_000
    # The deformed plate (FMI 3.0 FMU, deflection_u3 on a 16x8 mesh) at its largest tip deflection: its tip node is
    # the FMU's peak tip_u3 (8x4 mesh) to the mesh's convergence (within 0.2 %).
    nodes = np.genfromtxt(tmp_path / "deformed_10_present.csv", delimiter=",", names=True,
                          skip_header=1)
    tip = nodes["u3"][(nodes["x"] == nodes["x"].max()) & (nodes["y"] == 0.0)][0]
    peak = np.max(read_csv(tmp_path / "spinup_10_present.csv")["tip_u3"])
    assert abs(tip / peak - 1.0) < 2e-3, (tip, peak)


def test_campbell_quick(tmp_path):
    out = run_example("campbell.py", "--out", str(tmp_path))
    d = read_csv(tmp_path / "campbell_axis2.csv")
    w = d["omega"]
    # At rest every model has the plate's first frequency (closed form, lambda = 3.4392).
    assert abs(d["present_1"][0] / first_frequency() - 1) < 0.002
    # Traditional model about a2: lambda^2 = lambda_0^2 - gamma^2, divergence at omega = omega_1.
    y = d["traditional_1"] * np.abs(d["traditional_1"])
    i = int(np.nonzero((y[:-1] > 0) & (y[1:] <= 0))[0][0])
    wc = math.sqrt(w[i] ** 2 + (w[i + 1] ** 2 - w[i] ** 2) * y[i] / (y[i] - y[i + 1]))
    assert abs(wc / first_frequency() - 1) < 0.01, wc
    assert f"{wc:.3f}" in out
    # Present model stiffens with spin about both axes and never diverges.
    a3 = read_csv(tmp_path / "campbell_axis3.csv")
    for dd in (d, a3):
        assert np.all(np.diff(dd["present_gyro_1"]) > 0) and np.all(dd["present_gyro_1"] > 0)
    assert (tmp_path / "campbell.png").stat().st_size > 10_000


def test_attitude_control_quick(fmu_path, tmp_path):
    run_example("attitude_control.py", "--fmu", fmu_path, "--out", str(tmp_path))
    target = math.pi / 2
    finals = {}
    for model in ("present", "traditional", "rigid"):
        d = read_csv(tmp_path / f"attitude_{model}.csv")
        # The closed loop settles at the commanded 90 degrees ...
        assert abs(d["theta"][-1] - target) < 0.002 * target, model
        assert np.all(np.abs(d["theta"][d["time"] > 7.0] - target) < 0.01 * target), model
        assert abs(d["omega_2"][-1]) < 1e-3
        finals[model] = d
    # ... the slow slew barely bends the plate, and the flexible runs stay close to the rigid one.
    tip = np.max(np.abs(finals["present"]["tip_u3"]))
    assert 0.0 < tip < 0.01
    assert np.max(np.abs(finals["present"]["theta"] - finals["rigid"]["theta"])) < 0.01
    assert (tmp_path / "attitude_control.png").stat().st_size > 10_000


def test_spacecraft_quick(fmu_path, tmp_path):
    run_example("spacecraft.py", "--fmu", fmu_path, "--out", str(tmp_path))
    d = read_csv(tmp_path / "spacecraft.csv")
    # Two wings clamped at +-0.5 m along a1: J = 2 rho W ((r+L)^3 - r^3)/3 about a2, hub 3 J.
    j_wings = 2 * 7.5 * 0.5 * (1.5 ** 3 - 0.5 ** 3) / 3.0
    j_hub = 3.0 * j_wings
    t = d["time"]
    for model in ("present", "traditional", "rigid"):
        q = {k: d[f"{model}_{k}"] for k in ("attitude_error", "omega_2", "domega_2",
                                            "wheel_torque", "root_moment_2_sum",
                                            "tip_u3_wing_pos", "tip_u3_wing_neg")}
        # The loop is closed exactly: J_hub dw = u + the summed moment the FMUs report at dw.
        scale = np.max(np.abs(q["wheel_torque"]))
        assert np.max(np.abs(j_hub * q["domega_2"] - q["wheel_torque"]
                             - q["root_moment_2_sum"])) < 1e-9 * scale, model
        # The slew settles on the target.
        assert abs(q["attitude_error"][-1]) < math.radians(1e-3), model
        assert abs(q["omega_2"][-1]) < 1e-3, model
        if model == "rigid":
            # Rigid wings: the summed moment is -J_wings dw (closed form).
            assert np.allclose(q["root_moment_2_sum"], -j_wings * q["domega_2"], rtol=1e-12)
            rigid_error = np.max(np.abs(q["attitude_error"]))
            continue
        # The wings bend in opposite senses along a3: the one at +a1 lags towards +a3 while
        # the hub spins up about a2 (the paper's sense, u3 > 0), the one at -a1 towards -a3.
        pos, neg = q["tip_u3_wing_pos"], q["tip_u3_wing_neg"]
        assert np.max(np.abs(pos + neg)) < 1e-9 * np.max(np.abs(pos))
        early = t < 0.5
        assert np.max(pos[early]) > 1e-3 and np.min(neg[early]) < -1e-3
        # Flexibility shows: the summed moment departs from the rigid -J_wings dw.
        assert np.max(np.abs(q["root_moment_2_sum"] + j_wings * q["domega_2"])) > 0.05 * scale
    for model in ("present", "traditional"):
        assert np.max(np.abs(d[f"{model}_attitude_error"])) > 1.5 * rigid_error
    assert (tmp_path / "spacecraft.png").stat().st_size > 10_000


def test_linear_model_quick(fmu_path, tmp_path):
    out = run_example("linear_model.py", "--fmu", fmu_path, "--out", str(tmp_path))
    bode = read_csv(tmp_path / "linear_bode.csv")
    w = bode["w"]

    def resonance(model, omega):
        g = bode[f"{model}_{omega}_tip_u3_mag"]
        i = int(np.argmax(g))
        return w[i] if 0 < i < len(w) - 1 else None

    # At rest both models resonate at the plate's first frequency (closed form, 300 points
    # over two decades: 1.6 % apart); with spin the present model's first resonance moves up,
    # the traditional model's down (omega_1^2 - Omega^2) and away past omega_1 (divergence).
    f1 = first_frequency()
    for model in ("present", "traditional"):
        assert abs(resonance(model, 0) / f1 - 1) < 0.02, resonance(model, 0)
    assert resonance("present", 0) < resonance("present", 10) < resonance("present", 20)
    assert abs(resonance("traditional", 10) / math.sqrt(f1 ** 2 - 100.0) - 1) < 0.03
    assert resonance("traditional", 20) is None or resonance("traditional", 20) > 2 * f1
    poles = read_csv(tmp_path / "linear_poles.csv")
    diverged = poles["omega"][poles["traditional_max_real"] > 1e-6]
    assert abs(diverged[0] - f1) < 1.0 and np.all(poles["present_max_real"] < 1e-6)
    # The step response of the linear model beside the FMU's.
    step = read_csv(tmp_path / "linear_step.csv")
    peak = np.max(np.abs(step["tip_u3_linear"]))
    assert peak > 0 and np.max(np.abs(step["tip_u3_linear"] - step["tip_u3_fmu"])) < 0.01 * peak
    assert "linear model vs FMU" in out
    assert (tmp_path / "linear_model.png").stat().st_size > 10_000


def test_flex_spacecraft_quick(spacecraft_fmu_path, tmp_path):
    out = run_example("flex_spacecraft.py", "--fmu", spacecraft_fmu_path, "--out", str(tmp_path),
                      "--steps", "0.01,0.005", "--stop-time", "2")
    # Dynamic stiffening on a free hub: the present model spins past the first frequency
    # (12.57 rad/s at rest); the traditional one stalls below about 13 rad/s and its step is
    # refused once a tip passes the plate length (about 14.2 s), the state kept.
    d = read_csv(tmp_path / "flex_spacecraft_stiffening.csv")
    assert np.max(d["present_omega_2"]) > 15.0
    assert "traditional" in out and "(error)" in out
    assert np.max(d["traditional_omega_2"]) < 13.0
    # Torque 6 N m on the total inertia about a2 (hub 2.5 plus two wings of rho W L^3 / 3):
    # the rigid-body rate at 5 s, before the traditional wings soften.
    t = d["time"]
    i = np.searchsorted(t, 5.0)
    rigid = 6.0 / (2.5 + 2 * 7.5 * 0.5 / 3.0) * t[i]
    assert abs(d["present_omega_2"][i] - rigid) < 0.02 * rigid
    # The slew converges as the step shrinks: 10 ms within 20 % of 5 ms in the attitude error.
    errs = {}
    for ms in ("10", "5"):
        s = read_csv(tmp_path / f"flex_spacecraft_slew_{ms}ms.csv")
        errs[ms] = np.max(np.abs(s["attitude_error"]))
    assert abs(errs["10"] / errs["5"] - 1.0) < 0.2, errs


def test_spacecraft_linear_quick(spacecraft_fmu_path, tmp_path):
    out = run_example("spacecraft_linear.py", "--fmu", spacecraft_fmu_path, "--out", str(tmp_path))
    d = read_csv(tmp_path / "spacecraft_linear_bode.csv")
    w = d["w"]
    # Far below the wings' first pair the rest curve is the rigid body's 1/(J s), J = 5 + two
    # wings of rho W L^3 / 3 (7.5 kg m^2); the wings add ~2e-3 (w / 1 rad/s)^2 (1.7e-4 here).
    low = w < 0.3
    assert np.max(np.abs(d["abs_rest"][low] * w[low] * 7.5 - 1.0)) < 5e-4
    # The first zero at rest is the plate's clamped frequency (lambda = 3.4392,
    # docs/VERIFICATION.md).
    rest = [line for line in out.splitlines() if line.startswith("rest:")][0]
    first_zero = float(rest.split("zeros of torque_2->omega_2 [")[1].split(",")[0])
    assert abs(first_zero / first_frequency() - 1.0) < 2e-3, rest
    # The poles against the FMU's free response at the spin: nutation (a sine fit) and the
    # wings' antisymmetric bending (spectral peak); generalized-alpha's period error at 1 ms
    # internal steps is ~2e-5 at the bending (measured 2.3e-5 and 2.3e-5).
    for line in out.splitlines():
        if line.startswith("FMU at"):
            e = abs(float(line.rsplit("(", 1)[1].rstrip(")")))
            assert e < 2e-4, line
    assert sum(line.startswith("FMU at") for line in out.splitlines()) == 2
    assert (tmp_path / "spacecraft_linear.png").stat().st_size > 10_000
