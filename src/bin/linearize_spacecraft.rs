//! A linear model of FlexSpacecraft about a steady spin, for attitude control design: A, B, C,
//! D as JSON with the keys of `linearize`'s files (`flexplate::spacecraft::linear_model`,
//! docs/LINEAR_MODELS.md).
//!
//! Usage: linearize_spacecraft [--omega W1 W2 W3] [--wheel-momentum H1 H2 H3] [--out FILE.json]
//!                  [--n-plates N] [--hub-mass M] [--hub-inertia J11 J22 J33]
//!                  [--hub-products J12 J13 J23] [--mesh NX NY]
//!                  [--discretization fe|am|fe_modes] [--n-modes N]
//!                  [--no-stiffening] [--rayleigh ALPHA BETA] [--damping-ratio Z]
//!                  [--damping-ratios Z1 Z2 Z3] [--length L] [--width W]
//!                  [--thickness H] [--youngs-modulus E] [--poisson-ratio NU]
//!                  [--orthotropic E1 E2 G12 NU12] [--tip-body M J1 J2 J3 X Y]
//!                  [--areal-density RHO] [--hub-radius R] [--mount-position X Y Z]
//!                  [--mount-angles YAW PITCH ROLL]
//! --omega is the steady spin (FlexSpacecraft's omega_start, a components, rad/s; default at
//! rest); it must be a steady motion of the whole (a principal axis through the centre of
//! mass). --wheel-momentum is the reaction wheels' steady momentum relative to the hub (a
//! components, N·m·s; default none): along the spin, or any at rest. Every other option is
//! the FMU parameter of the same name (FlexSpacecraft's defaults: two paper plates as wings
//! along ±a1 on a 50 kg, 5 kg·m² hub). Without --out the JSON goes to stdout.

use flexplate::cli;
use flexplate::spacecraft::SpacecraftParams;
use flexplate::spacecraft::linear_model::{SpacecraftLinearModel, to_json};
use std::process::ExitCode;

const USAGE: &str = "usage: linearize_spacecraft [--omega W1 W2 W3] [--wheel-momentum H1 H2 H3] \
[--out FILE.json] \
[--n-plates N] [--hub-mass M] [--hub-inertia J11 J22 J33] [--hub-products J12 J13 J23] \
[--mesh NX NY] [--discretization fe|am|fe_modes] [--n-modes N] [--no-stiffening] \
[--rayleigh ALPHA BETA] [--damping-ratio Z] [--damping-ratios Z1 Z2 Z3] [--length L] [--width W] \
[--thickness H] [--youngs-modulus E] [--poisson-ratio NU] [--orthotropic E1 E2 G12 NU12] \
[--tip-body M J1 J2 J3 X Y] [--areal-density RHO] [--hub-radius R] [--mount-position X Y Z] \
[--mount-angles YAW PITCH ROLL]";

fn parse() -> Result<(SpacecraftParams, [f64; 3], Option<String>), ExitCode> {
    let mut sc = SpacecraftParams::default();
    let mut wheels = [0.0; 3];
    let mut out = None;
    let exit = cli::options("linearize_spacecraft", USAGE, |option, args| {
        let p = &mut sc.plate;
        match option {
            "--omega" => sc.omega_start = args.three(option)?,
            "--wheel-momentum" => wheels = args.three(option)?,
            "--out" => out = Some(args.value(option, "FILE")?),
            "--n-plates" => sc.n_plates = args.value(option, "an integer in [1, 4]")?,
            "--hub-mass" => sc.hub_mass = args.number(option)?,
            "--hub-inertia" => {
                let d = args.three(option)?;
                (0..3).for_each(|i| sc.hub_inertia[i][i] = d[i]);
            }
            "--hub-products" => {
                let [j12, j13, j23] = args.three(option)?;
                let j = &mut sc.hub_inertia;
                (j[0][1], j[1][0], j[0][2], j[2][0], j[1][2], j[2][1]) =
                    (j12, j12, j13, j13, j23, j23);
            }
            _ => return cli::plate_option(p, option, args),
        }
        Ok(true)
    });
    match exit {
        Some(code) => Err(code),
        None => Ok((sc, wheels, out)),
    }
}

fn main() -> ExitCode {
    let (params, wheels, out) = match parse() {
        Ok(p) => p,
        Err(code) => return code,
    };
    let model = match SpacecraftLinearModel::about_spin_with_wheels(&params, wheels) {
        Ok(m) => m,
        Err(e) => {
            eprintln!("linearize_spacecraft: {e}");
            return ExitCode::from(1);
        }
    };
    cli::write_linear_model(
        "linearize_spacecraft",
        &to_json(&model, &params),
        out.as_deref(),
        (model.a.nrows(), model.b.ncols(), model.c.nrows()),
    )
}
