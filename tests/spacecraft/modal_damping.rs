//! FlexSpacecraft's wings with modal damping (`damping_ratio`, `damping_ratio_1..3`):
//! - free tumbling after a pulse: the total energy from the outputs never rises, falls by
//!   the work of the plates' damping forces (∫ q̇ᵀ C q̇ dt from the plates' own states), and the
//!   momenta stay conserved (the damping is internal);
//! - the linear model on a huge hub at rest: the poles' real parts are −ζω of the plate
//!   clamped to a fixed hub (its modes from a dense eigensolver written here).

use crate::spacecraft::{after_pulse, norm, plate_velocities};

use flexplate::plate::system::Combination;
use flexplate::spacecraft::SpacecraftParams;
use flexplate::spacecraft::linear_model::SpacecraftLinearModel;
use flexplate::{Discretization, HubMotion, Params, Plate};
use nalgebra::DMatrix;

fn damped(disc: Discretization, h: f64) -> SpacecraftParams {
    SpacecraftParams {
        plate: Params {
            discretization: disc,
            n_elements_length: 4,
            n_elements_width: 2,
            damping_ratio: 0.01,
            damping_ratio_1: 0.03,
            spectral_radius: 1.0,
            max_internal_step: h,
            ..Default::default()
        },
        ..Default::default()
    }
}

/// Free tumbling after a pulse on all axes (0.5 s), `steps` steps of `h`: per step the change
/// of the total energy (outputs) and the work of the plates' damping forces (h v̄ᵀ C v̄, v̄ the
/// step's mean velocity, from the plates' states); and the largest drift of the momenta
/// (each component relative to its norm).
fn tumbling(p: &SpacecraftParams, h: f64, steps: usize) -> (f64, Vec<(f64, f64)>, f64) {
    let mut sc = after_pulse(p, h);
    let o0 = sc.outputs();
    let (l0, p0) = (norm(&o0.angular_momentum), norm(&o0.linear_momentum));
    let (mut before, mut energy, mut drift) = (plate_velocities(&sc), o0.total_energy, 0.0f64);
    let mut out = Vec::with_capacity(steps);
    for _ in 0..steps {
        sc.do_step(h).unwrap();
        let after = plate_velocities(&sc);
        let mut work = 0.0;
        for k in 0..sc.n_plates() {
            let mid: Vec<f64> = (before[k].iter().zip(&after[k]))
                .map(|(a, b)| 0.5 * (a + b))
                .collect();
            work += h * sc.plate_system(k).damping_form(&mid);
        }
        before = after;
        let o = sc.outputs();
        out.push((o.total_energy - energy, work));
        energy = o.total_energy;
        for i in 0..3 {
            drift = drift
                .max((o.angular_momentum[i] - o0.angular_momentum[i]).abs() / l0)
                .max((o.linear_momentum[i] - o0.linear_momentum[i]).abs() / p0);
        }
    }
    (o0.total_energy, out, drift)
}

#[test]
fn free_tumbling_loses_energy_to_the_modal_damping_only_and_keeps_its_momenta() {
    // While the plates vibrate, every step lowers the energy: the first rise comes once the
    // damping's work a step has fallen to the scheme's own error of the tumbling's energy
    // (measured: FE and fe_modes at 8.71 s, the step's work 5e-13 J against rises of 3e-13
    // J). From then on the energy stays within the scheme's oscillation of a tumbling body's
    // energy above its lowest (measured 2.7e-9 and 2.0e-9 of it). Over the run the fall is the
    // damping work (Rayleigh damping's balance in tests/spacecraft/spacecraft.rs: 1.2e-5 of
    // the fall, the trapezoidal sum of the power at the steps' ends), and the momenta keep
    // (the damping is internal).
    let h = 0.01;
    for disc in [Discretization::FiniteElements, Discretization::FeModes] {
        let (e0, steps, drift) = tumbling(&damped(disc, h), h, 2000);
        let (fall, work) = steps
            .iter()
            .fold((0.0, 0.0), |(a, b), s| (a - s.0, b + s.1));
        let first_rise = steps.iter().position(|s| s.0 >= 0.0).unwrap_or(steps.len());
        let (mut energy, mut lowest, mut above) = (e0, e0, 0.0f64);
        for s in &steps {
            energy += s.0;
            lowest = lowest.min(energy);
            above = above.max(energy - lowest);
        }
        let balance = (fall - work).abs() / fall;
        println!(
            "{disc:?}: energy fell {fall:.4e} J of {e0:.4e} J, damping work {work:.4e} J \
             ({balance:.1e}); first rise at {:.2} s, then at most {:.1e} of the energy above \
             its lowest; momenta {drift:.1e}",
            h * (first_rise + 1) as f64,
            above / e0
        );
        assert!(fall > 1e-3 * e0, "the damping dissipates");
        assert!(first_rise >= 600, "the energy rose at step {first_rise}");
        assert!(above < 1e-8 * e0, "{above:e} J");
        assert!(balance < 5e-5, "{balance:e}");
        assert!(drift < 2.5e-6, "{drift:e}");
    }
}

