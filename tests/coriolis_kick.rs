//! The Coriolis impulse of an unresolved in-plane transient (issue 22 §1). Spun up abruptly
//! to ω2 = 10 rad/s from rest and held, the plate's in-plane stretch settles within a few
//! steps and, through the Coriolis coupling 2ω × ṡ, kicks the bending modes by c Δs whatever
//! the path: tip_u3 then oscillates at the first frequency with an amplitude that only that
//! impulse sets (there is no out-of-plane load). The converged amplitude is the oracle: the
//! trapezoidal rule at 0.2 ms, which resolves the in-plane modes' settling exactly in sum
//! (its velocities sum to the displacement change at any step).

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
    // The issue measured 2.9e-6 m (ρ∞ = 1 at 10, 5, 1 and 0.2 ms).
    assert!(
        (2.5e-6..3.3e-6).contains(&converged),
        "converged amplitude {converged:e}"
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
