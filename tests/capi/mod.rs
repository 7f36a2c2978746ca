//! A small in-process harness over the FMU's C API, the importer's view, with a logger that
//! records every message (and checks it comes as the argument of a "%s" format). Used by
//! tests/fmi/fmi_api.rs (the API itself) and the reliability tests (concurrency, validity
//! warnings) through `mod capi;`; not every test binary uses every helper.
#![allow(dead_code)]

use flexplate::fmi2::FMI2_CO_SIMULATION;
use flexplate::fmi2::ffi::*;
use flexplate::variables::flexplate::{self as plate, index_of};
use flexplate::variables::{Causality, ModelTable, flexspacecraft};
use std::ffi::{CStr, CString, c_int, c_void};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

pub const GUID: &str = flexplate::slave::flexplate::IDENTITY.guid;
pub const SPACECRAFT_GUID: &str = flexplate::slave::flexspacecraft::IDENTITY.guid;

pub const OK: c_int = 0;
pub const WARNING: c_int = 1;
pub const DISCARD: c_int = 2;
pub const ERROR: c_int = 3;
pub const FATAL: c_int = 4;

/// The instance name of [`Fmu::new`]; its '%' must reach the logger as data, never as a format.
pub const NAME: &str = "plate%s";

/// (status, category, message) of every logged message.
pub type Log = Mutex<Vec<(c_int, String, String)>>;

/// The logger, non-variadic: it reads the one argument our "%s" format announces.
unsafe extern "C" fn record(
    env: *mut c_void,
    _name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    message: fmi2String,
) {
    // SAFETY: env is the &Log of the Fmu that owns the instance; the strings are valid
    // NUL-terminated strings for the duration of the call.
    unsafe {
        let log = &*(env as *const Log);
        let format = CStr::from_ptr(format).to_string_lossy().into_owned();
        assert_eq!(
            format, "%s",
            "messages are passed as the argument of \"%s\""
        );
        let category = CStr::from_ptr(category).to_string_lossy().into_owned();
        let message = CStr::from_ptr(message).to_string_lossy().into_owned();
        log.lock().unwrap().push((status, category, message));
    }
}

type PlainLogger =
    unsafe extern "C" fn(*mut c_void, fmi2String, fmi2Status, fmi2String, fmi2String, fmi2String);

fn logger() -> fmi2CallbackLogger {
    // SAFETY: on x86-64 and AArch64 Linux a variadic call passes its first variadic argument
    // where a sixth fixed pointer argument goes, so `record` reads the message correctly.
    Some(unsafe {
        std::mem::transmute::<
            PlainLogger,
            unsafe extern "C" fn(*mut c_void, fmi2String, fmi2Status, fmi2String, fmi2String, ...),
        >(record)
    })
}

/// Callbacks whose logger records into `log` (which must outlive every use of them).
pub fn callbacks(log: &Log) -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: logger(),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: (log as *const Log).cast_mut().cast(),
    }
}

pub fn vr(name: &str) -> u32 {
    index_of(name).unwrap_or_else(|| panic!("no variable {name}")) as u32
}

/// A value reference of `table` by name.
pub fn vr_in(table: &ModelTable, name: &str) -> u32 {
    table
        .index_of(name)
        .unwrap_or_else(|| panic!("no variable {name} in {}", table.model_identifier)) as u32
}

/// One instance (of the model of `table`) and its log; freed on drop.
pub struct Fmu {
    pub c: fmi2Component,
    pub log: Box<Log>,
    pub table: &'static ModelTable,
}

// SAFETY: an instance may move between threads; it is used by one thread at a time.
unsafe impl Send for Fmu {}

