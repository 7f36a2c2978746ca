//! Modal damping (`damping_ratio`, `damping_ratio_1..3`) against independent numbers:
//! - free decay at rest from an initial condition in one mode (the modes of the plate at rest
//!   from a dense eigensolver written here, not the subspace iteration that builds the
//!   damping), integrated by the trapezoidal rule (ρ∞ = 1: no numerical damping) at 100 steps
//!   a period: the logarithmic decrement of the mode's coordinate over five periods against
//!   2πζ/sqrt(1 − ζ²), for modes 1, 2, 3 and the highest damped exactly, every variant;
//! - per-mode ratios, and Rayleigh damping on top (ζ + α/(2ω) + βω/2);
//! - the linear model's poles at rest: real part −ζω (and, beyond the finite elements'
//!   exactly damped modes, −ζω²/ω_p, the stiffness-proportional part);
//! - at constant spin the Jacobi integral never rises, and what it loses is the work of the
//!   damping forces;
//! - the root loads by the clamp reactions still equal the inertial ones (the damping is
//!   internal).

use crate::common::{paper, quasi_static_of, released_in_three_axis_spin};
use flexplate::plate::integrator::jacobi_energy;
use flexplate::plate::linear_model::Parts;
use flexplate::plate::loads;
use flexplate::plate::modal_damping::EXACT_MODES;
use flexplate::plate::system::Combination;
use flexplate::{Discretization, HubMotion, Params, Plate};
use nalgebra::{DMatrix, DVector};
use std::f64::consts::PI;

/// The plate's modes at rest from its dense M and K: ω_k ascending and the M-orthonormal
/// shapes (columns), by the symmetric eigensolver of L⁻¹ K L⁻ᵀ (M = L Lᵀ).
fn modes_at_rest(plate: &Plate) -> (Vec<f64>, DMatrix<f64>) {
    let sys = plate.system();
    let rest = HubMotion::default();
    let m = sys.dense_operator(&rest, Combination::MASS);
    let k = sys.dense_operator(&rest, Combination::STIFFNESS);
    let l = m.cholesky().expect("M positive definite").l();
    let l_inv = l.clone().try_inverse().unwrap();
    let a = &l_inv * k * l_inv.transpose();
    let a = (&a + a.transpose()) * 0.5;
    let eig = a.symmetric_eigen();
    let mut order: Vec<usize> = (0..eig.eigenvalues.len()).collect();
    order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    let omega = order.iter().map(|&i| eig.eigenvalues[i].sqrt()).collect();
    let shapes = l_inv.transpose() * eig.eigenvectors.select_columns(&order);
    (omega, shapes)
}

fn params(disc: Discretization, zeta: f64) -> Params {
    let base = match disc {
        Discretization::AssumedModes => Params::assumed_modes(4, 3),
        _ => paper(8, 4, 1.0),
    };
    Params {
        discretization: disc,
        damping_ratio: zeta,
        spectral_radius: 1.0,
        max_internal_step: 1.0,
        ..base
    }
}

