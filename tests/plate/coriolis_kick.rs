//! The Coriolis impulse of an unresolved in-plane transient (issue 22 §1). Spun up abruptly
//! to ω2 = 10 rad/s from rest and held, the plate's in-plane stretch settles within a few
//! steps and, through the Coriolis coupling 2ω × ṡ, kicks the bending modes by c Δs whatever
//! the path: tip_u3 then oscillates at the first frequency with an amplitude that only that
//! impulse sets (there is no out-of-plane load). The converged amplitude is the oracle for the
//! coarse steps: the trapezoidal rule at 0.2 ms, which resolves the in-plane modes' settling
//! exactly in sum (its velocities sum to the displacement change at any step); it is itself
//! checked against the impulse −c Δs of the static stretch on the bending modes.

use crate::common;

use flexplate::plate::system::Combination;
use flexplate::{HubMotion, Params, Plate};

/// The largest |tip_u3| over 2 s after the jump, with ρ∞ = `rho` and internal and
/// communication step `h`.
fn kick_amplitude(rho: f64, h: f64) -> f64 {
    let p = Params {
        spectral_radius: rho,
        max_internal_step: h,
        ..Default::default()
    };
    let mut plate = Plate::try_new(&p).unwrap();
    plate.start_at(0.0, HubMotion::default()).unwrap();
    plate.set_hub(HubMotion::spin(1, 10.0)).unwrap();
    let mut amplitude: f64 = 0.0;
    for _ in 0..(2.0 / h).round() as usize {
        plate.do_step(h).unwrap();
        amplitude = amplitude.max(plate.outputs().tip_u3.abs());
    }
    amplitude
}

#[test]
fn the_default_integrator_gives_the_converged_coriolis_kick_at_coarse_steps() {
    let converged = kick_amplitude(1.0, 2e-4);
    // The independent number: the impulse of the static stretch on the bending modes. The
    // peak over 2 s is where the modes' swings meet, the sum of their amplitudes: measured
    // 2.8234e-6 (mode 1), 1.248e-7 (mode 3), 1.02e-8 (mode 5) m, in all 2.9586e-6 m against
    // the converged 2.9573e-6 m (−0.04 %; mode 1 alone −4.5 %). The window was
    // 2.5e-6 to 3.3e-6 m (−15 % / +12 %).
    let modes = impulse_amplitudes(&Params::default(), &HubMotion::spin(1, 10.0), 6);
    let estimate: f64 = modes.iter().sum();
    let shown: Vec<String> = modes.iter().map(|a| format!("{a:.4e}")).collect();
    println!("converged {converged:.4e} m; impulse estimate {estimate:.4e} m, by mode {shown:?}");
    assert!(
        (2.5e-6..3.3e-6).contains(&converged),
        "acceptance: converged amplitude {converged:e}"
    );
    assert!(
        (converged / estimate - 1.0).abs() < 2e-3,
        "converged {converged:e}, impulse estimate {estimate:e}"
    );
    let rho = Params::default().spectral_radius; // 0.7
    for (h, measured) in [(0.01, 5.9e-3), (0.005, 4.4e-3)] {
        let amplitude = kick_amplitude(rho, h);
        let error = (amplitude - converged).abs() / converged;
        println!("rho {rho}, h = {h}: {amplitude:.4e} m against {converged:.4e} m ({error:.2e})");
        // The acceptance: within 20 % (generalized-alpha's own velocities in the
        // gyroscopic term gave 46x at 10 ms and 12x at 5 ms).
        assert!(error < 0.2, "acceptance, h = {h}: {error:e}");
        // Near the measurement (3x margin).
        assert!(error < 3.0 * measured, "h = {h}: {error:e}");
    }
    // The most dissipative scheme, ρ∞ = 0, at 10 ms: 5.3e-2 measured (it was 92x).
    let error = (kick_amplitude(0.0, 0.01) - converged).abs() / converged;
    assert!(error < 0.08, "rho 0: {error:e}");
}

/// The kick's tip amplitude from the impulse alone, mode by mode (the lowest `count`): the
/// in-plane stretch Δs of the static solve k(ω) q = f(ω) at the held spin, the bending
/// impulse −c(ω) Δs it leaves through the Coriolis coupling as it settles (fast against the
/// bending modes), and each bending mode's response to it, |φ(tip)| |φᵀ(−c Δs)| / ω_k with
/// the modes of k(ω) x = ω² m x normalized in m.
fn impulse_amplitudes(p: &Params, hub: &HubMotion, count: usize) -> Vec<f64> {
    use nalgebra::{DMatrix, DVector};
    let (plate, stretch) = common::quasi_static(p, hub);
    let sys = plate.system();
    let n = sys.n();
    let dense = |op: Combination| -> DMatrix<f64> {
        let mut v = vec![0.0; sys.pattern().nnz()];
        sys.assemble_into(hub, op, &mut v);
        sys.pattern().to_dense(&v)
    };
    let (m, c, k) = (
        dense(Combination::MASS),
        dense(Combination::DAMPING),
        dense(Combination::STIFFNESS),
    );
    let impulse = -(&c * DVector::from_vec(stretch));
    let l = m.clone().cholesky().unwrap().l();
    let l_inv = l.clone().try_inverse().unwrap();
    let eig = (&l_inv * &k * l_inv.transpose()).symmetric_eigen();
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
    let tip = DVector::from_column_slice(&sys.disc.tip_rows[0]);
    order
        .iter()
        .take(count)
        .map(|&i| {
            // x = L⁻ᵀ y is m-normalized.
            let x = l_inv.transpose() * eig.eigenvectors.column(i);
            (tip.dot(&x) * x.dot(&impulse)).abs() / eig.eigenvalues[i].sqrt()
        })
        .collect()
}
