//! Physics verification of the finite-element core, each test against an independent number:
//! closed forms, published tables (the rotating cantilever beam), limit cases, conservation laws
//! and measured convergence rates.
#![allow(clippy::needless_range_loop, clippy::type_complexity)]

use crate::common;

use common::*;
use flexplate::plate::basis::Material;
use flexplate::plate::fem::mesh::Mesh;
use flexplate::plate::hub::HubMotion;
use flexplate::plate::integrator::{jacobi_energy, kinetic_energy};
use flexplate::plate::system::Combination;
use flexplate::plate::{loads, modal};
use flexplate::{Error, Params, Plate};

use flexplate::reference::{CANTILEVER_BETA1, PAPER_PLATE_LAMBDA as PAPER_LAMBDA, ROTATING_BEAM};

fn first_frequencies(p: &Params, omega: [f64; 3], count: usize) -> Vec<f64> {
    let plate = Plate::try_new(p).unwrap();
    modal::frequencies(plate.system(), omega, false, count).unwrap()
}

#[test]
fn paper_plate_first_frequency_on_the_default_mesh() {
    let p = Params::default();
    // λ = ω L² sqrt(ρ/D) ⇒ ω = λ sqrt(D/(ρ L⁴)).
    let expected = PAPER_LAMBDA * beam_unit(&p);
    let f = first_frequencies(&p, [0.0; 3], 1)[0];
    println!(
        "f1 = {f:.6} rad/s, λ-reference {expected:.6} ({:.2e})",
        rel(f, expected)
    );
    // The acceptance 0.2 % (docs/VERIFICATION.md); measured 1.35e-4 (8×4, ACM), bound 5e-4.
    assert!(
        rel(f, expected) < 0.002,
        "acceptance: f1 = {f}, expected {expected}"
    );
    assert!(rel(f, 12.57) < 0.002, "acceptance: {f}");
    assert!(rel(f, expected) < 5e-4, "f1 = {f}, expected {expected}");
}

#[test]
fn mesh_convergence_of_the_first_four_frequencies() {
    let ladder = [(4, 2), (8, 4), (16, 8)];
    let f: Vec<Vec<f64>> = ladder
        .iter()
        .map(|&(nx, ny)| first_frequencies(&paper(nx, ny, 0.01), [0.0; 3], 4))
        .collect();
    for (mesh, fs) in ladder.iter().zip(&f) {
        println!("{}x{}: {:?}", mesh.0, mesh.1, fs);
    }
    let reference = PAPER_LAMBDA * beam_unit(&Params::default());
    // ACM reaches the first frequency within 0.02 % from a 4×2 mesh up (docs/VERIFICATION.md).
    for fs in &f {
        assert!(rel(fs[0], reference) < 2e-4, "f1 = {}", fs[0]);
    }
    // Each refinement shrinks the change of every one of the first four frequencies.
    for m in 0..4 {
        let d1 = (f[1][m] - f[0][m]).abs();
        let d2 = (f[2][m] - f[1][m]).abs();
        assert!(d2 < d1, "mode {m}: changes {d1} then {d2}");
    }
}

fn beam_params(nx: i32, ny: i32) -> Params {
    Params {
        poisson_ratio: 0.0,
        ..paper(nx, ny, 0.01)
    }
}

#[test]
fn beam_limit_non_rotating_cantilever() {
    let p = beam_params(16, 4);
    let expected = CANTILEVER_BETA1.powi(2) * beam_unit(&p);
    let f = first_frequencies(&p, [0.0; 3], 1)[0];
    assert!(rel(f, expected) < 2e-4, "{f} vs {expected}");
}

#[test]
fn beam_limit_rotating_about_a3_follows_the_rotating_beam_table() {
    let p = beam_params(16, 4);
    let unit = beam_unit(&p);
    for (gamma, lambda) in ROTATING_BEAM {
        let f = first_frequencies(&p, [0.0, 0.0, gamma * unit], 1)[0];
        let got = f / unit;
        println!("γ = {gamma}: λ = {got:.5} (table {lambda})");
        assert!(
            rel(got, lambda) < 1e-3,
            "γ = {gamma}: λ = {got}, table {lambda}"
        );
    }
}

#[test]
fn spin_about_a2_present_model_stiffens_traditional_model_diverges() {
    let p = beam_params(16, 4);
    let unit = beam_unit(&p);
    let lambda0 = ROTATING_BEAM[0].1;
    let trad = Params {
        dynamic_stiffening: false,
        ..p.clone()
    };
    for (gamma, lambda_flap) in ROTATING_BEAM.iter().take(6) {
        let omega = [0.0, gamma * unit, 0.0];
        // First-order theory without Coriolis: λ² = λ_flap(γ)² - γ².
        let present = first_frequencies(&p, omega, 1)[0] / unit;
        let expected = (lambda_flap * lambda_flap - gamma * gamma).sqrt();
        assert!(
            rel(present, expected) < 1e-3,
            "γ = {gamma}: {present} vs {expected}"
        );
        // Traditional: λ² = λ0² - γ², negative (divergence) beyond γ = λ0.
        let traditional = first_frequencies(&trad, omega, 1)[0] / unit;
        let l2 = lambda0 * lambda0 - gamma * gamma;
        let expected = if l2 >= 0.0 { l2.sqrt() } else { -(-l2).sqrt() };
        assert!(
            (traditional - expected).abs() < 1e-3 * lambda0,
            "γ = {gamma}: {traditional} vs {expected}"
        );
    }
    // Past the first natural frequency the traditional model has a divergent mode, reported
    // as a negative growth rate, and the present model stays real and rises slowly.
    let omega = [0.0, 5.0 * unit, 0.0];
    assert!(first_frequencies(&trad, omega, 1)[0] < 0.0);
    let rising: Vec<f64> = [0.0, 2.0, 4.0, 6.0]
        .iter()
        .map(|g| first_frequencies(&p, [0.0, g * unit, 0.0], 1)[0])
        .collect();
    assert!(rising.windows(2).all(|w| w[1] > w[0]), "{rising:?}");
}

