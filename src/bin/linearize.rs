//! A linear model of the plate about a steady hub motion, for control design: A, B, C, D and
//! the second-order parts they are built from, as JSON (`flexplate::plate::linear_model`,
//! docs/LINEAR_MODELS.md).
//!
//! Usage: linearize [--omega W1 W2 W3] [--accel A1 A2 A3] [--out FILE.json]
//!                  [--mesh NX NY] [--discretization fe|am|fe_modes] [--n-modes N]
//!                  [--am-modes NL NW] [--no-stiffening] [--rayleigh ALPHA BETA]
//!                  [--damping-ratio Z] [--damping-ratios Z1 Z2 Z3]
//!                  [--length L] [--width W] [--thickness H] [--youngs-modulus E]
//!                  [--poisson-ratio NU] [--orthotropic E1 E2 G12 NU12] [--tip-body M J1 J2 J3 X Y]
//!                  [--areal-density RHO] [--hub-radius R]
//!                  [--mount-position X Y Z] [--mount-angles YAW PITCH ROLL]
//! ω [rad/s] and a0 [m/s²] are hub components at O, like the FMU's inputs (dω = 0: a steady
//! motion). The plate options are the FMU parameters of the same names (the paper's Table 1 by
//! default). Without --out the JSON goes to stdout.

use flexplate::plate::linear_model::{Parts, to_json};
use flexplate::{Params, Plate, cli};
use std::process::ExitCode;

const USAGE: &str = "usage: linearize [--omega W1 W2 W3] [--accel A1 A2 A3] [--out FILE.json] \
[--mesh NX NY] [--discretization fe|am|fe_modes] [--n-modes N] [--am-modes NL NW] \
[--no-stiffening] [--rayleigh ALPHA BETA] [--damping-ratio Z] [--damping-ratios Z1 Z2 Z3] \
[--length L] [--width W] [--thickness H] \
[--youngs-modulus E] [--poisson-ratio NU] [--orthotropic E1 E2 G12 NU12] [--tip-body M J1 J2 J3 X Y] \
[--areal-density RHO] [--hub-radius R] \
[--mount-position X Y Z] [--mount-angles YAW PITCH ROLL]";

fn main() -> ExitCode {
    let mut omega = [0.0; 3];
    let mut accel = [0.0; 3];
    let mut out: Option<String> = None;
    let mut p = Params::default();
    let exit = cli::options("linearize", USAGE, |option, args| {
        match option {
            "--omega" => omega = args.three(option)?,
            "--accel" => accel = args.three(option)?,
            "--out" => out = Some(args.value(option, "FILE")?),
            "--am-modes" => {
                p.n_modes_length = args.value(option, "NL NW (two integers)")?;
                p.n_modes_width = args.value(option, "NL NW (two integers)")?;
            }
            _ => return cli::plate_option(&mut p, option, args),
        }
        Ok(true)
    });
    if let Some(code) = exit {
        return code;
    }
    let result = Plate::try_new(&p).and_then(|plate| {
        let parts = Parts::of(&plate);
        let model = parts.linearize(omega, accel)?;
        Ok((parts, model))
    });
    let (parts, model) = match result {
        Ok(r) => r,
        Err(e) => {
            eprintln!("linearize: {e}");
            return ExitCode::from(1);
        }
    };
    let about = serde_json::to_value(&p).unwrap_or(serde_json::Value::Null);
    cli::write_linear_model(
        "linearize",
        &to_json(&parts, &model, about),
        out.as_deref(),
        (model.a.nrows(), model.b.ncols(), model.c.nrows()),
    )
}
