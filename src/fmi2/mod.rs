//! FMI 2.0 Co-Simulation over the version-neutral [`crate::slave::Slave`]: what FMI 2 adds,
//! without any raw pointer; [`ffi`] only turns C arguments into slices and forwards.
//!
//! - State machine (the masks of the Reference FMUs): [`Phase`] and [`Call::allowed`]. A call
//!   in a phase that does not allow it logs "fmi2X: illegal call sequence" and returns fmi2Error.
//! - Every fmi2Error leaves the instance in the error state of FMI 2.0 §4.2.4 ([`Phase::Error`],
//!   the slave frozen): only getters (for debugging), the FMU-state functions,
//!   fmi2SetDebugLogging, fmi2Reset and fmi2FreeInstance are accepted there; fmi2SetFMUstate or
//!   fmi2Reset leave it.
//! - A step that a smaller step could complete returns fmi2Discard and moves to StepFailed
//!   (fmi2LastSuccessfulTime is the start of the step); a blown-up solution returns fmi2Error.
//! - Types: Real, Integer, Boolean and String; enumerations are read and written with
//!   fmi2Get/SetInteger. There is no String variable: any value reference is refused.
//! - fmi2SetRealInputDerivatives: order 1 ramps the inputs over the next steps; higher orders
//!   are ignored with an fmi2Warning.
//! - Logging: a returned fmi2Warning or fmi2Error has always called the logger (FMI 2.0
//!   §2.1.3); events and fmi2Discard messages follow loggingOn and fmi2SetDebugLogging
//!   ([`crate::slave::log`]).
//! - A panic inside a call is caught ([`Instance::call`], [`slave::guard`]): fmi2Fatal, and
//!   the instance refuses everything but fmi2FreeInstance afterwards.

#[allow(unsafe_code)]
pub mod ffi;

use crate::slave::log::{Logger, Severity};
use crate::slave::{self, AnySlave, CallResult, Failure, Fault, Names, Outcome, registry};
use crate::variables::{VarType, Variable};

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

impl From<Outcome> for Status {
    fn from(o: Outcome) -> Self {
        match o {
            Outcome::Ok => Status::Ok,
            Outcome::Warning => Status::Warning,
        }
    }
}

/// fmi2Type of fmi2Instantiate.
pub const FMI2_MODEL_EXCHANGE: i32 = 0;
pub const FMI2_CO_SIMULATION: i32 = 1;

/// fmi2StatusKind.
pub const FMI2_DO_STEP_STATUS: i32 = 0;
pub const FMI2_PENDING_STATUS: i32 = 1;
pub const FMI2_LAST_SUCCESSFUL_TIME: i32 = 2;
pub const FMI2_TERMINATED: i32 = 3;

/// How the slave's messages name FMI 2's functions.
static NAMES: Names = Names {
    instantiate: "fmi2Instantiate",
    setup_experiment: "fmi2SetupExperiment",
    exit_initialization_mode: "fmi2ExitInitializationMode",
    do_step: "fmi2DoStep",
    free_instance: "fmi2FreeInstance",
    get_fmu_state: "fmi2GetFMUstate",
    serialized_fmu_state_size: "fmi2SerializedFMUstateSize",
    reset: "fmi2Reset",
    last_successful_time: "fmi2LastSuccessfulTime",
    fmu_state: "FMUstate",
};

/// The phases of the Co-Simulation state machine. `StartAndEnd` is before fmi2Instantiate
/// and after fmi2FreeInstance: no instance is ever in it. `StepFailed` follows an fmi2Discard
/// of fmi2DoStep, `Error` any fmi2Error (FMI 2.0 §4.2.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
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

fn fail<T>(msg: impl Into<String>) -> CallResult<T> {
    Err(Fault::error(msg))
}

/// The FMI base type a variable is accessed with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Access {
    Real,
    Integer,
    Boolean,
    String,
}

/// FMI 2's type rule: the variable `v` can be accessed as `want`.
fn check_access(v: &Variable, want: Access) -> CallResult<()> {
    let have = match v.ty {
        VarType::Real => Access::Real,
        // FMI 2.0 reads and writes enumerations with fmi2Get/SetInteger.
        VarType::Integer | VarType::Enumeration(..) => Access::Integer,
        VarType::Boolean => Access::Boolean,
    };
    if have == want {
        Ok(())
    } else {
        fail(format!(
            "{} is {have:?}, it cannot be accessed as {want:?}",
            v.name
        ))
    }
}

/// One FMI 2 instance: the slave (of the model its GUID names) and what FMI 2 adds to it.
pub struct Instance {
    slave: AnySlave,
}

