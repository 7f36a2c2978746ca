//! Command-line options of the binaries (`campbell`, `spinup`): `--name value…` read in order,
//! each bad option reported with its name and the form it expects.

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
    pub fn mesh(&mut self, option: &str) -> Result<(i32, i32), String> {
        let form = "NX NY (two integers, the elements along the length and the width)";
        Ok((self.value(option, form)?, self.value(option, form)?))
    }
}

/// Reads `args` (without the program name) front to back: each option is handed to `handle`
/// with the arguments after it, to take its values from; `handle` returns `Ok(false)` for an
/// option it does not know. The first bad or unknown option is the error.
pub fn parse(
    args: impl IntoIterator<Item = String>,
    mut handle: impl FnMut(&str, &mut Args) -> Result<bool, String>,
) -> Result<(), String> {
    let mut args = Args(args.into_iter().collect::<Vec<_>>().into_iter());
    while let Some(option) = args.0.next() {
        if !handle(&option, &mut args)? {
            return Err(format!("unknown argument {option}"));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(line: &str) -> Result<(f64, usize, (i32, i32), bool), String> {
        let (mut x, mut n, mut mesh, mut flag) = (0.0, 0, (0, 0), false);
        parse(line.split_whitespace().map(String::from), |option, args| {
            match option {
                "--x" => x = args.number(option)?,
                "--n" => n = args.integer(option)?,
                "--mesh" => mesh = args.mesh(option)?,
                "--flag" => flag = args.choice(option, &[("true", true), ("false", false)])?,
                _ => return Ok(false),
            }
            Ok(true)
        })?;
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
        assert_eq!(run("--x 1 --y 2"), Err("unknown argument --y".into()));
    }
}
