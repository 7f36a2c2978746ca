//! fmi2GetDirectionalDerivative through the C API against central differences of
//! fmi2SetReal/fmi2GetReal, at a general state (a plate deformed and moving after a 3-axis
//! hub motion) and a general operating point (all nine inputs non-zero), with a general mount
//! pose and Rayleigh damping (and modal damping on top). Every probe starts from the same FMU state (fmi2SetFMUstate):
//! setting an input makes the acceleration consistent with it, so a probe changes q̈.
//!
//! At a given state the outputs are polynomials of degree two in the inputs, so the central
//! difference has no truncation error: what separates it from the exact derivative is
//! round-off, about 1e-10 of a row's largest entry at the steps used here.

use crate::capi;

use capi::*;
use flexplate::fmi2::ffi::*;
use flexplate::variables::Causality;
use flexplate::variables::flexplate::VARIABLES;
use std::ffi::c_int;
use std::ptr::{null, null_mut};

const INPUTS: [&str; 9] = [
    "omega_1", "omega_2", "omega_3", "domega_1", "domega_2", "domega_3", "accel_1", "accel_2",
    "accel_3",
];
/// The operating point: every input non-zero.
const OPERATING_POINT: [f64; 9] = [0.8, -1.5, 2.1, 0.6, -0.9, 1.3, 0.4, -2.0, 1.1];

fn outputs() -> Vec<&'static str> {
    VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| v.name)
        .collect()
}

fn set_inputs(f: &Fmu, u: &[f64; 9]) {
    let vrs: Vec<u32> = INPUTS.iter().map(|n| vr(n)).collect();
    assert_eq!(unsafe { fmi2SetReal(f.c, vrs.as_ptr(), 9, u.as_ptr()) }, OK);
}

fn directional(f: &Fmu, unknowns: &[&str], knowns: &[&str], seed: &[f64]) -> (c_int, Vec<f64>) {
    let u: Vec<u32> = unknowns.iter().map(|n| vr(n)).collect();
    let k: Vec<u32> = knowns.iter().map(|n| vr(n)).collect();
    let mut out = vec![f64::NAN; u.len()];
    let status = unsafe {
        fmi2GetDirectionalDerivative(
            f.c,
            u.as_ptr(),
            u.len(),
            k.as_ptr(),
            k.len(),
            seed.as_ptr(),
            out.as_mut_ptr(),
        )
    };
    (status, out)
}

/// A plate deformed and moving after 0.3 s of a smooth 3-axis hub motion, then set to the
/// operating point.
fn general_state(reals: &[(&str, f64)], ints: &[(&str, i32)], bools: &[(&str, bool)]) -> Fmu {
    let mut all = vec![
        ("mount_position_1", 0.2),
        ("mount_position_2", -0.1),
        ("mount_position_3", 0.05),
        ("mount_yaw", 0.3),
        ("mount_pitch", -0.4),
        ("mount_roll", 0.7),
        ("rayleigh_alpha", 0.1),
        ("rayleigh_beta", 1e-4),
    ];
    all.extend_from_slice(reals);
    let f = Fmu::initialized(&all, ints, bools);
    let h = 0.01;
    for k in 0..30 {
        let t = k as f64 * h;
        let u: [f64; 9] = std::array::from_fn(|i| {
            let phase = 0.7 * i as f64;
            (1.0 + 0.2 * i as f64) * (3.0 * t + phase).sin()
        });
        set_inputs(&f, &u);
        assert_eq!(f.step(t, h), OK, "{:?}", f.messages());
    }
    set_inputs(&f, &OPERATING_POINT);
    f
}

/// The full Jacobian of the outputs (rows) by the inputs (columns) from the FMU.
fn jacobian(f: &Fmu, outs: &[&str]) -> Vec<Vec<f64>> {
    let mut columns = Vec::new();
    for input in INPUTS {
        let (status, col) = directional(f, outs, &[input], &[1.0]);
        assert_eq!(status, OK, "{:?}", f.messages());
        columns.push(col);
    }
    (0..outs.len())
        .map(|r| columns.iter().map(|c| c[r]).collect())
        .collect()
}

/// Central differences of fmi2SetReal/fmi2GetReal, each probe from the FMU state `s`.
fn central_differences(f: &Fmu, outs: &[&str]) -> Vec<Vec<f64>> {
    let s = f.get_state();
    let mut columns = Vec::new();
    for (k, input) in INPUTS.iter().enumerate() {
        let step = 1e-3 * OPERATING_POINT[k].abs().max(1.0);
        let probe = |sign: f64| {
            assert_eq!(f.set_state(s), OK);
            assert_eq!(f.set_real(input, OPERATING_POINT[k] + sign * step), OK);
            let y = f.get_reals(outs);
            assert_eq!(f.set_state(s), OK);
            y
        };
        let (plus, minus) = (probe(1.0), probe(-1.0));
        columns.push(
            plus.iter()
                .zip(&minus)
                .map(|(p, m)| (p - m) / (2.0 * step))
                .collect::<Vec<f64>>(),
        );
    }
    let mut s = s;
    assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut s) }, OK);
    (0..outs.len())
        .map(|r| columns.iter().map(|c| c[r]).collect())
        .collect()
}