/// The logarithmic decrement per period of mode `k` of `plate` (shapes and frequencies
/// `modes`) in free decay at rest from q = A φ_k, q̇ = 0, over `periods` periods at 100 steps
/// a period: ln of the ratio of the first and the last peak of φ_kᵀ M q (each peak from a
/// parabola through the three samples about it), divided by the periods between them.
fn decrement(plate: &mut Plate, modes: &(Vec<f64>, DMatrix<f64>), k: usize, periods: usize) -> f64 {
    let (omega, shapes) = modes;
    let phi = shapes.column(k).into_owned();
    let amplitude = 1e-3 / phi.amax();
    let mut snap = plate.snapshot();
    let st = &mut snap.state;
    st.d = (&phi * amplitude).as_slice().to_vec();
    st.v = vec![0.0; st.d.len()];
    // M q̈ = −K q at q̇ = 0, q a mode: q̈ = −ω² q (no damping force at rest).
    st.a = st.d.iter().map(|q| -omega[k] * omega[k] * q).collect();
    st.a_alpha = st.a.clone();
    st.d_prev = st.d.clone();
    st.h_prev = 0.0;
    snap.factor = Default::default();
    plate.restore(&snap).unwrap();
    let sys = plate.system();
    let m = sys.dense_operator(&HubMotion::default(), Combination::MASS);
    let m_phi = m * &phi;
    let h = 2.0 * PI / omega[k] / 100.0;
    let mut x = vec![m_phi.dot(&DVector::from_column_slice(&plate.state().d))];
    for _ in 0..100 * periods + 50 {
        plate.do_step(h).unwrap();
        x.push(m_phi.dot(&DVector::from_column_slice(&plate.state().d)));
    }
    let peaks: Vec<(f64, f64)> = (1..x.len() - 1)
        .filter(|&i| x[i] > 0.0 && x[i] > x[i - 1] && x[i] >= x[i + 1])
        .map(|i| {
            let (a, b, c) = (x[i - 1], x[i], x[i + 1]);
            let curvature = a - 2.0 * b + c;
            let shift = 0.5 * (a - c) / curvature;
            (i as f64 + shift, b - 0.25 * (a - c) * shift)
        })
        .collect();
    // The start (a peak at t = 0: q̇ = 0) and the peak `periods` damped periods later.
    let last = peaks[periods - 1];
    assert!(
        (last.0 / (100.0 * periods as f64) - 1.0).abs() < 0.3,
        "peak {periods} at step {}",
        last.0
    );
    (x[0] / last.1).ln() / periods as f64
}

/// Periods to measure a decrement over: five, or fewer where the amplitude would fall below
/// e⁻⁵ of the start (at ζ = 0.6, Rayleigh's β on the assumed modes' highest mode, five periods
/// would leave 1e-10 of it, at the level of the other modes' round-off).
fn periods_for(zeta: f64) -> usize {
    ((5.0 / expected_decrement(zeta)).floor() as usize).clamp(1, 5)
}

/// 2πζ/sqrt(1 − ζ²): the decrement of a mode with the damping ratio ζ.
fn expected_decrement(zeta: f64) -> f64 {
    2.0 * PI * zeta / (1.0 - zeta * zeta).sqrt()
}

/// The highest mode the variant damps exactly (0-based): the finite elements' EXACT_MODES-th,
/// every mode of the modal variants.
fn highest_exact(disc: Discretization, n: usize) -> usize {
    match disc {
        Discretization::FiniteElements => EXACT_MODES.min(n) - 1,
        _ => n - 1,
    }
}

const VARIANTS: [Discretization; 3] = [
    Discretization::FiniteElements,
    Discretization::AssumedModes,
    Discretization::FeModes,
];

/// The trapezoidal rule's own relative error of a decrement at ωh = 2π/100: its step
/// multiplies by exp(2 artanh(λh/2)) = exp(λh + (λh)³/12 + …), which shortens the decay by
/// (ωh)²/4 a step and lengthens the period by (ωh)²/12, so the decrement per period is
/// 2πζ (1 − (ωh)²/6) to first order in ζ.
const TRAPEZOIDAL_DECREMENT_ERROR: f64 = -(2.0 * PI / 100.0) * (2.0 * PI / 100.0) / 6.0;

