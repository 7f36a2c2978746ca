//! Criterion benches of the plate core on the default mesh (8×4), 16×8 and 32×16:
//! assembly, one internal step (constant spin: the exact-reference path; spin-up: the
//! refinement path), the floor (one sparse product + one pair of triangular solves on the
//! effective matrix), and the whole Ω = 20 rad/s paper spin-up (10 s simulated).
//!
//! After the criterion groups a summary table prints the ratios to the floor, the whole
//! spin-up's accuracy against a fine reference, and how the costs grow with the DOFs.
//!
//! `cargo bench --bench plate` runs everything; `-- --quick` is faster; `-- summary` skips the
//! criterion groups (no bench matches that filter) and prints the summary only; `-- --kernels`
//! the LU kernels' table only, `-- --damping` the modal damping's cost only.

use criterion::{BenchmarkId, Criterion, criterion_group};
use flexplate::linalg::{BandedLu, DenseLu, EffectiveLu, SparseLu};
use flexplate::plate::fem;
use flexplate::plate::integrator::{Scheme, Stats};
use flexplate::{HubMotion, Params, Plate, Snapshot};
use std::hint::black_box;
use std::time::Instant;

const MESHES: [(i32, i32); 3] = [(8, 4), (16, 8), (32, 16)];

fn params(nx: i32, ny: i32) -> Params {
    Params {
        n_elements_length: nx,
        n_elements_width: ny,
        ..Default::default()
    }
}

fn spin_up(t: f64, omega: f64) -> HubMotion {
    HubMotion::paper_spin_up(t, 5.0, omega)
}

/// Communication step (= internal step) of the whole spin-up on a mesh: the largest 1/k s that
/// keeps the peak tip deflection within 0.2 % of the fine reference (the summary prints the
/// error it gives). The integrator's error is about -9 dt² cm on the 5.2 cm peak (ρ∞ = 1;
/// the default ρ∞ = 0.7 adds 0.03 % at 1/32 s); the 8×4 mesh's own error, +0.06 %, leaves room
/// for a larger step there than on the finer meshes.
fn spin_up_step(nx: i32) -> f64 {
    if nx <= 8 { 1.0 / 30.0 } else { 1.0 / 34.0 }
}

/// A plate for the whole spin-up: internal step = communication step = `step`.
fn spin_up_plate(p: &Params, step: f64) -> Plate {
    Plate::try_new(&Params {
        max_internal_step: step,
        ..p.clone()
    })
    .unwrap()
}

/// Sets the hub motion of the Ω = 20 spin-up at `t` and its rates, as a master with input
/// derivatives does at a communication point.
fn set_inputs_at(plate: &mut Plate, t: f64) {
    plate.set_hub(spin_up(t, 20.0)).unwrap();
    plate
        .set_rates(HubMotion::paper_spin_up_rates(t, 5.0, 20.0))
        .unwrap();
}

/// The paper's Ω = 20 spin-up over 10 s from rest, driven as an FMI master with input
/// derivatives drives the FMU: at each communication point the hub motion and its rates are
/// set, the plate ramps the inputs over the step, and the outputs are read. Construction
/// (assembly, symbolic analysis: the `assembly` group) is not part of it. Returns the peak tip
/// u3, the solver's counters for this run, and the seconds spent in the spin-up (t < 5 s; the
/// rest of the run is at constant spin). `timing` gives the step lengths: exact, or as a
/// master computes them, differences of the communication points t_k = k · step.
fn whole_spin_up(plate: &mut Plate, step: f64, timing: Timing) -> (f64, Stats, f64) {
    let before = plate.solver_stats();
    let start = Instant::now();
    let mut ramp = 0.0;
    plate.start_at(0.0, spin_up(0.0, 20.0)).unwrap();
    let mut peak: f64 = 0.0;
    for k in 0..(10.0 / step).round() as usize {
        let t = k as f64 * step;
        if ramp == 0.0 && t >= 5.0 - 1e-9 {
            ramp = start.elapsed().as_secs_f64();
        }
        set_inputs_at(plate, t);
        let h = match timing {
            Timing::Exact => step,
            Timing::Differences => (k + 1) as f64 * step - t,
        };
        plate.do_step(h).unwrap();
        peak = peak.max(plate.outputs().tip_u3);
    }
    let after = plate.solver_stats();
    let run = Stats {
        steps: after.steps - before.steps,
        refactorizations: after.refactorizations - before.refactorizations,
        refinement_iterations: after.refinement_iterations - before.refinement_iterations,
    };
    (peak, run, ramp)
}

