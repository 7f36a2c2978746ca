"""Modal damping through the packaged FMUs (fmpy): after a pulse, the decay envelope of the tip's
free vibration gives the damping ratio set as `damping_ratio`. Independent numbers: the ratio
is the parameter's, the estimate is read off the tip's peaks (a least-squares line through
their logarithms, the frequency from the zero crossings)."""

import math

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import dominant_frequency, inputs, pulse_response


def peaks(t, u):
    """The positive maxima of the sampled u, each from a parabola through its three samples."""
    i = np.nonzero((u[1:-1] > 0.0) & (u[1:-1] > u[:-2]) & (u[1:-1] >= u[2:]))[0] + 1
    a, b, c = u[i - 1], u[i], u[i + 1]
    shift = 0.5 * (a - c) / (a - 2.0 * b + c)
    return t[i] + shift * (t[1] - t[0]), b - 0.25 * (a - c) * shift


def damping_ratio_of(t, u, t_from):
    """ζ of the dominant mode of u after t_from: its peaks fall like exp(−ζωt), so the slope
    −σ of ln(peak) against t and the damped frequency ω_d give ζ = σ/sqrt(σ² + ω_d²)."""
    m = t >= t_from
    tp, up = peaks(t[m], u[m])
    sigma = -np.polyfit(tp, np.log(up), 1)[0]
    wd = dominant_frequency(t, u, t_from)
    return sigma / math.hypot(sigma, wd)


@pytest.mark.parametrize("version", ["fmi2", "fmi3"])
def test_tip_decay_after_a_pulse_gives_the_damping_ratio(request, version):
    fmu = request.getfixturevalue("fmu_path" if version == "fmi2" else "fmu3_path")
    zeta = 0.02
    # The trapezoidal rule (no numerical damping) at 1 ms; the pulse of domega_2 excites the
    # first and the second bending modes, the second (ζω 6× the first's) has decayed to a few
    # 1e-3 of the tip's amplitude by t = 1 s.
    res = pulse_response(fmu, 10.0, 0.002, {"damping_ratio": zeta, "spectral_radius": 1.0,
                                            "max_internal_step": 0.001})
    got = damping_ratio_of(res["time"], res["tip_u3"], 1.0)
    print(f"{version}: damping ratio from the tip's decay {got:.6f} (set {zeta})")
    # Measured 0.020005 (fmi2 and fmi3).
    assert abs(got / zeta - 1.0) < 0.03


def test_undamped_tip_does_not_decay(fmu_path):
    # The same estimate without damping: the envelope is flat (the estimator sees no damping
    # it was not given).
    res = pulse_response(fmu_path, 10.0, 0.002, {"spectral_radius": 1.0,
                                                 "max_internal_step": 0.001})
    got = damping_ratio_of(res["time"], res["tip_u3"], 1.0)
    print(f"undamped: damping ratio from the tip's decay {got:.2e}")
    # Measured 1.5e-6.
    assert abs(got) < 1e-3


def test_spacecraft_wing_decays_with_the_damping_ratio(spacecraft_fmu_path):
    # One wing on a huge hub (the plate clamped to a fixed base): a pulse of torque_2, then the
    # wing's tip decays with the clamped plate's first mode's ratio.
    hub = 1e6
    t = np.arange(5001) * 0.002
    names = [f"{q}_{i}" for q in ("torque", "force") for i in (1, 2, 3)]
    sig = np.zeros(len(t), dtype=[("time", np.float64)] + [(n, np.float64) for n in names])
    sig["time"] = t
    sig["torque_2"] = np.where(t < 0.05 - 1e-12, hub, 0.0)
    res = simulate_fmu(spacecraft_fmu_path, stop_time=10.0, output_interval=0.002, input=sig,
                       start_values={"damping_ratio": 0.01, "damping_ratio_1": 0.02,
                                     "n_plates": 1, "hub_mass": hub, "hub_inertia_11": hub,
                                     "hub_inertia_22": hub, "hub_inertia_33": hub,
                                     "spectral_radius": 1.0, "max_internal_step": 0.001},
                       output=["tip_u3_1"])
    got = damping_ratio_of(res["time"], res["tip_u3_1"], 1.0)
    print(f"FlexSpacecraft: damping ratio from the wing tip's decay {got:.6f} (mode 1: 0.02)")
    # Measured 0.020000.
    assert abs(got / 0.02 - 1.0) < 0.03
