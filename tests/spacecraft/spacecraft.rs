//! FlexSpacecraft's physics against independent numbers: the plates' kinetics against the
//! quadrature of their displacement field, conservation laws of the free system (momenta and
//! energy; with damping, the energy lost is the damping's work), the limits it must reduce to
//! (a huge hub is FlexPlate's prescribed motion, stiff plates are a rigid body, a steady spin
//! holds FlexPlate's steady deflection), FlexPlate driven by the recorded hub motion, and the
//! traditional model's stall and divergence under a spin-up past its first frequency.

use crate::common;

use flexplate::spacecraft::{ExternalLoads, Spacecraft, SpacecraftOutputs, SpacecraftParams};
use flexplate::{Discretization, HubMotion, Params, Plate};

pub(crate) fn norm(v: &[f64; 3]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// The spacecraft of `p` after the pulse of the free-motion checks: torque (0.3, 1, −0.5) N·m
/// and force (2, −1, 3) N on the hub for 0.5 s at steps of `h`, then no loads.
pub(crate) fn after_pulse(p: &SpacecraftParams, h: f64) -> Spacecraft {
    let mut sc = Spacecraft::try_new(p).unwrap();
    sc.set_loads(ExternalLoads {
        torque: [0.3, 1.0, -0.5],
        force: [2.0, -1.0, 3.0],
        ..Default::default()
    })
    .unwrap();
    for _ in 0..(0.5 / h).round() as usize {
        sc.do_step(h).unwrap();
    }
    sc.set_loads(ExternalLoads::default()).unwrap();
    sc
}

/// Each plate's q̇.
pub(crate) fn plate_velocities(sc: &Spacecraft) -> Vec<Vec<f64>> {
    (0..sc.n_plates())
        .map(|k| sc.plate_state(k).v.clone())
        .collect()
}

/// FlexPlate's plate `p` under the paper's Ω = 20 spin-up prescribed at each step of `h` (with
/// its rates, as a master sets them), `steps` steps; `each` reads it after every step.
pub(crate) fn prescribed_spin_up(p: &Params, h: f64, steps: usize, mut each: impl FnMut(&Plate)) {
    let mut plate = Plate::try_new(p).unwrap();
    plate.start_at(0.0, HubMotion::default()).unwrap();
    for k in 0..steps {
        let t = k as f64 * h;
        plate
            .set_hub(HubMotion::paper_spin_up(t, 5.0, 20.0))
            .unwrap();
        plate
            .set_rates(HubMotion::paper_spin_up_rates(t, 5.0, 20.0))
            .unwrap();
        plate.do_step(h).unwrap();
        each(&plate);
    }
}

/// Largest drifts after a torque and force pulse on all three axes (0.5 s), over `t_end` of
/// free motion: each component of the angular and linear momentum relative to its norm, and
/// the total energy relative to itself.
pub(crate) struct Drift {
    pub(crate) angular: f64,
    pub(crate) linear: f64,
    pub(crate) energy: f64,
    /// Largest rise of the energy over its value after the pulse, relative.
    energy_rise: f64,
}

pub(crate) fn free_motion_drift(p: &SpacecraftParams, h: f64, t_end: f64) -> Drift {
    let mut sc = after_pulse(p, h);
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
pub(crate) fn undamped(disc: Discretization, h: f64) -> SpacecraftParams {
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
    // is second order, so the drifts fall 4x from 10 to 5 ms. Measured (angular, linear,
    // energy): 7.3e-6, 8.5e-7, 1.4e-7 at 10 ms; 2.1e-6, 2.3e-7, 2.9e-8 at 5 ms (orders 1.8,
    // 1.9, 2.3); 7.8e-8, 9.4e-9, 1.8e-9 at 1 ms. Bounds about 3x those; the acceptance
    // (1e-4 at 10 ms, 1e-6 at 1 ms) separately. A hub driven by FlexPlate's first-order root
    // loads drifts about 1e-6 at any step: the 1 ms bounds tell it apart.
    let run = |h| free_motion_drift(&undamped(Discretization::FeModes, h), h, 100.0);
    let (coarse, fine) = (run(0.01), run(0.005));
    for (name, c, f, bound) in [
        ("angular momentum", coarse.angular, fine.angular, 2.5e-5),
        ("linear momentum", coarse.linear, fine.linear, 2.5e-6),
        ("energy", coarse.energy, fine.energy, 5e-7),
    ] {
        println!(
            "{name}: drift {c:.3e} at 10 ms, {f:.3e} at 5 ms, rate {:.2}",
            (c / f).log2()
        );
        assert!(c < 1e-4, "{name} at 10 ms: {c:e} (acceptance 1e-4)");
        assert!(c < bound, "{name} at 10 ms: {c:e}");
        let rate = (c / f).log2();
        assert!((1.6..2.6).contains(&rate), "{name}: order {rate}");
    }
    let one_ms = run(0.001);
    println!(
        "1 ms: angular {:.3e}, linear {:.3e}, energy {:.3e}",
        one_ms.angular, one_ms.linear, one_ms.energy
    );
    for (name, d, bound) in [
        ("angular momentum", one_ms.angular, 2.5e-7),
        ("linear momentum", one_ms.linear, 3e-8),
        ("energy", one_ms.energy, 6e-9),
    ] {
        assert!(d < 1e-6, "{name} at 1 ms: {d:e} (acceptance 1e-6)");
        assert!(d < bound, "{name} at 1 ms: {d:e}");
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
    // Measured: no rise (0), a fall of 3.3e-3, the momenta 6.5e-7 and 7.9e-7 (10 ms).
    assert!(d.energy_rise < 1e-12, "{:e}", d.energy_rise);
    assert!(d.energy > 1e-3, "the damping dissipates: {:e}", d.energy);
    assert!(
        d.angular < 2.5e-6 && d.linear < 2.5e-6,
        "{:e} {:e}",
        d.angular,
        d.linear
    );
    // The energy lost is the work of the damping forces, ∫ q̇ᵀ(α m + β K) q̇ dt summed over
    // the plates (from the plates' own states): an independent number.
    let (fall, dissipated) = energy_balance(&damped, h, 20.0);
    let balance = (fall - dissipated).abs() / fall;
    println!("Rayleigh: energy fall {fall:.6e} J, damping work {dissipated:.6e} J ({balance:.1e})");
    // Measured 1.2e-5 of the fall (the trapezoidal sum of the power at the steps' ends: 8e-3).
    assert!(balance < 5e-5, "{balance:e}");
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
    println!(
        "rho 0.7: energy rise {:.3e}; momenta {:.3e} {:.3e}",
        d.energy_rise, d.angular, d.linear
    );
    // Measured: a rise of 2.8e-7, the momenta 1.5e-6 and 8.4e-7.
    assert!(d.energy_rise < 1e-6, "{:e}", d.energy_rise);
    assert!(
        d.angular < 5e-6 && d.linear < 3e-6,
        "{:e} {:e}",
        d.angular,
        d.linear
    );
}

/// After the pulse of [`free_motion_drift`], the fall of the total energy over `t_end` of free
/// motion, and the work of the plates' Rayleigh damping over it, ∫ q̇ᵀ(α m + β K) q̇ dt with
/// each step's mean velocity (the trapezoidal rule's own energy identity for a linear system;
/// q̇ᵀ m q̇ and q̇ᵀ K q̇ from the plates' states).
fn energy_balance(p: &SpacecraftParams, h: f64, t_end: f64) -> (f64, f64) {
    let mut sc = after_pulse(p, h);
    let (alpha, beta) = (p.plate.rayleigh_alpha, p.plate.rayleigh_beta);
    let inertia: Vec<_> = (0..sc.n_plates())
        .map(|k| flexplate::spacecraft::kinetics::PlateInertia::new(sc.plate_system(k)))
        .collect();
    let e0 = sc.outputs().total_energy;
    let (mut work, mut before) = (0.0, plate_velocities(&sc));
    for _ in 0..(t_end / h).round() as usize {
        sc.do_step(h).unwrap();
        let after = plate_velocities(&sc);
        for k in 0..sc.n_plates() {
            let mid: Vec<f64> = before[k]
                .iter()
                .zip(&after[k])
                .map(|(a, b)| 0.5 * (a + b))
                .collect();
            work += h
                * (2.0 * alpha * inertia[k].relative_energy(&mid)
                    + 2.0 * beta * sc.plate_system(k).strain_energy(&mid));
        }
        before = after;
    }
    (e0 - sc.outputs().total_energy, work)
}

/// One plate on a hub of inertia `inertia` under the torque inertia·dω(t) of the paper's
/// Ω = 20 spin-up (with its rate over each step); the outputs after each step.
pub(crate) fn paper_torque_run(
    plate: Params,
    h: f64,
    t_end: f64,
    inertia: f64,
) -> Vec<SpacecraftOutputs> {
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
            ..Default::default()
        })
        .unwrap();
        sc.set_rates(ExternalLoads {
            torque: [0.0, (torque(t + h) - torque(t)) / h, 0.0],
            force: [0.0; 3],
            ..Default::default()
        })
        .unwrap();
        sc.do_step(h).unwrap();
        out.push(sc.outputs());
    }
    out
}

