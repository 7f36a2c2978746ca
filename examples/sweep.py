#!/usr/bin/env python3
"""FlexPlate parameter sweep on Dask: peak tip deflection and root moment over (Omega, T).

The paper's spin-up about a2 (docs/DERIVATION.md),

    omega_2(t) = (Omega/T) (t - (T/2 pi) sin(2 pi t / T))   for t <= T,   Omega after,
    domega_2(t) = (Omega/T) (1 - cos(2 pi t / T))            for t <= T,   0 after,

run for every final spin rate Omega and spin-up time T of a grid, for the present model
(dynamic_stiffening = true) and the traditional one (false), each case until T + settle. Inputs
are set at every 0.01 s communication point and held over the step (no input derivatives), as
the main job (examples/paper_spinup.py, fmpy.simulate_fmu) does. The traditional model diverges
once the spin passes the first natural frequency (12.57 rad/s): the FMU refuses the blown-up step
with fmi2Error ("solution diverged at t = ..."), and the case is marked diverged at the time of
the refused communication point; its peaks are those up to the last good point.

Usage:
  examples/sweep.py [--quick] [--out DIR] [--workers N] [--benchmark]
  examples/sweep.py --scheduler tcp://127.0.0.1:8786      # an existing Dask cluster
  # e.g. started by hand:  dask scheduler --host 127.0.0.1 --port 8786 --no-dashboard
  #                        dask worker tcp://127.0.0.1:8786 --nthreads 1 --no-dashboard

Without --scheduler it starts a LocalCluster of --workers processes (one thread each, bound to
127.0.0.1, no dashboard). Cases are batched into chunks, one Dask task per chunk. A task
instantiates ONE FMU2Slave and runs its cases on it with fmi2Reset in between; no instance or
simulation state outlives a task. The FMU itself is sent to the workers once (scattered bytes)
and extracted once per worker process into the worker's local directory, cached by the FMU's
path, mtime and size (a rebuilt FMU is a new entry): workers need no shared file system.

Outputs in --out (default results/):
  sweep.csv   one row per case: model, Omega, T, peak_tip_u3 (max of tip_u3 [m]),
              peak_abs_root_moment_2 (max |root_moment_2| [N m]), diverged, t_diverged [s]
  sweep.png   heat maps of both peaks over (Omega, T), present beside traditional,
              diverged cells grey with x and the divergence time
  benchmark.txt  with --benchmark: runs/s per worker with instance reuse against a new
              instance per run (extraction cached), and against extract + instantiate per
              run (same driver, and fmpy.simulate_fmu)
"""

from __future__ import annotations

import argparse
import atexit
import contextlib
import csv
import hashlib
import itertools
import math
import os
import shutil
import sys
import tempfile
import threading
import time as wallclock
from dataclasses import dataclass

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
DEFAULT_FMU = os.path.join(ROOT, "target", "fmu", "FlexPlate.fmu")

MODELS = {"present": True, "traditional": False}  # model -> dynamic_stiffening
FIRST_FREQUENCY = 12.57  # rad/s, paper plate at rest (docs/VERIFICATION.md): the traditional model's limit
FULL_OMEGAS = [2.0 * i for i in range(1, 13)]  # 2 .. 24 rad/s
FULL_PERIODS = [float(i) for i in range(1, 11)]  # 1 .. 10 s
QUICK_OMEGAS = [5.0, 10.0, 20.0]
QUICK_PERIODS = [1.0, 2.0]
CSV_FIELDS = ["model", "Omega", "T", "peak_tip_u3", "peak_abs_root_moment_2", "diverged",
              "t_diverged"]
INPUTS = ("omega_2", "domega_2")
ALL_INPUTS = tuple(f"{q}_{i}" for q in ("omega", "domega", "accel") for i in (1, 2, 3))
OUTPUTS = ("tip_u3", "root_moment_2")


@dataclass(frozen=True)
class Case:
    model: str
    omega: float
    period: float
    stop_time: float


# ---- the spin-up ----------------------------------------------------------------------------

def hub_motion(t, omega, period):
    """omega_2 and domega_2 of the paper's spin-up at times t (the formula of paper_spinup.py)."""
    t = np.asarray(t, dtype=float)
    a = 2.0 * np.pi * t / period
    w = np.where(t <= period, omega / period * (t - period / (2.0 * np.pi) * np.sin(a)), omega)
    dw = np.where(t <= period, omega / period * (1.0 - np.cos(a)), 0.0)
    return w, dw


