//! FlexSpacecraft's step against FlexPlate's, in the same run (interleaved rounds, best of
//! five): two 8×4 plates at the paper's 10 ms steps against one FlexPlate plate under the same
//! hub motion, and fe_modes (two plates) at 1 ms steps as real-time factor. The spacecraft is
//! driven by a torque that spins it up like the paper's Ω = 20 case; FlexPlate by that motion.
//!
//! Then fe_modes (two plates, 1 ms) through the FMI 2 C API as a rig drives it: each step
//! fmi2SetReal of torque_2, fmi2DoStep and fmi2GetReal of every output or of the few a
//! controller reads (attitude_q0..3, omega_1..3, tip_u3_1..2).
//!
//! Then the Newton's counts (residuals a step and a jump, corrections, Jacobians) over a 30°
//! slew about a2 flown by a PD controller, for both.
//!
//! `cargo bench --bench spacecraft` prints the table (`-- --counts`: the counts alone);
//! `spacecraft --profile all|few [runs]`
//! runs only `runs` (default 1) seconds of the C-API loop for valgrind
//! (scripts/count_instructions.sh --hil); `spacecraft --profile
//! fe|plate|same|modes|modes_same|slew_fe|slew_modes` only the 10 s of the FE spacecraft, of
//! the FE plate, of both with the plate under the spacecraft's motion, of the fe_modes
//! spacecraft, of it and the fe_modes plate under its motion, or the 20 s slew of either.

#[path = "../tests/capi/mod.rs"]
mod capi;

use capi::{Fmu, OK};
use flexplate::fmi2::ffi::*;
use flexplate::spacecraft::{ExternalLoads, Spacecraft, SpacecraftParams};
use flexplate::variables::{Causality, flexspacecraft};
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

/// Seconds per step of the spacecraft under the spin-up torque, and the hub motion plate 1
/// sees at each step's start (plate frame, after the input jump).
fn time_spacecraft(plate: &Params, h: f64) -> (f64, flexplate::spacecraft::Stats, Vec<HubMotion>) {
    let mut sc = spacecraft(plate);
    let steps = (DURATION / h).round() as usize;
    let mut motions = Vec::with_capacity(steps);
    let start = Instant::now();
    for k in 0..steps {
        let t = k as f64 * h;
        let torque = HUB_INERTIA * HubMotion::paper_spin_up(t, 5.0, 20.0).domega[1];
        sc.set_loads(ExternalLoads {
            torque: [0.0, torque, 0.0],
            force: [0.0; 3],
            ..Default::default()
        })
        .unwrap();
        motions.push(sc.plate_state(0).hub);
        sc.do_step(h).unwrap();
        std::hint::black_box(sc.outputs());
    }
    (
        start.elapsed().as_secs_f64() / steps as f64,
        sc.stats,
        motions,
    )
}

/// The spacecraft's Newton counts over a 30° rest-to-rest slew about a2, as a controller flies
/// it: θ_r = θ (τ − sin 2πτ / 2π), τ = t / 10 s, then held; each step the torque
/// J θ̈_r + Kp (θ_r − θ) + Kd (θ̇_r − ω2) from the attitude and rate read (PD at 0.5 rad/s,
/// ζ 0.7, J the hub's and the two plates' rigid inertia about a2), 20 s in all. Also the
/// angle reached [deg], the seconds a step and the hub motion plate 1 sees at each step's
/// start.
struct Slew {
    stats: flexplate::spacecraft::Stats,
    reached: f64,
    seconds: f64,
    motions: Vec<HubMotion>,
}