#[test]
fn dynamic_stiffness_matrices_equal_the_literal_h_integrals() {
    // The paper's Kd1 = ∫ρ H1, Kd1X = ∫ρ x H1, Kd1Y = ∫ρ y H1 with H1 = ∫_R^x N3,ξᵀ N3,ξ dξ
    // (across element boundaries), and Kd2.. with H2 = ∫_0^y N3,ηᵀ N3,η dη (signed, from the
    // centreline), evaluated literally by nested quadrature on a 2 × 2 mesh with a hub radius.
    let p = Params {
        hub_radius: 0.3,
        ..paper(2, 2, 0.01)
    };
    let plate = Plate::try_new(&p).unwrap();
    let disc = &plate.system().disc;
    let field = common::field::Field::of(&p, (0, 0));
    let n = field.n;
    let rho = p.areal_density;
    let mut literal = vec![nalgebra::DMatrix::<f64>::zeros(n, n); 6];
    for (x, y, wa) in field.area_points() {
        let mut h1 = nalgebra::DMatrix::<f64>::zeros(n, n);
        for (xi, w) in field.along_from_root(x) {
            let g = nalgebra::DVector::from_vec(field.rows(xi, y).n3x);
            h1 += w * &g * g.transpose();
        }
        let mut h2 = nalgebra::DMatrix::<f64>::zeros(n, n);
        for (eta, w) in field.across_from_centreline(y) {
            let g = nalgebra::DVector::from_vec(field.rows(x, eta).n3y);
            h2 += w * &g * g.transpose();
        }
        let w = wa * rho;
        literal[0] += w * &h1;
        literal[1] += w * x * &h1;
        literal[2] += w * y * &h1;
        literal[3] += w * &h2;
        literal[4] += w * x * &h2;
        literal[5] += w * y * &h2;
    }
    for l in 0..6 {
        let assembled = disc.pattern.to_dense(&disc.kd[l]);
        let err = (&assembled - &literal[l]).amax() / literal[l].amax();
        assert!(
            err < 1e-10,
            "{}: relative difference {err}",
            flexplate::plate::basis::KD_NAMES[l]
        );
    }
    // The weights themselves at a sample point (the weight table of docs/DERIVATION.md).
    let mat = Material::from_params(&p);
    let w = flexplate::plate::basis::kd_weights(&mat, 0.8, -0.1);
    let (xt, c) = (1.3, 0.25);
    let expected = [
        rho * (xt - 0.8),
        rho * (xt * xt - 0.64) / 2.0,
        rho * -0.1 * (xt - 0.8),
        -rho * (c - 0.1),
        -rho * 0.8 * (c - 0.1),
        rho * (c * c - 0.01) / 2.0,
    ];
    for (a, b) in w.iter().zip(expected) {
        assert!((a - b).abs() < 1e-14);
    }
}

#[test]
fn assembled_mass_and_first_moment_are_the_plate_s() {
    // ∫ρ u_i dA and ∫ρ x u_i dA for a rigid translation u_i = 1, by the elements' quadrature:
    // the free nodes' share (Z_i · T, X_i · T) plus the clamped nodes' share (the clamp
    // projection) is the plate mass ρLW and first moment ρW((R+L)² - R²)/2, which the
    // rigid-plate part of the root loads takes in closed form from `RigidBody` (compared here
    // with the quadrature: `RigidBody::of_plate` is not its own reference).
    let p = Params {
        hub_radius: 0.2,
        ..Params::default()
    };
    let plate = Plate::try_new(&p).unwrap();
    let disc = &plate.system().disc;
    let (rho, w, r, xt) = (p.areal_density, p.width, p.hub_radius, p.free_edge_x());
    let total = rho * p.length * w;
    let first_moment = rho * w * (xt * xt - r * r) / 2.0;
    let cp = disc.clamp.as_ref().unwrap();
    let mesh = Mesh::new(&p);
    for component in 0..3 {
        let mut t = vec![0.0; mesh.n_free()];
        for i in 1..=mesh.nx {
            for j in 0..=mesh.ny {
                t[mesh.free_dof(i, j, component).unwrap()] = 1.0;
            }
        }
        let dot = flexplate::linalg::dot;
        let mass = dot(&disc.z[component], &t) + cp.z[component][component];
        let moment = dot(&disc.x[component], &t) + cp.x[component][component];
        // Measured: round-off (1e-15); bound 1e-12.
        assert!(
            rel(mass, total) < 1e-12 && rel(mass, disc.rigid.mass) < 1e-12,
            "component {component}: {mass} vs {total}, rigid {}",
            disc.rigid.mass
        );
        assert!(
            rel(moment, first_moment) < 1e-12 && rel(moment, disc.rigid.first_moment[0]) < 1e-12,
            "component {component}: {moment} vs {first_moment}, rigid {:?}",
            disc.rigid.first_moment
        );
    }
}

