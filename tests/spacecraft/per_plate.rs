//! FlexSpacecraft's outputs per plate against independent numbers: their sums are the summed
//! loads, a huge hub gives FlexPlate's corner tips and root stress under the prescribed motion,
//! and two plates mounted symmetrically under a mirror-symmetric load give mirrored values.

use crate::spacecraft::{paper_torque_run, prescribed_spin_up};

use flexplate::Params;
use flexplate::spacecraft::{ExternalLoads, Spacecraft, SpacecraftOutputs, SpacecraftParams};

fn small(n_plates: i32) -> SpacecraftParams {
    SpacecraftParams {
        plate: Params {
            n_elements_length: 4,
            n_elements_width: 2,
            ..Default::default()
        },
        n_plates,
        ..Default::default()
    }
}

/// A torque and a force on the hub (any other input at its default).
fn external(torque: [f64; 3], force: [f64; 3]) -> ExternalLoads {
    let mut loads = ExternalLoads::default();
    (loads.torque, loads.force) = (torque, force);
    loads
}

/// `p` after 0.3 s under `loads` (held), from rest.
fn after_loads(p: &SpacecraftParams, loads: ExternalLoads) -> SpacecraftOutputs {
    let mut sc = Spacecraft::try_new(p).unwrap();
    sc.set_loads(loads).unwrap();
    for _ in 0..30 {
        sc.do_step(0.01).unwrap();
    }
    sc.outputs()
}

#[test]
fn each_plate_s_loads_sum_to_the_plates_loads() {
    let loads = external([0.4, -1.1, 0.7], [2.0, -0.5, 1.5]);
    for n in 1..=4 {
        let o = after_loads(&small(n), loads);
        let n = n as usize;
        for i in 0..3 {
            let (f, m): (f64, f64) = (
                o.plate_force[..n].iter().map(|f| f[i]).sum(),
                o.plate_moment[..n].iter().map(|m| m[i]).sum(),
            );
            let scale = o.plates_force[i]
                .abs()
                .max(o.plates_moment[i].abs())
                .max(1e-3);
            assert!((f - o.plates_force[i]).abs() <= 1e-14 * scale, "F{i}: {f}");
            assert!((m - o.plates_moment[i]).abs() <= 1e-14 * scale, "M{i}: {m}");
        }
        for k in 0..n {
            assert!(o.root_stress_max[k] > 0.0 && o.tip_u3_corner_pos[k] != 0.0);
        }
        // Beyond n_plates: 0.
        for k in n..4 {
            let rest = [
                o.tip_u3_corner_pos[k],
                o.tip_u3_corner_neg[k],
                o.root_stress_max[k],
                o.root_strain_max[k],
            ];
            assert!(
                rest.iter()
                    .chain(&o.plate_force[k])
                    .chain(&o.plate_moment[k])
                    .all(|v| *v == 0.0)
            );
        }
    }
}

#[test]
fn a_huge_hub_gives_flexplate_s_corner_tips_and_root_stress() {
    // The huge-hub limit (tests/spacecraft/spacecraft.rs: the hub follows the paper's Ω = 20
    // spin-up to 5e-5 rad/s): each plate output is FlexPlate's under the prescribed motion.
    let h = 0.01;
    let out = paper_torque_run(Params::default(), h, 4.0, 1e9);
    let mut prescribed = [0.0f64; 4];
    prescribed_spin_up(&Params::default(), h, 400, |plate| {
        let o = plate.outputs();
        let s = o.root_stress;
        for (p, v) in prescribed.iter_mut().zip([
            o.tip_u3_corner_pos,
            o.tip_u3_corner_neg,
            s.stress_max,
            s.strain_max,
        ]) {
            *p = p.max(v);
        }
    });
    let mut free = [0.0f64; 4];
    for o in &out {
        let v = [
            o.tip_u3_corner_pos[0],
            o.tip_u3_corner_neg[0],
            o.root_stress_max[0],
            o.root_strain_max[0],
        ];
        for (f, v) in free.iter_mut().zip(v) {
            *f = f.max(v);
        }
    }
    for (name, (f, p)) in ["corner +W/2", "corner -W/2", "root stress", "root strain"]
        .iter()
        .zip(free.iter().zip(&prescribed))
    {
        let e = (f - p).abs() / p;
        println!("peak {name}: free hub {f:.6e}, prescribed {p:.6e} ({e:.2e})");
        // Measured 2.6e-5 (the corners, as the midpoint tip) and 4.0e-5 (stress, strain).
        assert!(e < 1e-4, "{name}: {e:e}");
    }
}

#[test]
fn two_plates_mounted_symmetrically_give_mirrored_values() {
    // Plates along +a1 and −a1 (yaw 0 and π). A load symmetric under the reflection x → −x
    // (torque about a1, force in the a2-a3 plane) keeps the motion symmetric: plate 2 is
    // plate 1 reflected, its −b2 corner plate 1's +b2 one, its force (−F1, F2, F3) and
    // moment (M1, −M2, −M3) (a moment is a pseudo-vector).
    let o = after_loads(&small(2), external([0.8, 0.0, 0.0], [0.0, 1.2, -2.0]));
    let close = |a: f64, b: f64, scale: f64| (a - b).abs() <= 1e-9 * scale;
    let tip = o.tip_u3_corner_pos[0]
        .abs()
        .max(o.tip_u3_corner_neg[0].abs());
    println!(
        "plate 1: corners {:.6e} {:.6e}, stress {:.6e}; plate 2: corners {:.6e} {:.6e}, stress {:.6e}",
        o.tip_u3_corner_pos[0],
        o.tip_u3_corner_neg[0],
        o.root_stress_max[0],
        o.tip_u3_corner_pos[1],
        o.tip_u3_corner_neg[1],
        o.root_stress_max[1]
    );
    assert!(close(o.tip_u3_corner_pos[1], o.tip_u3_corner_neg[0], tip));
    assert!(close(o.tip_u3_corner_neg[1], o.tip_u3_corner_pos[0], tip));
    assert!(close(o.tip_u3[1], o.tip_u3[0], tip));
    // The torque twists the plates: the corners differ.
    assert!((o.tip_u3_corner_pos[0] - o.tip_u3_corner_neg[0]).abs() > 1e-3 * tip);
    assert!(close(
        o.root_stress_max[1],
        o.root_stress_max[0],
        o.root_stress_max[0]
    ));
    assert!(close(
        o.root_strain_max[1],
        o.root_strain_max[0],
        o.root_strain_max[0]
    ));
    let (f, m) = (o.plate_force, o.plate_moment);
    let (fs, ms) = (
        f[0].iter().fold(0.0f64, |a, v| a.max(v.abs())),
        m[0].iter().fold(0.0f64, |a, v| a.max(v.abs())),
    );
    for (i, sign) in [-1.0, 1.0, 1.0].into_iter().enumerate() {
        assert!(close(f[1][i], sign * f[0][i], fs), "F{}: {:?}", i + 1, f);
        assert!(close(m[1][i], -sign * m[0][i], ms), "M{}: {:?}", i + 1, m);
    }
}
