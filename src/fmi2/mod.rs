//! The FMI 2.0 Co-Simulation instance, without any raw pointer: every rule of the standard
//! lives here, and [`ffi`] only turns C arguments into slices and forwards.
//!
//! - State machine (the masks of the Reference FMUs): [`Phase`] and [`Call::allowed`]. A call
//!   in a phase that does not allow it logs "fmi2X: illegal call sequence" and returns fmi2Error.
//! - Variables are addressed by value reference = row of [`crate::variables::VARIABLES`].
//!   Parameters (variability fixed) can be set before fmi2ExitInitializationMode, where they
//!   are validated; inputs in Instantiated, InitializationMode and StepComplete, never
//!   non-finite. A multi-value set is checked whole before anything changes.
//! - Inputs over a step: held, or ramped with the rates of fmi2SetRealInputDerivatives
//!   (order 1; they stay in force until set again). After a step the inputs read back as the
//!   ramped values at the new time, which is where the plate's hub motion is.
//! - The plate is built from the parameters when first needed in InitializationMode (an
//!   output is read) and at fmi2ExitInitializationMode; outputs are valid from then on.
//! - Every fmi2Error leaves the instance in the error state of FMI 2.0 §4.2.4 ([`Phase::Error`]):
//!   only getters (for debugging), the FMU-state functions, fmi2SetDebugLogging, fmi2Reset and
//!   fmi2FreeInstance are accepted there; fmi2SetFMUstate or fmi2Reset leave it.
//! - A step that a smaller step could complete (singular effective matrix, too many internal
//!   steps) returns fmi2Discard and moves to StepFailed; a blown-up solution returns fmi2Error.
//!   Either way the plate keeps the state at the start of the step (fmi2LastSuccessfulTime),
//!   readable and retrievable by fmi2GetFMUstate as a StepComplete state.
//! - FMU states are owned by the instance and handed out as opaque handles unique in the
//!   process, so a stale or another instance's handle is refused with a message instead of
//!   being dereferenced. A state carries its parameters: fmi2SetFMUstate rebuilds the plate
//!   when they differ from the instance's, and puts the instance in the phase the state was
//!   saved in (a state saved while stepping, set into a just instantiated instance, continues
//!   stepping, as fmpy's simulate_fmu(fmu_state=...) does). Serialized states: see [`blob`].
//! - Logging: a returned fmi2Warning or fmi2Error has always called the logger (FMI 2.0
//!   §2.1.3); events and fmi2Discard messages follow loggingOn and fmi2SetDebugLogging.
//! - A panic inside a call is caught ([`Instance::call`]): fmi2Fatal, and the instance refuses
//!   everything but fmi2FreeInstance afterwards.

#[allow(unsafe_code)]
pub mod ffi;

use crate::error::Error;
use crate::hub::HubMotion;
use crate::model::{Outputs, Plate, Snapshot};
use crate::params::{Discretization, Params};
use crate::variables::{Causality, VARIABLES, VarType, Variable};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::atomic::{AtomicUsize, Ordering};

/// The GUID of this build, rendered by build.rs into modelDescription.xml.
pub const GUID: &str = env!("FLEXPLATE_GUID");
/// `modelIdentifier`: the name of the shared library and the prefix-free symbol set.
pub const MODEL_IDENTIFIER: &str = "FlexPlate";

/// fmi2Status.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
#[repr(i32)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}

/// fmi2Type of fmi2Instantiate.
pub const FMI2_MODEL_EXCHANGE: i32 = 0;
pub const FMI2_CO_SIMULATION: i32 = 1;

/// fmi2StatusKind.
pub const FMI2_DO_STEP_STATUS: i32 = 0;
pub const FMI2_PENDING_STATUS: i32 = 1;
pub const FMI2_LAST_SUCCESSFUL_TIME: i32 = 2;
pub const FMI2_TERMINATED: i32 = 3;

/// The phases of the Co-Simulation state machine. `StartAndEnd` is before fmi2Instantiate
/// and after fmi2FreeInstance: no instance is ever in it. `StepFailed` follows an fmi2Discard
/// of fmi2DoStep, `Error` any fmi2Error (FMI 2.0 §4.2.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Phase {
    StartAndEnd,
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}

impl Phase {
    const fn bit(self) -> u32 {
        1 << self as u32
    }
}

const INSTANTIATED: u32 = Phase::Instantiated.bit();
const INIT: u32 = Phase::InitializationMode.bit();
const COMPLETE: u32 = Phase::StepComplete.bit();
const FAILED: u32 = Phase::StepFailed.bit();
const TERMINATED: u32 = Phase::Terminated.bit();
const ERROR: u32 = Phase::Error.bit();
const ANY: u32 = INSTANTIATED | INIT | COMPLETE | FAILED | TERMINATED | ERROR;

/// Every fmi2 function that takes an instance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    FreeInstance,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
    /// A Model Exchange function (refused with a message in every phase).
    ModelExchange(&'static str),
}

impl Call {
    /// The phases in which the call is allowed (the table of FMI 2.0 §4.2.4, Co-Simulation
    /// part: the error state allows getters, the FMU-state functions, fmi2SetDebugLogging,
    /// fmi2Reset and fmi2FreeInstance; not fmi2Terminate).
    pub const fn mask(self) -> u32 {
        use Call::*;
        match self {
            SetDebugLogging | Reset | FreeInstance => ANY,
            SetupExperiment | EnterInitializationMode => INSTANTIATED,
            ExitInitializationMode => INIT,
            Terminate => COMPLETE | FAILED,
            GetReal | GetInteger | GetBoolean | GetString => {
                INIT | COMPLETE | FAILED | TERMINATED | ERROR
            }
            SetReal | SetInteger | SetBoolean | SetString => INSTANTIATED | INIT | COMPLETE,
            GetFMUstate
            | SetFMUstate
            | FreeFMUstate
            | SerializedFMUstateSize
            | SerializeFMUstate
            | DeSerializeFMUstate => ANY,
            GetDirectionalDerivative => INIT | COMPLETE | FAILED | TERMINATED | ERROR,
            SetRealInputDerivatives => INSTANTIATED | INIT | COMPLETE,
            GetRealOutputDerivatives => COMPLETE | FAILED | TERMINATED | ERROR,
            DoStep => COMPLETE,
            // Only after fmi2DoStep returned fmi2Pending, which never happens.
            CancelStep => 0,
            GetStatus | GetRealStatus | GetIntegerStatus | GetBooleanStatus | GetStringStatus => {
                COMPLETE | FAILED | TERMINATED
            }
            ModelExchange(_) => ANY,
        }
    }

    pub const fn allowed(self, phase: Phase) -> bool {
        self.mask() & phase.bit() != 0
    }

    pub fn name(self) -> String {
        match self {
            Call::ModelExchange(name) => format!("fmi2{name}"),
            other => format!("fmi2{other:?}"),
        }
    }
}

/// Why a call failed; the guard logs the message (prefixed with the function name) and
/// returns the status.
#[derive(Clone, Debug, PartialEq)]
pub enum Fault {
    Discard(String),
    Error(String),
}

impl From<Error> for Fault {
    fn from(e: Error) -> Self {
        Fault::Error(e.to_string())
    }
}

type CallResult<T = Status> = Result<T, Fault>;

fn fail<T>(msg: impl Into<String>) -> CallResult<T> {
    Err(Fault::Error(msg.into()))
}

/// Log categories (declared in modelDescription.xml by build.rs under these names).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    Events,
    StatusWarning,
    StatusDiscard,
    StatusError,
    StatusFatal,
}

impl Category {
    pub const ALL: [Category; 5] = [
        Category::Events,
        Category::StatusWarning,
        Category::StatusDiscard,
        Category::StatusError,
        Category::StatusFatal,
    ];

