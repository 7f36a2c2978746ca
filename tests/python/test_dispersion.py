"""examples/dispersion.py: the Monte-Carlo of slews on a two-worker LocalCluster (--quick), and
its runs against numbers computed here: the sampled parameters within their ranges about the
nominal gains and inertia computed from the wing's layup; zero-width dispersions identical to the
bit across workers, reused instances (fmi2Reset) and a fresh instance; the final attitude at the
commanded angle; the peak root stress over the peak hub acceleration growing with the tip mass
as the quasi-static root moment of the rigid wing does."""

import csv
import os
import shutil
import subprocess
import sys

import numpy as np
import pytest

from conftest import ROOT

sys.path.insert(0, os.path.join(ROOT, "examples"))
import dispersion  # noqa: E402  (in-process runs on the driver's own functions)

SCRIPT = os.path.join(ROOT, "examples", "dispersion.py")
# The design, from its description (examples/solar_array.py's docstring), not from its code.
BUS_J, MOUNT, SPAN, WIDTH = 300.0, 0.8, 2.0, 1.0
AREAL = 1.5 + 2 * 0.15e-3 * 1600.0 + 7e-3 * 37.0  # carried + two CFRP faces + honeycomb, kg/m²
TIP_M, TIP_J2 = 3.0, 0.025
ANGLE, BAND = 30.0, 5e-4  # deg


def rigid_j_tot(tip_mass):
    """J22 of the bus and both rigid wings (tip bodies at the tip, rotary inertia with the mass)."""
    r0, r1 = MOUNT, MOUNT + SPAN
    wing = AREAL * WIDTH * (r1 ** 3 - r0 ** 3) / 3.0
    return BUS_J + 2.0 * (wing + tip_mass * r1 ** 2 + TIP_J2 * tip_mass / TIP_M)


def run_script(out, *args):
    p = subprocess.run([sys.executable, SCRIPT, "--quick", "--workers", "2", "--out", str(out),
                        *args], cwd=ROOT, capture_output=True, text=True, timeout=600,
                       env=dict(os.environ, MPLBACKEND="Agg"))
    assert p.returncode == 0, p.stdout + p.stderr
    with open(os.path.join(out, "dispersion.csv")) as f:
        rows = list(csv.DictReader(f))
    with open(os.path.join(out, "dispersion_summary.txt")) as f:
        summary = f.read()
    return rows, summary


def test_quick_dispersion(spacecraft_fmu_path, tmp_path):
    rows, summary = run_script(tmp_path, "--fmu", spacecraft_fmu_path)
    assert len(rows) == 20 and [int(r["run"]) for r in rows] == list(range(20))
    assert os.path.getsize(tmp_path / "dispersion.png") > 20000
    f = {k: np.array([float(r[k]) for r in rows]) for k in dispersion.PARAMS}
    j0 = rigid_j_tot(TIP_M)
    kp0, kd0 = j0 * 0.5 ** 2, 2 * 0.7 * 0.5 * j0
    for k in ("hub_inertia_11", "hub_inertia_22", "hub_inertia_33"):
        assert np.all(np.abs(f[k] / BUS_J - 1) <= 0.1) and np.ptp(f[k]) > 0.05 * BUS_J
    assert np.all((f["damping_ratio"] >= 0.002) & (f["damping_ratio"] <= 0.02))
    assert np.all(np.abs(f["tip_mass"] / TIP_M - 1) <= 0.2) and np.ptp(f["tip_mass"]) > 0.3
    assert np.all(np.abs(f["kp"] / kp0 - 1) <= 0.2) and np.all(np.abs(f["kd"] / kd0 - 1) <= 0.2)
    assert np.ptp(f["kp"]) > 0.1 * kp0 and np.ptp(f["kd"]) > 0.1 * kd0
    # The rigid part: every slew ends at the commanded angle; settled ones within the band.
    final = np.array([float(r["final_attitude_deg"]) for r in rows])
    assert np.all(np.abs(final - ANGLE) < 10 * BAND), final
    settled = [r for r in rows if r["settling_time_s"]]
    assert settled, "no run settled"
    for r in settled:
        assert abs(float(r["final_attitude_deg"]) - ANGLE) <= BAND
        assert 0.0 <= float(r["settling_time_s"]) <= 30.0 - 10.0
    # The dispersed runs differ, and the peaks are those the slew produces (not zero).
    stress = np.array([float(r["peak_root_stress_Pa"]) for r in rows])
    err = np.array([float(r["peak_attitude_error_deg"]) for r in rows])
    assert np.all(stress > 0) and np.ptp(stress) > 0.01 * np.max(stress)
    assert np.all(err > 0) and np.all(err < 0.1 * ANGLE)
    # The summary's percentiles are those of the CSV, its worst case the largest stress.
    line = next(x for x in summary.splitlines() if "peak root stress [MPa]" in x)
    quoted = [float(x) for x in line.split("]")[1].split()]
    expected = np.percentile(stress * 1e-6, dispersion.PERCENTILES)
    assert np.allclose(quoted, expected, rtol=1e-3)
    assert f"run {int(np.argmax(stress))}:" in summary
    assert "workers: 2;" in summary and "runs/s per worker" in summary