#[test]
fn a_huge_hub_under_the_torque_of_the_paper_spin_up_is_flexplate_under_that_motion() {
    // J = 1e9 kg m², torque J dω(t) of the paper's Ω = 20 spin-up, ramped linearly over each
    // step: the plate's load moves the hub by 1e-9 of it, so the hub's rate is the integral
    // of the ramped torque, off ω(t) by the trapezoidal rule's h²/12 · max|d²ω/dt²| =
    // h²/12 · (Ω/T)(2π/T) = 4.2e-5 rad/s, and the plate's tip is FlexPlate's under the
    // prescribed ω(t) (5.218 cm, docs/VERIFICATION.md; the same step and input derivatives here).
    let h = 0.01;
    let out = paper_torque_run(Params::default(), h, 8.0, 1e9);
    let mut prescribed: f64 = 0.0;
    prescribed_spin_up(&Params::default(), h, 800, |plate| {
        prescribed = prescribed.max(plate.outputs().tip_u3)
    });
    let free = out.iter().fold(0.0f64, |m, o| m.max(o.tip_u3[0]));
    let e = (free - prescribed).abs() / prescribed;
    // The hub's rate against the prescribed ω(t), at each step's end.
    let rate = out.iter().enumerate().fold(0.0f64, |m, (k, o)| {
        let t = (k + 1) as f64 * h;
        m.max((o.omega[1] - HubMotion::paper_spin_up(t, 5.0, 20.0).omega[1]).abs())
    });
    println!(
        "peak tip_u3: free hub {free:.6e}, prescribed {prescribed:.6e} ({e:.2e}); rate off by {rate:.2e} rad/s"
    );
    // Measured: the peaks 2.6e-5 apart, the rate 5.0e-5 rad/s off at most. Bounds 3-4x; the
    // issue's acceptance (0.1 % of the peak) separately.
    assert!(e < 1e-3, "acceptance 0.1 %: {e:e}");
    assert!(e < 1e-4, "{e:e}");
    assert!(rate < 1.5e-4, "the hub follows ω(t): {rate:e}");
}

