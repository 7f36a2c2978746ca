#!/usr/bin/env python3
"""A solar-array wing on FlexSpacecraft: a honeycomb sandwich panel with a tip body, slewed.

The spacecraft: a bus of 500 kg with 300 kg m² about each axis (`hub_*`), two wings along ±a1
clamped 0.8 m from its centre of mass (`mount_position_1`, `n_plates` = 2). Each wing is one
2 m × 1 m honeycomb sandwich panel, its span (2 m) along b1:

- face sheets 0.15 mm of 0°-dominated CFRP: E_f1 = 100 GPa along the span, E_f2 = 30 GPa
  across, G_f12 = 5 GPa, ν_f12 = 0.3, 1600 kg/m³;
- a 7 mm aluminium honeycomb core (5052, 1/4"-0.0007, 37 kg/m³), its in-plane stiffness
  neglected and its transverse shear too (docs/PANELS.md's estimate: 0.02 % on the first
  frequency with G_c = 150 MPa);
- entered as the one orthotropic layer with the sandwich's A and D (examples/panels.py's
  `sandwich_equivalent_layer`): `material` = 2, h = 12.4 mm, E1 = 2.42 GPa, E2 = 0.727 GPa,
  G12 = 0.121 GPa, ν12 = 0.3 (D11 = 394 N m);
- `areal_density` 2.24 kg/m²: the panel's 0.74 (`sandwich_areal_density`) and 1.5 for what it
  carries, triple-junction cells with 0.1 mm cover glass and their adhesive (about 1.2),
  Kapton insulation, harness and inserts (about 0.3); their stiffness is neglected.

The tip body: 3 kg at the middle of the free edge (`tip_mass`, `tip_x` = 2 m, `tip_y` = 0), a
boom end (a magnetometer on its bracket, a 0.3 × 0.2 × 0.1 m box: `tip_inertia_1..3` = 0.0125,
0.025, 0.0325 kg m²), its centre of mass taken on the panel's mid-plane. It lowers the wing's
first frequency, clamped, from 1.84 Hz to 0.95 Hz; the frequencies are measured on the FlexPlate
FMU (the wing on a fixed hub) from the free vibration after a 0.05 s pulse of domega_2 (the mean
period between zero crossings of tip_u3).

The slew: 30° about a2 in 10 s (cycloidal: examples/spacecraft.py's `reference`), closed by a PD
controller at 0.5 rad/s (ζ 0.7) with the rigid-body feedforward J_tot θ̈_ref (J_tot: bus and both
rigid wings with their tip bodies about a2, 379 kg m², 332 without the tip bodies), stepped by
fmpy at 10 ms with examples/flex_spacecraft.py's wrapper and loop (`fly_slew`). Attitude and
rates do not feed through from the torque, so a plain sample-and-hold master closes the loop;
the feedforward is the reference's mean acceleration over each step, which the held torque
gives the rigid body exactly (the instantaneous θ̈_ref, held, lags by half a step: with it the
peak attitude errors were 0.016° and 0.013°, mostly that lag). The wings are undamped
(`rayleigh_*` = 0): their ringing decays through the controller only. Finite elements, 8 × 4
per wing (about 10 s for the four runs).

What it shows: the tip body makes the tip deflection 3.4 times larger (3.0 mm against 0.9 mm)
and the attitude error 9 times (0.0091° against 0.00098°), and slower to settle; the slew's
peak rate 0.105 rad/s is far below the first frequency ((Ω/ω1)² = 3.1e-4 with the tip body),
so the present model (dynamic_stiffening) and the traditional one agree to about that order
(5.3e-4 of the peak tip deflection, 6.3e-4 of the peak attitude error): dynamic stiffening does
not matter for this slew.

Writes to --out (default results/): solar_array_{present,traditional}_{tip,bare}.csv (time,
attitude error, torque_2, tip_u3_1, tip_u3_2, omega_2), solar_array_frequencies.csv,
solar_array.png (tip deflection, attitude error and the present − traditional tip difference
against time) and solar_array_summary.txt (peak attitude error, settling time, final error,
peak tip, first frequencies, present against traditional), the summary also printed.
--quick: 4 × 2 plates and a 20 s run (smoke tests); the frequencies keep the 8 × 4 mesh.
"""

from __future__ import annotations

import argparse
import math
import os
import shutil
import sys

import numpy as np

from attitude_control import settling_time
from flex_spacecraft import Spacecraft, fly_slew, write_csv
from panels import sandwich_areal_density, sandwich_equivalent_layer
from spacecraft import reference

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
DEFAULT_FMU = os.path.join(ROOT, "target", "fmu", "FlexSpacecraft.fmu")
DEFAULT_PLATE_FMU = os.path.join(ROOT, "target", "fmu", "FlexPlate.fmu")

FACES = dict(t_face=0.15e-3, t_core=7e-3, face_modulus_1=1.0e11, face_modulus_2=3.0e10,
             face_shear_modulus_12=5.0e9, face_poisson_ratio_12=0.3)
