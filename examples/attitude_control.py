#!/usr/bin/env python3
"""Attitude control of a hub carrying the flexible plate: an fmpy co-simulation master loop.

A rigid hub (inertia J_hub about a2) is slewed by a PD attitude controller with rigid-body
feedforward; the FlexPlate FMU (FMU2Slave) gets the hub motion (omega_2, domega_2) and returns
root_moment_2, the moment of the plate on the hub, which is fed back into the hub dynamics

    J_hub dω2/dt = u + M_plate,   dθ/dt = ω2,
    u = J_tot θ̈_ref + Kp (θ_ref − θ) + Kd (ω_ref − ω2),  J_tot = J_hub + J_plate.

Compared: present model (dynamic_stiffening=true), traditional model (false) and a rigid plate
(no FMU: J_tot dω2/dt = u, with J_plate = ρ W ((R+L)³ − R³)/3).

The algebraic loop. root_moment_2 feeds through from domega_2 (the plate's rigid inertia
−J_plate·dω2, plus the elastic reaction to the new acceleration, which is also instantaneous
because the FMU makes q̈ consistent with the inputs), and dω2 is what the hub equation solves
for. Because the plate model is linear in dω2 at a given state, M_plate(dω2) = M0 + G·dω2
exactly. At each communication point, with the FMU at t_k, the master reads M_held (after the
doStep, at the inputs held over it: ω_k through omega_2's ramp, dω_{k−1}) and asks the FMU for
G = ∂root_moment_2/∂domega_2 (fmi2GetDirectionalDerivative, exact), so M0 = M_held − G dω_{k−1}
with only the calls FMI 2.0 CS allows there (§4.2.4: no getReal after a setReal before the
next doStep, so no probing). Then it solves the loop in closed form

    (J_hub − G) dω_k = u_k + M0

(the feedthrough term moves to the left side), sets
domega_2 = dω_k and omega_2's input derivative to dω_k (so the FMU sees ω2(τ) = ω_k + dω_k·τ,
the same motion the master integrates), and calls doStep(h). The hub is advanced with the held
acceleration: ω_{k+1} = ω_k + h dω_k, θ_{k+1} = θ_k + h ω_k + h²/2 dω_k. This is exact at the
communication points (no lag, no iteration); a fixed-point iteration on dω2 would instead
need |G/J_hub| < 1 to converge. G is printed in the summary. Measured on the paper plate it is
tiny (about −4e-5 kg m², not −J_plate = −1.25): the FMU makes the plate's acceleration consistent
with the new input, and an elastic plate's distributed mass cannot be accelerated instantly, so
the rigid part −J_plate·dω2 and the elastic part (root_moment_elastic_2 ≈ +J_plate·dω2) cancel
at the instant of a change. Splitting the moment as "−J_plate·dω2 implicit + root_moment_elastic_2
explicit" would therefore be wrong here (root_moment_elastic_2 feeds through too); the FMU's G
covers whatever the FMU's feedthrough actually is.

Maneuvers: --maneuver slew (default: 90° in --slew-time 10 s, cycloidal profile) or spinup (the
paper's spin-up to --omega rad/s in --slew-time s, tracked in angle and rate; the traditional
model diverges above 12.57 rad/s and is stopped at its fmi2Error). Writes attitude_<model>.csv,
attitude_control.png and attitude_summary.txt into --out (default results/).
"""

from __future__ import annotations

import argparse
import csv
import math
import os
import shutil
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
DEFAULT_FMU = os.path.join(ROOT, "target", "fmu", "FlexPlate.fmu")


def reference(maneuver, t, amount, duration):
    """(θ_ref, ω_ref, α_ref) at time t. slew: amount is the angle [rad]; spinup: the rate."""
    a = 2.0 * math.pi / duration
    if maneuver == "slew":
        if t >= duration:
            return amount, 0.0, 0.0
        return (amount / duration * (t - math.sin(a * t) / a),
                amount / duration * (1.0 - math.cos(a * t)),
                amount / duration * a * math.sin(a * t))
    # spinup: ω_ref is the paper's profile, θ_ref its integral
    if t >= duration:
        return amount * duration / 2.0 + amount * (t - duration), amount, 0.0
    return (amount / duration * (t * t / 2.0 + (math.cos(a * t) - 1.0) / (a * a)),
            amount / duration * (t - math.sin(a * t) / a),
            amount / duration * (1.0 - math.cos(a * t)))


