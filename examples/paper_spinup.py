#!/usr/bin/env python3
"""FlexPlate main job: the paper's spin-up simulations through fmpy and the packaged FMU.

Jiang & Li, "Dynamic analysis of rectangular plate undergoing overall motion": the paper plate
(the paper's Table 1) clamped to a hub spun up about a2 as

    omega_2(t) = (Omega/T) (t - (T/2 pi) sin(2 pi t / T))   for t <= T,   Omega after,
    domega_2(t) = (Omega/T) (1 - cos(2 pi t / T))            for t <= T,   0 after.

Runs (each a plain ``fmpy.simulate_fmu`` of target/fmu/FlexPlate.fmu with the hub motion as input
signals, held over each 0.01 s communication step):
  present        finite elements with the dynamic-stiffness terms (dynamic_stiffening=true)
  traditional    the same without them; at Omega = 20 rad/s (above the first natural frequency,
                 12.57 rad/s) it diverges, the FMU refuses the blown-up step with fmi2Error and
                 fmpy raises FMICallException: the data up to the failure are kept and marked
  assumed_modes  beam-function assumed modes (discretization=2) with dynamic stiffening

Outputs in --out (default results/): spinup_<Omega>_<variant>.csv per run,
fig3_4_tip_present_vs_traditional.png, fig5_6_fe_vs_assumed_modes.png, root_moment.png,
root_stress.png (root_stress_max, the largest bending-plus-membrane stress at the clamped edge,
present against traditional, with the quasi-static estimate of its peak),
deformed_plate.png with deformed_<Omega>_<variant>.csv (the plate at its largest tip deflection,
read from the FMI 3.0 FMU's array output deflection_u3 on a 16x8 mesh) and summary.txt (also
printed). The FE vs assumed-modes difference is max_t|u_AM - u_FE| / max_t|u_FE|,
printed beside the paper's 10 % (Omega = 10) and 24.57 % (Omega = 20).

Note on the root moment: fmpy sets the inputs at the start of each step, so root_moment_2
recorded at t_k+1 reflects domega_2(t_k); the rigid reference -J22 domega_2 is evaluated with the
same held input (J22 = rho W ((R+L)^3 - R^3) / 3).
"""

from __future__ import annotations

import argparse
import csv
import math
import os
import sys
import time as wallclock

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
DEFAULT_FMU = os.path.join(ROOT, "target", "fmu", "FlexPlate.fmu")

PAPER_DIFF = {10.0: 10.0, 20.0: 24.57}  # the paper's FE vs assumed-modes difference [%]
VARIANTS = {
    "present": {"dynamic_stiffening": True, "discretization": 1},
    "traditional": {"dynamic_stiffening": False, "discretization": 1},
    "assumed_modes": {"dynamic_stiffening": True, "discretization": 2},
}
OUTPUTS = ["omega_2", "domega_2", "tip_u3", "tip_u3_corner_pos", "tip_u3_corner_neg",
           "root_moment_2", "root_moment_elastic_2", "root_force_1", "root_stress_max",
           "root_edge_moment_max", "root_edge_force_mean"]
# The clamped plate's centreline moment under a uniform load, over the beam's rho a L^2 / 2
# (docs/VERIFICATION.md, converged 1.1103 on 32x16): the peak stress's quasi-static estimate.
CENTRELINE_FACTOR = 1.11


def hub_motion(t, omega, period):
    """omega_2 and domega_2 of the paper's spin-up at times t (array)."""
    t = np.asarray(t, dtype=float)
    a = 2.0 * np.pi * t / period
    w = np.where(t <= period, omega / period * (t - period / (2.0 * np.pi) * np.sin(a)), omega)
    dw = np.where(t <= period, omega / period * (1.0 - np.cos(a)), 0.0)
    return w, dw


