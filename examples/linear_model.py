#!/usr/bin/env python3
"""Linear models of the spinning plate for control design (the linearize binary's JSON).

About a steady spin Ω about a2 (dω = 0, a0 = 0) the linearize binary writes A, B, C, D and the
second-order parts they are built from (docs/LINEAR_MODELS.md). This script reads them with
json.load + numpy only and shows
- Bode plots of root_moment_2 / domega_2 and tip_u3 / domega_2 at Ω = 0, 10, 20 rad/s, present
  model (dynamic stiffening: the first resonance moves up with Ω) and traditional model (it
  moves down and vanishes past the first frequency at rest, 12.57 rad/s: divergence);
- the poles over Ω, from A(Ω) rebuilt out of the parts of ONE file per model (the LPV form);
- the linear model's step response (accel_3 = 0.05 m/s² at Ω = 10 rad/s) beside the FMU's own
  (fmpy, the difference of runs with and without the step from one settled FMU state). The
  step excites every mode; the deflection is carried by the resolved bending modes and agrees
  to a few 0.1 %, while an acceleration output such as root_force_3 (in the CSV) also carries
  the modes far above the step's Nyquist rate, which the FMU's integrator damps by design
  (generalized-α, ρ∞ = 0.7) and the exact linear model keeps undamped: there the two differ
  by several % of the peak, at those frequencies only.
The plate is the FMU's fe_modes variant (discretization = 3, n_modes 6: 30 states), so it all
runs in seconds. Writes linear_bode.csv, linear_poles.csv, linear_step.csv and linear_model.png
into --out (default results/).
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
DEFAULT_FMU = os.path.join(ROOT, "target", "fmu", "FlexPlate.fmu")
SPINS = (0.0, 10.0, 20.0)
STEP = 0.05  # accel_3 [m/s²]


def linearize(omega2, traditional, workdir):
    path = os.path.join(workdir, f"linear_{omega2:g}_{'trad' if traditional else 'present'}.json")
    cmd = ["cargo", "run", "--quiet", "--release", "--bin", "linearize", "--",
           "--omega", "0", str(omega2), "0", "--discretization", "fe_modes", "--out", path]
    if traditional:
        cmd.append("--no-stiffening")
    p = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"linear_model: linearize failed: {p.stderr}")
    with open(path) as f:
        return json.load(f)


def at(x, omega):
    """X(u) of a part at ω (dω = 0, a0 = 0): the formula of the JSON's docs."""
    v = np.array(x["constant"])
    for i in range(3):
        v = v + omega[i] * np.array(x["omega"][i])
        for j in range(3):
            v = v + omega[i] * omega[j] * np.array(x["omega_omega"][i][j])
    return v


def a_of(parts, omega2):
    m = np.array(parts["M"])
    w = [0.0, omega2, 0.0]
    k, c = at(parts["stiffness"], w), at(parts["damping"], w)
    n = len(m)
    return np.block([[np.zeros((n, n)), np.eye(n)],
                     [-np.linalg.solve(m, k), -np.linalg.solve(m, c)]])


def frequency_response(lm, output, input_, w):
    a, b, c, d = (np.array(lm[k]) for k in "ABCD")
    i, j = lm["outputs"].index(output), lm["inputs"].index(input_)
    n = len(a)
    return np.array([c[i] @ np.linalg.solve(1j * x * np.eye(n) - a, b[:, j]) + d[i, j]
                     for x in w])