impl Instance {
    /// fmi2Instantiate: checks the GUID, which picks the model ([`registry::by_guid`]), and
    /// the interface type. On refusal the reason is logged (always, as an error) and
    /// returned.
    pub fn new(
        name: &str,
        fmu_type: i32,
        guid: &str,
        resource_location: Option<&str>,
        logger: Logger,
    ) -> Result<Instance, String> {
        let refuse = |msg: String| {
            let msg = format!("fmi2Instantiate: {msg}");
            logger.log(Severity::Error, &msg);
            Err(msg)
        };
        let model = match registry::by_guid(guid) {
            Ok(model) => model,
            Err(refusal) => return refuse(refusal),
        };
        if fmu_type != FMI2_CO_SIMULATION {
            return refuse(format!(
                "fmuType {fmu_type} requested, but {} is a Co-Simulation FMU only \
                 (fmuType {FMI2_CO_SIMULATION})",
                model.identity.model_identifier
            ));
        }
        Ok(Instance {
            slave: model.instantiate(&NAMES, name, resource_location, logger),
        })
    }

    pub fn name(&self) -> &str {
        self.slave.name()
    }

    /// The FMI 2 phase: the slave's, or Error while it is frozen.
    pub fn phase(&self) -> Phase {
        if self.slave.frozen() {
            return Phase::Error;
        }
        match self.slave.phase() {
            slave::Phase::Instantiated => Phase::Instantiated,
            slave::Phase::Initialization => Phase::InitializationMode,
            slave::Phase::Stepping => Phase::StepComplete,
            slave::Phase::StepFailed => Phase::StepFailed,
            slave::Phase::Terminated => Phase::Terminated,
        }
    }

    pub fn time(&self) -> f64 {
        self.slave.time()
    }

    /// The one guard ([`slave::guard`]: unusable after a panic, `catch_unwind`, fault →
    /// log) with FMI 2's rules: the phase must allow the call, and an fmi2Error, an illegal
    /// call included, leaves the instance in the error state (the slave frozen).
    pub fn call<S: Into<Status>>(
        &mut self,
        call: Call,
        body: impl FnOnce(&mut Instance) -> CallResult<S>,
    ) -> Status {
        let phase = self.phase();
        let illegal = (!call.allowed(phase)).then(|| {
            format!(
                "illegal call sequence (the instance is in {phase:?}{})",
                if phase == Phase::Error {
                    "; fmi2SetFMUstate or fmi2Reset leave it"
                } else {
                    ""
                }
            )
        });
        let result = slave::guard(
            self,
            |i| &mut i.slave,
            || call.name(),
            |i| match illegal {
                Some(msg) => Err(Fault::error(msg)),
                None => body(i),
            },
        );
        match result {
            Ok(status) => status.into(),
            Err(Failure::Discard) => Status::Discard,
            Err(Failure::Error) => {
                self.slave.freeze();
                Status::Error
            }
            Err(Failure::Fatal) => Status::Fatal,
            Err(Failure::Unusable) => Status::Error,
        }
    }

