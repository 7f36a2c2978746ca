#!/usr/bin/env python3
"""FlexSpacecraft through fmpy: a free hub with two wings, driven by torques, with no loop to close.

Two cases, each written to --out (default results/) as CSV and PNG:

- `stiffening` (flex_spacecraft_stiffening.*): a hub comparable to its wings (J = 2.5 kg m² on
  each axis, two of the paper's plates as wings along ±a1) under a constant torque_2 = 6 N m.
  The present model spins up past the wings' first frequency (12.57 rad/s) with its tips
  stiffened. The traditional model (dynamic_stiffening = false) softens: the hub stalls below
  the first frequency while the tips grow until the FMU refuses the step (fmi2Error, the state
  at the step's start kept and read). This is dynamic stiffening where it matters for a free hub.
- `slew` (flex_spacecraft_slew.*): examples/spacecraft.py's slew (20° about a2 in 1.5 s, PD
  control at 8 rad/s with rigid-body feedforward, wings clamped at ±0.5 m, J_hub = 3 × J_wings)
  with FlexSpacecraft and the controller stepped by fmpy at 10, 2 and 0.5 ms. The controller
  reads attitude and rates, which do not depend on the torque at the same instant, so a plain
  sample-and-hold master closes the loop without an algebraic loop. Prints how far each run's
  peak attitude error and tip deflection are from the 0.5 ms run's.
"""

from __future__ import annotations

import argparse
import csv
import math
import os
import shutil
import sys

import numpy as np

from spacecraft import reference  # the same cycloidal slew as the two-FlexPlate loop

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
DEFAULT_FMU = os.path.join(ROOT, "target", "fmu", "FlexSpacecraft.fmu")
OUTPUTS = ["omega_2", "domega_2", "attitude_q0", "attitude_q2", "tip_u3_1", "tip_u3_2",
           "total_energy"]