def plate_inertia(md, r_hub=0.0):
    """Inertia about a2 through O of the rigid plate, clamped at distance r_hub + hub_radius
    (r_hub: the mount position along a1, as examples/spacecraft.py mounts its wings)."""
    p = {v.name: float(v.start) for v in md.modelVariables
         if v.causality == "parameter" and v.type == "Real"}
    r0 = r_hub + p["hub_radius"]
    r1 = r0 + p["length"]
    return p["areal_density"] * p["width"] * (r1 ** 3 - r0 ** 3) / 3.0


class PlateSlave:
    """The plate FMU behind the few calls the master needs."""

    def __init__(self, unzipdir, md, dynamic_stiffening, name, reals=None):
        """reals: further Real parameters {name: value} (a mount, for instance)."""
        from fmpy.fmi2 import FMU2Slave
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        if reals:
            self.fmu.setReal([self.vr[n] for n in reals], list(reals.values()))
        self.fmu.setBoolean([self.vr["dynamic_stiffening"]], [dynamic_stiffening])
        self.fmu.exitInitializationMode()

    def moment(self):
        """root_moment_2 after the last doStep (or initialization), at the inputs held then."""
        return self.fmu.getReal([self.vr["root_moment_2"]])[0]

    def moment_derivative(self):
        """G = ∂root_moment_2/∂domega_2 at the current state and inputs."""
        return self.fmu.getDirectionalDerivative([self.vr["root_moment_2"]],
                                                 [self.vr["domega_2"]], [1.0])[0]

    def step(self, t, h, omega, domega):
        self.fmu.setReal([self.vr["omega_2"], self.vr["domega_2"]], [omega, domega])
        self.fmu.setRealInputDerivatives([self.vr["omega_2"]], [1], [domega])
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def get(self, name):
        return self.fmu.getReal([self.vr[name]])[0]

    def close(self):
        try:
            self.fmu.terminate()
        except Exception:
            pass
        self.fmu.freeInstance()


