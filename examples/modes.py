"""The mode table of a linear model written by `linearize` or `linearize_spacecraft`: for each of
the lowest vibration modes its frequency and damping, how strongly the main input-output
channels see it (its modal residues), and its shape in words: symmetric or antisymmetric for two
wings (plate 1's generalized coordinates against plate 2's, each in its own frame: the
two-wing spacecraft is symmetric under a half turn about a3, so each mode is one or the other),
bending or torsion for FlexPlate (its two tip corners the same way or opposite).

    python examples/modes.py FILE.json [--modes N] [--json OUT.json] [--into]

--into adds the table to FILE.json itself, as "modes" beside A, B, C, D.

For a mode with eigenvalue λ, right eigenvector v and left eigenvector w (wᴴA = λwᴴ), the
transfer function's partial fraction is G(s) = Σ R/(s − λ) + D with R = (C v)(wᴴ B)/(wᴴ v): the
residue of input j in output k is R[k, j]. A channel's column says |R| of each mode relative to
the largest over all the vibration modes (1: the mode that dominates it; 0.00: the input does
not excite the mode, or the output does not see it). Rigid-body modes (λ = 0, the attitude's double
integrator) have no residue of this form and are left out.
"""

import argparse
import json
import math

import numpy as np
from scipy.linalg import eig

# The channels the table shows, when the model has them: (input, output).
CHANNELS = [
    ("torque_1", "omega_1"), ("torque_2", "omega_2"), ("torque_3", "omega_3"),
    ("force_3", "tip_u3_1"),
    ("domega_2", "tip_u3"), ("domega_2", "root_moment_2"), ("domega_1", "tip_u3_corner_pos"),
    ("accel_3", "tip_u3"),
]
RIGID = 1e-6  # |λ| [rad/s] below which a mode is a rigid-body one


def modes(model, count):
    a, b, c = (np.array(model[k], dtype=float) for k in ("A", "B", "C"))
    lam, left, right = eig(a, left=True, right=True)
    flexible = [i for i in np.argsort(np.abs(lam)) if lam[i].imag > 0 and abs(lam[i]) > RIGID]
    outputs, inputs = model["outputs"], model["inputs"]
    pairs = [(u, y) for u, y in CHANNELS if u in inputs and y in outputs]
    rows = []
    for i in flexible:
        v, w = right[:, i], left[:, i]
        residue = np.outer(c @ v, w.conj() @ b) / (w.conj() @ v)
        rows.append({
            "frequency_rad_s": abs(lam[i]),
            "damping_ratio": -lam[i].real / abs(lam[i]),
            "shape": describe(model["states"], v, dict(zip(outputs, c @ v))),
            "residues": {f"{u}->{y}": abs(residue[outputs.index(y), inputs.index(u)])
                         for u, y in pairs},
        })
    largest = {k: max(r["residues"][k] for r in rows) for k in (rows[0]["residues"] if rows else [])}
    for r in rows:
        r["relative"] = {k: r["residues"][k] / largest[k] if largest[k] else 0.0
                         for k in r["residues"]}
    return rows[:count]


def describe(states, v, y):
    """Symmetric / antisymmetric (two wings: plate 1's coordinates against plate 2's), bending /
    torsion (one plate: its tip corners)."""
    one = np.array([v[k] for k, s in enumerate(states) if s.startswith("plate1_q_")])
    two = np.array([v[k] for k, s in enumerate(states) if s.startswith("plate2_q_")])
    if one.size and two.size and not any(s.startswith("plate3_") for s in states):
        size = max(np.linalg.norm(one), np.linalg.norm(two))
        if size == 0:
            return "hub only"
        same, opposite = np.linalg.norm(one - two) / size, np.linalg.norm(one + two) / size
        return "symmetric" if same < opposite else "antisymmetric"
    if "tip_u3_corner_pos" in y and "tip_u3_corner_neg" in y:
        p, q = y["tip_u3_corner_pos"], y["tip_u3_corner_neg"]
        return "bending" if abs(p - q) < abs(p + q) else "torsion"
    return ""


def table(rows):
    channels = list(rows[0]["residues"]) if rows else []
    lines = ["| ω [rad/s] | f [Hz] | ζ | shape | " + " | ".join(channels) + " |",
             "|---" * (4 + len(channels)) + "|"]
    for r in rows:
        w = r["frequency_rad_s"]
        cells = [f"{r['relative'][k]:.2f}" for k in channels]
        zeta = r["damping_ratio"] if abs(r["damping_ratio"]) > 1e-9 else 0.0
        lines.append(f"| {w:.4f} | {w / (2 * math.pi):.4f} | {zeta:.2g} | "
                     f"{r['shape']} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    parser.add_argument("file", help="JSON of linearize or linearize_spacecraft")
    parser.add_argument("--modes", type=int, default=8, help="how many modes (lowest first)")
    parser.add_argument("--json", help="also write the table (absolute residues) here")
    parser.add_argument("--into", action="store_true",
                        help='add the table to FILE.json as "modes"')
    args = parser.parse_args()
    with open(args.file) as f:
        model = json.load(f)
    rows = modes(model, args.modes)
    print(f"{len(model['states'])} states; the lowest {len(rows)} vibration modes:\n")
    print(table(rows))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=1)
    if args.into:
        model["modes"] = rows
        with open(args.file, "w") as f:
            json.dump(model, f)


if __name__ == "__main__":
    main()