fn slew(plate: &Params, h: f64) -> Slew {
    let mut sc = spacecraft(plate);
    let mut motions = Vec::new();
    let start = Instant::now();
    let (r, l) = (plate.hub_radius, plate.length);
    let j =
        HUB_INERTIA + 2.0 * plate.areal_density * plate.width * ((r + l).powi(3) - r.powi(3)) / 3.0;
    let (wc, zeta) = (0.5, 0.7);
    let (kp, kd) = (j * wc * wc, 2.0 * zeta * wc * j);
    let (angle, slew) = (30f64.to_radians(), 10.0);
    let c = 2.0 * std::f64::consts::PI;
    for k in 0..(20.0 / h).round() as usize {
        let t = k as f64 * h;
        let tau = (t / slew).min(1.0);
        let th_r = angle * (tau - (c * tau).sin() / c);
        let (w_r, a_r) = if t < slew {
            let rate = angle / slew;
            (
                rate * (1.0 - (c * tau).cos()),
                rate * c / slew * (c * tau).sin(),
            )
        } else {
            (0.0, 0.0)
        };
        let out = sc.outputs();
        let theta = 2.0 * out.quaternion[2].atan2(out.quaternion[0]);
        let u = j * a_r + kp * (th_r - theta) + kd * (w_r - out.omega[1]);
        sc.set_loads(ExternalLoads {
            torque: [0.0, u, 0.0],
            ..Default::default()
        })
        .unwrap();
        motions.push(sc.plate_state(0).hub);
        sc.do_step(h).unwrap();
    }
    let seconds = start.elapsed().as_secs_f64() / motions.len() as f64;
    let q = sc.outputs().quaternion;
    Slew {
        stats: sc.stats,
        reached: 2.0 * q[2].atan2(q[0]).to_degrees(),
        seconds,
        motions,
    }
}

/// Seconds per step of one FlexPlate plate under the paper's spin-up (`motions` None, 10 s) or
/// under the hub motions given for each step (held over it).
fn time_plate(plate: &Params, h: f64, motions: Option<&[HubMotion]>) -> f64 {
    let mut p = Plate::try_new(plate).unwrap();
    p.start_at(0.0, HubMotion::default()).unwrap();
    let steps = motions.map_or((DURATION / h).round() as usize, <[_]>::len);
    let start = Instant::now();
    for k in 0..steps {
        let t = k as f64 * h;
        let hub = motions.map_or_else(|| HubMotion::paper_spin_up(t, 5.0, 20.0), |m| m[k]);
        p.set_hub(hub).unwrap();
        p.do_step(h).unwrap();
        std::hint::black_box(p.outputs());
    }
    start.elapsed().as_secs_f64() / steps as f64
}

/// What the controller reads after each step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Reading {
    /// Every output, in one fmi2GetReal.
    All,
    /// attitude_q0..3, omega_1..3, tip_u3_1..2, in one fmi2GetReal.
    Few,
}

impl Reading {
    fn parse(s: &str) -> Reading {
        match s {
            "all" => Reading::All,
            "few" => Reading::Few,
            other => panic!("reading {other}: all or few"),
        }
    }

    fn name(self, f: &Fmu) -> String {
        match self {
            Reading::All => format!("all {} outputs", self.outputs(f).len()),
            Reading::Few => "attitude, rates, two tips".to_string(),
        }
    }

    fn outputs(self, f: &Fmu) -> Vec<u32> {
        const FEW: [&str; 9] = [
            "attitude_q0",
            "attitude_q1",
            "attitude_q2",
            "attitude_q3",
            "omega_1",
            "omega_2",
            "omega_3",
            "tip_u3_1",
            "tip_u3_2",
        ];
        match self {
            Reading::All => (0..flexspacecraft::VARIABLES.len() as u32)
                .filter(|&v| flexspacecraft::VARIABLES[v as usize].causality == Causality::Output)
                .collect(),
            Reading::Few => FEW.map(|n| f.vr(n)).to_vec(),
        }
    }
}

/// A FlexSpacecraft instance of two fe_modes plates, internal step 1 ms, initialized.
fn modes_instance() -> Fmu {
    let f = Fmu::spacecraft(false);
    let status = f.init(
        &[("max_internal_step", 0.001)],
        &[("discretization", 3)],
        &[],
    );
    assert_eq!(status, OK, "{:?}", f.messages());
    f
}

/// `duration` seconds of the spin-up torque at 1 ms steps through the C API from `start`,
/// reading `reading` after each step; seconds per step.
fn capi_run(f: &Fmu, start: fmi2FMUstate, duration: f64, reading: Reading) -> f64 {
    const H: f64 = 0.001;
    assert_eq!(f.set_state(start), OK);
    let torque = f.vr("torque_2");
    let outputs = reading.outputs(f);
    let mut values = vec![0.0; outputs.len()];
    let steps = (duration / H).round() as usize;
    let t0 = Instant::now();
    for k in 0..steps {
        let t = k as f64 * H;
        let u = HUB_INERTIA * HubMotion::paper_spin_up(t, 5.0, 20.0).domega[1];
        // SAFETY: arrays of the lengths passed, alive for the calls.
        unsafe {
            assert_eq!(fmi2SetReal(f.c, &torque, 1, &u), OK);
            assert_eq!(fmi2DoStep(f.c, t, H, 1), OK);
            let n = outputs.len();
            assert_eq!(
                fmi2GetReal(f.c, outputs.as_ptr(), n, values.as_mut_ptr()),
                OK
            );
        }
        std::hint::black_box(&values);
    }
    t0.elapsed().as_secs_f64() / steps as f64
}

