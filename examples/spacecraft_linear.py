#!/usr/bin/env python3
"""FlexSpacecraft's linear model for the attitude engineer: torque_2 → omega_2 at rest and at a spin.

The model comes from `linearize_spacecraft` (docs/LINEAR_MODELS.md, "FlexSpacecraft"): two of
the paper's plates as wings along ±a1 on FlexSpacecraft's default hub (50 kg, 5 kg m²).

- Bode magnitude of torque_2 → omega_2: at rest (the rigid body's 1/(J s) with the wings'
  pole-zero pairs; the zeros are the frequencies of a wing clamped to a fixed hub), and at a
  spin Ω = 3 rad/s about a3, present against traditional (dynamic_stiffening = false). a3 is
  the spacecraft's major axis (the wings lie in the a1-a2 plane), so the spin is a stable
  steady motion, the one a spin-stabilized spacecraft flies; the spin stiffens the wings'
  bending (u3 is along the spin axis: the rotating cantilever of docs/VERIFICATION.md), which only the
  present model has, and turns the rigid body's 1/(J s) into the nutation pole pair
  s/(J (s² + ω_n²)). At Ω = 3 rad/s (Ω/ω_1 = 0.24) the first pair moves up by 3 %.
- The poles against a time response: the FlexSpacecraft FMU (fmpy) at the same spin after a
  short torque_2 pulse; the frequencies of omega_1 (nutation, a least-squares sine fit) and of
  tip_u3_1 − tip_u3_2 (the wings' antisymmetric bending, the windowed spectral peak), beside
  the nearest poles.

Writes spacecraft_linear_bode.csv, spacecraft_linear_check.txt and spacecraft_linear.png to
--out (default results/); `--quick` uses 4×2 plates and a shorter run (smoke tests).
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import subprocess
import sys

# Small dense matrices: BLAS threads only contend with each other (set before numpy loads).
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
DEFAULT_FMU = os.path.join(ROOT, "target", "fmu", "FlexSpacecraft.fmu")
SPIN = 3.0  # rad/s about a3
PULSE = (0.05, 0.1)  # torque_2 [N m] for [s]


def linearize(spin, traditional, mesh, workdir):
    name = f"spacecraft_linear_{spin:g}_{'trad' if traditional else 'present'}.json"
    path = os.path.join(workdir, name)
    cmd = ["cargo", "run", "--quiet", "--release", "--bin", "linearize_spacecraft", "--",
           "--omega", "0", "0", str(spin), "--mesh", str(mesh[0]), str(mesh[1]), "--out", path]
    if traditional:
        cmd.append("--no-stiffening")
    p = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"spacecraft_linear: linearize_spacecraft failed: {p.stderr}")
    with open(path) as f:
        d = json.load(f)
    return {k: np.array(d[k]) for k in "ABCD"} | {"inputs": d["inputs"], "outputs": d["outputs"]}


def frequency_response(lm, inp, out, w):
    """G(iw) = c (iw I − A)⁻¹ b + d through the complex Schur form A = Z T Zᴴ (triangular
    solves per frequency; robust where the rigid body makes A defective)."""
    from scipy.linalg import schur, solve_triangular
    b = lm["B"][:, lm["inputs"].index(inp)]
    c, d = lm["C"][lm["outputs"].index(out)], lm["D"][lm["outputs"].index(out),
                                                     lm["inputs"].index(inp)]
    t, z = schur(lm["A"].astype(complex), output="complex")
    zb, cz = z.conj().T @ b, c @ z
    eye = np.eye(t.shape[0])
    return np.array([cz @ solve_triangular(1j * x * eye - t, zb) + d for x in w])


def frequencies(z, tol=1e-6):
    return np.sort(z.imag[z.imag > tol])


def poles(lm):
    return frequencies(np.linalg.eigvals(lm["A"]))


def zeros(lm, inp, out):
    """The zeros of a relative-degree-one SISO channel: the eigenvalues of A − b (cA)/(cb) (one
    extra at 0), those that no pole cancels."""
    a, b = lm["A"], lm["B"][:, lm["inputs"].index(inp)]
    c = lm["C"][lm["outputs"].index(out)]
    z = frequencies(np.linalg.eigvals(a - np.outer(b, c @ a) / (c @ b)))
    p = poles(lm)
    return np.array([x for x in z if np.min(np.abs(p - x)) > 1e-5 * x])


def fmu_pulse_response(fmu_path, spin, mesh, t_end, h=0.01):
    """omega_1 and tip_u3_1 − tip_u3_2 of the FMU at steady spin after the torque_2 pulse."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave
    md = read_model_description(fmu_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzip = extract(fmu_path)
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzip,
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="linear")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    # 1 ms internal steps: generalized-α's period error, ~(ω h)²/12, is then 2e-5 at the
    # wings' bending (2e-3 at the default 10 ms).
    s.setReal([vr["omega_start_3"], vr["max_internal_step"]], [spin, 1e-3])
    s.setInteger([vr["n_elements_length"], vr["n_elements_width"]], list(mesh))
    s.exitInitializationMode()
    names = ["omega_1", "omega_2", "tip_u3_1", "tip_u3_2"]
    t, rows = 0.0, []
    for k in range(int(round(t_end / h))):
        s.setReal([vr["torque_2"]], [PULSE[0] if t < PULSE[1] - 1e-9 else 0.0])
        s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t = (k + 1) * h
        rows.append([t, *s.getReal([vr[n] for n in names])])
    s.terminate()
    s.freeInstance()
    return np.array(rows)


