"""The FMU driven the way co-simulation masters drive it, through fmpy's simulate_fmu
and FMU2Slave with logging off (fmpy's default). Each check is against an independent number:

- held steps (simulate_fmu, inputs held from t = 0, which fmpy applies at the start of each
  step): the root loads settle within 0.1 % on the rigid-plate quasi-static closed forms
  (root_force_1 = ρ W ω² L²/2 = 46.875 N for omega_2 = 5 rad/s; the a0 and domega_3 loads of
  tests/plate/masters.rs) by t = 0.4 s at 10 ms and 1 ms steps; the control: spectral_radius = 1 (the
  trapezoidal rule) never settles, so the check can fail;
- jittered h: the paper's Ω = 20 spin-up with h = t_{k+1} - t_k (simulate_fmu's own loop, which
  it reproduces bit for bit) against h = 0.01 exactly: outputs agree to 1e-9 of their peak;
  both loops are timed (printed, not asserted: the FMU exposes no work counter);
- variable steps (alternating 10/5 ms, random in [2, 10] ms): the peak tip_u3 of the spin-up
  agrees with the fixed 10 ms run within 0.2 %;
- reset-and-rerun with other parameters after fmi2Reset, and two instances interleaved: each
  run equals a fresh instance's solo run of the same case bit for bit;
- logging off: the traditional model spun past its first frequency (12.57 rad/s) returns
  fmi2Warning, so (FMI 2.0 §2.1.3) the logger must receive the "unstable" warning although
  loggingOn is false, and the divergence that follows its error message;
- (a state serialized mid-run with non-default parameters continuing under
  simulate_fmu(fmu_state=blob): tests/python/test_fmu.py.)
"""

import time

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException

from conftest import PAPER, initialize, inputs, paper_spin_up

# ---- rigid-plate closed forms of the root loads (hub_radius 0) ---------------------------------

RHO, L, W = PAPER["areal_density"], PAPER["length"], PAPER["width"]
MASS = RHO * L * W                  # 3.75 kg
FIRST_MOMENT_X = RHO * W * L**2 / 2   # ∫ρ x dA = 1.875 kg m
SECOND_MOMENT_X = RHO * W * L**3 / 3  # ∫ρ x² dA
SECOND_MOMENT_Y = RHO * L * W**3 / 12  # ∫ρ y² dA

# A held input alone and the loads whose quasi-static value is the rigid closed form (their
# elastic part vanishes to first order for in-plane loading at rest in the hub frame).
HELD_CASES = {
    # Centrifugal: F1 = ρ W ω² L²/2.
    "omega_2=5": ({"omega_2": 5.0}, {"root_force_1": 25.0 * FIRST_MOMENT_X, "root_force_2": 0.0,
                                     "root_force_3": 0.0, "root_moment_3": 0.0}),
    # Tangential: F2 = -dω3 ∫ρx, M3 = -dω3 ∫ρ(x² + y²).
    "domega_3=2": ({"domega_3": 2.0}, {
        "root_force_1": 0.0, "root_force_2": -2.0 * FIRST_MOMENT_X,
        "root_moment_3": -2.0 * (SECOND_MOMENT_X + SECOND_MOMENT_Y)}),
    # Translation: F = -m a0, M3 = -a0_2 ∫ρx.
    "accel_1=1": ({"accel_1": 1.0}, {"root_force_1": -MASS, "root_force_2": 0.0,
                                     "root_moment_3": 0.0}),
    "accel_2=1": ({"accel_2": 1.0}, {"root_force_2": -MASS, "root_force_1": 0.0,
                                     "root_moment_3": -FIRST_MOMENT_X}),
}
ROOT_LOADS = [f"root_{q}_{i}" for q in ("force", "moment") for i in (1, 2, 3)]
SETTLE_TOL = 1e-3   # of the largest quasi-static load of the case
SETTLE_BY = 0.4     # s