def communication_grid(stop_time, interval):
    """t_k = k * interval, k = 0..n (the points fmpy's simulate_fmu steps to, bit for bit)."""
    return np.arange(int(round(stop_time / interval)) + 1) * interval


def make_cases(omegas, periods, settle):
    return [Case(model, float(o), float(p), float(p) + settle)
            for model in MODELS for o in omegas for p in periods]


# ---- worker side: the FMU cache and the instance-reusing driver -----------------------------

_FMU_CACHE: dict = {}  # (path, mtime_ns, size) -> (unzipdir, fmu file, model description)
_FMU_CACHE_LOCK = threading.Lock()


def fmu_identity(path):
    """Cache key of an FMU file: absolute path, modification time and size."""
    st = os.stat(path)
    return (os.path.abspath(path), st.st_mtime_ns, st.st_size)


def worker_scratch_dir():
    """The Dask worker's local directory (removed when the worker closes), else None."""
    try:
        from distributed import get_worker
        return get_worker().local_directory
    except (ImportError, ValueError):
        return None


def cached_fmu(key, fmu_bytes):
    """(unzipdir, fmu_file, model_description) of the FMU, extracted once per process."""
    with _FMU_CACHE_LOCK:
        if key not in _FMU_CACHE:
            from fmpy import extract, read_model_description
            tag = hashlib.sha1(repr(key).encode()).hexdigest()[:12]
            scratch = worker_scratch_dir()
            folder = tempfile.mkdtemp(prefix=f"flexplate-{tag}-", dir=scratch)
            if scratch is None:  # not in a Dask worker: remove it when the process ends
                atexit.register(shutil.rmtree, folder, True)
            fmu_file = os.path.join(folder, os.path.basename(key[0]))
            with open(fmu_file, "wb") as f:
                f.write(fmu_bytes)
            unzipdir = extract(fmu_file, unzipdir=os.path.join(folder, "unzipped"))
            _FMU_CACHE[key] = (unzipdir, fmu_file, read_model_description(fmu_file))
        return _FMU_CACHE[key]


_QUIET_CALLBACKS = None  # one per process, never freed: fmpy's logger proxy is process-wide
_MESSAGES: dict = {}  # instance name (bytes) -> that instance's recent log messages
_INSTANCE_NUMBERS = itertools.count()


def log_to_instance_list(component, instance_name, status, category, message):
    box = _MESSAGES.get(instance_name)
    if box is not None:
        box.append((status, message.decode("utf-8", "replace")))
        del box[:-20]


def quiet_callbacks():
    """FMI callbacks whose logger files messages by instance name instead of printing them.

    fmpy's native proxy, which formats the FMU's variadic log call, keeps ONE Python logger
    per process (the last one registered), so a logger per instance would dangle once its
    instance is gone: one logger lives for the whole process and dispatches by instance name."""
    global _QUIET_CALLBACKS
    with _FMU_CACHE_LOCK:
        if _QUIET_CALLBACKS is None:
            from ctypes import byref
            from fmpy import calloc, free
            from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                                   fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
            from fmpy.logging import addLoggerProxy
            callbacks = fmi2CallbackFunctions()
            callbacks.logger = fmi2CallbackLoggerTYPE(log_to_instance_list)
            callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
            callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
            addLoggerProxy(byref(callbacks))
            _QUIET_CALLBACKS = callbacks
    return _QUIET_CALLBACKS


def new_instance_name(prefix):
    """A name unique in this process, under which the instance's log messages are kept."""
    name = f"{prefix}-{os.getpid()}-{next(_INSTANCE_NUMBERS)}"
    _MESSAGES[name.encode()] = []
    return name


def is_divergence(messages):
    return any("diverged" in m for _, m in messages[-3:])


def case_row(case, peak_tip, peak_moment, t_diverged):
    return {"model": case.model, "Omega": case.omega, "T": case.period,
            "peak_tip_u3": float(peak_tip), "peak_abs_root_moment_2": float(peak_moment),
            "diverged": t_diverged is not None, "t_diverged": t_diverged}


