//! What masters send: held inputs and step sizes that are differences of communication points.
//!
//! Held inputs: the hub motion jumps at a communication point and
//! is held. The jump excites the in-plane modes (about 1e4 rad/s, far above any step's Nyquist
//! rate); the sampled outputs must settle on the quasi-static loads within a few tenths of a
//! second (generalized-α at the default ρ∞), where the trapezoidal rule (ρ∞ = 1) keeps them
//! alternating for ever. References: rigid-body closed forms of the root loads where the elastic
//! part vanishes to first order, and otherwise the same plate brought to the same inputs by a
//! smooth ramp, which excites nothing ("the run without the disturbance").

use crate::common;

use common::{rel, root_loads, run};
use flexplate::{HubMotion, Params, Plate};

/// The paper plate (ρ = 7.5 kg/m², L = 1, W = 0.5, R = 0): mass, first and second moments.
const MASS: f64 = 3.75;
const FIRST_MOMENT_X: f64 = 7.5 * 0.5 * 0.5; // ρ W L² / 2
const SECOND_MOMENT_X: f64 = 7.5 * 0.5 / 3.0; // ρ W L³ / 3
const SECOND_MOMENT_Y: f64 = 7.5 * 0.125 / 12.0; // ρ L W³ / 12

/// A held input alone, and the loads whose quasi-static value is the rigid closed form (the
/// elastic part of these vanishes to first order at rest in the hub frame).
struct Case {
    name: &'static str,
    hub: HubMotion,
    /// (load index, closed form).
    closed: &'static [(usize, f64)],
    /// Bending is excited, and it is resolved and physical: Rayleigh mass damping (ζ = 0.7 in
    /// the first mode) makes it settle; the in-plane modes keep ζ < 1e-3.
    out_of_plane: bool,
}

fn hub(omega: [f64; 3], domega: [f64; 3], accel: [f64; 3]) -> HubMotion {
    HubMotion {
        omega,
        domega,
        accel,
    }
}

const Z: [f64; 3] = [0.0; 3];

fn single_input_cases() -> Vec<Case> {
    vec![
        Case {
            // Centrifugal load along a1: F1 = ρ W ω² L² / 2 = 46.875 N.
            name: "omega_2 = 5",
            hub: hub([0.0, 5.0, 0.0], Z, Z),
            closed: &[(0, 25.0 * FIRST_MOMENT_X), (1, 0.0), (2, 0.0), (5, 0.0)],
            out_of_plane: false,
        },
        Case {
            name: "omega_3 = 5",
            hub: hub([0.0, 0.0, 5.0], Z, Z),
            closed: &[(0, 25.0 * FIRST_MOMENT_X), (1, 0.0), (2, 0.0), (5, 0.0)],
            out_of_plane: false,
        },
        Case {
            // Tangential load along a2: F2 = -ρ dω3 ∫x, M3 = -ρ dω3 ∫(x² + y²).
            name: "domega_3 = 2",
            hub: hub(Z, [0.0, 0.0, 2.0], Z),
            closed: &[
                (0, 0.0),
                (1, -2.0 * FIRST_MOMENT_X),
                (5, -2.0 * (SECOND_MOMENT_X + SECOND_MOMENT_Y)),
            ],
            out_of_plane: false,
        },
        Case {
            name: "accel_1 = 1",
            hub: hub(Z, Z, [1.0, 0.0, 0.0]),
            closed: &[(0, -MASS), (1, 0.0), (5, 0.0)],
            out_of_plane: false,
        },
        Case {
            name: "accel_2 = 1",
            hub: hub(Z, Z, [0.0, 1.0, 0.0]),
            closed: &[(1, -MASS), (0, 0.0), (5, -FIRST_MOMENT_X)],
            out_of_plane: false,
        },
        Case {
            // At rest in the hub frame a = a0 exactly: F3 = -m a0_3, M2 = ρ a0_3 ∫x.
            name: "accel_3 = 1",
            hub: hub(Z, Z, [0.0, 0.0, 1.0]),
            closed: &[(2, -MASS), (3, 0.0), (4, FIRST_MOMENT_X)],
            out_of_plane: true,
        },
        Case {
            // a = dω2 a2 × p = -dω2 x a3 (+ first-order terms that do not reach F3 and M2).
            name: "domega_2 = 2",
            hub: hub(Z, [0.0, 2.0, 0.0], Z),
            closed: &[(2, 2.0 * FIRST_MOMENT_X), (4, -2.0 * SECOND_MOMENT_X)],
            out_of_plane: true,
        },
    ]
}

