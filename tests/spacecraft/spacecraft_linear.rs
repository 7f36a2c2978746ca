//! FlexSpacecraft's linear model (`flexplate::spacecraft::linear_model`) against independent numbers:
//! - at rest, the zeros of the collocated torque_2 → omega_2 transfer function are the
//!   frequencies of the plate clamped to a fixed hub: FlexPlate's own linear model (its
//!   `Parts`, a different code path) and the paper plate's converged 12.57 rad/s
//!   (docs/VERIFICATION.md);
//! - a huge hub: the poles tend to those clamped frequencies;
//! - stiff plates (E × 1e4): torque_2 → omega_2 is 1/(J_total s) with J_total by hand, and at
//!   a spin about a3 the nutation frequency is the rigid body's closed form;
//! - the small torque-pulse response against the nonlinear FlexSpacecraft (`Spacecraft`,
//!   generalized-α), at rest and at a spin, within 1 % of each output's peak;
//! - the differences are exact: a tenfold step change leaves A, B, C, D at round-off.

use flexplate::plate::linear_model::Parts;
use flexplate::spacecraft::linear_model::SpacecraftLinearModel;
use flexplate::spacecraft::{ExternalLoads, Spacecraft, SpacecraftParams};
use flexplate::{Params, Plate};
use nalgebra::{DMatrix, DVector};

pub(crate) fn coarse_plate() -> Params {
    Params {
        n_elements_length: 4,
        n_elements_width: 2,
        max_internal_step: 1e-3,
        ..Default::default()
    }
}

fn spacecraft(omega_start: [f64; 3]) -> SpacecraftParams {
    SpacecraftParams {
        plate: coarse_plate(),
        omega_start,
        ..Default::default()
    }
}

fn eigenvalues(a: &DMatrix<f64>) -> Vec<(f64, f64)> {
    let m = faer::Mat::<f64>::from_fn(a.nrows(), a.ncols(), |i, j| a[(i, j)]);
    m.eigenvalues()
        .unwrap()
        .iter()
        .map(|z| (z.re, z.im))
        .collect()
}

/// The oscillation frequencies (Im s > tol, ascending) of the eigenvalues `eig`.
fn frequencies(eig: &[(f64, f64)], tol: f64) -> Vec<f64> {
    let mut f: Vec<f64> = eig.iter().filter(|z| z.1 > tol).map(|z| z.1).collect();
    f.sort_by(f64::total_cmp);
    f
}

/// The transmission zeros of input `i` → output `o` (relative degree 1: c b ≠ 0) are the
/// eigenvalues of A − b (c A)/(c b) other than the one at 0 that c annihilates.
fn zeros(m: &SpacecraftLinearModel, input: usize, output: usize) -> Vec<(f64, f64)> {
    let b = m.b.column(input).into_owned();
    let c = m.c.row(output).into_owned();
    let cb = (&c * &b)[(0, 0)];
    assert!(cb.abs() > 0.0, "relative degree 1 expected");
    eigenvalues(&(&m.a - &b * (&c * &m.a) / cb))
}

/// The zeros' frequencies that no pole cancels (modes the input does not reach appear in
/// both, equal to the eigensolver's floor, ~1e-6 relative): the transfer function's own
/// zeros.
fn uncancelled_zero_frequencies(
    m: &SpacecraftLinearModel,
    input: usize,
    output: usize,
) -> Vec<f64> {
    let poles = frequencies(&eigenvalues(&m.a), 1e-6);
    frequencies(&zeros(m, input, output), 1e-6)
        .into_iter()
        .filter(|z| poles.iter().all(|p| (p - z).abs() > 1e-5 * z))
        .collect()
}

/// FlexPlate's own frequencies of one plate on a fixed hub at rest (its linear model).
fn clamped_frequencies(p: &Params) -> Vec<f64> {
    let plate = Plate::try_new(p).unwrap();
    let lm = Parts::of(&plate).linearize([0.0; 3], [0.0; 3]).unwrap();
    frequencies(&eigenvalues(&lm.a), 1e-6)
}

fn nearest_relative(x: f64, set: &[f64]) -> f64 {
    set.iter()
        .map(|s| (s / x - 1.0).abs())
        .fold(f64::INFINITY, f64::min)
}

