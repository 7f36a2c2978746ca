#!/usr/bin/env python3
"""Coupling study: which FMU to use when a hub with flexible wings is closed in a master.

The spacecraft of examples/spacecraft.py (the paper plate as two wings clamped at ±0.5 m along
a1, J_wings = 8.125 kg m² about a2, a rigid hub of 3 J_wings) in two scenarios (examples/ssp):
a torque pulse (10 N·m about a2 for 2 s, no feedback) and the 20° slew under the attitude
controller (PD 8 rad/s, rigid-body feedforward, 25 N·m wheel limit; sampled, one step of
computational delay in every closure). Hubs: 3axis (the same inertia about a1 and a3) or
planar (a1 and a3 locked, so only the motion about a2 exists). Closed four ways:

- flexspacecraft: FlexSpacecraft.fmu (hub and plates in one FMU) + the controller FMU,
  stepped by libcosim's fixed-step master (spacecraft SSP package);
- jacobi: RigidHub.fmu + two FlexPlate.fmu + the controller in libcosim's fixed-step master
  (wings SSP package): the hub sees the plates' moments one step late;
- exact: two FlexPlate instances, the hub integrated by this script, the feedthrough loop
  solved at every communication point from fmi2GetDirectionalDerivative, with only calls
  FMI 2.0 allows (getReal/getDirectionalDerivative after doStep, then setReal, doStep; never a
  getReal after a setReal): with the moments M_held read after doStep (at the inputs held
  over that step) and G = ∂M/∂dω, the plates' moment at a new dω is M_held + G (dω − dω_held)
  (exact: the plate model is linear in dω at a given state), so
      (J − ΣG) dω = u + ΣM_held − ΣG dω_held − ω × Jω
  gives the hub acceleration that is consistent with the plates' reaction at that instant; the
  plates then get ω, dω and dω as ω's input derivative (fmi2SetRealInputDerivatives). This is
  the examples' scheme (examples/attitude_control.py, examples/spacecraft.py);
- rollback: the same FMUs, the step made implicit with fmi2GetFMUstate/fmi2SetFMUstate
  (implicit_step): the held dω for which the hub's impulse over the step matches the plates'
  moments at both ends.

Errors of tip_u3 of the wing at +a1 (its peak, and the largest error over the run, both in %
of the reference peak) and of ω2 at the end, at steps 10, 2 and 1 ms, against the rollback
closure at --ref-step (0.25 ms), whose own convergence is printed (against 2 × --ref-step).
Then, for the jacobi and exact closures, the hub-to-wings inertia ratio below which they
diverge, per step and hub (bisection on the pulse: diverged = a failed step or |ω2| past 10
times the rigid body's peak within 2 s). Writes coupling.csv, coupling_<scenario>_<hub>.png
and coupling_table.md into --out (docs/COUPLING.md shows them).
"""

from __future__ import annotations

import argparse
import csv
import math
import os
import shutil
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(HERE, "ssp"))
sys.path.insert(0, HERE)
import build_ssp  # noqa: E402
import run_ssp  # noqa: E402

STEPS = (0.01, 0.002, 0.001)
CLOSURES = ("flexspacecraft", "jacobi", "exact", "rollback")
LOCKED = 1.0e9  # hub inertia about a1 and a3 [kg m²] that keeps the motion about a2 alone


class CallLog:
    """Records the calls an FMU2Slave gets, to check the call sequence FMI 2.0 allows."""

    def __init__(self):
        self.calls = []

    def wrap(self, name, slave):
        for f in ("setReal", "getReal", "doStep", "getDirectionalDerivative",
                  "setRealInputDerivatives", "setFMUstate"):
            orig = getattr(slave, f)

            def logged(*a, _f=f, _orig=orig, **k):
                self.calls.append((name, _f))
                return _orig(*a, **k)
            setattr(slave, f, logged)
        return slave

    def violations(self):
        """(instance, index) where getReal or getDirectionalDerivative follows a setReal or
        setRealInputDerivatives with no doStep (or fmi2SetFMUstate, which restores a state
        with its inputs) in between, after initialization."""
        dirty, bad = {}, []
        for i, (name, f) in enumerate(self.calls):
            if f in ("setReal", "setRealInputDerivatives"):
                dirty[name] = True
            elif f in ("doStep", "setFMUstate"):
                dirty[name] = False
            elif dirty.get(name, False):
                bad.append((name, i, f))
        return bad


