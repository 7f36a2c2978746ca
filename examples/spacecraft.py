#!/usr/bin/env python3
"""A spacecraft slew: a rigid hub with two flexible wings, one FlexPlate FMU instance per wing.

The hub (inertia J_hub about a2, a few times the wings') carries two wings along +a1 and -a1:
instance "wing_pos" at mount_position = (r_hub, 0, 0), mount_yaw = 0, and "wing_neg" at
mount_position = (-r_hub, 0, 0), mount_yaw = pi (b1 = -a1, b2 = -a2, b3 = a3). Both get the same
hub motion in hub components (omega_2, domega_2); the FMU moves it to each wing's frame and
returns each wing's loads in hub components about O, so the master just adds them:

    J_hub dω2/dt = u + M_pos + M_neg,   dθ/dt = ω2,
    u = J_tot θ̈_ref + Kp (θ_ref − θ) + Kd (ω_ref − ω2),  J_tot = J_hub + J_wings,

u being the reaction-wheel torque on the hub. The slew (cycloidal, --angle in --slew-time) and
the PD bandwidth (default 8 rad/s, near the first wing mode 12.57 rad/s) are fast enough that
the wings' flexibility shows in the attitude error and the wheel torque.

The algebraic loop is closed as examples/attitude_control.py does: the root moments feed through
from domega_2 and the plate model is linear in it, M_i(dω) = M_held_i + G_i (dω − dω_held). At
each communication point the master reads each instance's moment after its doStep and its
G_i = ∂root_moment_2/∂domega_2 (fmi2GetDirectionalDerivative; no getReal after a setReal, which
FMI 2.0 CS does not allow), solves (J_hub − G_pos − G_neg) dω = u + Σ(M_held_i − G_i dω_held)
in closed form, sets domega_2 = dω and omega_2's input derivative dω, and steps both instances.
docs/COUPLING.md measures this scheme against others (it is explicit over the step).

Compared: present model (dynamic_stiffening=true), traditional (false) and rigid wings (no FMU:
J_tot dω2/dt = u, the rigid part of the loads, J_wings from the geometry with the offset).
Writes spacecraft.csv, spacecraft.png and spacecraft_summary.txt into --out (default results/).
"""

from __future__ import annotations

import argparse
import csv
import math
import os
import shutil
import sys

import numpy as np

from attitude_control import PlateSlave, plate_inertia  # the same plate behind the same calls

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
DEFAULT_FMU = os.path.join(ROOT, "target", "fmu", "FlexPlate.fmu")
MODELS = ("present", "traditional", "rigid")


def reference(t, angle, duration):
    """Cycloidal slew by `angle` [rad] in `duration`: (θ_ref, ω_ref, α_ref) at t."""
    if t >= duration:
        return angle, 0.0, 0.0
    a = 2.0 * math.pi / duration
    return (angle / duration * (t - math.sin(a * t) / a),
            angle / duration * (1.0 - math.cos(a * t)),
            angle / duration * a * math.sin(a * t))


def wing(unzipdir, md, name, position, yaw, dynamic_stiffening):
    """One wing: a FlexPlate instance mounted on the hub at `position` (a1, a2, a3), turned by
    `yaw` about a3."""
    names = ["mount_position_1", "mount_position_2", "mount_position_3", "mount_yaw"]
    return PlateSlave(unzipdir, md, dynamic_stiffening, name,
                      reals=dict(zip(names, [*position, yaw])))