/// How the whole spin-up's step lengths are computed.
#[derive(Clone, Copy)]
enum Timing {
    Exact,
    /// t_k+1 - t_k, as fmpy and most masters compute them (they differ by round-off).
    Differences,
}

#[derive(Clone, Copy)]
enum Kernel {
    Sparse,
    Dense,
    Banded,
}

/// The floor of a step: one product with the effective matrix and one pair of triangular
/// solves with its factors (faer's supernodal sparse LU, the dense or the banded LU), at the hub motion
/// of mid spin-up.
struct Floor {
    plate: Plate,
    values: Vec<f64>,
    lu: EffectiveLu,
    x: Vec<f64>,
    y: Vec<f64>,
}

impl Floor {
    fn new(nx: i32, ny: i32) -> Self {
        Self::with_kernel(nx, ny, Kernel::Sparse)
    }

    fn with_kernel(nx: i32, ny: i32, kernel: Kernel) -> Self {
        let plate = Plate::try_new(&params(nx, ny)).unwrap();
        let sys = plate.system();
        let mut values = vec![0.0; sys.pattern().nnz()];
        sys.assemble_into(
            &spin_up(2.5, 20.0),
            Scheme::new(plate.params().spectral_radius).effective_op(0.01),
            &mut values,
        );
        let mut lu = match kernel {
            Kernel::Dense => EffectiveLu::Dense(DenseLu::new(sys.pattern())),
            Kernel::Banded => EffectiveLu::Banded(BandedLu::new(sys.pattern())),
            Kernel::Sparse => EffectiveLu::Sparse(Box::new(SparseLu::new(sys.pattern()).unwrap())),
        };
        lu.refactor(&values).unwrap();
        let n = sys.n();
        Floor {
            plate,
            values,
            lu,
            x: vec![1.0; n],
            y: vec![0.0; n],
        }
    }

    fn run(&mut self) {
        self.y.fill(0.0);
        let pattern = self.plate.system().pattern();
        pattern.mul_add_into(&self.values, &self.x, &mut self.y);
        self.lu.solve_in_place(&mut self.y);
        black_box(&self.y);
    }
}

/// Steps of the ramp before the step bench restores the plate's state at t = 2.5 s: ω2 stays in
/// 10-18 rad/s, the paper's range, however many steps the bench takes.
const RAMP_STEPS: usize = 100;

/// Internal steps of 0.01 s for the step benches: at constant spin about a2 (the factors fit
/// exactly), or in the fast part of the paper's Ω = 20 spin-up. There the plate starts from
/// its state at t = 2.5 s, reached from rest as a master drives it, and ω2 ramps at the
/// spin-up's fastest rate, 8 rad/s²: every step refines on factors of an earlier hub motion,
/// refactoring when that is cheaper; after `RAMP_STEPS` steps the state is restored (and the
/// factors of its reference rebuilt, counted with the step's cost).
struct Stepper {
    plate: Plate,
    start: Option<Snapshot>,
    taken: usize,
}