/// fe_modes(6) plates at 1 ms internal steps.
fn modes_params() -> Params {
    Params {
        discretization: Discretization::FeModes,
        max_internal_step: 0.001,
        ..Default::default()
    }
}

/// The Newton's counts of a run: evaluations of the hub's residual a step (of the step, of the
/// input jump), the steps accepted after one evaluation, the fallbacks, the Jacobians.
fn counts(s: &flexplate::spacecraft::Stats) -> String {
    let steps = s.steps as f64;
    format!(
        "hub residuals a step: {:.2} of the step, {:.2} of the input jump; {:.2} Newton \
         corrections a step; {:.1} % of the steps after one evaluation ({:.1} % moved by the \
         tangents, {:.2} kinetics a move), {} fallbacks; {} Jacobians",
        s.residuals[0] as f64 / steps,
        s.residuals[1] as f64 / steps,
        s.newton_iterations as f64 / steps,
        100.0 * s.single_evaluation_steps as f64 / steps,
        100.0 * s.tangent_moves as f64 / steps,
        s.tangent_evaluations as f64 / s.tangent_moves.max(1) as f64,
        s.fallbacks,
        s.jacobians
    )
}

/// The two spacecraft the bench compares: two 8×4 FE plates at 10 ms, fe_modes at 1 ms.
fn cases<'a>(fe: &'a Params, modes: &'a Params) -> [(&'static str, &'a Params, f64); 2] {
    [
        ("two 8x4 FE plates, 10 ms", fe, 0.01),
        ("fe_modes(6), two plates, 1 ms", modes, 0.001),
    ]
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.iter().any(|a| a == "--list") {
        return; // cargo bench's discovery
    }
    if args.iter().any(|a| a == "--counts") {
        // The Newton's counts alone (deterministic, no timing).
        let (fe, modes) = (Params::default(), modes_params());
        for (name, plate, h) in cases(&fe, &modes) {
            println!(
                "spin-up torque, {name}: {}",
                counts(&time_spacecraft(plate, h).1)
            );
            let s = slew(plate, h);
            println!(
                "30 deg slew ({:.2} deg reached), {name}: {}",
                s.reached,
                counts(&s.stats)
            );
        }
        return;
    }
    if let Some(k) = args.iter().position(|a| a == "--profile") {
        let comparison = [
            "fe",
            "plate",
            "same",
            "modes",
            "modes_same",
            "slew_fe",
            "slew_modes",
        ];
        if let Some(which) = args.get(k + 1).filter(|w| comparison.contains(&w.as_str())) {
            // The comparison's parts alone, for callgrind (10 s): the FE spacecraft (10 ms
            // steps); the FE plate under the paper's spin-up; the FE spacecraft and then the
            // plate under its motion (less the first: the plate's count); the same two for
            // fe_modes at 1 ms.
            let (fe, modes) = (Params::default(), modes_params());
            match which.as_str() {
                "fe" => drop(time_spacecraft(&fe, 0.01)),
                "plate" => drop(time_plate(&fe, 0.01, None)),
                "same" => drop(time_plate(&fe, 0.01, Some(&time_spacecraft(&fe, 0.01).2))),
                "modes" => drop(time_spacecraft(&modes, 0.001)),
                "slew_fe" => drop(slew(&fe, 0.01)),
                "slew_modes" => drop(slew(&modes, 0.001)),
                _ => drop(time_plate(
                    &modes,
                    0.001,
                    Some(&time_spacecraft(&modes, 0.001).2),
                )),
            }
            return;
        }
        let reading = Reading::parse(args.get(k + 1).map_or("few", String::as_str));
        let runs: usize = args.get(k + 2).map_or(1, |r| r.parse().unwrap());
        let f = modes_instance();
        let start = f.get_state();
        for _ in 0..runs {
            capi_run(&f, start, 1.0, reading);
        }
        return;
    }
    let (fe, modes) = (Params::default(), modes_params());
    let mut best = [f64::INFINITY; 5];
    let (mut stats, mut stats_modes) = (None, None);
    let slew_cases = cases(&fe, &modes);
    let mut slews: Vec<Option<Slew>> = vec![None, None];
    let mut best_slew = [[f64::INFINITY; 2]; 2];
    for _ in 0..5 {
        for ((_, plate, h), (kept, best)) in
            slew_cases.iter().zip(slews.iter_mut().zip(&mut best_slew))
        {
            let s = slew(plate, *h);
            best[0] = best[0].min(s.seconds);
            best[1] = best[1].min(time_plate(plate, *h, Some(&s.motions)));
            *kept = Some(s);
        }
        let (t, s, motions) = time_spacecraft(&fe, 0.01);
        stats = Some(s);
        let (t_modes, s_modes, motions_modes) = time_spacecraft(&modes, 0.001);
        stats_modes = Some(s_modes);
        let times = [
            t,
            time_plate(&fe, 0.01, None),
            time_plate(&fe, 0.01, Some(&motions)),
            t_modes,
            time_plate(&modes, 0.001, Some(&motions_modes)),
        ];
        for (b, t) in best.iter_mut().zip(times) {
            *b = b.min(t);
        }
    }
    let [sc_fe, plate_fe, plate_same, sc_modes, plate_modes] = best;
    let s = stats.unwrap();
    println!(
        "FlexSpacecraft, two 8x4 FE plates, 10 ms: {:.1} us a step",
        sc_fe * 1e6
    );
    println!(
        "FlexPlate, one 8x4 FE plate, 10 ms:      {:.1} us a step",
        plate_fe * 1e6
    );
    // The spin about a2 is the intermediate axis: round-off grows into ω1, ω3 (1e-13 rad/s
    // by 3 s), so the plates see a three-axis motion and every hub term of their equations is
    // active, where the paper's spin-up excites a few.
    println!(
        "FlexPlate, one 8x4 FE plate, 10 ms, under plate 1's motion in the spacecraft: {:.1} us \
         a step",
        plate_same * 1e6
    );
    println!(
        "ratio {:.2} to the paper's spin-up, {:.2} to the same motion (target <= 2.5); {}",
        sc_fe / plate_fe,
        sc_fe / plate_same,
        counts(&s)
    );
    println!(
        "FlexSpacecraft fe_modes(6), two plates, 1 ms: {:.1} us a step, {:.0}x real time; {}",
        sc_modes * 1e6,
        0.001 / sc_modes,
        counts(&stats_modes.unwrap())
    );
    println!(
        "FlexPlate fe_modes(6), one plate, 1 ms, under plate 1's motion: {:.1} us a step, {:.0}x \
         real time (the spacecraft: {:.2}x its step)",
        plate_modes * 1e6,
        0.001 / plate_modes,
        sc_modes / plate_modes
    );
    for (((name, _, _), s), [t_sc, t_plate]) in slew_cases.iter().zip(&slews).zip(best_slew) {
        let s = s.as_ref().expect("five rounds ran");
        println!(
            "30 deg slew about a2 (PD 0.5 rad/s, 20 s, {:.2} deg reached), {name}: {:.1} us a \
             step against FlexPlate's {:.1} us under plate 1's motion, ratio {:.2} (target <= \
             2.5); {}",
            s.reached,
            t_sc * 1e6,
            t_plate * 1e6,
            t_sc / t_plate,
            counts(&s.stats)
        );
    }
    let f = modes_instance();
    let start = f.get_state();
    let readings = [Reading::All, Reading::Few];
    let mut best = [f64::INFINITY; 2];
    for _ in 0..5 {
        for (b, &reading) in best.iter_mut().zip(&readings) {
            *b = b.min(capi_run(&f, start, DURATION, reading));
        }
    }
    for (t, reading) in best.iter().zip(readings) {
        println!(
            "FlexSpacecraft fe_modes(6), two plates, 1 ms, C API reading {}: {:.1} us a step, {:.0}x real time",
            reading.name(&f),
            t * 1e6,
            0.001 / t
        );
    }
}
