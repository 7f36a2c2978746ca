//! The FMU's C API called in-process, the way an importer calls the shared library.

use crate::capi;
use capi::*;

use flexplate::fmi2::ffi::*;
use flexplate::fmi2::{
    FMI2_CO_SIMULATION, FMI2_LAST_SUCCESSFUL_TIME, FMI2_MODEL_EXCHANGE, FMI2_TERMINATED,
};
use std::ffi::{CStr, CString, c_char, c_int};
use std::ptr::{null, null_mut};

const OUTPUTS: [&str; 4] = ["tip_u3", "root_force_1", "root_moment_2", "strain_energy"];

/// The paper's spin-up about a2: (ω2, dω2/dt) at t.
fn spin_up(t: f64, omega: f64, period: f64) -> (f64, f64) {
    use std::f64::consts::TAU;
    if t >= period {
        return (omega, 0.0);
    }
    let w = omega / period * (t - period / TAU * (TAU * t / period).sin());
    let dw = omega / period * (1.0 - (TAU * t / period).cos());
    (w, dw)
}

/// Steps from `t0` with `h` for `n` steps under the paper's spin-up; the outputs after each.
fn run_spin_up(f: &Fmu, t0: f64, h: f64, n: usize, omega: f64) -> Vec<Vec<f64>> {
    let mut out = Vec::new();
    for k in 0..n {
        let t = t0 + k as f64 * h;
        let (w, dw) = spin_up(t, omega, 5.0);
        assert_eq!(f.set_real("omega_2", w), OK);
        assert_eq!(f.set_real("domega_2", dw), OK);
        let status = f.step(t, h);
        assert!(
            status == OK || status == WARNING,
            "{status}: {:?}",
            f.messages()
        );
        out.push(f.get_reals(&OUTPUTS));
    }
    out
}

fn bits(v: &[Vec<f64>]) -> Vec<Vec<u64>> {
    v.iter()
        .map(|r| r.iter().map(|x| x.to_bits()).collect())
        .collect()
}

#[test]
fn platform_and_version() {
    let s = |p: *const c_char| unsafe { CStr::from_ptr(p) }.to_str().unwrap().to_string();
    assert_eq!(s(fmi2GetTypesPlatform()), "default");
    assert_eq!(s(fmi2GetVersion()), "2.0");
}

#[test]
fn happy_path_paper_spin_up() {
    let f = Fmu::new(false);
    assert_eq!(f.setup(0.0, Some(0.5)), OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
    // Outputs are available in initialization mode and right after it.
    assert_eq!(f.get_real("tip_u3"), 0.0);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, OK);
    assert_eq!(f.get_reals(&OUTPUTS), vec![0.0; OUTPUTS.len()]);
    let h = 0.01;
    let out = run_spin_up(&f, 0.0, h, 50, 10.0);
    let last = out.last().unwrap();
    assert!(last.iter().all(|v| v.is_finite()));
    // With ω2 > 0 the tip lags behind: u3 > 0; the hub is driven with dω2/dt > 0, so the
    // plate's moment on the hub about a2 is negative.
    assert!(last[0] > 0.0, "tip_u3 = {}", last[0]);
    assert!(last[2] < 0.0, "root_moment_2 = {}", last[2]);
    // Rigid part: M2 = -ρ W L³/3 dω2/dt (R = 0) to within the elastic contribution.
    let (_, dw) = spin_up(0.5, 10.0, 5.0);
    let rigid = -7.5 * 0.5 / 3.0 * dw;
    assert!(
        (f.get_real("root_moment_2") - rigid).abs() < 0.2 * rigid.abs(),
        "{} vs {rigid}",
        f.get_real("root_moment_2")
    );
    let mut t = 0.0;
    assert_eq!(
        unsafe { fmi2GetRealStatus(f.c, 2, &mut t) },
        OK,
        "fmi2LastSuccessfulTime"
    );
    assert!((t - 0.5).abs() < 1e-12);
    // The stop time is defined: a step past it is an error (the master's; left by setting
    // the state saved at the stop time).
    let at_stop = f.get_state();
    assert_eq!(f.step(0.5, h), ERROR);
    assert!(
        f.last_message().contains("stopTime"),
        "{}",
        f.last_message()
    );
    f.assert_in_error_state();
    assert_eq!(f.set_state(at_stop), OK);
    assert_eq!(unsafe { fmi2Terminate(f.c) }, OK);
    assert!(f.get_real("tip_u3").is_finite());
    assert_eq!(f.step(0.5, h), ERROR);
    assert!(f.last_message().contains("illegal call sequence"));
}