    pub const fn name(self) -> &'static str {
        match self {
            Category::Events => "logEvents",
            Category::StatusWarning => "logStatusWarning",
            Category::StatusDiscard => "logStatusDiscard",
            Category::StatusError => "logStatusError",
            Category::StatusFatal => "logStatusFatal",
        }
    }

    fn of(status: Status) -> Category {
        match status {
            Status::Ok | Status::Pending => Category::Events,
            Status::Warning => Category::StatusWarning,
            Status::Discard => Category::StatusDiscard,
            Status::Error => Category::StatusError,
            Status::Fatal => Category::StatusFatal,
        }
    }
}

/// The meta category that switches every category.
pub const LOG_ALL: &str = "logAll";

/// Where messages go: (status, category, message). `ffi` wraps the importer's callback.
pub type LogSink = Box<dyn Fn(Status, &str, &str)>;

/// The importer's logger, filtered by fmi2SetDebugLogging. Warnings, errors and fatal errors
/// are always passed on: the status returned with them says the logger was called (FMI 2.0
/// §2.1.3), also with loggingOn = false. Events and fmi2Discard messages are shown only in
/// debug mode ("otherwise, logger should not show a message", §2.1.3).
pub struct Logger {
    sink: LogSink,
    enabled: [bool; Category::ALL.len()],
}

impl Logger {
    pub fn new(sink: LogSink, logging_on: bool) -> Self {
        Logger {
            sink,
            enabled: [logging_on; Category::ALL.len()],
        }
    }

    pub fn enabled(&self, category: Category) -> bool {
        matches!(
            category,
            Category::StatusWarning | Category::StatusError | Category::StatusFatal
        ) || self.enabled[category as usize]
    }

    pub fn log(&self, status: Status, message: &str) {
        let category = Category::of(status);
        if self.enabled(category) {
            (self.sink)(status, category.name(), message);
        }
    }

    /// A debug message, formatted only when `logEvents` is on.
    pub fn event(&self, message: impl FnOnce() -> String) {
        if self.enabled(Category::Events) {
            (self.sink)(Status::Ok, Category::Events.name(), &message());
        }
    }

    /// fmi2SetDebugLogging: without categories every category is switched; with categories,
    /// `on` enables exactly those (the others are switched off) and `!on` disables those.
    /// An unknown name changes nothing and is an error naming it and the valid ones.
    fn configure(&mut self, on: bool, names: &[&str]) -> CallResult {
        let mut listed = [names.is_empty(); Category::ALL.len()];
        for &name in names {
            if name == LOG_ALL {
                listed = [true; Category::ALL.len()];
            } else if let Some(cat) = Category::ALL.iter().find(|k| k.name() == name) {
                listed[*cat as usize] = true;
            } else {
                let known: Vec<&str> = Category::ALL.iter().map(|k| k.name()).collect();
                return fail(format!(
                    "unknown log category \"{name}\"; the categories are {}, {LOG_ALL}",
                    known.join(", ")
                ));
            }
        }
        for (enabled, listed) in self.enabled.iter_mut().zip(listed) {
            if on {
                *enabled = listed;
            } else if listed {
                *enabled = false;
            }
        }
        Ok(Status::Ok)
    }
}

/// What a value reference addresses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Slot {
    /// Index into the nine hub-motion inputs (`HubMotion::as_array` order).
    Input(usize),
    Parameter,
    Output,
}

const INPUT_NAMES: [&str; 9] = [
    "omega_1", "omega_2", "omega_3", "domega_1", "domega_2", "domega_3", "accel_1", "accel_2",
    "accel_3",
];

fn variable(vr: u32) -> CallResult<(&'static Variable, Slot)> {
    let Some(v) = VARIABLES.get(vr as usize) else {
        return fail(format!(
            "unknown value reference {vr} (this FMU has 0..{})",
            VARIABLES.len() - 1
        ));
    };
    let slot = match v.causality {
        Causality::Input => match INPUT_NAMES.iter().position(|n| *n == v.name) {
            Some(i) => Slot::Input(i),
            None => return fail(format!("input {} has no hub-motion component", v.name)),
        },
        Causality::Parameter => Slot::Parameter,
        Causality::Output => Slot::Output,
    };
    Ok((v, slot))
}

/// The FMI base type a variable is accessed with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Access {
    Real,
    Integer,
    Boolean,
    String,
}

fn access_of(ty: VarType) -> Access {
    match ty {
        VarType::Real => Access::Real,
        // FMI 2.0 reads and writes enumerations with fmi2Get/SetInteger.
        VarType::Integer | VarType::Enumeration(..) => Access::Integer,
        VarType::Boolean => Access::Boolean,
    }
}

fn check_access(v: &Variable, want: Access) -> CallResult<()> {
    let have = access_of(v.ty);
    if have == want {
        Ok(())
    } else {
        fail(format!(
            "{} is {have:?}, it cannot be accessed as {want:?}",
            v.name
        ))
    }
}

/// A parameter's value as f64 (Boolean 0/1, Enumeration 1-based).
fn param_value(p: &Params, name: &str) -> Option<f64> {
    Some(match name {
        "length" => p.length,
        "width" => p.width,
        "thickness" => p.thickness,
        "youngs_modulus" => p.youngs_modulus,
        "poisson_ratio" => p.poisson_ratio,
        "areal_density" => p.areal_density,
        "hub_radius" => p.hub_radius,
        "mount_position_1" => p.mount_position_1,
        "mount_position_2" => p.mount_position_2,
        "mount_position_3" => p.mount_position_3,
        "mount_yaw" => p.mount_yaw,
        "mount_pitch" => p.mount_pitch,
        "mount_roll" => p.mount_roll,
        "n_elements_length" => p.n_elements_length as f64,
        "n_elements_width" => p.n_elements_width as f64,
        "dynamic_stiffening" => p.dynamic_stiffening as i32 as f64,
        "discretization" => p.discretization.index() as f64,
        "n_modes_length" => p.n_modes_length as f64,
        "n_modes_width" => p.n_modes_width as f64,
        "n_modes" => p.n_modes as f64,
        "rayleigh_alpha" => p.rayleigh_alpha,
        "rayleigh_beta" => p.rayleigh_beta,
        "max_internal_step" => p.max_internal_step,
        "spectral_radius" => p.spectral_radius,
        _ => return None,
    })
}

/// Stores `value` (already checked for its access type and finiteness) into the parameter.
fn set_param_value(p: &mut Params, name: &str, value: f64) -> CallResult<()> {
    let int = value as i32;
    match name {
        "length" => p.length = value,
        "width" => p.width = value,
        "thickness" => p.thickness = value,
        "youngs_modulus" => p.youngs_modulus = value,
        "poisson_ratio" => p.poisson_ratio = value,
        "areal_density" => p.areal_density = value,
        "hub_radius" => p.hub_radius = value,
        "mount_position_1" => p.mount_position_1 = value,
        "mount_position_2" => p.mount_position_2 = value,
        "mount_position_3" => p.mount_position_3 = value,
        "mount_yaw" => p.mount_yaw = value,
        "mount_pitch" => p.mount_pitch = value,
        "mount_roll" => p.mount_roll = value,
        "n_elements_length" => p.n_elements_length = int,
        "n_elements_width" => p.n_elements_width = int,
        "dynamic_stiffening" => p.dynamic_stiffening = value != 0.0,
        "discretization" => {
            p.discretization = Discretization::from_index(int).ok_or_else(|| {
                Fault::from(Error::InvalidParameter {
                    name: "discretization",
                    value,
                    valid: "1 (finite_elements), 2 (assumed_modes) or 3 (fe_modes)".into(),
                })
            })?
        }
        "n_modes_length" => p.n_modes_length = int,
        "n_modes_width" => p.n_modes_width = int,
        "n_modes" => p.n_modes = int,
        "rayleigh_alpha" => p.rayleigh_alpha = value,
        "rayleigh_beta" => p.rayleigh_beta = value,
        "max_internal_step" => p.max_internal_step = value,
        "spectral_radius" => p.spectral_radius = value,
        _ => return fail(format!("parameter {name} is not wired to the model")),
    }
    Ok(())
}

