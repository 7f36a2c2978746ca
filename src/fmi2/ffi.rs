//! The C ABI of FMI 2.0: every `fmi2*` symbol (with `fmi3/ffi.rs` and `abi.rs` the crate's
//! only unsafe code).
//!
//! Each exported function is one forward through `guard`: a NULL component returns
//! fmi2Error; otherwise [`Instance::call`] checks the phase, catches panics and turns a
//! [`Fault`](crate::slave::Fault) into a logged status. The body calls the slave directly
//! (`i.slave`) where FMI 2 adds nothing, the instance where it does (types, status
//! inquiries, refusals). Pointers become slices by `abi::input` and `abi::output`, which accept
//! (NULL, 0) and refuse NULL (or misaligned) pointers when n > 0. FMU states are opaque
//! tokens owned by the instance, never dereferenced.
//!
//! The safety contract with the importer is the standard's: a non-NULL fmi2Component came
//! from fmi2Instantiate and is not yet freed, one instance is used by one thread at a time,
//! and array arguments hold at least the number of elements passed with them.

#![allow(non_camel_case_types, non_snake_case, clippy::missing_safety_doc)]

use super::{Call, Instance, Status};
use crate::abi::{
    self, c_string, escape_hashes, handle, input, out_ref, output, string, strings, token,
};
use crate::slave::CallResult;
use crate::slave::log::{Category, LogSink, Logger, Severity};
use std::ffi::{c_char, c_int, c_uint, c_void};

pub type fmi2Component = *mut c_void;
pub type fmi2ComponentEnvironment = *mut c_void;
pub type fmi2FMUstate = *mut c_void;
pub type fmi2ValueReference = c_uint;
pub type fmi2Real = f64;
pub type fmi2Integer = c_int;
pub type fmi2Boolean = c_int;
pub type fmi2Char = c_char;
pub type fmi2String = *const fmi2Char;
pub type fmi2Byte = c_char;
pub type fmi2Status = c_int;
pub type fmi2Type = c_int;
pub type fmi2StatusKind = c_int;

pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        ...
    ),
>;
pub type fmi2CallbackAllocateMemory = Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>;
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(*mut c_void)>;
pub type fmi2StepFinished = Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status)>;

#[repr(C)]
pub struct fmi2CallbackFunctions {
    pub logger: fmi2CallbackLogger,
    pub allocateMemory: fmi2CallbackAllocateMemory,
    pub freeMemory: fmi2CallbackFreeMemory,
    pub stepFinished: fmi2StepFinished,
    pub componentEnvironment: fmi2ComponentEnvironment,
}

#[repr(C)]
pub struct fmi2EventInfo {
    pub newDiscreteStatesNeeded: fmi2Boolean,
    pub terminateSimulation: fmi2Boolean,
    pub nominalsOfContinuousStatesChanged: fmi2Boolean,
    pub valuesOfContinuousStatesChanged: fmi2Boolean,
    pub nextEventTimeDefined: fmi2Boolean,
    pub nextEventTime: fmi2Real,
}

const ERROR: fmi2Status = Status::Error as fmi2Status;

/// The one guard of every function that takes an instance.
unsafe fn guard<S: Into<Status>>(
    c: fmi2Component,
    call: Call,
    body: impl FnOnce(&mut Instance) -> CallResult<S>,
) -> fmi2Status {
    // SAFETY: a non-NULL component is the Box<Instance> of fmi2Instantiate, not yet freed, and
    // used by one thread at a time (FMI 2.0 §2.1.5), so this is the only reference.
    unsafe {
        abi::with_instance(c, ERROR, |i: &mut Instance| {
            i.call(call, body) as fmi2Status
        })
    }
}

/// Wraps the importer's logger: format "%s" with the message as its argument, so a '%' in
/// a message is printed, never interpreted.
fn sink(name: &str, functions: &fmi2CallbackFunctions) -> LogSink {
    let (logger, env) = (functions.logger, functions.componentEnvironment);
    let name = c_string(name);
    Box::new(move |severity, category, message| {
        if let Some(logger) = logger {
            let (category, message) = (c_string(category), c_string(&escape_hashes(message)));
            // SAFETY: the importer's logger accepts (env, instanceName, status, category,
            // format, ...) with a printf format; "%s" consumes exactly the one string passed.
            unsafe {
                logger(
                    env,
                    name.as_ptr(),
                    severity as fmi2Status,
                    category.as_ptr(),
                    c"%s".as_ptr(),
                    message.as_ptr(),
                )
            }
        }
    })
}