#[test]
fn stiff_plates_spin_up_like_a_rigid_body_of_the_total_inertia() {
    // E x 1e4: the plates barely deform, so a constant torque spins the system up like a
    // rigid body with the hub's and the plates' inertia about a2: dω2 = τ / (J_hub +
    // 2 ρW((R+L)³ − R³)/3), at hub radius 0 and 0.3 m, and about a3 (where the plates move in
    // their plane: J3 adds each plate's ρLW³/12).
    let h = 0.01;
    let torque = 2.0;
    let t_end = 2.0;
    for (hub_radius, axis) in [(0.0, 1), (0.3, 1), (0.3, 2)] {
        let p = SpacecraftParams {
            plate: Params {
                youngs_modulus: 7e14,
                hub_radius,
                max_internal_step: h,
                ..Default::default()
            },
            ..Default::default()
        };
        let mut sc = Spacecraft::try_new(&p).unwrap();
        let mut loads = ExternalLoads::default();
        loads.torque[axis] = torque;
        sc.set_loads(loads).unwrap();
        for _ in 0..(t_end / h).round() as usize {
            sc.do_step(h).unwrap();
        }
        let pl = &p.plate;
        let (rho, w, r, xt) = (pl.areal_density, pl.width, pl.hub_radius, pl.free_edge_x());
        let mut wing = rho * w * (xt.powi(3) - r.powi(3)) / 3.0;
        if axis == 2 {
            wing += rho * pl.length * w.powi(3) / 12.0;
        }
        let rigid = torque / (p.hub_inertia[axis][axis] + 2.0 * wing) * t_end;
        let got = sc.outputs().omega[axis];
        let e = (got - rigid).abs() / rigid;
        println!(
            "R = {hub_radius}, about a{}: omega {got:.8} against the rigid body's {rigid:.8} ({e:.2e})",
            axis + 1
        );
        // The acceptance 1e-4; measured 3.6e-13, 3.2e-13 and 2.7e-13.
        assert!(e < 1e-4, "acceptance: {e:e}");
        assert!(e < 3e-12, "{e:e}");
    }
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
            ..Default::default()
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
    // A hub comparable to the wings (J = 2.5 kg m²) under a constant torque of 6 N m about
    // a2: the rigid system (J_hub + 2 ρWL³/3 = 5 kg m²) would spin up at 1.2 rad/s². The
    // present model follows that line past 12.57 rad/s (the first frequency, docs/VERIFICATION.md)
    // with its tips stiffened; the traditional one (no Kd) stalls there: its deflection adds
    // inertia about the spin axis with nothing to offset it (docs/SPACECRAFT.md, Checks), the tips
    // grow until the run ends with an error (the tip past the plate length), keeping the state of
    // the step's start.
    let (h, torque, first_frequency) = (0.01, 6.0, 12.57);
    let run = |stiffening: bool, t_end: f64| {
        let p = SpacecraftParams {
            plate: Params {
                dynamic_stiffening: stiffening,
                max_internal_step: h,
                ..Default::default()
            },
            hub_inertia: [[2.5, 0.0, 0.0], [0.0, 2.5, 0.0], [0.0, 0.0, 2.5]],
            ..Default::default()
        };
        let pl = &p.plate;
        let rigid_inertia = 2.5 + 2.0 * pl.areal_density * pl.width * pl.length.powi(3) / 3.0;
        let mut sc = Spacecraft::try_new(&p).unwrap();
        sc.set_loads(ExternalLoads {
            torque: [0.0, torque, 0.0],
            force: [0.0; 3],
            ..Default::default()
        })
        .unwrap();
        // The largest ω2, and the largest departure from the rigid line [rad/s].
        let (mut peak, mut off_rigid) = (0.0f64, 0.0f64);
        for k in 0..(t_end / h).round() as usize {
            let t = (k + 1) as f64 * h;
            if let Err(e) = sc.do_step(h) {
                return (t - h, sc.outputs(), peak, off_rigid, Some(e.to_string()));
            }
            let w = sc.outputs().omega[1];
            peak = peak.max(w);
            off_rigid = off_rigid.max((w - torque * t / rigid_inertia).abs());
        }
        (t_end, sc.outputs(), peak, off_rigid, None)
    };
    let (t, traditional, stall, _, error) = run(false, 15.0);
    println!(
        "traditional: refused at t = {t:.2} s, omega_2 = {:.3} (largest {stall:.3}), tip {:.4}: {error:?}",
        traditional.omega[1], traditional.tip_u3[0]
    );
    let error = error.expect("the traditional model diverges");
    assert!(error.contains("exceeds the plate length"), "{error}");
    assert!(
        traditional.tip_u3[0].abs() <= 1.0,
        "the state of the step's start is kept"
    );
    // Measured: the largest ω2 12.81 rad/s (1.9 % above the first frequency, reached at
    // 13 s), 12.62 at the refusal at 14.21 s, where the rigid line is at 17.1.
    assert!(
        (stall / first_frequency - 1.0).abs() < 0.05,
        "the stall at the first frequency: {stall}"
    );
    assert!(
        (traditional.omega[1] / first_frequency - 1.0).abs() < 0.03,
        "{}",
        traditional.omega[1]
    );
    assert!(
        (13.5..15.0).contains(&t),
        "refused at t = {t} (measured 14.21 s)"
    );
    // The present model to the traditional one's refusal: on the rigid line to within its
    // tips' vibration, which the torque's step starts (measured 0.070 rad/s at most, where the
    // traditional model is 4.5 rad/s below it at its refusal). Beyond about 14 s its spin
    // tumbles: a2 is the intermediate axis of the whole (J1 2.66 < J2 5.0 < J3 5.2 kg m²),
    // and the rigid body's own instability grows ω1, ω3 from round-off (3.5x every 0.5 s
    // at 15 rad/s, as ω sqrt((J2 − J1)(J3 − J2)/(J1 J3)) says), not the plates'.
    let (t, present, _, off_rigid, error) = run(true, t);
    println!(
        "present: t = {t:.2}, omega_2 = {:.3}, tip {:.4}, off the rigid line by {off_rigid:.3} rad/s",
        present.omega[1], present.tip_u3[0]
    );
    assert!(error.is_none(), "{error:?}");
    assert!(off_rigid < 0.2, "off the rigid line by {off_rigid} rad/s");
    assert!(
        present.omega[1] > 16.5,
        "past the first frequency: {}",
        present.omega[1]
    );
}

