//! Command-line options of the binaries (`campbell`, `spinup`, `linearize`, ...): `--name
//! value…` read in order, each bad option reported with its name and the form it expects;
//! `--help` prints the usage. And the linearize tools' common output ([`write_linear_model`]).

use crate::{Discretization, Params};
use std::process::ExitCode;
use std::str::FromStr;

/// The arguments not yet read.
pub struct Args(std::vec::IntoIter<String>);

impl Args {
    /// The value after `option`, parsed; `form` says what it should look like in the error.
    pub fn value<T: FromStr>(&mut self, option: &str, form: &str) -> Result<T, String> {
        match self.0.next() {
            Some(s) => s
                .parse()
                .map_err(|_| format!("{option} needs {form}, not \"{s}\"")),
            None => Err(format!("{option} needs {form}")),
        }
    }

    pub fn number(&mut self, option: &str) -> Result<f64, String> {
        self.value(option, "a number")
    }

    pub fn integer(&mut self, option: &str) -> Result<usize, String> {
        self.value(option, "a non-negative integer")
    }

    /// An integer of at least `min`.
    pub fn integer_from(&mut self, option: &str, min: usize) -> Result<usize, String> {
        let form = format!("an integer >= {min}");
        let n = self.value(option, &form)?;
        if n < min {
            return Err(format!("{option} needs {form}, not \"{n}\""));
        }
        Ok(n)
    }

    /// One of `choices`, given by their spelling (`true|false`, `1|2`).
    pub fn choice<T: Copy>(&mut self, option: &str, choices: &[(&str, T)]) -> Result<T, String> {
        let names: Vec<&str> = choices.iter().map(|c| c.0).collect();
        let s: String = self.value(option, &names.join("|"))?;
        match choices.iter().find(|c| c.0 == s) {
            Some(c) => Ok(c.1),
            None => Err(format!("{option} needs {}, not \"{s}\"", names.join("|"))),
        }
    }

    /// `NX NY`: the elements along the length and the width.
    /// Three numbers after `option` (a vector).
    pub fn three(&mut self, option: &str) -> Result<[f64; 3], String> {
        Ok([
            self.number(option)?,
            self.number(option)?,
            self.number(option)?,
        ])
    }

    pub fn mesh(&mut self, option: &str) -> Result<(i32, i32), String> {
        let form = "NX NY (two integers, the elements along the length and the width)";
        Ok((self.value(option, form)?, self.value(option, form)?))
    }
}

/// What the arguments ask for.
#[derive(Debug, PartialEq)]
pub enum Parsed {
    Run,
    Help,
}

/// Reads `args` (without the program name) front to back: each option is handed to `handle`
/// with the arguments after it, to take its values from; `handle` returns `Ok(false)` for an
/// option it does not know. `--help` or `-h` anywhere asks for the usage instead. The first
/// bad or unknown option is the error.
pub fn parse(
    args: impl IntoIterator<Item = String>,
    mut handle: impl FnMut(&str, &mut Args) -> Result<bool, String>,
) -> Result<Parsed, String> {
    let args: Vec<String> = args.into_iter().collect();
    if args.iter().any(|a| a == "--help" || a == "-h") {
        return Ok(Parsed::Help);
    }
    let mut args = Args(args.into_iter());
    while let Some(option) = args.0.next() {
        if !handle(&option, &mut args)? {
            return Err(if option.starts_with('-') {
                format!("unknown option {option}")
            } else {
                format!("unexpected argument \"{option}\" (every value follows its option)")
            });
        }
    }
    Ok(Parsed::Run)
}

/// [`parse`] of the process arguments for a binary's `main`: `None` to go on, or the exit code
/// to return with after printing the usage (`--help`: stdout, code 0) or the error (stderr,
/// code 1). `usage` is the binary's usage text.
pub fn options(
    program: &str,
    usage: &str,
    handle: impl FnMut(&str, &mut Args) -> Result<bool, String>,
) -> Option<ExitCode> {
    match parse(std::env::args().skip(1), handle) {
        Ok(Parsed::Run) => None,
        Ok(Parsed::Help) => {
            println!("{usage}");
            Some(ExitCode::SUCCESS)
        }
        Err(e) => {
            eprintln!("{program}: {e} (`{program} --help` lists the options)");
            Some(ExitCode::from(1))
        }
    }
}

/// The plate's options shared by the linearize tools (the FMU parameters of the same names):
/// applies `option` to `p` and says whether it was one of them.
pub fn plate_option(p: &mut Params, option: &str, args: &mut Args) -> Result<bool, String> {
    match option {
        "--mesh" => (p.n_elements_length, p.n_elements_width) = args.mesh(option)?,
        "--discretization" => {
            p.discretization = args.choice(
                option,
                &[
                    ("fe", Discretization::FiniteElements),
                    ("am", Discretization::AssumedModes),
                    ("fe_modes", Discretization::FeModes),
                ],
            )?
        }
        "--n-modes" => p.n_modes = args.value(option, "an integer")?,
        "--no-stiffening" => p.dynamic_stiffening = false,
        "--rayleigh" => {
            p.rayleigh_alpha = args.number(option)?;
            p.rayleigh_beta = args.number(option)?;
        }
        "--damping-ratio" => p.damping_ratio = args.number(option)?,
        "--damping-ratios" => {
            [p.damping_ratio_1, p.damping_ratio_2, p.damping_ratio_3] = args.three(option)?
        }
        "--length" => p.length = args.number(option)?,
        "--width" => p.width = args.number(option)?,
        "--thickness" => p.thickness = args.number(option)?,
        "--youngs-modulus" => p.youngs_modulus = args.number(option)?,
        "--poisson-ratio" => p.poisson_ratio = args.number(option)?,
        "--orthotropic" => {
            p.material = crate::MaterialKind::Orthotropic;
            p.modulus_1 = args.number(option)?;
            p.modulus_2 = args.number(option)?;
            p.shear_modulus_12 = args.number(option)?;
            p.poisson_ratio_12 = args.number(option)?;
        }
        "--tip-body" => {
            p.tip_mass = args.number(option)?;
            [p.tip_inertia_1, p.tip_inertia_2, p.tip_inertia_3] = args.three(option)?;
            p.tip_x = args.number(option)?;
            p.tip_y = args.number(option)?;
        }
        "--areal-density" => p.areal_density = args.number(option)?,
        "--hub-radius" => p.hub_radius = args.number(option)?,
        "--mount-position" => {
            [p.mount_position_1, p.mount_position_2, p.mount_position_3] = args.three(option)?
        }
        "--mount-angles" => [p.mount_yaw, p.mount_pitch, p.mount_roll] = args.three(option)?,
        _ => return Ok(false),
    }
    Ok(true)
}