/// Drives `plate` through the spin-up with inputs interpolated linearly over each step
/// (input rates), calling `check` after each step.
fn smooth_spin_up(
    plate: &mut Plate,
    h: f64,
    t_end: f64,
    omega: f64,
    mut check: impl FnMut(&Plate),
) {
    plate.start_at(0.0, spin_up(0.0, 5.0, omega)).unwrap();
    for k in 0..(t_end / h).round() as usize {
        let t = k as f64 * h;
        let (a, b) = (spin_up(t, 5.0, omega), spin_up(t + h, 5.0, omega));
        let rate = HubMotion::from_array(&std::array::from_fn(|i| {
            (b.as_array()[i] - a.as_array()[i]) / h
        }));
        plate.set_hub(a).unwrap();
        plate.set_rates(rate).unwrap();
        plate.do_step(h).unwrap();
        check(plate);
    }
}

#[test]
fn rigid_limit_of_the_root_loads() {
    // A very stiff plate follows the hub rigidly: root_moment_2 = -ρW((R+L)³-R³)/3 · dω2 and
    // root_force_1 = +ρW ω2² ((R+L)² - R²)/2 (the plate's load on the hub), at the hub motion the
    // outputs refer to.
    let p = Params {
        youngs_modulus: 7.0e16,
        hub_radius: 0.3,
        ..paper(4, 2, 0.002)
    };
    let (rho, w, r, xt) = (p.areal_density, p.width, p.hub_radius, p.free_edge_x());
    let scale_m = rho * w * xt.powi(3) / 3.0 * 4.0; // |dω2| reaches 2Ω/T = 4
    let scale_f = rho * w * 100.0 * xt * xt / 2.0;
    let mut plate = Plate::try_new(&p).unwrap();
    let mut checked = 0;
    smooth_spin_up(&mut plate, 0.01, 6.0, 10.0, |plate| {
        let (out, hub) = (plate.outputs(), plate.hub());
        let (w2, dw2) = (hub.omega[1], hub.domega[1]);
        let m2 = -rho * w * (xt.powi(3) - r.powi(3)) / 3.0 * dw2;
        let f1 = rho * w * w2 * w2 * (xt * xt - r * r) / 2.0;
        assert!(
            (out.root.moment[1] - m2).abs() < 1e-5 * scale_m,
            "M2 {} vs {m2}",
            out.root.moment[1]
        );
        assert!(
            (out.root.force[0] - f1).abs() < 1e-5 * scale_f,
            "F1 {} vs {f1}",
            out.root.force[0]
        );
        checked += 1;
    });
    assert_eq!(checked, 600);
}

/// Largest mismatches between the two root-load computations over a 6 s run:
/// (force, relative to max(|F|, 1 N); moment [N·m]; largest elastic moment [N·m]; largest |tip u3|).
fn root_load_mismatch(hub: &dyn Fn(f64) -> HubMotion) -> (f64, [f64; 3], f64, f64) {
    let p = Params {
        hub_radius: 0.2,
        ..paper(8, 4, 0.005)
    };
    let mut plate = Plate::try_new(&p).unwrap();
    plate.start_at(0.0, hub(0.0)).unwrap();
    let (mut force, mut moment, mut elastic, mut tip) = (0.0f64, [0.0f64; 3], 0.0f64, 0.0f64);
    for k in 0..600 {
        plate.set_hub(hub(k as f64 * 0.01)).unwrap();
        plate.do_step(0.01).unwrap();
        let inertial = loads::inertial(plate.system(), plate.state());
        let (f, m) = loads::clamp_reactions(plate.system(), plate.state()).unwrap();
        tip = tip.max(plate.outputs().tip_u3.abs());
        for i in 0..3 {
            force = force.max((f[i] - inertial.force[i]).abs() / inertial.force[i].abs().max(1.0));
            moment[i] = moment[i].max((m[i] - inertial.moment[i]).abs());
            elastic = elastic.max(inertial.moment_elastic()[i].abs());
        }
    }
    (force, moment, elastic, tip)
}

/// The two root-force computations are equal on an exact solution of the discrete equations.
/// What separates them is the residual the integrator leaves: its solve tolerance
/// (`SOLVE_TOL` = 1e-6 of the step's change of acceleration) and round-off, both amplified by
/// the stiff membrane modes. Measured: 9e-7 with the hub accelerating along a1 (the membrane
/// oscillation it starts, undamped and unresolved by the step, dominates the change of
/// acceleration), 7e-8 for the in-plane spin, below 1e-8 otherwise. A wrong term in either
/// computation shows at 1e-2 or more.
const FORCE_AGREEMENT: f64 = 1e-5;

