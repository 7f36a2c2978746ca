#!/usr/bin/env python3
"""Runs the spacecraft SSP package (examples/ssp) in a co-simulation master someone else wrote.

    run_ssp.py --master libcosim|fmpy|script [--system spacecraft|wings] [--scenario slew|pulse]

Masters:
- libcosim: libcosimpy's CosimExecution.from_ssp_file with a fixed step (libcosim's
  fixed_step_algorithm: every FMU steps from the same time with the inputs transferred after the
  previous step, i.e. Jacobi; initial values propagated by N iterations in initialization mode).
- fmpy: fmpy.ssp.simulation.simulate_ssp, also Jacobi, with the .ssd's parameter values passed
  as its parameter_set. Documented differences from libcosim: it starts every connector at 0.0
  instead of propagating the initial outputs (so the first step's inputs are 0), labels each row
  with the step's START time although the values are those after the step (shifted by +h here),
  accumulates time by adding h, and converts Boolean parameters from their text as True always
  (the packages set none).
- script: the same Jacobi master written out over fmpy's FMU2Slave in ~40 lines, in libcosim's
  order (the "fmpy script loop of the same system"); it agrees with libcosim to round-off.

Systems (examples/ssp/build_ssp.py): spacecraft = FlexSpacecraft.fmu + AttitudeController;
wings = RigidHub + two FlexPlate.fmu + AttitudeController (what a user without FlexSpacecraft
builds; its hub-plate coupling lags one step, docs/COUPLING.md). Each row at t_k holds the
values after the step that ended at t_k. Writes ssp_<system>_<scenario>_<master>.csv and .png
(attitude error, wheel torque, tip deflections, hub rate) into --out (default results/).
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
sys.path.insert(0, os.path.join(HERE, "ssp"))
import build_ssp  # noqa: E402

MASTERS = ("libcosim", "fmpy", "script")

# CSV column -> the (component, variable) pairs whose values it adds up, per system.
COLUMNS = {
    "wings": {
        "attitude_error_2": [("controller", "attitude_error_2")],
        "wheel_torque_2": [("controller", "wheel_torque_2")],
        "torque_2": [("controller", "torque_2")],
        "omega_2": [("hub", "omega_2")],
        "domega_2": [("hub", "domega_2")],
        "tip_u3_pos": [("wing_pos", "tip_u3")],
        "tip_u3_neg": [("wing_neg", "tip_u3")],
        "plates_moment_2": [("wing_pos", "root_moment_2"), ("wing_neg", "root_moment_2")],
    },
    "spacecraft": {
        "attitude_error_2": [("controller", "attitude_error_2")],
        "wheel_torque_2": [("controller", "wheel_torque_2")],
        "torque_2": [("controller", "torque_2")],
        "omega_2": [("spacecraft", "omega_2")],
        "domega_2": [("spacecraft", "domega_2")],
        "tip_u3_pos": [("spacecraft", "tip_u3_1")],
        "tip_u3_neg": [("spacecraft", "tip_u3_2")],
        "plates_moment_2": [("spacecraft", "plates_moment_2")],
    },
}


def run_libcosim(ssp, system, h, stop):
    """libcosim's fixed-step master on the .ssp. Returns ({column: array}, failure or None)."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    log_output_level(CosimLogLevel.ERROR)
    ex = CosimExecution.from_ssp_file(ssp, step_size=int(round(h * 1e9)))
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    index = {s.name.decode(): s.index for s in ex.slave_infos()}
    refs = {c: {v.name.decode(): v.reference for v in ex.slave_variables(i)}
            for c, i in index.items()}
    cols = COLUMNS[system]
    rows, failure = [], None
    n = int(round(stop / h))
    for k in range(1, n + 1):
        if not ex.step(1):
            failure = f"libcosim step failed at t = {(k - 1) * h:.4f} s"
            break
        row = [k * h]
        for pairs in cols.values():
            row.append(sum(obs.last_real_values(index[c], [refs[c][v]])[0] for c, v in pairs))
        rows.append(row)
    return as_columns(rows, cols), failure