def input_signals(omega, period, stop_time, interval):
    """Structured array ('time', 'omega_2', 'domega_2', other inputs 0) on the communication grid."""
    n = int(round(stop_time / interval))
    t = np.arange(n + 1) * interval
    w, dw = hub_motion(t, omega, period)
    # Every input is given (zero where unused), so fmpy does not warn about missing ones.
    names = ["time"] + [f"{q}_{i}" for q in ("omega", "domega", "accel") for i in (1, 2, 3)]
    sig = np.zeros(n + 1, dtype=[(name, np.float64) for name in names])
    sig["time"], sig["omega_2"], sig["domega_2"] = t, w, dw
    return sig


def run_case(fmu, omega, period, stop_time, interval, variant, mesh=None, progress=None,
             start_values=None):
    """Simulates one case. Returns (result structured array, failure message or None).

    A failing step (the traditional model's divergence) raises fmpy's FMICallException inside
    simulate_fmu; the recorder's samples up to the last good communication point are kept.
    """
    from fmpy import simulate_fmu
    from fmpy.fmi1 import FMICallException

    sv = dict(VARIANTS[variant])
    if mesh is not None:
        sv["n_elements_length"], sv["n_elements_width"] = int(mesh[0]), int(mesh[1])
    if start_values:
        sv.update(start_values)
    holder = {}
    last_report = [-1.0]

    def step_finished(t, recorder):
        holder["recorder"] = recorder
        if progress is not None and t - last_report[0] >= 0.25:
            last_report[0] = t
            progress(t)
        return True

    failure = None
    try:
        result = simulate_fmu(fmu, start_time=0.0, stop_time=stop_time, output_interval=interval,
                              input=input_signals(omega, period, stop_time, interval),
                              start_values=sv, output=OUTPUTS, step_finished=step_finished)
    except FMICallException as e:
        rec = holder.get("recorder")
        result = rec.result() if rec is not None else None
        t_fail = float(result["time"][-1]) if result is not None and len(result) else 0.0
        failure = f"{e} (last good t = {t_fail:.2f} s)"
    if progress is not None:
        progress(float(result["time"][-1]) if result is not None and len(result) else 0.0)
    return result, failure


def write_csv(path, result, failure):
    names = result.dtype.names
    with open(path, "w", newline="") as f:
        if failure:
            f.write(f"# run ended early: {failure}\n")
        w = csv.writer(f)
        w.writerow(names)
        for row in result:
            w.writerow([repr(float(row[n])) for n in names])


def rel_diff(t_a, u_a, t_b, u_b):
    """max_t |u_a - u_b| / max_t |u_b| on the common time grid (b is the reference)."""
    n = min(len(t_a), len(t_b))
    if n == 0:
        return float("nan")
    assert np.allclose(t_a[:n], t_b[:n]), "runs on different time grids"
    return float(np.max(np.abs(u_a[:n] - u_b[:n])) / np.max(np.abs(u_b[:n])))


def plate_parameters(fmu, start_values=None):
    """The FMU's Real parameter values (defaults or overrides), by name."""
    from fmpy import read_model_description
    md = read_model_description(fmu)
    p = {v.name: float(v.start) for v in md.modelVariables if v.causality == "parameter"
         and v.type == "Real"}
    p.update({k: float(v) for k, v in (start_values or {}).items() if k in p})
    return p


def plate_j22(fmu, start_values=None):
    """J22 = rho W ((R+L)^3 - R^3)/3 from the FMU's own parameter values (defaults or overrides)."""
    p = plate_parameters(fmu, start_values)
    rho, w, length, r = p["areal_density"], p["width"], p["length"], p["hub_radius"]
    return rho * w * ((r + length) ** 3 - r ** 3) / 3.0


def quasi_static_peak_stress(fmu, omega, period):
    """The root stress at the spin-up's largest angular acceleration 2 Omega / T (t = T/2) if
    the plate followed it quasi-statically: the rigid plate's moment about the root line
    rho W L^3 dw / 3 (hub radius 0) with the clamped plate's centreline factor, sigma = 6 m / h^2."""
    p = plate_parameters(fmu)
    m = CENTRELINE_FACTOR * p["areal_density"] * p["length"] ** 3 * (2.0 * omega / period) / 3.0
    return 6.0 * m / p["thickness"] ** 2


