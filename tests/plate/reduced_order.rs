//! The reduced-order variant (fe_modes) against the full finite-element model of the same
//! mesh, an independent computation of the same physics: the paper's spin-up peaks, the first
//! three frequencies at constant spin about a2 and a3 (with the gyroscopic coupling) and a
//! general 3-axis motion with a translating hub. `cargo test --release --test reduced_order --
//! --ignored --nocapture` prints the accuracy table of the README.

use crate::common;

use common::{root_loads, run, spin_up};
use flexplate::{Discretization, HubMotion, Outputs, Params, Plate, plate::modal};

fn reduced(n_modes: i32) -> Params {
    Params {
        discretization: Discretization::FeModes,
        n_modes,
        ..Params::default()
    }
}

/// Peak tip_u3 and peak |root_moment_2| of the paper's spin-up to Ω (10 ms held steps, 10 s).
fn spin_up_peaks(p: &Params, omega: f64) -> [f64; 2] {
    let mut plate = Plate::try_new(p).unwrap();
    let history = run(&mut plate, 0.01, 10.0, |t| spin_up(t, 5.0, omega)).unwrap();
    history.iter().fold([0.0f64; 2], |[tip, moment], (_, o)| {
        [tip.max(o.tip_u3), moment.max(o.root.moment[1].abs())]
    })
}

/// Largest relative error of the first three frequencies over spins 0..=max about `axis`.
fn frequency_error(full: &Plate, rom: &Plate, axis: usize, max: f64) -> f64 {
    let mut worst: f64 = 0.0;
    for k in 0..=(max / 5.0) as usize {
        let mut omega = [0.0; 3];
        omega[axis] = 5.0 * k as f64;
        let f = modal::frequencies(full.system(), omega, true, 3).unwrap();
        let r = modal::frequencies(rom.system(), omega, true, 3).unwrap();
        for (a, b) in f.iter().zip(&r) {
            worst = worst.max((b / a - 1.0).abs());
        }
    }
    worst
}

/// A general motion: a 3-axis spin-up with cross-axis rates and a translating hub point.
fn three_axis(t: f64) -> HubMotion {
    let s = spin_up(t, 4.0, 1.0).omega[1]; // 0 → 1 smoothly over 4 s
    let ds = spin_up(t, 4.0, 1.0).domega[1];
    HubMotion {
        omega: [2.0 * s, 8.0 * s, -3.0 * s],
        domega: [2.0 * ds, 8.0 * ds, -3.0 * ds],
        accel: [0.5 * (3.0 * t).sin(), -0.4 * s, 1.5 * (2.0 * t).cos()],
    }
}

fn all_outputs(o: &Outputs) -> [f64; 9] {
    let loads = root_loads(o);
    std::array::from_fn(|i| match i {
        0 => o.tip_u3,
        1 => o.tip_u3_corner_pos,
        2 => o.tip_u3_corner_neg,
        _ => loads[i - 3],
    })
}

/// Largest error of each output over the run, relative to that output's peak in the full run.
fn three_axis_error(full: &Params, rom: &Params) -> f64 {
    let history = |p: &Params| {
        let mut plate = Plate::try_new(p).unwrap();
        run(&mut plate, 0.01, 6.0, three_axis).unwrap()
    };
    let (f, r) = (history(full), history(rom));
    (0..9)
        .map(|i| {
            let peak = f
                .iter()
                .fold(0.0f64, |m, (_, o)| m.max(all_outputs(o)[i].abs()));
            let error = f.iter().zip(&r).fold(0.0f64, |m, ((_, a), (_, b))| {
                m.max((all_outputs(a)[i] - all_outputs(b)[i]).abs())
            });
            error / peak
        })
        .fold(0.0, f64::max)
}

/// The accuracy of fe_modes(n_modes) against the full model of the same mesh: the four
/// spin-up peak errors (Ω = 10 tip, moment, Ω = 20 tip, moment), the frequency errors about
/// a2 and a3 up to 20 and to 30 rad/s, the 3-axis motion's error, and the DOFs.
struct Accuracy {
    dofs: usize,
    peaks: Vec<f64>,
    to_20: [f64; 2],
    to_30: [f64; 2],
    motion: f64,
}

fn accuracy(n_modes: i32) -> Accuracy {
    let full = Params::default();
    let full_plate = Plate::try_new(&full).unwrap();
    let p = reduced(n_modes);
    let rom = Plate::try_new(&p).unwrap();
    let peaks = [10.0, 20.0]
        .iter()
        .flat_map(|&omega| {
            let (f, r) = (spin_up_peaks(&full, omega), spin_up_peaks(&p, omega));
            [r[0] / f[0] - 1.0, r[1] / f[1] - 1.0]
        })
        .collect();
    Accuracy {
        dofs: rom.system().n(),
        peaks,
        to_20: [1, 2].map(|axis| frequency_error(&full_plate, &rom, axis, 20.0)),
        to_30: [1, 2].map(|axis| frequency_error(&full_plate, &rom, axis, 30.0)),
        motion: three_axis_error(&full, &p),
    }
}