/// max over entries of |exact − fd| / (largest |fd| of the row), and the rows that must be
/// zero checked exactly.
fn compare(label: &str, outs: &[&str], exact: &[Vec<f64>], fd: &[Vec<f64>]) -> f64 {
    let mut worst: f64 = 0.0;
    for (r, name) in outs.iter().enumerate() {
        let scale = fd[r].iter().fold(0.0f64, |m, v| m.max(v.abs()));
        if scale == 0.0 {
            assert!(
                exact[r].iter().all(|&v| v == 0.0),
                "{label}: {name} does not depend on the inputs, derivative {:?}",
                exact[r]
            );
            continue;
        }
        for k in 0..9 {
            let e = (exact[r][k] - fd[r][k]).abs() / scale;
            assert!(
                e < 1e-7,
                "{label}: d{name}/d{} = {} vs central difference {} ({e:.1e} of the row)",
                INPUTS[k],
                exact[r][k],
                fd[r][k]
            );
            worst = worst.max(e);
        }
    }
    println!(
        "{label}: directional derivatives vs central differences: {worst:.2e} of each row's largest entry"
    );
    worst
}

fn check_against_central_differences(
    label: &str,
    reals: &[(&str, f64)],
    ints: &[(&str, i32)],
    bools: &[(&str, bool)],
) {
    let f = general_state(reals, ints, bools);
    let outs = outputs();
    let exact = jacobian(&f, &outs);
    let fd = central_differences(&f, &outs);
    compare(label, &outs, &exact, &fd);
    // The loads do depend on every input at this state (no column vanishes by accident).
    let m1 = outs.iter().position(|n| *n == "root_moment_1").unwrap();
    assert!(exact[m1].iter().all(|v| v.abs() > 1e-9), "{:?}", exact[m1]);
}

#[test]
fn derivatives_of_the_present_model_equal_central_differences() {
    check_against_central_differences("FE present", &[], &[], &[]);
}

#[test]
fn derivatives_of_the_traditional_model_equal_central_differences() {
    check_against_central_differences("FE traditional", &[], &[], &[("dynamic_stiffening", false)]);
}

#[test]
fn derivatives_of_the_reduced_and_assumed_modes_models_equal_central_differences() {
    check_against_central_differences("fe_modes", &[], &[("discretization", 3)], &[]);
    check_against_central_differences("assumed modes", &[], &[("discretization", 2)], &[]);
}

#[test]
fn derivatives_with_modal_damping_equal_central_differences() {
    // The modal damping on top of the Rayleigh damping: the full FE model's low-rank part and
    // the modal variants' dense one (constant matrices: the acceleration's tangent has no
    // damping term of its own, but q̈ and its jump are those of the damped equation).
    let damping = [
        ("damping_ratio", 0.02),
        ("damping_ratio_1", 0.05),
        ("damping_ratio_3", 0.01),
    ];
    check_against_central_differences("FE damped", &damping, &[], &[]);
    check_against_central_differences("fe_modes damped", &damping, &[("discretization", 3)], &[]);
}

#[test]
fn any_subset_in_any_order_is_the_jacobian_times_the_seed() {
    let f = general_state(&[], &[], &[]);
    let outs = outputs();
    let full = jacobian(&f, &outs);
    let unknowns = [
        "root_moment_2",
        "tip_u3",
        "root_force_3",
        "root_moment_elastic_1",
    ];
    let knowns = ["accel_2", "omega_3", "domega_1", "omega_3"];
    let seed = [0.5, -2.0, 1.5, 0.25]; // omega_3 twice: the seeds add
    let (status, got) = directional(&f, &unknowns, &knowns, &seed);
    assert_eq!(status, OK);
    for (r, name) in unknowns.iter().enumerate() {
        let row = &full[outs.iter().position(|n| n == name).unwrap()];
        let col = |n: &str| INPUTS.iter().position(|i| *i == n).unwrap();
        let want: f64 = knowns.iter().zip(&seed).map(|(k, s)| row[col(k)] * s).sum();
        assert!(
            (got[r] - want).abs() <= 1e-12 * want.abs().max(1e-12),
            "{name}: {} vs {want}",
            got[r]
        );
    }
    // (NULL, 0) arrays: nothing asked, nothing written.
    let status =
        unsafe { fmi2GetDirectionalDerivative(f.c, null(), 0, null(), 0, null(), null_mut()) };
    assert_eq!(status, OK);
    // No known: the derivative along the zero direction.
    let (status, got) = directional(&f, &["root_force_1"], &[], &[]);
    assert_eq!((status, got), (OK, vec![0.0]));
}