def nominal_run(tip_mass=TIP_M, zeta=0.01):
    j0 = rigid_j_tot(TIP_M)
    return {"run": 0, "hub_inertia_11": BUS_J, "hub_inertia_22": BUS_J, "hub_inertia_33": BUS_J,
            "damping_ratio": zeta, "tip_mass": tip_mass, "kp": j0 * 0.25, "kd": 0.7 * j0}


@pytest.fixture(scope="module")
def extracted(spacecraft_fmu_path):
    from fmpy import extract, read_model_description
    d = extract(spacecraft_fmu_path)
    yield d, read_model_description(spacecraft_fmu_path)
    shutil.rmtree(d, ignore_errors=True)


def fresh_run(extracted, args, run):
    """One run on a new instance (fmpy's own callbacks), freed after it."""
    unzipdir, md = extracted
    sc = dispersion.Spacecraft(unzipdir, md, "fresh", dispersion.fmu_params(
        dispersion.base_params(args), run))
    try:
        history = dispersion.fly(sc, run, dispersion.slew_settings(args),
                                 dispersion.rigid_inertia(True), args.step)
    finally:
        sc.close()
    return dispersion.evaluate(run, history, dispersion.slew_settings(args), args.settle_band), \
        history


def test_zero_width_identical_to_the_bit(spacecraft_fmu_path, tmp_path, extracted):
    """Six runs, one per task, on two workers whose instances are reset between runs: every
    row's results equal, and equal to a fresh instance's run of the nominal parameters."""
    rows, _ = run_script(tmp_path, "--fmu", spacecraft_fmu_path, "--runs", "6", "--chunk-size",
                         "1", "--inertia-spread", "0", "--tip-mass-spread", "0",
                         "--gain-spread", "0", "--damping", "0.01", "0.01")
    for k in dispersion.PARAMS + dispersion.RESULTS:
        assert len({r[k] for r in rows}) == 1, (k, [r[k] for r in rows])
    args = dispersion.parse_args(["--quick"])
    run = dict({k: float(rows[0][k]) for k in dispersion.PARAMS}, run=0)
    assert run == pytest.approx(nominal_run(), rel=1e-12)  # the nominal design, no dispersion
    row, _ = fresh_run(extracted, args, run)
    for k in dispersion.RESULTS:
        assert rows[0][k] == dispersion.fmt(row[k]), k


def test_root_stress_scales_with_the_tip_mass(extracted):
    """A slow slew (30° in 30 s: accelerations at 0.21 rad/s against a first frequency above
    4 rad/s, a dynamic part (ω/ω1)² below 0.3 %) loads the wing quasi-statically: the root
    moment is the hub's angular acceleration α times ρW(R L²/2 + L³/3) + m (R + L) L + J2 (the
    wing and its tip body, rigid, about the root). The root stress's least-squares slope
    against |α| over the slew, at tip masses 0, 3 and 6 kg, in that ratio within 2 % (the rest:
    the tip's point load and the wing's distributed one spread differently across the root)."""
    args = dispersion.parse_args(["--slew-time", "30", "--stop-time", "30"])
    a = AREAL * WIDTH * (MOUNT * SPAN ** 2 / 2 + SPAN ** 3 / 3)
    slopes = {}
    for m in (0.0, 3.0, 6.0):
        _, h = fresh_run(extracted, args, nominal_run(tip_mass=m))
        stress, alpha = np.maximum(h[:, 7], h[:, 8]), np.abs(h[:, 6])
        moment = a + m * (MOUNT + SPAN) * SPAN + TIP_J2 * m / TIP_M
        slopes[m] = np.dot(stress, alpha) / np.dot(alpha, alpha) / moment
    for m in (3.0, 6.0):
        assert slopes[m] / slopes[0.0] == pytest.approx(1.0, abs=0.02), slopes
    # The lever arm L instead of R + L (or no tip body) would be 18 % (63 %) off at 3 kg.
    assert (a + 3 * SPAN ** 2) / (a + 3 * (MOUNT + SPAN) * SPAN) < 0.85


def test_reused_instance_after_other_parameters(extracted, spacecraft_fmu_path):
    """The worker's path (one instance, fmi2Reset, new parameters) against fresh instances:
    a run after a different one gives the fresh instance's numbers to the bit."""
    args = dispersion.parse_args(["--quick", "--stop-time", "12"])
    from sweep import cached_fmu, fmu_identity  # the worker's extraction, in this process
    with open(spacecraft_fmu_path, "rb") as f:
        data = f.read()
    ident = fmu_identity(spacecraft_fmu_path)
    unzipdir, _, md = cached_fmu(ident, data)
    settings, base = dispersion.slew_settings(args), dispersion.base_params(args)
    runs = [nominal_run(tip_mass=2.5, zeta=0.003), nominal_run(tip_mass=3.5, zeta=0.015)]
    reused = []
    try:
        for run in runs:
            sc = dispersion.spacecraft_for(ident, unzipdir, md, dispersion.fmu_params(base, run))
            h = dispersion.fly(sc, run, settings, dispersion.rigid_inertia(True), args.step)
            reused.append(dispersion.evaluate(run, h, settings, args.settle_band))
    finally:
        dispersion.release_instances()
    for run, row in zip(runs, reused):
        fresh, _ = fresh_run(extracted, args, run)
        assert row == fresh
    assert reused[0]["peak_root_stress_Pa"] != reused[1]["peak_root_stress_Pa"]