#[test]
fn free_decay_at_rest_has_the_decrement_of_the_damping_ratio_in_every_variant() {
    // Measured: the decrement is 2πζ/sqrt(1 − ζ²) (1 − 6.6e-4) in every case, the scheme's
    // own error (TRAPEZOIDAL_DECREMENT_ERROR) to 4.8e-7. Bounds: 2 % of 2πζ/sqrt(1 − ζ²), and
    // 2e-5 after the scheme's error.
    let mut worst: f64 = 0.0;
    for disc in VARIANTS {
        for zeta in [0.005, 0.02] {
            let mut plate = Plate::try_new(&params(disc, zeta)).unwrap();
            let modes = modes_at_rest(&plate);
            let n = modes.0.len();
            for k in [0, 1, 2, highest_exact(disc, n)] {
                let got = decrement(&mut plate, &modes, k, 5);
                let e = got / expected_decrement(zeta) - 1.0;
                println!(
                    "{disc:?} ζ = {zeta}: mode {} ({:.1} rad/s) decrement {got:.6} ({e:+.1e})",
                    k + 1,
                    modes.0[k]
                );
                worst = worst.max((e - TRAPEZOIDAL_DECREMENT_ERROR).abs());
                assert!(e.abs() < 0.02, "{disc:?} ζ = {zeta}, mode {}: {e:e}", k + 1);
                assert!(
                    (e - TRAPEZOIDAL_DECREMENT_ERROR).abs() < 2e-5,
                    "{disc:?} ζ = {zeta}, mode {}: {e:e}",
                    k + 1
                );
            }
        }
    }
    println!("worst residual after the trapezoidal rule's error {worst:.1e}");
}

#[test]
fn per_mode_ratios_are_honoured_and_rayleigh_damping_adds_to_them() {
    let (alpha, beta) = (0.1, 2e-5);
    for disc in VARIANTS {
        for rayleigh in [false, true] {
            let p = Params {
                damping_ratio_1: 0.02,
                damping_ratio_2: 0.01,
                damping_ratio_3: 0.03,
                rayleigh_alpha: if rayleigh { alpha } else { 0.0 },
                rayleigh_beta: if rayleigh { beta } else { 0.0 },
                ..params(disc, 0.005)
            };
            let mut plate = Plate::try_new(&p).unwrap();
            let modes = modes_at_rest(&plate);
            let n = modes.0.len();
            let last = highest_exact(disc, n).min(30);
            for (k, own) in [(0, 0.02), (1, 0.01), (2, 0.03), (last, 0.005)] {
                let omega = modes.0[k];
                let zeta = own
                    + if rayleigh {
                        alpha / (2.0 * omega) + beta * omega / 2.0
                    } else {
                        0.0
                    };
                let got = decrement(&mut plate, &modes, k, periods_for(zeta));
                let e = got / expected_decrement(zeta) - 1.0;
                println!(
                    "{disc:?} rayleigh {rayleigh}: mode {} ζ {zeta:.5}: decrement {got:.6} ({e:+.1e})",
                    k + 1
                );
                assert!(e.abs() < 0.02, "{disc:?}, mode {}: {e:e}", k + 1);
            }
        }
    }
}

/// The poles of the plate's linear model at rest: its A, balanced by the diagonal similarity
/// that scales each q_i by sqrt(K_ii/M_ii) (the same eigenvalues; without it the in-plane
/// stiffness, 1e10 s⁻², would leave the eigensolver an error of 1e-6 s⁻¹ on every pole).
fn poles_at_rest(plate: &Plate) -> Vec<(f64, f64)> {
    let lm = Parts::of(plate).linearize([0.0; 3], [0.0; 3]).unwrap();
    let sys = plate.system();
    let n = sys.n();
    let rest = HubMotion::default();
    let (m, k) = (
        sys.dense_operator(&rest, Combination::MASS),
        sys.dense_operator(&rest, Combination::STIFFNESS),
    );
    let scale: Vec<f64> = (0..2 * n)
        .map(|i| {
            if i < n {
                (k[(i, i)] / m[(i, i)]).sqrt().max(1.0)
            } else {
                1.0
            }
        })
        .collect();
    let a = DMatrix::from_fn(2 * n, 2 * n, |i, j| scale[i] * lm.a[(i, j)] / scale[j]);
    let faer_a = faer::Mat::<f64>::from_fn(2 * n, 2 * n, |i, j| a[(i, j)]);
    faer_a
        .eigenvalues()
        .unwrap()
        .iter()
        .map(|z| (z.re, z.im))
        .collect()
}

/// The pole nearest to the frequency ω on the upper half plane.
fn pole_at(poles: &[(f64, f64)], omega: f64) -> (f64, f64) {
    *poles
        .iter()
        .filter(|z| z.1 > 0.0)
        .min_by(|a, b| (a.1 - omega).abs().total_cmp(&(b.1 - omega).abs()))
        .unwrap()
}