def held_run(fmu, held, h, stop_time=1.0, **start_values):
    """simulate_fmu with the inputs `held` constant from t = 0: the plate starts at rest and
    undeformed under them, which is a jump at t = 0."""
    t = np.array([0.0, stop_time])
    sig = inputs(t, **{k: np.full(2, v) for k, v in held.items()})
    return simulate_fmu(fmu, stop_time=stop_time, output_interval=h, input=sig,
                        start_values=start_values, output=ROOT_LOADS)


def settling_time(res, closed, tol=SETTLE_TOL):
    """The last sample time at which any closed-form load is off by more than tol of the
    largest one (0 if none is)."""
    scale = max(abs(v) for v in closed.values())
    missed = np.zeros(len(res), dtype=bool)
    for name, value in closed.items():
        missed |= np.abs(res[name] - value) > tol * scale
    return float(res["time"][missed].max()) if missed.any() else 0.0


@pytest.mark.parametrize("h", [0.01, 0.001])
@pytest.mark.parametrize("case", list(HELD_CASES))
def test_held_input_settles_on_the_rigid_closed_form(fmu_path, case, h):
    held, closed = HELD_CASES[case]
    res = held_run(fmu_path, held, h)
    settled = settling_time(res, closed)
    print(f"{case}, h = {h} s: settles within {SETTLE_TOL:.1%} in {settled:.3f} s")
    assert settled <= SETTLE_BY, f"still off the closed form at t = {settled} s"


@pytest.mark.parametrize("h", [0.01, 0.001])
def test_held_spin_does_not_settle_with_the_trapezoidal_rule(fmu_path, h):
    # The control: ρ∞ = 1 keeps the in-plane modes the jump excites alternating for ever.
    held, closed = HELD_CASES["omega_2=5"]
    res = held_run(fmu_path, held, h, spectral_radius=1.0)
    swing = np.max(np.abs(res["root_force_1"][-10:] - closed["root_force_1"]))
    print(f"spectral_radius = 1, h = {h} s: root_force_1 still {swing:.1f} N off "
          f"{closed['root_force_1']} N after 1 s; settles in {settling_time(res, closed):.3f} s")
    assert settling_time(res, closed) > SETTLE_BY
    assert swing > 10.0


# ---- a master's loop through FMU2Slave -----------------------------------------------------------

def output_names(md):
    return [v.name for v in md.modelVariables if v.causality == "output"]


def spin_up_signals(points, omega=20.0, period=5.0):
    w, dw = paper_spin_up(points, omega, period)
    return {"omega_2": w, "domega_2": dw}


def step_through(s, vr, names, points, signals, h=None):
    """A master's loop over the communication points: at t_k the inputs signals[name][k] are
    set (held over the step) and doStep(t_k, h_k) is called, h_k = t_{k+1} - t_k unless `h` is
    given. Returns the outputs `names` at t_1, t_2, ... (one row per step)."""
    in_vrs = [vr[n] for n in signals]
    out_vrs = [vr[n] for n in names]
    table = np.column_stack([signals[n] for n in signals])
    rows = []
    for k in range(len(points) - 1):
        s.setReal(in_vrs, list(table[k]))
        s.doStep(currentCommunicationPoint=points[k],
                 communicationStepSize=points[k + 1] - points[k] if h is None else h)
        rows.append(s.getReal(out_vrs))
    return np.array(rows)


def solo_run(slave, vr, names, points, signals, **params):
    s = slave("solo")
    initialize(s, vr, **params)
    return step_through(s, vr, names, points, signals)


SPIN_H, SPIN_STOP = 0.01, 10.0
SPIN_POINTS = np.arange(int(round(SPIN_STOP / SPIN_H)) + 1) * SPIN_H  # what fmpy computes


@pytest.fixture(scope="module")
def spin_up_10ms(fmu_path):
    """simulate_fmu's run of the paper's Ω = 20 spin-up at 10 ms (the fixed-step reference)."""
    return simulate_fmu(fmu_path, stop_time=SPIN_STOP, output_interval=SPIN_H,
                        input=inputs(SPIN_POINTS, **spin_up_signals(SPIN_POINTS)),
                        output=["tip_u3", "root_force_1", "root_moment_2"])


