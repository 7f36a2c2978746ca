//! Long runs: 10^6 internal trapezoidal (ρ∞ = 1) steps at constant spin on a 4×2 mesh (1000 communication
//! steps of 1 s, 1000 internal steps each), no NaN, the Jacobi (rotating-frame energy)
//! integral drift against round-off growth, and memory flat. About 45 s in release, far
//! more in debug: #[ignore]d, run by scripts/longrun.sh (release, --nocapture for the numbers).

use crate::common;

use common::released_in_three_axis_spin;
use flexplate::Params;
use flexplate::plate::integrator::{jacobi_energy, kinetic_energy};

/// Resident set size in pages (/proc/self/statm, second field).
fn resident_pages() -> u64 {
    let s = std::fs::read_to_string("/proc/self/statm").unwrap_or_default();
    s.split_whitespace()
        .nth(1)
        .and_then(|v| v.parse().ok())
        .unwrap_or(0)
}

#[test]
#[ignore = "10^6 internal steps: run by scripts/longrun.sh in release"]
fn a_million_internal_steps_at_constant_spin() {
    let p = Params {
        n_elements_length: 4,
        n_elements_width: 2,
        max_internal_step: 1e-3,
        ..Params::default()
    };
    let (mut plate, e0) = released_in_three_axis_spin(&p);
    let (h, calls) = (1.0, 1000u64);
    let mut scale = 0.0f64;
    let mut drift = 0.0f64;
    let mut drifts = Vec::new();
    let mut rss_after_warmup = 0;
    let start = std::time::Instant::now();
    for k in 0..calls {
        plate.do_step(h).unwrap_or_else(|e| panic!("call {k}: {e}"));
        let s = plate.state();
        assert!(
            s.d.iter().chain(&s.v).chain(&s.a).all(|v| v.is_finite()),
            "NaN at t = {}",
            s.t
        );
        let e = jacobi_energy(plate.system(), s);
        scale = scale.max(kinetic_energy(plate.system(), s));
        drift = drift.max((e - e0).abs());
        if (k + 1) % 100 == 0 {
            drifts.push(drift);
        }
        if k == 9 {
            rss_after_warmup = resident_pages();
        }
    }
    let rss_end = resident_pages();
    let steps = plate.solver_stats();
    let internal = calls * (h / p.max_internal_step).round() as u64;
    // Round-off growth: a random walk of one ulp of the energy scale per internal step
    // (sqrt(N) eps) is the best possible; linear growth N eps is the worst acceptable.
    let eps = f64::EPSILON * scale;
    let (walk, linear) = ((internal as f64).sqrt() * eps, internal as f64 * eps);
    println!(
        "long run: {internal} internal steps in {:.1} s, t = {} s, solver {steps:?}",
        start.elapsed().as_secs_f64(),
        plate.time()
    );
    println!(
        "Jacobi integral: E0 = {e0:.6e} J, kinetic scale {scale:.3e} J, max drift {drift:.3e} J \
         = {:.2e} relative; sqrt(N) eps = {walk:.3e} J, N eps = {linear:.3e} J",
        drift / scale
    );
    let drifts: Vec<String> = drifts.iter().map(|d| format!("{d:.3e}")).collect();
    println!("drift every 10^5 steps: {}", drifts.join(" "));
    println!(
        "resident memory: {rss_after_warmup} pages after 10^4 steps, {rss_end} pages after 10^6"
    );
    assert!(scale > 0.0);
    assert!(drift <= linear, "drift {drift} J beyond N eps = {linear} J");
    // Memory flat: no growth beyond 64 pages (256 KiB) of allocator noise.
    assert!(
        rss_end <= rss_after_warmup + 64,
        "resident memory grew from {rss_after_warmup} to {rss_end} pages"
    );
}