#[test]
fn variable_step_sizes_and_communication_point_tolerance() {
    let f = Fmu::initialized(&[], &[], &[]);
    let mut t = 0.0;
    for h in [1e-4, 0.003, 0.02, 0.1, 0.0071] {
        assert_eq!(f.step(t, h), OK);
        t += h;
    }
    // The master's time may differ from the FMU's by round-off (relative tolerance) ...
    assert_eq!(f.step(t * (1.0 + 1e-13), 0.01), OK);
    t += 0.01;
    // ... but not by a real gap; nor may a step be empty, negative or NaN. Each is an error
    // (and the error state, left by setting the state saved at t).
    let at_t = f.get_state();
    for (t_bad, h, what) in [
        (t + 0.5, 0.01, "currentCommunicationPoint"),
        (t, 0.0, "communicationStepSize = 0"),
        (t, -0.1, "communicationStepSize = -0.1"),
        (t, f64::NAN, "communicationStepSize = NaN"),
    ] {
        assert_eq!(f.step(t_bad, h), ERROR, "{what}");
        assert!(f.last_message().contains(what), "{}", f.last_message());
        f.assert_in_error_state();
        assert_eq!(f.set_state(at_t), OK);
    }
    assert_eq!(f.step(t, 0.01), OK);
}

/// Asserts that `status` is the fmi2Error of `call` (its message says `what`), that the
/// instance is in the error state, and leaves that state by fmi2Reset.
fn refused_then_reset(f: &Fmu, status: c_int, call: &str, what: &str) {
    assert_eq!(status, ERROR, "{call}");
    let msg = f.last_message();
    assert!(
        msg.starts_with(&format!("{call}: ")) && msg.contains(what),
        "{msg}"
    );
    f.assert_in_error_state();
    assert_eq!(f.reset(), OK);
}

#[test]
fn illegal_calls_are_refused_and_enter_the_error_state() {
    const ILLEGAL: &str = "illegal call sequence";
    let f = Fmu::new(false);
    let mut v = 0.0;
    // Instantiated.
    refused_then_reset(&f, f.step(0.0, 0.01), "fmi2DoStep", ILLEGAL);
    let status = unsafe { fmi2ExitInitializationMode(f.c) };
    refused_then_reset(&f, status, "fmi2ExitInitializationMode", ILLEGAL);
    let status = unsafe { fmi2GetReal(f.c, &vr("tip_u3"), 1, &mut v) };
    refused_then_reset(&f, status, "fmi2GetReal", ILLEGAL);
    let status = unsafe { fmi2Terminate(f.c) };
    refused_then_reset(&f, status, "fmi2Terminate", ILLEGAL);
    let status = unsafe { fmi2CancelStep(f.c) };
    refused_then_reset(&f, status, "fmi2CancelStep", ILLEGAL);
    // InitializationMode.
    let enter = || unsafe { fmi2EnterInitializationMode(f.c) };
    assert_eq!(enter(), OK);
    refused_then_reset(&f, f.setup(0.0, None), "fmi2SetupExperiment", ILLEGAL);
    assert_eq!(enter(), OK);
    refused_then_reset(&f, enter(), "fmi2EnterInitializationMode", ILLEGAL);
    // StepComplete.
    assert_eq!(f.init(&[], &[], &[]), OK);
    let status = unsafe { fmi2ExitInitializationMode(f.c) };
    refused_then_reset(&f, status, "fmi2ExitInitializationMode", ILLEGAL);
    // Terminated.
    assert_eq!(f.init(&[], &[], &[]), OK);
    assert_eq!(unsafe { fmi2Terminate(f.c) }, OK);
    refused_then_reset(&f, f.step(0.0, 0.01), "fmi2DoStep", ILLEGAL);
    // Unsupported functions are errors too; Model Exchange is refused with a message.
    assert_eq!(f.init(&[], &[], &[]), OK);
    let status = unsafe { fmi2SetTime(f.c, 0.0) };
    refused_then_reset(&f, status, "fmi2SetTime", "Model Exchange");
    assert_eq!(f.init(&[], &[], &[]), OK);
    let mut info = fmi2EventInfo {
        newDiscreteStatesNeeded: 0,
        terminateSimulation: 0,
        nominalsOfContinuousStatesChanged: 0,
        valuesOfContinuousStatesChanged: 0,
        nextEventTimeDefined: 0,
        nextEventTime: 0.0,
    };
    let status = unsafe { fmi2NewDiscreteStates(f.c, &mut info) };
    refused_then_reset(&f, status, "fmi2NewDiscreteStates", "Model Exchange");
    assert_eq!(f.init(&[], &[], &[]), OK);
    let status = unsafe { fmi2GetRealOutputDerivatives(f.c, null(), 0, null(), null_mut()) };
    refused_then_reset(&f, status, "fmi2GetRealOutputDerivatives", "not provided");
    // A status that cannot be given is fmi2Discard, which does not end the instance.
    assert_eq!(f.init(&[], &[], &[]), OK);
    let mut status = 0;
    assert_eq!(unsafe { fmi2GetStatus(f.c, 0, &mut status) }, DISCARD);
    assert_eq!(f.step(0.0, 0.01), OK);
    // Logging off: only the errors were logged (the fmi2Discard is a debug message).
    assert!(
        f.messages().iter().all(|m| m.0 == ERROR),
        "{:?}",
        f.messages()
    );
}