/// The modes of the plate `p` clamped to a fixed hub at rest: ω_k ascending, by the
/// symmetric eigensolver of L⁻¹ K L⁻ᵀ (M = L Lᵀ); and the scale sqrt(K_ii/M_ii) of each
/// coordinate (for balancing).
fn clamped_modes(p: &Params) -> (Vec<f64>, Vec<f64>) {
    let plate = Plate::try_new(p).unwrap();
    let sys = plate.system();
    let rest = HubMotion::default();
    let m = sys.dense_operator(&rest, Combination::MASS);
    let k = sys.dense_operator(&rest, Combination::STIFFNESS);
    let l_inv = m.clone().cholesky().unwrap().l().try_inverse().unwrap();
    let a = &l_inv * &k * l_inv.transpose();
    let mut omega: Vec<f64> = ((&a + a.transpose()) * 0.5)
        .symmetric_eigenvalues()
        .iter()
        .map(|l| l.sqrt())
        .collect();
    omega.sort_by(f64::total_cmp);
    let scale = (0..sys.n())
        .map(|i| (k[(i, i)] / m[(i, i)]).sqrt().max(1.0))
        .collect();
    (omega, scale)
}

#[test]
fn a_huge_hub_s_poles_have_the_clamped_plate_s_damping() {
    let mut p = damped(Discretization::FiniteElements, 0.01);
    p.hub_mass = 1e9;
    p.hub_inertia = [[1e9, 0.0, 0.0], [0.0, 1e9, 0.0], [0.0, 0.0, 1e9]];
    let (omega, scale) = clamped_modes(&p.plate);
    let m = SpacecraftLinearModel::about_start_spin(&p).unwrap();
    // Balanced by scaling each plate coordinate by its sqrt(K_ii/M_ii) (a diagonal
    // similarity: the same eigenvalues, without the in-plane stiffness's 1e10 in A).
    let (size, n) = (m.a.nrows(), scale.len());
    let hub = size - 2 * n * p.n_plates as usize;
    let s: Vec<f64> = (0..size)
        .map(|j| {
            if j < hub {
                return 1.0;
            }
            let i = (j - hub) % (2 * n);
            if i < n { scale[i] } else { 1.0 }
        })
        .collect();
    let a = DMatrix::from_fn(size, size, |i, j| s[i] * m.a[(i, j)] / s[j]);
    let poles: Vec<(f64, f64)> = faer::Mat::<f64>::from_fn(size, size, |i, j| a[(i, j)])
        .eigenvalues()
        .unwrap()
        .iter()
        .map(|z| (z.re, z.im))
        .collect();
    let mut worst: f64 = 0.0;
    for (k, &w) in omega.iter().take(8).enumerate() {
        let zeta: f64 = if k == 0 { 0.03 } else { 0.01 };
        let wd = w * (1.0 - zeta * zeta).sqrt();
        // Each clamped mode twice (two plates), shifted by J_plate/J_hub ~ 1e-9.
        let mut near: Vec<&(f64, f64)> = poles.iter().filter(|z| z.1 > 0.0).collect();
        near.sort_by(|a, b| (a.1 - wd).abs().total_cmp(&(b.1 - wd).abs()));
        for z in &near[..2] {
            let e = (z.0 / (-zeta * w) - 1.0).abs();
            worst = worst.max(e);
            assert!(
                e < 1e-6,
                "mode {}: Re s = {} against {} ({e:e})",
                k + 1,
                z.0,
                -zeta * w
            );
        }
    }
    println!("huge hub: real parts against −ζω of the clamped plate, worst {worst:.1e}");
}