// ---- functions without an instance ---------------------------------------------------------

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    // SAFETY: the importer's arguments meet `instantiate_guarded`'s contract: a non-NULL
    // callback struct is valid for the call and its members for the instance's lifetime
    // (FMI 2.0 §2.1.5), and the strings are NUL-terminated or NULL.
    unsafe {
        instantiate_guarded(instanceName, functions, || {
            let (name, guid, resources) = (
                string(instanceName),
                string(fmuGUID),
                string(fmuResourceLocation),
            );
            let functions = functions.as_ref()?;
            let logger = Logger::new(
                sink(name.as_deref().unwrap_or("(NULL)"), functions),
                loggingOn != 0,
            );
            let Some(name) = name else {
                logger.log(Severity::Error, "fmi2Instantiate: instanceName is NULL");
                return None;
            };
            let guid = guid.unwrap_or_default();
            Instance::new(&name, fmuType, &guid, resources.as_deref(), logger).ok()
        })
    }
}

/// Runs `make` behind `catch_unwind`: the new instance boxed, or NULL. A panic is logged
/// through the callbacks' logger (if one was given) before NULL is returned. Public only
/// for tests/fmi/fmi_api.rs, which makes `make` panic.
///
/// Safety: `functions` is NULL or valid for the duration of the call and its members for
/// the instance's lifetime (FMI 2.0 §2.1.5); `instanceName` is NULL or NUL-terminated.
#[doc(hidden)]
pub unsafe fn instantiate_guarded(
    instanceName: fmi2String,
    functions: *const fmi2CallbackFunctions,
    make: impl FnOnce() -> Option<Instance>,
) -> fmi2Component {
    abi::boxed(make).unwrap_or_else(|panic| {
        let message = format!("fmi2Instantiate: internal error: {panic}");
        let _ = std::panic::catch_unwind(|| {
            // SAFETY: as promised by the caller.
            let (name, functions) = unsafe { (string(instanceName), functions.as_ref()) };
            if let Some(functions) = functions {
                sink(name.as_deref().unwrap_or("(NULL)"), functions)(
                    Severity::Fatal,
                    Category::StatusFatal.name(),
                    &message,
                );
            }
        });
        std::ptr::null_mut()
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    // SAFETY: c is NULL or the Box<Instance> of fmi2Instantiate, freed exactly once (FMI 2.0
    // §2.1.5).
    unsafe { abi::free::<Instance>(c) }
}

// ---- common functions ----------------------------------------------------------------------

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    // SAFETY: see `guard` and `strings`.
    unsafe {
        guard(c, Call::SetDebugLogging, |i| {
            let names = strings(categories, nCategories)?;
            let names: Vec<&str> = names.iter().map(String::as_str).collect();
            i.slave.set_debug_logging(loggingOn != 0, &names)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    let tolerance = (toleranceDefined != 0).then_some(tolerance);
    let stop = (stopTimeDefined != 0).then_some(stopTime);
    // SAFETY: see `guard`.
    unsafe {
        guard(c, Call::SetupExperiment, |i| {
            i.slave.setup_experiment(tolerance, startTime, stop)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: see `guard`.
    unsafe {
        guard(c, Call::EnterInitializationMode, |i| {
            i.slave.enter_initialization_mode()
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: see `guard`.
    unsafe {
        guard(c, Call::ExitInitializationMode, |i| {
            i.slave.exit_initialization_mode()
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    // SAFETY: see `guard`.
    unsafe { guard(c, Call::Terminate, |i| i.slave.terminate()) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    // SAFETY: see `guard`.
    unsafe { guard(c, Call::Reset, |i| i.slave.reset()) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: see `guard`, `input` and `output`.
    unsafe {
        guard(c, Call::GetReal, |i| {
            i.get_real(input(vr, nvr, "vr[]")?, output(value, nvr, "value[]")?)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: see `guard`, `input` and `output`.
    unsafe {
        guard(c, Call::GetInteger, |i| {
            i.get_integer(input(vr, nvr, "vr[]")?, output(value, nvr, "value[]")?)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: see `guard`, `input` and `output`.
    unsafe {
        guard(c, Call::GetBoolean, |i| {
            i.get_boolean(input(vr, nvr, "vr[]")?, output(value, nvr, "value[]")?)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: see `guard`, `input` and `output` (no String variable exists: nothing is written).
    unsafe {
        guard(c, Call::GetString, |i| {
            i.get_string(input(vr, nvr, "vr[]")?)
                .and(output(value, nvr, "value[]").map(|_| Status::Ok))
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: see `guard` and `input`.
    unsafe {
        guard(c, Call::SetReal, |i| {
            i.set_real(input(vr, nvr, "vr[]")?, input(value, nvr, "value[]")?)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    // SAFETY: see `guard` and `input`.
    unsafe {
        guard(c, Call::SetInteger, |i| {
            i.set_integer(input(vr, nvr, "vr[]")?, input(value, nvr, "value[]")?)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    // SAFETY: see `guard` and `input`.
    unsafe {
        guard(c, Call::SetBoolean, |i| {
            i.set_boolean(input(vr, nvr, "vr[]")?, input(value, nvr, "value[]")?)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    // SAFETY: see `guard` and `input` (no String variable exists: nothing is read).
    unsafe {
        guard(c, Call::SetString, |i| {
            input(value, nvr, "value[]").and_then(|_| i.set_string(input(vr, nvr, "vr[]")?))
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: see `guard` and `out_ref`.
    unsafe {
        guard(c, Call::GetFMUstate, |i| {
            let s = out_ref(FMUstate, "FMUstate")?;
            *s = handle(i.slave.get_state(token(*s))?);
            Ok(Status::Ok)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    // SAFETY: see `guard`; the state is a token, not dereferenced.
    unsafe { guard(c, Call::SetFMUstate, |i| i.slave.set_state(token(FMUstate))) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: see `guard` and `out_ref`.
    unsafe {
        guard(c, Call::FreeFMUstate, |i| {
            // fmi2FreeFMUstate(c, NULL) is ignored, like a NULL handle.
            if FMUstate.is_null() {
                return Ok(Status::Ok);
            }
            let s = out_ref(FMUstate, "FMUstate")?;
            i.slave.free_state(token(*s))?;
            *s = std::ptr::null_mut();
            Ok(Status::Ok)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    // SAFETY: see `guard` and `out_ref`.
    unsafe {
        guard(c, Call::SerializedFMUstateSize, |i| {
            *out_ref(size, "size")? = i.slave.serialized_state_size(token(FMUstate))?;
            Ok(Status::Ok)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    // SAFETY: see `guard` and `output`.
    unsafe {
        guard(c, Call::SerializeFMUstate, |i| {
            i.slave.serialize_state(
                token(FMUstate),
                output(serializedState.cast::<u8>(), size, "serializedState[]")?,
            )
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: see `guard`, `input` and `out_ref`.
    unsafe {
        guard(c, Call::DeSerializeFMUstate, |i| {
            let s = out_ref(FMUstate, "FMUstate")?;
            *s = handle(i.slave.deserialize_state(
                input(serializedState.cast::<u8>(), size, "serializedState[]")?,
                token(*s),
            )?);
            Ok(Status::Ok)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: see `guard`, `input` and `output`.
    unsafe {
        guard(c, Call::GetDirectionalDerivative, |i| {
            i.slave.directional_derivative(
                input(vUnknown_ref, nUnknown, "vUnknown_ref[]")?,
                input(vKnown_ref, nKnown, "vKnown_ref[]")?,
                input(dvKnown, nKnown, "dvKnown[]")?,
                output(dvUnknown, nUnknown, "dvUnknown[]")?,
            )
        })
    }
}

// ---- Co-Simulation -------------------------------------------------------------------------

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: see `guard` and `input`.
    unsafe {
        guard(c, Call::SetRealInputDerivatives, |i| {
            i.set_real_input_derivatives(
                input(vr, nvr, "vr[]")?,
                input(order, nvr, "order[]")?,
                input(value, nvr, "value[]")?,
            )
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: see `guard`; no argument is read.
    unsafe {
        guard(
            c,
            Call::GetRealOutputDerivatives,
            Instance::get_real_output_derivatives,
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    // SAFETY: see `guard`.
    unsafe {
        guard(c, Call::DoStep, |i| {
            i.slave
                .do_step(currentCommunicationPoint, communicationStepSize)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    // SAFETY: see `guard`.
    unsafe { guard(c, Call::CancelStep, Instance::cancel_step) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2Status,
) -> fmi2Status {
    // SAFETY: see `guard`; nothing is written.
    unsafe { guard(c, Call::GetStatus, |i| i.get_status(s)) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: see `guard` and `out_ref`.
    unsafe {
        guard(c, Call::GetRealStatus, |i| {
            i.get_real_status(s, out_ref(value, "value")?)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: see `guard`; nothing is written.
    unsafe { guard(c, Call::GetIntegerStatus, |i| i.get_status(s)) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: see `guard` and `out_ref`.
    unsafe {
        guard(c, Call::GetBooleanStatus, |i| {
            i.get_boolean_status(s, out_ref(value, "value")?)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: see `guard`; nothing is written.
    unsafe { guard(c, Call::GetStringStatus, |i| i.get_status(s)) }
}

// ---- Model Exchange: refused with a message ------------------------------------------------

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: see `guard`.
    unsafe {
        guard(
            c,
            Call::ModelExchange("EnterEventMode"),
            Instance::model_exchange,
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2NewDiscreteStates(
    c: fmi2Component,
    _eventInfo: *mut fmi2EventInfo,
) -> fmi2Status {
    // SAFETY: see `guard`; nothing is written.
    unsafe {
        guard(
            c,
            Call::ModelExchange("NewDiscreteStates"),
            Instance::model_exchange,
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: see `guard`.
    unsafe {
        guard(
            c,
            Call::ModelExchange("EnterContinuousTimeMode"),
            Instance::model_exchange,
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: fmi2Component,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    _enterEventMode: *mut fmi2Boolean,
    _terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: see `guard`; nothing is written.
    unsafe {
        guard(
            c,
            Call::ModelExchange("CompletedIntegratorStep"),
            Instance::model_exchange,
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, _time: fmi2Real) -> fmi2Status {
    // SAFETY: see `guard`.
    unsafe { guard(c, Call::ModelExchange("SetTime"), Instance::model_exchange) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: fmi2Component,
    _x: *const fmi2Real,
    _nx: usize,
) -> fmi2Status {
    // SAFETY: see `guard`; nothing is read.
    unsafe {
        guard(
            c,
            Call::ModelExchange("SetContinuousStates"),
            Instance::model_exchange,
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDerivatives(
    c: fmi2Component,
    _derivatives: *mut fmi2Real,
    _nx: usize,
) -> fmi2Status {
    // SAFETY: see `guard`; nothing is written.
    unsafe {
        guard(
            c,
            Call::ModelExchange("GetDerivatives"),
            Instance::model_exchange,
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetEventIndicators(
    c: fmi2Component,
    _eventIndicators: *mut fmi2Real,
    _ni: usize,
) -> fmi2Status {
    // SAFETY: see `guard`; nothing is written.
    unsafe {
        guard(
            c,
            Call::ModelExchange("GetEventIndicators"),
            Instance::model_exchange,
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetContinuousStates(
    c: fmi2Component,
    _x: *mut fmi2Real,
    _nx: usize,
) -> fmi2Status {
    // SAFETY: see `guard`; nothing is written.
    unsafe {
        guard(
            c,
            Call::ModelExchange("GetContinuousStates"),
            Instance::model_exchange,
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: fmi2Component,
    _x_nominal: *mut fmi2Real,
    _nx: usize,
) -> fmi2Status {
    // SAFETY: see `guard`; nothing is written.
    unsafe {
        guard(
            c,
            Call::ModelExchange("GetNominalsOfContinuousStates"),
            Instance::model_exchange,
        )
    }
}