#[test]
fn the_linear_model_poles_at_rest_have_the_real_part_minus_zeta_omega() {
    // The poles of a classically damped mode are −ζω ± iω sqrt(1 − ζ²). Measured: at most
    // 2e-8 relative over the modes checked.
    let ratios = |p: Params| Params {
        damping_ratio_1: 0.03,
        damping_ratio_3: 0.01,
        ..p
    };
    let mut worst: f64 = 0.0;
    for disc in VARIANTS {
        let p = match disc {
            Discretization::FiniteElements => ratios(Params {
                n_elements_length: 6,
                n_elements_width: 2,
                ..params(disc, 0.02)
            }),
            _ => ratios(params(disc, 0.02)),
        };
        let plate = Plate::try_new(&p).unwrap();
        let (omega, _) = modes_at_rest(&plate);
        let poles = poles_at_rest(&plate);
        let n = omega.len();
        let exact = highest_exact(disc, n);
        let zeta_of = |k: usize| -> f64 {
            match k {
                0 => 0.03,
                2 => 0.01,
                _ => 0.02,
            }
        };
        let mut modes: Vec<usize> = (0..8.min(n)).collect();
        modes.push(exact);
        for k in modes {
            let pole = pole_at(&poles, omega[k] * (1.0 - zeta_of(k).powi(2)).sqrt());
            let expected = -zeta_of(k) * omega[k];
            let e = (pole.0 / expected - 1.0).abs();
            worst = worst.max(e);
            assert!(
                e < 1e-6,
                "{disc:?} mode {}: Re s = {} against −ζω = {expected} ({e:e})",
                k + 1,
                pole.0
            );
        }
        if disc == Discretization::FiniteElements {
            // Beyond the exact modes the stiffness-proportional part: ζ ω_k / ω_p.
            let omega_p = omega[exact];
            for (k, &w) in omega.iter().enumerate().skip(exact + 1).take(5) {
                let zeta = 0.02 * w / omega_p;
                let pole = pole_at(&poles, w * (1.0 - zeta * zeta).sqrt());
                let e = (pole.0 / (-zeta * w) - 1.0).abs();
                println!(
                    "FE mode {} ({w:.0} rad/s): ζ = {zeta:.4} = ζ ω/ω_p, Re s off by {e:.1e}",
                    k + 1
                );
                worst = worst.max(e);
                assert!(e < 1e-6, "mode {}: {e:e}", k + 1);
            }
        }
    }
    println!("linear model poles against −ζω: worst {worst:.1e}");
}

#[test]
fn the_jacobi_integral_never_rises_at_constant_spin_and_falls_by_the_damping_work() {
    // At a constant hub motion the trapezoidal rule changes the Jacobi integral by exactly
    // −h v̄ᵀ C v̄ a step (v̄ the step's mean velocity, C the constant damping: the gyroscopic
    // part is skew and does no work), so it must never rise and the fall must be the damping
    // work summed from the plate's velocities. Measured: the balance to 1e-10 of the fall.
    for disc in VARIANTS {
        let p = Params {
            damping_ratio: 0.01,
            damping_ratio_2: 0.03,
            max_internal_step: 0.002,
            ..params(disc, 0.0)
        };
        let (mut plate, e0) = released_in_three_axis_spin(&p);
        // The oscillation's energy: E0 above the rotating equilibrium's E = −½ fᵀ q_s.
        let hub = plate.state().hub;
        let q_s = quasi_static_of(&plate, &hub);
        let mut f = vec![0.0; q_s.len()];
        plate.system().load_into(&hub, &mut f);
        let oscillation = e0 + 0.5 * f.iter().zip(&q_s).map(|(a, b)| a * b).sum::<f64>();
        let h = 0.002;
        let (mut previous, mut work, mut rise) = (e0, 0.0, 0.0f64);
        for _ in 0..1000 {
            let before = plate.state().v.clone();
            plate.do_step(h).unwrap();
            let mid: Vec<f64> = before
                .iter()
                .zip(&plate.state().v)
                .map(|(a, b)| 0.5 * (a + b))
                .collect();
            work += h * plate.system().damping_form(&mid);
            let e = jacobi_energy(plate.system(), plate.state());
            rise = rise.max(e - previous);
            previous = e;
        }
        let fall = e0 - previous;
        let balance = (fall - work).abs() / fall;
        println!(
            "{disc:?}: Jacobi integral fell {:.3} of the oscillation's {oscillation:.3e} J, \
             largest rise {rise:.1e} J, balance with the damping work {balance:.1e}",
            fall / oscillation
        );
        assert!(fall > 0.1 * oscillation, "the damping dissipates: {fall:e}");
        assert!(
            rise <= 1e-12 * oscillation,
            "{disc:?}: the energy rose by {rise:e} J"
        );
        assert!(balance < 1e-8, "{disc:?}: {balance:e}");
    }
}