fn params(rho: f64, out_of_plane: bool) -> Params {
    Params {
        spectral_radius: rho,
        // ζ = α / (2 ω1) = 0.7 at ω1 = 12.57 rad/s.
        rayleigh_alpha: if out_of_plane { 2.0 * 0.7 * 12.57 } else { 0.0 },
        ..Params::default()
    }
}

/// The sampled loads of a run from rest with `hub` held from t = 0 (a jump at t = 0).
fn held_run(p: &Params, h: f64, t_end: f64, hub: HubMotion) -> Vec<(f64, [f64; 6])> {
    let mut plate = Plate::try_new(p).unwrap();
    plate.start_at(0.0, HubMotion::default()).unwrap();
    let history = run(&mut plate, h, t_end, |_| hub).unwrap();
    history.iter().map(|(t, o)| (*t, root_loads(o))).collect()
}

/// The last sample time at which any `reference` load is missed by more than `tol` of
/// `scale` (0 if none), over the samples of `history`.
fn settling_time(
    history: &[(f64, [f64; 6])],
    reference: impl Fn(f64) -> Vec<(usize, f64)>,
    tol: f64,
    scale: f64,
) -> f64 {
    let mut last = 0.0;
    for (t, y) in history {
        let missed = reference(*t)
            .iter()
            .any(|&(i, v)| (y[i] - v).abs() > tol * scale);
        if missed {
            last = *t;
        }
    }
    last
}

fn scale_of(closed: &[(usize, f64)]) -> f64 {
    closed.iter().fold(0.0f64, |m, (_, v)| m.max(v.abs()))
}

/// Settling tolerance: 0.1 % of the largest quasi-static load of the case.
const TOL: f64 = 1e-3;

#[test]
fn held_single_inputs_settle_on_the_closed_forms_within_tenths_of_a_second() {
    let rho = flexplate::variables::SPECTRAL_RADIUS_DEFAULT;
    for case in single_input_cases() {
        let p = params(rho, case.out_of_plane);
        let scale = scale_of(case.closed);
        // Bending is physical: with ζ = 0.7 in the first mode the second (79 rad/s) keeps
        // ζ = 0.11 and sets the settling time of the out-of-plane cases.
        let bound = if case.out_of_plane { 1.0 } else { 0.4 };
        for h in [0.01, 0.001] {
            let t_end = if case.out_of_plane { 2.0 } else { 1.0 };
            let history = held_run(&p, h, t_end, case.hub);
            let settled = settling_time(&history, |_| case.closed.to_vec(), TOL, scale);
            println!("{}: h = {h} s settles in {settled:.3} s", case.name);
            assert!(
                settled <= bound,
                "{} at h = {h}: still off the closed form at t = {settled} s",
                case.name
            );
        }
    }
}

#[test]
fn the_trapezoidal_rule_keeps_a_held_spin_alternating() {
    // The control of the test above: at ρ∞ = 1 the same held spin never settles.
    let case = &single_input_cases()[0];
    let history = held_run(&params(1.0, false), 0.01, 1.0, case.hub);
    let last: Vec<f64> = history[history.len() - 10..]
        .iter()
        .map(|(_, y)| y[0])
        .collect();
    let swing = last.iter().fold(0.0f64, |m, v| m.max((v - 46.875).abs()));
    println!("ρ∞ = 1: root_force_1 still {swing:.1} N off 46.875 N after 1 s");
    assert!(swing > 10.0, "swing {swing}");
}

/// Smoothstep from 0 to 1 over [0, t_ramp] and its derivative.
fn smoothstep(t: f64, t_ramp: f64) -> (f64, f64) {
    let s = (t / t_ramp).clamp(0.0, 1.0);
    (s * s * (3.0 - 2.0 * s), 6.0 * s * (1.0 - s) / t_ramp)
}

/// The plate brought to `target` by a smooth ramp over 1 s (inputs continuous, interpolated
/// linearly within each step by their derivatives), then held: the sampled loads.
fn ramped_run(p: &Params, h: f64, t_end: f64, target: HubMotion) -> Vec<(f64, [f64; 6])> {
    let mut plate = Plate::try_new(p).unwrap();
    plate.start_at(0.0, HubMotion::default()).unwrap();
    let at = |t: f64| {
        let (s, _) = smoothstep(t, 1.0);
        HubMotion::default().advanced(&target, s)
    };
    let steps = (t_end / h).round() as usize;
    (0..steps)
        .map(|k| {
            let t = k as f64 * h;
            let (a, b) = (at(t).as_array(), at(t + h).as_array());
            let rate = HubMotion::from_array(&std::array::from_fn(|i| (b[i] - a[i]) / h));
            plate.set_hub(at(t)).unwrap();
            plate.set_rates(rate).unwrap();
            plate.do_step(h).unwrap();
            (t + h, root_loads(&plate.outputs()))
        })
        .collect()
}

