//! Campbell diagram data: the lowest natural frequencies of the plate at constant spin about a
//! hub axis a1, a2 or a3, for the present model (with and without the gyroscopic coupling) and
//! the traditional model (no dynamic stiffening, without the gyroscopic coupling), over
//! `flexplate::plate::modal::modes_at`.
//!
//! Usage: see [`USAGE`] (`campbell --help`).
//! CSV columns: omega, present_gyro_1..k, present_1..k, traditional_1..k, in rad/s; a negative
//! value is the growth rate of a divergent (statically unstable) mode. Without --out the CSV goes
//! to stdout. The plate is the default paper plate (the paper's Table 1).

use flexplate::{HubMotion, Params, Plate, cli, plate::modal};
use std::io::Write;
use std::process::ExitCode;

const USAGE: &str = "\
Usage: campbell [--axis 1|2|3] [--max-omega 30] [--points 61] [--count 4] [--mesh NX NY]
                [--mount-position X Y Z] [--mount-angles YAW PITCH ROLL] [--out FILE.csv]
Lowest natural frequencies [rad/s] of the paper plate at constant spin about the hub axis, from 0
to max-omega in points steps: present model with and without gyroscopic coupling, traditional
model. The mount options place the plate on the hub as the FMU parameters mount_position_1..3 [m]
and mount_yaw, mount_pitch, mount_roll [rad] do (the plate then sees the spin as C^T omega, with
its origin's centripetal acceleration). CSV to FILE.csv, or stdout without --out; defaults as
shown, mesh 8 4, no mount offset or rotation.";

fn main() -> ExitCode {
    let mut axis = 2usize;
    let mut max_omega = 30.0;
    let mut points = 61usize;
    let mut count = 4usize;
    let mut out: Option<String> = None;
    let mut params = Params::default();
    let exit = cli::options("campbell", USAGE, |option, args| {
        match option {
            "--axis" => axis = args.choice(option, &[("1", 1), ("2", 2), ("3", 3)])?,
            "--max-omega" => max_omega = args.number(option)?,
            "--points" => points = args.integer_from(option, 2)?,
            "--count" => count = args.integer_from(option, 1)?,
            "--out" => out = Some(args.value(option, "FILE")?),
            "--mesh" => (params.n_elements_length, params.n_elements_width) = args.mesh(option)?,
            "--mount-position" => {
                params.mount_position_1 = args.number(option)?;
                params.mount_position_2 = args.number(option)?;
                params.mount_position_3 = args.number(option)?;
            }
            "--mount-angles" => {
                params.mount_yaw = args.number(option)?;
                params.mount_pitch = args.number(option)?;
                params.mount_roll = args.number(option)?;
            }
            _ => return Ok(false),
        }
        Ok(true)
    });
    if let Some(code) = exit {
        return code;
    }
    let build = |dynamic: bool| {
        let p = Params {
            dynamic_stiffening: dynamic,
            ..params.clone()
        };
        Plate::try_new(&p)
    };
    let (present, traditional) = match (build(true), build(false)) {
        (Ok(a), Ok(b)) => (a, b),
        (Err(e), _) | (_, Err(e)) => {
            eprintln!("campbell: {e}");
            return ExitCode::from(1);
        }
    };
    let mut csv = String::from("omega");
    for name in ["present_gyro", "present", "traditional"] {
        for k in 1..=count {
            csv.push_str(&format!(",{name}_{k}"));
        }
    }
    csv.push('\n');
    for j in 0..points {
        let w = max_omega * j as f64 / (points - 1) as f64;
        // The same mount for both plates: the plate-frame motion of the hub spin.
        let spin = present.mount().to_plate(&HubMotion::spin(axis - 1, w));
        csv.push_str(&format!("{w:.6}"));
        for (plate, gyro) in [(&present, true), (&present, false), (&traditional, false)] {
            match modal::frequencies_at(plate.system(), &spin, gyro, count) {
                Ok(f) => {
                    for k in 0..count {
                        match f.get(k) {
                            Some(v) => csv.push_str(&format!(",{v:.9}")),
                            None => csv.push_str(",nan"),
                        }
                    }
                }
                Err(e) => {
                    eprintln!("campbell: omega = {w}: {e}");
                    return ExitCode::from(1);
                }
            }
        }
        csv.push('\n');
    }
    match out {
        Some(path) => {
            if let Err(e) = std::fs::write(&path, csv) {
                eprintln!("campbell: cannot write {path}: {e}");
                return ExitCode::from(1);
            }
        }
        None => {
            let _ = std::io::stdout().write_all(csv.as_bytes());
        }
    }
    ExitCode::SUCCESS
}