#[test]
fn null_arguments_are_refused_and_null_zero_arrays_accepted() {
    // NULL component.
    unsafe {
        assert_eq!(fmi2SetupExperiment(null_mut(), 0, 0.0, 0.0, 0, 0.0), ERROR);
        assert_eq!(fmi2EnterInitializationMode(null_mut()), ERROR);
        assert_eq!(fmi2DoStep(null_mut(), 0.0, 0.1, 0), ERROR);
        assert_eq!(fmi2GetReal(null_mut(), null(), 0, null_mut()), ERROR);
        assert_eq!(fmi2Reset(null_mut()), ERROR);
        assert_eq!(fmi2SetTime(null_mut(), 0.0), ERROR);
        fmi2FreeInstance(null_mut());
        // NULL callbacks or instance name: no instance.
        let guid = CString::new(GUID).unwrap();
        let name = CString::new("x").unwrap();
        assert!(fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), null(), null(), 0, 0).is_null());
        let callbacks = fmi2CallbackFunctions {
            logger: None,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: null_mut(),
        };
        assert!(fmi2Instantiate(null(), 1, guid.as_ptr(), null(), &callbacks, 0, 0).is_null());
        assert!(fmi2Instantiate(name.as_ptr(), 1, null(), null(), &callbacks, 0, 0).is_null());
        // A NULL logger is allowed: messages are dropped.
        let c = fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), null(), &callbacks, 0, 1);
        assert!(!c.is_null());
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, 0), ERROR);
        fmi2FreeInstance(c);
    }
    let f = Fmu::initialized(&[], &[], &[]);
    let mut v = 0.0;
    let r = vr("tip_u3");
    let ok = f.get_state();
    // Each refusal is an fmi2Error naming the argument; the state `ok` leaves the error state.
    let refused = |status: c_int, what: &str| {
        assert_eq!(status, ERROR, "{what}");
        assert!(
            f.last_message().contains(what),
            "{what}: {}",
            f.last_message()
        );
        assert_eq!(f.set_state(ok), OK);
    };
    unsafe {
        assert_eq!(fmi2GetReal(f.c, null(), 0, null_mut()), OK);
        assert_eq!(fmi2SetReal(f.c, null(), 0, null()), OK);
        assert_eq!(fmi2GetInteger(f.c, null(), 0, null_mut()), OK);
        assert_eq!(fmi2GetBoolean(f.c, null(), 0, null_mut()), OK);
        assert_eq!(fmi2GetString(f.c, null(), 0, null_mut()), OK);
        assert_eq!(
            fmi2SetRealInputDerivatives(f.c, null(), 0, null(), null()),
            OK
        );
        assert_eq!(fmi2SetDebugLogging(f.c, 1, 0, null()), OK);
        refused(fmi2GetReal(f.c, null(), 1, &mut v), "vr[] is NULL");
        refused(fmi2GetReal(f.c, &r, 1, null_mut()), "value[] is NULL");
        refused(
            fmi2SetReal(f.c, &vr("omega_1"), 1, null()),
            "value[] is NULL",
        );
        refused(
            fmi2SetDebugLogging(f.c, 1, 1, null()),
            "categories[] is NULL",
        );
        refused(fmi2GetFMUstate(f.c, null_mut()), "FMUstate is NULL");
        refused(
            fmi2SerializedFMUstateSize(f.c, ok, null_mut()),
            "size is NULL",
        );
        refused(fmi2GetRealStatus(f.c, 2, null_mut()), "value is NULL");
        let mut s: fmi2FMUstate = null_mut();
        refused(
            fmi2DeSerializeFMUstate(f.c, null(), 10, &mut s),
            "serializedState[] is NULL",
        );
        refused(
            fmi2SetFMUstate(f.c, null_mut()),
            "FMUstate 0x0 does not belong",
        );
        // Freeing a NULL state, or through a NULL pointer, is a no-op.
        assert_eq!(fmi2FreeFMUstate(f.c, &mut s), OK);
        assert_eq!(fmi2FreeFMUstate(f.c, null_mut()), OK);
        // Unknown value references and wrong types.
        let bad = 10_000u32;
        refused(
            fmi2GetReal(f.c, &bad, 1, &mut v),
            "unknown value reference 10000",
        );
        let mut i = 0;
        refused(
            fmi2GetInteger(f.c, &r, 1, &mut i),
            "tip_u3 is Real, it cannot be accessed as Integer",
        );
        let mut s: fmi2String = null();
        refused(
            fmi2GetString(f.c, &r, 1, &mut s),
            "tip_u3 is Real, it cannot be accessed as String",
        );
    }
    // A '%' in a message is printed, not interpreted (the logger asserts the "%s" format);
    // a '#' is written '##' (FMI 2.0 §2.1.5: '#' starts a value-reference escape like #r12#).
    let cat = CString::new("100%s%n #r12#").unwrap();
    let status = unsafe { fmi2SetDebugLogging(f.c, 1, 1, &cat.as_ptr()) };
    refused(status, "\"100%s%n ##r12##\"");
}