def timed(run, repeats=3):
    """run()'s result and its best wall-clock and CPU times over `repeats` calls."""
    walls, cpus = [], []
    for _ in range(repeats):
        t0, c0 = time.perf_counter(), time.process_time()
        out = run()
        walls.append(time.perf_counter() - t0)
        cpus.append(time.process_time() - c0)
    return out, min(walls), min(cpus)


def test_round_off_jitter_of_h_changes_nothing(slave, vr, spin_up_10ms):
    names = ["tip_u3", "root_force_1", "root_moment_2"]
    signals = spin_up_signals(SPIN_POINTS)
    jitter = np.max(np.abs(np.diff(SPIN_POINTS) - SPIN_H))

    def run(h):
        s = slave("jittered" if h is None else "exact")
        initialize(s, vr)
        return step_through(s, vr, names, SPIN_POINTS, signals, h=h)

    jittered, wall_j, cpu_j = timed(lambda: run(None))
    exact, wall_e, cpu_e = timed(lambda: run(SPIN_H))
    # The jittered loop is simulate_fmu's loop (fmpy sets the inputs at each step's start).
    for i, n in enumerate(names):
        assert np.array_equal(jittered[:, i], spin_up_10ms[n][1:]), n
    peaks = np.max(np.abs(exact), axis=0)
    worst = np.max(np.abs(jittered - exact) / peaks, axis=0)
    print(f"h jitter up to {jitter:.1e} s over {len(SPIN_POINTS) - 1} steps: "
          + ", ".join(f"{n} differs by {w:.1e} of its peak" for n, w in zip(names, worst)))
    print(f"best of 3: h = t_k+1 - t_k {wall_j:.3f} s wall / {cpu_j:.3f} s cpu, "
          f"h = 0.01 exactly {wall_e:.3f} s wall / {cpu_e:.3f} s cpu "
          f"(ratio {wall_j / wall_e:.2f}); FMI exposes no work counter and this machine no "
          "hardware instruction counter")
    assert jitter > 0.0, "the communication points do jitter"
    assert np.all(worst <= 1e-9)


def alternating_points(stop, steps=(0.01, 0.005)):
    n = int(round(stop / sum(steps)))
    return np.concatenate([[0.0], np.cumsum(np.tile(steps, n))])


def random_points(stop, lo=0.002, hi=0.01, seed=1):
    h = np.random.default_rng(seed).uniform(lo, hi, int(stop / lo) + 1)
    t = np.concatenate([[0.0], np.cumsum(h)])
    return t[t <= stop]


@pytest.mark.parametrize("points", [alternating_points(SPIN_STOP), random_points(SPIN_STOP)],
                         ids=["alternating 10 and 5 ms", "random in [2, 10] ms"])
def test_variable_steps_keep_the_spin_up_peak(slave, vr, spin_up_10ms, points):
    tip = solo_run(slave, vr, ["tip_u3"], points, spin_up_signals(points))[:, 0]
    peak, reference = np.max(tip), np.max(spin_up_10ms["tip_u3"])
    print(f"{len(points) - 1} steps of {np.min(np.diff(points)) * 1e3:.2f} to "
          f"{np.max(np.diff(points)) * 1e3:.2f} ms: peak tip_u3 {peak:.6e} m vs {reference:.6e} m "
          f"at 10 ms ({peak / reference - 1:+.2e})")
    assert reference > 0.0
    assert abs(peak / reference - 1.0) <= 2e-3


# ---- reset, several instances --------------------------------------------------------------------

SHORT = np.arange(101) * 0.01  # 1 s
RESET_CASES = [
    {"thickness": 0.003},
    {},  # reset must bring back every start value
    {"spectral_radius": 0.5, "n_elements_length": 6, "n_elements_width": 2},
    {"spectral_radius": 1.0, "dynamic_stiffening": False},
    {"thickness": 0.002, "rayleigh_alpha": 2.0},
]