#[test]
fn all_inputs_held_together_settle_on_the_smoothly_ramped_run() {
    let target = hub([0.8, 3.0, -1.5], [0.3, 0.6, -0.4], [0.5, -0.3, 0.9]);
    let p = params(flexplate::variables::SPECTRAL_RADIUS_DEFAULT, true);
    for h in [0.01, 0.001] {
        let t_end = 3.0;
        let reference = ramped_run(&p, h, t_end, target);
        let held = held_run(&p, h, t_end, target);
        let scale = reference
            .last()
            .unwrap()
            .1
            .iter()
            .fold(0.0f64, |m, v| m.max(v.abs()));
        // Compare once the ramp is over and its own transient has decayed (t ≥ 2 s).
        let late: Vec<_> = held.iter().filter(|(t, _)| *t >= 2.0).cloned().collect();
        let worst = late
            .iter()
            .zip(reference.iter().filter(|(t, _)| *t >= 2.0))
            .fold(0.0f64, |m, ((_, a), (_, b))| {
                (0..6).fold(m, |m, i| m.max((a[i] - b[i]).abs()))
            });
        println!(
            "all inputs, h = {h}: held vs ramped {:.2e} of {scale:.3} N",
            worst / scale
        );
        assert!(worst <= TOL * scale, "h = {h}: {worst:e} of {scale:e}");
    }
}

/// The paper's Ω = 20 spin-up with inputs held over 10 ms steps of lengths `steps(k)`: the tip
/// history and the solver's (sweeps, refactorizations).
fn spin_up_with_steps(steps: impl Fn(usize) -> (f64, f64)) -> (Vec<f64>, (u64, u64)) {
    let mut plate = Plate::try_new(&Params::default()).unwrap();
    plate.start_at(0.0, HubMotion::default()).unwrap();
    let tips = (0..1000)
        .map(|k| {
            let (t, h) = steps(k);
            plate
                .set_hub(HubMotion::paper_spin_up(t, 5.0, 20.0))
                .unwrap();
            plate.do_step(h).unwrap();
            plate.outputs().tip_u3
        })
        .collect();
    let s = plate.solver_stats();
    (tips, (s.refinement_iterations, s.refactorizations))
}

fn largest_difference(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
}

#[test]
fn step_sizes_jittered_by_round_off_cost_what_exact_ones_cost() {
    // fmpy's loop: t_k = k · 0.01 and h = t_k+1 - t_k (0.009999999999999787, 0.010000000000000009,
    // ...), against h = 0.01 exactly.
    let exact = spin_up_with_steps(|k| (k as f64 * 0.01, 0.01));
    let jittered = spin_up_with_steps(|k| {
        let t = k as f64 * 0.01;
        (t, (k + 1) as f64 * 0.01 - t)
    });
    let jitter = (0..1000)
        .map(|k| ((k + 1) as f64 * 0.01 - k as f64 * 0.01 - 0.01).abs())
        .fold(0.0f64, f64::max);
    let peak = exact.0.iter().fold(0.0f64, |m, v| m.max(*v));
    let diff = largest_difference(&exact.0, &jittered.0);
    println!(
        "jitter up to {jitter:.1e} s: (sweeps, refactorizations) exact {:?}, jittered {:?}; tips differ by {:.1e} of the peak",
        exact.1,
        jittered.1,
        diff / peak
    );
    assert!(jitter > 0.0, "the steps do jitter");
    assert_eq!(exact.1, jittered.1);
    // The jittered run integrates its own steps; the solver's share of the difference is
    // below 2 STEP_ROUNDOFF of each step's change of acceleration.
    assert!(diff <= 1e-9 * peak, "{diff:e} of {peak:e}");
}

