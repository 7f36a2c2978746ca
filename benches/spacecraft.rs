//! FlexSpacecraft's step against FlexPlate's, in the same run (interleaved rounds, best of
//! five): two 8×4 plates at the paper's 10 ms steps against one FlexPlate plate under the same
//! hub motion, and fe_modes (two plates) at 1 ms steps as real-time factor. The spacecraft is
//! driven by a torque that spins it up like the paper's Ω = 20 case; FlexPlate by that motion.
//!
//! `cargo bench --bench spacecraft` prints the table.

use flexplate::spacecraft::{ExternalLoads, Spacecraft, SpacecraftParams};
use flexplate::{Discretization, HubMotion, Params, Plate};
use std::time::Instant;

const DURATION: f64 = 10.0;
/// The hub's inertia about each axis [kg m²]: the torque J dω(t) gives the paper's spin-up
/// when J dominates; 5 keeps the plates' share visible.
const HUB_INERTIA: f64 = 5.0;

fn spacecraft(plate: &Params) -> Spacecraft {
    let p = SpacecraftParams {
        plate: plate.clone(),
        hub_inertia: [
            [HUB_INERTIA, 0.0, 0.0],
            [0.0, HUB_INERTIA, 0.0],
            [0.0, 0.0, HUB_INERTIA],
        ],
        ..Default::default()
    };
    Spacecraft::try_new(&p).unwrap()
}

/// Seconds per step of the spacecraft under the spin-up torque.
fn time_spacecraft(plate: &Params, h: f64) -> (f64, flexplate::spacecraft::Stats) {
    let mut sc = spacecraft(plate);
    let steps = (DURATION / h).round() as usize;
    let start = Instant::now();
    for k in 0..steps {
        let t = k as f64 * h;
        let torque = HUB_INERTIA * HubMotion::paper_spin_up(t, 5.0, 20.0).domega[1];
        sc.set_loads(ExternalLoads {
            torque: [0.0, torque, 0.0],
            force: [0.0; 3],
        })
        .unwrap();
        sc.do_step(h).unwrap();
        std::hint::black_box(sc.outputs());
    }
    (start.elapsed().as_secs_f64() / steps as f64, sc.stats)
}

/// Seconds per step of one FlexPlate plate under the paper's spin-up.
fn time_plate(plate: &Params, h: f64) -> f64 {
    let mut p = Plate::try_new(plate).unwrap();
    p.start_at(0.0, HubMotion::default()).unwrap();
    let steps = (DURATION / h).round() as usize;
    let start = Instant::now();
    for k in 0..steps {
        let t = k as f64 * h;
        p.set_hub(HubMotion::paper_spin_up(t, 5.0, 20.0)).unwrap();
        p.do_step(h).unwrap();
        std::hint::black_box(p.outputs());
    }
    start.elapsed().as_secs_f64() / steps as f64
}

fn main() {
    let fe = Params::default();
    let modes = Params {
        discretization: Discretization::FeModes,
        max_internal_step: 0.001,
        ..Default::default()
    };
    let (mut sc_fe, mut plate_fe, mut sc_modes) = (f64::INFINITY, f64::INFINITY, f64::INFINITY);
    let mut stats = None;
    for _ in 0..5 {
        let (t, s) = time_spacecraft(&fe, 0.01);
        sc_fe = sc_fe.min(t);
        stats = Some(s);
        plate_fe = plate_fe.min(time_plate(&fe, 0.01));
        sc_modes = sc_modes.min(time_spacecraft(&modes, 0.001).0);
    }
    let s = stats.unwrap();
    println!(
        "FlexSpacecraft, two 8x4 FE plates, 10 ms: {:.1} us a step",
        sc_fe * 1e6
    );
    println!(
        "FlexPlate, one 8x4 FE plate, 10 ms:      {:.1} us a step",
        plate_fe * 1e6
    );
    println!(
        "ratio {:.2} (target <= 2.5); hub residuals a step: {:.2} of the step, {:.2} of the \
         input jump; {} Jacobians",
        sc_fe / plate_fe,
        s.residuals[0] as f64 / s.steps as f64,
        s.residuals[1] as f64 / s.steps as f64,
        s.jacobians
    );
    println!(
        "FlexSpacecraft fe_modes(6), two plates, 1 ms: {:.1} us a step, {:.0}x real time (target >= 500)",
        sc_modes * 1e6,
        0.001 / sc_modes
    );
}