fn print_row(n_modes: i32, a: &Accuracy) {
    println!(
        "| {n_modes} | {} | {:+.1e}, {:+.1e} | {:+.1e}, {:+.1e} | {:.1e} / {:.1e} | {:.1e} / {:.1e} | {:.1e} |",
        a.dofs,
        a.peaks[0],
        a.peaks[1],
        a.peaks[2],
        a.peaks[3],
        a.to_20[0],
        a.to_20[1],
        a.to_30[0],
        a.to_30[1],
        a.motion
    );
}

const TABLE_HEADER: &str = "| n_modes | DOFs | Ω = 10 tip, moment | Ω = 20 tip, moment | f1-3 about a2 / a3 ≤ 20 rad/s | ≤ 30 rad/s | 3-axis motion |";

#[test]
fn the_default_n_modes_meets_the_accuracy_bounds() {
    let default = flexplate::variables::flexplate::VARIABLES
        [flexplate::variables::flexplate::index_of("n_modes").unwrap()]
    .start as i32;
    let a = accuracy(default);
    println!("{TABLE_HEADER}");
    print_row(default, &a);
    // The bounds the issue sets for the default: peaks within 0.2 %, the first three
    // frequencies within 0.5 % up to 20 rad/s; and the general motion within 1 % of each
    // output's peak.
    assert!(a.peaks.iter().all(|e| e.abs() < 2e-3), "{:?}", a.peaks);
    assert!(a.to_20.iter().all(|e| *e < 5e-3), "{:?}", a.to_20);
    assert!(a.motion < 1e-2, "3-axis motion: {}", a.motion);
    // Near what the default measures (n_modes = 6): peaks -4.9e-7, -1.0e-5, -2.4e-6, -4.0e-5
    // (docs/VERIFICATION.md's -9.7e-7 .. -4.1e-5 before issue 22 §1; bound 1e-4, 2.5× the worst), frequencies 5.0e-6 / 4.7e-6
    // (bound 1.5e-5, 3×), the 3-axis motion 6.1e-3 (bound 8e-3, 1.3×). The bounds
    // above let a 50-100× regression through; these do not.
    assert!(
        a.peaks.iter().all(|e| e.abs() < 1e-4),
        "measured: {:?}",
        a.peaks
    );
    assert!(
        a.to_20.iter().all(|e| *e < 1.5e-5),
        "measured: {:?}",
        a.to_20
    );
    assert!(a.motion < 8e-3, "measured, 3-axis motion: {}", a.motion);
    // Up to 30 rad/s: measured 2.5e-5 / 1.9e-5 (bound 1e-4, 4x).
    assert!(a.to_30.iter().all(|e| *e < 1e-4), "measured: {:?}", a.to_30);
}

#[test]
#[ignore = "the README's table: cargo test --release --test reduced_order -- --ignored --nocapture"]
fn accuracy_table_by_n_modes() {
    println!("{TABLE_HEADER}");
    for n_modes in [2, 3, 4, 6, 8, 12] {
        print_row(n_modes, &accuracy(n_modes));
    }
}

#[test]
fn the_static_correction_carries_the_centrifugal_stretch() {
    // The in-plane stretch under a held spin, which only the static correction carries (the
    // lowest modes are all bending): root_force_1's elastic part at rest in the spinning frame
    // (Rayleigh damping settles the bending that the spin-up's Coriolis coupling excites).
    let hub = HubMotion::spin(1, 15.0);
    let settled_elastic_force = |p: &Params| {
        let damped = Params {
            rayleigh_alpha: 2.0 * 0.7 * 12.57,
            ..p.clone()
        };
        let mut plate = Plate::try_new(&damped).unwrap();
        plate.start_at(0.0, hub).unwrap();
        let history = run(&mut plate, 0.01, 4.0, |_| hub).unwrap();
        history.last().unwrap().1.root.force_elastic()[0]
    };
    let (f, r) = (
        settled_elastic_force(&Params::default()),
        settled_elastic_force(&reduced(2)),
    );
    println!("settled elastic root_force_1 at 15 rad/s: full {f:e} N, fe_modes(2) {r:e} N");
    // Measured: 1.66e-3 N both, bit for bit (the static correction spans the stretch).
    assert!(f.abs() > 1e-3, "{f}");
    assert!((r / f - 1.0).abs() < 1e-12, "{r} vs {f}");
}
