//! The workloads of `scripts/count_instructions.sh`, which counts their instructions under
//! valgrind (deterministic, unlike timings on a shared machine): `whole` runs the Ω = 20 paper
//! spin-up as benches/plate.rs does (8×4, communication step = internal step = 1/30 s, inputs
//! and their rates set and outputs read at every communication point), `spin_step` and
//! `constant_step` the internal steps of 0.01 s of the step bench (the spin-up from the plate's
//! state at t = 2.5 s, restored every 100 steps; a held spin about a2), `floor` one product
//! with the effective matrix plus one pair of triangular solves, `refactor` one numeric
//! factorization, `paper_step` the work of `cargo bench --bench hil -- --paper-step` (the
//! spin-up's first 10 s at the paper's 10 ms steps, inputs held over each step as a master
//! without input derivatives holds them, outputs read). `RUNS` repetitions after the set-up, so that two counts give one repetition.
//! `TIP=1` puts a tip body on the plate.

use flexplate::linalg::SparseLu;
use flexplate::plate::integrator::Scheme;
use flexplate::{HubMotion, Params, Plate};
use std::hint::black_box;

fn env(name: &str, default: usize) -> usize {
    std::env::var(name)
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

/// A plate of the nx × nx/2 mesh whose internal step is `h`; with `TIP=1` a tip body (mass and
/// all three rotary inertias, off the centreline).
fn plate(nx: i32, h: f64) -> Plate {
    let tip = env("TIP", 0) == 1;
    Plate::try_new(&Params {
        n_elements_length: nx,
        n_elements_width: nx / 2,
        max_internal_step: h,
        tip_mass: if tip { 0.2 } else { 0.0 },
        tip_inertia_1: if tip { 0.002 } else { 0.0 },
        tip_inertia_2: if tip { 0.003 } else { 0.0 },
        tip_inertia_3: if tip { 0.004 } else { 0.0 },
        tip_y: if tip { 0.125 } else { 0.0 },
        ..Default::default()
    })
    .unwrap()
}

/// Sets the hub motion of the Ω = 20 spin-up at `t` and its rates, as a master does at a
/// communication point.
fn set_inputs_at(plate: &mut Plate, t: f64) {
    plate
        .set_hub(HubMotion::paper_spin_up(t, 5.0, 20.0))
        .unwrap();
    plate
        .set_rates(HubMotion::paper_spin_up_rates(t, 5.0, 20.0))
        .unwrap();
}

fn main() {
    let nx = env("NX", 8) as i32;
    let runs = env("RUNS", 1);
    let workload = std::env::args().nth(1).unwrap_or_else(|| "whole".into());
    match workload.as_str() {
        "whole" => {
            let step = 1.0 / 30.0;
            let mut plate = plate(nx, step);
            for _ in 0..runs {
                plate
                    .start_at(0.0, HubMotion::paper_spin_up(0.0, 5.0, 20.0))
                    .unwrap();
                for k in 0..(10.0 / step).round() as usize {
                    set_inputs_at(&mut plate, k as f64 * step);
                    plate.do_step(step).unwrap();
                    black_box(plate.outputs());
                }
            }
            let s = plate.solver_stats();
            let per_run = |v: u64| v as f64 / runs.max(1) as f64;
            println!(
                "whole spin-up {nx}x{}: {} steps, {} sweeps, {} refactorizations per run",
                nx / 2,
                per_run(s.steps),
                per_run(s.refinement_iterations),
                per_run(s.refactorizations)
            );
        }
        "paper_step" => {
            let h = 0.01;
            let mut plate = plate(nx, h);
            for _ in 0..runs {
                plate
                    .start_at(0.0, HubMotion::paper_spin_up(0.0, 5.0, 20.0))
                    .unwrap();
                for k in 0..1000 {
                    let t = k as f64 * h;
                    plate
                        .set_hub(HubMotion::paper_spin_up(t, 5.0, 20.0))
                        .unwrap();
                    plate.do_step(h).unwrap();
                    black_box(plate.outputs());
                }
            }
            let s = plate.solver_stats();
            let per_run = |v: u64| v as f64 / runs.max(1) as f64;
            println!(
                "paper step {nx}x{}: {} steps, {} sweeps, {} refactorizations per run",
                nx / 2,
                per_run(s.steps),
                per_run(s.refinement_iterations),
                per_run(s.refactorizations)
            );
        }
        "spin_step" => {
            let h = 0.01;
            let mut plate = plate(nx, h);
            plate
                .start_at(0.0, HubMotion::paper_spin_up(0.0, 5.0, 20.0))
                .unwrap();
            for k in 0..250 {
                set_inputs_at(&mut plate, k as f64 * h);
                plate.do_step(h).unwrap();
            }
            set_inputs_at(&mut plate, 250.0 * h);
            let start = plate.snapshot();
            for k in 0..runs {
                if k > 0 && k % 100 == 0 {
                    plate.restore(&start).unwrap();
                }
                plate.do_step(h).unwrap();
            }
        }
        "constant_step" => {
            let mut plate = plate(nx, 0.01);
            plate.start_at(0.0, HubMotion::spin(1, 20.0)).unwrap();
            plate.do_step(0.01).unwrap();
            for _ in 0..runs {
                plate.do_step(0.01).unwrap();
            }
        }
        "floor" | "refactor" => {
            let plate = plate(nx, 0.01);
            let sys = plate.system();
            let pattern = sys.pattern();
            let mut values = vec![0.0; pattern.nnz()];
            let hub = HubMotion::paper_spin_up(2.5, 5.0, 20.0);
            sys.assemble_into(
                &hub,
                Scheme::new(plate.params().spectral_radius).effective_op(0.01),
                &mut values,
            );
            let mut lu = SparseLu::new(pattern).unwrap();
            lu.refactor(&values).unwrap();
            let (x, mut y) = (vec![1.0; sys.n()], vec![0.0; sys.n()]);
            for _ in 0..runs {
                if workload == "floor" {
                    y.fill(0.0);
                    pattern.mul_add_into(&values, &x, &mut y);
                    lu.solve_in_place(&mut y);
                } else {
                    lu.refactor(&values).unwrap();
                }
                black_box(&y);
            }
        }
        other => panic!(
            "unknown workload {other}: whole, paper_step, spin_step, constant_step, floor or refactor"
        ),
    }
}
