#!/usr/bin/env python3
"""Monte-Carlo of FlexSpacecraft slews on Dask: attitude error, settling and root stress.

The spacecraft and slew of examples/solar_array.py (a 500 kg bus, 300 kg m² about each axis, two
2 m × 1 m sandwich wings with a 3 kg tip body, 30° about a2 in 10 s under PD control at
0.5 rad/s with the rigid-body feedforward of the nominal total inertia, 10 ms steps through
examples/flex_spacecraft.py's `fly_slew`), on FlexSpacecraft's fe_modes (`discretization` = 3).
Dispersed per run, uniformly and independently (seeded):

- hub_inertia_11, _22, _33: each nominal × (1 ± --inertia-spread, default 0.1);
- damping_ratio (every mode of both wings): log-uniform in --damping RANGE (default 0.002 0.02);
- tip_mass: nominal (--tip-mass, 3 kg) × (1 ± --tip-mass-spread, default 0.2), its rotary
  inertias tip_inertia_1..3 scaled with it (the same box, denser or lighter);
- the controller's kp and kd: each nominal × (1 ± --gain-spread, default 0.2).

The controller keeps its nominal model: the feedforward uses the nominal total inertia, so a
dispersed hub or tip body leaves a tracking error for the PD loop.

Per run: peak |attitude error| (θ − θ_ref), settling time (after the slew's end, until
|θ − angle| stays within --settle-band, default 5e-4°; empty if not within the run), peak root
stress (the largest of root_stress_max_1 and root_stress_max_2 over the run), and beside them
the final attitude, the peak |domega_2| and the peak |tip_u3_1|.

Usage:
  examples/dispersion.py [--runs N] [--quick] [--out DIR] [--workers N] [--seed S]
  examples/dispersion.py --scheduler tcp://127.0.0.1:8786      # an existing Dask cluster

The work is spread as examples/sweep.py does (its helpers: the local cluster, the FMU scattered
once and extracted once per worker process, the quiet process-wide logger, the progress bar):
runs are batched into chunks, one Dask task per chunk. Every worker process (thread) keeps ONE
FlexSpacecraft instance for all its tasks, re-initialized for every run with fmi2Reset and the
run's parameters; the instances are freed before the cluster closes.

Outputs in --out (default results/):
  dispersion.csv          one row per run: its parameters and results (floats as repr)
  dispersion.png          histograms of the three quantities; the worst run's time history
                          (the largest peak root stress)
  dispersion_summary.txt  counts, percentiles, the worst run's parameters, runs/s per worker
"""

from __future__ import annotations

import argparse
import csv
import math
import os
import sys
import threading
import time as wallclock

import numpy as np

from attitude_control import settling_time
from flex_spacecraft import Spacecraft, fly_slew
from solar_array import HUB, MOUNT, TIP_BODY, rigid_inertia, wing
from sweep import add_cluster_options, cached_fmu, check_fmu_and_out, dask_client, \
    new_instance_name, print_progress, quiet_callbacks, ship_fmu, split_into_chunks

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
DEFAULT_FMU = os.path.join(ROOT, "target", "fmu", "FlexSpacecraft.fmu")
# Uploaded to the workers in this order (each imports only those before it).
MODULES = ("attitude_control", "spacecraft", "flex_spacecraft", "panels", "solar_array", "sweep",
           "dispersion")
EXTRA = ("domega_2", "root_stress_max_1", "root_stress_max_2")  # after fly_slew's 6 columns
HISTORY = ["time", "attitude_error", "torque_2", "tip_u3_1", "tip_u3_2", "omega_2", *EXTRA]
TIP_INERTIAS = ("tip_inertia_1", "tip_inertia_2", "tip_inertia_3")
PARAMS = ["hub_inertia_11", "hub_inertia_22", "hub_inertia_33", "damping_ratio", "tip_mass",
          "kp", "kd"]
RESULTS = ["peak_attitude_error_deg", "settling_time_s", "peak_root_stress_Pa",
           "final_attitude_deg", "peak_abs_domega_2", "peak_abs_tip_u3_1"]
