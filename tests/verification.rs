//! Physics verification of the finite-element core, each test against an independent number:
//! closed forms, SPEC §4 tables, limit cases, conservation laws and measured convergence rates.
#![allow(clippy::needless_range_loop, clippy::type_complexity)]

mod common;

use common::*;
use flexplate::basis::{Basis, Material, ShapeValues};
use flexplate::fem::element::AcmElement;
use flexplate::fem::mesh::Mesh;
use flexplate::hub::HubMotion;
use flexplate::solver::generalized_alpha::{jacobi_energy, kinetic_energy};
use flexplate::{Error, Params, Plate, loads, modal};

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
    assert!(rel(f, expected) < 0.002, "f1 = {f}, expected {expected}");
    assert!(rel(f, 12.57) < 0.002);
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
    // ACM reaches the first frequency within 0.02 % from a 4×2 mesh up (SPEC §4).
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
    // With Coriolis coupling the picture barely changes (SPEC §4).
    let plate = Plate::try_new(&p).unwrap();
    let omega = [0.0, 3.0 * unit, 0.0];
    let with = modal::frequencies(plate.system(), omega, true, 1).unwrap()[0];
    let without = modal::frequencies(plate.system(), omega, false, 1).unwrap()[0];
    assert!(rel(with, without) < 0.02, "{with} vs {without}");
}

/// Global N3,x and N3,y rows of the assembled plate at (x, y): the element's local rows
/// scattered to the free DOFs.
fn global_slopes(p: &Params, mesh: &Mesh, x: f64, y: f64) -> (Vec<f64>, Vec<f64>) {
    let ex = (((x - p.hub_radius) / p.length * mesh.nx as f64) as usize).min(mesh.nx - 1);
    let ey = (((y + p.width / 2.0) / p.width * mesh.ny as f64) as usize).min(mesh.ny - 1);
    let el = AcmElement::new([mesh.x[ex], mesh.x[ex + 1]], [mesh.y[ey], mesh.y[ey + 1]]);
    let mut s = ShapeValues::zeros(el.len());
    el.eval(x, y, &mut s);
    let n = mesh.n_free();
    let (mut gx, mut gy) = (vec![0.0; n], vec![0.0; n]);
    for (a, &(i, j)) in mesh.element_nodes(ex, ey).iter().enumerate() {
        for k in 0..5 {
            if let Some(g) = mesh.free_dof(i, j, k) {
                gx[g] += s.n3x[5 * a + k];
                gy[g] += s.n3y[5 * a + k];
            }
        }
    }
    (gx, gy)
}

