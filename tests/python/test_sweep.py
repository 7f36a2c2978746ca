"""examples/sweep.py on Dask: a two-worker LocalCluster and a cluster started by hand
(`dask scheduler` + two `dask worker` processes on 127.0.0.1), each checked bit for bit against
single-process runs of the same cases by an independent driver: fmpy.simulate_fmu on a fresh
FMU2Slave per case, fed by the main job's own input signals (examples/paper_spinup.py)."""

import csv
import json
import os
import shutil
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from conftest import ROOT

SWEEP = os.path.join(ROOT, "examples", "sweep.py")
INTERVAL = 0.01
SETTLE = 1.0  # s after the spin-up, as --quick
DASK = next((c for c in (os.path.join(os.path.dirname(sys.executable), "dask"),
                         shutil.which("dask")) if c and os.path.isfile(c)), "dask")


def run_sweep(out, *args, timeout=120):
    p = subprocess.run([sys.executable, SWEEP, "--quick", "--settle", str(SETTLE), "--out",
                        str(out), *args], cwd=ROOT, capture_output=True, text=True,
                       timeout=timeout, env=dict(os.environ, MPLBACKEND="Agg"))
    assert p.returncode == 0, p.stdout + p.stderr
    return p.stdout


def read_rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def single_process_run(md, unzipdir, model, omega, period):
    """(peak tip_u3, peak |root_moment_2|, t_diverged or None) through fmpy.simulate_fmu."""
    sys.path.insert(0, os.path.join(ROOT, "examples"))
    from paper_spinup import input_signals
    from fmpy import simulate_fmu
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import FMU2Slave
    sig = input_signals(omega, period, period + SETTLE, INTERVAL)
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="reference")
    slave.instantiate()
    samples = {}

    def keep(_, recorder):
        samples["recorder"] = recorder
        return True

    t_diverged = None
    try:
        res = simulate_fmu(unzipdir, start_time=0.0, stop_time=sig["time"][-1],
                           output_interval=INTERVAL, input=sig, model_description=md,
                           start_values={"dynamic_stiffening": model == "present"},
                           output=["tip_u3", "root_moment_2"], fmu_instance=slave,
                           step_finished=keep)
    except FMICallException:
        res = samples["recorder"].result()
        t_diverged = float(sig["time"][len(res)])  # the communication point refused
    finally:
        slave.freeInstance()
    return float(np.max(res["tip_u3"])), float(np.max(np.abs(res["root_moment_2"]))), t_diverged


@pytest.fixture(scope="module")
def reference(md, unzipdir):
    cache = {}

    def get(model, omega, period):
        key = (model, omega, period)
        if key not in cache:
            cache[key] = single_process_run(md, unzipdir, *key)
        return cache[key]

    return get


def check_against_reference(rows, reference):
    for r in rows:
        omega, period = float(r["Omega"]), float(r["T"])
        tip, moment, t_div = reference(r["model"], omega, period)
        case = f"{r['model']} Omega={omega:g} T={period:g}"
        assert float(r["peak_tip_u3"]) == tip, case  # bit for bit
        assert float(r["peak_abs_root_moment_2"]) == moment, case
        assert r["diverged"] == ("true" if t_div is not None else "false"), case
        assert r["t_diverged"] == ("" if t_div is None else repr(t_div)), case


def diverged(rows, model, omega):
    return {r["diverged"] == "true" for r in rows
            if r["model"] == model and float(r["Omega"]) == omega}


def test_quick_sweep_on_local_cluster(fmu_path, reference, tmp_path):
    out = run_sweep(tmp_path, "--workers", "2", "--fmu", fmu_path)
    assert "on 2 workers" in out
    rows = read_rows(tmp_path / "sweep.csv")
    omegas = {float(r["Omega"]) for r in rows}
    assert {10.0, 20.0} <= omegas and len(rows) == 2 * len(omegas) * 2  # 2 models, 2 T
    check_against_reference(rows, reference)
    # The traditional model diverges well above the first natural frequency (12.57 rad/s),
    # not at 10 rad/s; the present model never does.
    assert diverged(rows, "traditional", 20.0) == {True}
    assert diverged(rows, "traditional", 10.0) == {False}
    assert not any(r["diverged"] == "true" for r in rows if r["model"] == "present")
    assert (tmp_path / "sweep.png").stat().st_size > 20_000


def start(cmd, log):
    return subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)


def stop(procs):
    """SIGTERM (clean shutdown), then SIGKILL to the process's own group after 10 s."""
    for p in procs:
        if p.poll() is None:
            p.send_signal(signal.SIGTERM)
    for p in procs:
        try:
            p.wait(timeout=10)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait(timeout=10)


def scheduler_address(scheduler_file, proc, timeout=30):
    deadline = time.time() + timeout
    while time.time() < deadline:
        assert proc.poll() is None, "dask scheduler exited"
        try:
            with open(scheduler_file) as f:
                return json.load(f)["address"]
        except (FileNotFoundError, json.JSONDecodeError, KeyError):
            time.sleep(0.2)
    raise TimeoutError("dask scheduler did not write its address")


def test_quick_sweep_on_hand_started_cluster(fmu_path, reference, tmp_path):
    from distributed import Client
    scheduler_file = str(tmp_path / "scheduler.json")
    log = open(tmp_path / "dask.log", "w")
    procs = []
    try:
        # --port 0: the system picks a free port; the address goes to the scheduler file.
        procs.append(start([DASK, "scheduler", "--host", "127.0.0.1", "--port", "0",
                            "--no-dashboard", "--scheduler-file", scheduler_file], log))
        address = scheduler_address(scheduler_file, procs[0])
        assert address.startswith("tcp://127.0.0.1:")
        for i in range(2):
            procs.append(start([DASK, "worker", address, "--host", "127.0.0.1",
                                "--nthreads", "1", "--no-dashboard", "--name", f"hand-{i}",
                                "--local-directory", str(tmp_path / f"worker{i}"),
                                "--death-timeout", "30"], log))
        with Client(address, timeout=30) as client:
            client.wait_for_workers(2, timeout=60)
        out = run_sweep(tmp_path / "out", "--scheduler", address, "--fmu", fmu_path,
                        "--omega", "10", "20", "--period", "1")
        assert f"on 2 workers at {address}" in out
        rows = read_rows(tmp_path / "out" / "sweep.csv")
        assert len(rows) == 4
        check_against_reference(rows, reference)
        assert diverged(rows, "traditional", 20.0) == {True}
        assert diverged(rows, "traditional", 10.0) == {False}
    finally:
        stop(procs[1:])  # workers first, then the scheduler
        stop(procs[:1])
        log.close()
    assert all(p.returncode is not None for p in procs)