/// Writes a linear model's JSON `value` to `out` (stdout without it) for the binary `tool`,
/// reporting its size `(states, inputs, outputs)`; the exit code says whether it worked.
pub fn write_linear_model(
    tool: &str,
    value: &impl serde::Serialize,
    out: Option<&str>,
    (states, inputs, outputs): (usize, usize, usize),
) -> ExitCode {
    let text = match serde_json::to_string(value) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("{tool}: {e}");
            return ExitCode::from(1);
        }
    };
    match out {
        Some(path) => {
            if let Err(e) = std::fs::write(path, text) {
                eprintln!("{tool}: cannot write {path}: {e}");
                return ExitCode::from(1);
            }
            eprintln!("{tool}: {states} states, {inputs} inputs, {outputs} outputs -> {path}");
        }
        None => {
            use std::io::Write;
            let _ = std::io::stdout().write_all(text.as_bytes());
        }
    }
    ExitCode::SUCCESS
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(line: &str) -> Result<(f64, usize, (i32, i32), bool), String> {
        let (mut x, mut n, mut mesh, mut flag) = (0.0, 0, (0, 0), false);
        let parsed = parse(line.split_whitespace().map(String::from), |option, args| {
            match option {
                "--x" => x = args.number(option)?,
                "--n" => n = args.integer(option)?,
                "--k" => n = args.integer_from(option, 2)?,
                "--mesh" => mesh = args.mesh(option)?,
                "--flag" => flag = args.choice(option, &[("true", true), ("false", false)])?,
                _ => return Ok(false),
            }
            Ok(true)
        })?;
        assert_eq!(parsed, Parsed::Run);
        Ok((x, n, mesh, flag))
    }

    #[test]
    fn options_in_any_order_and_defaults_kept() {
        assert_eq!(
            run("--mesh 8 4 --x 2.5 --flag true --n 3"),
            Ok((2.5, 3, (8, 4), true))
        );
        assert_eq!(run(""), Ok((0.0, 0, (0, 0), false)));
    }

    #[test]
    fn errors_name_the_option_and_the_form() {
        let form = "NX NY (two integers, the elements along the length and the width)";
        assert_eq!(
            run("--mesh 8x4"),
            Err(format!("--mesh needs {form}, not \"8x4\""))
        );
        assert_eq!(run("--mesh 8"), Err(format!("--mesh needs {form}")));
        assert_eq!(run("--x"), Err("--x needs a number".into()));
        assert_eq!(
            run("--n -1"),
            Err("--n needs a non-negative integer, not \"-1\"".into())
        );
        assert_eq!(
            run("--flag yes"),
            Err("--flag needs true|false, not \"yes\"".into())
        );
        assert_eq!(
            run("--k 1"),
            Err("--k needs an integer >= 2, not \"1\"".into())
        );
        assert_eq!(run("--x 1 --y 2"), Err("unknown option --y".into()));
        assert_eq!(
            run("--x 1 2"),
            Err("unexpected argument \"2\" (every value follows its option)".into())
        );
    }

    #[test]
    fn orthotropic_sets_the_material_and_its_four_constants_in_order() {
        let mut p = Params::default();
        let line = "--orthotropic 1e11 1e10 5e9 0.25 --thickness 0.01";
        let parsed = parse(line.split_whitespace().map(String::from), |option, args| {
            plate_option(&mut p, option, args)
        });
        assert_eq!(parsed, Ok(Parsed::Run));
        assert_eq!(p.material, crate::MaterialKind::Orthotropic);
        assert_eq!(
            (
                p.modulus_1,
                p.modulus_2,
                p.shear_modulus_12,
                p.poisson_ratio_12
            ),
            (1e11, 1e10, 5e9, 0.25)
        );
        assert_eq!(p.thickness, 0.01);
        let short = parse(
            ["--orthotropic", "1e11", "1e10"].map(String::from),
            |o, a| plate_option(&mut Params::default(), o, a),
        );
        assert_eq!(short, Err("--orthotropic needs a number".into()));
    }

    #[test]
    fn help_wins_over_everything_else() {
        for line in ["--help", "--x 1 -h", "--bogus --help", "--mesh 8x4 --help"] {
            let parsed = parse(line.split_whitespace().map(String::from), |_, _| Ok(false));
            assert_eq!(parsed, Ok(Parsed::Help), "{line}");
        }
    }
}