#[test]
fn a_steady_spin_with_pitched_plates_starts_quiet() {
    // Three plates pitched out of the hub's plane, spinning about a3 from the start: the
    // hub accelerations are zero there and the residual is round-off, which Newton must
    // accept (it once asked for corrections of 1e-18 for ever). The spin is about the axis of
    // symmetry, so it stays steady: ω and the tips hold to the integrator's round-off. The
    // deflection is FlexPlate's k(ω) q = f(ω) of the same mounted plate under the same spin
    // (the plate's motion from Mount::to_plate, a dense solve of FlexPlate's matrices).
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
    let spin = HubMotion {
        omega: p.omega_start,
        ..Default::default()
    };
    let (plate, q) = common::quasi_static(
        &p.plate,
        &flexplate::Mount::of_params(&p.plate).to_plate(&spin),
    );
    let steady: f64 = plate.system().disc.tip_rows[0]
        .iter()
        .zip(&q)
        .map(|(a, b)| a * b)
        .sum();
    let mut sc = Spacecraft::try_new(&p).unwrap();
    let start = sc.outputs();
    for _ in 0..100 {
        sc.do_step(0.01).unwrap();
    }
    let end = sc.outputs();
    let rate = (end.omega[2] - 1.5).abs();
    let starts = (0..3).fold(0.0f64, |m, k| m.max((start.tip_u3[k] - steady).abs()));
    let drift = (0..3).fold(0.0f64, |m, k| {
        m.max((end.tip_u3[k] - start.tip_u3[k]).abs())
    });
    println!(
        "steady tip {steady:.6e} m (FlexPlate); the spacecraft's tips start {starts:.1e} m off and \
         move {drift:.1e} m in 1 s; omega_3 off by {rate:.1e}"
    );
    // The deflection is there (pitched plates bend under the centrifugal load).
    assert!(steady.abs() > 1e-4, "{steady}");
    // Measured: 0, 0 and 0 (the start solves FlexPlate's equations of the mounted plate, and
    // the steady spin of the symmetric system holds bit for bit); bounds at round-off.
    assert!(starts < 1e-12 * steady.abs(), "start {starts:e}");
    assert!(drift < 1e-12 * steady.abs(), "drift {drift:e}");
    assert!(rate < 1e-12, "omega_3 {}", end.omega[2]);
}