def exact_loop(scenario, h, stop, j_hub, fmu, out, log=None, rollback=False):
    """The exact-feedthrough closure (rollback=False) or the implicit one with FMU-state
    rollback (True). Returns ({column: array}, failure)."""
    from fmpy import extract, read_model_description
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import FMU2Slave
    py = build_ssp.build_python_fmus(out)
    ctrl_md = read_model_description(py["AttitudeController"])
    plate_md = read_model_description(fmu)
    dirs = [extract(fmu), extract(py["AttitudeController"])]
    cvr = {v.name: v.valueReference for v in ctrl_md.modelVariables}
    pvr = {v.name: v.valueReference for v in plate_md.modelVariables}
    slaves = []
    try:
        ctrl = FMU2Slave(guid=ctrl_md.guid, unzipDirectory=dirs[1], instanceName="controller",
                         modelIdentifier=ctrl_md.coSimulation.modelIdentifier)
        ctrl.instantiate()
        slaves.append(ctrl)
        ctrl.setupExperiment(startTime=0.0)
        params = build_ssp.controller_parameters(scenario, j_hub)
        ctrl.setReal([cvr[n] for n in params], list(params.values()))
        ctrl.enterInitializationMode()
        ctrl.exitInitializationMode()
        wings = []
        for name, pos, yaw in (("wing_pos", build_ssp.R_MOUNT, 0.0),
                               ("wing_neg", -build_ssp.R_MOUNT, math.pi)):
            w = FMU2Slave(guid=plate_md.guid, unzipDirectory=dirs[0], instanceName=name,
                          modelIdentifier=plate_md.coSimulation.modelIdentifier)
            w.instantiate()
            slaves.append(w)
            w.setupExperiment(startTime=0.0)
            w.enterInitializationMode()
            w.setReal([pvr["mount_position_1"], pvr["mount_yaw"]], [pos, yaw])
            w.exitInitializationMode()
            wings.append(log.wrap(name, w) if log else w)
        m_vr = [pvr[f"root_moment_{i}"] for i in (1, 2, 3)]
        dw_vr = [pvr[f"domega_{i}"] for i in (1, 2, 3)]
        w_vr = [pvr[f"omega_{i}"] for i in (1, 2, 3)]
        meas_vr = [cvr[f"attitude_q{i}"] for i in range(4)] + [cvr[f"omega_{i}"] for i in (1, 2, 3)]
        out_vr = [cvr[n] for n in ("attitude_error_2", "wheel_torque_2", "torque_1", "torque_2",
                                   "torque_3")]
        jm = np.diag(j_hub)
        omega, domega = np.zeros(3), np.zeros(3)
        q = np.array([1.0, 0.0, 0.0, 0.0])
        ctrl_out = ctrl.getReal(out_vr)
        rows, failure, cache = [], None, {}
        for k in range(int(round(stop / h))):
            t = k * h
            m_held = np.zeros(3)
            g = np.zeros((3, 3))
            for w in wings:
                m_held += np.array(w.getReal(m_vr))
                for j in range(3):
                    g[:, j] += w.getDirectionalDerivative(m_vr, [dw_vr[j]], [1.0])
            u = np.array(ctrl_out[2:5])
            gyro = np.cross(omega, jm @ omega)
            domega_held = domega
            domega = np.linalg.solve(jm - g, u + m_held - g @ domega_held - gyro)

            def step(dw):
                for w in wings:
                    w.setReal(w_vr + dw_vr, list(omega) + list(dw))
                    w.setRealInputDerivatives(w_vr, [1, 1, 1], list(dw))
                    w.doStep(currentCommunicationPoint=t, communicationStepSize=h)
                return sum(np.array(w.getReal(m_vr)) for w in wings)
            try:
                if not rollback:
                    step(domega)
                else:
                    domega = implicit_step(wings, step, jm, g, m_held, domega_held, u, gyro,
                                           domega, cache)
            except FMICallException as e:
                failure = f"{e} at t = {t:.4f} s"
                break
            ctrl.setReal(meas_vr, list(q) + list(omega))         # the measurement at t
            ctrl.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            ctrl_out = ctrl.getReal(out_vr)
            omega_new = omega + h * domega
            q = rotate(q, 0.5 * h * (omega + omega_new))
            omega = omega_new
            tips = [w.getReal([pvr["tip_u3"]])[0] for w in wings]
            m2 = sum(w.getReal([pvr["root_moment_2"]])[0] for w in wings)
            rows.append([t + h, ctrl_out[0], ctrl_out[1], ctrl_out[3], omega[1], domega[1],
                         tips[0], tips[1], m2])
        return run_ssp.as_columns(rows, run_ssp.COLUMNS["wings"]), failure
    finally:
        for s in slaves:
            try:
                s.terminate()
            except Exception:
                pass
            s.freeInstance()
        for d in dirs:
            shutil.rmtree(d, ignore_errors=True)


