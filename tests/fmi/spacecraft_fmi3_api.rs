//! FlexSpacecraft through the FMI 3.0 C API: the token picks the model, parameter errors name
//! the variable, FMU states restore into a fresh instance bit for bit, reset, interleaved
//! instances, the variable dependencies are the feedthrough, the directional and adjoint
//! derivatives are central differences and each other's transpose, and the FMI 3 run is the
//! FMI 2 run bit for bit.

use crate::capi;
use crate::capi3;

use capi3::{DISCARD, ERROR, Fmu3, OK, WARNING};
use flexplate::fmi3::ffi::*;
use flexplate::slave::flexplate::IDENTITY as PLATE;
use flexplate::slave::flexspacecraft::IDENTITY as SPACECRAFT;

const INSTANTIATION_TOKEN: &str = PLATE.instantiation_token;
const SPACECRAFT_INSTANTIATION_TOKEN: &str = SPACECRAFT.instantiation_token;

const OUTPUTS: &[&str] = &[
    "omega_2",
    "omega_3",
    "domega_3",
    "accel_1",
    "attitude_q0",
    "attitude_q3",
    "position_1",
    "tip_u3_1",
    "plates_moment_3",
    "angular_momentum_3",
    "total_energy",
];

/// Through initialization with two 4x2 plates and the Float64 parameters `reals`; the status
/// of fmi3ExitInitializationMode.
fn init(f: &Fmu3, reals: &[(&str, f64)]) -> i32 {
    let vrs = [f.vr("n_elements_length"), f.vr("n_elements_width")];
    assert_eq!(
        unsafe { fmi3EnterInitializationMode(f.c, 0, 0.0, 0.0, 0, 0.0) },
        OK
    );
    assert_eq!(
        unsafe { fmi3SetInt32(f.c, vrs.as_ptr(), 2, [4, 2].as_ptr(), 2) },
        OK
    );
    for &(n, v) in reals {
        assert_eq!(f.set_float64(n, v), OK, "{n}");
    }
    unsafe { fmi3ExitInitializationMode(f.c) }
}

fn spacecraft(reals: &[(&str, f64)]) -> Fmu3 {
    let f = Fmu3::spacecraft();
    assert_eq!(init(&f, reals), OK, "{:?}", f.messages());
    f
}

fn run(f: &Fmu3, t0: f64, steps: usize, torque: f64) -> Vec<Vec<u64>> {
    let vrs: Vec<u32> = OUTPUTS.iter().map(|n| f.vr(n)).collect();
    assert_eq!(f.set_float64("torque_2", torque), OK);
    assert_eq!(f.set_float64("torque_3", 1.0), OK);
    (0..steps)
        .map(|k| {
            assert_eq!(
                f.step(t0 + 0.01 * k as f64, 0.01).0,
                OK,
                "{:?}",
                f.messages()
            );
            f.get_float64s(&vrs).iter().map(|x| x.to_bits()).collect()
        })
        .collect()
}

#[test]
fn the_token_picks_the_model_and_a_wrong_one_names_both() {
    let (c, log) = Fmu3::instantiate("x", "{nope}", false);
    assert!(c.is_null());
    let msg = &log.lock().unwrap()[0].2;
    assert!(
        msg.contains(INSTANTIATION_TOKEN) && msg.contains(SPACECRAFT_INSTANTIATION_TOKEN),
        "{msg}"
    );
    let (c, log) = Fmu3::instantiate("x", SPACECRAFT_INSTANTIATION_TOKEN, true);
    assert!(c.is_null());
    assert!(
        log.lock().unwrap()[0]
            .2
            .contains("FlexSpacecraft has no Event Mode"),
        "{:?}",
        log.lock().unwrap()
    );
}

#[test]
fn bad_parameters_are_refused_naming_the_variable() {
    for (name, value, named) in [
        ("hub_inertia_12", 6.0, "hub_inertia_22"),
        ("hub_mass", -1.0, "hub_mass"),
        ("length", 0.0, "length"),
    ] {
        let f = Fmu3::spacecraft();
        assert_eq!(init(&f, &[(name, value)]), ERROR, "{name}");
        let msg = f.last_message();
        assert!(
            msg.starts_with("fmi3ExitInitializationMode: ") && msg.contains(named),
            "{msg}"
        );
        // Terminated after the error; fmi3Reset leaves it.
        assert_eq!(unsafe { fmi3Reset(f.c) }, OK);
        assert_eq!(init(&f, &[]), OK, "{:?}", f.messages());
    }
    let f = Fmu3::spacecraft();
    assert_eq!(
        unsafe { fmi3EnterInitializationMode(f.c, 0, 0.0, 0.0, 0, 0.0) },
        OK
    );
    assert_eq!(
        unsafe { fmi3SetInt32(f.c, &f.vr("n_plates"), 1, &7, 1) },
        OK
    );
    assert_eq!(unsafe { fmi3ExitInitializationMode(f.c) }, ERROR);
    assert!(
        f.last_message().contains("n_plates"),
        "{}",
        f.last_message()
    );
}