impl Stepper {
    fn new(nx: i32, ny: i32, spinning_up: bool) -> Self {
        let p = Params {
            max_internal_step: 0.01,
            ..params(nx, ny)
        };
        let mut plate = Plate::try_new(&p).unwrap();
        if !spinning_up {
            plate.start_at(0.0, HubMotion::spin(1, 20.0)).unwrap();
            plate.do_step(0.01).unwrap();
            return Stepper {
                plate,
                start: None,
                taken: 0,
            };
        }
        plate.start_at(0.0, spin_up(0.0, 20.0)).unwrap();
        for k in 0..250 {
            set_inputs_at(&mut plate, k as f64 * 0.01);
            plate.do_step(0.01).unwrap();
        }
        set_inputs_at(&mut plate, 250.0 * 0.01);
        Stepper {
            start: Some(plate.snapshot()),
            plate,
            taken: 0,
        }
    }

    fn step(&mut self) {
        if let Some(start) = &self.start
            && self.taken == RAMP_STEPS
        {
            self.plate.restore(start).unwrap();
            self.taken = 0;
        }
        self.plate.do_step(0.01).unwrap();
        self.taken += 1;
    }
}

fn benches(c: &mut Criterion) {
    let mut g = c.benchmark_group("assembly");
    for (nx, ny) in MESHES {
        let p = params(nx, ny);
        g.bench_with_input(
            BenchmarkId::from_parameter(format!("{nx}x{ny}")),
            &p,
            |b, p| b.iter(|| black_box(fem::assemble(p))),
        );
    }
    g.finish();

    let mut g = c.benchmark_group("floor_matvec_plus_solve");
    for (nx, ny) in MESHES {
        let mut floor = Floor::new(nx, ny);
        g.bench_function(format!("{nx}x{ny}"), |b| b.iter(|| floor.run()));
        g.bench_function(format!("refactor_{nx}x{ny}"), |b| {
            b.iter(|| floor.lu.refactor(black_box(&floor.values)).unwrap())
        });
    }
    g.finish();

    let mut g = c.benchmark_group("internal_step");
    for (nx, ny) in MESHES {
        for (label, spinning_up) in [("constant_spin", false), ("spin_up", true)] {
            let mut stepper = Stepper::new(nx, ny, spinning_up);
            g.bench_function(format!("{label}_{nx}x{ny}"), |b| b.iter(|| stepper.step()));
        }
    }
    g.finish();

    let mut g = c.benchmark_group("paper_spin_up_omega20_10s");
    g.sample_size(10);
    for (nx, ny) in MESHES {
        let step = spin_up_step(nx);
        let mut plate = spin_up_plate(&params(nx, ny), step);
        g.bench_function(format!("{nx}x{ny}"), |b| {
            b.iter(|| black_box(whole_spin_up(&mut plate, step, Timing::Exact)))
        });
        g.bench_function(format!("jittered_h_{nx}x{ny}"), |b| {
            b.iter(|| black_box(whole_spin_up(&mut plate, step, Timing::Differences)))
        });
    }
    g.finish();
}

/// Seconds per call of `f`, over `calls` calls.
fn seconds_per_call(calls: usize, mut f: impl FnMut()) -> f64 {
    let t = Instant::now();
    for _ in 0..calls {
        f();
    }
    t.elapsed().as_secs_f64() / calls as f64
}