#[test]
fn a_panic_in_instantiate_is_logged_before_null_is_returned() {
    let log: Log = Default::default();
    let functions = callbacks(&log);
    let name = CString::new(NAME).unwrap();
    // SAFETY: valid name and callbacks; `make` panics before making anything.
    let c = unsafe { instantiate_guarded(name.as_ptr(), &functions, || panic!("boom #1")) };
    assert!(c.is_null());
    let log = log.lock().unwrap();
    assert_eq!(log.len(), 1, "{log:?}");
    assert_eq!(log[0].0, FATAL);
    assert_eq!(log[0].1, "logStatusFatal");
    assert_eq!(log[0].2, "fmi2Instantiate: internal error: boom ##1");
}

#[test]
fn guid_mismatch_and_model_exchange_are_refused() {
    let (c, log) = Fmu::instantiate(
        NAME,
        FMI2_CO_SIMULATION,
        "{00000000-0000-0000-0000-000000000000}",
        false,
    );
    assert!(c.is_null());
    let log = log.lock().unwrap();
    assert_eq!(log.len(), 1);
    assert_eq!(log[0].0, ERROR);
    assert!(log[0].2.contains("wrong GUID"), "{}", log[0].2);
    let (c, log) = Fmu::instantiate(NAME, FMI2_MODEL_EXCHANGE, GUID, false);
    assert!(c.is_null());
    assert!(log.lock().unwrap()[0].2.contains("Co-Simulation"));
}

#[test]
fn two_instances_are_independent_also_on_two_threads() {
    let a = Fmu::initialized(&[], &[], &[]);
    let b = Fmu::initialized(&[("thickness", 0.005)], &[], &[]);
    let mut out_a = Vec::new();
    let mut out_b = Vec::new();
    for k in 0..20 {
        let t = k as f64 * 0.01;
        for (f, out) in [(&a, &mut out_a), (&b, &mut out_b)] {
            let (w, dw) = spin_up(t, 10.0, 5.0);
            f.set_real("omega_2", w);
            f.set_real("domega_2", dw);
            assert_eq!(f.step(t, 0.01), OK);
            out.push(f.get_reals(&OUTPUTS));
        }
    }
    // The thicker plate is stiffer: it lags less.
    assert!(out_b[19][0] < out_a[19][0] && out_b[19][0] > 0.0);
    // The same run on two threads at once gives the interleaved result of `a` bit for bit.
    let handles: Vec<_> = (0..2)
        .map(|_| {
            std::thread::spawn(|| {
                let f = Fmu::initialized(&[], &[], &[]);
                bits(&run_spin_up(&f, 0.0, 0.01, 20, 10.0))
            })
        })
        .collect();
    for h in handles {
        assert_eq!(h.join().unwrap(), bits(&out_a));
    }
}

#[test]
fn fmu_state_round_trip_replays_bit_identically() {
    let f = Fmu::initialized(&[], &[], &[]);
    run_spin_up(&f, 0.0, 0.01, 20, 10.0);
    let s = f.get_state();
    let first = run_spin_up(&f, 0.2, 0.01, 20, 10.0);
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, s) }, OK);
    assert_eq!(f.get_real("omega_2"), spin_up(0.19, 10.0, 5.0).0);
    let again = run_spin_up(&f, 0.2, 0.01, 20, 10.0);
    assert_eq!(bits(&first), bits(&again));
    // Overwriting a state in place, then freeing it; a freed state is refused.
    let mut s2 = s;
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut s2) }, OK);
    assert_eq!(s2, s);
    // Another instance's handle is refused, never used: its own handles differ.
    let g = Fmu::initialized(&[], &[], &[]);
    let sg = g.get_state();
    assert_ne!(sg, s);
    assert_eq!(g.set_state(s), ERROR);
    assert!(
        g.last_message()
            .contains("does not belong to this instance"),
        "{}",
        g.last_message()
    );
    let mut s3 = s;
    assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut s3) }, OK);
    assert!(s3.is_null());
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, s) }, ERROR);
    assert!(f.last_message().contains("does not belong"));
}

#[test]
fn serialized_state_round_trip_and_refusals() {
    let f = Fmu::initialized(&[], &[], &[]);
    run_spin_up(&f, 0.0, 0.01, 20, 10.0);
    let s = f.get_state();
    let blob = f.serialize(s);
    let first = run_spin_up(&f, 0.2, 0.01, 10, 10.0);

    // Back in the same instance.
    let (status, s2) = f.deserialize(&blob);
    assert_eq!(status, OK, "{:?}", f.messages());
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, s2) }, OK);
    assert_eq!(bits(&first), bits(&run_spin_up(&f, 0.2, 0.01, 10, 10.0)));

    // In a fresh instance with the same parameters.
    let g = Fmu::initialized(&[], &[], &[]);
    let (status, sg) = g.deserialize(&blob);
    assert_eq!(status, OK);
    assert_eq!(unsafe { fmi2SetFMUstate(g.c, sg) }, OK);
    assert_eq!(bits(&first), bits(&run_spin_up(&g, 0.2, 0.01, 10, 10.0)));

    // Into a buffer larger than the state: the state is its first bytes.
    let mut large = vec![0xa5u8; blob.len() + 100];
    let status = unsafe { fmi2SerializeFMUstate(f.c, s, large.as_mut_ptr().cast(), large.len()) };
    assert_eq!(status, OK);
    assert_eq!(large[..blob.len()], blob[..]);

    // Corrupt, truncated, padded or foreign bytes are refused with a message.
    let mut corrupt = blob.clone();
    let mid = corrupt.len() / 2;
    corrupt[mid] ^= 1;
    let mut padded = blob.clone();
    padded.push(0);
    let mut version = blob.clone();
    version[8] = 99;
    for (bytes, what) in [
        (corrupt, "checksum"),
        (blob[..blob.len() - 1].to_vec(), "bytes"),
        (padded, "bytes"),
        (version, "format version"),
        (b"not a state at all".to_vec(), "magic"),
        (Vec::new(), "truncated"),
    ] {
        let (status, _) = f.deserialize(&bytes);
        assert_eq!(status, ERROR, "{what}");
        assert!(
            f.last_message().contains(what),
            "{what}: {}",
            f.last_message()
        );
    }
    // A buffer too small.
    let mut small = vec![0u8; blob.len() - 1];
    let status = unsafe { fmi2SerializeFMUstate(f.c, s, small.as_mut_ptr().cast(), small.len()) };
    assert_eq!(status, ERROR);
    assert!(f.last_message().contains("serializes to"));
}

