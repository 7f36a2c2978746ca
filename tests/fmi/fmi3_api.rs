//! The FMI 3.0 C API called in-process, the way an importer calls the shared library; and
//! against the FMI 2.0 API of the same library (one core: the same numbers, bit for bit).

use crate::capi;
use crate::capi3;
use capi3::*;

use flexplate::fmi3::capabilities::TIME_VALUE_REFERENCE;
use flexplate::fmi3::ffi::*;
use flexplate::variables::flexplate::VARIABLES;
use std::ffi::{CStr, c_int};
use std::ptr::{null, null_mut};

const INSTANTIATION_TOKEN: &str = flexplate::slave::flexplate::IDENTITY.instantiation_token;

const OUTPUTS: [&str; 5] = [
    "tip_u3",
    "tip_position_3",
    "root_force_1",
    "root_moment_2",
    "strain_energy",
];

fn spin_up(t: f64) -> (f64, f64) {
    use std::f64::consts::TAU;
    let (omega, period) = (20.0, 5.0);
    if t >= period {
        return (omega, 0.0);
    }
    (
        omega / period * (t - period / TAU * (TAU * t / period).sin()),
        omega / period * (1.0 - (TAU * t / period).cos()),
    )
}

#[test]
fn version_and_every_function_of_the_header() {
    let v = unsafe { CStr::from_ptr(fmi3GetVersion()) };
    assert_eq!(v.to_str().unwrap(), "3.0");
    // Every function of fmi3Functions.h (v3.0.2) is defined with the header's signature
    // family; this does not compile if one is missing. Whether the library EXPORTS them (the
    // symbols a master's dlsym finds) is checked on the packaged FMU's ELF dynamic symbol
    // table by tests/python/test_package.py (as for FMI 2). A function pointer is never null,
    // so nothing is asserted about the values here.
    let _functions: [*const (); 73] = [
        fmi3GetVersion as *const (),
        fmi3SetDebugLogging as *const (),
        fmi3InstantiateModelExchange as *const (),
        fmi3InstantiateCoSimulation as *const (),
        fmi3InstantiateScheduledExecution as *const (),
        fmi3FreeInstance as *const (),
        fmi3EnterInitializationMode as *const (),
        fmi3ExitInitializationMode as *const (),
        fmi3EnterEventMode as *const (),
        fmi3Terminate as *const (),
        fmi3Reset as *const (),
        fmi3GetFloat32 as *const (),
        fmi3GetFloat64 as *const (),
        fmi3GetInt8 as *const (),
        fmi3GetUInt8 as *const (),
        fmi3GetInt16 as *const (),
        fmi3GetUInt16 as *const (),
        fmi3GetInt32 as *const (),
        fmi3GetUInt32 as *const (),
        fmi3GetInt64 as *const (),
        fmi3GetUInt64 as *const (),
        fmi3GetBoolean as *const (),
        fmi3GetString as *const (),
        fmi3GetBinary as *const (),
        fmi3GetClock as *const (),
        fmi3SetFloat32 as *const (),
        fmi3SetFloat64 as *const (),
        fmi3SetInt8 as *const (),
        fmi3SetUInt8 as *const (),
        fmi3SetInt16 as *const (),
        fmi3SetUInt16 as *const (),
        fmi3SetInt32 as *const (),
        fmi3SetUInt32 as *const (),
        fmi3SetInt64 as *const (),
        fmi3SetUInt64 as *const (),
        fmi3SetBoolean as *const (),
        fmi3SetString as *const (),
        fmi3SetBinary as *const (),
        fmi3SetClock as *const (),
        fmi3GetNumberOfVariableDependencies as *const (),
        fmi3GetVariableDependencies as *const (),
        fmi3GetFMUState as *const (),
        fmi3SetFMUState as *const (),
        fmi3FreeFMUState as *const (),
        fmi3SerializedFMUStateSize as *const (),
        fmi3SerializeFMUState as *const (),
        fmi3DeserializeFMUState as *const (),
        fmi3GetDirectionalDerivative as *const (),
        fmi3GetAdjointDerivative as *const (),
        fmi3EnterConfigurationMode as *const (),
        fmi3ExitConfigurationMode as *const (),
        fmi3GetIntervalDecimal as *const (),
        fmi3GetIntervalFraction as *const (),
        fmi3GetShiftDecimal as *const (),
        fmi3GetShiftFraction as *const (),
        fmi3SetIntervalDecimal as *const (),
        fmi3SetIntervalFraction as *const (),
        fmi3SetShiftDecimal as *const (),
        fmi3SetShiftFraction as *const (),
        fmi3EvaluateDiscreteStates as *const (),
        fmi3UpdateDiscreteStates as *const (),
        fmi3EnterContinuousTimeMode as *const (),
        fmi3CompletedIntegratorStep as *const (),
        fmi3SetTime as *const (),
        fmi3SetContinuousStates as *const (),
        fmi3GetContinuousStateDerivatives as *const (),
        fmi3GetEventIndicators as *const (),
        fmi3GetContinuousStates as *const (),
        fmi3GetNominalsOfContinuousStates as *const (),
        fmi3GetNumberOfEventIndicators as *const (),
        fmi3GetNumberOfContinuousStates as *const (),
        fmi3EnterStepMode as *const (),
        fmi3GetOutputDerivatives as *const (),
    ];
    // fmi3DoStep and fmi3ActivateModelPartition complete the list of 75.
    let _ = (
        fmi3DoStep as *const (),
        fmi3ActivateModelPartition as *const (),
    );
}