/// The table of the closing notes: per mesh the floor, the internal step against it, the
/// whole spin-up and its accuracy against a fine-mesh, fine-step reference, and how the
/// costs grow with the number of DOFs.
fn summary() {
    let (fine_mesh, fine_step) = ((32, 16), 0.0025);
    let mut fine = spin_up_plate(&params(fine_mesh.0, fine_mesh.1), fine_step);
    let (reference, _, _) = whole_spin_up(&mut fine, fine_step, Timing::Exact);
    println!(
        "\nsummary (best of 5 interleaved rounds); reference peak tip u3 {:.5} cm ({}x{} mesh, step {fine_step} s)",
        100.0 * reference,
        fine_mesh.0,
        fine_mesh.1
    );
    println!(
        "{:>6} {:>5} {:>10} {:>12} {:>7} {:>14} {:>12} {:>7} {:>14} {:>11} {:>13}",
        "mesh",
        "DOFs",
        "floor",
        "spin step",
        "ratio",
        "sweeps/refac",
        "const step",
        "ratio",
        "whole spin-up",
        "peak error",
        "jittered h ×"
    );
    let mut rows = Vec::new();
    for (nx, ny) in MESHES {
        let mut floor = Floor::new(nx, ny);
        let n = floor.plate.system().n();
        let calls = 40_000 / n;
        let mut stepping = Stepper::new(nx, ny, true);
        let mut constant = Stepper::new(nx, ny, false);
        let step = spin_up_step(nx);
        let mut plate = spin_up_plate(&params(nx, ny), step);
        let before = stepping.plate.solver_stats();
        // Five rounds of each measurement, interleaved so that their minima come from the same
        // minutes of the machine; the whole spin-up's counters and spin-up share from its best.
        let (mut t_floor, mut t_spin, mut t_const, mut t_whole, mut t_jittered) = (
            f64::INFINITY,
            f64::INFINITY,
            f64::INFINITY,
            f64::INFINITY,
            f64::INFINITY,
        );
        let mut jittered_run = Stats::default();
        let (mut peak, mut run, mut t_ramp) = (0.0, Stats::default(), 0.0);
        for _ in 0..5 {
            t_floor = t_floor.min(seconds_per_call(calls, || floor.run()));
            t_spin = t_spin.min(seconds_per_call(calls, || stepping.step()));
            t_const = t_const.min(seconds_per_call(calls, || constant.step()));
            let t = Instant::now();
            let result = whole_spin_up(&mut plate, step, Timing::Exact);
            let elapsed = t.elapsed().as_secs_f64();
            if elapsed < t_whole {
                (t_whole, (peak, run, t_ramp)) = (elapsed, result);
            }
            let t = Instant::now();
            let (_, counts, _) = whole_spin_up(&mut plate, step, Timing::Differences);
            let elapsed = t.elapsed().as_secs_f64();
            if elapsed < t_jittered {
                (t_jittered, jittered_run) = (elapsed, counts);
            }
        }
        let after = stepping.plate.solver_stats();
        let steps = (after.steps - before.steps) as f64;
        let sweeps = (after.refinement_iterations - before.refinement_iterations) as f64 / steps;
        let refactors = (after.refactorizations - before.refactorizations) as f64 / steps;
        println!(
            "{:>6} {n:>5} {:>7.1} µs {:>9.1} µs {:>6.2}× {:>6.2} 1/{:<5.0} {:>9.1} µs {:>6.2}× {:>11.2} ms {:>10.3} % {:>12.2}×",
            format!("{nx}x{ny}"),
            1e6 * t_floor,
            1e6 * t_spin,
            t_spin / t_floor,
            sweeps,
            1.0 / refactors,
            1e6 * t_const,
            t_const / t_floor,
            1e3 * t_whole,
            100.0 * (peak - reference) / reference,
            t_jittered / t_whole
        );
        rows.push((n as f64, t_floor, t_spin, t_whole));
        let half = run.steps as f64 / 2.0;
        println!(
            "{:>6} whole spin-up: {} steps, {:.2} sweeps per step, {} refactorizations, {:.0} floors: \
             {:.1} per step while spinning up, {:.1} at constant spin",
            "",
            run.steps,
            run.refinement_iterations as f64 / run.steps as f64,
            run.refactorizations,
            t_whole / t_floor,
            t_ramp / t_floor / half,
            (t_whole - t_ramp) / t_floor / half
        );
        println!(
            "{:>6} with h = t_k+1 - t_k: {} sweeps, {} refactorizations (exact h: {}, {})",
            "",
            jittered_run.refinement_iterations,
            jittered_run.refactorizations,
            run.refinement_iterations,
            run.refactorizations
        );
    }
    kernels();
    for w in rows.windows(2) {
        let growth = |a: f64, b: f64| (b / a).ln() / (w[1].0 / w[0].0).ln();
        println!(
            "DOFs {} → {}: cost grows as n^{:.2} (floor), n^{:.2} (spin-up step), n^{:.2} (whole spin-up)",
            w[0].0,
            w[1].0,
            growth(w[0].1, w[1].1),
            growth(w[0].2, w[1].2),
            growth(w[0].3, w[1].3)
        );
    }
}