/// A reproducible xorshift sequence of numbers in [-1, 1).
struct Random(u64);

impl Random {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }

    fn vector(&mut self, n: usize, scale: f64) -> Vec<f64> {
        (0..n).map(|_| scale * self.next()).collect()
    }

    fn three(&mut self, scale: f64) -> [f64; 3] {
        std::array::from_fn(|_| scale * self.next())
    }
}

fn dot3(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn add(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| a[i] + b[i])
}

fn sub(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| a[i] - b[i])
}

fn scaled(a: &[f64; 3], s: f64) -> [f64; 3] {
    a.map(|x| s * x)
}

fn cross(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The displacement field of one quadrature point of the plate (plate frame, from O_p):
/// ũ = (s, r, u3) and its rates, and the foreshortening G = (G1, G2, 0) and its rates, each
/// G integrated numerically from the slopes (along x from the root, along y from the
/// centreline).
struct FieldPoint {
    /// ρ times the area weight.
    w: f64,
    p: [f64; 3],
    u: [[f64; 3]; 3],
    g: [[f64; 3]; 3],
}

/// The field of the state (q, q̇, q̈) at every Gauss point of the plate; G left 0 when
/// `foreshortening` is false (the traditional model's T).
fn field_points(
    p: &Params,
    field: &common::field::Field,
    [q, qd, qdd]: [&[f64]; 3],
    foreshortening: bool,
) -> Vec<FieldPoint> {
    let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
    // ½∫ w², ∫ w ẇ, ∫ (ẇ² + w ẅ) of a slope w along `points`.
    let g_of = |points: &[(f64, f64)], slope: &dyn Fn(f64) -> Vec<f64>| -> [f64; 3] {
        let mut g = [0.0; 3];
        for &(s, ws) in points {
            let row = slope(s);
            let (a, b, c) = (dot(&row, q), dot(&row, qd), dot(&row, qdd));
            g[0] += ws * 0.5 * a * a;
            g[1] += ws * a * b;
            g[2] += ws * (b * b + a * c);
        }
        g
    };
    field
        .area_points()
        .into_iter()
        .map(|(x, y, wa)| {
            let rows = field.rows(x, y);
            let of = |x: &[f64]| [dot(&rows.n1, x), dot(&rows.n2, x), dot(&rows.n3, x)];
            let mut g = [[0.0; 3]; 3];
            if foreshortening {
                let g1 = g_of(&field.along_from_root(x), &|xi| field.rows(xi, y).n3x);
                let g2 = g_of(&field.across_from_centreline(y), &|eta| {
                    field.rows(x, eta).n3y
                });
                for k in 0..3 {
                    g[k] = [g1[k], g2[k], 0.0];
                }
            }
            FieldPoint {
                w: p.areal_density * wa,
                p: [x, y, 0.0],
                u: [of(q), of(qd), of(qdd)],
                g,
            }
        })
        .collect()
}

/// The plate's kinetic quantities by quadrature of the field, plate frame, about O_p: T kept
/// to second order in the deformation (the paper's T), and the exact T, at the plate-frame
/// velocity of O_p `v` and angular velocity `w`.
struct Quadrature(Vec<FieldPoint>);

impl Quadrature {
    /// ½∫ρ|V|², V = V0 + V1 + V2 with V0 = v + ω × p, V1 = ω × ũ + ũ̇ (first order) and
    /// V2 = −(ω × G + Ġ) (second order): `exact` the whole square, else its terms to second
    /// order, |V0|² + 2 V0·V1 + |V1|² + 2 V0·V2.
    fn kinetic_energy(&self, v: &[f64; 3], w: &[f64; 3], exact: bool) -> f64 {
        let mut t = 0.0;
        for f in &self.0 {
            let v0 = add(v, &cross(w, &f.p));
            let v1 = add(&cross(w, &f.u[0]), &f.u[1]);
            let v2 = scaled(&add(&cross(w, &f.g[0]), &f.g[1]), -1.0);
            let square = if exact {
                let total = add(&add(&v0, &v1), &v2);
                dot3(&total, &total)
            } else {
                dot3(&v0, &v0) + 2.0 * dot3(&v0, &v1) + dot3(&v1, &v1) + 2.0 * dot3(&v0, &v2)
            };
            t += 0.5 * f.w * square;
        }
        t
    }

    /// S + U = ∫ρ (p + u) and its first two rates (u = ũ − G).
    fn first_moment(&self) -> [[f64; 3]; 3] {
        let mut m = [[0.0; 3]; 3];
        for f in &self.0 {
            for (k, mk) in m.iter_mut().enumerate() {
                let u = sub(&f.u[k], &f.g[k]);
                let value = if k == 0 { add(&f.p, &u) } else { u };
                *mk = add(mk, &scaled(&value, f.w));
            }
        }
        m
    }

    /// J' = ∫ρ (|p+u|² I − (p+u)(p+u)ᵀ) to second order (the ũ ⊗ ũ part without G), and its
    /// rate.
    fn inertia(&self) -> [[[f64; 3]; 3]; 2] {
        let mut j = [[[0.0; 3]; 3]; 2];
        // a·b I − (a bᵀ + b aᵀ)/2 twice over symmetric pairs: the bilinear form of the tensor.
        let form = |a: &[f64; 3], b: &[f64; 3]| -> [[f64; 3]; 3] {
            std::array::from_fn(|k| {
                std::array::from_fn(|l| {
                    (if k == l { dot3(a, b) } else { 0.0 }) - 0.5 * (a[k] * b[l] + b[k] * a[l])
                })
            })
        };
        for f in &self.0 {
            let (u, ud) = (sub(&f.u[0], &f.g[0]), sub(&f.u[1], &f.g[1]));
            let (ul, udl) = (&f.u[0], &f.u[1]);
            let terms = [
                [
                    form(&f.p, &f.p),
                    form(&f.p, &u),
                    form(&f.p, &u),
                    form(ul, ul),
                ],
                [
                    form(&f.p, &ud),
                    form(&f.p, &ud),
                    form(ul, udl),
                    form(udl, ul),
                ],
            ];
            for (jk, t) in j.iter_mut().zip(terms) {
                for m in t {
                    for k in 0..3 {
                        for l in 0..3 {
                            jk[k][l] += f.w * m[k][l];
                        }
                    }
                }
            }
        }
        j
    }

    /// h = ∫ρ (p + u) × u̇ to second order (p × u̇ + ũ × ũ̇), and its rate (p × ü + ũ × ũ̈).
    fn relative_momentum(&self) -> [[f64; 3]; 2] {
        let mut h = [[0.0; 3]; 2];
        for f in &self.0 {
            let ud = sub(&f.u[1], &f.g[1]);
            let udd = sub(&f.u[2], &f.g[2]);
            let a = add(&cross(&f.p, &ud), &cross(&f.u[0], &f.u[1]));
            let b = add(&cross(&f.p, &udd), &cross(&f.u[0], &f.u[2]));
            h[0] = add(&h[0], &scaled(&a, f.w));
            h[1] = add(&h[1], &scaled(&b, f.w));
        }
        h
    }
}

/// The largest relative difference of `a` from `b`, relative to the largest |b|.
fn worst(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
        / scale
}

fn flat(m: &[[f64; 3]; 3]) -> Vec<f64> {
    m.iter().flatten().copied().collect()
}

/// The agreement of the kinetics with the quadrature for the plate `p` mounted by its
/// mount_* parameters, at a random state: the largest relative differences of T, of P and H
/// (central differences of the quadrature T in the hub's v and ω), of S + U with its rates,
/// of J' and J̇', of h and ḣ; and the exact T's departure from the kinetics' T at the state
/// at 1/16 and 1/32 of it (third order: the ratio is about 8; the fourth-order part shows at
/// larger states).
fn kinetics_against_quadrature(p: &Params, cells: (usize, usize), seed: u64) -> [f64; 8] {
    use flexplate::spacecraft::kinetics::{FrameMotion, PlateInertia};
    let plate = Plate::try_new(p).unwrap();
    let sys = plate.system();
    let field = common::field::Field::of(p, cells);
    assert_eq!(field.n, sys.n());
    let mut rng = Random(seed);
    // A deflection of centimetres (slopes of some 0.05), rates of decimetres a second.
    let (q, qd, qdd) = (
        rng.vector(sys.n(), 0.02),
        rng.vector(sys.n(), 0.2),
        rng.vector(sys.n(), 2.0),
    );
    let (v, w) = (rng.three(1.0), rng.three(1.5));
    let mount = flexplate::Mount::of_params(p);
    let in_plate = |v: &[f64; 3], w: &[f64; 3]| {
        let hub = HubMotion {
            omega: *w,
            ..Default::default()
        };
        (mount.velocity_to_plate(w, v), mount.to_plate(&hub).omega)
    };
    let stiffening = p.dynamic_stiffening;
    let quad = Quadrature(field_points(p, &field, [&q, &qd, &qdd], stiffening));
    let inertia = PlateInertia::new(sys);
    let mut scratch = inertia.scratch(sys.n());
    let mut kin = inertia.kinetics(sys, &mut scratch, [&q, &qd, &qdd], false);
    kin.relative_energy = inertia.relative_energy(&qd);
    let (vb, wb) = in_plate(&v, &w);
    let frame = FrameMotion {
        velocity: vb,
        omega: wb,
        ..Default::default()
    };
    let t_kin = kin.kinetic_energy(&frame);
    let t_quad = |v: &[f64; 3], w: &[f64; 3]| {
        let (vb, wb) = in_plate(v, w);
        quad.kinetic_energy(&vb, &wb, false)
    };
    let t = t_quad(&v, &w);
    // T is quadratic in (v, ω): central differences of any step are exact to round-off.
    let e = 0.1;
    let gradient = |of_v: bool| -> [f64; 3] {
        std::array::from_fn(|i| {
            let (mut plus, mut minus) = ((v, w), (v, w));
            let (a, b) = if of_v {
                (&mut plus.0, &mut minus.0)
            } else {
                (&mut plus.1, &mut minus.1)
            };
            a[i] += e;
            b[i] -= e;
            (t_quad(&plus.0, &plus.1) - t_quad(&minus.0, &minus.1)) / (2.0 * e)
        })
    };
    let (pm, hm) = mount.wrench_to_hub(&kin.linear_momentum(&frame), &kin.angular_momentum(&frame));
    let momenta = worst(
        &[gradient(true), gradient(false)].concat(),
        &[pm, hm].concat(),
    );
    let s = quad.first_moment();
    let first = worst(
        &s.concat(),
        &[
            kin.first_moment,
            kin.first_moment_rate,
            kin.first_moment_accel,
        ]
        .concat(),
    );
    let [j, jd] = quad.inertia();
    let inertia_error =
        worst(&flat(&j), &flat(&kin.inertia)).max(worst(&flat(&jd), &flat(&kin.inertia_rate)));
    let [h, hd] = quad.relative_momentum();
    let h_error = worst(&h, &kin.relative_momentum).max(worst(&hd, &kin.relative_momentum_rate));
    // The exact T departs from the second-order one at third order in the deformation.
    let mut exact_gap = |scale: f64| {
        let (qs, qds) = (
            q.iter().map(|x| scale * x).collect::<Vec<_>>(),
            qd.iter().map(|x| scale * x).collect::<Vec<_>>(),
        );
        let exact = Quadrature(field_points(p, &field, [&qs, &qds, &qdd], stiffening));
        let mut k = inertia.kinetics(sys, &mut scratch, [&qs, &qds, &qdd], false);
        k.relative_energy = inertia.relative_energy(&qds);
        (exact.kinetic_energy(&vb, &wb, true) - k.kinetic_energy(&frame)).abs() / t
    };
    // The deformation's second-order share of T, for scale: T less its value at q = q̇ = 0
    // and its first-order part.
    let rigid = Quadrature(field_points(p, &field, [&vec![0.0; q.len()]; 3], false));
    let t_rigid = rigid.kinetic_energy(&vb, &wb, false);
    let (neg, negd): (Vec<f64>, Vec<f64>) = (
        q.iter().map(|x| -x).collect(),
        qd.iter().map(|x| -x).collect(),
    );
    let t_minus = Quadrature(field_points(p, &field, [&neg, &negd, &qdd], stiffening))
        .kinetic_energy(&vb, &wb, false);
    let second_order = 0.5 * (t + t_minus) - t_rigid;
    println!(
        "{:?} stiffening {stiffening}: T = {t:.6} J (second-order share {second_order:.3e} J), \
         |T_kinetics - T_quadrature| = {:.1e} J",
        p.discretization,
        (t_kin - t).abs()
    );
    [
        (t_kin - t).abs() / second_order.abs(),
        momenta,
        first,
        inertia_error,
        h_error,
        exact_gap(1.0 / 16.0),
        exact_gap(1.0 / 32.0),
        second_order.abs() / t,
    ]
}

#[test]
fn the_kinetics_are_those_of_the_displacement_field_by_quadrature() {
    // T = ½∫ρ|v_p + ω × (p + u) + u̇|² dA by Gauss quadrature of the displacement field (u from
    // the shape functions, G1 and G2 integrated numerically along x from the root and along y
    // from the centreline: none of the kinetics' matrices), to second order in the
    // deformation, against the kinetics' T at a random state; P and H by central differences
    // of the quadrature T in the hub's v and ω against the kinetics' momenta moved to O; and
    // the terms the loads use (S + U, U̇, Ü, J', J̇', h, ḣ) directly. A plate off O, yawed,
    // pitched and rolled, with a hub radius: finite elements (4×2) and assumed modes, present
    // and traditional.
    let mounted = Params {
        hub_radius: 0.2,
        mount_position_1: 0.3,
        mount_position_2: -0.15,
        mount_position_3: 0.1,
        mount_yaw: 0.4,
        mount_pitch: 0.25,
        mount_roll: -0.1,
        ..Default::default()
    };
    // Measured (this state): finite elements, whose quadrature is exact, 0 in T and at most
    // 3.3e-15 elsewhere (round-off); assumed modes 3.9e-11 of T's second-order share and
    // 2.0e-11 in J', the error of the basis's own integration of its matrices (1e-10 of the
    // largest entry, modes::RADIANS_PER_CELL; 24 × 8 cells here, and 48 × 16 change nothing).
    let cases = [
        (Discretization::FiniteElements, (0, 0), 3e-14),
        (Discretization::AssumedModes, (24, 8), 2e-10),
    ];
    for (disc, cells, bound) in cases {
        for stiffening in [true, false] {
            let p = Params {
                discretization: disc,
                dynamic_stiffening: stiffening,
                n_elements_length: 4,
                n_elements_width: 2,
                ..mounted.clone()
            };
            let [t, momenta, first, inertia, h, gap, gap_half, share] =
                kinetics_against_quadrature(&p, cells, 0x2545_F491_4F6C_DD1D);
            println!(
                "  T {t:.1e} of its second-order share ({share:.1e} of T), P and H {momenta:.1e}, \
                 S + U and rates {first:.1e}, J' and rate {inertia:.1e}, h and rate {h:.1e}; \
                 exact T {gap:.2e} of T off, {gap_half:.2e} at half the state ({:.1})",
                gap / gap_half
            );
            for (name, e) in [
                ("T", t),
                ("P, H", momenta),
                ("S + U", first),
                ("J'", inertia),
                ("h", h),
            ] {
                assert!(e < bound, "{disc:?} {stiffening}: {name} {e:e}");
            }
            // The second-order share is large enough for the comparison to see it.
            assert!(share > 1e-4, "{share:e}");
            if stiffening {
                // The exact T differs at third order (the dropped ũ × Ġ, G ⊗ ũ, ...): measured
                // ratios 9.5 (elements) and 8.7 (modes) at 1/16 and 1/32 of the state (a
                // missing second-order term would give 4).
                let ratio = gap / gap_half;
                assert!((7.0..11.0).contains(&ratio), "order: {ratio}");
            } else {
                // Without G the displacement is linear in q and T exactly quadratic
                // (measured 1e-16 and 6e-15 of T).
                assert!(gap < bound * share, "traditional, exact T: {gap:e}");
            }
        }
    }
}