#[test]
fn spin_up_equals_the_fmi2_api_bit_for_bit() {
    let f3 = Fmu3::new();
    assert_eq!(f3.init(&[]), OK);
    let f2 = capi::Fmu::initialized(&[], &[], &[]);
    let vrs: Vec<u32> = OUTPUTS.iter().map(|n| vr(n)).collect();
    let h = 0.01;
    for k in 0..300 {
        let t = k as f64 * h;
        let (w, dw) = spin_up(t);
        for (n, v) in [("omega_2", w), ("domega_2", dw)] {
            assert_eq!(f3.set_float64(n, v), OK);
            assert_eq!(f2.set_real(n, v), capi::OK);
        }
        let (s3, last) = f3.step(t, h);
        let s2 = f2.step(t, h);
        assert_eq!(s3, s2, "{:?}", f3.messages());
        assert_eq!(last, t + h);
        let (a, b) = (f3.get_float64s(&vrs), f2.get_reals(&OUTPUTS));
        assert_eq!(
            a.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            b.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            "t = {t}"
        );
    }
    // time reads back as the communication point.
    assert_eq!(f3.get_float64s(&[TIME_VALUE_REFERENCE]), vec![3.0]);
}

#[test]
fn instantiation_refuses_wrong_token_event_mode_and_other_interfaces() {
    let (c, log) = Fmu3::instantiate("x", "{bad}", false);
    assert!(c.is_null());
    assert!(
        log.lock().unwrap()[0]
            .2
            .contains("wrong instantiationToken {bad}")
    );
    let (c, log) = Fmu3::instantiate("x", INSTANTIATION_TOKEN, true);
    assert!(c.is_null());
    assert!(log.lock().unwrap()[0].2.contains("no Event Mode"));
    let (c, log) = Fmu3::instantiate("  ", INSTANTIATION_TOKEN, false);
    assert!(c.is_null());
    assert!(log.lock().unwrap()[0].2.contains("instanceName"));
    // NULL everything: NULL, no crash.
    let c = unsafe {
        fmi3InstantiateCoSimulation(
            null(),
            null(),
            null(),
            0,
            0,
            0,
            0,
            null(),
            0,
            null_mut(),
            None,
            None,
        )
    };
    assert!(c.is_null());
    let c = unsafe { fmi3InstantiateModelExchange(null(), null(), null(), 0, 0, null_mut(), None) };
    assert!(c.is_null());
    unsafe { fmi3FreeInstance(null_mut()) };
}

