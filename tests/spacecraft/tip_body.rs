//! FlexSpacecraft with a tip body on each wing: the system's momenta and energy stay exact
//! invariants of the model (its rotary inertia kept to second order in the hub's momenta, its
//! translation through the plate's own matrices), and a huge hub is FlexPlate with the same body.

use crate::spacecraft::{self, free_motion_drift, paper_torque_run};
use flexplate::spacecraft::SpacecraftParams;
use flexplate::{Discretization, HubMotion, Params, Plate};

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
    let (coarse, fine) = (run(0.002), run(0.001));
    for (name, c, f) in [
        ("angular momentum", coarse.angular, fine.angular),
        ("linear momentum", coarse.linear, fine.linear),
        ("energy", coarse.energy, fine.energy),
    ] {
        let rate = (c / f).log2();
        println!("{name}: drift {c:.3e} at 2 ms, {f:.3e} at 1 ms, order {rate:.2}");
        assert!(f < 1e-6, "{name} at 1 ms: {f:e} (acceptance 1e-6)");
        assert!((1.6..2.6).contains(&rate), "{name}: order {rate}");
    }
}

#[test]
fn with_a_tip_body_the_full_finite_elements_conserve_them_too() {
    let h = 0.005;
    let d = free_motion_drift(&undamped(Discretization::FiniteElements, h), h, 3.0);
    println!(
        "FE 5 ms: angular {:.3e}, linear {:.3e}, energy {:.3e}",
        d.angular, d.linear, d.energy
    );
    assert!(d.angular < 1e-5 && d.linear < 1e-5 && d.energy < 1e-6);
}

#[test]
fn a_huge_hub_with_tip_bodies_is_flexplate_with_the_same_body() {
    let h = 0.01;
    let plate = with_tip_body(Params::default());
    let out = paper_torque_run(plate.clone(), h, 8.0, 1e9);
    let mut fp = Plate::try_new(&plate).unwrap();
    fp.start_at(0.0, HubMotion::default()).unwrap();
    let mut prescribed: f64 = 0.0;
    for k in 0..800 {
        let t = k as f64 * h;
        fp.set_hub(HubMotion::paper_spin_up(t, 5.0, 20.0)).unwrap();
        fp.set_rates(HubMotion::paper_spin_up_rates(t, 5.0, 20.0))
            .unwrap();
        fp.do_step(h).unwrap();
        prescribed = prescribed.max(fp.outputs().tip_u3.abs());
    }
    let free = out.iter().fold(0.0f64, |m, o| m.max(o.tip_u3[0].abs()));
    let e = (free - prescribed).abs() / prescribed;
    println!("peak |tip_u3|: free hub {free:.6e}, prescribed {prescribed:.6e} ({e:.2e})");
    assert!(e < 1e-3, "{e:e}");
}