/// G(iw) = c (iw I − A)⁻¹ b + d, as (re, im), by the real 2N system.
pub(crate) fn frequency_response(
    m: &SpacecraftLinearModel,
    input: usize,
    output: usize,
    w: f64,
) -> (f64, f64) {
    let n = m.a.nrows();
    let mut big = DMatrix::zeros(2 * n, 2 * n);
    big.view_mut((0, 0), (n, n)).copy_from(&(-&m.a));
    big.view_mut((n, n), (n, n)).copy_from(&(-&m.a));
    for i in 0..n {
        big[(i, n + i)] = -w;
        big[(n + i, i)] = w;
    }
    let mut rhs = DVector::zeros(2 * n);
    rhs.rows_mut(0, n).copy_from(&m.b.column(input));
    let x = big.lu().solve(&rhs).unwrap();
    let c = m.c.row(output);
    (
        c.dot(&x.rows(0, n).transpose()) + m.d[(output, input)],
        c.dot(&x.rows(n, n).transpose()),
    )
}

pub(crate) fn index(m: &SpacecraftLinearModel, name: &str) -> usize {
    m.output(name).unwrap_or_else(|| panic!("no output {name}"))
}

#[test]
fn zeros_at_rest_are_the_frequencies_of_the_plate_on_a_fixed_hub() {
    let clamped = clamped_frequencies(&coarse_plate());
    for stiffening in [true, false] {
        let mut p = spacecraft([0.0; 3]);
        p.plate.dynamic_stiffening = stiffening;
        let m = SpacecraftLinearModel::about_start_spin(&p).unwrap();
        let (tau2, w2) = (1, index(&m, "omega_2"));
        let z = uncancelled_zero_frequencies(&m, tau2, w2);
        println!("stiffening {stiffening}: zeros {:?}", &z[..3]);
        println!("clamped plate (FlexPlate): {:?}", &clamped[..6]);
        // The lowest: the paper plate's converged first frequency (λ = 3.4392,
        // docs/VERIFICATION.md).
        let first = 3.4392 * (7.0e10 * 0.0025f64.powi(3) / (12.0 * 0.91 * 7.5)).sqrt();
        assert!((z[0] / first - 1.0).abs() < 2e-3, "{} vs {first}", z[0]);
        for zk in &z[..3] {
            let e = nearest_relative(*zk, &clamped);
            println!("  zero {zk:.6}: nearest clamped frequency off by {e:.1e}");
            assert!(e < 1e-6, "zero {zk} is no clamped frequency ({e:e})");
        }
        // ... and the pole of each pair lies above its zero (a collocated pair).
        let poles = frequencies(&eigenvalues(&m.a), 1e-6);
        assert!(poles[0] > z[0] && poles[0] < 1.2 * z[0], "{poles:?}");
    }
}

#[test]
fn a_huge_hub_has_the_clamped_plate_frequencies_as_its_poles() {
    let clamped = clamped_frequencies(&coarse_plate());
    let mut p = spacecraft([0.0; 3]);
    p.hub_mass = 1e9;
    p.hub_inertia = [[1e9, 0.0, 0.0], [0.0, 1e9, 0.0], [0.0, 0.0, 1e9]];
    let m = SpacecraftLinearModel::about_start_spin(&p).unwrap();
    let poles = frequencies(&eigenvalues(&m.a), 1e-6);
    // Each clamped mode twice (two plates); the shift is of the order J_plate / J_hub ~ 1e-9.
    let mut worst = 0.0f64;
    for (k, pk) in poles.iter().take(12).enumerate() {
        let e = (pk / clamped[k / 2] - 1.0).abs();
        worst = worst.max(e);
    }
    println!("huge hub: poles {:?}, worst {worst:.1e}", &poles[..6]);
    assert!(worst < 1e-6, "{worst:e}");
}

/// Each plate's rigid inertia about its root's axes (hub_radius R, along b1 from x = R):
/// J_11 = ∫ρ y² = ρ L W³/12, J_22 = ∫ρ x² = ρ W ((R+L)³ − R³)/3, J_33 = J_11 + J_22.
pub(crate) fn rigid_plate_inertia(p: &Params) -> [f64; 3] {
    let (rho, l, w, r) = (p.areal_density, p.length, p.width, p.hub_radius);
    let j11 = rho * l * w.powi(3) / 12.0;
    let j22 = rho * w * ((r + l).powi(3) - r.powi(3)) / 3.0;
    [j11, j22, j11 + j22]
}