#[test]
fn null_instance_null_arrays_and_illegal_calls() {
    assert_eq!(
        unsafe {
            fmi3DoStep(
                null_mut(),
                0.0,
                0.1,
                0,
                null_mut(),
                null_mut(),
                null_mut(),
                null_mut(),
            )
        },
        ERROR
    );
    assert_eq!(unsafe { fmi3Reset(null_mut()) }, ERROR);
    let f = Fmu3::new();
    // (NULL, 0) is legal for every getter and setter.
    assert_eq!(unsafe { fmi3GetFloat64(f.c, null(), 0, null_mut(), 0) }, OK);
    assert_eq!(unsafe { fmi3SetInt32(f.c, null(), 0, null(), 0) }, OK);
    assert_eq!(unsafe { fmi3GetBoolean(f.c, null(), 0, null_mut(), 0) }, OK);
    assert_eq!(unsafe { fmi3GetString(f.c, null(), 0, null_mut(), 0) }, OK);
    // Enumeration through Int64; Boolean as a byte.
    let mut e = 0i64;
    assert_eq!(
        unsafe { fmi3GetInt64(f.c, &vr("discretization"), 1, &mut e, 1) },
        OK
    );
    assert_eq!(e, 1);
    let mut b = 7u8;
    assert_eq!(
        unsafe { fmi3GetBoolean(f.c, &vr("dynamic_stiffening"), 1, &mut b, 1) },
        OK
    );
    assert_eq!(b, 1);
    // An illegal call is fmi3Error and enters Terminated: getters work, setters do not.
    let (status, last) = f.step(0.0, 0.1);
    assert_eq!(status, ERROR);
    assert!(last.is_nan(), "nothing is written by a refused call");
    assert!(
        f.last_message()
            .contains("fmi3DoStep: illegal call sequence (the instance is in Instantiated)")
    );
    assert_eq!(f.get_float64s(&[vr("omega_1")]), vec![0.0]);
    assert_eq!(f.set_float64("omega_1", 1.0), ERROR);
    assert!(f.last_message().contains("in Terminated"));
    assert_eq!(unsafe { fmi3Reset(f.c) }, OK);
    // NULL values with n > 0: an error naming the argument.
    assert_eq!(
        unsafe { fmi3SetFloat64(f.c, &vr("omega_1"), 1, null(), 1) },
        ERROR
    );
    assert!(f.last_message().contains("values[] is NULL"));
    assert_eq!(unsafe { fmi3Reset(f.c) }, OK);
    // nValues must match for scalars.
    let v = [1.0, 2.0];
    assert_eq!(
        unsafe { fmi3SetFloat64(f.c, &vr("omega_1"), 1, v.as_ptr(), 2) },
        ERROR
    );
    assert!(f.last_message().contains("nValues = 2"));
    assert_eq!(unsafe { fmi3Reset(f.c) }, OK);
    // '#' is the value-reference escape of FMI 3 log messages: a literal one is doubled.
    let cat = c"no#such";
    assert_eq!(
        unsafe { fmi3SetDebugLogging(f.c, 1, 1, &cat.as_ptr()) },
        ERROR
    );
    assert!(
        f.last_message().contains("\"no##such\""),
        "{}",
        f.last_message()
    );
    assert_eq!(unsafe { fmi3Reset(f.c) }, OK);
    // Refused functions say why.
    assert_eq!(unsafe { fmi3EnterEventMode(f.c) }, ERROR);
    assert!(f.last_message().contains("no Event Mode"));
    assert_eq!(unsafe { fmi3Reset(f.c) }, OK);
    let mut n = 0usize;
    assert_eq!(
        unsafe { fmi3GetNumberOfContinuousStates(f.c, &mut n) },
        ERROR
    );
    assert!(f.last_message().contains("Model Exchange"));
}

#[test]
fn a_failed_step_reports_the_time_reached() {
    let f = Fmu3::new();
    assert_eq!(f.init(&[]), OK);
    assert_eq!(f.step(0.0, 0.01), (OK, 0.01));
    // Wrong communication point: fmi3Error, lastSuccessfulTime the time the FMU is at.
    assert_eq!(f.step(0.5, 0.01), (ERROR, 0.01));
    assert!(
        f.last_message()
            .contains("currentCommunicationPoint = 0.5 s")
    );
}