impl Fmu {
    /// fmi2Instantiate with `name`, `fmu_type` and `guid`, logging on (all categories) or off
    /// (errors only). The component is NULL if refused; the log holds the messages either way.
    pub fn instantiate(
        name: &str,
        fmu_type: c_int,
        guid: &str,
        logging: bool,
    ) -> (fmi2Component, Box<Log>) {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let callbacks = callbacks(&log);
        let name = CString::new(name).unwrap();
        let guid = CString::new(guid).unwrap();
        // SAFETY: valid strings and callbacks; the log outlives the instance (Fmu owns both).
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                fmu_type,
                guid.as_ptr(),
                null(),
                &callbacks,
                0,
                logging as c_int,
            )
        };
        (c, log)
    }

    /// A Co-Simulation instance named [`NAME`] with the model's GUID; panics if refused.
    pub fn new(logging: bool) -> Fmu {
        Fmu::of(GUID, &plate::MODEL, logging)
    }

    /// A FlexSpacecraft instance named [`NAME`]; panics if refused.
    pub fn spacecraft(logging: bool) -> Fmu {
        Fmu::of(SPACECRAFT_GUID, &flexspacecraft::MODEL, logging)
    }

    /// A Co-Simulation instance of the model `table` (whose GUID is `guid`); panics if refused.
    pub fn of(guid: &str, table: &'static ModelTable, logging: bool) -> Fmu {
        let (c, log) = Fmu::instantiate(NAME, FMI2_CO_SIMULATION, guid, logging);
        assert!(
            !c.is_null(),
            "fmi2Instantiate failed: {:?}",
            log.lock().unwrap()
        );
        Fmu { c, log, table }
    }

    /// The value reference of `name` in this instance's model.
    pub fn vr(&self, name: &str) -> u32 {
        vr_in(self.table, name)
    }

    /// Experiment from 0 (no stop time), parameters and inputs set, initialized; returns the
    /// status of fmi2ExitInitializationMode.
    pub fn init(
        &self,
        reals: &[(&str, f64)],
        ints: &[(&str, i32)],
        bools: &[(&str, bool)],
    ) -> c_int {
        assert_eq!(self.setup(0.0, None), OK);
        for &(n, v) in reals {
            assert_eq!(self.set_real(n, v), OK, "{n}");
        }
        for &(n, v) in ints {
            assert_eq!(self.set_integer(n, v), OK, "{n}");
        }
        for &(n, v) in bools {
            assert_eq!(self.set_boolean(n, v), OK, "{n}");
        }
        assert_eq!(unsafe { fmi2EnterInitializationMode(self.c) }, OK);
        unsafe { fmi2ExitInitializationMode(self.c) }
    }

    /// A new instance (logging off) through [`Fmu::init`]; panics unless
    /// fmi2ExitInitializationMode returns fmi2OK.
    pub fn initialized(reals: &[(&str, f64)], ints: &[(&str, i32)], bools: &[(&str, bool)]) -> Fmu {
        let f = Fmu::new(false);
        assert_eq!(f.init(reals, ints, bools), OK, "{:?}", f.messages());
        f
    }

    /// fmi2SetupExperiment without tolerance, from `start`, with the stop time if given.
    pub fn setup(&self, start: f64, stop: Option<f64>) -> c_int {
        unsafe {
            fmi2SetupExperiment(
                self.c,
                0,
                0.0,
                start,
                stop.is_some() as c_int,
                stop.unwrap_or(0.0),
            )
        }
    }

    pub fn set_real(&self, name: &str, value: f64) -> c_int {
        unsafe { fmi2SetReal(self.c, &self.vr(name), 1, &value) }
    }

    pub fn set_integer(&self, name: &str, value: i32) -> c_int {
        unsafe { fmi2SetInteger(self.c, &self.vr(name), 1, &value) }
    }

    pub fn set_boolean(&self, name: &str, value: bool) -> c_int {
        unsafe { fmi2SetBoolean(self.c, &self.vr(name), 1, &(value as c_int)) }
    }

    /// The values of `names` in one fmi2GetReal call; panics unless it returns fmi2OK.
    pub fn get_reals(&self, names: &[&str]) -> Vec<f64> {
        let vrs: Vec<u32> = names.iter().map(|n| self.vr(n)).collect();
        let mut v = vec![f64::NAN; vrs.len()];
        let status = unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        assert_eq!(status, OK, "fmi2GetReal({names:?}): {:?}", self.messages());
        v
    }

    pub fn get_real(&self, name: &str) -> f64 {
        self.get_reals(&[name])[0]
    }

    pub fn step(&self, t: f64, h: f64) -> c_int {
        unsafe { fmi2DoStep(self.c, t, h, 1) }
    }

    /// A new FMU state from fmi2GetFMUstate; panics unless it returns fmi2OK and a state.
    pub fn get_state(&self) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(self.c, &mut s) }, OK);
        assert!(!s.is_null());
        s
    }

    /// The bytes of state `s` (fmi2SerializedFMUstateSize, fmi2SerializeFMUstate); panics
    /// unless both return fmi2OK.
    pub fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let mut size = 0usize;
        assert_eq!(
            unsafe { fmi2SerializedFMUstateSize(self.c, s, &mut size) },
            OK
        );
        let mut bytes = vec![0u8; size];
        let status =
            unsafe { fmi2SerializeFMUstate(self.c, s, bytes.as_mut_ptr().cast(), bytes.len()) };
        assert_eq!(status, OK);
        bytes
    }

    /// fmi2DeSerializeFMUstate of `bytes`: its status and the new state.
    pub fn deserialize(&self, bytes: &[u8]) -> (c_int, fmi2FMUstate) {
        let mut s: fmi2FMUstate = null_mut();
        let status =
            unsafe { fmi2DeSerializeFMUstate(self.c, bytes.as_ptr().cast(), bytes.len(), &mut s) };
        (status, s)
    }

    /// fmi2SetFMUstate.
    pub fn set_state(&self, s: fmi2FMUstate) -> c_int {
        unsafe { fmi2SetFMUstate(self.c, s) }
    }

    /// fmi2DeSerializeFMUstate then fmi2SetFMUstate of `bytes`; panics unless both return
    /// fmi2OK.
    pub fn set_serialized_state(&self, bytes: &[u8]) {
        let (status, s) = self.deserialize(bytes);
        assert_eq!(status, OK, "{:?}", self.messages());
        assert_eq!(self.set_state(s), OK, "{:?}", self.messages());
    }

    pub fn reset(&self) -> c_int {
        unsafe { fmi2Reset(self.c) }
    }

    /// fmi2SetRealInputDerivatives of (input, order, value) triples.
    pub fn set_input_derivatives(&self, derivatives: &[(&str, i32, f64)]) -> c_int {
        let vrs: Vec<u32> = derivatives.iter().map(|d| self.vr(d.0)).collect();
        let orders: Vec<c_int> = derivatives.iter().map(|d| d.1).collect();
        let values: Vec<f64> = derivatives.iter().map(|d| d.2).collect();
        unsafe {
            fmi2SetRealInputDerivatives(
                self.c,
                vrs.as_ptr(),
                vrs.len(),
                orders.as_ptr(),
                values.as_ptr(),
            )
        }
    }

    /// Panics unless the instance is in the error state of FMI 2.0 §4.2.4: setting an input,
    /// allowed in every stepping phase, is an illegal call there.
    pub fn assert_in_error_state(&self) {
        let mut rows = self.table.variables.iter();
        let input = rows
            .find(|v| v.causality == Causality::Input)
            .expect("an input");
        assert_eq!(self.set_real(input.name, 0.0), ERROR);
        let msg = self.last_message();
        assert!(
            msg.contains("fmi2SetReal: illegal call sequence (the instance is in Error"),
            "{msg}"
        );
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

    /// Messages logged with `status`.
    pub fn with_status(&self, status: c_int) -> Vec<(String, String)> {
        self.messages()
            .into_iter()
            .filter(|m| m.0 == status)
            .map(|m| (m.1, m.2))
            .collect()
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

/// Serialized FlexSpacecraft states that a restore must refuse, each named: `bytes` (a state
/// saved while stepping) with a NaN in a plate's state or an unusable factorization reference,
/// serialized again as the FMU serializes (so the checksum is valid: only the restore's own
/// checks of the plates' states can refuse them).
pub fn bad_spacecraft_states(bytes: &[u8]) -> Vec<(&'static str, Vec<u8>)> {
    use flexplate::slave::state::blob;
    use flexplate::spacecraft::{Spacecraft, SpacecraftSnapshot};
    type Edit = fn(&mut SpacecraftSnapshot);
    let edits: [(&str, Edit); 4] = [
        ("a NaN displacement of plate 1", |s| {
            s.plates[0].0.d[3] = f64::NAN
        }),
        ("a NaN velocity of plate 2", |s| {
            s.plates[1].0.v[0] = f64::NAN
        }),
        ("a negative factorization step of plate 1", |s| {
            s.plates[0].1.reference.as_mut().expect("factored").h = -0.01
        }),
        ("a NaN factorization step of plate 2", |s| {
            s.plates[1].1.reference.as_mut().expect("factored").h = f64::NAN
        }),
    ];
    edits
        .into_iter()
        .map(|(what, edit)| {
            let mut state = blob::decode_as::<Spacecraft>(bytes).expect("a FlexSpacecraft state");
            edit(state.model_mut().expect("saved while stepping"));
            let edited = blob::encode(&state).expect("serializes");
            // The edit is in the blob and the blob is well formed: the decoder accepts it.
            let decoded = blob::decode_as::<Spacecraft>(&edited).expect("a valid checksum");
            assert_ne!(edited, bytes, "{what}");
            assert!(decoded.model().is_some(), "{what}");
            (what, edited)
        })
        .collect()
}
