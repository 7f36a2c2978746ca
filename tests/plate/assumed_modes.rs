//! Assumed modes (Yoo & Chung style beam functions) against the finite elements: the paper's
//! spin-up about a2, and the studies behind the module's default counts.
//!
//! The `am_study_*` tests are ignored: they print tables (run them with
//! `cargo test --release --test assumed_modes -- --ignored --nocapture`).

use flexplate::plate::assumed_modes::{self, AssumedModes};
use flexplate::plate::basis::{Basis, ShapeValues};
use flexplate::plate::integrator::{GeneralizedAlpha, Scheme, State};
use flexplate::plate::system::System;
use flexplate::{HubMotion, Params, Plate, plate::modal};

const T_SPIN: f64 = 5.0;
const T_END: f64 = 10.0;
const H: f64 = 0.01;

fn spin_hub(t: f64, omega: f64) -> HubMotion {
    HubMotion::paper_spin_up(t, T_SPIN, omega)
}

/// tip_u3 after each communication step of 0.01 s over 10 s of the spin-up to `omega`
/// (hub motion of the start of each step, held over it).
fn tip_history(p: &Params, omega: f64) -> Vec<f64> {
    let mut plate = Plate::try_new(p).expect("valid parameters");
    let steps = (T_END / H).round() as usize;
    (0..steps)
        .map(|k| {
            plate.set_hub(spin_hub(k as f64 * H, omega)).unwrap();
            plate.do_step(H).unwrap();
            plate.outputs().tip_u3
        })
        .collect()
}

/// The same run on a hand-made assumed-modes basis (other axial counts), same integrator.
fn tip_history_of(p: &Params, basis: &AssumedModes, omega: f64) -> Vec<f64> {
    let disc = assumed_modes::discretize(p, basis);
    let tip = disc.tip_rows[0].clone();
    let sys = System::new(disc, p.dynamic_stiffening, (0.0, 0.0));
    let mut solver = GeneralizedAlpha::new(&sys, Scheme::new(p.spectral_radius)).unwrap();
    let mut st = State::at_rest(sys.n(), 0.0, HubMotion::default());
    let steps = (T_END / H).round() as usize;
    let substeps = (H / p.max_internal_step).ceil() as usize;
    let dt = H / substeps as f64;
    (0..steps)
        .map(|k| {
            let hub = spin_hub(k as f64 * H, omega);
            st.hub = hub;
            solver.consistent_acceleration(&sys, &mut st).unwrap();
            for _ in 0..substeps {
                solver.step(&sys, &mut st, dt, &hub).unwrap();
            }
            tip.iter().zip(&st.d).map(|(a, b)| a * b).sum()
        })
        .collect()
}

/// max_t |a - b| / max_t |b|.
fn max_relative_difference(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let diff = a
        .iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    diff / scale
}

fn max_abs(a: &[f64]) -> f64 {
    a.iter().fold(0.0f64, |m, v| m.max(v.abs()))
}

#[test]
fn spin_up_tip_deflection_agrees_with_the_finite_elements() {
    // Paper (Figs. 5-6): its assumed modes differ from its FE result by up to 10 % at
    // Ω = 10 rad/s and 24.57 % at Ω = 20 rad/s. Measured here (default 4 × 3 assumed modes
    // vs the default 8 × 4 FE mesh, max_t |u_AM - u_FE| / max_t |u_FE|): 2.48 % at Ω = 10 and
    // 2.39 % at Ω = 20 (peak tip deflection FE 0.0282 m / 0.0522 m, AM 0.0276 m / 0.0511 m;
    // the 16 × 8 FE mesh moves the FE peaks by 0.03 % / 0.08 %). The difference does not grow
    // with Ω: the beam-function width shapes miss the root's anticlastic restraint at rest,
    // and the spin adds no further error.
    //
    // Bound: the spin-up is slow (T = 5 s against a 0.5 s first period), so the tip follows
    // the quasi-static deflection X3 dω2 / k1 with k1 = the first modal stiffness, and the
    // difference is that of the first-mode stiffness: the 4 × 3 beam functions are 1.16 %
    // stiff in frequency at rest (12.716 vs 12.570 rad/s), 2.3 % in stiffness. 5 % is twice
    // that budget, leaving room for what the spin adds (the centrifugal stiffening seen
    // through other shapes); a model error (a wrong sign or factor in one Kd or M_ij term)
    // moves the result by tens of percent, as the paper's own 24.57 % does.
    for (omega, bound) in [(10.0, 0.05), (20.0, 0.05)] {
        let fe = tip_history(&Params::default(), omega);
        let am = tip_history(&Params::assumed_modes(4, 3), omega);
        let diff = max_relative_difference(&am, &fe);
        println!(
            "Ω = {omega}: max |u_AM - u_FE| / max |u_FE| = {:.2} % (peaks FE {:.4e}, AM {:.4e})",
            100.0 * diff,
            max_abs(&fe),
            max_abs(&am)
        );
        // The tip lags (u3 > 0) during the spin-up in both.
        assert!(fe[250] > 0.0 && am[250] > 0.0);
        assert!(diff < bound, "Ω = {omega}: {diff}");
        // Near the measurement (2.47 % and 2.40 %): 2.9 %, a 1.2× margin.
        assert!(diff < 0.029, "Ω = {omega}: measured {diff}");
    }
}