#[test]
fn reset_returns_to_the_freshly_instantiated_state() {
    let fresh = Fmu::initialized(&[], &[], &[]);
    let reference = run_spin_up(&fresh, 0.0, 0.01, 10, 10.0);

    let f = Fmu::initialized(&[("thickness", 0.004)], &[], &[]);
    run_spin_up(&f, 0.0, 0.01, 15, 10.0);
    assert_eq!(unsafe { fmi2Reset(f.c) }, OK);
    assert_eq!(f.setup(0.0, None), OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
    assert_eq!(f.get_real("thickness"), 0.0025);
    assert_eq!(f.get_real("omega_2"), 0.0);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, OK);
    assert_eq!(
        bits(&reference),
        bits(&run_spin_up(&f, 0.0, 0.01, 10, 10.0))
    );
    // Reset again with the same (default) parameters: the instance keeps its plate and
    // restarts it at rest, and the run is still a fresh instance's, bit for bit.
    for _ in 0..2 {
        assert_eq!(f.reset(), OK);
        assert_eq!(f.init(&[], &[], &[]), OK);
        assert_eq!(
            bits(&reference),
            bits(&run_spin_up(&f, 0.0, 0.01, 10, 10.0))
        );
    }
}

#[test]
fn bad_parameters_are_refused_at_exit_initialization_mode() {
    for (name, value, range, good) in [
        ("thickness", 0.0, "(0, inf) m", 0.003),
        ("poisson_ratio", 0.5, "(-1, 0.5)", 0.25),
        ("length", -1.0, "(0, inf) m", 1.2),
    ] {
        let f = Fmu::new(false);
        assert_eq!(f.set_real(name, value), OK);
        assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
        assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, ERROR);
        let msg = f.last_message();
        assert!(msg.contains(name) && msg.contains(range), "{msg}");
        // An error: after fmi2Reset a valid value goes through.
        f.assert_in_error_state();
        assert_eq!(f.reset(), OK);
        assert_eq!(f.init(&[(name, good)], &[], &[]), OK, "{:?}", f.messages());
        assert_eq!(f.get_real(name), good);
    }
    let f = Fmu::new(false);
    assert_eq!(f.set_integer("n_elements_width", 3), OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
    let status = unsafe { fmi2ExitInitializationMode(f.c) };
    refused_then_reset(
        &f,
        status,
        "fmi2ExitInitializationMode",
        "n_elements_width = 3",
    );
    // Refused at once: an enumeration value outside the items, a non-finite parameter.
    let status = f.set_integer("discretization", 4);
    refused_then_reset(&f, status, "fmi2SetInteger", "discretization = 4");
    let status = f.set_real("width", f64::INFINITY);
    refused_then_reset(&f, status, "fmi2SetReal", "width = inf");
    // Parameters are fixed after initialization.
    let g = Fmu::initialized(&[], &[], &[]);
    assert_eq!(g.set_real("thickness", 0.003), ERROR);
    assert!(g.last_message().contains("fixed"));
    assert_eq!(g.get_real("thickness"), 0.0025);
}

