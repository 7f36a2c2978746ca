//! The C ABI of FMI 3.0: every `fmi3*` symbol of `fmi3Functions.h` (v3.0.2), beside the fmi2
//! ones in the same library.
//!
//! Each exported function is one forward through `guard`: a NULL instance returns fmi3Error;
//! otherwise [`Instance::call`] checks the state, catches panics and turns a
//! [`Fault`](crate::slave::Fault) into a logged status. The body calls the slave directly
//! (`i.slave`) where FMI 3 adds nothing, the instance where it does. Pointers become slices by
//! `abi::input` and `abi::output`, which accept (NULL, 0) and refuse NULL (or misaligned)
//! pointers when n > 0. FMU states are opaque tokens owned by the instance, never
//! dereferenced. `fmi3Boolean` is C's `bool`; it is read as a byte (any non-zero byte is
//! true), so a malformed bool from the importer is never undefined behaviour.
//!
//! The safety contract with the importer is the standard's: a non-NULL fmi3Instance came from
//! fmi3InstantiateCoSimulation and is not yet freed, one instance is used by one thread at a
//! time, and array arguments hold at least the number of elements passed with them.

#![allow(non_camel_case_types, non_snake_case, clippy::missing_safety_doc)]

use super::{Call, Instance, Refusal, Requests, Status, Type, co_simulation_only};
use crate::abi::{
    self, c_string, escape_hashes, handle, input, out_ref, output, string, strings, token,
};
use crate::slave::CallResult;
use crate::slave::log::{Category, LogSink, Logger, Severity};
use std::ffi::{c_char, c_int, c_void};

pub type fmi3Instance = *mut c_void;
pub type fmi3InstanceEnvironment = *mut c_void;
pub type fmi3FMUState = *mut c_void;
pub type fmi3ValueReference = u32;
pub type fmi3Float32 = f32;
pub type fmi3Float64 = f64;
pub type fmi3Int8 = i8;
pub type fmi3UInt8 = u8;
pub type fmi3Int16 = i16;
pub type fmi3UInt16 = u16;
pub type fmi3Int32 = i32;
pub type fmi3UInt32 = u32;
pub type fmi3Int64 = i64;
pub type fmi3UInt64 = u64;
/// C `bool`, one byte.
pub type fmi3Boolean = u8;
pub type fmi3Char = c_char;
pub type fmi3String = *const fmi3Char;
pub type fmi3Byte = u8;
pub type fmi3Binary = *const fmi3Byte;
/// C `bool`, one byte.
pub type fmi3Clock = u8;
pub type fmi3Status = c_int;
pub type fmi3DependencyKind = c_int;
pub type fmi3IntervalQualifier = c_int;

pub type fmi3LogMessageCallback =
    Option<unsafe extern "C" fn(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String)>;
pub type fmi3IntermediateUpdateCallback = Option<
    unsafe extern "C" fn(
        fmi3InstanceEnvironment,
        fmi3Float64,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        *mut fmi3Boolean,
        *mut fmi3Float64,
    ),
>;
pub type fmi3ClockUpdateCallback = Option<unsafe extern "C" fn(fmi3InstanceEnvironment)>;
pub type fmi3LockPreemptionCallback = Option<unsafe extern "C" fn()>;
pub type fmi3UnlockPreemptionCallback = Option<unsafe extern "C" fn()>;

const ERROR: fmi3Status = Status::Error as fmi3Status;

/// The one guard of every function that takes an instance.
unsafe fn guard<S: Into<Status>>(
    instance: fmi3Instance,
    call: Call,
    body: impl FnOnce(&mut Instance) -> CallResult<S>,
) -> fmi3Status {
    // SAFETY: a non-NULL instance is the Box<Instance> of fmi3InstantiateCoSimulation, not yet
    // freed, and used by one thread at a time (FMI 3.0 §2.1.4), so this is the only reference.
    unsafe {
        abi::with_instance(instance, ERROR, |i: &mut Instance| {
            i.call(call, body) as fmi3Status
        })
    }
}

/// Writes `value` to `p` unless it is NULL (the optional results of fmi3DoStep).
unsafe fn put<T>(p: *mut T, value: T) {
    if !p.is_null() && p.is_aligned() {
        // SAFETY: non-NULL and aligned, and the importer passes a writable T.
        unsafe { p.write(value) }
    }
}