/// Gauss points of [a, b] split at the mesh lines `cuts` (exact for the piecewise polynomials).
fn gauss_points(a: f64, b: f64, cuts: &[f64]) -> Vec<(f64, f64)> {
    let mut edges = vec![a];
    edges.extend(
        cuts.iter()
            .copied()
            .filter(|&c| c > a.min(b) && c < a.max(b)),
    );
    edges.push(b);
    edges.sort_by(f64::total_cmp);
    let sign = if b < a { -1.0 } else { 1.0 };
    let mut pts = Vec::new();
    for w in edges.windows(2) {
        let (h, c) = (0.5 * (w[1] - w[0]), 0.5 * (w[1] + w[0]));
        for (g, wg) in flexplate::basis::GAUSS_5 {
            pts.push((c + h * g, sign * wg * h));
        }
    }
    pts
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
    let mesh = Mesh::new(&p);
    let n = mesh.n_free();
    let rho = p.areal_density;
    let mut literal = vec![nalgebra::DMatrix::<f64>::zeros(n, n); 6];
    for (x, wx) in gauss_points(p.hub_radius, p.tip_x(), &mesh.x) {
        for (y, wy) in gauss_points(-p.width / 2.0, p.width / 2.0, &mesh.y) {
            let mut h1 = nalgebra::DMatrix::<f64>::zeros(n, n);
            for (xi, w) in gauss_points(p.hub_radius, x, &mesh.x) {
                let (gx, _) = global_slopes(&p, &mesh, xi, y);
                let g = nalgebra::DVector::from_vec(gx);
                h1 += w * &g * g.transpose();
            }
            let mut h2 = nalgebra::DMatrix::<f64>::zeros(n, n);
            for (eta, w) in gauss_points(0.0, y, &mesh.y) {
                let (_, gy) = global_slopes(&p, &mesh, x, eta);
                let g = nalgebra::DVector::from_vec(gy);
                h2 += w * &g * g.transpose();
            }
            let w = wx * wy * rho;
            literal[0] += w * &h1;
            literal[1] += w * x * &h1;
            literal[2] += w * y * &h1;
            literal[3] += w * &h2;
            literal[4] += w * x * &h2;
            literal[5] += w * y * &h2;
        }
    }
    for l in 0..6 {
        let assembled = disc.pattern.to_dense(&disc.kd[l]);
        let err = (&assembled - &literal[l]).amax() / literal[l].amax();
        assert!(
            err < 1e-10,
            "{}: relative difference {err}",
            flexplate::basis::KD_NAMES[l]
        );
    }
    // The weights themselves at a sample point (SPEC §1 table).
    let mat = Material::from_params(&p);
    let w = flexplate::basis::kd_weights(&mat, 0.8, -0.1);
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
fn assembled_mass_is_the_plate_mass() {
    let p = Params {
        hub_radius: 0.2,
        ..Params::default()
    };
    let plate = Plate::try_new(&p).unwrap();
    let disc = &plate.system().disc;
    let total = p.areal_density * p.length * p.width;
    assert!(rel(disc.rigid.mass, total) < 1e-15);
    // ∫ρ u3 dA for a rigid translation u3 = 1: the free nodes' share (Z3 · T) plus the clamped
    // nodes' share (the clamp projection) is the plate mass.
    let cp = disc.clamp.as_ref().unwrap();
    let mesh = Mesh::new(&p);
    for (component, z) in disc.z.iter().enumerate() {
        let mut t = vec![0.0; mesh.n_free()];
        for i in 1..=mesh.nx {
            for j in 0..=mesh.ny {
                t[mesh.free_dof(i, j, component).unwrap()] = 1.0;
            }
        }
        let sum = flexplate::discrete::dot(z, &t) + cp.z[component][component];
        assert!(
            rel(sum, total) < 1e-12,
            "component {component}: {sum} vs {total}"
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
    // root_force_1 = +ρW ω2² ((R+L)² - R²)/2 (SPEC §2), at the hub motion the outputs refer to.
    let p = Params {
        youngs_modulus: 7.0e16,
        hub_radius: 0.3,
        ..paper(4, 2, 0.002)
    };
    let (rho, w, r, xt) = (p.areal_density, p.width, p.hub_radius, p.tip_x());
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
    // to carry it to the clamp (SPEC §1 model; see ARCHITECTURE.md, root loads).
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
        // Tip lags during the spin-up (u3 > 0), stays small.
        assert!(
            min_during > 0.0,
            "u3 went negative during the spin-up: {min_during}"
        );
        assert!(default < 0.1 * 1.0);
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
    assert!(peak < 0.1, "Ω = 10: traditional model peak {peak}");
    // Ω = 20 exceeds the first natural frequency: the traditional model blows up.
    let mut plate = Plate::try_new(&trad).unwrap();
    match run(&mut plate, 0.01, 10.0, |t| spin_up(t, 5.0, 20.0)) {
        Err(Error::Diverged { time, .. }) => {
            // It can only diverge once ω2 has passed the first natural frequency (12.57 rad/s).
            let w_at = spin_up(time, 5.0, 20.0).omega[1];
            assert!(w_at > 12.5, "diverged at ω2 = {w_at}");
            // The failed step left the last good state in place.
            assert!(plate.state().d.iter().all(|v| v.is_finite()));
        }
        other => panic!("expected divergence, got {:?}", other.map(|h| h.len())),
    }
}

#[test]
fn strain_energy_output_obeys_clapeyron_at_static_equilibrium() {
    // A hub accelerating steadily along a3 with heavy damping settles to K q = f; then the
    // strain energy equals ½ fᵀ q (Clapeyron), computed here from the load vector itself.
    let p = Params {
        rayleigh_alpha: 40.0,
        ..paper(8, 4, 0.01)
    };
    let mut plate = Plate::try_new(&p).unwrap();
    let hub = HubMotion {
        accel: [0.0, 0.0, -9.81],
        ..Default::default()
    };
    plate.start_at(0.0, hub).unwrap();
    for _ in 0..1000 {
        plate.do_step(0.01).unwrap();
    }
    let mut f = vec![0.0; plate.system().n()];
    plate.system().load_into(&hub, &mut f);
    let work = 0.5 * flexplate::discrete::dot(&f, &plate.state().d);
    let energy = plate.outputs().strain_energy;
    assert!(
        energy > 0.0 && rel(energy, work) < 1e-6,
        "strain energy {energy} vs ½ fᵀq {work}"
    );
}