CSV_FIELDS = ["run", *PARAMS, *RESULTS]
QUANTITIES = [("peak_attitude_error_deg", "peak |attitude error| [deg]", 1.0),
              ("settling_time_s", "settling time after the slew [s]", 1.0),
              ("peak_root_stress_Pa", "peak root stress [MPa]", 1e-6)]


def slew_settings(args):
    """The slew as fly_slew reads it (angle [deg], slew_time, stop_time [s], bandwidth)."""
    return argparse.Namespace(angle=args.angle, slew_time=args.slew_time,
                              stop_time=args.stop_time, bandwidth=args.bandwidth)


def nominal_gains(bandwidth, j_tot, zeta=0.7):
    """(kp, kd) of fly_slew's PD at `bandwidth` on the total inertia j_tot."""
    return j_tot * bandwidth ** 2, 2.0 * zeta * bandwidth * j_tot


def base_params(args):
    """The FMU parameters every run shares (the wing, its mesh, the mount, the model)."""
    p = dict(wing(True), n_plates=2, mount_position_1=MOUNT, discretization=args.discretization,
             max_internal_step=args.step, hub_mass=HUB["hub_mass"])
    if args.quick:
        p.update(n_elements_length=4, n_elements_width=2)
    return p


def sample_runs(args):
    """One dict per run: the dispersed parameters (PARAMS), drawn from --seed."""
    rng = np.random.default_rng(args.seed)
    kp0, kd0 = nominal_gains(args.bandwidth, rigid_inertia(True))
    lo, hi = sorted(args.damping)

    def spread(width, n=None):
        return 1.0 + rng.uniform(-width, width, n)

    runs = []
    for i in range(args.runs):
        j = HUB["hub_inertia_22"] * spread(args.inertia_spread, 3)
        zeta = lo * (hi / lo) ** rng.uniform(0.0, 1.0)  # log-uniform; exactly lo if hi = lo
        runs.append({"run": i, "hub_inertia_11": float(j[0]), "hub_inertia_22": float(j[1]),
                     "hub_inertia_33": float(j[2]), "damping_ratio": zeta,
                     "tip_mass": args.tip_mass * float(spread(args.tip_mass_spread)),
                     "kp": kp0 * float(spread(args.gain_spread)),
                     "kd": kd0 * float(spread(args.gain_spread))})
    return runs


def fmu_params(base, run):
    """The FMU parameters of one run: the shared ones, the dispersed hub, damping, tip body."""
    p = dict(base, **{k: run[k] for k in PARAMS[:5]})
    scale = run["tip_mass"] / TIP_BODY["tip_mass"]
    p.update({k: TIP_BODY[k] * scale for k in TIP_INERTIAS})
    return p


# ---- worker side ----------------------------------------------------------------------------

_INSTANCES: dict = {}  # (FMU key, thread) -> Spacecraft, reused for every run of that thread


def spacecraft_for(key, unzipdir, md, params):
    """This thread's instance of the FMU, initialized with `params`: instantiated on the first
    run, fmi2Reset and initialized again on every later one."""
    slot = (key, threading.get_ident())
    sc = _INSTANCES.get(slot)
    if sc is None:
        name = new_instance_name("dispersion")
        sc = Spacecraft(unzipdir, md, name, params, callbacks=quiet_callbacks())
        sc.name = name
        _INSTANCES[slot] = sc
    else:
        sc.fmu.reset()
        sc.initialize(params)
    return sc


def release_instances():
    """Frees every instance of this process (client.run on every worker at the end)."""
    while _INSTANCES:
        _, sc = _INSTANCES.popitem()
        sc.close(failed=True)  # free without terminate: legal after any state
    return os.getpid()


def fly(sc, run, settings, j_nominal, step):
    """The history of one slew (rows as HISTORY) under the run's gains."""
    return fly_slew(sc, j_nominal, settings, step, held_feedforward=True,
                    gains=(run["kp"], run["kd"]), extra=EXTRA)