#[test]
fn states_restore_into_a_fresh_instance_reset_and_interleaving_replay_bit_for_bit() {
    let a = spacecraft(&[("omega_start_3", 0.3)]);
    run(&a, 0.0, 4, 2.0);
    let s = a.get_state();
    let bytes = a.serialize(s);
    let first = run(&a, 0.04, 6, -1.0);
    assert_eq!(unsafe { fmi3SetFMUState(a.c, s) }, OK);
    assert_eq!(run(&a, 0.04, 6, -1.0), first);
    let b = Fmu3::spacecraft();
    let (status, t) = b.deserialize(&bytes);
    assert_eq!(status, OK);
    assert_eq!(unsafe { fmi3SetFMUState(b.c, t) }, OK);
    // Interleaved with a FlexPlate instance stepping in between.
    let p = Fmu3::new();
    assert_eq!(p.init(&[("omega_2", 1.0)]), OK);
    let vrs: Vec<u32> = OUTPUTS.iter().map(|n| b.vr(n)).collect();
    assert_eq!(b.set_float64("torque_2", -1.0), OK);
    assert_eq!(b.set_float64("torque_3", 1.0), OK);
    for (k, want) in first.iter().enumerate() {
        assert_eq!(p.step(0.01 * k as f64, 0.01).0, OK);
        assert_eq!(b.step(0.04 + 0.01 * k as f64, 0.01).0, OK);
        let got: Vec<u64> = b.get_float64s(&vrs).iter().map(|x| x.to_bits()).collect();
        assert_eq!(&got, want);
    }
    // A FlexPlate state is refused.
    let ps = p.get_state();
    let (status, _) = b.deserialize(&p.serialize(ps));
    assert_eq!(status, ERROR);
    // Reset replays a fresh instance.
    let c = spacecraft(&[]);
    let fresh = run(&c, 0.0, 5, 3.0);
    assert_eq!(unsafe { fmi3Reset(c.c) }, OK);
    assert_eq!(init(&c, &[]), OK);
    assert_eq!(run(&c, 0.0, 5, 3.0), fresh);
}

#[test]
fn a_state_with_a_bad_plate_and_a_valid_checksum_is_refused_and_the_instance_stays_usable() {
    let a = spacecraft(&[("omega_start_3", 0.3)]);
    run(&a, 0.0, 4, 2.0);
    let bytes = a.serialize(a.get_state());
    let expected = run(&a, 0.04, 4, -1.0);
    // The instance that saved it (the same parameters) and a fresh one (which rebuilds).
    let b = Fmu3::spacecraft();
    for (what, bad) in capi::bad_spacecraft_states(&bytes) {
        for f in [&a, &b] {
            let (status, s) = f.deserialize(&bad);
            let status = if status == OK {
                unsafe { fmi3SetFMUState(f.c, s) }
            } else {
                status
            };
            assert_eq!(status, ERROR, "{what}: {:?}", f.messages());
            let msg = f.last_message();
            assert!(
                (msg.starts_with("fmi3SetFMUState: ")
                    || msg.starts_with("fmi3DeserializeFMUState: "))
                    && msg.contains("unusable FMU state"),
                "{what}: {msg}"
            );
            // Usable: the good state restores and replays bit for bit.
            let (status, good) = f.deserialize(&bytes);
            assert_eq!(status, OK, "{what}: {:?}", f.messages());
            assert_eq!(unsafe { fmi3SetFMUState(f.c, good) }, OK, "{what}");
            assert_eq!(run(f, 0.04, 4, -1.0), expected, "{what}");
        }
    }
}

#[test]
fn fmi3_runs_the_fmi2_run_bit_for_bit() {
    let f3 = spacecraft(&[("hub_inertia_23", 0.1)]);
    let got = run(&f3, 0.0, 5, 2.5);
    let f2 = capi::Fmu::spacecraft(false);
    let ints = [("n_elements_length", 4), ("n_elements_width", 2)];
    assert_eq!(f2.init(&[("hub_inertia_23", 0.1)], &ints, &[]), OK);
    assert_eq!(f2.set_real("torque_2", 2.5), OK);
    assert_eq!(f2.set_real("torque_3", 1.0), OK);
    for (k, want) in got.iter().enumerate() {
        assert_eq!(f2.step(0.01 * k as f64, 0.01), OK);
        let v: Vec<u64> = f2.get_reals(OUTPUTS).iter().map(|x| x.to_bits()).collect();
        assert_eq!(&v, want);
    }
}