def zero_crossing_frequency(t, x):
    """The mean frequency [rad/s] between the first and the last zero crossing (linear
    interpolation): π per crossing."""
    i = np.nonzero(np.sign(x[:-1]) * np.sign(x[1:]) < 0)[0]
    tc = t[i] - x[i] * (t[i + 1] - t[i]) / (x[i + 1] - x[i])
    return np.pi * (len(tc) - 1) / (tc[-1] - tc[0])


def spectral_peak(t, x, guess, span):
    """The frequency [rad/s] of the largest Hann-windowed DFT magnitude of x within guess ± span
    (a bounded scalar search: no bin grid, the window's side lobes keep the other modes out)."""
    from scipy.optimize import minimize_scalar
    x = (x - np.polyval(np.polyfit(t, x, 1), t)) * np.hanning(len(t))
    res = minimize_scalar(lambda w: -abs(np.sum(x * np.exp(-1j * w * t))),
                          bounds=(guess - span, guess + span), method="bounded",
                          options={"xatol": 1e-7})
    return res.x


def fitted_frequency(t, x, guess):
    """The frequency [rad/s] of the least-squares fit c + a sin(w t) + b cos(w t) (for a
    record of a few periods, where zero crossings feel every faster wiggle)."""
    from scipy.optimize import curve_fit
    def model(t, w, a, b, c):
        return c + a * np.sin(w * t) + b * np.cos(w * t)
    amp = np.max(np.abs(x))
    (w, *_), _ = curve_fit(model, t, x, p0=[guess, amp, amp, 0.0])
    return w


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--fmu", default=DEFAULT_FMU)
    ap.add_argument("--out", default=os.path.join(ROOT, "results"))
    ap.add_argument("--quick", action="store_true", help="4x2 plates, short run (smoke tests)")
    args = ap.parse_args(argv)
    if not os.path.isfile(args.fmu):
        sys.exit(f"spacecraft_linear: {args.fmu} not found; build it with packaging/build_fmu.sh")
    os.makedirs(args.out, exist_ok=True)
    mesh = (4, 2) if args.quick else (8, 4)
    models = {"rest": linearize(0.0, False, mesh, args.out),
              "present": linearize(SPIN, False, mesh, args.out),
              "traditional": linearize(SPIN, True, mesh, args.out)}
    w = np.logspace(-1.5, np.log10(300.0), 200 if args.quick else 600)
    w = np.sort(np.concatenate([w, np.linspace(11.0, 17.0, 200)]))
    g = {k: frequency_response(m, "torque_2", "omega_2", w) for k, m in models.items()}
    with open(os.path.join(args.out, "spacecraft_linear_bode.csv"), "w", newline="") as f:
        wr = csv.writer(f)
        wr.writerow(["w", *[f"abs_{k}" for k in g]])
        for i, x in enumerate(w):
            wr.writerow([x, *[abs(g[k][i]) for k in g]])

    lines = []
    for k, m in models.items():
        lines.append(f"{k}: poles {np.round(poles(m)[:6], 4).tolist()}, "
                     f"zeros of torque_2->omega_2 {np.round(zeros(m, 'torque_2', 'omega_2')[:4], 4).tolist()}")

    # The poles against the nonlinear FMU's free response at the spin (present model).
    t_end = 25.0 if args.quick else 45.0
    r = fmu_pulse_response(args.fmu, SPIN, mesh, t_end)
    t, after = r[:, 0], r[:, 0] > PULSE[1] + 0.5
    nutation = fitted_frequency(t[after], r[after, 1],
                                zero_crossing_frequency(t[after], r[after, 1]))
    tips = r[after, 3] - r[after, 4]
    flap = spectral_peak(t[after], tips, zero_crossing_frequency(t[after], tips), 0.5)
    p = poles(models["present"])
    checks = {}
    for name, measured in (("nutation (sine fit)", nutation),
                           ("antisymmetric bending (spectral peak)", flap)):
        pole = p[np.argmin(np.abs(p - measured))]
        checks[name] = (measured, pole)
        lines.append(f"FMU at {SPIN} rad/s about a3, {name}: {measured:.5f} rad/s, nearest pole {pole:.5f} ({measured / pole - 1:+.2e})")
    with open(os.path.join(args.out, "spacecraft_linear_fmu.csv"), "w", newline="") as f:
        wr = csv.writer(f)
        wr.writerow(["time", "omega_1", "omega_2", "tip_u3_1", "tip_u3_2"])
        wr.writerows(r.tolist())
    with open(os.path.join(args.out, "spacecraft_linear_check.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 3, figsize=(16, 4.8))
    style = {"rest": ("k", "-", "at rest"),
             "present": ("C0", "-", f"Ω = {SPIN:g} rad/s about a3, present"),
             "traditional": ("C3", "--", f"Ω = {SPIN:g} rad/s about a3, traditional")}
    for k, (col, ls, label) in style.items():
        ax[0].loglog(w, np.abs(g[k]), color=col, ls=ls, label=label)
        # Linear in ω: a log axis this narrow labels its minor ticks over each other.
        ax[1].semilogy(w, np.abs(g[k]), color=col, ls=ls, label=label)
    j_total = 5.0 + 2 * 7.5 * 0.5 / 3.0
    ax[0].loglog(w, 1.0 / (j_total * w), ":", color="gray", label="rigid body 1/(J s), J = 7.5")
    ax[0].set(xlabel="ω [rad/s]", ylabel="|omega_2 / torque_2| [rad/s / N m]",
              title="torque_2 → omega_2")
    ax[1].set(xlim=(11.0, 17.0), xlabel="ω [rad/s]", title="the wings' first pole-zero pair")
    for a in ax[:2]:
        a.grid(True, which="both", alpha=0.3)
    ax[0].legend(fontsize=8)
    ax[2].plot(t, 1e3 * (r[:, 3] - r[:, 4]), lw=0.6, label="tip_u3_1 − tip_u3_2 [mm]")
    ax[2].plot(t, 1e4 * r[:, 1], label="omega_1 [1e-4 rad/s]")
    ax[2].set(xlabel="t [s]", title=f"FMU after a torque_2 pulse at Ω = {SPIN:g} rad/s")
    # The measured frequencies beside the poles, inside the panel (a title this long is cut).
    ax[2].text(0.02, 0.98, f"nutation {nutation:.4f} rad/s (pole {checks['nutation (sine fit)'][1]:.4f})\n"
               f"bending {flap:.3f} rad/s (pole "
               f"{checks['antisymmetric bending (spectral peak)'][1]:.3f})",
               transform=ax[2].transAxes, va="top", fontsize=8,
               bbox=dict(facecolor="white", alpha=0.8, edgecolor="none"))
    low, high = ax[2].get_ylim()
    ax[2].set_ylim(low, high + 0.35 * (high - low))  # room for the text above the curves
    ax[2].legend(fontsize=8)
    ax[2].grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "spacecraft_linear.png"), dpi=110)


if __name__ == "__main__":
    main()