def evaluate(run, rows, settings, band_deg):
    """The row of the CSV of one run from its history."""
    t, err = rows[:, 0], rows[:, 1]
    angle = math.radians(settings.angle)
    after = t >= settings.slew_time - 1e-9  # θ_ref = angle from the slew's end on
    settled = settling_time(t[after], err[after] + angle, angle, math.radians(band_deg))
    stress = np.maximum(rows[:, 7], rows[:, 8])
    return dict(run, **{
        "peak_attitude_error_deg": math.degrees(float(np.max(np.abs(err)))),
        "settling_time_s": None if settled is None else settled - settings.slew_time,
        "peak_root_stress_Pa": float(np.max(stress)),
        "final_attitude_deg": math.degrees(float(err[-1]) + angle),
        "peak_abs_domega_2": float(np.max(np.abs(rows[:, 6]))),
        "peak_abs_tip_u3_1": float(np.max(np.abs(rows[:, 3])))})


def worse(a, b):
    """Of two (row, history) pairs (or None), the one with the larger peak root stress."""
    if a is None or b[0]["peak_root_stress_Pa"] > a[0]["peak_root_stress_Pa"]:
        return b
    return a


def run_chunk(fmu_key, fmu_bytes, runs, options):
    """A Dask task: the runs of one chunk on this thread's instance. Returns the rows, the
    history of the chunk's largest peak root stress, the compute time and the process id."""
    key = tuple(fmu_key)
    unzipdir, _, md = cached_fmu(key, fmu_bytes)
    settings, base = options["settings"], options["base"]
    start = wallclock.perf_counter()
    rows, worst = [], None
    for run in runs:
        sc = spacecraft_for(key, unzipdir, md, fmu_params(base, run))
        history = fly(sc, run, settings, options["j_nominal"], options["step"])
        row = evaluate(run, history, settings, options["band"])
        rows.append(row)
        worst = worse(worst, (row, history))
    return {"rows": rows, "worst": worst, "seconds": wallclock.perf_counter() - start,
            "pid": os.getpid()}


# ---- client side ----------------------------------------------------------------------------

def task_options(args):
    return {"settings": slew_settings(args), "base": base_params(args), "step": args.step,
            "j_nominal": rigid_inertia(True), "band": args.settle_band}


def run_dispersion(client, fmu_key, fmu_data, runs, options, chunk_size=None):
    """(rows in run order, the worst run's (row, history), per-worker [runs, seconds])."""
    from distributed import as_completed
    n_slots = max(1, sum(client.nthreads().values()))
    n_chunks = math.ceil(len(runs) / chunk_size) if chunk_size else 4 * n_slots
    futures = [client.submit(run_chunk, fmu_key, fmu_data, chunk, options, pure=False)
               for chunk in split_into_chunks(runs, n_chunks)]
    started, rows, worst, per_worker = wallclock.time(), {}, None, {}
    print_progress(0, len(futures), 0, started, "dispersion")
    for i, fut in enumerate(as_completed(futures), 1):
        res = fut.result()
        rows.update((r["run"], r) for r in res["rows"])
        tally = per_worker.setdefault(res["pid"], [0, 0.0])
        tally[0] += len(res["rows"])
        tally[1] += res["seconds"]
        worst = worse(worst, res["worst"])
        print_progress(i, len(futures), len(rows), started, "dispersion")
    return [rows[r["run"]] for r in runs], worst, per_worker


def fmt(value):
    return "" if value is None else repr(value)


def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(CSV_FIELDS)
        for r in rows:
            w.writerow([fmt(r[k]) for k in CSV_FIELDS])


def values(rows, field):
    return np.array([r[field] for r in rows if r[field] is not None], dtype=float)


PERCENTILES = (0, 5, 50, 95, 99, 100)