def deformed_plates(out, omega, period, fmu3, mesh=(16, 8), stop_time=10.0, h=0.01):
    """The nodal deflections at each model's largest tip deflection of the spin-up to `omega`
    (present and traditional), from the FMI 3.0 FMU's array output deflection_u3 (u3 at the
    four corners of every element, [n_elements_length][n_elements_width][4]) through fmpy's
    FMU3Slave: the mesh is set in Configuration Mode, the hub motion held over each step as
    simulate_fmu holds it. Writes deformed_<omega>_<variant>.csv (nodes x, y, u3) and returns
    {variant: (t, tip, x, y, u3 grids)}, or {} without the FMI 3.0 FMU."""
    if not os.path.isfile(fmu3):
        print(f"paper_spinup: no deformed plate: {fmu3} not found")
        return {}
    import shutil
    from fmpy import extract, read_model_description
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi3 import FMU3Slave
    md = read_model_description(fmu3)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    nx, ny = mesh
    unzipdir = extract(fmu3)
    plates = {}
    try:
        for variant, stiffening in (("present", True), ("traditional", False)):
            s = FMU3Slave(guid=md.guid, unzipDirectory=unzipdir,
                          modelIdentifier=md.coSimulation.modelIdentifier, instanceName=variant)
            s.instantiate()
            s.enterConfigurationMode()
            s.setUInt64([vr["n_elements_length"], vr["n_elements_width"]], [nx, ny])
            s.exitConfigurationMode()
            s.enterInitializationMode(startTime=0.0)
            s.setBoolean([vr["dynamic_stiffening"]], [stiffening])
            s.exitInitializationMode()
            r, length, width = s.getFloat64([vr[k] for k in ("hub_radius", "length", "width")])
            peak = (-math.inf, 0.0, None)
            try:
                for k in range(int(round(stop_time / h))):
                    w, dw = hub_motion(k * h, omega, period)
                    s.setFloat64([vr["omega_2"], vr["domega_2"]], [float(w), float(dw)])
                    s.doStep(k * h, h)
                    (tip,) = s.getFloat64([vr["tip_u3"]])
                    if tip > peak[0]:
                        u3 = s.getFloat64([vr["deflection_u3"]], nValues=4 * nx * ny)
                        peak = (tip, (k + 1) * h, u3)
            except FMICallException:
                pass  # diverged: the peak so far is kept
            finally:
                s.freeInstance()
            tip, t, corners = peak
            if corners is None:
                continue
            # Node (i, j) is the first corner of element (i, j); the far edges close the grid.
            c = np.array(corners).reshape(nx, ny, 4)
            u3 = np.zeros((nx + 1, ny + 1))
            u3[:nx, :ny] = c[:, :, 0]
            u3[nx, :ny] = c[nx - 1, :, 1]
            u3[:nx, ny] = c[:, ny - 1, 3]
            u3[nx, ny] = c[nx - 1, ny - 1, 2]
            x, y = np.meshgrid(r + length * np.arange(nx + 1) / nx,
                               0.5 * width * (2.0 * np.arange(ny + 1) - ny) / ny, indexing="ij")
            path = os.path.join(out, f"deformed_{omega:g}_{variant}.csv")
            with open(path, "w") as f:
                f.write(f"# largest tip_u3 {tip:.17e} m at t = {t:.10f} s\n")
                f.write("x,y,u3\n")
                for row in zip(x.ravel(), y.ravel(), u3.ravel()):
                    f.write(",".join(f"{v:.17e}" for v in row) + "\n")
            plates[variant] = (t, tip, x, y, u3)
    finally:
        shutil.rmtree(unzipdir, ignore_errors=True)
    return plates