def implicit_step(wings, step, jm, g, m_held, dw_held, u, gyro, guess, cache, tol=1e-10):
    """One communication step of the implicit closure, with FMU-state rollback: finds the held
    dω for which the hub's impulse over the step matches the plates' moment at both ends,

        J dω = u + ½ (M_start(dω) + M_end(dω)) − ω × Jω,   M_start = M_held + G (dω − dω_held),

    M_end being what the plates report after a doStep with that dω (trial steps, each undone
    with fmi2SetFMUstate). The Jacobian uses the plates' step response ∂M_end/∂dω, measured
    once with three unit trials (the plate is linear in dω at a state; ω's ramp makes it
    slightly not), so one trial and one corrected step are usually enough. Leaves the plates
    stepped with the returned dω."""
    states = [w.getFMUstate() for w in wings]

    def restore():
        for w, st in zip(wings, states):
            w.setFMUstate(st)

    def residual(dw, m_end):
        return jm @ dw - u - 0.5 * (m_held + g @ (dw - dw_held) + m_end) + gyro
    try:
        if "sensitivity" not in cache:
            base = step(np.zeros(3))
            cols = []
            for j in range(3):
                restore()
                cols.append(step(np.eye(3)[j]) - base)
            restore()
            cache["sensitivity"] = np.column_stack(cols)
        jac = jm - 0.5 * (g + cache["sensitivity"])
        dw = np.array(guess, dtype=float)
        for _ in range(8):
            r = residual(dw, step(dw))
            if np.max(np.abs(r)) <= tol * max(1.0, np.max(np.abs(u)), np.max(np.abs(m_held))):
                return dw
            restore()
            dw = dw - np.linalg.solve(jac, r)
        raise RuntimeError(f"implicit coupling did not converge (residual {np.max(np.abs(r)):.3e})")
    finally:
        for w, st in zip(wings, states):
            w.freeFMUstate(st)


def rotate(q, phi):
    """q ⊗ exp(phi/2): q turned by the rotation vector phi (body components)."""
    a = float(np.linalg.norm(phi))
    s = 0.5 if a == 0.0 else math.sin(0.5 * a) / a
    r = np.array([math.cos(0.5 * a), *(s * phi)])
    out = np.array([q[0] * r[0] - q[1:] @ r[1:], *(q[0] * r[1:] + r[0] * q[1:] + np.cross(q[1:], r[1:]))])
    return out / np.linalg.norm(out)


def closure(name, scenario, h, stop, j_hub, args):
    """Runs one closure. Returns ({column: array}, failure); raises SystemExit when
    FlexSpacecraft.fmu is missing."""
    if name in ("exact", "rollback"):
        return exact_loop(scenario, h, stop, j_hub, args.fmu, args.build,
                          rollback=name == "rollback")
    system = "spacecraft" if name == "flexspacecraft" else "wings"
    ssp = build_ssp.pack(system, scenario, args.build, step=h, stop=stop, j_hub=j_hub,
                         name=f"study-{system}-{scenario}")
    return run_ssp.run_libcosim(ssp, system, h, stop)


def errors(d, ref):
    """(tip peak error, max tip error over time, ω2 end error), % of the reference's peaks;
    on the reference's time grid (its step divides the others')."""
    t_ref = ref["time"]
    idx = np.rint(d["time"] / (t_ref[1] - t_ref[0])).astype(int) - 1
    ok = idx < len(t_ref)
    idx, tip, w = idx[ok], d["tip_u3_pos"][ok], d["omega_2"][ok]
    tip_ref, w_ref = ref["tip_u3_pos"][idx], ref["omega_2"][idx]
    peak = np.max(np.abs(ref["tip_u3_pos"]))
    if not np.all(np.isfinite(tip)) or len(tip) < len(d["time"]):
        return math.nan, math.nan, math.nan
    return (100.0 * (np.max(np.abs(tip)) - peak) / peak,
            100.0 * np.max(np.abs(tip - tip_ref)) / peak,
            100.0 * (w[-1] - w_ref[-1]) / np.max(np.abs(ref["omega_2"])))


def hub(ratio, planar):
    """(J11, J22, J33): ratio times the wings' J22 about a2, and about a1 and a3 too unless
    planar (then LOCKED: the motion stays about a2)."""
    j = ratio * build_ssp.wings_inertia()[1]
    return (LOCKED, j, LOCKED) if planar else (j, j, j)