#[test]
fn serialized_state_continues_in_a_fresh_instance_and_in_the_fmi2_api() {
    let f = Fmu3::new();
    assert_eq!(f.init(&[("thickness", 0.003)]), OK);
    for k in 0..20 {
        let (w, dw) = spin_up(k as f64 * 0.01);
        f.set_float64("omega_2", w);
        f.set_float64("domega_2", dw);
        assert_eq!(f.step(k as f64 * 0.01, 0.01).0, OK);
    }
    let s = f.get_state();
    let bytes = f.serialize(s);
    let vrs: Vec<u32> = OUTPUTS.iter().map(|n| vr(n)).collect();
    assert_eq!(f.step(0.2, 0.01).0, OK);
    let expected = f.get_float64s(&vrs);
    // A fresh FMI 3 instance takes the state's parameters and Step Mode.
    let g = Fmu3::new();
    let (status, t) = g.deserialize(&bytes);
    assert_eq!(status, OK, "{:?}", g.messages());
    assert_eq!(unsafe { fmi3SetFMUState(g.c, t) }, OK);
    assert_eq!(g.step(0.2, 0.01).0, OK);
    assert_eq!(g.get_float64s(&vrs), expected);
    let mut t = t;
    assert_eq!(unsafe { fmi3FreeFMUState(g.c, &mut t) }, OK);
    assert!(t.is_null());
    assert_eq!(unsafe { fmi3FreeFMUState(g.c, null_mut()) }, OK);
    // The blob is the core's: the FMI 2 API of the same build reads it too.
    let f2 = capi::Fmu::new(false);
    f2.set_serialized_state(&bytes);
    assert_eq!(f2.step(0.2, 0.01), capi::OK);
    assert_eq!(f2.get_reals(&OUTPUTS), expected);
    // A truncated blob is refused with a message.
    let (status, _) = g.deserialize(&bytes[..bytes.len() - 1]);
    assert_eq!(status, ERROR);
    assert!(g.last_message().contains("fmi3DeserializeFMUState"));
}

#[test]
fn variable_dependencies_match_the_model_structure() {
    let xml = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/modelDescription/flexplate/fmi3/modelDescription.xml"
    ))
    .unwrap();
    // <Output valueReference="v" dependencies="..."/> and the same for <InitialUnknown>.
    let entries = |element: &str| -> Vec<(u32, Vec<u32>)> {
        xml.lines()
            .filter_map(|l| {
                l.trim()
                    .strip_prefix(&format!("<{element} valueReference=\""))
            })
            .map(|rest| {
                let (vr, rest) = rest.split_once('"').unwrap();
                let deps = rest.split('"').nth(1).unwrap();
                (
                    vr.parse().unwrap(),
                    deps.split_whitespace()
                        .map(|d| d.parse().unwrap())
                        .collect(),
                )
            })
            .collect()
    };
    let (outputs, initial) = (entries("Output"), entries("InitialUnknown"));
    let n_outputs = VARIABLES
        .iter()
        .filter(|v| v.causality == flexplate::variables::Causality::Output)
        .count()
        + flexplate::variables::flexplate::ARRAYS.len();
    assert_eq!((outputs.len(), initial.len()), (n_outputs, n_outputs));
    let f = Fmu3::new();
    let query = |vr: u32| -> Vec<u32> {
        let mut n = usize::MAX;
        assert_eq!(
            unsafe { fmi3GetNumberOfVariableDependencies(f.c, vr, &mut n) },
            OK
        );
        let (mut e, mut ind, mut ei, mut k) =
            (vec![9; n], vec![0u32; n], vec![9; n], vec![0 as c_int; n]);
        let status = unsafe {
            fmi3GetVariableDependencies(
                f.c,
                vr,
                e.as_mut_ptr(),
                ind.as_mut_ptr(),
                ei.as_mut_ptr(),
                k.as_mut_ptr(),
                n,
            )
        };
        assert_eq!(status, OK);
        assert!(e.iter().chain(&ei).all(|&x| x == 0));
        assert!(k.iter().all(|&x| x == flexplate::fmi3::FMI3_DEPENDENT));
        ind
    };
    for (vr, deps) in &initial {
        assert_eq!(&query(*vr), deps, "InitialUnknown {vr}");
    }
    assert_eq!(f.init(&[]), OK);
    for (vr, deps) in &outputs {
        assert_eq!(&query(*vr), deps, "Output {vr}");
    }
    let mut n = 0usize;
    assert_eq!(
        unsafe { fmi3GetNumberOfVariableDependencies(f.c, vr("omega_1"), &mut n) },
        ERROR
    );
}