#[test]
fn root_loads_by_inertia_and_by_clamp_reactions_agree() {
    let s = |t: f64| spin_up(t, 5.0, 4.0);
    let about = |axis: usize| {
        move |t: f64| {
            let a = s(t);
            let mut h = HubMotion::default();
            h.omega[axis] = a.omega[1];
            h.domega[axis] = a.domega[1];
            h
        }
    };
    let cases: Vec<(&str, Box<dyn Fn(f64) -> HubMotion>)> = vec![
        ("spin-up about a1", Box::new(about(0))),
        ("spin-up about a2", Box::new(about(1))),
        ("spin-up about a3", Box::new(about(2))),
        (
            "a2 spin-up, hub accelerating along a1",
            Box::new(move |t| HubMotion {
                accel: [0.5, 0.0, 0.0],
                ..s(t)
            }),
        ),
        (
            "a2 spin-up, hub oscillating along a3",
            Box::new(move |t| HubMotion {
                accel: [0.0, 0.0, 2.0 * t.sin()],
                ..s(t)
            }),
        ),
        (
            "hub translating in plane",
            Box::new(|_| HubMotion {
                accel: [0.5, -0.2, 0.0],
                ..Default::default()
            }),
        ),
    ];
    for (name, hub) in &cases {
        let (force, moment, elastic, tip) = root_load_mismatch(hub.as_ref());
        println!(
            "{name}: tip {tip:.2e} m, force mismatch {force:.1e}, moment mismatch {moment:?} N·m, elastic moment {elastic:.2e} N·m"
        );
        assert!(force < FORCE_AGREEMENT, "{name}: force mismatch {force}");
        let worst = moment.iter().fold(0.0f64, |m, v| m.max(*v));
        assert!(
            worst < 1e-3 * elastic,
            "{name}: moment mismatch {worst} vs elastic {elastic}"
        );
    }
    // A general motion: the forces still agree exactly. The moments differ at first order when
    // an in-plane load along a2 (here ω1ω2) acts on the out-of-plane deflection: its lever arm
    // u3 enters the inertial integral, while the model's geometric stiffness has no N_xy term
    // to carry it to the clamp (the first-order model; see ARCHITECTURE.md, root loads).
    let general = move |t: f64| {
        let a = s(t);
        HubMotion {
            omega: [0.3 * a.omega[1], a.omega[1], 0.0],
            domega: [0.3 * a.domega[1], a.domega[1], 0.0],
            ..a
        }
    };
    let (force, moment, elastic, tip) = root_load_mismatch(&general);
    println!(
        "general: tip {tip:.2e} m, force mismatch {force:.1e}, moment mismatch {moment:?} N·m, elastic {elastic:.2e} N·m"
    );
    assert!(
        force < FORCE_AGREEMENT,
        "general motion: force mismatch {force}"
    );
}

#[test]
fn integrator_conserves_the_jacobi_integral_at_constant_spin() {
    let (mut plate, e0) = released_in_three_axis_spin(&paper(8, 4, 0.01));
    let mut scale = 0.0f64;
    let mut drift = 0.0f64;
    for _ in 0..2000 {
        plate.do_step(0.01).unwrap();
        let s = plate.state();
        let e = jacobi_energy(plate.system(), s);
        // Scale: the kinetic energy the motion reaches.
        scale = scale.max(kinetic_energy(plate.system(), s));
        drift = drift.max((e - e0).abs());
    }
    println!("Jacobi integral drift {drift:e} J against kinetic energy {scale:e} J");
    assert!(scale > 0.0);
    assert!(drift < 1e-10 * scale, "drift {drift} vs scale {scale}");
}

#[test]
fn integrator_is_second_order_in_dt_for_every_spectral_radius() {
    for rho in [0.0, 0.5, 0.7, 0.8, 1.0] {
        let (errors, rates) = convergence_in_dt(rho);
        println!(
            "ρ∞ = {rho}: errors {:.3e} {:.3e} {:.3e}, rates {:.3} {:.3}",
            errors[0], errors[1], errors[2], rates[0], rates[1]
        );
        assert!(
            rates.iter().all(|r| (r - 2.0).abs() < 0.25),
            "ρ∞ = {rho}: rates {rates:?}"
        );
    }
}

/// The one-step amplification matrix of the undamped oscillator q̈ + ω² q = 0 (m = 1, h = 1,
/// k = (ωh)²) as the integrator steps it: column j is the step from the unit state j of
/// (q, q̇, a), a being Chung & Hulbert's acceleration variable, with q̈ = -k q consistent.
fn integrator_amplification(rho: f64, omega_h: f64) -> nalgebra::Matrix3<f64> {
    use flexplate::linalg::Pattern;
    use flexplate::plate::discrete::{Discrete, RigidBody};
    use flexplate::plate::integrator::{GeneralizedAlpha, Scheme, State};
    let k = omega_h * omega_h;
    let mut disc = Discrete::zeros(
        Pattern::from_groups(1, &[vec![0]]),
        RigidBody::of_plate(&Params::default()),
    );
    disc.m[2][2] = vec![1.0];
    disc.k = vec![k];
    let sys = flexplate::plate::system::System::new(disc, true, (0.0, 0.0));
    let mut solver = GeneralizedAlpha::new(&sys, Scheme::new(rho)).unwrap();
    let rest = HubMotion::default();
    nalgebra::Matrix3::from_fn(|i, j| {
        let mut st = State::at_rest(1, 0.0, rest);
        st.d[0] = (j == 0) as u8 as f64;
        st.v[0] = (j == 1) as u8 as f64;
        st.a_alpha[0] = (j == 2) as u8 as f64;
        st.a[0] = -k * st.d[0];
        solver.step(&sys, &mut st, 1.0, &rest).unwrap();
        [st.d[0], st.v[0], st.a_alpha[0]][i]
    })
}

/// The same matrix from Chung & Hulbert's (1993) equations as published, written out here:
/// α_m = (2ρ∞ - 1)/(ρ∞ + 1), α_f = ρ∞/(ρ∞ + 1), γ = 1/2 - α_m + α_f,
/// β = (1 - α_m + α_f)²/4; d₊ = d + h v + h²[(1/2 - β) a + β a₊], v₊ = v + h[(1 - γ) a + γ a₊],
/// (1 - α_m) a₊ + α_m a + k[(1 - α_f) d₊ + α_f d] = 0.
fn published_amplification(rho: f64, omega_h: f64) -> nalgebra::Matrix3<f64> {
    let (am, af) = ((2.0 * rho - 1.0) / (rho + 1.0), rho / (rho + 1.0));
    let (g, b) = (0.5 - am + af, 0.25 * (1.0 - am + af).powi(2));
    let k = omega_h * omega_h;
    nalgebra::Matrix3::from_fn(|i, j| {
        let (d, v, a) = (
            (j == 0) as u8 as f64,
            (j == 1) as u8 as f64,
            (j == 2) as u8 as f64,
        );
        let a_next = -(am * a + (1.0 - af) * k * (d + v + (0.5 - b) * a) + af * k * d)
            / (1.0 - am + (1.0 - af) * k * b);
        let d_next = d + v + (0.5 - b) * a + b * a_next;
        let v_next = v + (1.0 - g) * a + g * a_next;
        [d_next, v_next, a_next][i]
    })
}