fn output_value(o: &Outputs, name: &str) -> Option<f64> {
    let component = |prefix: &str| -> Option<usize> {
        let i: usize = name.strip_prefix(prefix)?.parse().ok()?;
        (1..=3).contains(&i).then_some(i - 1)
    };
    Some(match name {
        "tip_u3" => o.tip_u3,
        "tip_u3_corner_pos" => o.tip_u3_corner_pos,
        "tip_u3_corner_neg" => o.tip_u3_corner_neg,
        "strain_energy" => o.strain_energy,
        _ => {
            if let Some(i) = component("root_force_elastic_") {
                o.root.force_elastic()[i]
            } else if let Some(i) = component("root_moment_elastic_") {
                o.root.moment_elastic()[i]
            } else if let Some(i) = component("root_force_") {
                o.root.force[i]
            } else if let Some(i) = component("root_moment_") {
                o.root.moment[i]
            } else if let Some(i) = component("tip_position_") {
                o.tip_position[i]
            } else {
                return None;
            }
        }
    })
}

/// Everything an FMU state holds: the instance's phase, parameters, inputs, experiment and,
/// once the plate runs, its snapshot.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FmuState {
    phase: Phase,
    params: Params,
    inputs: [f64; 9],
    rates: [f64; 9],
    start_time: f64,
    stop_time: Option<f64>,
    time: f64,
    plate: Option<Snapshot>,
}

/// One FMU instance.
pub struct Instance {
    name: String,
    pub(crate) logger: Logger,
    phase: Phase,
    /// In the error state: the phase the error happened in, whose state fmi2GetFMUstate saves.
    phase_before_error: Phase,
    /// Set after a caught panic: only fmi2FreeInstance is accepted.
    poisoned: bool,
    params: Params,
    inputs: [f64; 9],
    rates: [f64; 9],
    /// Inputs, rates, parameters or the start time changed since the plate last saw them.
    dirty: bool,
    start_time: f64,
    stop_time: Option<f64>,
    time: f64,
    plate: Option<Plate>,
    states: BTreeMap<usize, FmuState>,
}

/// The next FMU-state handle. Process-wide, so that handles are unique across instances: a
/// per-instance count would give two instances the same handles, and one instance would take
/// the other's handle for its own state. Only an id source; no model data is shared.
static NEXT_STATE_HANDLE: AtomicUsize = AtomicUsize::new(1);

fn new_state_handle() -> usize {
    NEXT_STATE_HANDLE.fetch_add(1, Ordering::Relaxed)
}