def short_spin_up_with_a0():
    """1 s of a fast spin-up plus a held a0 along a3, which excites bending at once."""
    sig = spin_up_signals(SHORT, omega=10.0, period=1.0)
    sig["accel_3"] = np.full(len(SHORT), 2.0)
    return sig


def test_reset_and_rerun_equals_fresh_instances(slave, vr, md):
    names, signals = output_names(md), short_spin_up_with_a0()
    s = slave("reused")
    reused = []
    for k, params in enumerate(RESET_CASES):
        if k:
            s.reset()
        initialize(s, vr, **params)
        reused.append(step_through(s, vr, names, SHORT, signals))
    for params, run in zip(RESET_CASES, reused):
        assert np.array_equal(run, solo_run(slave, vr, names, SHORT, signals, **params)), params
    # The parameters did take effect: every case differs from the default one.
    for params, run in zip(RESET_CASES, reused):
        assert params == {} or not np.array_equal(run, reused[1]), params


def test_two_interleaved_instances_equal_their_solo_runs(slave, vr, md):
    names = output_names(md)
    a_params, a_signals = {}, spin_up_signals(SHORT, omega=20.0, period=5.0)
    b_params = {"thickness": 0.003, "spectral_radius": 0.5}
    b_signals = {"omega_3": np.linspace(0.0, 3.0, len(SHORT)), "accel_3": np.full(len(SHORT), -1.0)}
    a, b = slave("a"), slave("b")
    initialize(a, vr, **a_params)
    initialize(b, vr, **b_params)
    ra, rb = [], []
    for k in range(len(SHORT) - 1):  # step A, step B, alternately
        pair = SHORT[k:k + 2]
        for s, signals, rows in ((a, a_signals, ra), (b, b_signals, rb)):
            one_step = {n: v[k:k + 2] for n, v in signals.items()}
            rows.append(step_through(s, vr, names, pair, one_step)[0])
    assert np.array_equal(np.array(ra), solo_run(slave, vr, names, SHORT, a_signals, **a_params))
    assert np.array_equal(np.array(rb), solo_run(slave, vr, names, SHORT, b_signals, **b_params))
    assert not np.array_equal(np.array(ra), np.array(rb))


# ---- logging off ------------------------------------------------------------------

FMI2_WARNING, FMI2_ERROR = 1, 3
def test_instability_warning_reaches_the_logger_with_logging_off(fmu_path):
    # ω2 passes 12.57 rad/s at t = 2.83 s; the traditional model then diverges (t ≈ 3.04 s).
    stop, h = 3.2, 0.01
    t = np.arange(int(round(stop / h)) + 1) * h
    messages, calls = [], []

    def logger(env, instance, status, category, message):
        messages.append((status, message.decode()))

    with pytest.raises(FMICallException) as e:
        simulate_fmu(fmu_path, stop_time=stop, output_interval=h,
                     input=inputs(t, **spin_up_signals(t)), output=["tip_u3"],
                     start_values={"dynamic_stiffening": False}, debug_logging=False,
                     logger=logger, fmi_call_logger=calls.append)
    assert "fmi2DoStep" in str(e.value)
    warned = [c.split("(")[0] for c in calls if c.endswith("-> WARNING")]
    warnings = [m for st, m in messages if st == FMI2_WARNING]
    errors = [m for st, m in messages if st == FMI2_ERROR]
    print(f"calls that returned fmi2Warning: {warned}; logged warnings: {warnings}; "
          f"logged errors: {errors}")
    # Only warnings and errors reach a logger with logging off (no events).
    assert {st for st, _ in messages} <= {FMI2_WARNING, FMI2_ERROR}, messages
    # The divergence is reported (its message, not only the status).
    assert any(m.startswith("fmi2DoStep: solution diverged") for m in errors), messages
    assert warned, "no call returned fmi2Warning: the instability was not detected"
    assert warnings, f"{len(warned)} calls returned fmi2Warning with loggingOn = false, " \
                     "but the logger got no warning (FMI 2.0 §2.1.3)"
    assert any("the traditional model (dynamic_stiffening = false) is unstable there" in m
               for m in warnings), warnings