/// Wraps the importer's logMessage: '#' written '##' ('#' starts a value-reference escape,
/// FMI 3.0 §2.3.1). No format string: the message is passed as is.
fn sink(logger: fmi3LogMessageCallback, env: fmi3InstanceEnvironment) -> LogSink {
    Box::new(move |severity, category, message| {
        if let Some(logger) = logger {
            let category = c_string(category);
            let message = c_string(&escape_hashes(message));
            // SAFETY: the importer's logMessage takes (instanceEnvironment, status, category,
            // message) with NUL-terminated strings valid for the duration of the call.
            unsafe {
                logger(
                    env,
                    severity as fmi3Status,
                    category.as_ptr(),
                    message.as_ptr(),
                )
            }
        }
    })
}

/// Logs an error through `logger` outside any instance (a refused instantiation).
fn log_refusal(logger: fmi3LogMessageCallback, env: fmi3InstanceEnvironment, message: &str) {
    let _ = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        sink(logger, env)(Severity::Error, Category::StatusError.name(), message)
    }));
}

// ---- functions without an instance ---------------------------------------------------------

#[unsafe(no_mangle)]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    earlyReturnAllowed: fmi3Boolean,
    _requiredIntermediateVariables: *const fmi3ValueReference,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let make = || {
        // SAFETY: the strings are NUL-terminated or NULL (FMI 3.0 §2.3.1).
        let (name, token, resources) = unsafe {
            (
                string(instanceName),
                string(instantiationToken),
                string(resourcePath),
            )
        };
        let logger = Logger::new(sink(logMessage, instanceEnvironment), loggingOn != 0);
        let requests = Requests {
            event_mode_used: eventModeUsed != 0,
            early_return_allowed: earlyReturnAllowed != 0,
            n_required_intermediate_variables: nRequiredIntermediateVariables,
        };
        Instance::new(
            name.as_deref(),
            token.as_deref(),
            resources.as_deref(),
            requests,
            logger,
        )
        .ok()
    };
    abi::boxed(make).unwrap_or_else(|panic| {
        let message = format!("fmi3InstantiateCoSimulation: internal error: {panic}");
        log_refusal(logMessage, instanceEnvironment, &message);
        std::ptr::null_mut()
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    _instanceName: fmi3String,
    instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    _loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    // SAFETY: the token is NUL-terminated or NULL (FMI 3.0 §2.3.1).
    let token = unsafe { string(instantiationToken) };
    let message = co_simulation_only(
        "fmi3InstantiateModelExchange",
        token.as_deref(),
        "ModelExchange",
    );
    log_refusal(logMessage, instanceEnvironment, &message);
    std::ptr::null_mut()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    _instanceName: fmi3String,
    instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    _loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _clockUpdate: fmi3ClockUpdateCallback,
    _lockPreemption: fmi3LockPreemptionCallback,
    _unlockPreemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    // SAFETY: the token is NUL-terminated or NULL (FMI 3.0 §2.3.1).
    let token = unsafe { string(instantiationToken) };
    let message = co_simulation_only(
        "fmi3InstantiateScheduledExecution",
        token.as_deref(),
        "ScheduledExecution",
    );
    log_refusal(logMessage, instanceEnvironment, &message);
    std::ptr::null_mut()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    // SAFETY: instance is NULL or the Box<Instance> of fmi3InstantiateCoSimulation, freed
    // exactly once.
    unsafe { abi::free::<Instance>(instance) }
}

// ---- common functions ----------------------------------------------------------------------

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: fmi3Instance,
    loggingOn: fmi3Boolean,
    nCategories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    // SAFETY: see `guard` and `strings`.
    unsafe {
        guard(instance, Call::SetDebugLogging, |i| {
            let names = strings(categories, nCategories)?;
            let names: Vec<&str> = names.iter().map(String::as_str).collect();
            i.set_debug_logging(loggingOn != 0, &names)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: fmi3Instance,
    toleranceDefined: fmi3Boolean,
    tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    let tolerance = (toleranceDefined != 0).then_some(tolerance);
    let stop = (stopTimeDefined != 0).then_some(stopTime);
    // SAFETY: see `guard`.
    unsafe {
        guard(instance, Call::EnterInitializationMode, |i| {
            i.enter_initialization_mode(tolerance, startTime, stop)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: see `guard`.
    unsafe {
        guard(
            instance,
            Call::ExitInitializationMode,
            Instance::exit_initialization_mode,
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: see `guard`.
    unsafe { guard(instance, Call::Terminate, Instance::terminate) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: see `guard`.
    unsafe {
        guard(
            instance,
            Call::EnterConfigurationMode,
            Instance::enter_configuration_mode,
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ExitConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: see `guard`.
    unsafe {
        guard(
            instance,
            Call::ExitConfigurationMode,
            Instance::exit_configuration_mode,
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: see `guard`.
    unsafe { guard(instance, Call::Reset, Instance::reset) }
}

// ---- getting and setting variable values ---------------------------------------------------

/// fmi3Get{T} and fmi3Set{T} of a type whose values pass to the instance as they are: the
/// arrays become slices and `Instance::$getter` / `$setter` take them.
macro_rules! typed_values {
    ($get:ident, $set:ident, $t:ty, $name:literal, $getter:ident, $setter:ident) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $get(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: *mut $t,
            nValues: usize,
        ) -> fmi3Status {
            // SAFETY: see `guard`, `input` and `output`.
            unsafe {
                guard(instance, Call::Get($name), |i| {
                    i.$getter(
                        input(valueReferences, nValueReferences, "valueReferences[]")?,
                        output(values, nValues, "values[]")?,
                    )
                })
            }
        }

        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $set(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: *const $t,
            nValues: usize,
        ) -> fmi3Status {
            // SAFETY: see `guard` and `input`.
            unsafe {
                guard(instance, Call::Set($name), |i| {
                    i.$setter(
                        input(valueReferences, nValueReferences, "valueReferences[]")?,
                        input(values, nValues, "values[]")?,
                    )
                })
            }
        }
    };
}

typed_values!(
    fmi3GetFloat64,
    fmi3SetFloat64,
    fmi3Float64,
    "Float64",
    get_float64,
    set_float64
);
typed_values!(
    fmi3GetInt32,
    fmi3SetInt32,
    fmi3Int32,
    "Int32",
    get_int32,
    set_int32
);
typed_values!(
    fmi3GetUInt64,
    fmi3SetUInt64,
    fmi3UInt64,
    "UInt64",
    get_uint64,
    set_uint64
);
// Enumerations (and nothing else) are Int64 here.
typed_values!(
    fmi3GetInt64,
    fmi3SetInt64,
    fmi3Int64,
    "Int64",
    get_int64,
    set_int64
);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    // SAFETY: see `guard`, `input` and `output`.
    unsafe {
        guard(instance, Call::Get("Boolean"), |i| {
            let out = output(values, nValues, "values[]")?;
            let mut b = vec![false; out.len()];
            let status = i.get_boolean(
                input(valueReferences, nValueReferences, "valueReferences[]")?,
                &mut b,
            )?;
            for (o, b) in out.iter_mut().zip(b) {
                *o = b as fmi3Boolean;
            }
            Ok(status)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    // SAFETY: see `guard` and `input`.
    unsafe {
        guard(instance, Call::Set("Boolean"), |i| {
            let b: Vec<bool> = input(values, nValues, "values[]")?
                .iter()
                .map(|&v| v != 0)
                .collect();
            i.set_boolean(
                input(valueReferences, nValueReferences, "valueReferences[]")?,
                &b,
            )
        })
    }
}

/// fmi3Get{T} and fmi3Set{T} of a type no variable has: (NULL, 0) is fine, any value
/// reference is refused naming its type. The values are neither read nor written.
macro_rules! no_variables {
    ($get:ident, $set:ident, $t:ty, $name:literal, $ty:expr) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $get(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            _values: *mut $t,
            _nValues: usize,
        ) -> fmi3Status {
            // SAFETY: see `guard` and `input`; nothing is written.
            unsafe {
                guard(instance, Call::Get($name), |i| {
                    i.no_variables_of(
                        input(valueReferences, nValueReferences, "valueReferences[]")?,
                        $ty,
                    )
                })
            }
        }

        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $set(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            _values: *const $t,
            _nValues: usize,
        ) -> fmi3Status {
            // SAFETY: see `guard` and `input`; nothing else is read.
            unsafe {
                guard(instance, Call::Set($name), |i| {
                    i.no_variables_of(
                        input(valueReferences, nValueReferences, "valueReferences[]")?,
                        $ty,
                    )
                })
            }
        }
    };
}

no_variables!(
    fmi3GetFloat32,
    fmi3SetFloat32,
    fmi3Float32,
    "Float32",
    Type::Float32
);
no_variables!(fmi3GetInt8, fmi3SetInt8, fmi3Int8, "Int8", Type::Int8);
no_variables!(fmi3GetUInt8, fmi3SetUInt8, fmi3UInt8, "UInt8", Type::UInt8);
no_variables!(fmi3GetInt16, fmi3SetInt16, fmi3Int16, "Int16", Type::Int16);
no_variables!(
    fmi3GetUInt16,
    fmi3SetUInt16,
    fmi3UInt16,
    "UInt16",
    Type::UInt16
);
no_variables!(
    fmi3GetUInt32,
    fmi3SetUInt32,
    fmi3UInt32,
    "UInt32",
    Type::UInt32
);
no_variables!(
    fmi3GetString,
    fmi3SetString,
    fmi3String,
    "String",
    Type::String
);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _valueSizes: *mut usize,
    _values: *mut fmi3Binary,
    _nValues: usize,
) -> fmi3Status {
    // SAFETY: see `guard` and `input`; nothing is written.
    unsafe {
        guard(instance, Call::Get("Binary"), |i| {
            i.no_variables_of(
                input(valueReferences, nValueReferences, "valueReferences[]")?,
                Type::Binary,
            )
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _valueSizes: *const usize,
    _values: *const fmi3Binary,
    _nValues: usize,
) -> fmi3Status {
    // SAFETY: see `guard` and `input`; nothing else is read.
    unsafe {
        guard(instance, Call::Set("Binary"), |i| {
            i.no_variables_of(
                input(valueReferences, nValueReferences, "valueReferences[]")?,
                Type::Binary,
            )
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetClock(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *mut fmi3Clock,
) -> fmi3Status {
    // SAFETY: see `guard` and `input`; nothing is written.
    unsafe {
        guard(instance, Call::Get("Clock"), |i| {
            i.no_variables_of(
                input(valueReferences, nValueReferences, "valueReferences[]")?,
                Type::Clock,
            )
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetClock(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *const fmi3Clock,
) -> fmi3Status {
    // SAFETY: see `guard` and `input`; nothing else is read.
    unsafe {
        guard(instance, Call::Set("Clock"), |i| {
            i.no_variables_of(
                input(valueReferences, nValueReferences, "valueReferences[]")?,
                Type::Clock,
            )
        })
    }
}

// ---- variable dependencies -----------------------------------------------------------------

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    instance: fmi3Instance,
    valueReference: fmi3ValueReference,
    nDependencies: *mut usize,
) -> fmi3Status {
    // SAFETY: see `guard` and `out_ref`.
    unsafe {
        guard(instance, Call::GetNumberOfVariableDependencies, |i| {
            let n = out_ref(nDependencies, "nDependencies")?;
            *n = i.number_of_variable_dependencies(valueReference)?;
            Ok(Status::Ok)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    instance: fmi3Instance,
    dependent: fmi3ValueReference,
    elementIndicesOfDependent: *mut usize,
    independents: *mut fmi3ValueReference,
    elementIndicesOfIndependents: *mut usize,
    dependencyKinds: *mut fmi3DependencyKind,
    nDependencies: usize,
) -> fmi3Status {
    // SAFETY: see `guard` and `output`; the four arrays hold nDependencies elements each.
    unsafe {
        guard(instance, Call::GetVariableDependencies, |i| {
            i.variable_dependencies(
                dependent,
                output(
                    elementIndicesOfDependent,
                    nDependencies,
                    "elementIndicesOfDependent[]",
                )?,
                output(independents, nDependencies, "independents[]")?,
                output(
                    elementIndicesOfIndependents,
                    nDependencies,
                    "elementIndicesOfIndependents[]",
                )?,
                output(dependencyKinds, nDependencies, "dependencyKinds[]")?,
            )
        })
    }
}

// ---- FMU state -----------------------------------------------------------------------------

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: see `guard` and `out_ref`.
    unsafe {
        guard(instance, Call::GetFMUState, |i| {
            let s = out_ref(FMUState, "FMUState")?;
            *s = handle(i.slave.get_state(token(*s))?);
            Ok(Status::Ok)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
) -> fmi3Status {
    // SAFETY: see `guard`; the state is a token, not dereferenced.
    unsafe {
        guard(instance, Call::SetFMUState, |i| {
            i.set_fmu_state(token(FMUState))
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: see `guard` and `out_ref`.
    unsafe {
        guard(instance, Call::FreeFMUState, |i| {
            // fmi3FreeFMUState(instance, NULL) is ignored, like a NULL handle.
            if FMUState.is_null() {
                return Ok(Status::Ok);
            }
            let s = out_ref(FMUState, "FMUState")?;
            i.slave.free_state(token(*s))?;
            *s = std::ptr::null_mut();
            Ok(Status::Ok)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    // SAFETY: see `guard` and `out_ref`.
    unsafe {
        guard(instance, Call::SerializedFMUStateSize, |i| {
            *out_ref(size, "size")? = i.slave.serialized_state_size(token(FMUState))?;
            Ok(Status::Ok)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    // SAFETY: see `guard` and `output`.
    unsafe {
        guard(instance, Call::SerializeFMUState, |i| {
            i.slave.serialize_state(
                token(FMUState),
                output(serializedState, size, "serializedState[]")?,
            )
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: see `guard`, `input` and `out_ref`.
    unsafe {
        guard(instance, Call::DeserializeFMUState, |i| {
            let s = out_ref(FMUState, "FMUState")?;
            *s = handle(i.slave.deserialize_state(
                input(serializedState, size, "serializedState[]")?,
                token(*s),
            )?);
            Ok(Status::Ok)
        })
    }
}

// ---- partial derivatives -------------------------------------------------------------------

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const fmi3Float64,
    nSeed: usize,
    sensitivity: *mut fmi3Float64,
    nSensitivity: usize,
) -> fmi3Status {
    // SAFETY: see `guard`, `input` and `output`.
    unsafe {
        guard(instance, Call::GetDirectionalDerivative, |i| {
            i.get_directional_derivative(
                input(unknowns, nUnknowns, "unknowns[]")?,
                input(knowns, nKnowns, "knowns[]")?,
                input(seed, nSeed, "seed[]")?,
                output(sensitivity, nSensitivity, "sensitivity[]")?,
            )
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const fmi3Float64,
    nSeed: usize,
    sensitivity: *mut fmi3Float64,
    nSensitivity: usize,
) -> fmi3Status {
    // SAFETY: see `guard`, `input` and `output`.
    unsafe {
        guard(instance, Call::GetAdjointDerivative, |i| {
            i.get_adjoint_derivative(
                input(unknowns, nUnknowns, "unknowns[]")?,
                input(knowns, nKnowns, "knowns[]")?,
                input(seed, nSeed, "seed[]")?,
                output(sensitivity, nSensitivity, "sensitivity[]")?,
            )
        })
    }
}

// ---- Co-Simulation -------------------------------------------------------------------------

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _orders: *const fmi3Int32,
    _values: *mut fmi3Float64,
    _nValues: usize,
) -> fmi3Status {
    // SAFETY: see `guard`; no other argument is read or written.
    unsafe {
        guard(
            instance,
            Call::GetOutputDerivatives,
            Instance::get_output_derivatives,
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DoStep(
    instance: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    let mut reached = None;
    // SAFETY: see `guard`.
    let status = unsafe {
        guard(instance, Call::DoStep, |i| {
            let status = i
                .slave
                .do_step(currentCommunicationPoint, communicationStepSize);
            reached = Some(i.time());
            status
        })
    };
    if let Some(t) = reached {
        // SAFETY: see `put`: each result is written if the importer passed a place for it.
        unsafe {
            put(eventHandlingNeeded, 0);
            put(terminateSimulation, 0);
            put(earlyReturn, 0);
            put(lastSuccessfulTime, t);
        }
    }
    status
}

/// Functions this FMU does not provide: refused with fmi3Error and a message saying why, in
/// every state. No argument but the instance is read or written.
macro_rules! refused {
    ($fn:ident($($arg:ident: $ty:ty),*) => $name:literal, $why:expr) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $fn(instance: fmi3Instance, $($arg: $ty),*) -> fmi3Status {
            $(let _ = $arg;)*
            // SAFETY: see `guard`; no other argument is read or written.
            unsafe { guard(instance, Call::Refused($name), |i| i.refuse($why)) }
        }
    };
}

refused!(fmi3EnterEventMode() => "EnterEventMode", Refusal::EventMode);
refused!(fmi3EnterStepMode() => "EnterStepMode", Refusal::EventMode);
refused!(fmi3EvaluateDiscreteStates() => "EvaluateDiscreteStates", Refusal::EventMode);
refused!(fmi3UpdateDiscreteStates(
    discreteStatesNeedUpdate: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
    valuesOfContinuousStatesChanged: *mut fmi3Boolean,
    nextEventTimeDefined: *mut fmi3Boolean,
    nextEventTime: *mut fmi3Float64
) => "UpdateDiscreteStates", Refusal::EventMode);
refused!(fmi3GetIntervalDecimal(
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    intervals: *mut fmi3Float64,
    qualifiers: *mut fmi3IntervalQualifier
) => "GetIntervalDecimal", Refusal::Clocks);
refused!(fmi3GetIntervalFraction(
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    counters: *mut fmi3UInt64,
    resolutions: *mut fmi3UInt64,
    qualifiers: *mut fmi3IntervalQualifier
) => "GetIntervalFraction", Refusal::Clocks);
refused!(fmi3GetShiftDecimal(
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    shifts: *mut fmi3Float64
) => "GetShiftDecimal", Refusal::Clocks);
refused!(fmi3GetShiftFraction(
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    counters: *mut fmi3UInt64,
    resolutions: *mut fmi3UInt64
) => "GetShiftFraction", Refusal::Clocks);
refused!(fmi3SetIntervalDecimal(
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    intervals: *const fmi3Float64
) => "SetIntervalDecimal", Refusal::Clocks);
refused!(fmi3SetIntervalFraction(
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    counters: *const fmi3UInt64,
    resolutions: *const fmi3UInt64
) => "SetIntervalFraction", Refusal::Clocks);
refused!(fmi3SetShiftDecimal(
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    shifts: *const fmi3Float64
) => "SetShiftDecimal", Refusal::Clocks);
refused!(fmi3SetShiftFraction(
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    counters: *const fmi3UInt64,
    resolutions: *const fmi3UInt64
) => "SetShiftFraction", Refusal::Clocks);
refused!(fmi3ActivateModelPartition(
    clockReference: fmi3ValueReference,
    activationTime: fmi3Float64
) => "ActivateModelPartition", Refusal::ScheduledExecution);

// ---- Model Exchange: refused with a message ------------------------------------------------

refused!(fmi3EnterContinuousTimeMode() => "EnterContinuousTimeMode", Refusal::ModelExchange);
refused!(fmi3CompletedIntegratorStep(
    noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    enterEventMode: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean
) => "CompletedIntegratorStep", Refusal::ModelExchange);
refused!(fmi3SetTime(time: fmi3Float64) => "SetTime", Refusal::ModelExchange);
refused!(fmi3SetContinuousStates(
    continuousStates: *const fmi3Float64,
    nContinuousStates: usize
) => "SetContinuousStates", Refusal::ModelExchange);
refused!(fmi3GetContinuousStateDerivatives(
    derivatives: *mut fmi3Float64,
    nContinuousStates: usize
) => "GetContinuousStateDerivatives", Refusal::ModelExchange);
refused!(fmi3GetEventIndicators(
    eventIndicators: *mut fmi3Float64,
    nEventIndicators: usize
) => "GetEventIndicators", Refusal::ModelExchange);
refused!(fmi3GetContinuousStates(
    continuousStates: *mut fmi3Float64,
    nContinuousStates: usize
) => "GetContinuousStates", Refusal::ModelExchange);
refused!(fmi3GetNominalsOfContinuousStates(
    nominals: *mut fmi3Float64,
    nContinuousStates: usize
) => "GetNominalsOfContinuousStates", Refusal::ModelExchange);
refused!(fmi3GetNumberOfEventIndicators(
    nEventIndicators: *mut usize
) => "GetNumberOfEventIndicators", Refusal::ModelExchange);
refused!(fmi3GetNumberOfContinuousStates(
    nContinuousStates: *mut usize
) => "GetNumberOfContinuousStates", Refusal::ModelExchange);
