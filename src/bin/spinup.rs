//! The paper's spin-up about a2 run on the Rust core directly (no FMI layer), the independent
//! reference the fmpy tests compare the packaged FMU against.
//!
//! The hub motion is sampled exactly as fmpy's co-simulation master does with held inputs: at
//! each communication point t_k = k·h the inputs are set to ω2(t_k), dω2(t_k) and held over the
//! step. ω2(t) = (Ω/T)(t − (T/2π) sin(2πt/T)) for t ≤ T, Ω after.
//!
//! Usage: see [`USAGE`] (`spinup --help`).
//! Prints CSV `time,tip_u3,root_moment_2,root_moment_elastic_2` on stdout. If the solution blows
//! up, the rows so far are printed, the error goes to stderr and the exit code is 2.

use flexplate::{Discretization, HubMotion, Params, Plate, cli};
use std::process::ExitCode;

const USAGE: &str = "\
Usage: spinup [--omega 10] [--period 5] [--stop-time 10] [--step 0.01]
              [--dynamic-stiffening true|false] [--discretization 1|2|3] [--mesh NX NY]
              [--deformed FILE.csv]
The paper's spin-up about a2 to omega [rad/s] over period [s], held after, on the Rust core:
CSV time,tip_u3,root_moment_2,root_moment_elastic_2 on stdout. Defaults as shown: the present
model (dynamic stiffening), finite elements (1; 2 = assumed modes, 3 = fe_modes), mesh 8 4.
--deformed writes the plate at the largest tip_u3 of the run (finite elements only): a comment
line with that time and tip_u3, then CSV x,y,u3 of every node [m].";

fn hub(omega: f64, period: f64, t: f64) -> HubMotion {
    HubMotion::paper_spin_up(t, period, omega)
}

fn main() -> ExitCode {
    let mut omega = 10.0;
    let mut period = 5.0;
    let mut stop = 10.0;
    let mut step = 0.01;
    let mut params = Params::default();
    let mut deformed: Option<String> = None;
    let exit = cli::options("spinup", USAGE, |option, args| {
        match option {
            "--omega" => omega = args.number(option)?,
            "--period" => period = args.number(option)?,
            "--stop-time" => stop = args.number(option)?,
            "--step" => step = args.number(option)?,
            "--dynamic-stiffening" => {
                params.dynamic_stiffening =
                    args.choice(option, &[("true", true), ("false", false)])?
            }
            "--discretization" => {
                params.discretization = args.choice(
                    option,
                    &[
                        ("1", Discretization::FiniteElements),
                        ("2", Discretization::AssumedModes),
                        ("3", Discretization::FeModes),
                    ],
                )?
            }
            "--mesh" => (params.n_elements_length, params.n_elements_width) = args.mesh(option)?,
            "--deformed" => deformed = Some(args.value(option, "FILE")?),
            _ => return Ok(false),
        }
        Ok(true)
    });
    if let Some(code) = exit {
        return code;
    }
    let mut plate = match Plate::try_new(&params) {
        Ok(p) => p,
        Err(e) => {
            eprintln!("spinup: {e}");
            return ExitCode::from(1);
        }
    };
    plate.start_at(0.0, hub(omega, period, 0.0)).expect("start");
    let n = (stop / step).round() as u64;
    let row = |t: f64, p: &Plate| {
        let o = p.outputs();
        println!(
            "{t:.10},{:.17e},{:.17e},{:.17e}",
            o.tip_u3,
            o.root.moment[1],
            o.root.moment_elastic()[1]
        );
    };
    // (time, tip_u3, nodes) at the largest tip_u3 so far.
    let mut peak: Option<(f64, f64, Vec<[f64; 3]>)> = None;
    println!("time,tip_u3,root_moment_2,root_moment_elastic_2");
    row(0.0, &plate);
    let mut code = ExitCode::SUCCESS;
    for k in 0..n {
        let t = k as f64 * step;
        if let Err(e) = plate
            .set_hub(hub(omega, period, t))
            .and_then(|_| plate.do_step(step))
        {
            eprintln!("spinup: step at t = {t} s failed: {e}");
            code = ExitCode::from(2);
            break;
        }
        let t_end = (k + 1) as f64 * step;
        row(t_end, &plate);
        let tip = plate.outputs().tip_u3;
        if deformed.is_some() && peak.as_ref().is_none_or(|p| tip > p.1) {
            peak = Some((t_end, tip, plate.nodal_deflection()));
        }
    }
    if let (Some(file), Some((t, tip, nodes))) = (deformed, peak)
        && let Err(e) = write_nodes(&file, t, tip, &nodes)
    {
        eprintln!("spinup: {file}: {e}");
        return ExitCode::from(1);
    }
    code
}

fn write_nodes(file: &str, t: f64, tip: f64, nodes: &[[f64; 3]]) -> std::io::Result<()> {
    use std::io::Write;
    let mut w = std::io::BufWriter::new(std::fs::File::create(file)?);
    writeln!(w, "# largest tip_u3 {tip:.9e} m at t = {t:.4} s")?;
    writeln!(w, "x,y,u3")?;
    for [x, y, u3] in nodes {
        writeln!(w, "{x:.9e},{y:.9e},{u3:.9e}")?;
    }
    w.flush()
}