def deformed_plate_figure(out, omega, plates):
    """3D surfaces of the deformed plate, present beside traditional, on one u3 scale."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    top = max(np.max(np.abs(p[4])) for p in plates.values())
    fig = plt.figure(figsize=(11, 3.8))
    fig.suptitle(f"The deformed plate at the largest tip deflection of the spin-up to "
                 f"Omega = {omega:g} rad/s (u3 magnified about 8x)")
    for k, (variant, (t, tip, x, y, u3)) in enumerate(plates.items(), 1):
        ax = fig.add_subplot(1, len(plates), k, projection="3d")
        ax.plot_surface(x, y, u3, cmap="viridis", vmin=0.0, vmax=top, edgecolor="k",
                        linewidth=0.2)
        ax.set_title(f"{variant}: tip u3 = {100 * tip:.2f} cm at t = {t:.2f} s")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_zlabel("u3 [m]")
        ax.set_zlim(0.0, top)
        ax.set_box_aspect((1.0, 0.5, 0.25))
        ax.view_init(elev=22, azim=-60)
    fig.tight_layout()
    path = os.path.join(out, "deformed_plate.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def make_plots(out, runs, omegas, stop_time):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    def ax_grid(title):
        fig, axes = plt.subplots(len(omegas), 1, figsize=(8, 3.2 * len(omegas)), squeeze=False)
        fig.suptitle(title)
        return fig, axes[:, 0]

    def finish_axis(ax, o, ylabel):
        ax.set_title(f"Omega = {o:g} rad/s")
        ax.set_xlabel("t [s]")
        ax.set_ylabel(ylabel)
        ax.grid(True)
        ax.legend()

    files = []

    def save(fig, name):
        fig.tight_layout()
        path = os.path.join(out, name)
        fig.savefig(path, dpi=110)
        plt.close(fig)
        files.append(path)

    # Figs. 3-4: present vs traditional.
    if any((o, "present") in runs or (o, "traditional") in runs for o in omegas):
        fig, axes = ax_grid("Tip deflection u3(L, 0): present vs traditional (paper Figs. 3-4)")
        for ax, o in zip(axes, omegas):
            for variant, style in (("present", "-"), ("traditional", "--")):
                if (o, variant) not in runs:
                    continue
                res, fail = runs[(o, variant)]
                label = variant + (" (diverged)" if fail else "")
                ax.plot(res["time"], res["tip_u3"], style, label=label)
                if fail:
                    tf = res["time"][-1]
                    ax.axvline(tf, color="r", lw=0.8, ls=":")
                    ymax = max(0.1, 1.5 * np.max(np.abs(
                        runs.get((o, "present"), (res, None))[0]["tip_u3"])))
                    ax.set_ylim(-0.05, ymax)
                    ax.annotate(f"diverged: fmi2Error at t = {tf:.2f} s\n"
                                f"(tip_u3 = {res['tip_u3'][-1]:.3g} m)", (tf, 0.8 * ymax),
                                xytext=(6, 0), textcoords="offset points", color="r")
            ax.set_xlim(0, stop_time)
            finish_axis(ax, o, "tip_u3 [m]")
        save(fig, "fig3_4_tip_present_vs_traditional.png")
    # Figs. 5-6: FE vs assumed modes.
    if any((o, "assumed_modes") in runs for o in omegas):
        fig, axes = ax_grid("Tip deflection: finite elements vs assumed modes (paper Figs. 5-6)")
        for ax, o in zip(axes, omegas):
            for variant, style, label in (("present", "-", "finite elements"),
                                          ("assumed_modes", "--", "assumed modes")):
                if (o, variant) in runs:
                    res = runs[(o, variant)][0]
                    ax.plot(res["time"], res["tip_u3"], style, label=label)
            finish_axis(ax, o, "tip_u3 [m]")
        save(fig, "fig5_6_fe_vs_assumed_modes.png")
    # Root moment.
    fig, axes = ax_grid("Root moment about a2 of the plate on the hub")
    for ax, o in zip(axes, omegas):
        for variant, style in (("present", "-"), ("traditional", "--"), ("assumed_modes", "-.")):
            if (o, variant) in runs:
                res, fail = runs[(o, variant)]
                ax.plot(res["time"], res["root_moment_2"], style,
                        label=variant + (" (diverged)" if fail else ""))
        ref = next((runs[(o, v)][0] for v in VARIANTS if (o, v) in runs), None)
        if ref is not None and "rigid" in ref.dtype.names:
            ax.plot(ref["time"], ref["rigid"], "k:", label="rigid plate -J22 domega_2")
        finish_axis(ax, o, "root_moment_2 [N m]")
    save(fig, "root_moment.png")
    # Root stress: present vs traditional.
    if any((o, v) in runs for o in omegas for v in ("present", "traditional")):
        fig, axes = ax_grid("Largest root stress root_stress_max: present vs traditional")
        for ax, o in zip(axes, omegas):
            peak = 0.0
            for variant, style in (("present", "-"), ("traditional", "--")):
                if (o, variant) not in runs:
                    continue
                res, fail = runs[(o, variant)]
                stress = res["root_stress_max"] / 1e6
                ax.plot(res["time"], stress, style, label=variant + (" (diverged)" if fail else ""))
                if variant == "present":
                    peak = float(np.max(stress))
                if fail:
                    tf = res["time"][-1]
                    ax.axvline(tf, color="r", lw=0.8, ls=":")
                    ax.annotate(f"diverged at t = {tf:.2f} s\n(root stress {stress[-1]:.0f} MPa)",
                                (tf, 2.5 * peak), xytext=(6, 0), textcoords="offset points",
                                color="r")
            if (o, "traditional") in runs and runs[(o, "traditional")][1]:
                ax.set_ylim(0.0, 3.0 * peak)  # the diverging curve leaves the plot
            ref = runs.get((o, "present"), (None,))[0]
            if ref is not None and "quasi_static" in ref.dtype.names:
                ax.axhline(ref["quasi_static"][0] / 1e6, color="k", ls=":", lw=0.8,
                           label="quasi-static peak estimate")
            ax.set_xlim(0, stop_time)
            finish_axis(ax, o, "root_stress_max [MPa]")
        save(fig, "root_stress.png")
    return files


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--omega", type=float, nargs="+", default=[10.0, 20.0],
                    help="final spin rates Omega [rad/s] (default 10 20)")
    ap.add_argument("--period", type=float, default=5.0, help="spin-up time T [s] (default 5)")
    ap.add_argument("--stop-time", type=float, default=None, help="end time [s] (default 10)")
    ap.add_argument("--interval", type=float, default=0.01,
                    help="communication step = fmpy output_interval [s] (default 0.01)")
    ap.add_argument("--mesh", type=int, nargs=2, metavar=("NX", "NY"), default=None,
                    help="finite elements along the length and across the width (NY even)")
    ap.add_argument("--variant", choices=["present", "traditional", "assumed_modes", "all"],
                    default="all")
    ap.add_argument("--fmu", default=DEFAULT_FMU, help="path of FlexPlate.fmu")
    ap.add_argument("--fmu3", default=None,
                    help="path of FlexPlate-fmi3.fmu, for the deformed plate (default: beside "
                         "--fmu)")
    ap.add_argument("--out", default=os.path.join(ROOT, "results"), help="output folder")
    ap.add_argument("--quick", action="store_true",
                    help="short run for smoke tests (stop time 3.5 s unless given)")
    args = ap.parse_args(argv)
    stop_time = args.stop_time if args.stop_time is not None else (3.5 if args.quick else 10.0)
    if not os.path.isfile(args.fmu):
        sys.exit(f"paper_spinup: {args.fmu} not found; build it with packaging/build_fmu.sh")
    os.makedirs(args.out, exist_ok=True)
    variants = list(VARIANTS) if args.variant == "all" else [args.variant]
    omegas = [float(o) for o in args.omega]
    j22 = plate_j22(args.fmu)

    cases = [(o, v) for o in omegas for v in variants]
    runs = {}
    t_start = wallclock.time()
    for i, (o, v) in enumerate(cases, 1):
        def progress(t, i=i, o=o, v=v):
            frac = min(1.0, t / stop_time)
            bar = "#" * int(30 * frac) + "." * (30 - int(30 * frac))
            sys.stdout.write(f"\r[{i}/{len(cases)}] Omega={o:g} {v:<13} [{bar}] t={t:5.2f} s")
            sys.stdout.flush()
        res, fail = run_case(args.fmu, o, args.period, stop_time, args.interval, v, args.mesh,
                             progress)
        sys.stdout.write("  diverged\n" if fail else "  ok\n")
        # Rigid reference with the input held over the step that ended at each sample.
        _, dw_held = hub_motion(np.maximum(res["time"] - args.interval, 0.0), o, args.period)
        from numpy.lib import recfunctions as rfn
        res = rfn.append_fields(res, ["rigid", "quasi_static"],
                                [-j22 * dw_held,
                                 np.full(len(res), quasi_static_peak_stress(args.fmu, o,
                                                                            args.period))],
                                usemask=False)
        runs[(o, v)] = (res, fail)
        write_csv(os.path.join(args.out, f"spinup_{o:g}_{v}.csv"), res, fail)
    elapsed = wallclock.time() - t_start

    lines = [f"FlexPlate spin-up about a2, T = {args.period:g} s, stop {stop_time:g} s, "
             f"step {args.interval:g} s, mesh {args.mesh or 'default'}; {len(cases)} runs in "
             f"{elapsed:.1f} s",
             f"{'Omega':>6} {'variant':<14} {'max tip_u3 [m]':>15} {'at t [s]':>9} "
             f"{'tip at end [m]':>15} {'max|M2| [N m]':>14} {'max|M2-rigid|':>14} "
             f"{'max stress [MPa]':>16} {'at t [s]':>9}  status"]
    for (o, v), (res, fail) in runs.items():
        k = int(np.argmax(res["tip_u3"]))
        status = f"DIVERGED at t = {res['time'][-1]:.2f} s (fmi2Error)" if fail else "ok"
        ks = int(np.argmax(res["root_stress_max"]))
        lines.append(f"{o:6g} {v:<14} {res['tip_u3'][k]:15.6e} {res['time'][k]:9.2f} "
                     f"{res['tip_u3'][-1]:15.6e} {np.max(np.abs(res['root_moment_2'])):14.4f} "
                     f"{np.max(np.abs(res['root_moment_2'] - res['rigid'])):14.4f} "
                     f"{res['root_stress_max'][ks] / 1e6:16.3f} {res['time'][ks]:9.2f}  "
                     f"{status}")
    for o in omegas:
        if (o, "present") in runs and (o, "assumed_modes") in runs:
            fe, am = runs[(o, "present")][0], runs[(o, "assumed_modes")][0]
            d = rel_diff(am["time"], am["tip_u3"], fe["time"], fe["tip_u3"])
            paper = PAPER_DIFF.get(o)
            ptxt = f"(paper: {paper:g} %)" if paper is not None else "(paper: no value)"
            lines.append(f"Omega = {o:g}: max_t|u_AM - u_FE| / max_t|u_FE| = {100 * d:.2f} % "
                         f"{ptxt}")
    lines.append(f"rigid-plate reference: J22 = rho W L^3 / 3 = {j22:.6g} kg m^2")
    lines.append("quasi-static peak root stress 6 (1.11 rho L^3 2 Omega / (3 T)) / h^2: " + ", ".join(
        f"Omega = {o:g}: {quasi_static_peak_stress(args.fmu, o, args.period) / 1e6:.2f} MPa"
        for o in omegas))
    files = make_plots(args.out, runs, omegas, stop_time)
    # The traditional model stays bounded at Omega = 10 (below its 12.57 rad/s limit).
    fmu3 = args.fmu3 or os.path.join(os.path.dirname(args.fmu), "FlexPlate-fmi3.fmu")
    plates = deformed_plates(args.out, min(omegas), args.period, fmu3)
    if plates:
        files.append(deformed_plate_figure(args.out, min(omegas), plates))
        lines.append("deformed plate (16x8 mesh) at the largest tip deflection, Omega = "
                     f"{min(omegas):g}: " + ", ".join(
                         f"{v} {100 * p[1]:.3f} cm at t = {p[0]:.2f} s"
                         for v, p in plates.items()))
    summary = "\n".join(lines)
    with open(os.path.join(args.out, "summary.txt"), "w") as f:
        f.write(summary + "\n")
    print()
    print(summary)
    print("wrote " + ", ".join(os.path.relpath(p) for p in files) + f" and CSVs in {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