#[test]
fn spin_about_a2_follows_the_first_order_beam_relation() {
    // The finite elements' check of tests/plate/verification.rs on the assumed modes: ν = 0, spin
    // about a2 without the Coriolis coupling, first-order theory gives λ² = λ_flap(γ)² - γ²
    // (λ_flap: the rotating-beam table of docs/VERIFICATION.md), λ = ω sqrt(ρL⁴/D),
    // γ = Ω sqrt(ρL⁴/D). The traditional model (no Kd) instead gives λ² = λ₀² - γ² exactly
    // (src/modes.rs), so a wrong Kd shows here alone.
    let p = Params {
        poisson_ratio: 0.0,
        ..Params::assumed_modes(4, 3)
    };
    let d = p.youngs_modulus * p.thickness.powi(3) / 12.0;
    let unit = (d / (p.areal_density * p.length.powi(4))).sqrt();
    let plate = Plate::try_new(&p).unwrap();
    let mut worst = 0.0f64;
    for (gamma, lambda_flap) in flexplate::reference::ROTATING_BEAM.iter().take(6) {
        let omega = [0.0, gamma * unit, 0.0];
        let lambda = modal::frequencies(plate.system(), omega, false, 1).unwrap()[0] / unit;
        let expected = (lambda_flap * lambda_flap - gamma * gamma).sqrt();
        let error = (lambda / expected - 1.0).abs();
        println!("γ = {gamma}: λ = {lambda:.5}, sqrt(λ_flap² - γ²) = {expected:.5} ({error:.1e})");
        worst = worst.max(error);
    }
    // The rotating-beam bound 0.1 % (the FE test's bound), and near the measurement: 4.3e-6 at
    // γ = 0 rising to 2.2e-4 at γ = 5 (the 4 × 3 basis's truncation, as about a3: src/modes.rs),
    // bound 4e-4 (1.8× margin).
    assert!(worst < 1e-3, "rotating-beam bound 0.1 %: {worst}");
    assert!(worst < 4e-4, "measured: {worst}");
}

#[test]
fn centrifugal_stretch_matches_the_bar_solution() {
    // ν = 0: s = s(x) is an axial bar, β1 s'' + ρΩ² s = -ρΩ² x, s(0) = 0, s'(L) = 0, so
    // s(L) = -L + tan(kL)/k with k = Ω sqrt(ρ/β1). Static: k(Ω) q = f(Ω) at constant spin.
    let p = Params {
        poisson_ratio: 0.0,
        ..Params::assumed_modes(4, 3)
    };
    let omega = 20.0;
    let plate = Plate::try_new(&p).unwrap();
    let sys = plate.system();
    let hub = HubMotion::spin(1, omega);
    let n = sys.n();
    let mut kq = vec![0.0; sys.pattern().nnz()];
    sys.assemble_into(
        &hub,
        flexplate::plate::system::Combination::STIFFNESS,
        &mut kq,
    );
    let k = sys.pattern().to_dense(&kq);
    let mut f = vec![0.0; n];
    sys.load_into(&hub, &mut f);
    let q = k.lu().solve(&nalgebra::DVector::from_vec(f)).unwrap();
    let basis = AssumedModes::new(&p);
    let mut s = ShapeValues::zeros(basis.len());
    basis.eval(p.free_edge_x(), 0.0, &mut s);
    let tip: f64 = s.n1.iter().zip(q.iter()).map(|(a, b)| a * b).sum();
    let beta1 = p.youngs_modulus * p.thickness;
    let kk = omega * (p.areal_density / beta1).sqrt();
    let exact = -p.length + (kk * p.length).tan() / kk;
    // Measured: 3.1e-4 with the 4 axial functions (1.4e-2 with 1, 2.3e-3 with 2: the series
    // error falls like N⁻³); 1e-3 is what that rate allows 4 terms.
    assert!((tip / exact - 1.0).abs() < 1e-3, "{tip} vs {exact}");
    // No load on u3 at constant spin about a2.
    assert!((0..basis.n_length() * basis.n_width()).all(|a| q[a].abs() < 1e-12));
}

