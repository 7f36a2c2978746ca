//! Reaction wheels (FlexSpacecraft's `wheel_momentum` inputs, their motor's reaction through
//! `torque`) against independent numbers:
//! - wheels spun up from rest by their motor (torque = −dh_w/dt, h_w ramped) on a free hub
//!   with flexible plates: the system's angular momentum stays zero (momentum conservation),
//!   to 1e-9 of the wheels' momentum at 1 ms;
//! - held wheels on a tumbling flexible spacecraft: the angular momentum with the wheels'
//!   and the total energy without their relative motion are conserved (the gyroscopic term
//!   does no work), to the integrator's second order;
//! - a spinning wheel on a stiff spacecraft with a small transverse rate nutates at the rigid
//!   body's closed-form frequency (below), with and without a hub spin;
//! - the linear model about a steady spin with wheels: torque_2 → omega_2 is the rigid body's
//!   s / (J2 (s² + ω_n²)), and wheel_momentum_1 acts as torque_2 = −Ω h_1.
//!
//! The closed form: a rigid body J = diag(J1, J2, J3) spinning at Ω about a3 with wheels
//! h = h e3, J ω̇ + ω × (J ω + h) = 0, linearized in ω = (w1, w2, Ω):
//! J1 ẇ1 = −(h + (J3 − J2) Ω) w2, J2 ẇ2 = (h + (J3 − J1) Ω) w1, so
//! ω_n² = (h + (J3 − J2) Ω)(h + (J3 − J1) Ω) / (J1 J2) (h / √(J1 J2) without spin), and a
//! torque τ2 gives W2 = s T2 / (J2 (s² + ω_n²)).

use crate::spacecraft::norm;
use crate::spacecraft_linear::{coarse_plate, frequency_response, index, rigid_plate_inertia};
use flexplate::spacecraft::linear_model::SpacecraftLinearModel;
use flexplate::spacecraft::{ExternalLoads, Spacecraft, SpacecraftParams};
use flexplate::{Discretization, Params};

/// Stiff plates (E × 1e4, first mode ~1250 rad/s) on the default hub, hub radius 0.2 m, and
/// the rigid body's principal inertias of the whole (two wings along ±a1: each plate's adds
/// about every a axis).
fn stiff(omega_start: [f64; 3], h: f64) -> (SpacecraftParams, [f64; 3]) {
    let mut plate = coarse_plate();
    plate.youngs_modulus *= 1e4;
    plate.hub_radius = 0.2;
    plate.max_internal_step = h;
    let p = SpacecraftParams {
        plate,
        omega_start,
        ..Default::default()
    };
    let jp = rigid_plate_inertia(&p.plate);
    let j = std::array::from_fn(|i| p.hub_inertia[i][i] + 2.0 * jp[i]);
    (p, j)
}

/// ω_n² of the closed form (module docs).
fn nutation_squared(j: &[f64; 3], spin: f64, h: f64) -> f64 {
    (h + (j[2] - j[1]) * spin) * (h + (j[2] - j[0]) * spin) / (j[0] * j[1])
}

/// A free spacecraft at rest with flexible 4x2 plates whose wheels spin up to `big_h` along a
/// smooth profile over 2 s (sampled at the communication points, `dt` apart, linear between:
/// the wheel_momentum rates), the motor's reaction torque_i = −dh_i/dt on the hub, then stay
/// there for 2 s. Returns the largest |angular_momentum| over the run and the hub's final
/// rate.
fn spin_up(big_h: [f64; 3], dt: f64) -> (f64, f64) {
    let (ramp, t_end) = (2.0, 4.0);
    let p = SpacecraftParams {
        plate: Params {
            max_internal_step: dt,
            ..coarse_plate()
        },
        ..Default::default()
    };
    let mut sc = Spacecraft::try_new(&p).unwrap();
    let wheels = |t: f64| -> [f64; 3] {
        let s = if t >= ramp {
            1.0
        } else {
            0.5 * (1.0 - (std::f64::consts::PI * t / ramp).cos())
        };
        big_h.map(|h| h * s)
    };
    let mut worst: f64 = 0.0;
    for k in 0..(t_end / dt).round() as usize {
        let t = k as f64 * dt;
        let (now, next) = (wheels(t), wheels(t + dt));
        let rate: [f64; 3] = std::array::from_fn(|i| (next[i] - now[i]) / dt);
        sc.set_loads(ExternalLoads {
            torque: rate.map(|r| -r),
            wheel_momentum: now,
            ..Default::default()
        })
        .unwrap();
        sc.set_rates(ExternalLoads {
            wheel_momentum: rate,
            ..Default::default()
        })
        .unwrap();
        worst = worst.max(norm(&sc.outputs().angular_momentum));
        sc.do_step(dt).unwrap();
        worst = worst.max(norm(&sc.outputs().angular_momentum));
    }
    assert_eq!(sc.loads().wheel_momentum, big_h, "the wheels held at H");
    (worst, norm(&sc.outputs().omega))
}