fn spectral_radius(a: &nalgebra::Matrix3<f64>) -> f64 {
    a.complex_eigenvalues()
        .iter()
        .fold(0.0f64, |m, z| m.max(z.norm()))
}

#[test]
fn single_dof_amplification_is_chung_hulberts_with_radius_rho_at_infinity() {
    for rho in [0.0, 0.5, 0.7, 0.8, 1.0] {
        // The integrator's step is the published scheme: every entry of the amplification
        // matrix over ωh from 1e-3 to 1e4. Measured: 3.3e-16 of the largest entry at most
        // (round-off); bound 1e-14. A parameter off by 1 % or a term of the step missing is
        // off by 1e-3 or more.
        let mut worst = 0.0f64;
        for omega_h in [1e-3, 0.1, 1.0, 10.0, 1e4] {
            let (a, b) = (
                integrator_amplification(rho, omega_h),
                published_amplification(rho, omega_h),
            );
            worst = worst.max((a - b).amax() / b.amax());
        }
        // ωh → ∞: all three roots tend to -ρ∞ (Chung & Hulbert's choice of α_m, α_f for a
        // given ρ∞), so the characteristic polynomial tends to (λ + ρ∞)³: trace -3ρ∞, sum of
        // the principal 2×2 minors 3ρ∞², determinant -ρ∞³, each to O((ωh)⁻²) (1e-12 at 1e6;
        // measured 5e-12 to 1.6e-11, bound 1e-10). The roots of the triple root split as the
        // cube root of that, so the spectral radius itself is ρ∞ + 1e-4 (measured 7.8e-5 to
        // 1.0e-4, bound 3e-4).
        let a = integrator_amplification(rho, 1e6);
        let minors = a[(0, 0)] * a[(1, 1)] - a[(0, 1)] * a[(1, 0)] + a[(0, 0)] * a[(2, 2)]
            - a[(0, 2)] * a[(2, 0)]
            + a[(1, 1)] * a[(2, 2)]
            - a[(1, 2)] * a[(2, 1)];
        let invariants = [a.trace(), minors, a.determinant()];
        let expected = [-3.0 * rho, 3.0 * rho * rho, -rho.powi(3)];
        let invariant_error = invariants
            .iter()
            .zip(expected)
            .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
        let radius_inf = spectral_radius(&a);
        // ωh → 0: the principal roots keep their modulus to third order: Chung & Hulbert's
        // algorithmic damping ratio is ξ̄ = O((ωh)³), so 1 - |λ| = ξ̄ ωh = O((ωh)⁴) for ρ∞ < 1
        // (measured rates 3.97-4.00 from ωh = 0.02 → 0.04 → 0.08; bound ±0.05), and zero for
        // the trapezoidal rule (measured 9e-16, bound 1e-13). A first-order scheme (γ ≠ 1/2 -
        // α_m + α_f) has ξ̄ = O(ωh): rate 2.
        let loss: Vec<f64> = [0.02, 0.04, 0.08]
            .iter()
            .map(|&w| 1.0 - spectral_radius(&integrator_amplification(rho, w)))
            .collect();
        let rates = [(loss[1] / loss[0]).log2(), (loss[2] / loss[1]).log2()];
        println!(
            "ρ∞ = {rho}: against the published matrix {worst:.1e}; ωh = 1e6: invariants off by \
             {invariant_error:.1e}, spectral radius {radius_inf:.6}; 1 - ρ(ωh) at 0.02, 0.04, \
             0.08: {loss:?}, rates {rates:.3?}"
        );
        assert!(worst < 1e-14, "ρ∞ = {rho}: {worst}");
        assert!(invariant_error < 1e-10, "ρ∞ = {rho}: {invariants:?}");
        assert!((radius_inf - rho).abs() < 3e-4, "ρ∞ = {rho}: {radius_inf}");
        if rho == 1.0 {
            assert!(loss.iter().all(|l| l.abs() < 1e-13), "{loss:?}");
        } else {
            assert!(
                rates.iter().all(|r| (r - 4.0).abs() < 0.05),
                "ρ∞ = {rho}: {rates:?}"
            );
        }
    }
}

/// Smooth forcing (spin-up with linearly interpolated inputs): the largest tip deflection
/// error at dt = h/8, h/16, h/32 against a run at h/256, and the two observed rates.
fn convergence_in_dt(rho: f64) -> ([f64; 3], [f64; 2]) {
    let run_dt = |dt: f64| -> Vec<f64> {
        let p = Params {
            spectral_radius: rho,
            ..paper(4, 2, dt)
        };
        let mut plate = Plate::try_new(&p).unwrap();
        plate.start_at(0.0, spin_up(0.0, 1.0, 10.0)).unwrap();
        let h = 0.1;
        let mut out = Vec::new();
        for k in 0..10 {
            let t = k as f64 * h;
            let (a, b) = (spin_up(t, 1.0, 10.0), spin_up(t + h, 1.0, 10.0));
            let rate = HubMotion::from_array(&std::array::from_fn(|i| {
                (b.as_array()[i] - a.as_array()[i]) / h
            }));
            plate.set_hub(a).unwrap();
            plate.set_rates(rate).unwrap();
            plate.do_step(h).unwrap();
            out.push(plate.outputs().tip_u3);
        }
        out
    };
    let reference = run_dt(0.1 / 256.0);
    let err = |dt: f64| -> f64 {
        run_dt(dt)
            .iter()
            .zip(&reference)
            .fold(0.0, |m, (a, b)| m.max((a - b).abs()))
    };
    let (e1, e2, e3) = (err(0.1 / 8.0), err(0.1 / 16.0), err(0.1 / 32.0));
    ([e1, e2, e3], [(e1 / e2).log2(), (e2 / e3).log2()])
}

