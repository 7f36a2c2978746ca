//! A small in-process harness over the FMI 3.0 C API (the importer's view), with a logMessage
//! callback that records every message. Used by tests/fmi/fmi3_api.rs.
#![allow(dead_code)]

use flexplate::fmi3::ffi::*;
use flexplate::slave::flexplate::IDENTITY as PLATE;
use flexplate::slave::flexspacecraft::IDENTITY as SPACECRAFT;
use flexplate::variables::flexplate::{self as plate, index_of};
use flexplate::variables::{ModelTable, flexspacecraft};
use std::ffi::{CStr, CString, c_int, c_void};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

pub const OK: c_int = 0;
pub const WARNING: c_int = 1;
pub const DISCARD: c_int = 2;
pub const ERROR: c_int = 3;
pub const FATAL: c_int = 4;

/// (status, category, message) of every logged message.
pub type Log = Mutex<Vec<(c_int, String, String)>>;

unsafe extern "C" fn record(
    env: *mut c_void,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    // SAFETY: env is the &Log of the Fmu3 that owns the instance; the strings are valid
    // NUL-terminated strings for the duration of the call.
    unsafe {
        let log = &*(env as *const Log);
        let category = CStr::from_ptr(category).to_string_lossy().into_owned();
        let message = CStr::from_ptr(message).to_string_lossy().into_owned();
        log.lock().unwrap().push((status, category, message));
    }
}

pub fn vr(name: &str) -> u32 {
    index_of(name).unwrap_or_else(|| panic!("no variable {name}")) as u32
}

/// One instance (of the model of `table`) and its log; freed on drop.
pub struct Fmu3 {
    pub c: fmi3Instance,
    pub log: Box<Log>,
    pub table: &'static ModelTable,
}

impl Fmu3 {
    /// fmi3InstantiateCoSimulation; the instance is NULL if refused, the log holds why.
    pub fn instantiate(name: &str, token: &str, event_mode_used: bool) -> (fmi3Instance, Box<Log>) {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let name = CString::new(name).unwrap();
        let token = CString::new(token).unwrap();
        // SAFETY: valid strings and callback; the log outlives the instance (Fmu3 owns both).
        let c = unsafe {
            fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                null(),
                0,
                0,
                event_mode_used as u8,
                0,
                null(),
                0,
                (&*log as *const Log).cast_mut().cast(),
                Some(record),
                None,
            )
        };
        (c, log)
    }

    pub fn new() -> Fmu3 {
        Fmu3::of("plate#1", PLATE.instantiation_token, &plate::MODEL)
    }

    /// A FlexSpacecraft instance.
    pub fn spacecraft() -> Fmu3 {
        Fmu3::of(
            "spacecraft#1",
            SPACECRAFT.instantiation_token,
            &flexspacecraft::MODEL,
        )
    }

    /// An instance of the model `table` (whose token is `token`); panics if refused.
    pub fn of(name: &str, token: &str, table: &'static ModelTable) -> Fmu3 {
        let (c, log) = Fmu3::instantiate(name, token, false);
        assert!(!c.is_null(), "{:?}", log.lock().unwrap());
        Fmu3 { c, log, table }
    }

    /// The value reference of `name` in this instance's model.
    pub fn vr(&self, name: &str) -> u32 {
        let row = self.table.index_of(name);
        row.unwrap_or_else(|| panic!("no variable {name}")) as u32
    }

    /// Through initialization from t = 0 with Float64 parameters; the status of
    /// fmi3ExitInitializationMode.
    pub fn init(&self, reals: &[(&str, f64)]) -> c_int {
        assert_eq!(
            unsafe { fmi3EnterInitializationMode(self.c, 0, 0.0, 0.0, 0, 0.0) },
            OK
        );
        for &(n, v) in reals {
            assert_eq!(self.set_float64(n, v), OK, "{n}");
        }
        unsafe { fmi3ExitInitializationMode(self.c) }
    }

    pub fn set_float64(&self, name: &str, value: f64) -> c_int {
        unsafe { fmi3SetFloat64(self.c, &self.vr(name), 1, &value, 1) }
    }

    pub fn get_float64s(&self, vrs: &[u32]) -> Vec<f64> {
        let mut v = vec![f64::NAN; vrs.len()];
        let status =
            unsafe { fmi3GetFloat64(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), v.len()) };
        assert_eq!(status, OK, "{:?}", self.messages());
        v
    }

    /// fmi3DoStep: (status, lastSuccessfulTime, NaN if not written), checking the event flags
    /// stay false.
    pub fn step(&self, t: f64, h: f64) -> (c_int, f64) {
        let (mut event, mut terminate, mut early, mut last) = (9u8, 9u8, 9u8, f64::NAN);
        let status = unsafe {
            fmi3DoStep(
                self.c,
                t,
                h,
                1,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        };
        // Written whenever the step ran (also when it failed); never true.
        if !last.is_nan() {
            assert_eq!((event, terminate, early), (0, 0, 0));
        }
        (status, last)
    }

    pub fn get_state(&self) -> fmi3FMUState {
        let mut s: fmi3FMUState = null_mut();
        assert_eq!(unsafe { fmi3GetFMUState(self.c, &mut s) }, OK);
        assert!(!s.is_null());
        s
    }

    pub fn serialize(&self, s: fmi3FMUState) -> Vec<u8> {
        let mut size = 0usize;
        assert_eq!(
            unsafe { fmi3SerializedFMUStateSize(self.c, s, &mut size) },
            OK
        );
        let mut bytes = vec![0u8; size];
        let status = unsafe { fmi3SerializeFMUState(self.c, s, bytes.as_mut_ptr(), bytes.len()) };
        assert_eq!(status, OK);
        bytes
    }

    pub fn deserialize(&self, bytes: &[u8]) -> (c_int, fmi3FMUState) {
        let mut s: fmi3FMUState = null_mut();
        let status =
            unsafe { fmi3DeserializeFMUState(self.c, bytes.as_ptr(), bytes.len(), &mut s) };
        (status, s)
    }

    pub fn messages(&self) -> Vec<(c_int, String, String)> {
        self.log.lock().unwrap().clone()
    }

    pub fn last_message(&self) -> String {
        self.messages()
            .last()
            .map(|m| m.2.clone())
            .unwrap_or_default()
    }
}

impl Drop for Fmu3 {
    fn drop(&mut self) {
        unsafe { fmi3FreeInstance(self.c) };
    }
}