def simulate(model, args, md, unzipdir, j_plate):
    """Closed loop with model in {present, traditional, rigid}. Returns (rows, failure, gains)."""
    from fmpy.fmi1 import FMICallException
    j_tot = args.j_hub + j_plate
    wc, zeta = args.bandwidth, 0.7
    kp, kd = j_tot * wc * wc, 2.0 * zeta * wc * j_tot
    h = args.step
    n = int(round(args.stop_time / h))
    amount = math.radians(args.angle) if args.maneuver == "slew" else args.omega
    slave = None if model == "rigid" else PlateSlave(
        unzipdir, md, model == "present", f"plate_{model}")
    theta, omega, domega = 0.0, 0.0, 0.0
    rows, failure, g_seen = [], None, []
    try:
        for k in range(n + 1):
            t = k * h
            th_r, w_r, a_r = reference(args.maneuver, t, amount, args.slew_time)
            u = j_tot * a_r + kp * (th_r - theta) + kd * (w_r - omega)
            if slave is None:
                domega, m_plate, tip = u / j_tot, -j_plate * (u / j_tot), 0.0
            else:
                m_held, dw_held = slave.moment(), domega
                g = slave.moment_derivative()
                g_seen.append(g)
                domega = (u + m_held - g * dw_held) / (args.j_hub - g)
                m_plate = m_held + g * (domega - dw_held)
                tip = slave.get("tip_u3")
            rows.append((t, theta, omega, domega, u, m_plate, tip, th_r))
            if k == n:
                break
            if slave is not None:
                try:
                    slave.step(t, h, omega, domega)
                except FMICallException as e:
                    failure = f"{e} at t = {t:.2f} s"
                    break
            theta += h * omega + 0.5 * h * h * domega
            omega += h * domega
            if k % max(1, n // 20) == 0:
                sys.stdout.write(f"\r{model:<12} t = {t:6.2f} s  θ = {math.degrees(theta):8.2f}°")
                sys.stdout.flush()
    finally:
        if slave is not None:
            slave.close()
    sys.stdout.write(f"\r{model:<12} done{' (diverged)' if failure else ''}{' ' * 30}\n")
    return np.array(rows), failure, g_seen


def settling_time(t, theta, target, tol):
    """First time after which |θ − target| stays within tol (None if it never settles)."""
    bad = np.nonzero(np.abs(theta - target) > tol)[0]
    if len(bad) == 0:
        return float(t[0])
    if bad[-1] == len(t) - 1:
        return None
    return float(t[bad[-1] + 1])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--fmu", default=DEFAULT_FMU)
    ap.add_argument("--maneuver", choices=["slew", "spinup"], default="slew")
    ap.add_argument("--angle", type=float, default=90.0, help="slew angle [deg]")
    ap.add_argument("--omega", type=float, default=20.0, help="spin-up rate [rad/s]")
    ap.add_argument("--slew-time", type=float, default=10.0, help="maneuver duration [s]")
    ap.add_argument("--stop-time", type=float, default=20.0)
    ap.add_argument("--step", type=float, default=0.01, help="communication step [s]")
    ap.add_argument("--j-hub", type=float, default=5.0, help="hub inertia about a2 [kg m^2]")
    ap.add_argument("--bandwidth", type=float, default=1.0,
                    help="controller bandwidth [rad/s] (zeta 0.7)")
    ap.add_argument("--models", nargs="+", default=["present", "traditional", "rigid"],
                    choices=["present", "traditional", "rigid"])
    ap.add_argument("--out", default=os.path.join(ROOT, "results"))
    ap.add_argument("--quick", action="store_true", help="short slew for smoke tests")
    args = ap.parse_args(argv)
    if args.quick:
        args.slew_time, args.stop_time = 5.0, 10.0
    if not os.path.isfile(args.fmu):
        sys.exit(f"attitude_control: {args.fmu} not found; build it with packaging/build_fmu.sh")
    os.makedirs(args.out, exist_ok=True)

    from fmpy import extract, read_model_description
    md = read_model_description(args.fmu)
    j_plate = plate_inertia(md)
    unzipdir = extract(args.fmu)
    results = {}
    try:
        for model in args.models:
            results[model] = simulate(model, args, md, unzipdir, j_plate)
    finally:
        shutil.rmtree(unzipdir, ignore_errors=True)

    header = ["time", "theta", "omega_2", "domega_2", "control_torque", "root_moment_2",
              "tip_u3", "theta_ref"]
    for model, (rows, failure, _) in results.items():
        with open(os.path.join(args.out, f"attitude_{model}.csv"), "w", newline="") as f:
            if failure:
                f.write(f"# run ended early: {failure}\n")
            w = csv.writer(f)
            w.writerow(header)
            w.writerows([[repr(float(x)) for x in r] for r in rows])

    if args.maneuver == "slew":
        target = math.radians(args.angle)
    lines = [f"{args.maneuver}: J_hub = {args.j_hub:g} kg m^2, J_plate = {j_plate:.4g} kg m^2, "
             f"bandwidth {args.bandwidth:g} rad/s, step {args.step:g} s, stop {args.stop_time:g} s",
             f"{'model':<12} {'final θ [deg]':>14} {'final err [deg]':>16} {'settle 1% [s]':>14} "
             f"{'max|u| [N m]':>13} {'max|tip_u3| [m]':>16} {'G = dM/ddω':>11}  status"]
    for model, (rows, failure, g_seen) in results.items():
        t, th = rows[:, 0], rows[:, 1]
        tgt = target if args.maneuver == "slew" else rows[-1, 7]
        ts = settling_time(t, th, target, 0.01 * target) if args.maneuver == "slew" else None
        g = f"{np.mean(g_seen):.3e}" if g_seen else "-"
        lines.append(f"{model:<12} {math.degrees(th[-1]):14.4f} {math.degrees(th[-1] - tgt):16.5f} "
                     f"{ts if ts is not None else float('nan'):14.2f} "
                     f"{np.max(np.abs(rows[:, 4])):13.4f} {np.max(np.abs(rows[:, 6])):16.4e} "
                     f"{g:>11}  {'DIVERGED: ' + failure if failure else 'ok'}")
    summary = "\n".join(lines)
    with open(os.path.join(args.out, "attitude_summary.txt"), "w") as f:
        f.write(summary + "\n")
    print(summary)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(4, 1, figsize=(9, 11), sharex=True)
    styles = {"present": "-", "traditional": "--", "rigid": ":"}
    first = next(iter(results.values()))[0]
    axes[0].plot(first[:, 0], np.degrees(first[:, 7]), "k-", lw=0.6, label="reference")
    for model, (rows, failure, _) in results.items():
        lab = model + (" (diverged)" if failure else "")
        axes[0].plot(rows[:, 0], np.degrees(rows[:, 1]), styles[model], label=lab)
        axes[1].plot(rows[:, 0], rows[:, 2], styles[model], label=lab)
        axes[2].plot(rows[:, 0], rows[:, 4], styles[model], label=lab)
        axes[3].plot(rows[:, 0], rows[:, 6], styles[model], label=lab)
    for ax, yl in zip(axes, ["θ [deg]", "ω2 [rad/s]", "control torque u [N m]", "tip_u3 [m]"]):
        ax.set_ylabel(yl)
        ax.grid(True)
        ax.legend(fontsize=8)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle(f"Hub + flexible plate, PD attitude control ({args.maneuver})")
    fig.tight_layout()
    png = os.path.join(args.out, "attitude_control.png")
    fig.savefig(png, dpi=110)
    plt.close(fig)
    print(f"wrote {png} and attitude_*.csv in {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