/// The largest quasi-static tip_u3 of the paper's spin-up, k(ω(t), dω(t)) q = f(ω(t), dω(t))
/// on a 50 ms grid over the 5 s spin-up: the deflection the plate would have with its
/// inertia in the deformation left out.
fn quasi_static_peak(p: &Params, omega: f64) -> f64 {
    let plate = Plate::try_new(p).unwrap();
    (1..100)
        .map(|k| {
            let q = quasi_static_of(&plate, &spin_up(0.05 * k as f64, 5.0, omega));
            flexplate::linalg::dot(&plate.system().disc.tip_rows[0], &q)
        })
        .fold(0.0, f64::max)
}

fn peak_tip(p: &Params, omega: f64) -> (f64, f64) {
    let mut plate = Plate::try_new(p).unwrap();
    let history = run(&mut plate, 0.01, 10.0, |t| spin_up(t, 5.0, omega)).unwrap();
    let peak = history.iter().fold(0.0f64, |m, (_, o)| m.max(o.tip_u3));
    // While the hub accelerates appreciably (dω2 > 2 % of its peak: 0.05 T < t < 0.95 T); at
    // the very end of the spin-up the load vanishes and the tip swings back through zero.
    let min_during = history
        .iter()
        .filter(|(t, _)| *t > 0.25 && *t < 4.75)
        .fold(f64::INFINITY, |m, (_, o)| m.min(o.tip_u3));
    (peak, min_during)
}

#[test]
fn paper_spin_up_present_model_bounded_positive_and_converging() {
    for omega in [10.0, 20.0] {
        let (coarse, _) = peak_tip(&paper(4, 2, 0.01), omega);
        let (default, min_during) = peak_tip(&paper(8, 4, 0.01), omega);
        let (fine, _) = peak_tip(&paper(16, 8, 0.01), omega);
        let (fine_dt, _) = peak_tip(&paper(8, 4, 0.0025), omega);
        println!(
            "Ω = {omega}: peak tip u3 4x2 {coarse:.6e}, 8x4 {default:.6e}, 16x8 {fine:.6e}, 8x4 dt/4 {fine_dt:.6e}"
        );
        // Tip lags during the spin-up (u3 > 0), near the largest quasi-static lag k(t) q = f(t)
        // (the spin-up's 5 s is ten periods of the first mode).
        assert!(
            min_during > 0.0,
            "u3 went negative during the spin-up: {min_during}"
        );
        let lag = quasi_static_peak(&paper(8, 4, 0.01), omega);
        println!(
            "Ω = {omega}: quasi-static peak {lag:.6e} ({:+.2e})",
            default / lag - 1.0
        );
        // Measured +0.97 % (Ω = 10) and +0.43 % (Ω = 20): the dynamic overshoot.
        assert!(default < 0.1 * 1.0, "acceptance: small");
        assert!(
            (default / lag - 1.0).abs() < 0.03,
            "{default} against {lag}"
        );
        // Mesh convergence: the change shrinks with refinement and the default mesh is within
        // 0.2 % of the fine one; time-step convergence likewise.
        assert!((fine - default).abs() < (default - coarse).abs());
        assert!(rel(default, fine) < 2e-3, "mesh: {default} vs {fine}");
        assert!(rel(default, fine_dt) < 2e-3, "dt: {default} vs {fine_dt}");
    }
}

#[test]
fn paper_spin_up_traditional_model_bounded_at_10_divergent_at_20() {
    let trad = Params {
        dynamic_stiffening: false,
        ..Params::default()
    };
    let mut plate = Plate::try_new(&trad).unwrap();
    let history = run(&mut plate, 0.01, 10.0, |t| spin_up(t, 5.0, 10.0)).unwrap();
    let peak = history
        .iter()
        .fold(0.0f64, |m, (_, o)| m.max(o.tip_u3.abs()));
    let lag = quasi_static_peak(&trad, 10.0);
    println!("traditional Ω = 10: peak {peak:.6e}, quasi-static {lag:.6e}");
    assert!(peak < 0.1, "Ω = 10: traditional model peak {peak}");
    // Measured +1.07 %.
    assert!((peak / lag - 1.0).abs() < 0.03, "{peak} against {lag}");
    // Ω = 20 exceeds the first natural frequency: the traditional model blows up.
    let mut plate = Plate::try_new(&trad).unwrap();
    match run(&mut plate, 0.01, 10.0, |t| spin_up(t, 5.0, 20.0)) {
        Err(Error::Diverged { time, .. }) => {
            // It can only diverge once ω2 has passed the first natural frequency (12.57 rad/s).
            let w_at = spin_up(time, 5.0, 20.0).omega[1];
            // Measured: at t = 3.04 s, ω2 = 14.16 rad/s (the deflection takes that long to
            // grow past the plate length once the spin has passed 12.57).
            println!("traditional Ω = 20: diverged at t = {time:.3} s, ω2 = {w_at:.4}");
            assert!(w_at > 12.57, "diverged at ω2 = {w_at}");
            assert!((w_at / 14.16 - 1.0).abs() < 0.05, "diverged at ω2 = {w_at}");
            // The failed step left the last good state in place.
            assert!(plate.state().d.iter().all(|v| v.is_finite()));
        }
        other => panic!("expected divergence, got {:?}", other.map(|h| h.len())),
    }
}