def fmu_step_response(fmu_path, omega2, t):
    """tip_u3 and root_force_3 of the FMU (fe_modes) after a step of accel_3 at steady spin."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave
    md = read_model_description(fmu_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzip = extract(fmu_path)
    try:
        s = FMU2Slave(guid=md.guid, unzipDirectory=unzip,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="plate")
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.setInteger([vr["discretization"]], [3])
        s.setReal([vr["max_internal_step"]], [1e-3])
        s.exitInitializationMode()
        s.setReal([vr["omega_2"]], [omega2])
        h, now = t[1] - t[0], 0.0
        for _ in range(100):  # settle 1 s
            s.doStep(currentCommunicationPoint=now, communicationStepSize=h)
            now += h
        start = s.getFMUstate()
        out = [vr["tip_u3"], vr["root_force_3"]]
        runs = []
        for a3 in (STEP, 0.0):
            s.setFMUstate(start)
            s.setReal([vr["accel_3"]], [a3])
            ys = []
            for k in range(len(t)):
                ys.append(s.getReal(out))
                s.doStep(currentCommunicationPoint=now + k * h, communicationStepSize=h)
            runs.append(np.array(ys))
        s.freeFMUstate(start)
        s.terminate()
        s.freeInstance()
    finally:
        shutil.rmtree(unzip, ignore_errors=True)
    return runs[0] - runs[1]


def linear_step_response(lm, t):
    from scipy.linalg import expm
    a, b, c, d = (np.array(lm[k]) for k in "ABCD")
    n, h = len(a), t[1] - t[0]
    j = lm["inputs"].index("accel_3")
    big = np.zeros((n + 1, n + 1))
    big[:n, :n], big[:n, n] = a * h, b[:, j] * h
    e = expm(big)
    phi, gamma = e[:n, :n], e[:n, n]
    rows = [lm["outputs"].index("tip_u3"), lm["outputs"].index("root_force_3")]
    x, ys = np.zeros(n), []
    for _ in t:
        ys.append(c[rows] @ x + d[rows, j] * STEP)
        x = phi @ x + gamma * STEP
    return np.array(ys)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--fmu", default=DEFAULT_FMU)
    ap.add_argument("--out", default=os.path.join(ROOT, "results"))
    ap.add_argument("--quick", action="store_true", help="fewer frequencies and spins")
    args = ap.parse_args(argv)
    if not os.path.isfile(args.fmu):
        sys.exit(f"linear_model: {args.fmu} not found; build it with packaging/build_fmu.sh")
    os.makedirs(args.out, exist_ok=True)
    w = np.logspace(0.5, 2.5, 300 if args.quick else 1200)
    work = tempfile.mkdtemp(prefix="flexplate_linear_")
    try:
        models = {(m, o): linearize(o, m == "traditional", work)
                  for m in ("present", "traditional") for o in SPINS}
    finally:
        shutil.rmtree(work, ignore_errors=True)

    # Bode data.
    bode = {}
    for (m, o), lm in models.items():
        bode[(m, o, "root_moment_2")] = frequency_response(lm, "root_moment_2", "domega_2", w)
        bode[(m, o, "tip_u3")] = frequency_response(lm, "tip_u3", "domega_2", w)
    with open(os.path.join(args.out, "linear_bode.csv"), "w", newline="") as f:
        keys = list(bode)
        wr = csv.writer(f)
        wr.writerow(["w"] + [f"{m}_{o:g}_{y}_mag" for m, o, y in keys]
                    + [f"{m}_{o:g}_{y}_phase_deg" for m, o, y in keys])
        for i, x in enumerate(w):
            wr.writerow([x] + [abs(bode[k][i]) for k in keys]
                        + [np.degrees(np.angle(bode[k][i])) for k in keys])

    # Poles over Ω from the parts of the Ω = 0 files (the LPV form).
    spins = np.linspace(0.0, 30.0, 31 if args.quick else 121)
    poles = {}
    for m in ("present", "traditional"):
        parts = models[(m, 0.0)]["parts"]
        rows = []
        for o in spins:
            ev = np.linalg.eigvals(a_of(parts, o))
            tol = 1e-9 * np.max(np.abs(ev))
            # A divergent mode (a real pair ±σ) has no frequency: its place stays empty, so
            # the modes keep their numbers.
            divergent = int(np.sum((np.abs(ev.imag) <= tol) & (ev.real > tol)))
            freq = np.concatenate([np.full(divergent, np.nan),
                                   np.sort(ev.imag[ev.imag > tol])])[:3]
            rows.append((freq, np.max(ev.real)))
        poles[m] = rows
    with open(os.path.join(args.out, "linear_poles.csv"), "w", newline="") as f:
        wr = csv.writer(f)
        wr.writerow(["omega"] + [f"{m}_{q}" for m in poles
                                 for q in ("freq_1", "freq_2", "freq_3", "max_real")])
        for i, o in enumerate(spins):
            wr.writerow([o] + [v for m in poles for v in (*poles[m][i][0], poles[m][i][1])])

    # Step response at 10 rad/s, present model: the linear model beside the FMU.
    t = np.arange(0.0, 2.0 if args.quick else 4.0, 0.01)
    lin = linear_step_response(models[("present", 10.0)], t)
    fmu = fmu_step_response(args.fmu, 10.0, t)
    with open(os.path.join(args.out, "linear_step.csv"), "w", newline="") as f:
        wr = csv.writer(f)
        wr.writerow(["time", "tip_u3_linear", "tip_u3_fmu", "root_force_3_linear",
                     "root_force_3_fmu"])
        for i, x in enumerate(t):
            wr.writerow([x, lin[i, 0], fmu[i, 0], lin[i, 1], fmu[i, 1]])
    step_err = [np.max(np.abs(lin[:, k] - fmu[:, k])) / np.max(np.abs(lin[:, k]))
                for k in range(2)]

    peaks = {}
    for (m, o, y), g in bode.items():
        if y == "tip_u3":
            i = int(np.argmax(np.abs(g)))
            peaks[(m, o)] = w[i] if 0 < i < len(w) - 1 else float("nan")
    lines = ["first resonance of tip_u3/domega_2 [rad/s] (nan: none, divergent):"]
    for m in ("present", "traditional"):
        lines.append(f"  {m:<12}" + "".join(f"  Ω = {o:4g}: {peaks[(m, o)]:8.3f}" for o in SPINS))
    lines.append(f"step accel_3 = {STEP} m/s² at Ω = 10 rad/s: linear model vs FMU tip_u3 "
                 f"{100 * step_err[0]:.3f} % of the peak (root_force_3 {100 * step_err[1]:.1f} %: "
                 "the modes above the Nyquist rate the FMU's integrator damps)")
    summary = "\n".join(lines)
    with open(os.path.join(args.out, "linear_summary.txt"), "w") as f:
        f.write(summary + "\n")
    print(summary)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(2, 2, figsize=(12, 9))
    colors = {0.0: "C0", 10.0: "C1", 20.0: "C2"}
    styles = {"present": "-", "traditional": "--"}
    for (m, o, y), g in bode.items():
        a = ax[0, 0] if y == "root_moment_2" else ax[0, 1]
        a.loglog(w, np.abs(g), styles[m], color=colors[o], lw=1.0, label=f"{m}, Ω = {o:g}")
    ax[0, 0].set_title("|root_moment_2 / domega_2| [N m / (rad/s²)]")
    ax[0, 1].set_title("|tip_u3 / domega_2| [m / (rad/s²)]")
    for a in ax[0]:
        a.set_xlabel("frequency [rad/s]")
        a.grid(True, which="both", lw=0.3)
        a.legend(fontsize=7)
    for m in poles:
        f = np.array([r[0] for r in poles[m]])
        for q in range(3):
            ax[1, 0].plot(spins, f[:, q], styles[m], color=f"C{q}",
                          label=f"{m} mode {q + 1}")
        growth = np.array([r[1] for r in poles[m]])
        if np.any(growth > 1e-6):
            ax[1, 0].plot(spins[growth > 1e-6], -growth[growth > 1e-6], ":", color="k",
                          label=f"{m}: −(growth rate)")
    ax[1, 0].axvline(12.57, color="grey", lw=0.5)
    ax[1, 0].set_ylim(-30, 200)
    ax[1, 0].set_title("poles over Ω (A(Ω) from the parts of one file per model)")
    ax[1, 0].set_xlabel("Ω about a2 [rad/s]")
    ax[1, 0].set_ylabel("Im s [rad/s]")
    ax[1, 0].grid(True, lw=0.3)
    ax[1, 0].legend(fontsize=7)
    ax[1, 1].plot(t, 1e3 * lin[:, 0], "-", label="tip_u3, linear model")
    ax[1, 1].plot(t, 1e3 * fmu[:, 0], "--", label="tip_u3, FMU")
    ax[1, 1].set_ylabel("tip_u3 [mm]")
    ax[1, 1].set_xlabel("t [s]")
    ax[1, 1].set_title(f"step accel_3 = {STEP} m/s² at Ω = 10 rad/s (present)")
    ax[1, 1].grid(True, lw=0.3)
    ax[1, 1].legend(fontsize=7)
    fig.tight_layout()
    png = os.path.join(args.out, "linear_model.png")
    fig.savefig(png, dpi=110)
    plt.close(fig)
    print(f"wrote {png} and linear_*.csv in {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
