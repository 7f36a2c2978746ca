//! FlexSpacecraft's physics against independent numbers: conservation laws of the free
//! system (momenta and energy), the limits it must reduce to (a huge hub is FlexPlate's
//! prescribed motion, stiff plates are a rigid body), FlexPlate driven by the recorded hub
//! motion, and the traditional model's divergence under a spin-up past its first frequency.

use flexplate::spacecraft::{ExternalLoads, Spacecraft, SpacecraftOutputs, SpacecraftParams};
use flexplate::{Discretization, HubMotion, Params, Plate};

fn norm(v: &[f64; 3]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// Largest drifts after a torque and force pulse on all three axes (0.5 s), over `t_end` of
/// free motion: each component of the angular and linear momentum relative to its norm, and
/// the total energy relative to itself.
struct Drift {
    angular: f64,
    linear: f64,
    energy: f64,
    /// Largest rise of the energy over its value after the pulse, relative.
    energy_rise: f64,
}

fn free_motion_drift(p: &SpacecraftParams, h: f64, t_end: f64) -> Drift {
    let mut sc = Spacecraft::try_new(p).unwrap();
    let pulse = ExternalLoads {
        torque: [0.3, 1.0, -0.5],
        force: [2.0, -1.0, 3.0],
    };
    sc.set_loads(pulse).unwrap();
    for _ in 0..(0.5 / h).round() as usize {
        sc.do_step(h).unwrap();
    }
    sc.set_loads(ExternalLoads::default()).unwrap();
    let o0 = sc.outputs();
    let (l0, p0) = (norm(&o0.angular_momentum), norm(&o0.linear_momentum));
    let mut d = Drift {
        angular: 0.0,
        linear: 0.0,
        energy: 0.0,
        energy_rise: 0.0,
    };
    for _ in 0..(t_end / h).round() as usize {
        sc.do_step(h).unwrap();
        let o = sc.outputs();
        for i in 0..3 {
            d.angular = d
                .angular
                .max((o.angular_momentum[i] - o0.angular_momentum[i]).abs() / l0);
            d.linear = d
                .linear
                .max((o.linear_momentum[i] - o0.linear_momentum[i]).abs() / p0);
        }
        let e = (o.total_energy - o0.total_energy) / o0.total_energy;
        d.energy = d.energy.max(e.abs());
        d.energy_rise = d.energy_rise.max(e);
    }
    d
}

/// Two wings, undamped, the trapezoidal rule (ρ∞ = 1), on `disc`.
fn undamped(disc: Discretization, h: f64) -> SpacecraftParams {
    SpacecraftParams {
        plate: Params {
            discretization: disc,
            spectral_radius: 1.0,
            max_internal_step: h,
            ..Default::default()
        },
        ..Default::default()
    }
}

#[test]
fn momenta_and_energy_of_the_free_system_are_conserved_to_second_order() {
    // fe_modes (15 coordinates a plate), 100 s of free tumbling after the pulse. The scheme
    // is second order, so the drifts fall 4x from 10 to 5 ms; the bounds are 1e-4 at
    // 10 ms and 1e-6 at 1 ms over 100 s.
    let run = |h| free_motion_drift(&undamped(Discretization::FeModes, h), h, 100.0);
    let (coarse, fine) = (run(0.01), run(0.005));
    for (name, c, f) in [
        ("angular momentum", coarse.angular, fine.angular),
        ("linear momentum", coarse.linear, fine.linear),
        ("energy", coarse.energy, fine.energy),
    ] {
        println!(
            "{name}: drift {c:.3e} at 10 ms, {f:.3e} at 5 ms, rate {:.2}",
            (c / f).log2()
        );
        assert!(c < 1e-4, "{name} at 10 ms: {c:e} (acceptance 1e-4)");
        let rate = (c / f).log2();
        assert!((1.6..2.6).contains(&rate), "{name}: order {rate}");
    }
    let one_ms = run(0.001);
    println!(
        "1 ms: angular {:.3e}, linear {:.3e}, energy {:.3e}",
        one_ms.angular, one_ms.linear, one_ms.energy
    );
    for (name, d) in [
        ("angular momentum", one_ms.angular),
        ("linear momentum", one_ms.linear),
        ("energy", one_ms.energy),
    ] {
        assert!(d < 1e-6, "{name} at 1 ms: {d:e} (acceptance 1e-6)");
    }
}

#[test]
fn the_full_finite_element_spacecraft_conserves_them_too() {
    // The default 8x4 plates for 5 s of free motion: measured 8.1e-7, 8.5e-7 and 8.9e-8 at
    // 10 ms (2.0e-7, 2.3e-7, 2.3e-8 at 5 ms: second order). Bounds 3x the measurement.
    let h = 0.01;
    let d = free_motion_drift(&undamped(Discretization::FiniteElements, h), h, 5.0);
    println!(
        "FE 10 ms: angular {:.3e}, linear {:.3e}, energy {:.3e}",
        d.angular, d.linear, d.energy
    );
    assert!(d.angular < 2.5e-6 && d.linear < 2.5e-6 && d.energy < 3e-7);
}

#[test]
fn damping_never_adds_energy_and_the_momenta_stay_conserved() {
    // Rayleigh damping: the energy falls (it may not rise beyond round-off); generalized-α
    // with ρ∞ = 0.7 may wander at the scheme's error but must not grow. The momenta are
    // unaffected by internal damping.
    let h = 0.01;
    let damped = SpacecraftParams {
        plate: Params {
            discretization: Discretization::FeModes,
            rayleigh_alpha: 0.05,
            rayleigh_beta: 1e-4,
            spectral_radius: 1.0,
            max_internal_step: h,
            ..Default::default()
        },
        ..Default::default()
    };
    let d = free_motion_drift(&damped, h, 20.0);
    println!(
        "Rayleigh: energy rise {:.3e}, fall {:.3e}; momenta {:.3e} {:.3e}",
        d.energy_rise, d.energy, d.angular, d.linear
    );
    assert!(d.energy_rise < 1e-12, "{:e}", d.energy_rise);
    assert!(d.energy > 1e-3, "the damping dissipates: {:e}", d.energy);
    assert!(d.angular < 1e-4 && d.linear < 1e-4);
    let alpha = SpacecraftParams {
        plate: Params {
            spectral_radius: 0.7,
            rayleigh_alpha: 0.0,
            rayleigh_beta: 0.0,
            ..damped.plate.clone()
        },
        ..damped.clone()
    };
    let d = free_motion_drift(&alpha, h, 20.0);
    println!("rho 0.7: energy rise {:.3e}", d.energy_rise);
    assert!(d.energy_rise < 1e-6, "{:e}", d.energy_rise);
    assert!(d.angular < 1e-4 && d.linear < 1e-4);
}

/// One plate on a hub of inertia `inertia` under the torque inertia·dω(t) of the paper's
/// Ω = 20 spin-up (with its rate over each step); the outputs after each step.
fn paper_torque_run(plate: Params, h: f64, t_end: f64, inertia: f64) -> Vec<SpacecraftOutputs> {
    let p = SpacecraftParams {
        plate,
        hub_mass: 1e9,
        hub_inertia: [
            [inertia, 0.0, 0.0],
            [0.0, inertia, 0.0],
            [0.0, 0.0, inertia],
        ],
        n_plates: 1,
        omega_start: [0.0; 3],
    };
    let mut sc = Spacecraft::try_new(&p).unwrap();
    let mut out = Vec::new();
    for k in 0..(t_end / h).round() as usize {
        let t = k as f64 * h;
        let torque = |t| inertia * HubMotion::paper_spin_up(t, 5.0, 20.0).domega[1];
        sc.set_loads(ExternalLoads {
            torque: [0.0, torque(t), 0.0],
            force: [0.0; 3],
        })
        .unwrap();
        sc.set_rates(ExternalLoads {
            torque: [0.0, (torque(t + h) - torque(t)) / h, 0.0],
            force: [0.0; 3],
        })
        .unwrap();
        sc.do_step(h).unwrap();
        out.push(sc.outputs());
    }
    out
}

#[test]
fn a_huge_hub_under_the_torque_of_the_paper_spin_up_is_flexplate_under_that_motion() {
    // J = 1e9 kg m², torque J dω(t) of the paper's Ω = 20 spin-up: the hub follows ω(t) to
    // 1e-9 of the plate's load, so the plate's tip is FlexPlate's under the prescribed ω(t)
    // (5.218 cm, SPEC; the same step and input derivatives here).
    let h = 0.01;
    let out = paper_torque_run(Params::default(), h, 8.0, 1e9);
    let mut plate = Plate::try_new(&Params::default()).unwrap();
    plate.start_at(0.0, HubMotion::default()).unwrap();
    let mut prescribed: f64 = 0.0;
    for k in 0..800 {
        let t = k as f64 * h;
        plate
            .set_hub(HubMotion::paper_spin_up(t, 5.0, 20.0))
            .unwrap();
        plate
            .set_rates(HubMotion::paper_spin_up_rates(t, 5.0, 20.0))
            .unwrap();
        plate.do_step(h).unwrap();
        prescribed = prescribed.max(plate.outputs().tip_u3);
    }
    let free = out.iter().fold(0.0f64, |m, o| m.max(o.tip_u3[0]));
    let e = (free - prescribed).abs() / prescribed;
    println!("peak tip_u3: free hub {free:.6e}, prescribed {prescribed:.6e} ({e:.2e})");
    assert!(e < 1e-3, "acceptance 0.1 %: {e:e}");
    let w = out.last().unwrap().omega[1];
    assert!((w - 20.0).abs() < 1e-3, "the hub reached Ω: {w}");
}

#[test]
fn stiff_plates_spin_up_like_a_rigid_body_of_the_total_inertia() {
    // E x 1e4: the plates barely deform, so a constant torque spins the system up like a
    // rigid body with the hub's and the plates' inertia about a2: dω2 = τ / (J_hub + 2 ρWL³/3).
    let h = 0.01;
    let p = SpacecraftParams {
        plate: Params {
            youngs_modulus: 7e14,
            max_internal_step: h,
            ..Default::default()
        },
        ..Default::default()
    };
    let mut sc = Spacecraft::try_new(&p).unwrap();
    let torque = 2.0;
    sc.set_loads(ExternalLoads {
        torque: [0.0, torque, 0.0],
        force: [0.0; 3],
    })
    .unwrap();
    let t_end = 2.0;
    for _ in 0..(t_end / h).round() as usize {
        sc.do_step(h).unwrap();
    }
    let pl = &p.plate;
    let wing = pl.areal_density * pl.width * pl.length.powi(3) / 3.0;
    let rigid = torque / (p.hub_inertia[1][1] + 2.0 * wing) * t_end;
    let w = sc.outputs().omega[1];
    let e = (w - rigid).abs() / rigid;
    println!("omega_2 {w:.8} against the rigid body's {rigid:.8} ({e:.2e})");
    assert!(e < 1e-4, "{e:e}");
}

#[test]
fn flexplate_driven_by_the_recorded_hub_motion_gives_the_same_tip() {
    // One wing on a light hub (J = 2 kg m², comparable to the wing's 1.25) under a 2 s torque
    // pulse about a2: the hub's recorded ω, dω and a0 (each step's start and end values, as
    // input and rate) drive FlexPlate; its tip_u3 follows the free hub's to round-off (the
    // issue's acceptance: 0.2 % of the peak), since the plate equations inside are FlexPlate's.
    let h = 0.001;
    let p = SpacecraftParams {
        plate: Params {
            max_internal_step: h,
            ..Default::default()
        },
        hub_mass: 1e9,
        hub_inertia: [[2.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 2.0]],
        n_plates: 1,
        omega_start: [0.0; 3],
    };
    let mut sc = Spacecraft::try_new(&p).unwrap();
    let steps = (3.0 / h).round() as usize;
    // The hub motion at the start of each step (after the torque's jump) and at its end.
    let (mut starts, mut ends, mut tips) = (Vec::new(), Vec::new(), Vec::new());
    for k in 0..steps {
        let t = k as f64 * h;
        let torque = if t < 2.0 { 1.0 } else { 0.0 };
        sc.set_loads(ExternalLoads {
            torque: [0.0, torque, 0.0],
            force: [0.0; 3],
        })
        .unwrap();
        starts.push(motion_of(&sc.outputs()));
        sc.do_step(h).unwrap();
        let o = sc.outputs();
        ends.push(motion_of(&o));
        tips.push(o.tip_u3[0]);
    }
    let mut plate = Plate::try_new(&p.plate).unwrap();
    plate.start_at(0.0, starts[0]).unwrap();
    let mut worst: f64 = 0.0;
    let peak = tips.iter().fold(0.0f64, |m, t| m.max(t.abs()));
    for k in 0..steps {
        plate.set_hub(starts[k]).unwrap();
        let rate = |a: [f64; 3], b: [f64; 3]| std::array::from_fn(|i| (b[i] - a[i]) / h);
        let (m0, m1) = (starts[k], ends[k]);
        plate
            .set_rates(HubMotion {
                omega: rate(m0.omega, m1.omega),
                domega: rate(m0.domega, m1.domega),
                accel: rate(m0.accel, m1.accel),
            })
            .unwrap();
        plate.do_step(h).unwrap();
        worst = worst.max((plate.outputs().tip_u3 - tips[k]).abs());
    }
    println!(
        "tip peak {peak:.4e} m, largest difference {worst:.3e} m ({:.2e})",
        worst / peak
    );
    assert!(worst < 2e-3 * peak, "acceptance 0.2 %: {:e}", worst / peak);
    assert!(worst < 1e-9 * peak, "{:e}", worst / peak);
}

fn motion_of(o: &SpacecraftOutputs) -> HubMotion {
    HubMotion {
        omega: o.omega,
        domega: o.domega,
        accel: o.accel,
    }
}

#[test]
fn the_traditional_model_diverges_under_a_spin_up_past_its_first_frequency() {
    // A hub comparable to the wings (J = 2.5 kg m²) under a constant torque about a2: the
    // present model spins up past 12.57 rad/s with its tips stiffened; the traditional one
    // (no Kd) softens, its deflection grows without bound and the run ends with an error
    // (the tip past the plate length), keeping the state of the step's start.
    let h = 0.01;
    let run = |stiffening: bool| {
        let p = SpacecraftParams {
            plate: Params {
                dynamic_stiffening: stiffening,
                max_internal_step: h,
                ..Default::default()
            },
            hub_inertia: [[2.5, 0.0, 0.0], [0.0, 2.5, 0.0], [0.0, 0.0, 2.5]],
            ..Default::default()
        };
        let mut sc = Spacecraft::try_new(&p).unwrap();
        sc.set_loads(ExternalLoads {
            torque: [0.0, 6.0, 0.0],
            force: [0.0; 3],
        })
        .unwrap();
        for k in 0..(15.0 / h) as usize {
            if let Err(e) = sc.do_step(h) {
                return (k as f64 * h, sc.outputs(), Some(e.to_string()));
            }
        }
        (15.0, sc.outputs(), None)
    };
    let (t, present, error) = run(true);
    println!(
        "present: t = {t}, omega_2 = {:.3}, tip {:.4}",
        present.omega[1], present.tip_u3[0]
    );
    assert!(error.is_none(), "{error:?}");
    assert!(
        present.omega[1] > 15.0,
        "past the first frequency: {}",
        present.omega[1]
    );
    let (t, traditional, error) = run(false);
    println!(
        "traditional: t = {t}, omega_2 = {:.3}, tip {:.4}: {error:?}",
        traditional.omega[1], traditional.tip_u3[0]
    );
    let error = error.expect("the traditional model diverges");
    assert!(error.contains("exceeds the plate length"), "{error}");
    assert!(
        traditional.tip_u3[0].abs() <= 1.0,
        "the state of the step's start is kept"
    );
}

#[test]
fn a_steady_spin_with_pitched_plates_starts_quiet() {
    // Three plates pitched out of the hub's plane, spinning about a3 from the start: the
    // hub accelerations are zero there and the residual is round-off, which Newton must
    // accept (it once asked for corrections of 1e-18 for ever). The spin is about the axis of
    // symmetry, so it stays steady: ω and the tips hold to the integrator's round-off.
    let p = SpacecraftParams {
        plate: Params {
            discretization: Discretization::FeModes,
            mount_pitch: 0.2,
            ..Default::default()
        },
        n_plates: 3,
        omega_start: [0.0, 0.0, 1.5],
        ..Default::default()
    };
    let mut sc = Spacecraft::try_new(&p).unwrap();
    let start = sc.outputs();
    for _ in 0..100 {
        sc.do_step(0.01).unwrap();
    }
    let end = sc.outputs();
    assert!(
        (end.omega[2] - 1.5).abs() < 1e-9,
        "omega_3 {}",
        end.omega[2]
    );
    assert!(
        start.tip_u3[0].abs() > 1e-6,
        "the plates deflect under the spin"
    );
    for k in 0..3 {
        let drift = (end.tip_u3[k] - start.tip_u3[k]).abs();
        assert!(
            drift < 1e-6 * start.tip_u3[0].abs(),
            "tip {k} moved by {drift:e}"
        );
    }
}
