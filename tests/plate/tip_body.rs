//! The tip body against independent numbers: the Euler-Bernoulli cantilever with a tip mass and
//! rotary inertia (its frequency equation), the rigid root loads in closed form, a Rayleigh-Ritz
//! beam spinning about a3 with the tip mass's centrifugal tension, and the traditional model's
//! divergence about a2 at the tip-loaded plate's first frequency.

use flexplate::plate::modal;
use flexplate::{Discretization, HubMotion, Params, Plate};
use nalgebra::DMatrix;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// A narrow (W = L/`slender`), ν = 0 plate, so that the point body loads the whole width and the
/// plate is a beam, with a tip body of mass ratio μ = m/(ρWL) and rotary ratio j = J2/(ρWL³) at
/// the free edge's centre.
fn narrow_by(slender: f64, disc: Discretization, mu: f64, j: f64) -> Params {
    let base = Params::default();
    let width = base.length / slender;
    let beam_mass = base.areal_density * width * base.length;
    Params {
        width,
        poisson_ratio: 0.0,
        n_elements_length: 32,
        n_elements_width: 2,
        n_modes_length: 6,
        n_modes_width: 1,
        n_modes: 8,
        discretization: disc,
        tip_mass: mu * beam_mass,
        tip_inertia_2: j * beam_mass * base.length.powi(2),
        tip_x: base.length,
        ..base
    }
}

fn narrow(disc: Discretization, mu: f64, j: f64) -> Params {
    narrow_by(20.0, disc, mu, j)
}

/// sqrt(D/(ρL⁴)) with D = E h³/12 (ν = 0): λ² times it is a frequency.
fn beam_unit(p: &Params) -> f64 {
    let d = p.youngs_modulus * p.thickness.powi(3) / 12.0;
    (d / (p.areal_density * p.length.powi(4))).sqrt()
}

/// The frequency determinant of a clamped beam with a tip mass μ and rotary inertia j at
/// λ = βL: W = a (cos − cosh) + b (sin − sinh), with EI W'' = J ω² W' and EI W''' = −M ω² W at
/// the tip (the natural boundary conditions of ½∫m'ẇ² + ½Mẇ(L)² + ½Jẇ'(L)² − ½∫EI w''²).
fn tip_mass_determinant(l: f64, mu: f64, j: f64) -> f64 {
    let (c, s, ch, sh) = (l.cos(), l.sin(), l.cosh(), l.sinh());
    let l3 = j * l.powi(3);
    let row1 = [(-c - ch) - l3 * (-s - sh), (-s - sh) - l3 * (c - ch)];
    let row2 = [(s - sh) + mu * l * (c - ch), (-c - ch) + mu * l * (s - sh)];
    (row1[0] * row2[1] - row1[1] * row2[0]) / ch.powi(2)
}