#[test]
fn dependencies_are_the_feedthrough_and_the_adjoint_is_the_transposed_derivative() {
    let f = spacecraft(&[("omega_start_1", 0.4), ("omega_start_3", 1.1)]);
    let n_deps = |name: &str| {
        let mut n = usize::MAX;
        assert_eq!(
            unsafe { fmi3GetNumberOfVariableDependencies(f.c, f.vr(name), &mut n) },
            OK
        );
        n
    };
    for name in ["domega_1", "accel_3", "plates_force_2", "plates_moment_3"] {
        assert_eq!(n_deps(name), 9, "{name}");
    }
    for name in ["angular_momentum_1", "angular_momentum_3"] {
        assert_eq!(n_deps(name), 3, "{name}: the wheels' momentum");
    }
    for name in [
        "omega_1",
        "attitude_q0",
        "position_2",
        "tip_u3_1",
        "linear_momentum_1",
        "total_energy",
    ] {
        assert_eq!(n_deps(name), 0, "{name}");
    }
    // Some steps under a torque and the wheels' momentum, then every output's derivative
    // along every input (fmi3GetDirectionalDerivative, one input at a time) and along every
    // output's seed (fmi3GetAdjointDerivative): the adjoint's matrix is the transpose, and
    // both equal central differences of fmi3SetFloat64/fmi3GetFloat64 (the outputs are
    // affine in the inputs at a state).
    for (name, v) in [
        ("torque_2", 0.7),
        ("wheel_momentum_3", 2.0),
        ("force_1", -1.0),
    ] {
        assert_eq!(f.set_float64(name, v), OK);
    }
    for k in 0..10 {
        assert_eq!(f.step(0.01 * k as f64, 0.01).0, OK, "{:?}", f.messages());
    }
    let table = &flexplate::variables::flexspacecraft::MODEL;
    let rows = |c: flexplate::variables::Causality| -> Vec<u32> {
        (0..table.variables.len() as u32)
            .filter(|&r| table.variables[r as usize].causality == c)
            .collect()
    };
    let (inputs, outputs) = (
        rows(flexplate::variables::Causality::Input),
        rows(flexplate::variables::Causality::Output),
    );
    let mut forward = vec![vec![f64::NAN; outputs.len()]; inputs.len()];
    for (k, column) in forward.iter_mut().enumerate() {
        let status = unsafe {
            fmi3GetDirectionalDerivative(
                f.c,
                outputs.as_ptr(),
                outputs.len(),
                &inputs[k],
                1,
                &1.0,
                1,
                column.as_mut_ptr(),
                outputs.len(),
            )
        };
        assert_eq!(status, OK, "{:?}", f.messages());
    }
    for (o, &out) in outputs.iter().enumerate() {
        let mut row = vec![f64::NAN; inputs.len()];
        let status = unsafe {
            fmi3GetAdjointDerivative(
                f.c,
                &out,
                1,
                inputs.as_ptr(),
                inputs.len(),
                &1.0,
                1,
                row.as_mut_ptr(),
                inputs.len(),
            )
        };
        assert_eq!(status, OK, "{:?}", f.messages());
        for (k, value) in row.iter().enumerate() {
            assert_eq!(value.to_bits(), forward[k][o].to_bits());
        }
    }
    let u0 = f.get_float64s(&inputs);
    let state = f.get_state();
    let mut worst = 0.0f64;
    for (k, &input) in inputs.iter().enumerate() {
        let step = 0.1 * u0[k].abs().max(1.0);
        let mut ys = Vec::new();
        for sign in [1.0, -1.0] {
            assert_eq!(unsafe { fmi3SetFMUState(f.c, state) }, OK);
            let value = u0[k] + sign * step;
            assert_eq!(unsafe { fmi3SetFloat64(f.c, &input, 1, &value, 1) }, OK);
            ys.push(f.get_float64s(&outputs));
        }
        for o in 0..outputs.len() {
            let fd = (ys[0][o] - ys[1][o]) / (2.0 * step);
            let scale = forward.iter().map(|c| c[o].abs()).fold(0.0f64, f64::max);
            if scale == 0.0 {
                assert_eq!(fd, 0.0);
                continue;
            }
            worst = worst.max((forward[k][o] - fd).abs() / scale);
        }
    }
    // Measured 6.8e-12 (the derivative's exact jump Jacobian, kept in the state, solves each
    // probe's jump to round-off); the acceptance 1e-8.
    println!("FMI 3 directional derivatives against central differences: {worst:.1e}");
    assert!(worst < 1e-10, "{worst:e}");
    let _ = (DISCARD, WARNING);
}
