//! Campbell diagram data: the lowest natural frequencies of the plate at constant spin about a
//! hub axis a1, a2 or a3, for the present model (with and without the gyroscopic coupling) and
//! the traditional model (no dynamic stiffening, without the gyroscopic coupling), over
//! `flexplate::modal::modes_at`.
//!
//! Usage: campbell [--axis 1|2|3] [--max-omega 30] [--points 61] [--count 4] [--mesh NX NY]
//!                 [--mount-position X Y Z] [--mount-angles YAW PITCH ROLL] [--out FILE.csv]
//! The mount options place the plate on the hub as the FMU parameters mount_position_1..3 [m]
//! and mount_yaw, mount_pitch, mount_roll [rad] do; the spin about the hub axis is then seen by
//! the plate as ω_b = Cᵀω with its origin's centripetal acceleration (`Mount::to_plate`).
//! CSV columns: omega, present_gyro_1..k, present_1..k, traditional_1..k, in rad/s; a negative
//! value is the growth rate of a divergent (statically unstable) mode. Without --out the CSV goes
//! to stdout. The plate is the default paper plate (SPEC Table 1).

use flexplate::{HubMotion, Params, Plate, cli, modal};
use std::io::Write;
use std::process::ExitCode;

fn main() -> ExitCode {
    let mut axis = 2usize;
    let mut max_omega = 30.0;
    let mut points = 61usize;
    let mut count = 4usize;
    let mut out: Option<String> = None;
    let mut params = Params::default();
    let parsed = cli::parse(std::env::args().skip(1), |option, args| {
        match option {
            "--axis" => axis = args.integer(option)?,
            "--max-omega" => max_omega = args.number(option)?,
            "--points" => points = args.integer(option)?,
            "--count" => count = args.integer(option)?,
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
    if let Err(e) = parsed {
        eprintln!("campbell: {e}");
        return ExitCode::from(1);
    }
    if !(1..=3).contains(&axis) || points < 2 || count == 0 {
        eprintln!("campbell: need --axis 1|2|3, --points >= 2, --count >= 1");
        return ExitCode::from(1);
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