#[test]
fn step_sizes_that_vary_slightly_are_refined_not_refactored() {
    // h alternating between 9.98 and 10 ms (a master that lands on other communication
    // points; below max_internal_step, so each is one internal step), against the same
    // spin-up at h = 10 ms: the refinement absorbs the change of S, so the refactorizations
    // stay those the hub motion's drift calls for, and the tips agree to the integrator's own
    // error at these steps.
    let exact = spin_up_with_steps(|k| (k as f64 * 0.01, 0.01));
    let varied = spin_up_with_steps(|k| {
        let t = 0.01 * k as f64 - 2e-5 * (k / 2) as f64;
        (t, if k % 2 == 0 { 0.01 } else { 0.00998 })
    });
    let peak_of = |tips: &[f64]| tips.iter().fold(0.0f64, |m, v| m.max(*v));
    let (peak, peak_varied) = (peak_of(&exact.0), peak_of(&varied.0));
    println!(
        "h = 9.98 and 10 ms: (sweeps, refactorizations) exact {:?}, varied {:?}; peaks differ by {:.1e}",
        exact.1,
        varied.1,
        peak_varied / peak - 1.0
    );
    // Refactoring at every change of h would be 1000 refactorizations.
    assert!(
        varied.1.1 <= 3 * exact.1.1,
        "refactorizations {:?}",
        varied.1
    );
    // The samples fall at other times (the varied run ends 10 ms earlier): the peaks agree
    // within the accuracy asked of the default mesh and step (the 0.2 % acceptance), and
    // near what they measure: -8.0e-6 (bound 3e-5). Refactorizations measured 29 against 11.
    assert!(
        (peak_varied / peak - 1.0).abs() <= 2e-3,
        "acceptance: {peak_varied} vs {peak}"
    );
    assert!(
        (peak_varied / peak - 1.0).abs() <= 3e-5,
        "{peak_varied} vs {peak}"
    );
}

/// Peak tip_u3 and peak |root_moment_2| of the paper's Ω = 20 spin-up (default 8×4 mesh,
/// 10 ms held steps, 10 s) at spectral radius `rho`.
fn paper_peaks(rho: f64) -> [f64; 2] {
    let p = Params {
        spectral_radius: rho,
        ..Params::default()
    };
    let mut plate = Plate::try_new(&p).unwrap();
    let history = run(&mut plate, 0.01, 10.0, |t| {
        HubMotion::paper_spin_up(t, 5.0, 20.0)
    })
    .unwrap();
    history.iter().fold([0.0f64; 2], |[tip, moment], (_, o)| {
        [tip.max(o.tip_u3), moment.max(o.root.moment[1].abs())]
    })
}

#[test]
fn the_default_spectral_radius_keeps_the_paper_peaks() {
    // The default ρ∞ damps the unresolved in-plane modes while the resolved bending
    // modes keep their amplitude: the paper's peaks move by less than 0.05 % against ρ∞ = 1
    // (the trapezoidal rule, no numerical damping).
    let rho = flexplate::variables::SPECTRAL_RADIUS_DEFAULT;
    let (damped, trapezoidal) = (paper_peaks(rho), paper_peaks(1.0));
    let change = [0, 1].map(|i| damped[i] / trapezoidal[i] - 1.0);
    println!(
        "Ω = 20, ρ∞ = {rho} against 1: peak tip_u3 {:.6e} vs {:.6e} m ({:+.2e}), peak \
         |root_moment_2| {:.6e} vs {:.6e} N·m ({:+.2e})",
        damped[0], trapezoidal[0], change[0], damped[1], trapezoidal[1], change[1]
    );
    // The acceptance bound 0.05 % (docs/VERIFICATION.md, the integrator).
    assert!(
        change.iter().all(|c| c.abs() < 5e-4),
        "acceptance 0.05 %: peaks moved by {change:?}"
    );
    // Near the measurement: -2.8e-5 (tip) and +2.8e-6 (root moment) with the gyroscopic force
    // on displacement differences (issue 22 §1; +2.2e-4 and +3.0e-4 before it, which the
    // Coriolis kick of the in-plane transient inflated); bounds 4e-5 (1.4× margin: ρ∞ = 0.6
    // gives -5.6e-5) and 1e-5 (3.6×: at that level the sampled peak's own jitter counts).
    assert!(change[0].abs() < 4e-5, "tip peak moved by {}", change[0]);
    assert!(
        change[1].abs() < 1e-5,
        "root moment peak moved by {}",
        change[1]
    );
    // The peaks are the paper's case (a run that failed to spin up would agree trivially):
    // 5.217 cm and 10.10 N·m (docs/VERIFICATION.md, the trapezoidal rule on 8×4).
    assert!(rel(trapezoidal[0], 0.05217) < 1e-3, "{}", trapezoidal[0]);
}
