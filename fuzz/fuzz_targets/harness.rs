//! Shared by the fuzz targets: a logger for the C API, helpers to drive an instance, and the
//! instances deserialize_state keeps for the whole process; of the model the crate root names
//! `model` (models.rs).
#![allow(dead_code)]

use super::model;
use flexplate::fmi2::ffi::*;
use flexplate::variables::{Causality, VarType};
use std::ffi::{CStr, CString, c_int, c_void};
use std::ptr::{null, null_mut};

/// Reads every message (so a bad pointer would be caught by the sanitizer), keeps nothing.
unsafe extern "C" fn read_message(
    _env: *mut c_void,
    name: fmi2String,
    _status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    message: fmi2String,
) {
    unsafe {
        assert_eq!(CStr::from_ptr(format).to_bytes(), b"%s");
        let n = CStr::from_ptr(name).to_bytes().len()
            + CStr::from_ptr(category).to_bytes().len()
            + CStr::from_ptr(message).to_bytes().len();
        std::hint::black_box(n);
    }
}

type PlainLogger =
    unsafe extern "C" fn(*mut c_void, fmi2String, fmi2Status, fmi2String, fmi2String, fmi2String);

pub fn callbacks() -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        // SAFETY: on x86-64 / AArch64 Linux the first variadic argument is passed like a
        // sixth fixed pointer argument.
        logger: Some(unsafe {
            std::mem::transmute::<
                PlainLogger,
                unsafe extern "C" fn(
                    *mut c_void,
                    fmi2String,
                    fmi2Status,
                    fmi2String,
                    fmi2String,
                    ...
                ),
            >(read_message)
        }),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    }
}

pub fn instantiate(guid: &str, fmu_type: c_int, logging: bool) -> fmi2Component {
    let cb = callbacks();
    let name = CString::new("fuzz").unwrap();
    let guid = CString::new(guid.replace('\0', "")).unwrap();
    unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            fmu_type,
            guid.as_ptr(),
            null(),
            &cb,
            0,
            logging as c_int,
        )
    }
}

pub fn vr(name: &str) -> u32 {
    model::TABLE.index_of(name).expect(name) as u32
}

/// A small mesh (elements along the length and the width), so that a plate builds and steps
/// fast.
pub const SMALL_MESH: [i32; 2] = [2, 2];

pub fn small_mesh(c: fmi2Component) {
    let vrs = [vr("n_elements_length"), vr("n_elements_width")];
    unsafe { fmi2SetInteger(c, vrs.as_ptr(), 2, SMALL_MESH.as_ptr()) };
}

/// Instantiated, small mesh, moving (`model::RUN_REALS`), initialized and stepped once.
pub fn running() -> fmi2Component {
    let c = instantiate(model::GUID, 1, false);
    assert!(!c.is_null());
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
        small_mesh(c);
        for &(name, v) in model::RUN_REALS {
            assert_eq!(fmi2SetReal(c, &vr(name), 1, &v), 0, "{name}");
        }
        assert_eq!(fmi2EnterInitializationMode(c), 0);
        assert_eq!(fmi2ExitInitializationMode(c), 0);
        assert_eq!(fmi2DoStep(c, 0.0, 0.01, 1), 0);
    }
    c
}

/// Copies an FMU state of `c` into a fresh handle.
pub fn get_state(c: fmi2Component) -> fmi2FMUstate {
    let mut s: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(c, &mut s) }, 0);
    s
}

/// The serialized form of the state `s` of `c`.
pub fn serialize(c: fmi2Component, s: fmi2FMUstate) -> Vec<u8> {
    unsafe {
        let mut size = 0;
        assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut size), 0);
        let mut buf = vec![0u8; size];
        assert_eq!(
            fmi2SerializeFMUstate(c, s, buf.as_mut_ptr().cast(), size),
            0
        );
        buf
    }
}

/// Value references of the variables a state sets and a step computes: the Real inputs and
/// parameters, the Integer-like ones, and the outputs.
pub struct Vrs {
    pub reals: Vec<u32>,
    pub ints: Vec<u32>,
    pub outputs: Vec<u32>,
}

pub fn variables() -> Vrs {
    let mut vrs = Vrs {
        reals: Vec::new(),
        ints: Vec::new(),
        outputs: Vec::new(),
    };
    for (vr, v) in model::TABLE.variables.iter().enumerate() {
        let list = match v.ty {
            _ if v.causality == Causality::Output => &mut vrs.outputs,
            VarType::Real => &mut vrs.reals,
            VarType::Integer | VarType::Enumeration(..) => &mut vrs.ints,
            VarType::Boolean => continue,
        };
        list.push(vr as u32);
    }
    vrs
}

/// The instances of a process, built once: a plate build costs milliseconds (10 ms for the
/// 2×2 mesh under the fuzzer's instrumentation), a state check microseconds.
/// - `live` runs the small plate and returns to `base` (its state after one step) before each
///   input, so that an input's outcome does not depend on the ones before;
/// - `other` takes the states with other parameters than `live`'s and keeps the plate the last
///   of them built (fmi2SetFMUstate rebuilds from a state's parameters), so that the mutants
///   of one seed, which mostly keep its parameters, share one build;
/// - `fresh` is reset (fmi2Reset) before each use.
#[derive(Clone, Copy)]
pub struct Instances {
    pub live: fmi2Component,
    pub base: fmi2FMUstate,
    pub other: fmi2Component,
    pub fresh: fmi2Component,
}

thread_local! {
    static INSTANCES: Instances = {
        let live = running();
        let base = get_state(live);
        let other = instantiate(model::GUID, 1, false);
        let fresh = instantiate(model::GUID, 1, false);
        assert!(!other.is_null() && !fresh.is_null());
        small_mesh(other);
        Instances { live, base, other, fresh }
    };
}

/// The process's instances (libFuzzer calls the target on one thread).
pub fn instances() -> Instances {
    INSTANCES.with(|i| *i)
}

/// Puts `live` back into its baseline state. Should an input have left other parameters in it,
/// the baseline would be refused (until fmi2SetFMUstate rebuilds from a state's parameters),
/// so then the parameters are set back first.
pub fn rewind(i: Instances) {
    unsafe {
        if fmi2SetFMUstate(i.live, i.base) != 0 {
            assert_eq!(fmi2Reset(i.live), 0);
            small_mesh(i.live);
            assert_eq!(fmi2SetFMUstate(i.live, i.base), 0);
        }
    }
}

/// The parameters of the small plate (`small_mesh` on the defaults).
pub fn small_params() -> model::Params {
    model::with_mesh(SMALL_MESH)
}

/// The parameters a serialized FMU state carries, if it decodes.
pub fn params_of(blob: &[u8]) -> Option<model::Params> {
    let state = flexplate::slave::state::blob::decode_as::<model::Model>(blob).ok()?;
    Some(state.params().clone())
}

/// A well-framed blob (magic, version, GUID, length, checksum) around `payload`, so that the
/// fuzzer reaches the payload decoder and the state checks.
pub fn frame(payload: &[u8]) -> Vec<u8> {
    flexplate::slave::state::blob::frame_as::<model::Model>(payload)
}

/// Header length of a framed blob (before the payload).
pub fn header_len() -> usize {
    8 + 4 + 4 + model::GUID.len() + 8
}