#[test]
fn outputs_that_overflow_are_an_error_not_a_nan() {
    // Found by the call_sequence fuzz target: a finite but huge input (ω3 = 1.2e190) squares
    // to inf in the root loads; reading them must fail with a message, never return NaN. (The
    // input jump's overflow check refuses it first; fmi2GetReal's check of every output it
    // returns stays as the last line.)
    let f = Fmu::new(false);
    assert_eq!(f.setup(0.0, None), OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
    assert_eq!(f.set_real("omega_3", 1.1933787129165535e190), OK);
    let mut v = 0.0;
    let status = unsafe { fmi2GetReal(f.c, &vr("root_force_2"), 1, &mut v) };
    refused_then_reset(&f, status, "fmi2GetReal", "overflow");
    assert!(
        f.messages()
            .iter()
            .any(|(_, _, m)| m.contains("not finite"))
    );
}

#[test]
fn inputs_whose_accelerations_overflow_are_refused_and_nothing_is_lost() {
    // Found by the fmi3_call_sequence fuzz target: omega_2 = 6.2e175 in initialization made a
    // plate of NaN accelerations with fmi2OK, whose saved state fmi2SetFMUstate then refused.
    let huge = 6.2183289929786386e175;
    let f = Fmu::new(false);
    assert_eq!(f.setup(0.0, None), OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
    assert_eq!(f.set_real("omega_2", huge), OK);
    let status = unsafe { fmi2ExitInitializationMode(f.c) };
    refused_then_reset(&f, status, "fmi2ExitInitializationMode", "overflow");
    // In step mode the input jump is refused the same way, and the state before it is kept:
    // it saves and restores.
    let g = Fmu::initialized(&[], &[], &[]);
    run_spin_up(&g, 0.0, 0.01, 5, 10.0);
    let before = g.get_state();
    assert_eq!(g.set_real("omega_2", huge), OK); // stored; applied at the next use
    let mut v = 0.0;
    let status = unsafe { fmi2GetReal(g.c, &vr("root_moment_2"), 1, &mut v) };
    assert_eq!(status, ERROR);
    assert!(
        g.last_message().contains("overflow"),
        "{}",
        g.last_message()
    );
    assert_eq!(g.set_state(before), OK);
    let saved = g.get_state();
    assert_eq!(g.set_state(saved), OK, "{:?}", g.messages());
}

#[test]
fn non_finite_inputs_are_refused_by_set_real() {
    let f = Fmu::initialized(&[], &[], &[]);
    assert_eq!(f.set_real("omega_2", 1.5), OK);
    let before = f.get_state();
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(f.set_real("omega_2", bad), ERROR);
        assert!(f.last_message().contains("omega_2"), "{}", f.last_message());
        // The error state: the value is not stored, and readable for debugging.
        assert_eq!(f.get_real("omega_2"), 1.5);
        f.assert_in_error_state();
        assert_eq!(f.set_state(before), OK);
    }
    for order in [1, 2] {
        assert_eq!(
            f.set_input_derivatives(&[("omega_2", order, f64::NAN)]),
            ERROR
        );
        assert!(
            f.last_message().contains("omega_2 = NaN"),
            "{}",
            f.last_message()
        );
        assert_eq!(f.set_state(before), OK);
    }
    assert_eq!(f.step(0.0, 0.01), OK);
}

#[test]
fn input_derivatives_ramp_the_inputs() {
    let f = Fmu::initialized(&[], &[], &[]);
    let vrs = [vr("omega_2"), vr("domega_2")];
    let rates = [2.0, 0.0];
    let orders = [1, 1];
    let status = unsafe {
        fmi2SetRealInputDerivatives(f.c, vrs.as_ptr(), 2, orders.as_ptr(), rates.as_ptr())
    };
    assert_eq!(status, OK);
    assert_eq!(f.set_real("domega_2", 2.0), OK);
    assert_eq!(f.step(0.0, 0.1), OK);
    assert!((f.get_real("omega_2") - 0.2).abs() < 1e-14);
    assert!(f.get_real("tip_u3") > 0.0);
    // Orders 2 and 3 are accepted and ignored, with a warning (logged with logging off)
    // naming each; the order-1 value of the same call is taken.
    let n = f.messages().len();
    let status = f.set_input_derivatives(&[
        ("omega_2", 2, 5.0),
        ("omega_2", 1, 3.0),
        ("domega_2", 3, 7.0),
    ]);
    assert_eq!(status, WARNING);
    let log = f.messages();
    assert_eq!(log.len(), n + 1, "{log:?}");
    assert_eq!((log[n].0, log[n].1.as_str()), (WARNING, "logStatusWarning"));
    assert!(
        log[n].2.starts_with("fmi2SetRealInputDerivatives: ")
            && log[n].2.contains("omega_2 (order 2), domega_2 (order 3)"),
        "{}",
        log[n].2
    );
    assert_eq!(f.step(0.1, 0.1), OK);
    assert!(
        (f.get_real("omega_2") - 0.5).abs() < 1e-14,
        "{}",
        f.get_real("omega_2")
    );
    // Order 0 is no derivative; an output has none to set.
    let ok = f.get_state();
    assert_eq!(f.set_input_derivatives(&[("omega_2", 0, 1.0)]), ERROR);
    assert!(f.last_message().contains("order 0 of omega_2"));
    assert_eq!(f.set_state(ok), OK);
    assert_eq!(f.set_input_derivatives(&[("tip_u3", 1, 1.0)]), ERROR);
    assert!(f.last_message().contains("tip_u3 is not an input"));
}

#[test]
fn root_loads_feed_through_and_deflections_do_not() {
    let f = Fmu::initialized(&[], &[], &[]);
    let before = f.get_reals(&OUTPUTS);
    assert_eq!(f.set_real("domega_2", 3.0), OK);
    let after = f.get_reals(&OUTPUTS);
    assert_eq!(after[0], before[0], "tip_u3 has no feedthrough");
    assert_eq!(after[3], before[3], "strain_energy has no feedthrough");
    assert!(after[2] < 0.0, "root_moment_2 reacts at once: {}", after[2]);
}

#[test]
fn traditional_model_at_20_rad_per_s_ends_in_an_error_not_nan() {
    let f = Fmu::initialized(&[], &[], &[("dynamic_stiffening", false)]);
    let h = 0.01;
    let mut failed_at = None;
    let mut last_good = Vec::new();
    for k in 0..1000 {
        let t = k as f64 * h;
        let (w, dw) = spin_up(t, 20.0, 5.0);
        f.set_real("omega_2", w);
        f.set_real("domega_2", dw);
        match f.step(t, h) {
            OK | WARNING => {
                last_good = f.get_reals(&OUTPUTS);
                assert!(
                    last_good.iter().all(|v| v.is_finite()),
                    "t = {t}: {last_good:?}"
                );
            }
            ERROR => {
                failed_at = Some(t);
                break;
            }
            s => panic!("status {s}"),
        }
    }
    let t_fail = failed_at.expect("the traditional model must blow up beyond 12.57 rad/s");
    // Before, its instability was reported as a warning, logged although logging is off.
    let warnings = f.with_status(WARNING);
    assert!(
        warnings.iter().any(|w| w.1.contains("unstable there")),
        "{warnings:?}"
    );
    // It loses stability only once the spin exceeds the first natural frequency.
    assert!(
        spin_up(t_fail, 20.0, 5.0).0 > 12.0,
        "failed at t = {t_fail}"
    );
    let msg = f.last_message();
    assert!(
        msg.contains("fmi2DoStep") && msg.contains("diverged"),
        "{msg}"
    );
    // A blown-up solution is an error (a smaller step blows up too): the error state. The
    // last good state is kept, readable and retrievable; stepping on is refused. (The
    // root loads feed through from the inputs set for the failed step, the deflection and
    // the strain energy are those of the last good step.)
    let kept = f.get_reals(&OUTPUTS);
    assert!(kept.iter().all(|v| v.is_finite()));
    assert_eq!((kept[0], kept[3]), (last_good[0], last_good[3]));
    let s = f.get_state();
    assert_eq!(f.step(t_fail, h), ERROR);
    assert!(f.last_message().contains("illegal call sequence"));
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, s) }, OK);
    assert_eq!(f.get_reals(&OUTPUTS), kept);
    assert_eq!(f.step(t_fail, h), ERROR, "the same step fails again");
    assert!(f.last_message().contains("diverged"));
    // fmi2Terminate is not allowed in the error state (FMI 2.0 §4.2.4); fmi2Reset is.
    let status = unsafe { fmi2Terminate(f.c) };
    refused_then_reset(&f, status, "fmi2Terminate", "illegal call sequence");
}

