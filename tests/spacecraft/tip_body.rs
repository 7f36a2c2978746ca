//! FlexSpacecraft with a tip body on each wing: the system's momenta and energy stay exact
//! invariants of the model (its rotary inertia kept to second order in the hub's momenta, its
//! translation through the plate's own matrices), and a huge hub is FlexPlate with the same body.

use crate::spacecraft::{self, free_motion_drift, paper_torque_run, prescribed_spin_up};
use flexplate::spacecraft::SpacecraftParams;
use flexplate::{Discretization, Params};

/// A heavy, off-centre tip body with all three rotary inertias.
fn with_tip_body(p: Params) -> Params {
    Params {
        tip_mass: 0.6,
        tip_inertia_1: 0.004,
        tip_inertia_2: 0.008,
        tip_inertia_3: 0.011,
        tip_x: 0.9,
        tip_y: 0.125,
        ..p
    }
}

/// Two undamped wings (spacecraft.rs's), each with the tip body.
fn undamped(disc: Discretization, h: f64) -> SpacecraftParams {
    let p = spacecraft::undamped(disc, h);
    SpacecraftParams {
        plate: with_tip_body(p.plate.clone()),
        ..p
    }
}

#[test]
fn with_a_tip_body_the_momenta_and_energy_are_conserved_to_second_order() {
    // fe_modes, 20 s of free tumbling after the three-axis pulse, at 2 and 1 ms.
    let run = |h| free_motion_drift(&undamped(Discretization::FeModes, h), h, 20.0);
    // Measured at 1 ms: 9.2e-9, 4.5e-9 and 1.2e-9 (orders 2.3, 1.8, 2.5). Bounds about 3x;
    // the acceptance 1e-6 separately.
    let (coarse, fine) = (run(0.002), run(0.001));
    for (name, c, f, bound) in [
        ("angular momentum", coarse.angular, fine.angular, 3e-8),
        ("linear momentum", coarse.linear, fine.linear, 1.5e-8),
        ("energy", coarse.energy, fine.energy, 4e-9),
    ] {
        let rate = (c / f).log2();
        println!("{name}: drift {c:.3e} at 2 ms, {f:.3e} at 1 ms, order {rate:.2}");
        assert!(f < 1e-6, "{name} at 1 ms: {f:e} (acceptance 1e-6)");
        assert!(f < bound, "{name} at 1 ms: {f:e}");
        assert!((1.6..2.6).contains(&rate), "{name}: order {rate}");
    }
}

#[test]
fn with_a_tip_body_the_full_finite_elements_conserve_them_too() {
    // The default 8x4 plates, 3 s of free motion at 5 ms: measured 3.0e-7, 1.7e-7 and 3.1e-8.
    // Bounds about 3x.
    let h = 0.005;
    let d = free_motion_drift(&undamped(Discretization::FiniteElements, h), h, 3.0);
    println!(
        "FE 5 ms: angular {:.3e}, linear {:.3e}, energy {:.3e}",
        d.angular, d.linear, d.energy
    );
    assert!(d.angular < 1e-6 && d.linear < 6e-7 && d.energy < 1e-7);
}

#[test]
fn a_huge_hub_with_tip_bodies_is_flexplate_with_the_same_body() {
    let h = 0.01;
    let plate = with_tip_body(Params::default());
    let out = paper_torque_run(plate.clone(), h, 8.0, 1e9);
    let mut prescribed: f64 = 0.0;
    prescribed_spin_up(&plate, h, 800, |fp| {
        prescribed = prescribed.max(fp.outputs().tip_u3.abs())
    });
    let free = out.iter().fold(0.0f64, |m, o| m.max(o.tip_u3[0].abs()));
    let e = (free - prescribed).abs() / prescribed;
    println!("peak |tip_u3|: free hub {free:.6e}, prescribed {prescribed:.6e} ({e:.2e})");
    // Measured 3.1e-5; the acceptance 0.1 % separately.
    assert!(e < 1e-3, "acceptance 0.1 %: {e:e}");
    assert!(e < 1e-4, "{e:e}");
}