def summary_lines(rows, worst, per_worker, elapsed, args):
    settled = values(rows, "settling_time_s")
    rates = {pid: n / s for pid, (n, s) in per_worker.items()}
    lines = [f"dispersion: {len(rows)} slews of {args.angle:g} deg about a2 in "
             f"{args.slew_time:g} s ({args.stop_time:g} s runs, {args.step * 1e3:g} ms steps, "
             f"discretization {args.discretization}{', 4x2 plates' if args.quick else ''}), "
             f"seed {args.seed}",
             f"dispersed: hub inertia x(1 +- {args.inertia_spread:g}), damping_ratio "
             f"log-uniform {min(args.damping):g}..{max(args.damping):g}, tip_mass "
             f"{args.tip_mass:g} kg x(1 +- {args.tip_mass_spread:g}), kp and kd x(1 +- "
             f"{args.gain_spread:g})",
             f"settled within {args.settle_band:g} deg: {len(settled)} of {len(rows)} runs",
             "percentiles " + " ".join(f"{p:>10}" for p in
                                       ("min", *[f"p{q}" for q in PERCENTILES[1:-1]], "max"))]
    for field, label, scale in QUANTITIES:
        v = values(rows, field) * scale
        pct = np.percentile(v, PERCENTILES) if len(v) else [math.nan] * len(PERCENTILES)
        lines.append(f"  {label:<34} " + " ".join(f"{x:10.4g}" for x in pct))
    row = worst[0]
    lines.append(f"worst case (largest peak root stress): run {row['run']}: "
                 + ", ".join(f"{k} {row[k]:.6g}" for k in PARAMS)
                 + f"; peak |error| {row['peak_attitude_error_deg']:.4g} deg, settling "
                 f"{fmt(row['settling_time_s'])} s, peak root stress "
                 f"{row['peak_root_stress_Pa'] * 1e-6:.4g} MPa")
    lines.append(f"workers: {len(per_worker)}; runs/s per worker (compute time in tasks): "
                 f"mean {np.mean(list(rates.values())):.2f} ("
                 + ", ".join(f"{rates[p]:.2f}" for p in sorted(rates))
                 + f"); wall clock {elapsed:.1f} s, {len(rows) / elapsed:.2f} runs/s overall; "
                 f"os.cpu_count() = {os.cpu_count()}")
    return lines


