//! exploratory (to be formalized)
use flexplate::Params;
use flexplate::spacecraft::{ExternalLoads, Spacecraft, SpacecraftParams};

fn norm(v: &[f64; 3]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

fn invariants_run(h: f64, t_end: f64, rho: f64) -> (f64, f64, f64) {
    let p = SpacecraftParams {
        plate: Params { spectral_radius: rho, max_internal_step: h, ..Default::default() },
        ..Default::default()
    };
    let mut sc = Spacecraft::try_new(&p).unwrap();
    let pulse = ExternalLoads { torque: [0.3, 1.0, -0.5], force: [2.0, -1.0, 3.0] };
    sc.set_loads(pulse).unwrap();
    let n_pulse = (0.5 / h).round() as usize;
    for _ in 0..n_pulse { sc.do_step(h).unwrap(); }
    sc.set_loads(ExternalLoads::default()).unwrap();
    let o0 = sc.outputs();
    let n = (t_end / h).round() as usize;
    let (mut dl, mut dp, mut de) = (0.0f64, 0.0f64, 0.0f64);
    for _ in 0..n {
        sc.do_step(h).unwrap();
        let o = sc.outputs();
        for i in 0..3 {
            dl = dl.max((o.angular_momentum[i] - o0.angular_momentum[i]).abs() / norm(&o0.angular_momentum));
            dp = dp.max((o.linear_momentum[i] - o0.linear_momentum[i]).abs() / norm(&o0.linear_momentum));
        }
        de = de.max((o.total_energy - o0.total_energy).abs() / o0.total_energy.abs());
    }
    println!("h {h}: L {:?} |L| {:.4e}; P {:?}; E {:.4e}; tips {:?}; stats {:?}", o0.angular_momentum, norm(&o0.angular_momentum), o0.linear_momentum, o0.total_energy, sc.outputs().tip_u3, sc.stats);
    (dl, dp, de)
}

#[test]
fn explore_invariants() {
    for h in [0.01, 0.005] {
        let (dl, dp, de) = invariants_run(h, 5.0, 1.0);
        println!("h {h}: drift L {dl:.3e} P {dp:.3e} E {de:.3e}");
    }
}