#[test]
fn root_loads_by_the_clamp_reactions_equal_the_inertial_ones_with_modal_damping() {
    // The modal damping is internal (no net force on the plate), so the hub's load is the
    // inertial integral; the clamp reactions carry the damping's clamped rows (derived in
    // modal_damping.rs) and must agree to the solve's residual, as undamped
    // (tests/plate/verification.rs: 1e-5 of the force, 1e-3 of the elastic moment).
    let p = Params {
        hub_radius: 0.2,
        damping_ratio: 0.02,
        damping_ratio_1: 0.05,
        ..paper(8, 4, 0.005)
    };
    let spin_up = |axis: usize| {
        move |t: f64| {
            let s = HubMotion::paper_spin_up(t, 3.0, 4.0);
            // The a2 spin with the hub oscillating along a3 (bending), the a3 spin alone
            // (in plane; with a3 motion the moment about a1 differs at first order, the
            // model's own property).
            let heave = if axis == 1 {
                2.0 * (3.0 * t).sin()
            } else {
                0.0
            };
            let mut h = HubMotion {
                accel: [0.0, 0.0, heave],
                ..Default::default()
            };
            h.omega[axis] = s.omega[1];
            h.domega[axis] = s.domega[1];
            h
        }
    };
    for axis in [1, 2] {
        let hub = spin_up(axis);
        let mut plate = Plate::try_new(&p).unwrap();
        plate.start_at(0.0, hub(0.0)).unwrap();
        let (mut force, mut elastic, mut damping) = (0.0f64, 0.0f64, 0.0f64);
        let mut moment = [0.0f64; 3];
        for k in 0..400 {
            plate.set_hub(hub(k as f64 * 0.01)).unwrap();
            plate.do_step(0.01).unwrap();
            let (sys, st) = (plate.system(), plate.state());
            let inertial = loads::inertial(sys, st);
            let (f, m) = loads::clamp_reactions(sys, st).unwrap();
            let modal = sys.low_rank_damping().unwrap().clamp_reaction(&st.v);
            for i in 0..3 {
                let scale = inertial.force[i].abs().max(1.0);
                force = force.max((f[i] - inertial.force[i]).abs() / scale);
                damping = damping.max(modal[i].abs() / scale);
                moment[i] = moment[i].max((m[i] - inertial.moment[i]).abs());
                elastic = elastic.max(inertial.moment_elastic()[i].abs());
            }
        }
        println!(
            "spin about a{}: force mismatch {force:.1e} (the damping's own reaction {damping:.1e}), \
             moment mismatch {moment:?} N·m of elastic moments up to {elastic:.2e} N·m",
            axis + 1
        );
        assert!(force < 1e-5, "{force:e}");
        // The a3 spin moves the in-plane modes, which only β_ζ K damps (above the exact ones).
        assert!(
            axis == 2 || damping > 1e3 * force,
            "the check sees the damping: {damping:e}"
        );
        let worst = moment.iter().fold(0.0f64, |m, v| m.max(*v));
        assert!(worst < 1e-3 * elastic, "{moment:?} against {elastic:e}");
    }
}