def simulate(model, args, md, unzipdir, j_wings):
    """Closed loop for model in MODELS. Returns (rows, failure, G values seen)."""
    from fmpy.fmi1 import FMICallException
    j_tot = args.j_hub + j_wings
    wc, zeta = args.bandwidth, 0.7
    kp, kd = j_tot * wc * wc, 2.0 * zeta * wc * j_tot
    h = args.step
    n = int(round(args.stop_time / h))
    angle = math.radians(args.angle)
    wings = []
    if model != "rigid":
        flexible = model == "present"
        wings = [wing(unzipdir, md, f"{model}_wing_pos", (args.r_hub, 0.0, 0.0), 0.0, flexible),
                 wing(unzipdir, md, f"{model}_wing_neg", (-args.r_hub, 0.0, 0.0), math.pi,
                      flexible)]
    theta, omega, domega = 0.0, 0.0, 0.0
    rows, failure, g_seen = [], None, []
    try:
        for k in range(n + 1):
            t = k * h
            th_r, w_r, a_r = reference(t, angle, args.slew_time)
            u = j_tot * a_r + kp * (th_r - theta) + kd * (w_r - omega)
            if not wings:
                domega = u / j_tot
                m_sum, tips = -j_wings * domega, (0.0, 0.0)
            else:
                m_held, dw_held = sum(w.moment() for w in wings), domega
                g = sum(w.moment_derivative() for w in wings)
                g_seen.append(g)
                domega = (u + m_held - g * dw_held) / (args.j_hub - g)
                m_sum = m_held + g * (domega - dw_held)
                tips = tuple(w.get("tip_u3") for w in wings)
            rows.append((t, theta - th_r, omega, domega, u, tips[0], tips[1], m_sum, theta))
            if k == n:
                break
            try:
                for w in wings:
                    w.step(t, h, omega, domega)
            except FMICallException as e:
                failure = f"{e} at t = {t:.2f} s"
                break
            theta += h * omega + 0.5 * h * h * domega
            omega += h * domega
    finally:
        for w in wings:
            w.close()
    print(f"{model:<12} done{' (diverged)' if failure else ''}")
    return np.array(rows), failure, g_seen


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--fmu", default=DEFAULT_FMU)
    ap.add_argument("--angle", type=float, default=20.0, help="slew angle [deg]")
    ap.add_argument("--slew-time", type=float, default=1.5, help="slew duration [s]")
    ap.add_argument("--stop-time", type=float, default=10.0)
    ap.add_argument("--step", type=float, default=0.01, help="communication step [s]")
    ap.add_argument("--r-hub", type=float, default=0.5,
                    help="distance from O to each wing's clamped edge [m]")
    ap.add_argument("--j-hub", type=float, default=None,
                    help="hub inertia about a2 [kg m^2] (default: 3 times the wings')")
    ap.add_argument("--bandwidth", type=float, default=8.0,
                    help="controller bandwidth [rad/s] (zeta 0.7)")
    ap.add_argument("--out", default=os.path.join(ROOT, "results"))
    ap.add_argument("--quick", action="store_true", help="shorter run for smoke tests")
    args = ap.parse_args(argv)
    if args.quick:
        args.stop_time = 4.0
    if not os.path.isfile(args.fmu):
        sys.exit(f"spacecraft: {args.fmu} not found; build it with packaging/build_fmu.sh")
    os.makedirs(args.out, exist_ok=True)

    from fmpy import extract, read_model_description
    md = read_model_description(args.fmu)
    j_wings = 2.0 * plate_inertia(md, args.r_hub)
    if args.j_hub is None:
        args.j_hub = 3.0 * j_wings
    unzipdir = extract(args.fmu)
    results = {}
    try:
        for model in MODELS:
            results[model] = simulate(model, args, md, unzipdir, j_wings)
    finally:
        shutil.rmtree(unzipdir, ignore_errors=True)

    quantities = ["attitude_error", "omega_2", "domega_2", "wheel_torque", "tip_u3_wing_pos",
                  "tip_u3_wing_neg", "root_moment_2_sum", "theta"]
    n = min(len(r[0]) for r in results.values())
    with open(os.path.join(args.out, "spacecraft.csv"), "w", newline="") as f:
        for model, (_, failure, _) in results.items():
            if failure:
                f.write(f"# {model} ended early: {failure}\n")
        w = csv.writer(f)
        w.writerow(["time"] + [f"{m}_{q}" for m in results for q in quantities])
        for i in range(n):
            row = [results[MODELS[0]][0][i, 0]]
            for rows, _, _ in results.values():
                row.extend(rows[i, 1:])
            w.writerow([repr(float(x)) for x in row])

    lines = [f"slew {args.angle:g} deg in {args.slew_time:g} s: J_hub = {args.j_hub:.4g} kg m^2, "
             f"two wings J = {j_wings:.4g} kg m^2 about a2 (clamped at +-{args.r_hub:g} m), "
             f"bandwidth {args.bandwidth:g} rad/s, step {args.step:g} s, stop {args.stop_time:g} s",
             f"{'model':<12} {'peak |att err| [deg]':>21} {'final err [deg]':>16} "
             f"{'peak |u| [N m]':>15} {'peak |tip+| [m]':>16} {'peak |tip-| [m]':>16} "
             f"{'peak |M2 sum| [N m]':>20} {'G = dM/ddω':>11}  status"]
    for model, (rows, failure, g_seen) in results.items():
        g = f"{np.mean(g_seen):.3e}" if g_seen else "-"
        peak = np.max(np.abs(rows), axis=0)
        lines.append(f"{model:<12} {math.degrees(peak[1]):21.4f} {math.degrees(rows[-1, 1]):16.2e} "
                     f"{peak[4]:15.4f} {peak[5]:16.4e} {peak[6]:16.4e} {peak[7]:20.4f} "
                     f"{g:>11}  {'DIVERGED: ' + failure if failure else 'ok'}")
    summary = "\n".join(lines)
    with open(os.path.join(args.out, "spacecraft_summary.txt"), "w") as f:
        f.write(summary + "\n")
    print(summary)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(4, 1, figsize=(9, 11), sharex=True)
    styles = {"present": "-", "traditional": "--", "rigid": ":"}
    for model, (rows, failure, _) in results.items():
        lab = model + (" (diverged)" if failure else "")
        t = rows[:, 0]
        axes[0].plot(t, np.degrees(rows[:, 1]), styles[model], label=lab)
        axes[1].plot(t, rows[:, 4], styles[model], label=lab)
        if model != "rigid":
            axes[2].plot(t, rows[:, 5], styles[model], label=f"{lab}, wing at +a1")
            axes[2].plot(t, rows[:, 6], styles[model], label=f"{lab}, wing at -a1")
        axes[3].plot(t, rows[:, 7], styles[model], label=lab)
    for ax, yl in zip(axes, ["attitude error θ − θ_ref [deg]", "wheel torque u [N m]",
                             "tip_u3 (along a3) [m]", "root_moment_2, both wings [N m]"]):
        ax.set_ylabel(yl)
        ax.grid(True)
        ax.legend(fontsize=7)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle(f"Hub + two flexible wings, {args.angle:g}° slew about a2 in {args.slew_time:g} s")
    fig.tight_layout()
    png = os.path.join(args.out, "spacecraft.png")
    fig.savefig(png, dpi=110)
    plt.close(fig)
    print(f"wrote {png}, spacecraft.csv and spacecraft_summary.txt in {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