def diverges(name, h, ratio, planar, args, stop):
    j_hub = hub(ratio, planar)
    d, failure = closure(name, "pulse", h, stop, j_hub, args)
    rigid_peak = (build_ssp.PULSE["torque"] * min(stop, build_ssp.PULSE["duration"])
                  / (j_hub[1] + build_ssp.wings_inertia()[1]))
    return bool(failure) or not np.all(np.isfinite(d["omega_2"])) or \
        np.max(np.abs(d["omega_2"])) > 10.0 * rigid_peak


def divergence_ratio(name, h, planar, args, lo=0.05, hi=20.0, iterations=8, stop=2.0):
    """Bisection (geometric): the J_hub/J_wings ratio below which a closure diverges at step h
    (None: stable down to lo; inf: unstable up to hi)."""
    if not diverges(name, h, lo, planar, args, stop):
        return None
    if diverges(name, h, hi, planar, args, stop):
        return math.inf
    for _ in range(iterations):
        mid = math.sqrt(lo * hi)
        if diverges(name, h, mid, planar, args, stop):
            lo = mid
        else:
            hi = mid
    return math.sqrt(lo * hi)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--fmu", default=os.path.join(build_ssp.FMU_DIR, "FlexPlate.fmu"))
    ap.add_argument("--scenarios", nargs="+", default=["pulse", "slew"], choices=build_ssp.SCENARIOS)
    ap.add_argument("--closures", nargs="+", default=list(CLOSURES), choices=CLOSURES)
    ap.add_argument("--steps", nargs="+", type=float, default=list(STEPS))
    ap.add_argument("--ref-step", type=float, default=0.00025)
    ap.add_argument("--stop-time", type=float, default=build_ssp.STOP)
    ap.add_argument("--hubs", nargs="+", default=["3axis", "planar"], choices=["3axis", "planar"],
                    help="3axis: J_hub the same about every axis; planar: a1, a3 locked")
    ap.add_argument("--no-divergence", action="store_true", help="skip the ratio bisection")
    ap.add_argument("--build", default=build_ssp.OUT, help="where packages are built")
    ap.add_argument("--out", default=os.path.join(ROOT, "results"))
    ap.add_argument("--quick", action="store_true",
                    help="pulse, 3-axis hub, 2 s, steps 10 and 1 ms, reference 0.5 ms, no "
                         "bisection (smoke tests)")
    args = ap.parse_args(argv)
    if args.quick:
        args.scenarios, args.hubs, args.stop_time = ["pulse"], ["3axis"], 2.0
        args.steps, args.ref_step, args.no_divergence = [0.01, 0.001], 0.0005, True
    if not os.path.isfile(args.fmu):
        sys.exit(f"coupling_study: {args.fmu} not found; build it with packaging/build_fmu.sh")
    os.makedirs(args.out, exist_ok=True)
    j_wings = build_ssp.wings_inertia()[1]
    ratio = build_ssp.HUB_TO_WINGS
    lines = [f"Two wings at ±{build_ssp.R_MOUNT} m (J_wings = {j_wings:.4g} kg m² about a2), "
             f"J_hub = {ratio * j_wings:.4g} kg m² ({ratio:g} J_wings) about a2; hub 3axis: the "
             f"same about a1 and a3, planar: a1 and a3 locked ({LOCKED:g} kg m²). FlexPlate "
             f"defaults (8×4 FE, present model, ρ∞ 0.7), stop {args.stop_time:g} s. Errors of the "
             f"+a1 wing's tip_u3 and of ω2 against the rollback closure at "
             f"{args.ref_step * 1e3:g} ms, in % of the reference's peak.", "",
             "| scenario | hub | closure | step [ms] | tip peak error [%] | max tip error [%] | "
             "ω2 end error [%] | wall [s] | status |",
             "|---|---|---|---|---|---|---|---|---|"]
    table, missing, curves = [], [], {}
    for scenario in args.scenarios:
        for hub_kind in args.hubs:
            j_hub = hub(ratio, hub_kind == "planar")
            ref, fail = exact_loop(scenario, args.ref_step, args.stop_time, j_hub, args.fmu,
                                   args.build, rollback=True)
            assert not fail, fail
            half, _ = exact_loop(scenario, 2 * args.ref_step, args.stop_time, j_hub, args.fmu,
                                 args.build, rollback=True)
            e = errors(half, ref)
            lines.append(f"| {scenario} | {hub_kind} | rollback (reference check) | "
                         f"{2e3 * args.ref_step:g} | {e[0]:+.4f} | {e[1]:.4f} | {e[2]:+.4f} | | "
                         f"reference peak tip_u3 {np.max(np.abs(ref['tip_u3_pos'])):.5g} m |")
            print(lines[-1], flush=True)
            curves[(scenario, hub_kind, "reference")] = ref
            for name in args.closures:
                for h in args.steps:
                    t0 = time.perf_counter()
                    try:
                        d, failure = closure(name, scenario, h, args.stop_time, j_hub, args)
                    except SystemExit as ex:
                        missing.append(str(ex))
                        lines.append(f"| {scenario} | {hub_kind} | {name} | {h * 1e3:g} | | | | | "
                                     f"NOT RUN: {ex} |")
                        print(lines[-1], flush=True)
                        break
                    wall = time.perf_counter() - t0
                    e = errors(d, ref) if not failure else (math.nan,) * 3
                    curves[(scenario, hub_kind, name, h)] = d
                    status = "ok" if not failure else "DIVERGED: " + failure
                    table.append((scenario, hub_kind, name, h, *e, wall, status))
                    lines.append(f"| {scenario} | {hub_kind} | {name} | {h * 1e3:g} | {e[0]:+.3f} | "
                                 f"{e[1]:.3f} | {e[2]:+.3f} | {wall:.1f} | {status} |")
                    print(lines[-1], flush=True)
    ratios = {}
    loops = [c for c in ("jacobi", "exact") if c in args.closures]
    if not args.no_divergence and loops:
        lines += ["", "Torque pulse: the J_hub/J_wings ratio below which the closure diverges "
                  "(bisection, 2 s runs)", "",
                  "| closure | hub | " + " | ".join(f"{h * 1e3:g} ms" for h in args.steps) + " |",
                  "|---|---|" + "---|" * len(args.steps)]
        for name in loops:
            for hub_kind in args.hubs:
                cells = []
                for h in args.steps:
                    r = divergence_ratio(name, h, hub_kind == "planar", args,
                                         stop=min(2.0, args.stop_time))
                    ratios[(name, hub_kind, h)] = r
                    cells.append("stable ≥ 0.05" if r is None else "> 20" if r == math.inf
                                 else f"{r:.3g}")
                lines.append(f"| {name} | {hub_kind} | " + " | ".join(cells) + " |")
                print(lines[-1], flush=True)
    text = "\n".join(lines)
    with open(os.path.join(args.out, "coupling_table.md"), "w") as f:
        f.write(text + "\n")
    with open(os.path.join(args.out, "coupling.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["scenario", "hub", "closure", "step", "tip_peak_error_pct",
                    "tip_max_error_pct", "omega_end_error_pct", "wall_s", "status"])
        w.writerows(table)
        for (name, hub_kind, h), r in ratios.items():
            w.writerow(["pulse", hub_kind, f"{name}_divergence_ratio", h, r, "", "", "", ""])
    plot(curves, args)
    print(text)
    if missing:
        print("\n".join(sorted(set(missing))), file=sys.stderr)
        return 1
    return 0