class PlateRunner:
    """One FMU2Slave instance that runs case after case, with fmi2Reset in between."""

    def __init__(self, unzipdir, md, name="sweep"):
        from fmpy.fmi2 import FMU2Slave
        vr = {v.name: v.valueReference for v in md.modelVariables}
        self.vr_stiffening = [vr["dynamic_stiffening"]]
        self.vr_inputs = [vr[n] for n in INPUTS]
        self.vr_outputs = [vr[n] for n in OUTPUTS]
        self.name = new_instance_name(name)
        self.messages = _MESSAGES[self.name.encode()]
        self.slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                               modelIdentifier=md.coSimulation.modelIdentifier,
                               instanceName=self.name)
        self.slave.instantiate(callbacks=quiet_callbacks())

    def close(self):
        self.slave.freeInstance()
        _MESSAGES.pop(self.name.encode(), None)

    def initialize(self, case, t0, w0, dw0, stop_time):
        """Reset, parameters, setupExperiment, initialization with the inputs at t0."""
        s = self.slave
        s.reset()
        s.setupExperiment(startTime=t0, stopTime=stop_time)
        s.setBoolean(self.vr_stiffening, [MODELS[case.model]])
        s.enterInitializationMode()
        s.setReal(self.vr_inputs, [w0, dw0])
        s.exitInitializationMode()

    def run(self, case, interval):
        """Peaks of one case (a row of the CSV); a refused step of a blown-up solution ends it."""
        from fmpy.fmi1 import FMICallException
        s = self.slave
        t = communication_grid(case.stop_time, interval)
        w, dw = hub_motion(t, case.omega, case.period)
        del self.messages[:]
        self.initialize(case, t[0], w[0], dw[0], t[-1])
        tip, moment = s.getReal(self.vr_outputs)
        peak_tip, peak_moment = tip, abs(moment)
        for k in range(len(t) - 1):
            s.setReal(self.vr_inputs, [w[k], dw[k]])
            try:
                s.doStep(t[k], t[k + 1] - t[k])
            except FMICallException:
                if not is_divergence(self.messages):
                    raise
                return case_row(case, peak_tip, peak_moment, float(t[k + 1]))
            tip, moment = s.getReal(self.vr_outputs)
            peak_tip, peak_moment = max(peak_tip, tip), max(peak_moment, abs(moment))
        return case_row(case, peak_tip, peak_moment, None)


def run_with_simulate_fmu(fmu_file, md, case, interval):
    """One case the plain way: extract, instantiate, fmpy.simulate_fmu, free (benchmark only)."""
    from fmpy import extract, simulate_fmu
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import FMU2Slave
    t = communication_grid(case.stop_time, interval)
    w, dw = hub_motion(t, case.omega, case.period)
    # Every input is given (zero where unused), so fmpy does not warn about missing ones.
    sig = np.zeros(len(t), dtype=[("time", float)] + [(n, float) for n in ALL_INPUTS])
    sig["time"], sig["omega_2"], sig["domega_2"] = t, w, dw
    unzipdir = extract(fmu_file)
    name = new_instance_name("simulate_fmu")
    messages = _MESSAGES[name.encode()]
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    slave.instantiate(callbacks=quiet_callbacks())
    holder = {}

    def keep_recorder(_, recorder):
        holder["recorder"] = recorder
        return True

    t_diverged = None
    try:
        res = simulate_fmu(unzipdir, start_time=0.0, stop_time=t[-1], output_interval=interval,
                           input=sig, start_values={"dynamic_stiffening": MODELS[case.model]},
                           output=list(OUTPUTS), model_description=md, fmu_instance=slave,
                           step_finished=keep_recorder)
    except FMICallException:
        if not is_divergence(messages):
            raise
        res = holder["recorder"].result()
        t_diverged = float(t[len(res)])
    finally:
        slave.freeInstance()
        _MESSAGES.pop(name.encode(), None)
        shutil.rmtree(unzipdir, ignore_errors=True)
    return case_row(case, np.max(res["tip_u3"]), np.max(np.abs(res["root_moment_2"])),
                    t_diverged)