#[test]
fn stiff_plates_are_a_rigid_body_at_rest_and_at_a_spin() {
    let mut p = spacecraft([0.0; 3]);
    p.plate.youngs_modulus *= 1e4;
    p.plate.hub_radius = 0.2;
    let jp = rigid_plate_inertia(&p.plate);
    // Two wings along ±a1: their inertias add about each a axis.
    let j: [f64; 3] = std::array::from_fn(|i| p.hub_inertia[i][i] + 2.0 * jp[i]);
    let m = SpacecraftLinearModel::about_start_spin(&p).unwrap();
    // torque_2 → omega_2 = 1/(J_22 s) well below the stiff plate's first mode (~1257 rad/s).
    let w = 2.0;
    let (re, im) = frequency_response(&m, 1, index(&m, "omega_2"), w);
    let (er, ei) = (re * w * j[1], im * w * j[1] + 1.0); // 1/(J iw) = −i/(J w)
    println!("rigid at rest: G(i w) i w J22 - 1 = {er:.1e} {ei:.1e}");
    assert!(er.abs() < 1e-4 && ei.abs() < 1e-4, "{re} {im}");
    // torque_2 → attitude_2 = 1/(J_22 s²): the double integrator.
    let (re, im) = frequency_response(&m, 1, index(&m, "attitude_2"), w);
    let e = (-re * w * w * j[1] - 1.0).abs();
    println!("rigid at rest: G(i w) (i w)^2 J22 - 1 = {e:.1e}, {im:.1e}");
    assert!(e < 1e-4 && im.abs() < 1e-4 * re.abs());

    // Spin Ω about a3 (the major axis): Euler's equations linearized give
    // torque_2 → omega_2 = s / (J22 (s² + ω_n²)), ω_n² = Ω² (J33 − J11)(J33 − J22)/(J11 J22)
    // (nutation). Checked by the frequency response at both sides of ω_n: the eigenvalues of
    // A cannot resolve ω_n ~ 0.3 rad/s beside the stiff plates' 1e7 rad/s membrane modes
    // (the dense solver's floor is ~1e-16 ‖A‖ ~ 1e-2 rad/s here).
    let spin = 3.0;
    p.omega_start = [0.0, 0.0, spin];
    let m = SpacecraftLinearModel::about_start_spin(&p).unwrap();
    let nutation2 = spin * spin * (j[2] - j[0]) * (j[2] - j[1]) / (j[0] * j[1]);
    for w in [0.1, 1.0, 2.0] {
        let (re, im) = frequency_response(&m, 1, index(&m, "omega_2"), w);
        let rigid = w / (j[1] * (nutation2 - w * w)); // G(iw) = i w / (J22 (ω_n² − w²))
        let e = ((re * re + (im - rigid).powi(2)).sqrt() / rigid).abs();
        println!(
            "rigid at spin {spin}: G(i {w}) off the rigid body's by {e:.1e} (ω_n = {:.5})",
            nutation2.sqrt()
        );
        assert!(e < 1e-4, "w = {w}: {re} {im} vs {rigid}");
    }
}

/// Quaternion product (scalar first).
fn q_mul(a: &[f64; 4], b: &[f64; 4]) -> [f64; 4] {
    [
        a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
        a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
        a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
        a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
    ]
}

/// The rotation vector θ of q relative to the steady spin's reference q_ref(t) (small angles:
/// θ = 2 vec(q_ref⁻¹ q)).
fn attitude_error(q: &[f64; 4], spin: &[f64; 3], t: f64) -> [f64; 3] {
    let rate = spin.iter().map(|x| x * x).sum::<f64>().sqrt();
    let (s, c) = (0.5 * rate * t).sin_cos();
    let axis: [f64; 3] = std::array::from_fn(|i| if rate > 0.0 { spin[i] / rate } else { 0.0 });
    let inverse = [c, -s * axis[0], -s * axis[1], -s * axis[2]];
    let e = q_mul(&inverse, q);
    std::array::from_fn(|i| 2.0 * e[i + 1] * e[0].signum())
}