/// deflection_u3 (u3 at the four corners of every element) through the C API: its size follows
/// the structural parameters set in Configuration Mode; its values are the tip outputs at the
/// tip corners, zero on the clamped root, and a node shared by elements is the same value in
/// each; the structural parameters are UInt64 and can be set only where FMI 3.0 allows.
#[test]
fn deflection_u3_follows_the_mesh_configured() {
    let f = Fmu3::new();
    let (nx, ny) = (6usize, 2usize);
    let mesh = [vr("n_elements_length"), vr("n_elements_width")];
    // Int32 is the wrong type now; in Instantiated outside Configuration Mode, a non-structural
    // parameter is fine, and in Configuration Mode only the structural ones.
    assert_eq!(
        unsafe { fmi3SetInt32(f.c, mesh.as_ptr(), 1, [4].as_ptr(), 1) },
        ERROR
    );
    assert!(f.last_message().contains("UInt64"), "{}", f.last_message());
    assert_eq!(unsafe { fmi3Reset(f.c) }, OK);
    assert_eq!(unsafe { fmi3EnterConfigurationMode(f.c) }, OK);
    assert_eq!(f.set_float64("length", 0.5), ERROR);
    assert!(f.last_message().contains("not a structural parameter"));
    assert_eq!(unsafe { fmi3Reset(f.c) }, OK);
    assert_eq!(unsafe { fmi3EnterConfigurationMode(f.c) }, OK);
    let sizes = [nx as u64, ny as u64];
    assert_eq!(
        unsafe { fmi3SetUInt64(f.c, mesh.as_ptr(), 2, sizes.as_ptr(), 2) },
        OK
    );
    let mut back = [0u64; 2];
    assert_eq!(
        unsafe { fmi3GetUInt64(f.c, mesh.as_ptr(), 2, back.as_mut_ptr(), 2) },
        OK
    );
    assert_eq!(back, sizes);
    // Out of the table's range: refused with the range.
    assert_eq!(
        unsafe { fmi3SetUInt64(f.c, mesh.as_ptr(), 1, [1u64 << 40].as_ptr(), 1) },
        ERROR
    );
    assert!(
        f.last_message().contains("must be in [1, 200]"),
        "{}",
        f.last_message()
    );
    assert_eq!(unsafe { fmi3Reset(f.c) }, OK);
    assert_eq!(unsafe { fmi3EnterConfigurationMode(f.c) }, OK);
    assert_eq!(
        unsafe { fmi3SetUInt64(f.c, mesh.as_ptr(), 2, sizes.as_ptr(), 2) },
        OK
    );
    assert_eq!(unsafe { fmi3ExitConfigurationMode(f.c) }, OK);
    assert_eq!(f.init(&[]), OK);
    // Not once initialization has begun.
    assert_eq!(
        unsafe { fmi3SetUInt64(f.c, mesh.as_ptr(), 1, [4u64].as_ptr(), 1) },
        ERROR
    );
    assert!(f.last_message().contains("is a structural parameter"));
    // A fresh instance: the same mesh set in Instantiated (as fmpy sets start values).
    let f = Fmu3::new();
    assert_eq!(
        unsafe { fmi3SetUInt64(f.c, mesh.as_ptr(), 2, sizes.as_ptr(), 2) },
        OK
    );
    assert_eq!(f.init(&[]), OK);
    assert_eq!(f.set_float64("omega_2", 2.0), OK);
    for k in 0..50 {
        assert!(f.step(k as f64 * 0.01, 0.01).0 <= WARNING);
    }
    let array = flexplate::variables::flexplate::array_value_reference(0);
    let n = 4 * nx * ny;
    // The array between two scalars, one call.
    let vrs = [vr("tip_u3_corner_pos"), array, vr("tip_u3_corner_neg")];
    let mut values = vec![f64::NAN; n + 2];
    assert_eq!(
        unsafe { fmi3GetFloat64(f.c, vrs.as_ptr(), 3, values.as_mut_ptr(), n + 2) },
        OK,
        "{:?}",
        f.messages()
    );
    let (pos, neg) = (values[0], values[n + 1]);
    let u3 = &values[1..n + 1];
    assert!(pos.abs() > 0.0 && neg.abs() > 0.0);
    let corner = |i: usize, j: usize, c: usize| u3[4 * (i * ny + j) + c];
    // The last element's corners (x_nx, y_ny) and the first row's (x_nx, y_0).
    assert_eq!(corner(nx - 1, ny - 1, 2), pos);
    assert_eq!(corner(nx - 1, 0, 1), neg);
    for j in 0..ny {
        assert_eq!(
            (corner(0, j, 0), corner(0, j, 3)),
            (0.0, 0.0),
            "clamped root"
        );
    }
    for i in 0..nx - 1 {
        for j in 0..ny - 1 {
            // Node (i+1, j+1) is corner 2 of element (i, j), 3 of (i+1, j), 0 of (i+1, j+1)
            // and 1 of (i, j+1).
            let shared = corner(i, j, 2);
            assert_eq!(corner(i + 1, j, 3), shared);
            assert_eq!(corner(i + 1, j + 1, 0), shared);
            assert_eq!(corner(i, j + 1, 1), shared);
        }
    }
    // Its dependencies: none (a function of the state alone).
    let mut count = 99usize;
    assert_eq!(
        unsafe { fmi3GetNumberOfVariableDependencies(f.c, array, &mut count) },
        OK
    );
    assert_eq!(count, 0);
    // nValues must count the array's values; the message gives its size.
    let mut short = vec![f64::NAN; n - 1];
    assert_eq!(
        unsafe { fmi3GetFloat64(f.c, &array, 1, short.as_mut_ptr(), n - 1) },
        ERROR
    );
    assert!(
        f.last_message().contains(&format!("deflection_u3 has {n}")),
        "{}",
        f.last_message()
    );
}

