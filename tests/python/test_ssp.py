"""The spacecraft SSP packages (examples/ssp) in real co-simulation masters: libcosim (libcosimpy),
fmpy's SSP master and the fmpy script loop agree; the slew they run is checked against the
implicit (rollback) closure of the coupling study; the coupling study's quick run shows the
ordering docs/COUPLING.md reports. The FlexSpacecraft cases fail, naming the file, until
target/fmu/FlexSpacecraft.fmu is built."""

import csv
import math
import os
import subprocess
import sys

import numpy as np
import pytest

from conftest import ROOT, TARGET

EXAMPLES = os.path.join(ROOT, "examples")
sys.path.insert(0, os.path.join(EXAMPLES, "ssp"))
sys.path.insert(0, EXAMPLES)
import build_ssp  # noqa: E402

SPACECRAFT_FMU = os.path.join(TARGET, "fmu", "FlexSpacecraft.fmu")


def run(script, *args, check=True):
    p = subprocess.run([sys.executable, os.path.join(EXAMPLES, script), *args], cwd=ROOT,
                       capture_output=True, text=True, timeout=600,
                       env=dict(os.environ, MPLBACKEND="Agg"))
    if check:
        assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]
    return p


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(line for line in f if not line.startswith("#")))
    return {n: np.array([float(r[i]) for r in rows[1:]]) for i, n in enumerate(rows[0])}


def run_masters(system, tmp_path, masters=("libcosim", "fmpy", "script")):
    out = {}
    for m in masters:
        run("run_ssp.py", "--master", m, "--system", system, "--quick", "--out", str(tmp_path))
        out[m] = read_csv(tmp_path / f"ssp_{system}_slew_{m}.csv")
        assert (tmp_path / f"ssp_{system}_slew_{m}.png").stat().st_size > 10_000
    return out


def assert_masters_agree(runs, rel=1e-9):
    """Every column of every master equals libcosim's within `rel` of its size (same FMUs,
    same Jacobi order; fmpy's rows relabelled to the end of their step): round-off, or for
    FlexSpacecraft its Newton tolerance (1e-7 of the accelerations' change over a step), since
    libcosim's step sizes are whole nanoseconds and differ from the script's in the last bits,
    which can move an iteration's stop by one."""
    ref = runs["libcosim"]
    for m, d in runs.items():
        assert len(d["time"]) == len(ref["time"]) == 200, m
        for k in ref:
            scale = max(1e-12, np.max(np.abs(ref[k])))
            assert np.max(np.abs(d[k] - ref[k])) < rel * scale, (m, k)


def test_committed_ssd_is_what_the_builder_writes():
    for system in build_ssp.SYSTEMS:
        with open(build_ssp.committed_ssd(system)) as f:
            assert f.read() == build_ssp.ssd_text(system, "slew"), \
                f"{system}: run examples/ssp/build_ssp.py --update"


def test_wings_package_in_libcosim_fmpy_and_script(fmu_path, tmp_path):
    runs = run_masters("wings", tmp_path)
    assert_masters_agree(runs)
    d = runs["libcosim"]
    # The SSP parameter values reached the controller: its wheel limit clips the torque.
    assert np.max(np.abs(d["wheel_torque_2"])) == pytest.approx(build_ssp.SLEW["wheel_limit"],
                                                                abs=1e-12)
    # Symmetric wings bend in opposite senses along a3; the +a1 wing lags (u3 > 0) early on.
    assert np.max(np.abs(d["tip_u3_pos"] + d["tip_u3_neg"])) < 1e-9 * np.max(np.abs(d["tip_u3_pos"]))
    assert np.max(d["tip_u3_pos"][d["time"] < 0.5]) > 1e-3
    # Against the implicit (rollback) closure of the same system at the same step, which
    # converges (docs/COUPLING.md): the Jacobi coupling is within its measured error there
    # (attitude 2.8e-3 rad of 4.6e-2 peak, tip peak 14 % high, over 4 s at 10 ms).
    import coupling_study
    ref, failure = coupling_study.exact_loop("slew", build_ssp.STEP, 2.0, build_ssp.hub_inertia(),
                                             fmu_path, build_ssp.OUT, rollback=True)
    assert failure is None
    assert np.max(np.abs(d["attitude_error_2"] - ref["attitude_error_2"])) < 0.1 * np.max(
        np.abs(ref["attitude_error_2"]))
    ratio = np.max(np.abs(d["tip_u3_pos"])) / np.max(np.abs(ref["tip_u3_pos"]))
    assert 1.05 < ratio < 1.25, ratio
    # The slew (20 deg in 1.5 s) is done by t = 2 s: the error is below 0.5 deg.
    assert abs(d["attitude_error_2"][-1]) < math.radians(0.5)