def ssd_parameter_set(ssp):
    """The .ssd's component parameter values as one fmpy ParameterSet named component.var."""
    from fmpy.ssp.ssd import Parameter, ParameterSet, find_components, read_ssd
    ssd = read_ssd(ssp)
    out = ParameterSet(name="ssd")
    for comp in find_components(ssd.system):
        for binding in comp.parameterBindings:
            for ps in binding.parameterValues:
                for p in ps.parameters:
                    q = Parameter(name=f"{comp.name}.{p.name}")
                    q.type, q.value = p.type, p.value
                    out.parameters.append(q)
    return out


def run_fmpy(ssp, system, h, stop):
    """fmpy's simulate_ssp. Rows relabelled to the end of their step (see the module doc)."""
    from fmpy.ssp.simulation import simulate_ssp
    r = simulate_ssp(ssp, stop_time=stop, step_size=h, parameter_set=ssd_parameter_set(ssp))
    n = int(round(stop / h))
    cols = COLUMNS[system]
    rows = []
    for k, rec in enumerate(r[:n], start=1):
        rows.append([k * h] + [sum(rec[f"{c}.{v}"] for c, v in pairs) for pairs in cols.values()])
    return as_columns(rows, cols), None


def run_script(ssp, system, h, stop):
    """A Jacobi master over fmpy's FMU2Slave, in libcosim's order, on the same .ssp."""
    from fmpy import extract, read_model_description
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import FMU2Slave
    from fmpy.ssp.ssd import find_components, get_connections, read_ssd
    ssd = read_ssd(ssp)
    comps = find_components(ssd.system)
    conns = [(a.parent.name, a.name, b.parent.name, b.name) for a, b in get_connections(ssd.system)]
    unzip = extract(ssp)
    slaves, vrs, dirs = {}, {}, []
    try:
        for comp in comps:
            d = extract(os.path.join(unzip, comp.source))
            dirs.append(d)
            md = read_model_description(d)
            vrs[comp.name] = {v.name: (v.valueReference, v.type) for v in md.modelVariables}
            s = FMU2Slave(guid=md.guid, unzipDirectory=d, instanceName=comp.name,
                          modelIdentifier=md.coSimulation.modelIdentifier)
            s.instantiate()
            s.setupExperiment(startTime=0.0)
            for binding in comp.parameterBindings:
                for ps in binding.parameterValues:
                    for p in ps.parameters:
                        vr, typ = vrs[comp.name][p.name]
                        if typ == "Real":
                            s.setReal([vr], [float(p.value)])
                        elif typ == "Boolean":
                            s.setBoolean([vr], [p.value in ("true", "1")])
                        else:
                            s.setInteger([vr], [int(p.value)])
            s.enterInitializationMode()
            slaves[comp.name] = s

        def get(c, v):
            return slaves[c].getReal([vrs[c][v][0]])[0]

        def transfer():
            values = [get(a, ac) for a, ac, _, _ in conns]   # every output first, then every input
            for (_, _, b, bc), x in zip(conns, values):
                slaves[b].setReal([vrs[b][bc][0]], [x])

        for _ in comps:                                      # libcosim: N iterations in init mode
            transfer()
        for s in slaves.values():
            s.exitInitializationMode()
        transfer()
        cols = COLUMNS[system]
        rows, failure = [], None
        for k in range(int(round(stop / h))):
            try:
                for s in slaves.values():
                    s.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
            except FMICallException as e:
                failure = f"{e} at t = {k * h:.4f} s"
                break
            # Read after doStep, before the new inputs are set (as libcosim caches them): a
            # plate's root moment read after setReal would already answer the new inputs.
            rows.append([(k + 1) * h] + [sum(get(c, v) for c, v in pairs) for pairs in cols.values()])
            transfer()
        return as_columns(rows, cols), failure
    finally:
        for s in slaves.values():
            try:
                s.terminate()
            except Exception:
                pass
            s.freeInstance()
        for d in dirs + [unzip]:
            shutil.rmtree(d, ignore_errors=True)


