//! Hardware-in-the-loop speed through the C API, as a rig drives the FMU: 10 s of the paper's
//! Ω = 20 spin-up at 1 ms steps, each step fmi2SetReal of the two changing inputs (omega_2,
//! domega_2), fmi2DoStep and fmi2GetReal of every output, or of the four a rig reads (tip_u3,
//! root_moment_1..3); the reduced-order variant (fe_modes) beside the full finite elements on
//! the same mesh, measured in the same minutes (best of five interleaved rounds). Then the
//! set-up of fe_modes (fmi2ExitInitializationMode with the modal analysis) by mesh, against the
//! full model's.
//!
//! `cargo bench --bench hil` prints the table; `hil --profile all|four [runs]` runs only
//! fe_modes 8×4 `runs` times (default 1) for valgrind (scripts/count_instructions.sh --hil).

#[path = "../tests/capi/mod.rs"]
mod capi;

use capi::{Fmu, OK, WARNING, vr};
use flexplate::HubMotion;
use flexplate::fmi2::ffi::*;
use flexplate::variables::Causality;
use flexplate::variables::flexplate::VARIABLES;
use std::time::Instant;

/// The HIL rig's step; the full model is also timed at the paper's 10 ms.
const STEP: f64 = 0.001;
const PAPER_STEP: f64 = 0.01;
/// The spin-up's length [s].
const DURATION: f64 = 10.0;

/// What the rig reads after each step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Reading {
    /// Every output, in one fmi2GetReal.
    All,
    /// tip_u3 and root_moment_1..3, in one fmi2GetReal.
    Four,
}

impl Reading {
    fn parse(s: &str) -> Reading {
        match s {
            "all" => Reading::All,
            "four" => Reading::Four,
            other => panic!("reading {other}: all or four"),
        }
    }

    fn name(self) -> String {
        match self {
            Reading::All => format!("all {}", self.outputs().len()),
            Reading::Four => "tip+moments".to_string(),
        }
    }

    /// The value references read, tip_u3 first.
    fn outputs(self) -> Vec<u32> {
        let tip = vr("tip_u3");
        let mut vrs = vec![tip];
        match self {
            Reading::All => vrs.extend(
                (0..VARIABLES.len() as u32)
                    .filter(|&v| VARIABLES[v as usize].causality == Causality::Output)
                    .filter(|&v| v != tip),
            ),
            Reading::Four => {
                vrs.extend(["root_moment_1", "root_moment_2", "root_moment_3"].map(vr))
            }
        }
        vrs
    }
}

/// (reals, integers) of a plate on an `nx × ny` mesh, reduced to `n_modes` if given.
fn setup(nx: i32, ny: i32, n_modes: Option<i32>) -> Vec<(&'static str, i32)> {
    let mut ints = vec![("n_elements_length", nx), ("n_elements_width", ny)];
    if let Some(n) = n_modes {
        ints.push(("discretization", 3));
        ints.push(("n_modes", n));
    }
    ints
}

/// A new initialized instance with internal step = `step`; the seconds
/// fmi2ExitInitializationMode took.
fn initialized(ints: &[(&str, i32)], step: f64) -> (Fmu, f64) {
    let f = Fmu::new(false);
    assert_eq!(f.setup(0.0, None), OK);
    assert_eq!(f.set_real("max_internal_step", step), OK);
    for &(n, v) in ints {
        assert_eq!(f.set_integer(n, v), OK, "{n}");
    }
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
    let t = Instant::now();
    let status = unsafe { fmi2ExitInitializationMode(f.c) };
    assert_eq!(status, OK, "{ints:?}: {:?}", f.messages());
    (f, t.elapsed().as_secs_f64())
}

/// The 10 s spin-up at steps of `step` through the C API from a fresh state (fmi2SetFMUstate
/// of the initial state), reading `reading` after each step; seconds and the peak tip
/// deflection.
fn spin_up(f: &Fmu, start: fmi2FMUstate, step: f64, reading: Reading) -> (f64, f64) {
    assert_eq!(f.set_state(start), OK);
    let inputs = [vr("omega_2"), vr("domega_2")];
    let outputs = reading.outputs();
    let mut values = vec![0.0; outputs.len()];
    let tip = 0;
    let mut peak: f64 = 0.0;
    let t0 = Instant::now();
    for k in 0..(DURATION / step).round() as usize {
        let t = k as f64 * step;
        let hub = HubMotion::paper_spin_up(t, 5.0, 20.0);
        let u = [hub.omega[1], hub.domega[1]];
        // SAFETY: arrays of the lengths passed, alive for the calls.
        unsafe {
            assert_eq!(fmi2SetReal(f.c, inputs.as_ptr(), 2, u.as_ptr()), OK);
            assert!(fmi2DoStep(f.c, t, step, 1) <= WARNING); // the 5 % deflection warning
            let n = outputs.len();
            assert_eq!(
                fmi2GetReal(f.c, outputs.as_ptr(), n, values.as_mut_ptr()),
                OK
            );
        }
        peak = peak.max(values[tip]);
    }
    (t0.elapsed().as_secs_f64(), peak)
}