/// The first `count` roots λ of the determinant, by a scan and bisection.
fn tip_mass_roots(mu: f64, j: f64, count: usize) -> Vec<f64> {
    let f = |l: f64| tip_mass_determinant(l, mu, j);
    let mut roots = Vec::new();
    let mut a = 0.05;
    while roots.len() < count {
        let b = a + 1e-3;
        if f(a).signum() != f(b).signum() {
            let (mut lo, mut hi) = (a, b);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if f(lo).signum() == f(mid).signum() {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            roots.push(0.5 * (lo + hi));
        }
        a = b;
    }
    roots
}

#[test]
fn the_frequency_equation_has_the_published_roots() {
    // No tip body: 1.87510, 4.69409, 7.85476; μ = 1 (no rotary inertia): 1.24792 (Blevins).
    let bare = tip_mass_roots(0.0, 0.0, 3);
    for (got, want) in bare.iter().zip([1.875_104, 4.694_091, 7.854_757]) {
        assert!((got - want).abs() < 1e-5, "{got} vs {want}");
    }
    assert!((tip_mass_roots(1.0, 0.0, 1)[0] - 1.247_92).abs() < 1e-4);
}

/// The frequency of the computed set nearest to `want`.
fn nearest(frequencies: &[f64], want: f64) -> f64 {
    *frequencies
        .iter()
        .min_by(|a, b| rel(**a, want).total_cmp(&rel(**b, want)))
        .unwrap()
}

#[test]
fn a_tip_body_at_rest_gives_the_euler_bernoulli_frequencies() {
    // A point mass at W = L/20 (the beam within 6e-5 on 32 x 2 elements). A point rotary
    // inertia is a concentrated moment, which the plate spreads across its width by bending:
    // its third mode sits 0.65 % below the beam at W = L/20, 0.13 % at L/40, 0.06 % at L/80
    // (μ = 2, j = 0.002), the plate effect vanishing with the width, so it is checked at L/80.
    // With a body on the free edge the assumed modes' length functions are this beam's own
    // modes (the clamped-free ones carry no moment and no shear there), so the narrow plate
    // is the beam in every variant.
    let cases = [
        (20.0, 0.5, 0.0),
        (20.0, 2.0, 0.0),
        (80.0, 0.5, 0.002),
        (80.0, 2.0, 0.002),
    ];
    // Measured: 6.3e-5 (mass) and 6.7e-4 (rotary inertia) for the finite elements and
    // fe_modes, 7.6e-15 and 2.0e-14 for the assumed modes. Bounds 1e-3 (the acceptance) and
    // about 3x those.
    for (disc, bound, rotary_bound) in [
        (Discretization::FiniteElements, 2e-4, 1e-3),
        (Discretization::FeModes, 2e-4, 1e-3),
        (Discretization::AssumedModes, 1e-13, 1e-13),
    ] {
        let mut worst = 0.0f64;
        let mut worst_rotary = 0.0f64;
        for (slender, mu, j) in cases {
            let p = narrow_by(slender, disc, mu, j);
            let unit = beam_unit(&p);
            let plate = Plate::try_new(&p).unwrap();
            let computed = modal::frequencies(plate.system(), [0.0; 3], false, 8).unwrap();
            for (k, l) in tip_mass_roots(mu, j, 3).into_iter().enumerate() {
                let want = l * l * unit;
                let got = nearest(&computed, want);
                println!(
                    "{disc:?} W = L/{slender}, μ = {mu}, j = {j}: mode {}: {got:.5} rad/s, beam \
                     {want:.5} ({:.1e})",
                    k + 1,
                    rel(got, want)
                );
                if j > 0.0 {
                    worst_rotary = worst_rotary.max(rel(got, want));
                } else {
                    worst = worst.max(rel(got, want));
                }
            }
        }
        println!("{disc:?}: worst {worst:.2e}, with rotary inertia {worst_rotary:.2e}");
        assert!(worst < 1e-3, "{disc:?}: {worst:e} (acceptance 0.1 %)");
        assert!(
            worst_rotary < 1e-3,
            "{disc:?}: {worst_rotary:e} (acceptance 0.1 %)"
        );
        assert!(worst < bound, "{disc:?}: {worst:e}");
        assert!(worst_rotary < rotary_bound, "{disc:?}: {worst_rotary:e}");
    }
}

#[test]
fn rigid_root_loads_with_a_tip_body_are_the_closed_form() {
    // root_moment_2 = −(ρW((R+L)³−R³)/3 + m(R+x)² + J2) dω2/dt and
    // root_force_1 = ρWω²((R+L)²−R²)/2 + mω²(R+x): the rigid parts (total minus elastic) at
    // any state, here at the start of a spin-up with a spin already on.
    for disc in [
        Discretization::FiniteElements,
        Discretization::AssumedModes,
        Discretization::FeModes,
    ] {
        let p = Params {
            hub_radius: 0.3,
            tip_mass: 0.8,
            tip_inertia_1: 0.01,
            tip_inertia_2: 0.02,
            tip_inertia_3: 0.03,
            tip_x: 0.7,
            discretization: disc,
            ..Default::default()
        };
        let (w, dw) = (1.7, 2.3);
        let hub = HubMotion {
            omega: [0.0, w, 0.0],
            domega: [0.0, dw, 0.0],
            accel: [0.0; 3],
        };
        let mut plate = Plate::try_new(&p).unwrap();
        plate.start_at(0.0, hub).unwrap();
        plate.do_step(0.01).unwrap();
        let o = plate.outputs();
        let r = &o.root;
        let (rho, width, big_r, l) = (p.areal_density, p.width, p.hub_radius, p.length);
        let x = big_r + p.tip_x;
        let m2 = -(rho * width * ((big_r + l).powi(3) - big_r.powi(3)) / 3.0
            + p.tip_mass * x * x
            + p.tip_inertia_2)
            * dw;
        let f1 = rho * width * w * w * ((big_r + l).powi(2) - big_r.powi(2)) / 2.0
            + p.tip_mass * w * w * x;
        println!(
            "{disc:?}: M2 {} vs {m2}, F1 {} vs {f1}",
            r.moment_rigid[1], r.force_rigid[0]
        );
        assert!(rel(r.moment_rigid[1], m2) < 1e-12, "{disc:?}");
        assert!(rel(r.force_rigid[0], f1) < 1e-12, "{disc:?}");
    }
}

/// Rayleigh-Ritz for the beam of `p` (ν = 0, width W, the tip body at x_b = tip_x from the
/// root) spinning at Ω about a3: w = Σ c_k (x/L)^(k+1), k = 1..8, with the tension
/// T(x) = ρWΩ²((R+L)² − (R+x)²)/2 + m Ω² (R + x_b) for x < x_b (the body's centrifugal force
/// carried inboard of it), the body's mass m w(x_b)² and rotary inertia J2 w'(x_b)² in the
/// kinetic energy and its centrifugal stiffness (J3 − J1) Ω² w'(x_b)² (a rigid body spinning
/// about b3 tilted about b2). The first frequency [rad/s].
fn rayleigh_ritz_a3(p: &Params, spin: f64) -> f64 {
    let (l, big_r, rho, width) = (p.length, p.hub_radius, p.areal_density, p.width);
    let ei = p.youngs_modulus * p.thickness.powi(3) / 12.0 * width;
    let xb = p.tip_x;
    let n = 8;
    let phi = |k: usize, x: f64| (x / l).powi(k as i32 + 2);
    let d1 = |k: usize, x: f64| (k + 2) as f64 / l * (x / l).powi(k as i32 + 1);
    let d2 = |k: usize, x: f64| (k + 2) as f64 * (k + 1) as f64 / (l * l) * (x / l).powi(k as i32);
    let tension = |x: f64| {
        rho * width * spin * spin * ((big_r + l).powi(2) - (big_r + x).powi(2)) / 2.0
            + if x < xb {
                p.tip_mass * spin * spin * (big_r + xb)
            } else {
                0.0
            }
    };
    // Composite Simpson on 2000 intervals: polynomials of degree ≤ 18 to far below the test's
    // tolerance (the tension's step at x_b = L lies on the end point).
    let cells = 2000;
    let mut k_mat = DMatrix::<f64>::zeros(n, n);
    let mut m_mat = DMatrix::<f64>::zeros(n, n);
    for c in 0..=cells {
        let x = l * c as f64 / cells as f64;
        let w = l / cells as f64 / 3.0
            * if c == 0 || c == cells {
                1.0
            } else if c % 2 == 1 {
                4.0
            } else {
                2.0
            };
        for a in 0..n {
            for b in 0..n {
                k_mat[(a, b)] += w * (ei * d2(a, x) * d2(b, x) + tension(x) * d1(a, x) * d1(b, x));
                m_mat[(a, b)] += w * rho * width * phi(a, x) * phi(b, x);
            }
        }
    }
    let centrifugal = (p.tip_inertia_3 - p.tip_inertia_1) * spin * spin;
    for a in 0..n {
        for b in 0..n {
            k_mat[(a, b)] += centrifugal * d1(a, xb) * d1(b, xb);
            m_mat[(a, b)] +=
                p.tip_mass * phi(a, xb) * phi(b, xb) + p.tip_inertia_2 * d1(a, xb) * d1(b, xb);
        }
    }
    let chol = m_mat.cholesky().unwrap();
    let l_inv = chol.l().try_inverse().unwrap();
    let c = &l_inv * k_mat * l_inv.transpose();
    let eig = c.symmetric_eigen();
    let lowest = eig
        .eigenvalues
        .iter()
        .cloned()
        .fold(f64::INFINITY, f64::min);
    lowest.sqrt()
}

#[test]
fn a_tip_body_spinning_about_a3_stiffens_by_its_centrifugal_tension() {
    for disc in [Discretization::FiniteElements, Discretization::AssumedModes] {
        let p = Params {
            tip_inertia_1: 0.002,
            tip_inertia_3: 0.004,
            ..narrow(disc, 1.0, 0.002)
        };
        let unit = beam_unit(&p);
        let plate = Plate::try_new(&p).unwrap();
        for gamma in [0.0, 2.0, 5.0] {
            let spin = gamma * unit;
            let got = modal::frequencies(plate.system(), [0.0, 0.0, spin], false, 1).unwrap()[0];
            let want = rayleigh_ritz_a3(&p, spin);
            println!(
                "{disc:?} γ = {gamma}: {got:.5} rad/s, Rayleigh-Ritz {want:.5} ({:.1e})",
                rel(got, want)
            );
            assert!(
                rel(got, want) < 1e-3,
                "{disc:?} γ = {gamma}: {got} vs {want}"
            );
        }
    }
}

#[test]
fn about_a2_the_traditional_model_diverges_at_the_tip_loaded_first_frequency() {
    // Spun about a2 (the clamped edge's axis) the traditional model's stiffness is
    // K − Ω² M33 on the bending coordinates: without rotary inertia its first frequency is
    // sqrt(ω1² − Ω²), zero at Ω = ω1 of the tip-loaded plate at rest, and it diverges past it;
    // the present model's Kd (the plate's and the body's centrifugal tension) keeps it stable.
    let present = Params {
        tip_mass: 0.5,
        ..Default::default()
    };
    let traditional = Params {
        dynamic_stiffening: false,
        ..present.clone()
    };
    let (pp, tp) = (
        Plate::try_new(&present).unwrap(),
        Plate::try_new(&traditional).unwrap(),
    );
    let w1 = modal::frequencies(pp.system(), [0.0; 3], false, 1).unwrap()[0];
    let first = |plate: &Plate, spin: f64| {
        modal::frequencies(plate.system(), [0.0, spin, 0.0], false, 1).unwrap()[0]
    };
    for s in [0.5, 0.9, 0.99] {
        let got = first(&tp, s * w1);
        let want = w1 * (1.0 - s * s).sqrt();
        println!("traditional at {s} ω1: {got:.5} vs {want:.5}");
        assert!(rel(got, want) < 1e-6, "{got} vs {want}");
    }
    assert!(first(&tp, 1.01 * w1) < 0.0, "diverges past ω1 = {w1}");
    for s in [1.01, 2.0, 4.0] {
        let f = first(&pp, s * w1);
        println!("present at {s} ω1: {f:.4}");
        assert!(f > w1, "the present model stiffens: {f} at {s} ω1");
    }
}