/// The dense, banded and sparse LU of the effective matrix by mesh, same minutes: the floor
/// (product + solve) and a refactorization, as ratios to the sparse kernel's. The crossovers
/// set `linear::DENSE_MAX` and `linear::BANDED_MAX`.
fn kernels() {
    println!("\nLU kernels (best of 5 interleaved rounds): time, and ratio to sparse");
    println!(
        "{:>6} {:>5} {:>11} {:>17} {:>17} {:>12} {:>17} {:>17}",
        "mesh", "DOFs", "floor sparse", "dense", "banded", "refac sparse", "dense", "banded"
    );
    for (nx, ny) in [(2, 2), (4, 2), (8, 4), (16, 8), (32, 16)] {
        let mut floors =
            [Kernel::Sparse, Kernel::Dense, Kernel::Banded].map(|k| Floor::with_kernel(nx, ny, k));
        let n = floors[0].plate.system().n();
        let calls = (40_000 / n).max(10);
        let refactors = (4_000_000 / (n * n)).clamp(3, 2000);
        let mut best = [f64::INFINITY; 6];
        for _ in 0..5 {
            for (k, f) in floors.iter_mut().enumerate() {
                if k == 1 && n > 1000 {
                    continue; // dense refactorizations of 2720 DOFs take seconds
                }
                best[k] = best[k].min(seconds_per_call(calls, || f.run()));
                let t = seconds_per_call(refactors, || f.lu.refactor(&f.values).unwrap());
                best[3 + k] = best[3 + k].min(t);
            }
        }
        let cell = |t: f64, base: f64| {
            if t.is_finite() {
                format!("{:>8.2} µs {:>5.2}×", 1e6 * t, t / base)
            } else {
                format!("{:>17}", "-")
            }
        };
        println!(
            "{:>6} {n:>5} {:>8.2} µs {} {} {:>9.2} µs {} {}",
            format!("{nx}x{ny}"),
            1e6 * best[0],
            cell(best[1], best[0]),
            cell(best[2], best[0]),
            1e6 * best[3],
            cell(best[4], best[3]),
            cell(best[5], best[3]),
        );
    }
}