def run_chunk(fmu_key, fmu_bytes, cases, interval, mode="reuse"):
    """A Dask task: the cases of one chunk. mode: 'reuse' (one instance, fmi2Reset between
    runs), 'new_instance' (instantiate per run, extraction cached), 'fresh' (extract +
    instantiate per run, same driver) or 'simulate_fmu' (extract + instantiate +
    fmpy.simulate_fmu per run). Returns the rows and the task's compute time."""
    unzipdir, fmu_file, md = cached_fmu(tuple(fmu_key), fmu_bytes)
    start = wallclock.perf_counter()
    if mode == "reuse":
        runner = PlateRunner(unzipdir, md)
        try:
            rows = [runner.run(c, interval) for c in cases]
        finally:
            runner.close()
    elif mode == "new_instance":
        rows = [run_new_instance(unzipdir, md, c, interval) for c in cases]
    elif mode == "fresh":
        rows = [run_fresh_instance(fmu_file, md, c, interval) for c in cases]
    elif mode == "simulate_fmu":
        rows = [run_with_simulate_fmu(fmu_file, md, c, interval) for c in cases]
    else:
        raise ValueError(f"unknown mode {mode!r}")
    return {"rows": rows, "seconds": wallclock.perf_counter() - start, "pid": os.getpid()}


def run_new_instance(unzipdir, md, case, interval):
    """One case on a new instance of an already extracted FMU (instantiate, run, free)."""
    runner = PlateRunner(unzipdir, md, name="fresh")
    try:
        return runner.run(case, interval)
    finally:
        runner.close()


def run_fresh_instance(fmu_file, md, case, interval):
    """One case on a freshly extracted and instantiated FMU with the same driver as 'reuse'."""
    from fmpy import extract
    unzipdir = extract(fmu_file)
    try:
        return run_new_instance(unzipdir, md, case, interval)
    finally:
        shutil.rmtree(unzipdir, ignore_errors=True)


# ---- client side ----------------------------------------------------------------------------

def split_into_chunks(cases, n_chunks):
    """Strided chunks, so that every chunk holds short and long spin-ups alike."""
    n_chunks = max(1, min(n_chunks, len(cases)))
    return [cases[i::n_chunks] for i in range(n_chunks)]


def connect(scheduler, workers):
    """(client, cluster): an existing scheduler, or a LocalCluster of processes on 127.0.0.1."""
    import logging
    from distributed import Client, LocalCluster
    if scheduler:
        return Client(scheduler, timeout="30s"), None
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                           host="127.0.0.1", scheduler_port=0, dashboard_address=None,
                           silence_logs=logging.ERROR)
    return Client(cluster), cluster


def check_fmu_and_out(args, script):
    """Exits with a message if args.fmu is missing; creates args.out."""
    if not os.path.isfile(args.fmu):
        sys.exit(f"{script}: {args.fmu} not found; build it with packaging/build_fmu.sh")
    os.makedirs(args.out, exist_ok=True)


def add_cluster_options(ap, items):
    """--workers, --scheduler and --chunk-size (`items` per task) of an argparse parser."""
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1,
                    help="worker processes of the local cluster (default: the core count)")
    ap.add_argument("--scheduler", default=None, metavar="ADDRESS",
                    help="address of an existing Dask scheduler (no local cluster is started)")
    ap.add_argument("--chunk-size", type=int, default=None,
                    help=f"{items} per task (default: about 4 tasks per worker thread)")


@contextlib.contextmanager
def dask_client(args, files):
    """A client of args.scheduler or of a new LocalCluster, with the Python `files` (in import
    order) uploaded to every worker; closed (and the cluster) on leaving. The paths are fixed
    before the first upload: the in-process scheduler of a LocalCluster re-imports each
    uploaded module from its own directory, in this process too."""
    client, cluster = connect(args.scheduler, args.workers)
    try:
        for path in files:
            client.upload_file(path)
        yield client
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def ship_fmu(client, fmu_path):
    """(key, future of the FMU's bytes on every worker): sent once, extracted once per worker."""
    with open(fmu_path, "rb") as f:
        data = f.read()
    return list(fmu_identity(fmu_path)), client.scatter(data, broadcast=True)