def test_spacecraft_package_in_libcosim(tmp_path):
    """FlexSpacecraft + controller in libcosim (and the script loop): the product's system."""
    if not os.path.isfile(SPACECRAFT_FMU):
        pytest.fail(f"{SPACECRAFT_FMU} is missing: FlexSpacecraft is not built yet "
                    "(packaging/build_fmu.sh builds it once the model exists)", pytrace=False)
    runs = run_masters("spacecraft", tmp_path, masters=("libcosim", "script"))
    assert_masters_agree(runs, rel=1e-7)
    d = runs["libcosim"]
    assert np.max(np.abs(d["tip_u3_pos"] + d["tip_u3_neg"])) < 1e-6 * np.max(np.abs(d["tip_u3_pos"]))
    # The same spacecraft closed implicitly from FlexPlate instances (the study's reference
    # closure at the same step): FlexSpacecraft's hub equations add second-order terms the
    # plates' first-order root loads lack, so agreement is to those terms, not round-off
    # (measured 1.5e-4 on the tip peak and 1.3e-4 on the attitude error; bounds 3x that).
    import coupling_study
    ref, failure = coupling_study.exact_loop("slew", build_ssp.STEP, 2.0, build_ssp.hub_inertia(),
                                             os.path.join(TARGET, "fmu", "FlexPlate.fmu"),
                                             build_ssp.OUT, rollback=True)
    assert failure is None
    peak = np.max(np.abs(ref["tip_u3_pos"]))
    tip = abs(np.max(np.abs(d["tip_u3_pos"])) / peak - 1)
    att = np.max(np.abs(d["attitude_error_2"] - ref["attitude_error_2"])) / np.max(
        np.abs(ref["attitude_error_2"]))
    print(f"FlexSpacecraft against the rollback closure: tip peak {tip:.2e}, attitude {att:.2e}")
    assert tip < 5e-4 and att < 4e-4


def test_coupling_study_quick(fmu_path, tmp_path):
    p = run("coupling_study.py", "--quick", "--out", str(tmp_path), check=False)
    table = read_table(tmp_path / "coupling.csv")
    e = {(r["closure"], float(r["step"])): r for r in table}
    # The rollback closure converges: 1 ms against 0.5 ms within 0.5 % of the tip peak.
    assert abs(float(e[("rollback", 0.001)]["tip_peak_error_pct"])) < 0.5
    # At 10 ms: Jacobi (libcosim) worse than the exact-feedthrough loop, worse than rollback.
    jac, exact, rb = (abs(float(e[(c, 0.01)]["tip_peak_error_pct"]))
                      for c in ("jacobi", "exact", "rollback"))
    assert jac > 20.0 and 5.0 < exact < jac and rb < 1.0, (jac, exact, rb)
    # At 1 ms both explicit closures diverge with a 3-axis hub of 3 J_wings (about a3 the wings'
    # in-plane modes; docs/COUPLING.md: at 0.42 s and 0.58 s), the implicit one does not.
    assert e[("jacobi", 0.001)]["status"].startswith("DIVERGED")
    assert e[("exact", 0.001)]["status"].startswith("DIVERGED")
    assert e[("rollback", 0.001)]["status"] == "ok"
    # FlexSpacecraft's rows: run once the FMU exists, else named as missing (exit code 1).
    if os.path.isfile(SPACECRAFT_FMU):
        assert p.returncode == 0, p.stderr[-3000:]
        # Against the study's reference (the rollback closure of FlexPlate instances at
        # 0.5 ms): measured -0.010 % (the second-order terms the closure's first-order root
        # loads lack, and the step); bound 0.05 %, the earlier 5 % separately.
        tip = float(e[("flexspacecraft", 0.001)]["tip_peak_error_pct"])
        print(f"FlexSpacecraft's tip peak against the rollback reference: {tip:+.3f} %")
        assert abs(tip) < 5.0
        assert abs(tip) < 0.05, tip
    else:
        assert p.returncode == 1 and "FlexSpacecraft.fmu is missing" in p.stderr