#[test]
fn wheels_spun_up_by_their_motor_keep_the_system_s_angular_momentum_at_zero() {
    // No external load acts, so the system's angular momentum, hub + plates + wheels (the
    // output, inertial frame), is zero throughout while the hub turns the other way (about
    // |H| / J ~ 0.1 rad/s: left out of the output, the wheels' momentum would read |H|).
    // About one axis (a2: the plates bend) the scheme keeps it to 8.4e-12 N m s at 10 ms;
    // about three the hub's turn couples the axes and the scheme's second-order error shows:
    // measured 2.2e-10 at 1 ms, 8.7e-10 at 2 ms (2.1e-8 at 10 ms). Bounds 5x.
    let (one_axis, spin) = spin_up([0.0, 0.5, 0.0], 0.01);
    println!(
        "wheels spun up to 0.5 N m s about a2: the hub at {spin:.4} rad/s, |L| <= {one_axis:.2e} N m s"
    );
    assert!(spin > 0.05, "{spin}");
    assert!(one_axis < 5e-11, "{one_axis:e}");
    let big_h = [0.3, -0.5, 0.8];
    let (fine, spin) = spin_up(big_h, 0.001);
    let (coarse, _) = spin_up(big_h, 0.002);
    let order = (coarse / fine).log2();
    println!(
        "wheels spun up to |H| = {:.3} N m s: the hub at {spin:.4} rad/s, |L| <= {fine:.2e} \
         N m s at 1 ms, {coarse:.2e} at 2 ms (order {order:.2})",
        norm(&big_h)
    );
    assert!(spin > 0.05, "{spin}");
    assert!(fine < 1e-9 * norm(&big_h), "{fine:e}");
    assert!((1.6..2.6).contains(&order), "order {order}");
}

/// Largest drifts over `t_end` at step `h` of a tumbling spacecraft with flexible, undamped
/// fe_modes plates and wheels held at `wheels` from the start: each component of the
/// angular momentum relative to its norm, and the total energy relative to itself.
fn held_wheels_drift(wheels: [f64; 3], h: f64, t_end: f64) -> (f64, f64) {
    let p = SpacecraftParams {
        plate: Params {
            discretization: Discretization::FeModes,
            spectral_radius: 1.0,
            max_internal_step: h,
            ..Default::default()
        },
        omega_start: [0.3, -0.2, 0.5],
        ..Default::default()
    };
    let mut sc = Spacecraft::try_new(&p).unwrap();
    sc.set_loads(ExternalLoads {
        wheel_momentum: wheels,
        ..Default::default()
    })
    .unwrap();
    let o0 = sc.outputs();
    let l0 = norm(&o0.angular_momentum);
    let (mut angular, mut energy) = (0.0f64, 0.0f64);
    for _ in 0..(t_end / h).round() as usize {
        sc.do_step(h).unwrap();
        let o = sc.outputs();
        for i in 0..3 {
            angular = angular.max((o.angular_momentum[i] - o0.angular_momentum[i]).abs() / l0);
        }
        energy = energy.max(((o.total_energy - o0.total_energy) / o0.total_energy).abs());
    }
    (angular, energy)
}

#[test]
fn held_wheels_keep_the_momentum_and_do_no_work() {
    // Wheels held at (0.5, 1.0, -0.7) N m s (comparable to the hub's own |J ω| ~ 3 N m s) on
    // a spacecraft tumbling from a non-principal spin: the angular momentum (the wheels'
    // included) and the total energy (the wheels' relative motion not in it: ω × h_w does no
    // work) are invariants, kept to the scheme's second order: the drifts fall about 4x from
    // 10 to 5 ms. Without the gyroscopic term the momentum would turn by ω × h_w (~0.5 N m);
    // with ω·h_w in the energy, that would change by ∫ dω·h_w.
    let wheels = [0.5, 1.0, -0.7];
    let (coarse, fine) = (
        held_wheels_drift(wheels, 0.01, 20.0),
        held_wheels_drift(wheels, 0.005, 20.0),
    );
    // Measured: 3.5e-7 and 8.7e-8 (angular momentum), 6.8e-7 and 1.7e-7 (energy). Bounds 3x.
    for (name, c, f, bound) in [
        ("angular momentum", coarse.0, fine.0, 1e-6),
        ("energy", coarse.1, fine.1, 2e-6),
    ] {
        let rate = (c / f).log2();
        println!("held wheels, {name}: drift {c:.2e} at 10 ms, {f:.2e} at 5 ms (order {rate:.2})");
        assert!(c < bound, "{name}: {c:e}");
        assert!((1.6..2.6).contains(&rate), "{name}: order {rate}");
    }
}