def print_progress(done, total, runs, started, label="sweep"):
    """A text bar on stderr: redrawn in place on a terminal, a line per tenth otherwise."""
    tty = sys.stderr.isatty()
    if not tty and done not in (0, total) and (10 * done) // total == (10 * (done - 1)) // total:
        return
    width = 30
    filled = int(width * done / max(total, 1))
    sys.stderr.write(f"{chr(13) if tty else ''}{label} [{'#' * filled}{'.' * (width - filled)}] "
                     f"{done}/{total} tasks, {runs} runs, {wallclock.time() - started:5.1f} s"
                     f"{'' if tty and done < total else chr(10)}")
    sys.stderr.flush()


def run_sweep(client, fmu_key, fmu_data, cases, interval, chunk_size=None):
    """Rows of all cases, in the order of `cases`, with a progress bar over as_completed."""
    from distributed import as_completed
    n_slots = max(1, sum(client.nthreads().values()))  # worker threads, all workers
    n_chunks = (math.ceil(len(cases) / chunk_size) if chunk_size else 4 * n_slots)
    chunks = split_into_chunks(cases, n_chunks)
    futures = [client.submit(run_chunk, fmu_key, fmu_data, chunk, interval, pure=False)
               for chunk in chunks]
    started, runs, rows = wallclock.time(), 0, {}
    print_progress(0, len(futures), 0, started)
    for i, fut in enumerate(as_completed(futures), 1):
        for row in fut.result()["rows"]:
            rows[(row["model"], row["Omega"], row["T"])] = row
            runs += 1
        print_progress(i, len(futures), runs, started)
    return [rows[(c.model, c.omega, c.period)] for c in cases]


def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(CSV_FIELDS)
        for r in rows:
            w.writerow([r["model"], repr(r["Omega"]), repr(r["T"]), repr(r["peak_tip_u3"]),
                        repr(r["peak_abs_root_moment_2"]), str(r["diverged"]).lower(),
                        "" if r["t_diverged"] is None else repr(r["t_diverged"])])


def summary_lines(rows):
    lines = []
    for model in MODELS:
        mine = [r for r in rows if r["model"] == model]
        div = [r for r in mine if r["diverged"]]
        ok = [r for r in mine if not r["diverged"]]
        text = f"{model:<12} {len(mine)} cases, {len(div)} diverged"
        if div:
            text += f" (Omega >= {min(r['Omega'] for r in div):g} rad/s)"
        if ok:
            text += (f"; peak tip_u3 {min(r['peak_tip_u3'] for r in ok):.4g} .. "
                     f"{max(r['peak_tip_u3'] for r in ok):.4g} m, peak |root_moment_2| "
                     f"{min(r['peak_abs_root_moment_2'] for r in ok):.4g} .. "
                     f"{max(r['peak_abs_root_moment_2'] for r in ok):.4g} N m")
        lines.append(text)
    return lines


# ---- the heat maps --------------------------------------------------------------------------

def peak_grid(rows, model, field, omegas, periods):
    """(values [T, Omega], t_diverged [T, Omega] or nan) of one model."""
    z = np.full((len(periods), len(omegas)), np.nan)
    td = np.full_like(z, np.nan)
    for r in rows:
        if r["model"] == model:
            i, j = periods.index(r["T"]), omegas.index(r["Omega"])
            z[i, j] = r[field]
            if r["diverged"]:
                td[i, j] = r["t_diverged"]
    return z, td


def annotate_cells(ax, z, td, image):
    """Each cell's value (diverged cells: x and the divergence time), dark on light colours."""
    for i, j in np.ndindex(z.shape):
        if not np.isnan(td[i, j]):
            ax.text(j, i, f"×\n{td[i, j]:.2f} s", ha="center", va="center", fontsize=7)
        elif not np.isnan(z[i, j]):
            light = np.mean(image.cmap(image.norm(z[i, j]))[:3]) > 0.5
            ax.text(j, i, f"{z[i, j]:.2g}", ha="center", va="center", fontsize=6.5,
                    color="black" if light else "white")