fn main() {
    if std::env::args().any(|a| a == "--list") {
        return; // cargo bench's discovery
    }
    let default_modes =
        VARIABLES[flexplate::variables::flexplate::index_of("n_modes").unwrap()].start as i32;
    let args: Vec<String> = std::env::args().collect();
    if let Some(k) = args.iter().position(|a| a == "--profile") {
        // Reduced runs only, for callgrind.
        let reading = Reading::parse(args.get(k + 1).map_or("all", String::as_str));
        let runs: usize = args.get(k + 2).map_or(1, |r| r.parse().unwrap());
        let (f, _) = initialized(&setup(8, 4, Some(default_modes)), STEP);
        let start = f.get_state();
        for _ in 0..runs {
            spin_up(&f, start, STEP, reading);
        }
        return;
    }
    if std::env::args().any(|a| a == "--paper-step") {
        paper_step();
        return;
    }
    println!(
        "HIL: 10 s of the Ω = 20 spin-up at 1 ms (10 000 × fmi2SetReal + fmi2DoStep + fmi2GetReal of all outputs or of tip_u3 + root_moment_1..3), best of 5"
    );
    println!(
        "{:>6} {:>16} {:>12} {:>12} {:>12} {:>10} {:>14} {:>12}",
        "mesh", "variant", "read", "10 s run", "per step", "× real", "peak tip", "set-up"
    );
    let readings = [Reading::All, Reading::Four];
    for (nx, ny) in [(8, 4), (16, 8)] {
        let variants = [("fe", None), ("fe_modes", Some(default_modes))];
        let instances: Vec<_> = variants
            .iter()
            .map(|&(name, modes)| {
                let (f, setup_time) = initialized(&setup(nx, ny, modes), STEP);
                let start = f.get_state();
                (name, f, start, setup_time)
            })
            .collect();
        // best[instance][reading]
        let mut best = vec![[(f64::INFINITY, 0.0); 2]; instances.len()];
        for _ in 0..5 {
            for (b, (_, f, start, _)) in best.iter_mut().zip(&instances) {
                for (b, &reading) in b.iter_mut().zip(&readings) {
                    let (t, peak) = spin_up(f, *start, STEP, reading);
                    if t < b.0 {
                        *b = (t, peak);
                    }
                }
            }
        }
        for ((name, _, _, setup_time), b) in instances.iter().zip(&best) {
            for (&(t, peak), reading) in b.iter().zip(readings) {
                println!(
                    "{:>6} {:>16} {:>12} {:>9.2} ms {:>9.2} µs {:>9.0}× {:>11.5} cm {:>9.2} ms",
                    format!("{nx}x{ny}"),
                    if *name == "fe" {
                        "fe".to_string()
                    } else {
                        format!("fe_modes({default_modes})")
                    },
                    reading.name(),
                    1e3 * t,
                    1e6 * t * STEP / DURATION,
                    DURATION / t,
                    100.0 * peak,
                    1e3 * setup_time
                );
            }
        }
        println!(
            "{:>6} fe_modes / fe: {:.3}× the time (all outputs), {:.3}× (tip+moments)",
            "",
            best[1][0].0 / best[0][0].0,
            best[1][1].0 / best[0][1].0
        );
    }
    println!("\nfe_modes({default_modes}) set-up (fmi2ExitInitializationMode) by mesh, best of 3");
    let mut previous: Option<(f64, f64)> = None;
    for (nx, ny) in [(8, 4), (16, 8), (32, 16)] {
        let time = |modes| {
            (0..3)
                .map(|_| initialized(&setup(nx, ny, modes), STEP).1)
                .fold(f64::INFINITY, f64::min)
        };
        let (full, reduced) = (time(None), time(Some(default_modes)));
        let dofs = 5.0 * ((nx * (ny + 1)) as f64); // free nodes × 5 DOF
        let growth = previous.map_or(String::new(), |(d, r)| {
            format!("  (grows as n^{:.2})", (reduced / r).ln() / (dofs / d).ln())
        });
        println!(
            "{:>6} {:>6.0} DOFs: fe {:>8.2} ms, fe_modes {:>8.2} ms{growth}",
            format!("{nx}x{ny}"),
            dofs,
            1e3 * full,
            1e3 * reduced
        );
        previous = Some((dofs, reduced));
    }
    paper_step();
}

/// The full finite-element model at the paper's 10 ms steps (1000 steps, internal step 10 ms),
/// best of 5: the floor of issue 13's part 2, compared across commits by running this bench on
/// each.
fn paper_step() {
    println!("\nfull FE at 10 ms steps (1000 × fmi2SetReal + fmi2DoStep + fmi2GetReal), best of 5");
    for (nx, ny) in [(8, 4), (16, 8)] {
        let (f, _) = initialized(&setup(nx, ny, None), PAPER_STEP);
        let start = f.get_state();
        let (t, peak) = (0..5)
            .map(|_| spin_up(&f, start, PAPER_STEP, Reading::All))
            .fold((f64::INFINITY, 0.0), |b, r| if r.0 < b.0 { r } else { b });
        println!(
            "{:>6} fe {:>9.2} ms {:>9.2} µs per step {:>7.0}× real time, peak tip {:.5} cm",
            format!("{nx}x{ny}"),
            1e3 * t,
            1e6 * t * PAPER_STEP / DURATION,
            DURATION / t,
            100.0 * peak
        );
    }
}