/// The frequency [rad/s] of `x(t)` sampled every `h` from the mean spacing of its zero
/// crossings (both directions; linear interpolation: a sine is straight at its zeros).
fn crossing_frequency(x: &[f64], h: f64) -> f64 {
    let crossings: Vec<f64> = x
        .windows(2)
        .enumerate()
        .filter(|(_, w)| (w[0] < 0.0) != (w[1] < 0.0))
        .map(|(k, w)| (k as f64 + w[0] / (w[0] - w[1])) * h)
        .collect();
    assert!(crossings.len() >= 5, "{} crossings", crossings.len());
    let n = crossings.len() - 1;
    std::f64::consts::PI * n as f64 / (crossings[n] - crossings[0])
}

#[test]
fn a_spinning_wheel_gives_the_gyroscopic_nutation_frequency() {
    // Stiff plates (the rigid-body limit), wheels h along a3 from the start, the hub spinning
    // at Ω about a3 with a small transverse rate ω1 = 1e-3 rad/s: ω1 oscillates at the closed
    // form's ω_n (module docs), over three periods at 10 ms steps. Three cases: the wheel
    // alone (ω_n = h/√(J1 J2)), a spin with the wheel along it, and a wheel against the
    // spin that outweighs it (both factors negative: stable again).
    let h = 0.01;
    for (spin, wheel) in [(0.0, 2.0), (1.0, 2.0), (1.0, -6.0)] {
        let (p, j) = stiff([1e-3, 0.0, spin], h);
        let expected = nutation_squared(&j, spin, wheel).sqrt();
        let mut sc = Spacecraft::try_new(&p).unwrap();
        sc.set_loads(ExternalLoads {
            wheel_momentum: [0.0, 0.0, wheel],
            ..Default::default()
        })
        .unwrap();
        let steps = (3.2 * 2.0 * std::f64::consts::PI / expected / h).round() as usize;
        let mut w1 = vec![sc.outputs().omega[0]];
        for _ in 0..steps {
            sc.do_step(h).unwrap();
            w1.push(sc.outputs().omega[0]);
        }
        let got = crossing_frequency(&w1, h);
        let e = (got - expected).abs() / expected;
        println!(
            "Ω = {spin}, h = {wheel}: nutation {got:.6} rad/s against the closed form's \
             {expected:.6} ({e:.1e})"
        );
        // The acceptance 1e-4; measured 1.0e-6, 2.9e-6, 1.4e-6 (the scheme's phase error).
        assert!(e < 1e-5, "{e:e}");
    }
}

#[test]
fn the_linear_model_with_wheels_has_the_rigid_body_s_nutation() {
    // The linear model of the stiff spacecraft about a steady spin Ω about a3 with the wheels'
    // steady momentum h along a3: torque_2 → omega_2 is s / (J2 (s² + ω_n²)) (module docs),
    // checked by the frequency response at both sides of ω_n (as the linear model's own test
    // does without wheels). The wheels' input enters only as ω_s × δh_w: wheel_momentum_1 is
    // torque_2 = −Ω δh_1 (B's and D's columns), and at rest it acts on nothing.
    for (spin, wheel) in [(0.0, 2.0), (1.0, 2.0), (1.0, -6.0)] {
        let (p, j) = stiff([0.0, 0.0, spin], 1e-3);
        let m = SpacecraftLinearModel::about_spin_with_wheels(&p, [0.0, 0.0, wheel]).unwrap();
        let nutation2 = nutation_squared(&j, spin, wheel);
        let torque_2 = SpacecraftLinearModel::input("torque_2").unwrap();
        // (Not at w = Ω: the attitude in the steady-spin frame has its poles at ±iΩ.)
        for w in [0.1, 0.7, 2.0] {
            let (re, im) = frequency_response(&m, torque_2, index(&m, "omega_2"), w);
            let rigid = w / (j[1] * (nutation2 - w * w)); // G(iw) = i w / (J2 (ω_n² − w²))
            let e = ((re * re + (im - rigid).powi(2)).sqrt() / rigid).abs();
            println!(
                "linear, Ω = {spin}, h = {wheel}: G(i {w}) off the rigid body's by {e:.1e} \
                 (ω_n = {:.5})",
                nutation2.sqrt()
            );
            // Measured at most 1.5e-6 (the stiff plates' compliance); the acceptance 1e-4.
            assert!(e < 1e-5, "w = {w}: {re} {im} vs {rigid}");
        }
        let wheel_1 = SpacecraftLinearModel::input("wheel_momentum_1").unwrap();
        let scale = m.b.column(torque_2).amax().max(m.d.column(torque_2).amax());
        for (matrix, name) in [(&m.b, "B"), (&m.d, "D")] {
            let off = (matrix.column(wheel_1) + matrix.column(torque_2) * spin).amax() / scale;
            println!(
                "linear, Ω = {spin}: {name}'s wheel_momentum_1 column + Ω torque_2's: {off:.1e}"
            );
            assert!(off < 1e-9, "{name}: {off:e}");
        }
    }
}
