//! Validity warnings through the C API: raised once per run, with the numbers, as
//! logStatusWarning (fmi2Warning), never silently.

use crate::capi;
use capi::*;

/// The converged first frequency of the paper plate at rest (docs/VERIFICATION.md), λ sqrt(D/(ρL⁴))
/// with λ = 3.4392 (12.568 rad/s); the default 8×4 mesh is within 0.02 % of it
/// (tests/plate/verification.rs).
fn first_frequency_reference() -> f64 {
    let p = flexplate::Params::default();
    let d = p.youngs_modulus * p.thickness.powi(3) / (12.0 * (1.0 - p.poisson_ratio.powi(2)));
    flexplate::reference::PAPER_PLATE_LAMBDA * (d / (p.areal_density * p.length.powi(4))).sqrt()
}

fn warnings(f: &Fmu) -> Vec<String> {
    f.with_status(WARNING)
        .into_iter()
        .map(|(c, m)| {
            assert_eq!(c, "logStatusWarning");
            m
        })
        .collect()
}

#[test]
fn traditional_model_spun_past_its_first_frequency_warns_once_with_the_numbers() {
    let f = Fmu::new(true);
    // Traditional model, already spinning at 15 rad/s about a2 when initialized: warned at
    // fmi2ExitInitializationMode (the first natural frequency at rest is about 12.6 rad/s).
    let exit = f.init(&[("omega_2", 15.0)], &[], &[("dynamic_stiffening", false)]);
    assert_eq!(exit, WARNING, "{:?}", f.messages());
    let w = warnings(&f);
    assert_eq!(w.len(), 1, "{w:?}");
    let msg = &w[0];
    assert!(msg.starts_with("fmi2ExitInitializationMode: "), "{msg}");
    assert!(msg.contains("15.0000 rad/s"), "{msg}");
    assert!(msg.contains("dynamic_stiffening = false"), "{msg}");
    let omega1: f64 = msg
        .split("first natural frequency at rest ")
        .nth(1)
        .and_then(|s| s.split(' ').next())
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| panic!("no frequency in {msg}"));
    // The 8×4 mesh's 12.5699 rad/s printed to 4 decimals: within 2e-4 (+ the rounding) of
    // the reference 12.568 (measured 1.5e-4). The smoke window 12.0-13.5 it replaces passed any
    // frequency within 7 %.
    let reference = first_frequency_reference();
    assert!(
        (omega1 / reference - 1.0).abs() < 2e-4 + 5e-5 / reference,
        "{omega1} vs {reference}"
    );
    // Once per run: more steps and a faster spin about a1 and a2 do not repeat it.
    let mut t = 0.0;
    for k in 0..5 {
        f.set_real("omega_1", 1.0 + k as f64);
        let s = f.step(t, 0.001);
        assert!(s == OK || s == ERROR, "{s}");
        t += 0.001;
        if s == ERROR {
            break;
        }
    }
    assert_eq!(warnings(&f).len(), 1, "{:?}", warnings(&f));
}

#[test]
fn spin_up_to_20_warns_before_the_traditional_model_diverges() {
    use std::f64::consts::TAU;
    // Logging off, as in fmpy's simulate_fmu: a returned fmi2Warning is logged all the same
    // (FMI 2.0 §2.1.3).
    let f = Fmu::new(false);
    assert_eq!(f.init(&[], &[], &[("dynamic_stiffening", false)]), OK);
    let (omega, period, h) = (20.0, 5.0, 0.01);
    let mut first_warning = None;
    let mut failed = None;
    for k in 0..1000 {
        let t = k as f64 * h;
        let (w, dw) = if t < period {
            (
                omega / period * (t - period / TAU * (TAU * t / period).sin()),
                omega / period * (1.0 - (TAU * t / period).cos()),
            )
        } else {
            (omega, 0.0)
        };
        f.set_real("omega_2", w);
        f.set_real("domega_2", dw);
        let status = f.step(t, h);
        if first_warning.is_none() && warnings(&f).iter().any(|m| m.contains("in-plane spin")) {
            assert_eq!(status, WARNING);
            first_warning = Some((t, w));
        }
        match status {
            OK | WARNING => {}
            ERROR => {
                failed = Some(t);
                break;
            }
            s => panic!("{s}"),
        }
    }
    let (t_warn, w_warn) = first_warning.expect("a spin warning");
    let t_fail = failed.expect("the traditional model diverges at 20 rad/s");
    assert!(
        t_warn < t_fail,
        "warned at {t_warn} s, failed at {t_fail} s"
    );
    // Warned at the first communication point whose omega_2 exceeds the first frequency
    // ω1 (12.568 rad/s within 2e-4): omega_2 rises by at most dω2·h = 2Ω/T · h = 0.08 rad/s a
    // step, so w_warn is in [ω1, ω1 + 0.08]. (It replaces a 12.0-13.5 smoke window.)
    let w1 = first_frequency_reference();
    assert!(
        w_warn > w1 * (1.0 - 2e-4) && w_warn < w1 * (1.0 + 2e-4) + 2.0 * omega / period * h,
        "warned at omega_2 = {w_warn}, first frequency {w1}"
    );
    let w: Vec<String> = warnings(&f)
        .into_iter()
        .filter(|m| m.contains("in-plane spin"))
        .collect();
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(
        w[0].starts_with("fmi2DoStep: ") && w[0].contains("unstable"),
        "{}",
        w[0]
    );
}

#[test]
fn present_model_at_20_rad_per_s_has_no_spin_warning() {
    let f = Fmu::new(true);
    assert_eq!(
        f.init(&[("omega_2", 20.0)], &[], &[]),
        OK,
        "{:?}",
        f.messages()
    );
    for k in 0..3 {
        assert_eq!(f.step(k as f64 * 0.01, 0.01), OK, "{:?}", f.messages());
    }
    assert!(warnings(&f).is_empty(), "{:?}", warnings(&f));
}

#[test]
fn deflection_beyond_five_percent_of_the_length_warns_once() {
    // A hard hub acceleration normal to the plate bends it far beyond first-order validity.
    let f = Fmu::new(true);
    assert_eq!(
        f.init(
            &[("accel_3", 40.0)],
            &[("n_elements_length", 8), ("n_elements_width", 4)],
            &[]
        ),
        OK
    );
    let mut statuses = Vec::new();
    for k in 0..100 {
        statuses.push(f.step(k as f64 * 0.01, 0.01));
    }
    assert!(
        statuses.iter().all(|&s| s == OK || s == WARNING),
        "{statuses:?}"
    );
    assert_eq!(statuses.iter().filter(|&&s| s == WARNING).count(), 1);
    let w = warnings(&f);
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(
        w[0].starts_with("fmi2DoStep: t = ") && w[0].contains("% of the length"),
        "{}",
        w[0]
    );
    let tip = f.get_reals(&["tip_u3"])[0];
    assert!(tip.is_finite());
}