/// The modal damping's cost (`-- --damping`): the whole Ω = 20 spin-up (10 s, as a master
/// drives it) at 1 ms and 10 ms steps with `damping_ratio` = 0.02 against the same run
/// undamped, full FE 8×4 and 16×8 and fe_modes(6) on 8×4, best of 5 interleaved rounds; the
/// solver's counters of the damped run; and the set-up (construction, the modes at rest
/// included) damped against undamped.
fn damping() {
    println!("\nmodal damping ζ = 0.02 against undamped (best of 5 interleaved rounds)");
    println!(
        "{:>14} {:>6} {:>12} {:>12} {:>7} {:>22} {:>22} {:>9} {:>9} {:>7}",
        "plate",
        "step",
        "undamped",
        "damped",
        "ratio",
        "sweeps/refac undamped",
        "sweeps/refac damped",
        "set-up",
        "damped",
        "ratio"
    );
    let fe_modes = |nx, ny| Params {
        discretization: flexplate::Discretization::FeModes,
        ..params(nx, ny)
    };
    let cases: [(&str, Params); 3] = [
        ("FE 8x4", params(8, 4)),
        ("FE 16x8", params(16, 8)),
        ("fe_modes 8x4", fe_modes(8, 4)),
    ];
    for (name, p) in cases {
        let damped = Params {
            damping_ratio: 0.02,
            ..p.clone()
        };
        for step in [0.001, 0.01] {
            let mut plates = [&p, &damped].map(|q| spin_up_plate(q, step));
            let mut best = [f64::INFINITY; 4];
            let mut counts = [Stats::default(); 2];
            for _ in 0..5 {
                for (k, plate) in plates.iter_mut().enumerate() {
                    let t = Instant::now();
                    let (_, run, _) = whole_spin_up(plate, step, Timing::Exact);
                    best[k] = best[k].min(t.elapsed().as_secs_f64());
                    counts[k] = run;
                    let t = Instant::now();
                    black_box(Plate::try_new(if k == 0 { &p } else { &damped }).unwrap());
                    best[2 + k] = best[2 + k].min(t.elapsed().as_secs_f64());
                }
            }
            let per_step = |t: f64| 1e6 * t * step / 10.0;
            let count = |s: &Stats| {
                format!(
                    "{:.2} / {}",
                    s.refinement_iterations as f64 / s.steps as f64,
                    s.refactorizations
                )
            };
            println!(
                "{name:>14} {:>4.0}ms {:>9.2} µs {:>9.2} µs {:>6.3}× {:>22} {:>22} {:>6.1} ms {:>6.1} ms {:>6.2}×",
                1e3 * step,
                per_step(best[0]),
                per_step(best[1]),
                best[1] / best[0],
                count(&counts[0]),
                count(&counts[1]),
                1e3 * best[2],
                1e3 * best[3],
                best[3] / best[2]
            );
        }
    }
}

/// `-- --damping-profile CASE DAMPED STEP RUNS [SECONDS]`: `RUNS` whole spin-ups of one case
/// of [`damping`] (CASE fe8, fe16 or fe_modes; DAMPED 0 or 1; STEP in s), or their first
/// SECONDS, for callgrind: the difference of two run counts is the instructions without the
/// set-up.
fn damping_profile(args: &[String]) {
    let (case, damped, step, runs) = (
        args[0].as_str(),
        args[1] == "1",
        args[2].parse::<f64>().unwrap(),
        args[3].parse::<usize>().unwrap(),
    );
    let base = match case {
        "fe8" => params(8, 4),
        "fe16" => params(16, 8),
        "fe_modes" => Params {
            discretization: flexplate::Discretization::FeModes,
            ..params(8, 4)
        },
        other => panic!("case {other}: fe8, fe16 or fe_modes"),
    };
    let p = Params {
        damping_ratio: if damped { 0.02 } else { 0.0 },
        ..base
    };
    let mut plate = spin_up_plate(&p, step);
    let Some(seconds) = args.get(4).map(|s| s.parse::<f64>().unwrap()) else {
        for _ in 0..runs {
            black_box(whole_spin_up(&mut plate, step, Timing::Exact));
        }
        return;
    };
    for _ in 0..runs {
        plate.start_at(0.0, spin_up(0.0, 20.0)).unwrap();
        for k in 0..(seconds / step).round() as usize {
            set_inputs_at(&mut plate, k as f64 * step);
            plate.do_step(step).unwrap();
            black_box(plate.outputs().tip_u3);
        }
    }
}

criterion_group!(plate, benches);

fn main() {
    if std::env::args().any(|a| a == "--kernels") {
        kernels();
        return;
    }
    let args: Vec<String> = std::env::args().collect();
    if let Some(i) = args.iter().position(|a| a == "--damping-profile") {
        damping_profile(&args[i + 1..]);
        return;
    }
    if std::env::args().any(|a| a == "--damping") {
        damping();
        return;
    }
    plate();
    Criterion::default().configure_from_args().final_summary();
    summary();
}