/// The torque pulse response of the nonlinear spacecraft and of the linear model (exact for
/// held inputs: x₊ = Φ x + Γ u, from exp([[A, B], [0, 0]] h)), each output's largest
/// difference relative to its peak.
fn pulse_errors(spin: [f64; 3], pulse: ExternalLoads, names: &[&str]) -> Vec<(String, f64, f64)> {
    let p = spacecraft(spin);
    let m = SpacecraftLinearModel::about_start_spin(&p).unwrap();
    let (h, t_pulse, t_end) = (1e-3, 0.3, 2.0);
    let (n, k) = (m.a.nrows(), m.b.ncols());
    let mut aug = DMatrix::zeros(n + k, n + k);
    aug.view_mut((0, 0), (n, n)).copy_from(&(&m.a * h));
    aug.view_mut((0, n), (n, k)).copy_from(&(&m.b * h));
    let e = aug.exp();
    let (phi, gamma) = (
        e.view((0, 0), (n, n)).into_owned(),
        e.view((0, n), (n, k)).into_owned(),
    );
    let u_on = DVector::from_column_slice(&pulse.as_array());
    let rows: Vec<usize> = names.iter().map(|s| index(&m, s)).collect();
    let mut sc = Spacecraft::try_new(&p).unwrap();
    let mut x = DVector::zeros(n);
    let steps = (t_end / h).round() as usize;
    let (mut peak, mut diff) = (vec![0.0f64; names.len()], vec![0.0f64; names.len()]);
    for step in 0..steps {
        let on = (step as f64) * h < t_pulse - 1e-9;
        let u = if on { u_on.clone() } else { DVector::zeros(k) };
        sc.set_loads(if on { pulse } else { ExternalLoads::default() })
            .unwrap();
        sc.do_step(h).unwrap();
        x = &phi * &x + &gamma * &u;
        let o = sc.outputs();
        let t = sc.time();
        let theta = attitude_error(&o.quaternion, &spin, t);
        for (r, name) in names.iter().enumerate() {
            let nonlinear = match *name {
                "omega_1" => o.omega[0] - spin[0],
                "omega_2" => o.omega[1] - spin[1],
                "omega_3" => o.omega[2] - spin[2],
                "attitude_1" => theta[0],
                "attitude_2" => theta[1],
                "attitude_3" => theta[2],
                "tip_u3_1" => o.tip_u3[0] - m.y_steady[rows[r]],
                "tip_u3_2" => o.tip_u3[1] - m.y_steady[rows[r]],
                other => panic!("{other}"),
            };
            let linear = m.c.row(rows[r]).dot(&x.transpose());
            peak[r] = peak[r].max(nonlinear.abs());
            diff[r] = diff[r].max((linear - nonlinear).abs());
        }
    }
    names
        .iter()
        .enumerate()
        .map(|(r, s)| (s.to_string(), diff[r] / peak[r], peak[r]))
        .collect()
}

#[test]
fn the_torque_pulse_response_is_the_nonlinear_spacecraft_s() {
    let names = [
        "omega_1",
        "omega_2",
        "attitude_1",
        "attitude_2",
        "tip_u3_1",
        "tip_u3_2",
    ];
    let pulse = ExternalLoads {
        torque: [0.0, 0.02, 0.0],
        force: [0.0, 0.0, 0.0],
        ..Default::default()
    };
    for spin in [[0.0; 3], [0.0, 0.0, 3.0]] {
        let errors = pulse_errors(spin, pulse, &names);
        let largest = errors.iter().fold(0.0f64, |m, e| m.max(e.2));
        // (At rest the pulse about a2 leaves axis 1 still: round-off only.)
        for (name, e, peak) in errors.iter().filter(|e| e.2 > 1e-9 * largest) {
            println!("spin {spin:?}: {name} peak {peak:.3e}, linear vs nonlinear {e:.2e} of it");
            assert!(*e < 0.01, "{name}: {e}");
        }
    }
}

#[test]
fn the_differences_are_exact_a_tenfold_step_changes_nothing() {
    let p = spacecraft([0.0, 0.0, 3.0]);
    let (m1, m2) = (
        SpacecraftLinearModel::with_step(&p, 1.0).unwrap(),
        SpacecraftLinearModel::with_step(&p, 0.1).unwrap(),
    );
    let rel = |a: &DMatrix<f64>, b: &DMatrix<f64>| (a - b).amax() / b.amax();
    let e = [
        rel(&m1.a, &m2.a),
        rel(&m1.b, &m2.b),
        rel(&m1.c, &m2.c),
        rel(&m1.d, &m2.d),
    ];
    println!("A, B, C, D at steps 1e-3 and 1e-4: {e:?}");
    assert!(e.iter().all(|x| *x < 1e-8), "{e:?}");
    // One plate: its mass centre is off O, so O circles at a spin; refused, not linearized.
    let one = SpacecraftParams {
        n_plates: 1,
        ..spacecraft([0.0, 0.0, 3.0])
    };
    let err = SpacecraftLinearModel::about_start_spin(&one).unwrap_err();
    assert!(err.to_string().contains("not a steady motion"), "{err}");
}
