//! Shared by the fuzz targets: a logger for the C API and helpers to drive one instance.
#![allow(dead_code)]

use flexplate::fmi2::ffi::*;
use std::ffi::{CStr, CString, c_int, c_void};
use std::ptr::null;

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
    flexplate::variables::index_of(name).expect(name) as u32
}

/// A small mesh, so that each fuzz input runs in milliseconds.
pub fn small_mesh(c: fmi2Component) {
    let vrs = [vr("n_elements_length"), vr("n_elements_width")];
    let vals = [4, 2];
    unsafe { fmi2SetInteger(c, vrs.as_ptr(), 2, vals.as_ptr()) };
}

/// Instantiated, small mesh, spinning, initialized and stepped once.
pub fn running() -> fmi2Component {
    let c = instantiate(flexplate::fmi2::GUID, 1, false);
    assert!(!c.is_null());
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
        small_mesh(c);
        let w = 3.0;
        assert_eq!(fmi2SetReal(c, &vr("omega_2"), 1, &w), 0);
        assert_eq!(fmi2EnterInitializationMode(c), 0);
        assert_eq!(fmi2ExitInitializationMode(c), 0);
        assert_eq!(fmi2DoStep(c, 0.0, 0.01, 1), 0);
    }
    c
}

/// A well-framed blob (magic, version, GUID, length, checksum) around `payload`, so that the
/// fuzzer reaches the payload decoder and the state checks.
pub fn frame(payload: &[u8]) -> Vec<u8> {
    flexplate::fmi2::blob::frame(payload)
}

/// Header length of a framed blob (before the payload).
pub fn header_len() -> usize {
    8 + 4 + 4 + flexplate::fmi2::GUID.len() + 8
}