#[test]
fn debug_logging_is_filtered_but_errors_always_logged() {
    let f = Fmu::initialized(&[], &[], &[]);
    assert!(f.messages().is_empty(), "{:?}", f.messages());
    let cats = [c"logEvents".as_ptr()];
    assert_eq!(unsafe { fmi2SetDebugLogging(f.c, 1, 1, cats.as_ptr()) }, OK);
    assert_eq!(unsafe { fmi2Reset(f.c) }, OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, OK);
    assert!(
        f.messages()
            .iter()
            .any(|m| m.1 == "logEvents" && m.2.contains("plate ready"))
    );
    assert_eq!(unsafe { fmi2SetDebugLogging(f.c, 0, 0, null()) }, OK);
    let n = f.messages().len();
    assert_eq!(f.step(1.0, 0.01), ERROR);
    let log = f.messages();
    assert_eq!(log.len(), n + 1);
    assert_eq!(log[n].1, "logStatusError");
}

// ---- a state restores into any instance of this build (FMI 2.0 §2.1.8) -------------------

/// Start values of a run: Real and Integer parameters.
struct Params {
    reals: &'static [(&'static str, f64)],
    ints: &'static [(&'static str, i32)],
}

/// Non-default parameters: a thicker plate on an explicit 8×4 mesh ...
const RUN_A: Params = Params {
    reals: &[("thickness", 0.003)],
    ints: &[("n_elements_length", 8), ("n_elements_width", 4)],
};
/// ... and another plate, with another number of coordinates.
const RUN_B: Params = Params {
    reals: &[("thickness", 0.005), ("hub_radius", 0.1)],
    ints: &[("n_elements_length", 4), ("n_elements_width", 2)],
};
const SAVED_AFTER: usize = 15;
const CONTINUED: usize = 15;
const H: f64 = 0.01;

/// The paper's spin-up with `params`, uninterrupted: the state serialized after
/// [`SAVED_AFTER`] steps and the outputs of the [`CONTINUED`] steps after it.
fn saved_run(params: Params) -> (Vec<u8>, Vec<Vec<u64>>) {
    let f = Fmu::initialized(params.reals, params.ints, &[]);
    run_spin_up(&f, 0.0, H, SAVED_AFTER, 10.0);
    let blob = f.serialize(f.get_state());
    let tail = run_spin_up(&f, SAVED_AFTER as f64 * H, H, CONTINUED, 10.0);
    (blob, bits(&tail))
}