#[test]
#[ignore = "study"]
fn am_study_counts() {
    let fe = Plate::try_new(&Params::default()).unwrap();
    let w = modal::frequencies(fe.system(), [0.0; 3], false, 4).unwrap();
    println!("FE 8x4 at rest: {w:.4?}");
    for (nl, nw) in [
        (1, 1),
        (2, 2),
        (3, 3),
        (4, 3),
        (4, 4),
        (5, 3),
        (6, 3),
        (6, 6),
    ] {
        let pl = Plate::try_new(&Params::assumed_modes(nl, nw)).unwrap();
        let w = modal::frequencies(pl.system(), [0.0; 3], false, 4).unwrap();
        println!(
            "AM {nl}x{nw} at rest: {w:.4?} (first {:+.3} % vs 12.57)",
            100.0 * (w[0] / 12.57 - 1.0)
        );
    }
    // Rotating beam about a3, ν = 0.
    let table = flexplate::reference::ROTATING_BEAM;
    for (nl, nw) in [(3, 1), (4, 1), (4, 3), (5, 3), (6, 3)] {
        let p = Params {
            poisson_ratio: 0.0,
            ..Params::assumed_modes(nl, nw)
        };
        let scale = (p.areal_density * p.length.powi(4) / p.bending_stiffness()).sqrt();
        let pl = Plate::try_new(&p).unwrap();
        let errs: Vec<String> = table
            .iter()
            .map(|&(g, l)| {
                let w = modal::frequencies(pl.system(), [0.0, 0.0, g / scale], false, 1).unwrap();
                format!(
                    "{:.4} ({:+.3} %)",
                    w[0] * scale,
                    100.0 * (w[0] * scale / l - 1.0)
                )
            })
            .collect();
        println!("rotating beam AM {nl}x{nw}: {}", errs.join(", "));
    }
}

#[test]
#[ignore = "study"]
fn am_study_spin_up() {
    for omega in [10.0, 20.0] {
        let fe = tip_history(&Params::default(), omega);
        let fe_fine = tip_history(
            &Params {
                n_elements_length: 16,
                n_elements_width: 8,
                ..Default::default()
            },
            omega,
        );
        println!(
            "Ω = {omega}: FE 8x4 peak {:.5e}, FE 16x8 differs by {:.3} %",
            max_abs(&fe),
            100.0 * max_relative_difference(&fe_fine, &fe)
        );
        for (nl, nw) in [(1, 1), (3, 3), (4, 3), (4, 4), (6, 3), (6, 6)] {
            let am = tip_history(&Params::assumed_modes(nl, nw), omega);
            println!(
                "  AM {nl}x{nw}: peak {:.5e}, vs FE 8x4 {:.3} %, vs FE 16x8 {:.3} %",
                max_abs(&am),
                100.0 * max_relative_difference(&am, &fe),
                100.0 * max_relative_difference(&am, &fe_fine)
            );
        }
        // Axial functions: the in-plane response through Coriolis and dω2 coupling.
        let p = Params::assumed_modes(4, 3);
        let reference = tip_history_of(&p, &AssumedModes::with_axial(&p, 8), omega);
        for n_axial in [1, 2, 4, 6] {
            let h = tip_history_of(&p, &AssumedModes::with_axial(&p, n_axial), omega);
            println!(
                "  AM 4x3 with {n_axial} axial functions: vs 8 axial {:.2e} (relative)",
                max_relative_difference(&h, &reference)
            );
        }
        let plate_run = tip_history(&p, omega);
        println!(
            "  AM 4x3 via Plate vs hand loop: {:.2e}",
            max_relative_difference(
                &plate_run,
                &tip_history_of(&p, &AssumedModes::new(&p), omega)
            )
        );
    }
}

#[test]
#[ignore = "study"]
fn am_study_axial_stretch() {
    // ν = 0 bar: tip stretch against the exact solution for 1..8 axial functions.
    let omega = 20.0;
    for n_axial in 1..=8 {
        let p = Params {
            poisson_ratio: 0.0,
            ..Params::assumed_modes(4, 3)
        };
        let basis = AssumedModes::with_axial(&p, n_axial);
        let disc = assumed_modes::discretize(&p, &basis);
        let sys = System::new(disc, true, (0.0, 0.0));
        let hub = HubMotion::spin(1, omega);
        let mut kq = vec![0.0; sys.pattern().nnz()];
        sys.assemble_into(
            &hub,
            flexplate::plate::system::Combination::STIFFNESS,
            &mut kq,
        );
        let k = sys.pattern().to_dense(&kq);
        let mut f = vec![0.0; sys.n()];
        sys.load_into(&hub, &mut f);
        let q = k.lu().solve(&nalgebra::DVector::from_vec(f)).unwrap();
        let mut s = ShapeValues::zeros(basis.len());
        basis.eval(p.free_edge_x(), 0.0, &mut s);
        let tip: f64 = s.n1.iter().zip(q.iter()).map(|(a, b)| a * b).sum();
        basis.eval(p.hub_radius, 0.0, &mut s);
        let strain: f64 = s.n1x.iter().zip(q.iter()).map(|(a, b)| a * b).sum();
        let beta1 = p.youngs_modulus * p.thickness;
        let kk = omega * (p.areal_density / beta1).sqrt();
        let exact = -p.length + (kk * p.length).tan() / kk;
        let exact_strain = -1.0 + 1.0 / (kk * p.length).cos();
        println!(
            "{n_axial} axial: tip stretch {tip:.6e} ({:+.3e} rel), root strain {:+.2e} rel",
            tip / exact - 1.0,
            strain / exact_strain - 1.0
        );
    }
}