def plot(path, rows, worst, args):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig = plt.figure(figsize=(12, 8), layout="constrained")
    grid = fig.add_gridspec(2, 3)
    for col, (field, label, scale) in enumerate(QUANTITIES):
        ax = fig.add_subplot(grid[0, col])
        v = values(rows, field) * scale
        ax.hist(v, bins=min(40, max(5, len(v) // 10)), color="C0")
        ax.axvline(worst[0][field] * scale if worst[0][field] is not None else math.nan,
                   color="C3", ls="--", lw=1, label="worst case")
        ax.set_xlabel(label)
        ax.set_ylabel("runs")
        ax.legend(fontsize=8)
        if field == "settling_time_s" and len(v) < len(rows):
            ax.set_title(f"{len(rows) - len(v)} runs not settled", fontsize=9)
    row, h = worst
    ax = fig.add_subplot(grid[1, :])
    ax.plot(h[:, 0], np.degrees(h[:, 1]), color="C0", label="attitude error θ − θ_ref")
    ax.axhspan(-args.settle_band, args.settle_band, color="C0", alpha=0.15,
               label=f"±{args.settle_band:g}° settling band")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("attitude error [deg]", color="C0")
    ax.axvline(args.slew_time, color="grey", lw=0.8, ls=":")
    ax2 = ax.twinx()
    ax2.plot(h[:, 0], 1e-6 * h[:, 7], color="C3", label="root_stress_max_1")
    ax2.plot(h[:, 0], 1e-6 * h[:, 8], color="C1", ls="--", label="root_stress_max_2")
    ax2.set_ylabel("root stress [MPa]", color="C3")
    lines = ax.get_legend_handles_labels()
    more = ax2.get_legend_handles_labels()
    ax.legend(lines[0] + more[0], lines[1] + more[1], fontsize=8, loc="upper right")
    ax.grid(True)
    ax.set_title(f"worst case (largest peak root stress): run {row['run']}, tip_mass "
                 f"{row['tip_mass']:.3g} kg, damping_ratio {row['damping_ratio']:.3g}, "
                 f"J22 {row['hub_inertia_22']:.4g} kg m², kp {row['kp']:.4g}, kd {row['kd']:.4g}",
                 fontsize=9)
    fig.suptitle(f"FlexSpacecraft dispersion: {len(rows)} slews of {args.angle:g}° in "
                 f"{args.slew_time:g} s, two sandwich wings with tip bodies (fe_modes)")
    fig.savefig(path, dpi=110)
    plt.close(fig)


def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 epilog=__doc__.split("\n\n", 1)[1],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", type=int, default=None, help="runs (default 500; --quick 20)")
    ap.add_argument("--quick", action="store_true", help="20 runs of 30 s on 4x2 plates")
    ap.add_argument("--seed", type=int, default=1, help="seed of the dispersion (default 1)")
    ap.add_argument("--inertia-spread", type=float, default=0.1)
    ap.add_argument("--damping", type=float, nargs=2, default=[0.002, 0.02], metavar=("LO", "HI"))
    ap.add_argument("--tip-mass", type=float, default=TIP_BODY["tip_mass"],
                    help="nominal tip mass [kg] (default 3)")
    ap.add_argument("--tip-mass-spread", type=float, default=0.2)
    ap.add_argument("--gain-spread", type=float, default=0.2)
    ap.add_argument("--angle", type=float, default=30.0, help="slew angle about a2 [deg]")
    ap.add_argument("--slew-time", type=float, default=10.0, help="slew duration [s]")
    ap.add_argument("--stop-time", type=float, default=None, help="run length [s] (40; quick 30)")
    ap.add_argument("--bandwidth", type=float, default=0.5, help="nominal PD bandwidth [rad/s]")
    ap.add_argument("--step", type=float, default=0.01, help="communication step [s]")
    ap.add_argument("--settle-band", type=float, default=5e-4, help="settling band [deg]")
    ap.add_argument("--discretization", type=int, default=3, choices=(1, 2, 3),
                    help="finite_elements (1), assumed_modes (2), fe_modes (3, default)")
    ap.add_argument("--out", default=os.path.join(ROOT, "results"))
    add_cluster_options(ap, "runs")
    ap.add_argument("--fmu", default=DEFAULT_FMU, help="path of FlexSpacecraft.fmu (FMI 2)")
    args = ap.parse_args(argv)
    args.runs = args.runs or (20 if args.quick else 500)
    args.stop_time = args.stop_time or (30.0 if args.quick else 40.0)
    return args


def main(argv=None):
    args = parse_args(argv)
    check_fmu_and_out(args, "dispersion")
    runs = sample_runs(args)
    files = [os.path.join(HERE, m + ".py") for m in MODULES]
    with dask_client(args, files) as client:  # `import dispersion` on every worker
        fmu_key, fmu_data = ship_fmu(client, args.fmu)
        print(f"dispersion: {len(runs)} runs on {len(client.nthreads())} workers at "
              f"{client.scheduler.address}")
        started = wallclock.time()
        rows, worst, per_worker = run_dispersion(client, fmu_key, fmu_data, runs,
                                                 task_options(args), args.chunk_size)
        elapsed = wallclock.time() - started
        client.run(release_instances)
    write_csv(os.path.join(args.out, "dispersion.csv"), rows)
    plot(os.path.join(args.out, "dispersion.png"), rows, worst, args)
    lines = summary_lines(rows, worst, per_worker, elapsed, args)
    with open(os.path.join(args.out, "dispersion_summary.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    print(f"wrote dispersion.csv, dispersion.png and dispersion_summary.txt into {args.out}")
    return 0


if __name__ == "__main__":
    # Run as the module `dispersion` (as sweep.py does): Dask then pickles the task functions
    # by reference, and the FMU cache and the instances are the modules', one per process.
    sys.path.insert(0, HERE)
    import dispersion
    sys.exit(dispersion.main())