def read_table(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def test_exact_and_rollback_loops_use_only_allowed_calls(fmu_path):
    """FMI 2.0 CS: no getReal (nor getDirectionalDerivative) after a setReal before the next
    doStep. The study's exact and rollback closures read outputs and derivatives only after
    doStep (or fmi2SetFMUstate, which restores a stepped state)."""
    import coupling_study
    for rollback in (False, True):
        log = coupling_study.CallLog()
        _, failure = coupling_study.exact_loop("slew", 0.01, 0.3, build_ssp.hub_inertia(),
                                               fmu_path, build_ssp.OUT, log=log, rollback=rollback)
        assert failure is None
        assert log.calls and not log.violations(), log.violations()[:5]
        assert ("wing_pos", "getDirectionalDerivative") in log.calls


def test_call_log_flags_a_get_after_set():
    log = coupling_study_calllog()
    log.calls = [("p", "doStep"), ("p", "getReal"), ("p", "setReal"), ("p", "getReal"),
                 ("p", "doStep"), ("p", "getReal")]
    assert log.violations() == [("p", 3, "getReal")]


def coupling_study_calllog():
    import coupling_study
    return coupling_study.CallLog()


def test_compliant_loop_equals_the_examples_probing_loop(md, slave, vr):
    """examples/spacecraft.py closes the loop by probing (setReal domega_2 = 0 and 1, getReal:
    a get after a set, which FMI 2.0 §4.2.4 does not allow in CS). The study's exact closure
    reads the moment after doStep and moves it with the directional derivative instead; both
    give the same hub acceleration to round-off (two wings, 100 steps of 2 ms, 10 N m)."""
    import math as m
    names = ["mount_position_1", "mount_yaw"]
    probing, compliant = [], []
    for group, mounts in ((probing, "pq"), (compliant, "rs")):
        for name, (pos, yaw) in zip(mounts, ((0.5, 0.0), (-0.5, m.pi))):
            s = slave(name)
            s.setupExperiment(startTime=0.0)
            s.enterInitializationMode()
            s.setReal([vr[n] for n in names], [pos, yaw])
            s.exitInitializationMode()
            group.append(s)
    h, j_hub, u = 0.002, 24.375, 10.0
    w_p = w_c = dw_held = 0.0
    m2, dw2 = vr["root_moment_2"], vr["domega_2"]
    for k in range(100):
        t = k * h
        m_held = sum(s.getReal([m2])[0] for s in compliant)
        g = sum(s.getDirectionalDerivative([m2], [dw2], [1.0])[0] for s in compliant)
        dw_c = (u + m_held - g * dw_held) / (j_hub - g)
        m0 = m1 = 0.0
        for s in probing:
            s.setReal([vr["omega_2"], dw2], [w_p, 0.0])
            m0 += s.getReal([m2])[0]
            s.setReal([dw2], [1.0])
            m1 += s.getReal([m2])[0]
        dw_p = (u + m0) / (j_hub - (m1 - m0))
        assert abs(dw_c - dw_p) < 1e-12 * abs(dw_p), (k, dw_c, dw_p)
        for s, w, dw in [(s, w_p, dw_p) for s in probing] + [(s, w_c, dw_c) for s in compliant]:
            s.setReal([vr["omega_2"], dw2], [w, dw])
            s.setRealInputDerivatives([vr["omega_2"]], [1], [dw])
            s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        w_p, w_c, dw_held = w_p + h * dw_p, w_c + h * dw_c, dw_c


def test_examples_loops_use_only_allowed_calls(md, unzipdir, monkeypatch):
    """examples/attitude_control.py and examples/spacecraft.py read the plates' moments only
    after doStep and move them with the directional derivative (no getReal after setReal)."""
    import argparse
    import attitude_control
    import coupling_study
    import spacecraft
    log = coupling_study.CallLog()
    init = attitude_control.PlateSlave.__init__

    def logged_init(self, unzip, md_, flexible, name, reals=None):
        init(self, unzip, md_, flexible, name, reals)
        log.wrap(name, self.fmu)
    monkeypatch.setattr(attitude_control.PlateSlave, "__init__", logged_init)
    common = dict(step=0.01, stop_time=0.3, bandwidth=8.0, slew_time=1.5)
    _, failure, _ = attitude_control.simulate(
        "present", argparse.Namespace(j_hub=5.0, maneuver="slew", angle=90.0, omega=20.0, **common),
        md, unzipdir, attitude_control.plate_inertia(md))
    assert failure is None
    _, failure, _ = spacecraft.simulate(
        "present", argparse.Namespace(j_hub=24.375, angle=20.0, r_hub=0.5, **common),
        md, unzipdir, 8.125)
    assert failure is None
    names = {n for n, _ in log.calls}
    assert {"plate_present", "present_wing_pos", "present_wing_neg"} <= names
    assert not log.violations(), log.violations()[:5]