RUNNERS = {"libcosim": run_libcosim, "fmpy": run_fmpy, "script": run_script}


def as_columns(rows, cols):
    a = np.array(rows, dtype=float).reshape(-1, 1 + len(cols))
    return {"time": a[:, 0], **{name: a[:, i + 1] for i, name in enumerate(cols)}}


def run(master, system="spacecraft", scenario="slew", h=build_ssp.STEP, stop=build_ssp.STOP,
        ssp=None, out=build_ssp.OUT):
    """Builds the package (unless given) and runs it. Returns ({column: array}, failure)."""
    ssp = ssp or build_ssp.pack(system, scenario, out)
    return RUNNERS[master](ssp, system, h, stop)


def write_csv(path, d, failure=None, comment=""):
    with open(path, "w", newline="") as f:
        if comment:
            f.write(f"# {comment}\n")
        if failure:
            f.write(f"# run ended early: {failure}\n")
        w = csv.writer(f)
        w.writerow(list(d))
        for i in range(len(d["time"])):
            w.writerow([repr(float(d[k][i])) for k in d])


def plot(path, d, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(4, 1, figsize=(9, 10), sharex=True)
    t = d["time"]
    axes[0].plot(t, np.degrees(d["attitude_error_2"]))
    axes[1].plot(t, d["wheel_torque_2"], label="wheel")
    axes[1].plot(t, d["torque_2"], "--", label="total on the hub")
    axes[2].plot(t, d["tip_u3_pos"], label="wing at +a1")
    axes[2].plot(t, d["tip_u3_neg"], label="wing at −a1")
    axes[3].plot(t, d["omega_2"])
    for ax, yl in zip(axes, ["attitude error about a2 [deg]", "torque about a2 [N m]",
                             "tip_u3 [m]", "ω2 [rad/s]"]):
        ax.set_ylabel(yl)
        ax.grid(True)
    axes[1].legend(fontsize=8)
    axes[2].legend(fontsize=8)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--master", choices=MASTERS, required=True)
    ap.add_argument("--system", choices=build_ssp.SYSTEMS, default="spacecraft")
    ap.add_argument("--scenario", choices=build_ssp.SCENARIOS, default="slew")
    ap.add_argument("--step", type=float, default=build_ssp.STEP, help="communication step [s]")
    ap.add_argument("--stop-time", type=float, default=build_ssp.STOP)
    ap.add_argument("--ssp", default=None, help="a package to run (default: build it)")
    ap.add_argument("--out", default=os.path.join(ROOT, "results"))
    ap.add_argument("--quick", action="store_true", help="2 s instead of 4 s (smoke tests)")
    args = ap.parse_args(argv)
    if args.quick:
        args.stop_time = 2.0
    os.makedirs(args.out, exist_ok=True)
    d, failure = run(args.master, args.system, args.scenario, args.step, args.stop_time, args.ssp)
    stem = os.path.join(args.out, f"ssp_{args.system}_{args.scenario}_{args.master}")
    desc = (f"{args.system} ({args.scenario}) in {args.master}, step {args.step:g} s, "
            f"stop {args.stop_time:g} s")
    write_csv(stem + ".csv", d, failure, desc)
    plot(stem + ".png", d, desc)
    print(f"{desc}: peak |attitude error| {math.degrees(np.max(np.abs(d['attitude_error_2']))):.4f} deg, "
          f"peak |wheel torque| {np.max(np.abs(d['wheel_torque_2'])):.4f} N m, "
          f"peak |tip_u3| {np.max(np.abs(d['tip_u3_pos'])):.4e} m"
          + (f"; FAILED: {failure}" if failure else ""))
    print(f"wrote {stem}.csv and {stem}.png")
    return 1 if failure else 0


if __name__ == "__main__":
    sys.exit(main())