    // ---- get and set, with FMI 2's types ----------------------------------------------------

    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> CallResult {
        self.slave
            .get_values(vrs, |v| check_access(v, Access::Real), |k, v| values[k] = v)
    }

    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> CallResult {
        self.slave.get_values(
            vrs,
            |v| check_access(v, Access::Integer),
            |k, v| values[k] = v as i32,
        )
    }

    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [i32]) -> CallResult {
        self.slave.get_values(
            vrs,
            |v| check_access(v, Access::Boolean),
            |k, v| values[k] = (v != 0.0) as i32,
        )
    }

    /// There are no String variables: any value reference is refused.
    pub fn get_string(&mut self, vrs: &[u32]) -> CallResult {
        self.slave
            .get_values(vrs, |v| check_access(v, Access::String), |_, _| {})
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> CallResult {
        self.slave
            .set_values(vrs, values, |v| check_access(v, Access::Real))
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> CallResult {
        let values: Vec<f64> = values.iter().map(|&v| v as f64).collect();
        self.slave
            .set_values(vrs, &values, |v| check_access(v, Access::Integer))
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> CallResult {
        let values: Vec<f64> = values.iter().map(|&v| (v != 0) as i32 as f64).collect();
        self.slave
            .set_values(vrs, &values, |v| check_access(v, Access::Boolean))
    }

    pub fn set_string(&mut self, vrs: &[u32]) -> CallResult {
        let zeros = vec![0.0; vrs.len()];
        self.slave
            .set_values(vrs, &zeros, |v| check_access(v, Access::String))
    }

    /// fmi2SetRealInputDerivatives: order 1 ramps the inputs over the next steps; higher
    /// orders are ignored with a warning (the hub motion inside a step is linear in time).
    pub fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> CallResult {
        let ignored = self.slave.set_input_rates(vrs, orders, values)?;
        if ignored.is_empty() {
            return Ok(Outcome::Ok);
        }
        self.slave.log(
            Severity::Warning,
            &format!(
                "{}: derivatives of order 2 and higher are ignored, the inputs are interpolated \
                 linearly over a step: {}",
                Call::SetRealInputDerivatives.name(),
                ignored.join(", ")
            ),
        );
        Ok(Outcome::Warning)
    }

    pub fn get_real_output_derivatives(&mut self) -> CallResult {
        fail("output derivatives are not provided (maxOutputDerivativeOrder=\"0\")")
    }

    pub fn cancel_step(&mut self) -> CallResult {
        fail("fmi2DoStep never returns fmi2Pending, so there is no step to cancel")
    }

    pub fn model_exchange(&mut self) -> CallResult {
        fail(format!(
            "{} is a Co-Simulation FMU; Model Exchange functions are not supported",
            self.slave.table().model_identifier
        ))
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
        Err(Fault::discard(format!(
            "{} is not available: fmi2DoStep completes synchronously and never returns \
             fmi2Pending",
            Self::status_kind(kind)
        )))
    }

    pub fn get_real_status(&mut self, kind: i32, value: &mut f64) -> CallResult {
        if kind == FMI2_LAST_SUCCESSFUL_TIME {
            *value = self.slave.time();
            return Ok(Outcome::Ok);
        }
        self.get_status(kind)
    }

    pub fn get_boolean_status(&mut self, kind: i32, value: &mut i32) -> CallResult {
        if kind == FMI2_TERMINATED {
            // The FMU never asks to end the simulation.
            *value = 0;
            return Ok(Outcome::Ok);
        }
        self.get_status(kind)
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
        let guid = crate::slave::flexplate::IDENTITY.guid;
        let inst = Instance::new("t", FMI2_CO_SIMULATION, guid, None, logger).unwrap();
        (inst, log)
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
    fn a_panic_is_fatal_and_poisons_the_instance() {
        let (mut inst, log) = instance();
        let status = inst.call(Call::SetupExperiment, |_| -> CallResult {
            panic!("boom 100%")
        });
        assert_eq!(status, Status::Fatal);
        assert_eq!(inst.call(Call::Reset, |i| i.slave.reset()), Status::Error);
        let log = log.borrow();
        assert!(log[0].contains("logStatusFatal fmi2SetupExperiment: internal error: boom 100%"));
        assert!(log[1].contains("unusable after a fatal error"));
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
            inst.call(Call::DoStep, |i| i.slave.do_step(0.0, 0.1)),
            Status::Error
        );
        assert_eq!(inst.phase(), Phase::Error);
        assert_eq!(inst.call(Call::Reset, |i| i.slave.reset()), Status::Ok);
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
    fn a_discarded_step_fails_the_step_and_keeps_its_start() {
        let (mut inst, log) = instance();
        let status = inst.call(Call::SetDebugLogging, |i| {
            i.slave.set_debug_logging(true, &[])
        });
        assert_eq!(status, Status::Ok);
        assert_eq!(
            inst.call(Call::EnterInitializationMode, |i| i
                .slave
                .enter_initialization_mode()),
            Status::Ok
        );
        assert_eq!(
            inst.call(Call::ExitInitializationMode, |i| i
                .slave
                .exit_initialization_mode()),
            Status::Ok
        );
        // More than 10^9 internal steps: a smaller step can succeed.
        assert_eq!(
            inst.call(Call::DoStep, |i| i.slave.do_step(0.0, 1e12)),
            Status::Discard
        );
        assert_eq!(inst.phase(), Phase::StepFailed);
        let mut t = f64::NAN;
        let status = inst.call(Call::GetRealStatus, |i| {
            i.get_real_status(FMI2_LAST_SUCCESSFUL_TIME, &mut t)
        });
        assert_eq!((status, t), (Status::Ok, 0.0));
        let last = log.borrow().last().cloned().unwrap_or_default();
        assert!(
            last.contains("(fmi2GetFMUstate retrieves it)")
                && last.contains("(fmi2LastSuccessfulTime = 0 s)"),
            "{last}"
        );
    }

    #[test]
    fn types_are_checked_with_fmi2_names() {
        let (mut inst, _) = instance();
        let disc = crate::variables::flexplate::index_of("discretization").unwrap() as u32;
        let mut v = [0];
        inst.get_integer(&[disc], &mut v).unwrap();
        assert_eq!(v, [1]);
        let err = inst.get_real(&[disc], &mut [0.0]).unwrap_err();
        assert_eq!(
            err.message,
            "discretization is Integer, it cannot be accessed as Real"
        );
        assert!(inst.get_string(&[]).is_ok());
        assert!(inst.set_string(&[0]).is_err());
    }
}