def draw_heat_map(ax, z, td, omegas, periods, norm, cmap, title):
    shown = np.ma.masked_where(~np.isnan(td), z)
    image = ax.imshow(shown, origin="lower", aspect="auto", norm=norm, cmap=cmap,
                      interpolation="nearest")
    if len(omegas) * len(periods) <= 200:
        annotate_cells(ax, z, td, image)
    above = [j for j, o in enumerate(omegas) if o > FIRST_FREQUENCY]
    if above and above[0] > 0:  # the cell boundary below which Omega < 12.57 rad/s
        ax.axvline(above[0] - 0.5, color="red", ls="--", lw=1.2)
    ax.set_xticks(range(len(omegas)), [f"{o:g}" for o in omegas])
    ax.set_yticks(range(len(periods)), [f"{p:g}" for p in periods])
    ax.set_xlabel("final spin rate Omega [rad/s]")
    ax.set_ylabel("spin-up time T [s]")
    ax.set_title(title, fontsize=10)
    return image


def plot_heat_maps(path, rows, omegas, periods):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import LogNorm

    fields = [("peak_tip_u3", "peak tip_u3 [m]"),
              ("peak_abs_root_moment_2", "peak |root_moment_2| [N m]")]
    cmap = plt.get_cmap("viridis").copy()
    cmap.set_bad("0.8")
    fig, axes = plt.subplots(2, 2, figsize=(12, 9), squeeze=False, layout="constrained")
    for row, (field, label) in enumerate(fields):
        grids = {m: peak_grid(rows, m, field, omegas, periods) for m in MODELS}
        finite = np.concatenate([z[np.isnan(td) & (z > 0)] for z, td in grids.values()])
        norm = LogNorm(vmin=finite.min(), vmax=finite.max()) if finite.size else None
        for col, model in enumerate(MODELS):
            z, td = grids[model]
            image = draw_heat_map(axes[row, col], z, td, omegas, periods, norm, cmap,
                                  f"{model} model: {label}")
        fig.colorbar(image, ax=list(axes[row]), label=label, shrink=0.9)
    fig.suptitle("FlexPlate spin-up sweep (paper plate, spin about a2), peaks over t <= T + "
                 "settle. Grey × = diverged (fmi2Error) at the time shown;\nright of the red "
                 f"dashed line Omega exceeds the first natural frequency {FIRST_FREQUENCY} "
                 "rad/s. Colour scales shared by present and traditional.", fontsize=10)
    fig.savefig(path, dpi=110)
    plt.close(fig)


# ---- the benchmark --------------------------------------------------------------------------

def benchmark_cases(cases, limit):
    """At most `limit` cases spread over the grid and both models."""
    picks = np.unique(np.linspace(0, len(cases) - 1, min(limit, len(cases))).round().astype(int))
    return [cases[i] for i in picks]


def measure_mode(client, fmu_key, fmu_data, cases, interval, mode):
    """Every worker runs the same cases at the same time; runs/s per worker and their mean."""
    workers = list(client.nthreads())
    futures = [client.submit(run_chunk, fmu_key, fmu_data, cases, interval, mode,
                             workers=[w], pure=False) for w in workers]
    results = client.gather(futures)
    rates = [len(r["rows"]) / r["seconds"] for r in results]
    return rates, [r["rows"] for r in results]


BENCHMARK_MODES = {
    "reuse": "one instance per task, fmi2Reset between runs",
    "new_instance": "instantiate per run, extraction cached per worker",
    "fresh": "extract + instantiate per run, same driver",
    "simulate_fmu": "extract + instantiate + fmpy.simulate_fmu per run",
}


def run_benchmark(client, fmu_key, fmu_data, cases, interval, rounds=3, limit=12):
    """Runs/s per worker of every mode: the modes take turns (in a rotated order), `rounds`
    times, and each worker's best round counts (other load only ever slows a round down)."""
    chosen = benchmark_cases(cases, limit)
    steps = sum(len(communication_grid(c.stop_time, interval)) - 1 for c in chosen)
    lines = [f"benchmark: {len(chosen)} cases per worker ({steps / len(chosen):.0f} steps of "
             f"{interval:g} s per run on average), {len(client.nthreads())} "
             f"workers running at once, best of {rounds} rounds, os.cpu_count() = "
             f"{os.cpu_count()}"]
    best, rows_by_mode = {}, {}
    modes = list(BENCHMARK_MODES)
    for k in range(rounds):
        for mode in modes[k % len(modes):] + modes[:k % len(modes)]:  # a new order each round
            rates, rows = measure_mode(client, fmu_key, fmu_data, chosen, interval, mode)
            best[mode] = np.maximum(best.get(mode, 0.0), rates)
            rows_by_mode[mode] = rows[0]
    mean_rate = {mode: float(np.mean(r)) for mode, r in best.items()}
    for mode, text in BENCHMARK_MODES.items():
        lines.append(f"  {mode:<13} {mean_rate[mode]:7.2f} runs/s per worker "
                     f"({1000 / mean_rate[mode]:6.1f} ms/run; workers: "
                     f"{', '.join(f'{r:.2f}' for r in best[mode])})  {text}")
    for mode in list(BENCHMARK_MODES)[1:]:
        lines.append(f"  reuse / {mode}: {mean_rate['reuse'] / mean_rate[mode]:.2f}x; "
                     f"set-up saved {1000 / mean_rate[mode] - 1000 / mean_rate['reuse']:.1f} "
                     f"ms/run")
    same = all(rows_by_mode["reuse"] == rows for rows in rows_by_mode.values())
    lines.append(f"  all modes give the same peaks bit for bit: {same}")
    return lines