/// D = E h³ / 12 of a ν = 0 plate, from its parameters (not `Params::bending_stiffness`).
fn rigidity_at_zero_poisson(p: &Params) -> f64 {
    assert_eq!(p.poisson_ratio, 0.0);
    p.youngs_modulus * p.thickness.powi(3) / 12.0
}

#[test]
fn uniform_load_bends_the_zero_poisson_plate_as_the_cantilever_beam() {
    // ν = 0: a plate clamped along one edge and free on the others bends cylindrically under a
    // uniform load (w = w(x) meets the free-edge conditions M_yy = -D(w_yy + ν w_xx) = 0 and
    // V_y = 0), so it is the cantilever of rigidity D W under q = ρ W g: tip deflection
    // ρ g L⁴ / (8 D), strain energy ½ ∫ q w dx = ρ² g² W L⁵ / (40 D). a0_3 = -9.81 (the hub at
    // rest in gravity along -a3: a0 - g) loads the plate towards +a3. Held from rest with
    // heavy mass damping the plate settles on K q = f (decay e^{-20 t}, 10 s), through the
    // integrator and the outputs.
    let p = Params {
        rayleigh_alpha: 40.0,
        ..beam_params(8, 4)
    };
    let g = 9.81;
    let hub = HubMotion {
        accel: [0.0, 0.0, -g],
        ..Default::default()
    };
    let mut plate = Plate::try_new(&p).unwrap();
    plate.start_at(0.0, hub).unwrap();
    for _ in 0..1000 {
        plate.do_step(0.01).unwrap();
    }
    let out = plate.outputs();
    let d = rigidity_at_zero_poisson(&p);
    let rho = p.areal_density;
    let tip = rho * g * p.length.powi(4) / (8.0 * d);
    let energy = (rho * g).powi(2) * p.width * p.length.powi(5) / (40.0 * d);
    let (e_tip, e_energy) = (rel(out.tip_u3, tip), rel(out.strain_energy, energy));
    let e_corners = [out.tip_u3_corner_pos, out.tip_u3_corner_neg].map(|c| rel(c, tip));
    println!(
        "tip_u3 {:.6} m vs ρgL⁴/(8D) {tip:.6} m ({e_tip:.1e}); corners {e_corners:?}; \
         strain energy {:.6e} J vs ρ²g²WL⁵/(40D) {energy:.6e} J ({e_energy:.1e})",
        out.tip_u3, out.strain_energy
    );
    // Measured on 8×4 (ACM's discretization error): tip 1.2e-4 (0.100915 m against
    // 0.100903 m), corners 2.0e-4, energy 1.9e-5; bounds 2e-4, 3e-4 and 4e-5 (1.5-2× margin).
    // A stiffness or load scaled by 1.1 is off by 10 %, a sign of the load by 200 %.
    assert!(e_tip < 2e-4, "tip {} vs {tip}", out.tip_u3);
    assert!(e_corners.iter().all(|e| *e < 3e-4), "corners {e_corners:?}");
    assert!(e_energy < 4e-5, "energy {} vs {energy}", out.strain_energy);
    // And the strain_energy output is ½ qᵀ K q of this state: at equilibrium ½ fᵀ q
    // (Clapeyron), f from the load vector itself.
    let mut f = vec![0.0; plate.system().n()];
    plate.system().load_into(&hub, &mut f);
    let work = 0.5 * flexplate::linalg::dot(&f, &plate.state().d);
    assert!(
        rel(out.strain_energy, work) < 1e-6,
        "{} vs {work}",
        out.strain_energy
    );
}

#[test]
fn centrifugal_stretch_of_the_finite_elements_matches_the_bar_solution() {
    // ν = 0, constant spin Ω about a2: the membrane is in plane stress with no lateral strain,
    // so s = s(x) is the bar E h s'' + ρΩ² s = -ρΩ² x, s(0) = 0, s'(L) = 0 (the ρΩ² s term is
    // the -Ω² M11 softening of k): s = sin(kx)/(k cos kL) - x, s(L) = tan(kL)/k - L with
    // k² = ρΩ²/(Eh). At 20 rad/s kL = 4.1e-3: s(L) = k²L³/3 (1 + 2k²L²/5 + ...) = 5.7 µm, and
    // the softening is 6.9e-6 of it, so the bound below sees a dropped or flipped softening.
    let p = beam_params(8, 4);
    let omega = 20.0;
    let (plate, q) = quasi_static(&p, &HubMotion::spin(1, omega));
    let disc = &plate.system().disc;
    let s_tip = flexplate::linalg::dot(&disc.tip_in_plane_rows[0], &q);
    let r_tip = flexplate::linalg::dot(&disc.tip_in_plane_rows[1], &q);
    let k = omega * (p.areal_density / (p.youngs_modulus * p.thickness)).sqrt();
    let exact = (k * p.length).tan() / k - p.length;
    let bar = k * k * p.length.powi(3) / 3.0;
    println!(
        "s(L) = {s_tip:.9e} m vs tan(kL)/k - L = {exact:.9e} m ({:.1e}; without the softening \
         {bar:.9e}, {:.1e} off)",
        rel(s_tip, exact),
        rel(bar, exact)
    );
    // Measured 2.2e-8 (linear elements are nodally exact for the bar without the softening);
    // bound 1e-7 (4.5× margin), 70× below the softening's 6.9e-6.
    assert!(rel(s_tip, exact) < 1e-7, "{s_tip} vs {exact}");
    // Nothing else moves: no lateral stretch (ν = 0) and no bending.
    assert!(r_tip.abs() < 1e-12 * exact, "r(L) = {r_tip}");
    let u3 = flexplate::linalg::dot(&disc.tip_rows[0], &q);
    assert!(u3.abs() < 1e-12 * exact, "u3(L) = {u3}");
}