/// The message of a caught panic.
pub fn panic_message(panic: &(dyn std::any::Any + Send)) -> String {
    panic
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| panic.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

fn start_inputs() -> [f64; 9] {
    let mut a = [0.0; 9];
    for (i, name) in INPUT_NAMES.iter().enumerate() {
        a[i] = VARIABLES
            .iter()
            .find(|v| v.name == *name)
            .map_or(0.0, |v| v.start);
    }
    a
}

impl Instance {
    /// fmi2Instantiate: checks the GUID and the interface type. On refusal the reason is
    /// logged (always, as an error) and returned.
    pub fn new(
        name: &str,
        fmu_type: i32,
        guid: &str,
        resource_location: Option<&str>,
        logger: Logger,
    ) -> Result<Instance, String> {
        let refuse = |msg: String| {
            let msg = format!("fmi2Instantiate: {msg}");
            logger.log(Status::Error, &msg);
            Err(msg)
        };
        if guid != GUID {
            return refuse(format!(
                "wrong GUID {guid}: this binary belongs to the modelDescription.xml with guid {GUID}"
            ));
        }
        if fmu_type != FMI2_CO_SIMULATION {
            return refuse(format!(
                "fmuType {fmu_type} requested, but FlexPlate is a Co-Simulation FMU only \
                 (fmuType {FMI2_CO_SIMULATION})"
            ));
        }
        logger.event(|| {
            format!(
                "fmi2Instantiate: instance \"{name}\" of FlexPlate {} (guid {GUID}), resources {}",
                env!("CARGO_PKG_VERSION"),
                resource_location.unwrap_or("(none)")
            )
        });
        Ok(Instance {
            name: name.to_string(),
            logger,
            phase: Phase::Instantiated,
            phase_before_error: Phase::Instantiated,
            poisoned: false,
            params: Params::default(),
            inputs: start_inputs(),
            rates: [0.0; 9],
            dirty: true,
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            plate: None,
            states: BTreeMap::new(),
        })
    }

    pub fn name(&self) -> &str {
        &self.name
    }

    pub fn phase(&self) -> Phase {
        self.phase
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    /// The one guard: poisoned check, state check, `catch_unwind`, fault → status + log. An
    /// fmi2Error, an illegal call included, leaves the instance in the error state.
    pub fn call(&mut self, call: Call, body: impl FnOnce(&mut Instance) -> CallResult) -> Status {
        if self.poisoned {
            self.logger.log(
                Status::Error,
                &format!(
                    "{}: the instance is unusable after a fatal error; only fmi2FreeInstance is allowed",
                    call.name()
                ),
            );
            return Status::Error;
        }
        if !call.allowed(self.phase) {
            let msg = format!(
                "{}: illegal call sequence (the instance is in {:?}{})",
                call.name(),
                self.phase,
                if self.phase == Phase::Error {
                    "; fmi2SetFMUstate or fmi2Reset leave it"
                } else {
                    ""
                }
            );
            return self.fail_with(&msg);
        }
        match catch_unwind(AssertUnwindSafe(|| body(self))) {
            Ok(Ok(status)) => status,
            Ok(Err(Fault::Discard(msg))) => {
                self.logger
                    .log(Status::Discard, &format!("{}: {msg}", call.name()));
                Status::Discard
            }
            Ok(Err(Fault::Error(msg))) => self.fail_with(&format!("{}: {msg}", call.name())),
            Err(panic) => {
                self.poisoned = true;
                self.logger.log(
                    Status::Fatal,
                    &format!(
                        "{}: internal error: {}",
                        call.name(),
                        panic_message(&*panic)
                    ),
                );
                Status::Fatal
            }
        }
    }

    /// Logs `msg` as an error and enters the error state.
    fn fail_with(&mut self, msg: &str) -> Status {
        self.logger.log(Status::Error, msg);
        if self.phase != Phase::Error {
            self.phase_before_error = self.phase;
            self.phase = Phase::Error;
        }
        Status::Error
    }

    /// The phase whose state the instance holds: in the error state, the phase it failed in.
    fn working_phase(&self) -> Phase {
        if self.phase == Phase::Error {
            self.phase_before_error
        } else {
            self.phase
        }
    }

    // ---- logging and experiment -------------------------------------------------------

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> CallResult {
        self.logger.configure(on, categories)
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> CallResult {
        if !start_time.is_finite() {
            return fail(format!("startTime = {start_time} is not finite"));
        }
        if let Some(stop) = stop_time
            && !(stop.is_finite() && stop >= start_time)
        {
            return fail(format!(
                "stopTime = {stop} must be finite and not before startTime = {start_time}"
            ));
        }
        self.start_time = start_time;
        self.stop_time = stop_time;
        self.time = start_time;
        self.dirty = true;
        self.logger.event(|| {
            format!(
                "fmi2SetupExperiment: start {start_time} s, stop {}, tolerance {} (the generalized-alpha \
                 step is set by max_internal_step, not by the tolerance)",
                stop_time.map_or("undefined".into(), |s| format!("{s} s")),
                tolerance.map_or("undefined".into(), |t| t.to_string())
            )
        });
        Ok(Status::Ok)
    }

    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.phase = Phase::InitializationMode;
        self.dirty = true;
        Ok(Status::Ok)
    }

    pub fn exit_initialization_mode(&mut self) -> CallResult {
        self.sync()?;
        let warned = self.forward_warnings(Call::ExitInitializationMode);
        self.phase = Phase::StepComplete;
        self.time = self.start_time;
        let n = self.plate.as_ref().map_or(0, |p| p.system().n());
        self.logger.event(|| {
            format!(
                "fmi2ExitInitializationMode: plate ready at t = {} s, {n} generalized coordinates",
                self.start_time
            )
        });
        Ok(if warned { Status::Warning } else { Status::Ok })
    }

    pub fn terminate(&mut self) -> CallResult {
        self.phase = Phase::Terminated;
        Ok(Status::Ok)
    }

    /// Back to the freshly instantiated state with start values (logging settings and
    /// allocated FMU states are kept). The plate is kept too: initialization rebuilds it only
    /// if the parameters then differ from its own, else it restarts it at rest, which replays
    /// a new plate bit for bit (`Plate::start_at`). A sweep that resets one instance between
    /// runs of the same plate so skips the assembly (and fe_modes' modal analysis).
    pub fn reset(&mut self) -> CallResult {
        self.phase = Phase::Instantiated;
        self.params = Params::default();
        self.inputs = start_inputs();
        self.rates = [0.0; 9];
        self.dirty = true;
        self.start_time = 0.0;
        self.stop_time = None;
        self.time = 0.0;
        Ok(Status::Ok)
    }

    // ---- the plate --------------------------------------------------------------------

    /// Brings the plate up to date with the parameters, inputs and rates: before and during
    /// initialization it is (re)built when the parameters changed and put at rest at the
    /// start time; afterwards the new inputs are applied (consistent acceleration).
    fn sync(&mut self) -> CallResult<&mut Plate> {
        let hub = HubMotion::from_array(&self.inputs);
        let rates = HubMotion::from_array(&self.rates);
        let initializing = matches!(self.phase, Phase::Instantiated | Phase::InitializationMode);
        if initializing
            && self
                .plate
                .as_ref()
                .is_none_or(|p| p.params() != &self.params)
        {
            self.params.validate()?;
            self.plate = None;
            self.plate = Some(Plate::try_new(&self.params)?);
            self.dirty = true;
        }
        let Some(plate) = self.plate.as_mut() else {
            return fail("the plate has not been built (internal error)");
        };
        if self.dirty {
            if initializing {
                plate.start_at(self.start_time, hub)?;
            } else {
                plate.set_hub(hub)?;
            }
            plate.set_rates(rates)?;
            self.dirty = false;
        }
        Ok(plate)
    }

    pub fn do_step(&mut self, current: f64, h: f64) -> CallResult {
        if !(h > 0.0 && h.is_finite()) {
            return fail(format!(
                "communicationStepSize = {h}: must be positive and finite"
            ));
        }
        // Relative tolerance: the master may accumulate its time in another order.
        let tol = 1e-9 * self.time.abs().max(current.abs()).max(h);
        if !current.is_finite() || (current - self.time).abs() > tol {
            return fail(format!(
                "currentCommunicationPoint = {current} s, but the FMU is at t = {} s",
                self.time
            ));
        }
        let t_end = current + h;
        if let Some(stop) = self.stop_time
            && t_end > stop + 1e-9 * stop.abs().max(h)
        {
            return fail(format!(
                "a step from {current} s by {h} s ends at {t_end} s, past stopTime = {stop} s"
            ));
        }
        self.sync()?;
        let Some(plate) = self.plate.as_mut() else {
            return fail("the plate has not been built (internal error)");
        };
        let result = plate.do_step(h);
        // Validity warnings raised by the new inputs are passed on even when the step fails.
        let warned = self.forward_warnings(Call::DoStep);
        if let Err(e) = result {
            return Err(self.step_fault(e));
        }
        if let Some(plate) = self.plate.as_ref() {
            self.inputs = plate.hub().as_array();
        }
        self.time = t_end;
        Ok(if warned { Status::Warning } else { Status::Ok })
    }

    /// The status of a failed step, whose start state the plate has kept. A blown-up
    /// solution is an error: a smaller step would blow up too. A singular effective matrix
    /// (S = m + h/2 c + h²/4 k depends on the step) or a step too long for the internal
    /// steps is discarded: a smaller step can succeed, so the master may retry from the
    /// state of fmi2LastSuccessfulTime (fmi2GetFMUstate in StepFailed saves it).
    fn step_fault(&mut self, e: Error) -> Fault {
        let kept = format!(
            "The state at t = {} s is kept (fmi2GetFMUstate retrieves it)",
            self.time
        );
        match e {
            Error::Singular(_) | Error::InvalidStep(_) => {
                self.phase = Phase::StepFailed;
                Fault::Discard(format!(
                    "{e}. {kept}; a smaller step may succeed (fmi2LastSuccessfulTime = {} s)",
                    self.time
                ))
            }
            _ => Fault::Error(format!("{e}. {kept}")),
        }
    }

    /// Logs the plate's pending validity warnings (category logStatusWarning); true if any.
    fn forward_warnings(&mut self, call: Call) -> bool {
        let warnings = self
            .plate
            .as_mut()
            .map(Plate::take_warnings)
            .unwrap_or_default();
        for w in &warnings {
            self.logger
                .log(Status::Warning, &format!("{}: {w}", call.name()));
        }
        !warnings.is_empty()
    }

    pub fn cancel_step(&mut self) -> CallResult {
        fail("fmi2DoStep never returns fmi2Pending, so there is no step to cancel")
    }

    // ---- get and set ------------------------------------------------------------------

    /// Values of `vrs` as f64, read with the access type `want`.
    fn get_values(
        &mut self,
        vrs: &[u32],
        want: Access,
        mut put: impl FnMut(usize, f64),
    ) -> CallResult {
        let mut outputs: Option<Outputs> = None;
        for (k, &vr) in vrs.iter().enumerate() {
            let (v, slot) = variable(vr)?;
            check_access(v, want)?;
            let value = match slot {
                Slot::Input(i) => self.inputs[i],
                Slot::Parameter => param_value(&self.params, v.name)
                    .ok_or_else(|| Fault::Error(format!("parameter {} is not wired", v.name)))?,
                Slot::Output => {
                    if outputs.is_none() {
                        outputs = Some(self.current_outputs()?);
                    }
                    let o = outputs.as_ref().expect("computed above");
                    let value = output_value(o, v.name)
                        .ok_or_else(|| Fault::Error(format!("output {} is not wired", v.name)))?;
                    // Finite inputs and parameters can still overflow (ω = 1e190 squares to
                    // inf): never hand out a silent NaN or inf.
                    if !value.is_finite() {
                        return fail(format!(
                            "output {} = {value} is not finite: the inputs or parameters are \
                             too large for the model (they overflow double precision)",
                            v.name
                        ));
                    }
                    value
                }
            };
            put(k, value);
        }
        Ok(Status::Ok)
    }

    /// The outputs now. In the error state they are the plate's as it is (for debugging:
    /// nothing is recomputed for inputs set before the error).
    fn current_outputs(&mut self) -> CallResult<Outputs> {
        if self.phase != Phase::Error {
            return Ok(self.sync()?.outputs());
        }
        match &self.plate {
            Some(plate) => Ok(plate.outputs()),
            None => fail("no outputs: the error happened before the plate was built"),
        }
    }

    /// Checks every value before storing any, so a refused call changes nothing.
    fn set_values(&mut self, vrs: &[u32], values: &[f64], want: Access) -> CallResult {
        let initializing = matches!(self.phase, Phase::Instantiated | Phase::InitializationMode);
        let mut params = self.params.clone();
        let mut inputs = self.inputs;
        for (&vr, &value) in vrs.iter().zip(values) {
            let (v, slot) = variable(vr)?;
            check_access(v, want)?;
            match slot {
                Slot::Output => return fail(format!("{} is an output and cannot be set", v.name)),
                Slot::Parameter if !initializing => {
                    return fail(format!(
                        "parameter {} has variability \"fixed\": set it before \
                         fmi2ExitInitializationMode (or fmi2Reset first)",
                        v.name
                    ));
                }
                Slot::Parameter => {
                    if !value.is_finite() {
                        return fail(format!(
                            "invalid parameter {} = {value}: must be a finite number",
                            v.name
                        ));
                    }
                    set_param_value(&mut params, v.name, value)?;
                }
                Slot::Input(i) => {
                    if !value.is_finite() {
                        return Err(Error::InvalidInput {
                            name: v.name,
                            value,
                        }
                        .into());
                    }
                    inputs[i] = value;
                }
            }
        }
        if params != self.params || inputs != self.inputs {
            self.params = params;
            self.inputs = inputs;
            self.dirty = true;
        }
        Ok(Status::Ok)
    }

    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> CallResult {
        self.get_values(vrs, Access::Real, |k, v| values[k] = v)
    }

    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> CallResult {
        self.get_values(vrs, Access::Integer, |k, v| values[k] = v as i32)
    }

    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [i32]) -> CallResult {
        self.get_values(vrs, Access::Boolean, |k, v| values[k] = (v != 0.0) as i32)
    }

    /// There are no String variables: any value reference is refused.
    pub fn get_string(&mut self, vrs: &[u32]) -> CallResult {
        self.get_values(vrs, Access::String, |_, _| {})
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> CallResult {
        self.set_values(vrs, values, Access::Real)
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> CallResult {
        let values: Vec<f64> = values.iter().map(|&v| v as f64).collect();
        self.set_values(vrs, &values, Access::Integer)
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> CallResult {
        let values: Vec<f64> = values.iter().map(|&v| (v != 0) as i32 as f64).collect();
        self.set_values(vrs, &values, Access::Boolean)
    }

    pub fn set_string(&mut self, vrs: &[u32]) -> CallResult {
        let zeros = vec![0.0; vrs.len()];
        self.set_values(vrs, &zeros, Access::String)
    }

    /// Rates of the inputs (order 1): the hub motion is ramped over the next steps. Higher
    /// orders are accepted and ignored with a warning (the hub motion inside a step is
    /// linear in time). The whole call is checked before anything changes.
    pub fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> CallResult {
        let mut rates = self.rates;
        let mut ignored = Vec::new();
        for ((&vr, &order), &value) in vrs.iter().zip(orders).zip(values) {
            let (v, slot) = variable(vr)?;
            let Slot::Input(i) = slot else {
                return fail(format!("{} is not an input", v.name));
            };
            if order < 1 {
                return fail(format!(
                    "derivative order {order} of {}: the order must be at least 1",
                    v.name
                ));
            }
            if !value.is_finite() {
                return fail(format!(
                    "derivative of order {order} of input {} = {value}: must be a finite number",
                    v.name
                ));
            }
            if order == 1 {
                rates[i] = value;
            } else {
                ignored.push(format!("{} (order {order})", v.name));
            }
        }
        if rates != self.rates {
            self.rates = rates;
            self.dirty = true;
        }
        if ignored.is_empty() {
            return Ok(Status::Ok);
        }
        self.logger.log(
            Status::Warning,
            &format!(
                "{}: derivatives of order 2 and higher are ignored, the inputs are interpolated \
                 linearly over a step: {}",
                Call::SetRealInputDerivatives.name(),
                ignored.join(", ")
            ),
        );
        Ok(Status::Warning)
    }

    pub fn get_real_output_derivatives(&mut self) -> CallResult {
        fail("output derivatives are not provided (maxOutputDerivativeOrder=\"0\")")
    }

    /// dvUnknown = ∂(unknowns)/∂(knowns) · dvKnown at the current state and inputs (the
    /// partial derivatives of FMI 2.0 §4.2.1: outputs with respect to inputs, Co-Simulation),
    /// exact (`Plate::output_derivative`). Knowns must be inputs and unknowns outputs, in any
    /// number and order; a known listed twice adds its seeds. The whole call is checked
    /// before anything is written.
    pub fn get_directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        derivative: &mut [f64],
    ) -> CallResult {
        let mut direction = [0.0; 9];
        for (&vr, &dv) in knowns.iter().zip(seed) {
            let (v, slot) = variable(vr)?;
            let Slot::Input(i) = slot else {
                return fail(format!(
                    "known {} is not an input: FlexPlate provides the derivatives of its \
                     outputs with respect to its inputs",
                    v.name
                ));
            };
            if !dv.is_finite() {
                return fail(format!("dvKnown of {} = {dv}: must be finite", v.name));
            }
            direction[i] += dv;
        }
        let mut names = Vec::with_capacity(unknowns.len());
        for &vr in unknowns {
            let (v, slot) = variable(vr)?;
            if !matches!(slot, Slot::Output) {
                return fail(format!(
                    "unknown {} is not an output: FlexPlate provides the derivatives of its \
                     outputs with respect to its inputs",
                    v.name
                ));
            }
            names.push(v.name);
        }
        let direction = HubMotion::from_array(&direction);
        let plate = if self.phase == Phase::Error {
            // As for the getters: the plate as it is, nothing recomputed.
            match self.plate.as_mut() {
                Some(plate) => plate,
                None => {
                    return fail("no derivatives: the error happened before the plate was built");
                }
            }
        } else {
            self.sync()?
        };
        let d = plate.output_derivative(&direction)?;
        for (out, name) in derivative.iter_mut().zip(names) {
            *out = output_value(&d, name)
                .ok_or_else(|| Fault::Error(format!("output {name} is not wired")))?;
        }
        Ok(Status::Ok)
    }

    pub fn model_exchange(&mut self) -> CallResult {
        fail("FlexPlate is a Co-Simulation FMU; Model Exchange functions are not supported")
    }

    // ---- status ------------------------------------------------------------------------

    fn status_kind(kind: i32) -> &'static str {
        match kind {
            FMI2_DO_STEP_STATUS => "fmi2DoStepStatus",
            FMI2_PENDING_STATUS => "fmi2PendingStatus",
            FMI2_LAST_SUCCESSFUL_TIME => "fmi2LastSuccessfulTime",
            FMI2_TERMINATED => "fmi2Terminated",
            _ => "an unknown fmi2StatusKind",
        }
    }

    /// Status inquiries that make no sense for this FMU (it never returns fmi2Pending).
    pub fn get_status(&mut self, kind: i32) -> CallResult {
        Err(Fault::Discard(format!(
            "{} is not available: fmi2DoStep completes synchronously and never returns \
             fmi2Pending",
            Self::status_kind(kind)
        )))
    }

    pub fn get_real_status(&mut self, kind: i32, value: &mut f64) -> CallResult {
        if kind == FMI2_LAST_SUCCESSFUL_TIME {
            *value = self.time;
            return Ok(Status::Ok);
        }
        self.get_status(kind)
    }

    pub fn get_boolean_status(&mut self, kind: i32, value: &mut i32) -> CallResult {
        if kind == FMI2_TERMINATED {
            // The FMU never asks to end the simulation.
            *value = 0;
            return Ok(Status::Ok);
        }
        self.get_status(kind)
    }

    // ---- FMU state --------------------------------------------------------------------

    fn capture(&mut self) -> CallResult<FmuState> {
        let phase = match self.working_phase() {
            // The plate holds the last good state: restoring it allows stepping again.
            Phase::StepFailed => Phase::StepComplete,
            p => p,
        };
        let plate = if matches!(phase, Phase::Instantiated | Phase::InitializationMode) {
            None
        } else if self.phase == Phase::Error {
            // As it is: no input set before the error is applied now (restore applies them).
            match &self.plate {
                Some(plate) => Some(plate.snapshot()),
                None => return fail("no plate to save: it could not be built"),
            }
        } else {
            Some(self.sync()?.snapshot())
        };
        Ok(FmuState {
            phase,
            params: self.params.clone(),
            inputs: self.inputs,
            rates: self.rates,
            start_time: self.start_time,
            stop_time: self.stop_time,
            time: self.time,
            plate,
        })
    }

    /// Checks a state before it replaces the instance's: sane values, a phase it can be
    /// restored in, and for a running plate a snapshot of the state's own parameters.
    fn check_state(&self, s: &FmuState) -> CallResult<()> {
        let bad = |msg: String| fail(format!("unusable FMU state: {msg}"));
        if matches!(
            s.phase,
            Phase::StartAndEnd | Phase::StepFailed | Phase::Error
        ) {
            return bad(format!("phase {:?} cannot be restored", s.phase));
        }
        let finite = s.inputs.iter().chain(&s.rates).all(|v| v.is_finite())
            && s.start_time.is_finite()
            && s.time.is_finite()
            && s.stop_time.is_none_or(f64::is_finite);
        if !finite {
            return bad("it holds non-finite values".into());
        }
        match &s.plate {
            None if !matches!(s.phase, Phase::Instantiated | Phase::InitializationMode) => {
                bad(format!("phase {:?} without a plate state", s.phase))
            }
            Some(snap) => {
                if snap.params != s.params {
                    return bad("its plate and parameters disagree".into());
                }
                s.params.validate()?;
                Ok(())
            }
            None => Ok(()),
        }
    }

    /// Continues from `s`, with its parameters and in its phase, whatever this instance's
    /// parameters and phase were (fresh, reset, failed or parameterized otherwise).
    fn restore(&mut self, s: &FmuState) -> CallResult {
        self.check_state(s)?;
        self.dirty = match &s.plate {
            Some(snap) => {
                let plate = self.restore_plate(snap)?;
                s.inputs != plate.hub().as_array() || s.rates != snap.rates.as_array()
            }
            None => true,
        };
        self.phase = s.phase;
        self.params = s.params.clone();
        self.inputs = s.inputs;
        self.rates = s.rates;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.time = s.time;
        Ok(Status::Ok)
    }

    /// Puts the plate at `snap`, first rebuilt from the snapshot's parameters when they are
    /// not the plate's (a state carries its parameters, FMI 2.0 §2.1.8).
    fn restore_plate(&mut self, snap: &Snapshot) -> CallResult<&Plate> {
        if self
            .plate
            .as_ref()
            .is_none_or(|p| p.params() != &snap.params)
        {
            let n = snap.state.d.len();
            if !Plate::holds_coordinates(&snap.params, n) {
                return fail(format!(
                    "unusable FMU state: {n} generalized coordinates do not fit its parameters"
                ));
            }
            self.plate = None; // the old plate's memory is freed before the new one is built
            self.plate = Some(Plate::try_new(&snap.params)?);
        }
        let plate = self.plate.as_mut().expect("built above");
        plate.restore(snap)?;
        Ok(plate)
    }

    fn not_ours(handle: usize) -> Fault {
        Fault::Error(format!(
            "FMUstate {handle:#x} does not belong to this instance (it is another instance's, \
             or was freed); it is not used"
        ))
    }

    fn store(&mut self, reuse: usize, state: FmuState) -> CallResult<usize> {
        if reuse != 0 {
            let slot = self
                .states
                .get_mut(&reuse)
                .ok_or_else(|| Self::not_ours(reuse))?;
            *slot = state;
            return Ok(reuse);
        }
        let handle = new_state_handle();
        self.states.insert(handle, state);
        Ok(handle)
    }

    fn stored(&self, handle: usize) -> CallResult<&FmuState> {
        self.states
            .get(&handle)
            .ok_or_else(|| Self::not_ours(handle))
    }

    /// fmi2GetFMUstate: a new state (`reuse` = 0) or overwrites the state `reuse`.
    pub fn get_fmu_state(&mut self, reuse: usize) -> CallResult<usize> {
        let state = self.capture()?;
        self.store(reuse, state)
    }

    pub fn set_fmu_state(&mut self, handle: usize) -> CallResult {
        let state = self.stored(handle)?.clone();
        self.restore(&state)
    }

    /// fmi2FreeFMUstate; handle 0 (NULL) is a no-op.
    pub fn free_fmu_state(&mut self, handle: usize) -> CallResult {
        if handle != 0 && self.states.remove(&handle).is_none() {
            return Err(Self::not_ours(handle));
        }
        Ok(Status::Ok)
    }

    pub fn serialized_fmu_state_size(&mut self, handle: usize) -> CallResult<usize> {
        Ok(blob::encode(self.stored(handle)?)?.len())
    }

    /// Writes the state to the start of `buffer`, which may be larger than the state.
    pub fn serialize_fmu_state(&mut self, handle: usize, buffer: &mut [u8]) -> CallResult {
        let bytes = blob::encode(self.stored(handle)?)?;
        let Some(start) = buffer.get_mut(..bytes.len()) else {
            return fail(format!(
                "size = {} bytes, but the state serializes to {} bytes (fmi2SerializedFMUstateSize)",
                buffer.len(),
                bytes.len()
            ));
        };
        start.copy_from_slice(&bytes);
        Ok(Status::Ok)
    }

    pub fn deserialize_fmu_state(&mut self, bytes: &[u8], reuse: usize) -> CallResult<usize> {
        let state = blob::decode(bytes)?;
        self.check_state(&state)?;
        self.store(reuse, state)
    }
}

/// The serialized FMU state: pointer-free, little-endian, versioned.
///
/// ```text
/// offset  size  content
/// 0       8     magic "FLXPLATE"
/// 8       4     format version (u32 LE)
/// 12      4     GUID length g (u32 LE)
/// 16      g     GUID of the build that wrote it (ASCII)
/// 16+g    8     payload length p (u64 LE)
/// 24+g    p     payload: postcard encoding of FmuState (f64 as IEEE-754 LE)
/// 24+g+p  8     FNV-1a 64 of all preceding bytes (u64 LE)
/// ```
pub mod blob {
    use super::{CallResult, FmuState, GUID, fail};

    pub const MAGIC: &[u8; 8] = b"FLXPLATE";
    /// 2: FactorMemo counts steps and sweeps; 3: and held sweeps; 4: the integrator's State
    /// gains a field, and a state restores into an instance of other parameters.
    pub const VERSION: u32 = 4;

    fn fnv1a(bytes: &[u8]) -> u64 {
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        for &b in bytes {
            h ^= b as u64;
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
        h
    }

    pub fn encode(state: &FmuState) -> CallResult<Vec<u8>> {
        let payload = postcard::to_allocvec(state)
            .map_err(|e| super::Fault::Error(format!("cannot serialize the FMU state: {e}")))?;
        Ok(frame(&payload))
    }

    /// Header, payload and checksum around a postcard payload (public for the fuzz harness,
    /// which frames arbitrary payloads to reach the decoder).
    pub fn frame(payload: &[u8]) -> Vec<u8> {
        let mut out = Vec::with_capacity(payload.len() + GUID.len() + 32);
        out.extend_from_slice(MAGIC);
        out.extend_from_slice(&VERSION.to_le_bytes());
        out.extend_from_slice(&(GUID.len() as u32).to_le_bytes());
        out.extend_from_slice(GUID.as_bytes());
        out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
        out.extend_from_slice(payload);
        let sum = fnv1a(&out);
        out.extend_from_slice(&sum.to_le_bytes());
        out
    }

    /// Reads `n` bytes at `*at`, or explains what is missing.
    fn take<'a>(bytes: &'a [u8], at: &mut usize, n: usize, what: &str) -> CallResult<&'a [u8]> {
        let end = at.checked_add(n).filter(|&e| e <= bytes.len());
        let Some(end) = end else {
            return fail(format!(
                "serialized FMU state of {} bytes is truncated: {what} missing",
                bytes.len()
            ));
        };
        let s = &bytes[*at..end];
        *at = end;
        Ok(s)
    }

    fn u32_at(bytes: &[u8], at: &mut usize, what: &str) -> CallResult<u32> {
        let s = take(bytes, at, 4, what)?;
        Ok(u32::from_le_bytes([s[0], s[1], s[2], s[3]]))
    }

    fn u64_at(bytes: &[u8], at: &mut usize, what: &str) -> CallResult<u64> {
        let s = take(bytes, at, 8, what)?;
        let mut a = [0u8; 8];
        a.copy_from_slice(s);
        Ok(u64::from_le_bytes(a))
    }

    /// Never panics: every malformed input is an error with a message.
    pub fn decode(bytes: &[u8]) -> CallResult<FmuState> {
        let mut at = 0;
        if take(bytes, &mut at, MAGIC.len(), "the magic")? != MAGIC {
            return fail("not a serialized FlexPlate FMU state (bad magic)");
        }
        let version = u32_at(bytes, &mut at, "the format version")?;
        if version != VERSION {
            return fail(format!(
                "serialized FMU state has format version {version}; this build reads version \
                 {VERSION} only (save the state again with this build)"
            ));
        }
        let guid_len = u32_at(bytes, &mut at, "the GUID length")? as usize;
        let guid = take(bytes, &mut at, guid_len, "the GUID")?;
        if guid != GUID.as_bytes() {
            return fail(format!(
                "serialized FMU state was written by another build of FlexPlate (guid {}); this \
                 build has guid {GUID}",
                String::from_utf8_lossy(guid)
            ));
        }
        let declared = u64_at(bytes, &mut at, "the payload length")?;
        let expected = (at as u64)
            .checked_add(declared)
            .and_then(|n| n.checked_add(8));
        if expected != Some(bytes.len() as u64) {
            return fail(format!(
                "serialized FMU state has {} bytes, but its header announces {}",
                bytes.len(),
                expected.map_or("more than 2^64".into(), |n| n.to_string())
            ));
        }
        let payload = take(bytes, &mut at, declared as usize, "the payload")?;
        let sum_at = at;
        let sum = u64_at(bytes, &mut at, "the checksum")?;
        if sum != fnv1a(&bytes[..sum_at]) {
            return fail("serialized FMU state is corrupt (checksum mismatch)");
        }
        match postcard::take_from_bytes::<FmuState>(payload) {
            Ok((state, [])) => Ok(state),
            Ok((_, rest)) => fail(format!(
                "serialized FMU state has {} unexpected trailing payload bytes",
                rest.len()
            )),
            Err(e) => fail(format!("serialized FMU state does not decode: {e}")),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::RefCell;
    use std::rc::Rc;

    fn instance() -> (Instance, Rc<RefCell<Vec<String>>>) {
        let log = Rc::new(RefCell::new(Vec::new()));
        let sink = log.clone();
        let logger = Logger::new(
            Box::new(move |s, c, m| sink.borrow_mut().push(format!("{s:?} {c} {m}"))),
            false,
        );
        let inst = Instance::new("t", FMI2_CO_SIMULATION, GUID, None, logger).unwrap();
        (inst, log)
    }

    #[test]
    fn every_variable_is_wired() {
        let p = Params::default();
        let o = Outputs::default();
        for (vr, v) in VARIABLES.iter().enumerate() {
            let (_, slot) = variable(vr as u32).unwrap();
            match slot {
                Slot::Input(i) => assert_eq!(INPUT_NAMES[i], v.name),
                Slot::Parameter => {
                    let value = param_value(&p, v.name).expect(v.name);
                    assert_eq!(value, v.start, "{}", v.name);
                    let mut q = p.clone();
                    set_param_value(&mut q, v.name, value).unwrap();
                    assert_eq!(q, p);
                }
                Slot::Output => assert!(output_value(&o, v.name).is_some(), "{}", v.name),
            }
        }
        assert!(variable(VARIABLES.len() as u32).is_err());
    }

    #[test]
    fn masks_follow_the_reference_fmus() {
        assert!(Call::DoStep.allowed(Phase::StepComplete));
        assert!(!Call::DoStep.allowed(Phase::StepFailed));
        assert!(!Call::GetReal.allowed(Phase::Instantiated));
        assert!(Call::SetReal.allowed(Phase::StepComplete));
        assert!(!Call::SetReal.allowed(Phase::Terminated));
        assert!(Call::Terminate.allowed(Phase::StepFailed));
        assert!(!Call::CancelStep.allowed(Phase::StepComplete));
        assert_eq!(Call::GetFMUstate.name(), "fmi2GetFMUstate");
        assert_eq!(Call::ModelExchange("SetTime").name(), "fmi2SetTime");
    }

    #[test]
    fn refused_multi_set_changes_nothing() {
        let (mut inst, _) = instance();
        let before = inst.inputs;
        let err = inst.set_real(&[1, 2], &[3.0, f64::NAN]).unwrap_err();
        assert!(matches!(err, Fault::Error(m) if m.contains("omega_3")));
        assert_eq!(inst.inputs, before);
    }

    #[test]
    fn blob_rejects_garbage_without_panicking() {
        let (mut inst, _) = instance();
        let token = inst.get_fmu_state(0).unwrap();
        let good = blob::encode(inst.stored(token).unwrap()).unwrap();
        assert_eq!(blob::decode(&good).unwrap(), *inst.stored(token).unwrap());
        // Every truncation, and every single-byte corruption, is an error.
        for n in 0..good.len() {
            assert!(blob::decode(&good[..n]).is_err());
            let mut bad = good.clone();
            bad[n] ^= 0x5a;
            assert!(blob::decode(&bad).is_err(), "byte {n}");
        }
        // Pseudo-random bytes.
        let mut x: u64 = 0x1234_5678;
        for len in [0, 1, 7, 8, 16, 64, 300] {
            let bytes: Vec<u8> = (0..len)
                .map(|_| {
                    x ^= x << 13;
                    x ^= x >> 7;
                    x ^= x << 17;
                    x as u8
                })
                .collect();
            assert!(blob::decode(&bytes).is_err());
        }
    }

    #[test]
    fn well_framed_garbage_payloads_never_panic() {
        // Past the header and checksum, the payload decoder and the state checks must cope
        // with anything: mutated, truncated and random payloads of a running plate's state.
        let (mut inst, _) = instance();
        inst.enter_initialization_mode().unwrap();
        inst.exit_initialization_mode().unwrap();
        inst.set_real(&[4], &[2.0]).unwrap();
        inst.do_step(0.0, 0.01).unwrap();
        let state = inst.capture().unwrap();
        let payload = postcard::to_allocvec(&state).unwrap();
        let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
        let mut next = move || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x
        };
        for round in 0..2000 {
            let mut p = payload.clone();
            match round % 3 {
                0 => {
                    for _ in 0..1 + next() % 4 {
                        let i = (next() as usize) % p.len();
                        p[i] = next() as u8;
                    }
                }
                1 => p.truncate((next() as usize) % p.len()),
                _ => p = (0..next() % 512).map(|_| next() as u8).collect(),
            }
            if let Ok(s) = blob::decode(&blob::frame(&p)) {
                // Decoded: the state checks decide; restoring must not panic either.
                if inst.check_state(&s).is_ok() {
                    let _ = inst.restore(&s);
                }
            }
        }
        inst.restore(&state).unwrap();
    }

    #[test]
    fn a_panic_is_fatal_and_poisons_the_instance() {
        let (mut inst, log) = instance();
        let status = inst.call(Call::SetupExperiment, |_| panic!("boom 100%"));
        assert_eq!(status, Status::Fatal);
        assert_eq!(inst.call(Call::Reset, Instance::reset), Status::Error);
        let log = log.borrow();
        assert!(log[0].contains("logStatusFatal fmi2SetupExperiment: internal error: boom 100%"));
        assert!(log[1].contains("unusable after a fatal error"));
    }

    #[test]
    fn warnings_and_errors_always_pass_the_categories_filter_the_rest() {
        let (mut inst, log) = instance(); // loggingOn = false
        let all = |inst: &Instance| {
            inst.logger.event(|| "event".into());
            for (status, text) in [
                (Status::Warning, "warning"),
                (Status::Discard, "discard"),
                (Status::Error, "error"),
            ] {
                inst.logger.log(status, text);
            }
        };
        let logged = |log: &Rc<RefCell<Vec<String>>>| -> Vec<String> {
            let m = log
                .borrow()
                .iter()
                .map(|m| m.rsplit(' ').next().unwrap().to_string())
                .collect();
            log.borrow_mut().clear();
            m
        };
        // FMI 2.0 §2.1.3: a returned fmi2Warning or fmi2Error has called the logger.
        all(&inst);
        assert_eq!(logged(&log), ["warning", "error"]);
        inst.set_debug_logging(true, &[]).unwrap();
        all(&inst);
        assert_eq!(logged(&log), ["event", "warning", "discard", "error"]);
        // On with categories: only those from then on.
        inst.set_debug_logging(true, &["logStatusDiscard"]).unwrap();
        all(&inst);
        assert_eq!(logged(&log), ["warning", "discard", "error"]);
        inst.set_debug_logging(true, &["logEvents"]).unwrap();
        all(&inst);
        assert_eq!(logged(&log), ["event", "warning", "error"]);
        // Off with categories: those off, the others as they were.
        inst.set_debug_logging(true, &[LOG_ALL]).unwrap();
        inst.set_debug_logging(false, &["logEvents"]).unwrap();
        all(&inst);
        assert_eq!(logged(&log), ["warning", "discard", "error"]);
        // An unknown category changes nothing and names itself and the valid ones.
        let err = inst.set_debug_logging(false, &["logStatusDiscard", "nonsense"]);
        assert!(
            matches!(&err, Err(Fault::Error(m)) if m.contains("\"nonsense\"")
                && m.contains("logEvents, logStatusWarning, logStatusDiscard, logStatusError, logStatusFatal, logAll")),
            "{err:?}"
        );
        all(&inst);
        assert_eq!(logged(&log), ["warning", "discard", "error"]);
    }

    #[test]
    fn the_error_state_allows_what_the_standard_allows() {
        let allowed_in_error = [
            Call::SetDebugLogging,
            Call::Reset,
            Call::FreeInstance,
            Call::GetReal,
            Call::GetInteger,
            Call::GetBoolean,
            Call::GetString,
            Call::GetFMUstate,
            Call::SetFMUstate,
            Call::FreeFMUstate,
            Call::SerializedFMUstateSize,
            Call::SerializeFMUstate,
            Call::DeSerializeFMUstate,
            Call::GetDirectionalDerivative,
            Call::GetRealOutputDerivatives,
        ];
        let refused_in_error = [
            Call::SetupExperiment,
            Call::EnterInitializationMode,
            Call::ExitInitializationMode,
            Call::Terminate,
            Call::SetReal,
            Call::SetInteger,
            Call::SetBoolean,
            Call::SetString,
            Call::SetRealInputDerivatives,
            Call::DoStep,
            Call::CancelStep,
            Call::GetStatus,
            Call::GetRealStatus,
            Call::GetIntegerStatus,
            Call::GetBooleanStatus,
            Call::GetStringStatus,
        ];
        assert!(allowed_in_error.iter().all(|c| c.allowed(Phase::Error)));
        assert!(refused_in_error.iter().all(|c| !c.allowed(Phase::Error)));
        // An fmi2Error, an illegal call included, enters it; fmi2Reset leaves it.
        let (mut inst, log) = instance();
        assert_eq!(
            inst.call(Call::DoStep, |i| i.do_step(0.0, 0.1)),
            Status::Error
        );
        assert_eq!(inst.phase(), Phase::Error);
        assert_eq!(inst.call(Call::Reset, Instance::reset), Status::Ok);
        assert_eq!(inst.phase(), Phase::Instantiated);
        let status = inst.call(Call::SetReal, |i| i.set_real(&[0], &[f64::NAN]));
        assert_eq!(status, Status::Error);
        let status = inst.call(Call::SetReal, |i| i.set_real(&[0], &[1.0]));
        assert_eq!(status, Status::Error);
        assert!(log.borrow().last().unwrap().contains(
            "fmi2SetReal: illegal call sequence (the instance is in Error; fmi2SetFMUstate or \
             fmi2Reset leave it)"
        ));
    }

    #[test]
    fn a_step_a_smaller_step_could_complete_is_discarded_a_blow_up_is_an_error() {
        let (mut inst, _) = instance();
        inst.phase = Phase::StepComplete;
        let singular = inst.step_fault(Error::Singular("pivot 0".into()));
        assert!(matches!(singular, Fault::Discard(m) if m.contains("a smaller step may succeed")));
        assert_eq!(inst.phase(), Phase::StepFailed);
        inst.phase = Phase::StepComplete;
        let too_long = inst.step_fault(Error::InvalidStep("1e10 internal steps".into()));
        assert!(matches!(too_long, Fault::Discard(_)));
        inst.phase = Phase::StepComplete;
        let diverged = Error::Diverged {
            time: 1.0,
            reason: "tip deflection".into(),
        };
        assert!(matches!(inst.step_fault(diverged), Fault::Error(m) if m.contains("is kept")));
        assert_eq!(
            inst.phase(),
            Phase::StepComplete,
            "the guard enters the error state"
        );
    }

    #[test]
    fn handles_are_unique_across_instances() {
        let (mut a, _) = instance();
        let (mut b, _) = instance();
        let ha = a.get_fmu_state(0).unwrap();
        let hb = b.get_fmu_state(0).unwrap();
        assert_ne!(ha, hb);
        let err = b.set_fmu_state(ha).unwrap_err();
        assert!(matches!(err, Fault::Error(m) if m.contains("does not belong to this instance")));
        assert!(b.free_fmu_state(ha).is_err());
        assert!(a.set_fmu_state(ha).is_ok());
    }
}