FACE_DENSITY, CORE_DENSITY = 1600.0, 37.0  # kg/m³
CARRIED = 1.5  # kg/m²: cells, cover glass, adhesive, insulation, harness, inserts
SPAN, WIDTH = 2.0, 1.0
TIP_BODY = dict(tip_mass=3.0, tip_inertia_1=0.0125, tip_inertia_2=0.025, tip_inertia_3=0.0325,
                tip_x=SPAN, tip_y=0.0)
HUB = dict(hub_mass=500.0, hub_inertia_11=300.0, hub_inertia_22=300.0, hub_inertia_33=300.0)
MOUNT = 0.8  # m from the centre of mass to each wing's root
CASES = [(model, body) for body in ("tip", "bare") for model in ("present", "traditional")]
COLUMNS = ["time", "attitude_error", "torque_2", "tip_u3_1", "tip_u3_2", "omega_2"]


def wing(tip_body):
    """The FMU parameters of one wing (FlexPlate's plate parameters, every wing identical)."""
    p = sandwich_equivalent_layer(**FACES)
    p["areal_density"] = CARRIED + sandwich_areal_density(
        FACES["t_face"], FACES["t_core"], FACE_DENSITY, CORE_DENSITY)
    p.update(length=SPAN, width=WIDTH)
    if tip_body:
        p.update(TIP_BODY)
    return p


def rigid_inertia(tip_body):
    """J22 about the centre of mass of the bus and both wings, rigid."""
    p = wing(tip_body)
    r0, r1 = MOUNT, MOUNT + SPAN
    j = p["areal_density"] * WIDTH * (r1 ** 3 - r0 ** 3) / 3.0
    if tip_body:
        j += p["tip_mass"] * (MOUNT + p["tip_x"]) ** 2 + p["tip_inertia_2"]
    return HUB["hub_inertia_22"] + 2.0 * j


def first_frequency(plate_fmu, params, stop_time=10.0, interval=0.002):
    """First frequency [rad/s] of the wing clamped to a fixed hub (FlexPlate): free vibration
    after a 0.05 s pulse of domega_2 = 1 rad/s², the mean period between upward zero crossings
    of tip_u3 (linearly interpolated) from 0.2 s on."""
    from fmpy import simulate_fmu
    t = np.arange(int(round(stop_time / interval)) + 1) * interval
    inputs = [f"{q}_{i}" for q in ("omega", "domega", "accel") for i in (1, 2, 3)]
    signal = np.zeros(len(t), dtype=[(n, np.float64) for n in ["time", *inputs]])
    signal["time"] = t
    signal["domega_2"] = np.where(t < 0.05 - 1e-12, 1.0, 0.0)
    r = simulate_fmu(plate_fmu, stop_time=stop_time, output_interval=interval, input=signal,
                     start_values=params, output=["tip_u3"])
    keep = r["time"] >= 0.2
    tt, u = r["time"][keep], r["tip_u3"][keep] - np.mean(r["tip_u3"][keep])
    i = np.nonzero((u[:-1] < 0.0) & (u[1:] >= 0.0))[0]
    crossings = tt[i] - u[i] * (tt[i + 1] - tt[i]) / (u[i + 1] - u[i])
    return 2.0 * math.pi * (len(crossings) - 1) / (crossings[-1] - crossings[0])


def slew(unzipdir, md, model, body, args):
    """One closed-loop slew; rows as COLUMNS."""
    params = dict(HUB, **wing(body == "tip"), n_plates=2, mount_position_1=MOUNT,
                  dynamic_stiffening=model == "present", discretization=args.discretization,
                  max_internal_step=args.step)
    if args.quick:
        params.update(n_elements_length=4, n_elements_width=2)
    sc = Spacecraft(unzipdir, md, f"{model}_{body}", params)
    rows = fly_slew(sc, rigid_inertia(body == "tip"), args, args.step, held_feedforward=True)
    sc.close()
    return rows


def summarize(runs, frequencies, args):
    angle = math.radians(args.angle)
    band = math.radians(args.settle_band)
    lines = [f"slew {args.angle:g} deg about a2 in {args.slew_time:g} s, PD {args.bandwidth:g} "
             f"rad/s with rigid-body feedforward, step {args.step * 1e3:g} ms, "
             f"{args.stop_time:g} s",
             "wing first frequency (clamped, FlexPlate pulse): "
             + ", ".join(f"{body} {w:.4f} rad/s = {w / (2 * math.pi):.4f} Hz"
                         for body, w in frequencies.items()),
             f"{'case':<18} {'J_tot [kg m2]':>13} {'peak |err| [deg]':>17} "
             f"{'settling [s]':>12} {'final err [deg]':>16} {'peak |tip| [mm]':>16}"]
    for (model, body), rows in runs.items():
        t, err = rows[:, 0], rows[:, 1]
        theta = err + np.array([reference(x, angle, args.slew_time)[0] for x in t])
        settled = settling_time(t, theta, angle, band)
        lines.append(f"{model + ' ' + body:<18} {rigid_inertia(body == 'tip'):13.2f} "
                     f"{math.degrees(np.max(np.abs(err))):17.3e} "
                     f"{'-' if settled is None else f'{settled - args.slew_time:.2f}':>12} "
                     f"{math.degrees(err[-1]):16.2e} {1e3 * np.max(np.abs(rows[:, 3])):16.4f}")
    lines.append(f"settling: after the slew's end, until |theta - {args.angle:g} deg| stays "
                 f"below {args.settle_band:g} deg")
    for body in ("tip", "bare"):
        present, traditional = runs["present", body], runs["traditional", body]
        peak = np.max(np.abs(present[:, [1, 3]]), axis=0)
        diff = np.max(np.abs(present[:, [1, 3]] - traditional[:, [1, 3]]), axis=0) / peak
        spin = np.max(np.abs(present[:, 5])) / frequencies[body]
        lines.append(f"{body}: present - traditional, peak |diff| / peak: attitude error "
                     f"{diff[0]:.2e}, tip {diff[1]:.2e}; (Omega_max / w1)^2 = {spin ** 2:.2e}")
    return "\n".join(lines)