#[test]
fn angular_acceleration_about_a2_bends_the_beam_by_the_triangular_load() {
    // ν = 0, hub at rest with dω2 about a2: a = dω × p = -dω2 x a3, so the plate carries ρ dω2 x
    // per unit area towards +a3 (the tip lags), the beam load p₀ x / L growing from the root,
    // p₀ = ρ W dω2 L: tip deflection 11 p₀ L⁴ / (120 D W) = 11 ρ dω2 L⁵ / (120 D). The quasi-
    // static solve keeps the s-u3 coupling dω2 (M13 - M31) of k, a relative effect of order
    // dω2 ρ / (E h / L²) = 4e-8 here.
    let p = beam_params(8, 4);
    let dw2 = 2.0;
    let hub = HubMotion {
        domega: [0.0, dw2, 0.0],
        ..Default::default()
    };
    let (plate, q) = quasi_static(&p, &hub);
    let disc = &plate.system().disc;
    let tip = flexplate::linalg::dot(&disc.tip_rows[0], &q);
    let exact =
        11.0 * p.areal_density * dw2 * p.length.powi(5) / (120.0 * rigidity_at_zero_poisson(&p));
    println!(
        "tip u3 {tip:.7e} m vs 11ρ dω2 L⁵/(120 D) {exact:.7e} m ({:.1e})",
        rel(tip, exact)
    );
    // Measured 1.3e-4 (ACM on 8×4, as for the uniform load); bound 2e-4 (1.5× margin).
    assert!(rel(tip, exact) < 2e-4, "{tip} vs {exact}");
}

/// The lowest mode (M-normalized) of k(hub) x = λ m x, by inverse iteration on dense matrices.
fn lowest_mode(sys: &flexplate::plate::system::System, hub: &HubMotion) -> Vec<f64> {
    let dense = |op: Combination| {
        let mut v = vec![0.0; sys.pattern().nnz()];
        sys.assemble_into(hub, op, &mut v);
        sys.pattern().to_dense(&v)
    };
    let (k, m) = (dense(Combination::STIFFNESS), dense(Combination::MASS));
    let lu = k.lu();
    let mut x = nalgebra::DVector::from_element(sys.n(), 1.0);
    for _ in 0..60 {
        x = lu.solve(&(&m * &x)).unwrap();
        let norm = x.dot(&(&m * &x)).sqrt();
        x /= norm;
    }
    x.as_slice().to_vec()
}

#[test]
fn coriolis_shift_of_the_first_frequency_about_a2_matches_perturbation_theory() {
    // Spun at Ω about a2, c = 2Ω (M13 - M31) (docs/DERIVATION.md). The first mode φ
    // (M-normalized, without c) is pure bending, so c couples it to the in-plane modes only,
    // through v = M13 φ (the s rows). Second-order perturbation of (s² m + s c + k) x = 0:
    // λ² = ω² [1 - 4Ω² Σ_m g_m² / (ω_m² - λ²)], g_m = φ_mᵀ v, and with the in-plane modes 200×
    // higher than ω (from 2.4e3 rad/s) Σ_m g_m² / ω_m² = vᵀ k⁻¹ v to 3e-5 of itself: the
    // frequency drops by δ = 2 Ω² vᵀ k⁻¹ v, relative. A static solve, independent of the
    // gyroscopic eigensolver.
    let p = beam_params(8, 4);
    let plate = Plate::try_new(&p).unwrap();
    let sys = plate.system();
    for gamma in [3.0, 5.0] {
        let omega = gamma * beam_unit(&p);
        let hub = HubMotion::spin(1, omega);
        let phi = lowest_mode(sys, &hub);
        let m13 = sys.pattern().to_dense(&sys.disc.m[0][2]);
        let v = &m13 * nalgebra::DVector::from_column_slice(&phi);
        let mut kv = vec![0.0; sys.pattern().nnz()];
        sys.assemble_into(&hub, Combination::STIFFNESS, &mut kv);
        let k = sys.pattern().to_dense(&kv);
        let kinv_v = k.lu().solve(&v).unwrap();
        let predicted = 2.0 * omega * omega * v.dot(&kinv_v);
        let with = modal::frequencies(sys, [0.0, omega, 0.0], true, 1).unwrap()[0];
        let without = modal::frequencies(sys, [0.0, omega, 0.0], false, 1).unwrap()[0];
        let shift = 1.0 - with / without;
        println!(
            "γ = {gamma}: Coriolis shift {shift:.4e}, perturbation theory {predicted:.4e} \
             ({:+.1e})",
            shift / predicted - 1.0
        );
        // Measured -1.6e-3 (γ = 3: shift 3.53e-6, the reviewer's 3.5e-6 on 16×4) and -1.0e-2
        // (γ = 5: 9.79e-6); bound 3e-2. The former bound, rel(with, without) < 0.02, was
        // 5000× the effect: c scaled by 10 passed it; c scaled by 1.1 moves this ratio by 21 %.
        assert!(
            (shift / predicted - 1.0).abs() < 3e-2,
            "γ = {gamma}: {shift} vs {predicted}"
        );
    }
}