/// root_edge_moment (m_x at the root nodes, the two root corners of every root element)
/// through the C API: sized [n_elements_width][2] by the mesh configured, a shared node the
/// same value in both elements, its largest |value| the scalar root_edge_moment_max; it feeds
/// through (dependencies: the inputs) and has no directional derivative of its own.
#[test]
fn root_edge_moment_follows_the_mesh_and_feeds_through() {
    let f = Fmu3::new();
    let (nx, ny) = (6u64, 4u64);
    let mesh = [vr("n_elements_length"), vr("n_elements_width")];
    assert_eq!(
        unsafe { fmi3SetUInt64(f.c, mesh.as_ptr(), 2, [nx, ny].as_ptr(), 2) },
        OK
    );
    assert_eq!(f.init(&[]), OK);
    assert_eq!(f.set_float64("omega_2", 2.0), OK);
    assert_eq!(f.set_float64("accel_3", 1.5), OK);
    for k in 0..20 {
        assert!(f.step(k as f64 * 0.01, 0.01).0 <= WARNING);
    }
    let array = flexplate::variables::flexplate::array_value_reference(1);
    let n = 2 * ny as usize;
    let vrs = [array, vr("root_edge_moment_max")];
    let mut values = vec![f64::NAN; n + 1];
    assert_eq!(
        unsafe { fmi3GetFloat64(f.c, vrs.as_ptr(), 2, values.as_mut_ptr(), n + 1) },
        OK,
        "{:?}",
        f.messages()
    );
    let (m, largest) = (&values[..n], values[n]);
    for j in 1..ny as usize {
        assert_eq!(m[2 * j - 1], m[2 * j], "node {j} is shared");
    }
    let max = m.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    assert!(max > 0.0);
    assert_eq!(max, largest);
    // A new input moves it at once (the reactions read the consistent acceleration).
    assert_eq!(f.set_float64("accel_3", -1.5), OK);
    let mut after = vec![f64::NAN; n];
    assert_eq!(
        unsafe { fmi3GetFloat64(f.c, &array, 1, after.as_mut_ptr(), n) },
        OK
    );
    assert!(after.iter().zip(m).all(|(a, b)| a != b));
    let mut count = 0usize;
    assert_eq!(
        unsafe { fmi3GetNumberOfVariableDependencies(f.c, array, &mut count) },
        OK
    );
    assert_eq!(count, 9, "every input");
    let (known, mut d) = (vr("accel_3"), vec![0.0; n]);
    let status = unsafe {
        fmi3GetDirectionalDerivative(f.c, &array, 1, &known, 1, &1.0, 1, d.as_mut_ptr(), 1)
    };
    assert_eq!(status, ERROR);
    assert!(
        f.last_message().contains("root_edge_moment")
            && f.last_message().contains("scalar outputs only"),
        "{}",
        f.last_message()
    );
}