class Spacecraft:
    """One FlexSpacecraft instance through fmpy's FMU2Slave, with parameters `params`."""

    def __init__(self, unzipdir, md, name, params, callbacks=None):
        from fmpy.fmi2 import FMU2Slave
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.types = {v.name: v.type for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                             modelIdentifier=md.coSimulation.modelIdentifier,
                             instanceName=name)
        self.fmu.instantiate(callbacks=callbacks)
        self.initialize(params)

    def initialize(self, params):
        """setupExperiment at t = 0 and initialization with `params` (after instantiate or
        fmi2Reset)."""
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        for key, value in params.items():
            if self.types[key] in ("Integer", "Enumeration"):
                self.fmu.setInteger([self.vr[key]], [int(value)])
            elif self.types[key] == "Boolean":
                self.fmu.setBoolean([self.vr[key]], [bool(value)])
            else:
                self.fmu.setReal([self.vr[key]], [float(value)])
        self.fmu.exitInitializationMode()

    def get(self, names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def set_torque(self, torque_2):
        self.fmu.setReal([self.vr["torque_2"]], [torque_2])

    def step(self, t, h):
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def close(self, failed=False):
        if not failed:  # after fmi2Error only fmi2Reset, fmi2SetFMUstate or freeing are legal
            self.fmu.terminate()
        self.fmu.freeInstance()


def pitch(q0, q2):
    """The rotation angle about a2 of a quaternion that turns about a2 only."""
    return 2.0 * math.atan2(q2, q0)


def run_stiffening(unzipdir, md, args):
    """Constant torque_2 on a light hub, present against traditional; rows per model."""
    from fmpy.fmi1 import FMICallException
    h, t_end = 0.01, 15.0  # a few seconds of run time also with --quick
    inertia = {f"hub_inertia_{i}{i}": 2.5 for i in (1, 2, 3)}
    results = {}
    for present in (True, False):
        name = "present" if present else "traditional"
        sc = Spacecraft(unzipdir, md, name, {**inertia, "dynamic_stiffening": present})
        sc.set_torque(6.0)
        rows, failure = [], None
        t = 0.0
        for k in range(int(round(t_end / h))):
            rows.append([t, *sc.get(OUTPUTS)])
            try:
                sc.step(t, h)
            except FMICallException as e:
                failure = f"{e} at t = {t:.2f} s"
                rows.append([t, *sc.get(OUTPUTS)])  # the state kept: the step's start
                break
            t = (k + 1) * h
        sc.close(failed=failure is not None)
        results[name] = (np.array(rows), failure)
        print(f"{name:<12} omega_2 {rows[-1][1]:8.3f} rad/s, tip {rows[-1][5]:+.4f} m"
              f"{'  (' + failure + ')' if failure else ''}")
    return results


def slew_params(md, r_hub):
    """Two wings clamped at ±r_hub along a1, the hub 3 times the wings' inertia about a2."""
    start = {v.name: float(v.start) for v in md.modelVariables if v.start is not None
             and v.type == "Real"}
    rho, w, length = start["areal_density"], start["width"], start["length"]
    j_wing = rho * w * ((r_hub + length) ** 3 - r_hub ** 3) / 3.0
    j_hub = 3.0 * 2.0 * j_wing
    params = {"mount_position_1": r_hub, "n_plates": 2}
    params.update({f"hub_inertia_{i}{i}": j_hub for i in (1, 2, 3)})
    return params, j_hub + 2.0 * j_wing


def run_slew(unzipdir, md, args, h):
    """The closed-loop slew at communication step h; rows (t, error, u, tips...)."""
    params, j_tot = slew_params(md, args.r_hub)
    if args.quick:
        params.update(n_elements_length=4, n_elements_width=2)
    params["max_internal_step"] = min(h, 0.01)
    sc = Spacecraft(unzipdir, md, f"slew_{h:g}", params)
    rows = fly_slew(sc, j_tot, args, h)
    sc.close()
    return rows


def fly_slew(sc, j_tot, args, h, held_feedforward=False, gains=None, extra=()):
    """Steps `sc` through the slew (args.angle [deg] in args.slew_time, args.stop_time in all)
    under PD control at args.bandwidth [rad/s] (zeta 0.7) with the rigid-body feedforward of the
    total inertia j_tot about a2; rows (t, attitude error, torque_2, tip_u3_1, tip_u3_2,
    omega_2) at every communication point t = k h. held_feedforward: the feedforward is the
    reference's mean acceleration over the step, (ω_ref(t + h) − ω_ref(t))/h, which the held
    torque gives the rigid body exactly (the instantaneous θ̈_ref(t), held, lags by h/2).
    gains: (kp, kd) instead of those of the bandwidth; extra: names of further outputs
    appended to each row."""
    wc, zeta = args.bandwidth, 0.7
    kp, kd = gains or (j_tot * wc * wc, 2.0 * zeta * wc * j_tot)
    extra = list(extra)
    angle = math.radians(args.angle)
    rows = []
    n = int(round(args.stop_time / h))
    for k in range(n + 1):
        t = k * h
        omega_2, domega_2, q0, q2, tip1, tip2, energy, *more = sc.get(OUTPUTS + extra)
        theta = pitch(q0, q2)
        th_r, w_r, a_r = reference(t, angle, args.slew_time)
        if held_feedforward:
            a_r = (reference(t + h, angle, args.slew_time)[1] - w_r) / h
        u = j_tot * a_r + kp * (th_r - theta) + kd * (w_r - omega_2)
        rows.append((t, theta - th_r, u, tip1, tip2, omega_2, *more))
        if k == n:
            break
        sc.set_torque(u)
        sc.step(t, h)
    return np.array(rows)


def write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        for r in rows:
            w.writerow([repr(float(x)) for x in r])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("case", choices=["stiffening", "slew", "both"], nargs="?", default="both")
    ap.add_argument("--fmu", default=DEFAULT_FMU)
    ap.add_argument("--out", default=os.path.join(ROOT, "results"))
    ap.add_argument("--angle", type=float, default=20.0, help="slew angle [deg]")
    ap.add_argument("--slew-time", type=float, default=1.5, help="slew duration [s]")
    ap.add_argument("--stop-time", type=float, default=4.0, help="slew run length [s]")
    ap.add_argument("--r-hub", type=float, default=0.5, help="wing clamp offset [m]")
    ap.add_argument("--bandwidth", type=float, default=8.0, help="PD bandwidth [rad/s]")
    ap.add_argument("--steps", default="0.01,0.002,0.0005",
                    help="slew communication steps [s], the last the reference")
    ap.add_argument("--quick", action="store_true", help="short slew runs on 4x2 plates (smoke tests)")
    args = ap.parse_args(argv)
    if not os.path.isfile(args.fmu):
        sys.exit(f"flex_spacecraft: {args.fmu} not found; build it with packaging/build_fmu.sh")
    os.makedirs(args.out, exist_ok=True)
    from fmpy import extract, read_model_description
    md = read_model_description(args.fmu)
    unzipdir = extract(args.fmu)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    try:
        if args.case in ("stiffening", "both"):
            results = run_stiffening(unzipdir, md, args)
            header = ["time"] + [f"{m}_{q}" for m in results for q in OUTPUTS]
            n = min(len(r) for r, _ in results.values())
            write_csv(os.path.join(args.out, "flex_spacecraft_stiffening.csv"), header,
                      [np.concatenate([results["present"][0][i]] +
                                      [r[i, 1:] for r, _ in list(results.values())[1:]])
                       for i in range(n)])
            fig, axes = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True)
            for name, (rows, failure) in results.items():
                style = "-" if name == "present" else "--"
                label = name + (f" (step refused at {rows[-1, 0]:.2f} s)" if failure else "")
                axes[0].plot(rows[:, 0], rows[:, 1], style, label=label)
                axes[1].plot(rows[:, 0], rows[:, 5], style, label=label)
            axes[0].axhline(12.57, color="grey", lw=0.8, ls=":")
            axes[0].text(0.2, 12.9, "first frequency at rest, 12.57 rad/s", fontsize=8)
            axes[0].set_ylabel("hub rate omega_2 [rad/s]")
            axes[1].set_ylabel("tip_u3 of the wing at +a1 [m]")
            axes[1].set_xlabel("t [s]")
            for ax in axes:
                ax.grid(True)
                ax.legend(fontsize=8)
            fig.suptitle("FlexSpacecraft, torque_2 = 6 N m on a 2.5 kg m² hub with two wings")
            fig.tight_layout()
            fig.savefig(os.path.join(args.out, "flex_spacecraft_stiffening.png"), dpi=110)
            plt.close(fig)
        if args.case in ("slew", "both"):
            steps = [float(s) for s in args.steps.split(",")]
            runs = {h: run_slew(unzipdir, md, args, h) for h in steps}
            ref = runs[steps[-1]]
            ref_err = np.max(np.abs(ref[:, 1]))
            ref_tip = np.max(np.abs(ref[:, 3]))
            print(f"slew {args.angle:g} deg in {args.slew_time:g} s, {args.stop_time:g} s run")
            print(f"{'step [ms]':>10} {'peak |att err| [deg]':>21} {'vs finest':>10} "
                  f"{'peak |tip| [m]':>15} {'vs finest':>10}")
            for h, rows in runs.items():
                err = np.max(np.abs(rows[:, 1]))
                tip = np.max(np.abs(rows[:, 3]))
                print(f"{h * 1e3:10g} {math.degrees(err):21.5f} {err / ref_err - 1:+10.2e} "
                      f"{tip:15.5e} {tip / ref_tip - 1:+10.2e}")
                write_csv(os.path.join(args.out, f"flex_spacecraft_slew_{h * 1e3:g}ms.csv"),
                          ["time", "attitude_error", "torque_2", "tip_u3_1", "tip_u3_2",
                           "omega_2"], rows)
            fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
            for h, rows in runs.items():
                lab = f"{h * 1e3:g} ms"
                axes[0].plot(rows[:, 0], np.degrees(rows[:, 1]), label=lab)
                axes[1].plot(rows[:, 0], rows[:, 2], label=lab)
                axes[2].plot(rows[:, 0], rows[:, 3], label=lab)
            for ax, yl in zip(axes, ["attitude error [deg]", "wheel torque torque_2 [N m]",
                                     "tip_u3_1 [m]"]):
                ax.set_ylabel(yl)
                ax.grid(True)
                ax.legend(fontsize=8)
            axes[-1].set_xlabel("t [s]")
            fig.suptitle("FlexSpacecraft slew under PD control, stepped by fmpy")
            fig.tight_layout()
            fig.savefig(os.path.join(args.out, "flex_spacecraft_slew.png"), dpi=110)
            plt.close(fig)
    finally:
        shutil.rmtree(unzipdir, ignore_errors=True)
    print(f"wrote flex_spacecraft_* into {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