/// Sets the serialized state into `f` and runs the rest of the spin-up.
fn continued_in(f: &Fmu, blob: &[u8]) -> Vec<Vec<u64>> {
    f.set_serialized_state(blob);
    bits(&run_spin_up(f, SAVED_AFTER as f64 * H, H, CONTINUED, 10.0))
}

fn assert_parameters_of_run_a(f: &Fmu) {
    assert_eq!(f.get_real("thickness"), 0.003);
    assert_eq!(f.get_real("hub_radius"), 0.0);
    let mut n = [0; 2];
    let vrs = [vr("n_elements_length"), vr("n_elements_width")];
    assert_eq!(
        unsafe { fmi2GetInteger(f.c, vrs.as_ptr(), 2, n.as_mut_ptr()) },
        OK
    );
    assert_eq!(n, [8, 4]);
}

#[test]
fn a_state_continues_its_run_in_a_fresh_instance_of_default_parameters() {
    // What fmpy's simulate_fmu(fmu_state=...) does: instantiate, set the state, step.
    let (blob, uninterrupted) = saved_run(RUN_A);
    let f = Fmu::new(false);
    assert_eq!(continued_in(&f, &blob), uninterrupted);
    assert_parameters_of_run_a(&f);
}

#[test]
fn a_state_continues_its_run_in_a_reset_instance() {
    let (blob, uninterrupted) = saved_run(RUN_A);
    let f = Fmu::initialized(&[], &[], &[]);
    run_spin_up(&f, 0.0, H, 5, 10.0);
    assert_eq!(f.reset(), OK);
    assert_eq!(continued_in(&f, &blob), uninterrupted);
    assert_parameters_of_run_a(&f);
}

#[test]
fn a_state_continues_its_run_in_an_instance_of_other_parameters() {
    let (blob, uninterrupted) = saved_run(RUN_A);
    let f = Fmu::initialized(RUN_B.reals, RUN_B.ints, &[]);
    run_spin_up(&f, 0.0, H, 5, 10.0);
    assert_eq!(continued_in(&f, &blob), uninterrupted);
    assert_parameters_of_run_a(&f);
}

#[test]
fn states_of_two_parameter_sets_alternate_in_one_instance() {
    let (blob_a, uninterrupted_a) = saved_run(RUN_A);
    let (blob_b, uninterrupted_b) = saved_run(RUN_B);
    let f = Fmu::new(false);
    for _ in 0..2 {
        assert_eq!(continued_in(&f, &blob_a), uninterrupted_a);
        assert_eq!(continued_in(&f, &blob_b), uninterrupted_b);
        assert_eq!(f.get_real("thickness"), 0.005);
    }
}

#[test]
fn a_step_too_long_for_the_internal_steps_is_discarded_and_retried_from_the_last_good_state() {
    let t = 10.0 * H; // the master's time after 10 steps
    let reference = Fmu::initialized(&[], &[], &[]);
    run_spin_up(&reference, 0.0, H, 10, 10.0);
    let uninterrupted = bits(&run_spin_up(&reference, t, H, 10, 10.0));
    let f = Fmu::new(true);
    assert_eq!(f.init(&[], &[], &[]), OK);
    run_spin_up(&f, 0.0, H, 10, 10.0);
    let last_successful_time = || {
        let mut time = f64::NAN;
        let status = unsafe { fmi2GetRealStatus(f.c, FMI2_LAST_SUCCESSFUL_TIME, &mut time) };
        assert_eq!(status, OK);
        time
    };
    let before = last_successful_time();
    // 1e8 s needs 1e10 internal steps: a smaller step would do.
    let (w, dw) = spin_up(t, 10.0, 5.0);
    assert_eq!(f.set_real("omega_2", w), OK);
    assert_eq!(f.set_real("domega_2", dw), OK);
    assert_eq!(f.step(t, 1e8), DISCARD);
    let (category, msg) = f.with_status(DISCARD).pop().unwrap();
    assert_eq!(category, "logStatusDiscard");
    assert!(
        msg.starts_with("fmi2DoStep: ") && msg.contains("a smaller step may succeed"),
        "{msg}"
    );
    // StepFailed: the last successful time is the start of the step, the master does not
    // ask to terminate, stepping on is not allowed (FMI 2.0 §4.2.4); the state of the start
    // of the step is saved and continues the run.
    assert_eq!(last_successful_time(), before);
    let mut terminated = 1;
    let status = unsafe { fmi2GetBooleanStatus(f.c, FMI2_TERMINATED, &mut terminated) };
    assert_eq!((status, terminated), (OK, 0));
    let start_of_step = f.get_state();
    assert_eq!(f.step(t, H), ERROR);
    assert!(
        f.last_message()
            .contains("illegal call sequence (the instance is in StepFailed)")
    );
    assert_eq!(f.set_state(start_of_step), OK);
    assert_eq!(bits(&run_spin_up(&f, t, H, 10, 10.0)), uninterrupted);
}