def plot(runs, args, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(3, 1, figsize=(8, 8.5), sharex=True)
    colors = {"tip": "C0", "bare": "C1"}
    for (model, body), rows in runs.items():
        style = "-" if model == "present" else "--"
        label = f"{model}, {'with tip body' if body == 'tip' else 'no tip body'}"
        axes[0].plot(rows[:, 0], 1e3 * rows[:, 3], style, color=colors[body], label=label)
        axes[1].plot(rows[:, 0], np.degrees(rows[:, 1]), style, color=colors[body], label=label)
    for body in ("tip", "bare"):
        present, traditional = runs["present", body], runs["traditional", body]
        axes[2].plot(present[:, 0], 1e6 * (present[:, 3] - traditional[:, 3]), color=colors[body],
                     label="with tip body" if body == "tip" else "no tip body")
    for ax in axes:
        ax.axvline(args.slew_time, color="grey", lw=0.8, ls=":")
        ax.grid(True)
        ax.legend(fontsize=8)
    axes[0].set_ylabel("tip_u3 of the wing at +a1 [mm]")
    axes[1].set_ylabel("attitude error θ − θ_ref [deg]")
    axes[2].set_ylabel("tip_u3, present − traditional [µm]")
    axes[2].set_xlabel("t [s]")
    fig.suptitle(f"Two 2 m × 1 m sandwich wings on a 300 kg m² bus, {args.angle:g}° slew "
                 f"in {args.slew_time:g} s\n(the traditional model's dashed lines lie on the "
                 "present one's)", fontsize=11)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--fmu", default=DEFAULT_FMU, help="FlexSpacecraft FMU (FMI 2)")
    ap.add_argument("--plate-fmu", default=DEFAULT_PLATE_FMU,
                    help="FlexPlate FMU (FMI 2), for the wing's clamped frequency")
    ap.add_argument("--out", default=os.path.join(ROOT, "results"))
    ap.add_argument("--angle", type=float, default=30.0, help="slew angle about a2 [deg]")
    ap.add_argument("--slew-time", type=float, default=10.0, help="slew duration [s]")
    ap.add_argument("--stop-time", type=float, default=40.0, help="run length [s]")
    ap.add_argument("--bandwidth", type=float, default=0.5, help="PD bandwidth [rad/s]")
    ap.add_argument("--step", type=float, default=0.01, help="communication step [s]")
    ap.add_argument("--settle-band", type=float, default=5e-4,
                    help="settling band about the commanded angle [deg]")
    ap.add_argument("--discretization", type=int, default=1, choices=(1, 2, 3),
                    help="finite_elements (1), assumed_modes (2), fe_modes (3)")
    ap.add_argument("--quick", action="store_true", help="4x2 plates, 20 s (smoke tests)")
    args = ap.parse_args(argv)
    if args.quick:
        args.stop_time = min(args.stop_time, 20.0)
    for path in (args.fmu, args.plate_fmu):
        if not os.path.isfile(path):
            sys.exit(f"solar_array: {path} not found; build it with packaging/build_fmu.sh")
    os.makedirs(args.out, exist_ok=True)
    from fmpy import extract, read_model_description

    frequencies = {body: first_frequency(args.plate_fmu, dict(wing(body == "tip"),
                                                                discretization=args.discretization))
                   for body in ("tip", "bare")}
    write_csv(os.path.join(args.out, "solar_array_frequencies.csv"),
              ["tip_body", "first_frequency_rad_s"],
              [(1.0, frequencies["tip"]), (0.0, frequencies["bare"])])
    md = read_model_description(args.fmu)
    unzipdir = extract(args.fmu)
    runs = {}
    try:
        for model, body in CASES:
            runs[model, body] = slew(unzipdir, md, model, body, args)
            write_csv(os.path.join(args.out, f"solar_array_{model}_{body}.csv"), COLUMNS,
                      runs[model, body])
    finally:
        shutil.rmtree(unzipdir, ignore_errors=True)
    summary = summarize(runs, frequencies, args)
    with open(os.path.join(args.out, "solar_array_summary.txt"), "w") as f:
        f.write(summary + "\n")
    print(summary)
    plot(runs, args, os.path.join(args.out, "solar_array.png"))
    print(f"wrote solar_array_* into {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