# ---- main -----------------------------------------------------------------------------------

def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 epilog=__doc__.split("\n\n", 1)[1],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--omega", type=float, nargs="+", default=None,
                    help="final spin rates Omega [rad/s] (default 2 4 .. 24; --quick 5 10 20)")
    ap.add_argument("--period", type=float, nargs="+", default=None,
                    help="spin-up times T [s] (default 1 2 .. 10; --quick 1 2)")
    ap.add_argument("--settle", type=float, default=None,
                    help="time simulated after the spin-up [s] (default 2; --quick 1)")
    ap.add_argument("--interval", type=float, default=0.01,
                    help="communication step [s] (default 0.01)")
    ap.add_argument("--quick", action="store_true", help="small grid, a few seconds")
    ap.add_argument("--out", default=os.path.join(ROOT, "results"),
                    help="output folder (default results/)")
    add_cluster_options(ap, "cases")
    ap.add_argument("--benchmark", action="store_true",
                    help="also measure runs/s per worker with and without instance reuse")
    ap.add_argument("--fmu", default=DEFAULT_FMU, help="path of FlexPlate.fmu")
    args = ap.parse_args(argv)
    args.omega = sorted(args.omega or (QUICK_OMEGAS if args.quick else FULL_OMEGAS))
    args.period = sorted(args.period or (QUICK_PERIODS if args.quick else FULL_PERIODS))
    if args.settle is None:
        args.settle = 1.0 if args.quick else 2.0
    return args


def main(argv=None):
    args = parse_args(argv)
    check_fmu_and_out(args, "sweep")
    cases = make_cases(args.omega, args.period, args.settle)
    with dask_client(args, [os.path.abspath(__file__)]) as client:  # `import sweep` on workers
        fmu_key, fmu_data = ship_fmu(client, args.fmu)
        n_workers = len(client.nthreads())
        print(f"sweep: {len(cases)} cases ({len(args.omega)} Omega x {len(args.period)} T x "
              f"{len(MODELS)} models) on {n_workers} workers at {client.scheduler.address}")
        started = wallclock.time()
        rows = run_sweep(client, fmu_key, fmu_data, cases, args.interval, args.chunk_size)
        elapsed = wallclock.time() - started
        bench = (run_benchmark(client, fmu_key, fmu_data, cases, args.interval)
                 if args.benchmark else [])
    csv_path, png_path = os.path.join(args.out, "sweep.csv"), os.path.join(args.out, "sweep.png")
    write_csv(csv_path, rows)
    plot_heat_maps(png_path, rows, args.omega, args.period)
    print(f"{len(rows)} runs in {elapsed:.1f} s ({len(rows) / elapsed:.1f} runs/s overall)")
    print("\n".join(summary_lines(rows)))
    if bench:
        print("\n".join(bench))
        with open(os.path.join(args.out, "benchmark.txt"), "w") as f:
            f.write("\n".join(bench) + "\n")
    print(f"wrote {csv_path} and {png_path}")
    return 0


if __name__ == "__main__":
    # Run as the module `sweep`, not as __main__: Dask then pickles the task functions by
    # reference, and the FMU cache is the module's, one per worker process (by value, every
    # task would carry its own copy). main() uploads this file to the workers.
    sys.path.insert(0, HERE)
    import sweep
    sys.exit(sweep.main())