def plot(curves, args):
    """coupling_<scenario>_<hub>.png: the reference and every closure at the largest step
    (a diverged run is cut at twice the reference's range)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    for scenario in args.scenarios:
        for hub_kind in args.hubs:
            fig, axes = plt.subplots(2, 1, figsize=(9, 7), sharex=True)
            ref = curves[(scenario, hub_kind, "reference")]
            for ax, col in zip(axes, ("tip_u3_pos", "omega_2")):
                ax.plot(ref["time"], ref[col], "k-", lw=1.5,
                        label=f"rollback, {args.ref_step * 1e3:g} ms (reference)")
                lo, hi = np.min(ref[col]), np.max(ref[col])
                ax.set_ylim(lo - 0.5 * (hi - lo), hi + 0.5 * (hi - lo))
            for key, d in curves.items():
                if key[:2] != (scenario, hub_kind) or len(key) < 4 or key[3] != max(args.steps):
                    continue
                for ax, col in zip(axes, ("tip_u3_pos", "omega_2")):
                    ax.plot(d["time"], d[col], "--", label=f"{key[2]}, {key[3] * 1e3:g} ms")
            axes[0].set_ylabel("tip_u3, wing at +a1 [m]")
            axes[1].set_ylabel("ω2 [rad/s]")
            axes[1].set_xlabel("t [s]")
            for ax in axes:
                ax.grid(True)
                ax.legend(fontsize=8)
            fig.suptitle(f"Coupling study: {scenario}, {hub_kind} hub, "
                         f"{max(args.steps) * 1e3:g} ms steps")
            fig.tight_layout()
            fig.savefig(os.path.join(args.out, f"coupling_{scenario}_{hub_kind}.png"), dpi=110)
            plt.close(fig)


if __name__ == "__main__":
    sys.exit(main())