#[test]
fn derivatives_are_available_in_initialization_mode_and_refused_before() {
    let f = Fmu::new(false);
    assert_eq!(f.setup(0.0, None), OK);
    let (status, _) = directional(&f, &["root_moment_2"], &["domega_2"], &[1.0]);
    assert_eq!(status, ERROR);
    assert!(
        f.last_message()
            .contains("fmi2GetDirectionalDerivative: illegal call sequence"),
        "{}",
        f.last_message()
    );
    let f = Fmu::new(false);
    assert_eq!(f.setup(0.0, None), OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
    // At rest, undeformed: the moment about a2 of a rigid-plate change of dω2 is −J22 dω2
    // minus what the elastic plate takes up at once (the consistent acceleration): a small G.
    let (status, g) = directional(&f, &["root_moment_2"], &["domega_2"], &[1.0]);
    assert_eq!(status, OK, "{:?}", f.messages());
    let j22 = 7.5 * 0.5 / 3.0; // ρ W L³ / 3
    assert!(g[0].abs() < 1e-3 * j22, "{g:?}");
    // In initialization mode the plate restarts at rest from every new input, so the central
    // differences need no state restore.
    let outs = outputs();
    let exact = jacobian(&f, &outs);
    let mut fd = vec![vec![0.0; 9]; outs.len()];
    for (k, input) in INPUTS.iter().enumerate() {
        let probe = |value: f64| {
            assert_eq!(f.set_real(input, value), OK);
            let y = f.get_reals(&outs);
            assert_eq!(f.set_real(input, 0.0), OK);
            y
        };
        let (plus, minus) = (probe(1e-3), probe(-1e-3));
        for r in 0..outs.len() {
            fd[r][k] = (plus[r] - minus[r]) / 2e-3;
        }
    }
    compare("initialization mode", &outs, &exact, &fd);
}

#[test]
fn non_input_knowns_and_non_output_unknowns_are_refused() {
    let f = Fmu::initialized(&[], &[], &[]);
    for (unknowns, knowns, what) in [
        (["root_force_1"], ["tip_u3"], "known tip_u3 is not an input"),
        (["root_force_1"], ["length"], "known length is not an input"),
        (["omega_1"], ["omega_2"], "unknown omega_1 is not an output"),
        (["length"], ["omega_2"], "unknown length is not an output"),
    ] {
        let (status, _) = directional(&f, &unknowns, &knowns, &[1.0]);
        assert_eq!(status, ERROR);
        let msg = f.last_message();
        assert!(
            msg.contains("fmi2GetDirectionalDerivative") && msg.contains(what),
            "{msg}"
        );
        assert_eq!(f.reset(), OK);
        assert_eq!(f.init(&[], &[], &[]), OK);
    }
    // A NULL array with n > 0 is refused, not read.
    let out = [0.0f64; 1];
    let status = unsafe {
        fmi2GetDirectionalDerivative(
            f.c,
            &vr("root_force_1"),
            1,
            null(),
            1,
            out.as_ptr(),
            null_mut(),
        )
    };
    assert_eq!(status, ERROR);
    assert!(f.last_message().contains("NULL"), "{}", f.last_message());
    // A non-finite seed.
    assert_eq!(f.reset(), OK);
    assert_eq!(f.init(&[], &[], &[]), OK);
    let (status, _) = directional(&f, &["root_force_1"], &["omega_1"], &[f64::NAN]);
    assert_eq!(status, ERROR);
}

#[test]
fn derivatives_with_a_tip_body_equal_central_differences() {
    // Its rotary inertia adds hub-motion terms to c, k, f and the root moment (each with its
    // own tangent); an off-centre body inside an element, every variant.
    let body = [
        ("tip_mass", 0.1),
        ("tip_inertia_1", 0.003),
        ("tip_inertia_2", 0.006),
        ("tip_inertia_3", 0.008),
        ("tip_x", 0.83),
        ("tip_y", -0.11),
    ];
    check_against_central_differences("FE with a tip body", &body, &[], &[]);
    check_against_central_differences(
        "fe_modes with a tip body",
        &body,
        &[("discretization", 3)],
        &[],
    );
    check_against_central_differences(
        "assumed modes with a tip body",
        &body,
        &[("discretization", 2)],
        &[],
    );
}
