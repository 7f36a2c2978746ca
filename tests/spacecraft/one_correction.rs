//! Steps accepted after one evaluation of the plates (moved by their kept tangents) against the
//! converged Newton iteration: the same motion within a small fraction of the time-step error,
//! most steps taking one evaluation, and a restored state replaying bit for bit.

use crate::spacecraft::{after_pulse, norm};

use flexplate::spacecraft::{ExternalLoads, Spacecraft, SpacecraftParams, SpacecraftSnapshot};
use flexplate::{Discretization, HubMotion, Params};

fn params(disc: Discretization, h: f64) -> SpacecraftParams {
    SpacecraftParams {
        plate: Params {
            discretization: disc,
            max_internal_step: h,
            ..Default::default()
        },
        ..Default::default()
    }
}

/// The hub's ω and the plates' tips after each step of `t_end` of free motion after the pulse,
/// at steps of `h`, with or without the one-correction steps; and the fractions of the free
/// motion's steps taken after one evaluation of the plates and moved by their tangents.
fn tumbling(
    p: &SpacecraftParams,
    h: f64,
    t_end: f64,
    one_correction: bool,
) -> (Vec<[f64; 7]>, f64, f64) {
    let mut sc = after_pulse(p, h);
    sc.set_one_correction(one_correction);
    let (steps0, single0) = (sc.stats.steps, sc.stats.single_evaluation_steps);
    let moves0 = sc.stats.tangent_moves;
    let mut path = Vec::new();
    for _ in 0..(t_end / h).round() as usize {
        sc.do_step(h).unwrap();
        let o = sc.outputs();
        let (w, t) = (o.omega, o.tip_u3);
        path.push([w[0], w[1], w[2], t[0], t[1], t[2], t[3]]);
    }
    let steps = (sc.stats.steps - steps0) as f64;
    let single = (sc.stats.single_evaluation_steps - single0) as f64;
    let moved = (sc.stats.tangent_moves - moves0) as f64;
    (path, single / steps, moved / steps)
}

/// The largest difference of the rates (relative to |ω|) and of the tips (relative to the
/// largest tip) between two paths, compared at the instants of `a` (every `stride`-th of `b`).
fn difference(a: &[[f64; 7]], b: &[[f64; 7]], stride: usize) -> [f64; 2] {
    let omega = a
        .iter()
        .map(|x| norm(&[x[0], x[1], x[2]]))
        .fold(0.0, f64::max);
    let tip = a
        .iter()
        .flat_map(|x| x[3..].iter())
        .fold(0.0, |m: f64, v| m.max(v.abs()));
    let mut worst = [0.0f64; 2];
    for (k, x) in a.iter().enumerate() {
        let y = &b[(k + 1) * stride - 1];
        for i in 0..7 {
            let (slot, size) = if i < 3 { (0, omega) } else { (1, tip) };
            worst[slot] = worst[slot].max((x[i] - y[i]).abs() / size);
        }
    }
    worst
}

#[test]
fn one_evaluation_steps_follow_the_converged_newton_far_within_the_step_error() {
    // fe_modes at 1 ms (5 s) and the full 8x4 FE at 10 ms (3 s), free tumbling after the
    // three-axis pulse. The one-correction run departs from the converged one by the
    // tolerances (Newton's 1e-7 of a step's change, the moves' 1e-7) a step; the time-step
    // error is the converged run's difference from one at half the step. Measured (rates,
    // tips): fe_modes 4.9e-11, 2.4e-10 against 2.6e-4, 6.1e-3; FE 3.5e-10, 3.3e-8 against
    // 5.2e-3, 8.3e-2: at most 4.0e-7 of the step error, bound 1.5e-6. Steps after one
    // evaluation: fe_modes 51 %, FE 6 % (bounds 40 % and 3 %; free tumbling changes a step's
    // accelerations little, so the moves' tolerance is tight, and the FE plates' tangents at
    // 10 ms drift fast).
    for (disc, h, t_end, least_single) in [
        (Discretization::FeModes, 0.001, 5.0, 0.4),
        (Discretization::FiniteElements, 0.01, 3.0, 0.03),
    ] {
        let p = params(disc, h);
        let (one, single, _) = tumbling(&p, h, t_end, true);
        let (converged, _, moved) = tumbling(&p, h, t_end, false);
        let half = params(disc, h / 2.0);
        let (fine, _, _) = tumbling(&half, h / 2.0, t_end, false);
        let departure = difference(&converged, &one, 1);
        let step_error = difference(&converged, &fine, 2);
        println!(
            "{disc:?}: one-correction steps {:.1} %, departure {:.2e} (rates), {:.2e} (tips); \
             step error {:.2e}, {:.2e}",
            100.0 * single,
            departure[0],
            departure[1],
            step_error[0],
            step_error[1]
        );
        assert_eq!(moved, 0.0, "{disc:?}: switched off, no step is moved");
        assert!(
            single >= least_single,
            "{disc:?}: {single} of the steps after one evaluation"
        );
        for i in 0..2 {
            assert!(
                departure[i] < 1.5e-6 * step_error[i],
                "{disc:?}: departure {:e} against the step error {:e}",
                departure[i],
                step_error[i]
            );
        }
    }
}

#[test]
fn a_state_saved_with_its_tangents_replays_bit_for_bit_in_a_fresh_instance() {
    // Mid-way through a spin-up torque on fe_modes plates, once the tangents have been
    // renewed and used: the state into a new instance, then both run on.
    let h = 0.001;
    let p = params(Discretization::FeModes, h);
    let torque = |t: f64| ExternalLoads {
        torque: [
            0.0,
            5.0 * HubMotion::paper_spin_up(t, 5.0, 20.0).domega[1],
            0.0,
        ],
        ..Default::default()
    };
    let mut sc = Spacecraft::try_new(&p).unwrap();
    let run = |sc: &mut Spacecraft, from: usize, steps: usize| -> Vec<f64> {
        let mut out = Vec::new();
        for k in from..from + steps {
            sc.set_loads(torque(k as f64 * h)).unwrap();
            sc.do_step(h).unwrap();
            let o = sc.outputs();
            out.extend(o.omega.iter().chain(&o.tip_u3).chain(&o.plates_moment));
        }
        out
    };
    run(&mut sc, 0, 700);
    assert!(
        sc.stats.tangent_moves > 0,
        "no step was moved by the tangents yet"
    );
    // (Serialized by the FMU: tests/fmi/spacecraft_fmi_api.rs.)
    let snap: SpacecraftSnapshot = sc.snapshot();
    let mut fresh = Spacecraft::try_new(&snap.params).unwrap();
    fresh.restore(&snap).unwrap();
    let moves_before = sc.stats.tangent_moves;
    let (a, b) = (run(&mut sc, 700, 500), run(&mut fresh, 700, 500));
    assert!(sc.stats.tangent_moves > moves_before);
    assert_eq!(
        fresh.stats.tangent_moves,
        sc.stats.tangent_moves - moves_before
    );
    let first = a
        .iter()
        .zip(&b)
        .position(|(x, y)| x.to_bits() != y.to_bits());
    assert_eq!(first, None, "the runs part at value {first:?}");
}
