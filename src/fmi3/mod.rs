//! FMI 3.0 Co-Simulation over the version-neutral [`crate::slave::Slave`]: FMI 3's state
//! machine, types and wording; [`ffi`] only turns C arguments into slices and forwards.
//!
//! - State machine (FMI 3.0 §2.3 and §4.2, Co-Simulation without Event Mode: `hasEventMode =
//!   false`, `eventModeUsed` must be false): [`Phase`] and [`Call::mask`]. Instantiated →
//!   fmi3EnterInitializationMode (which takes the experiment: tolerance, start and stop time)
//!   → InitializationMode → fmi3ExitInitializationMode → StepMode → fmi3Terminate →
//!   Terminated; Instantiated ⇄ ConfigurationMode by fmi3Enter/ExitConfigurationMode. Every fmi3Error, an illegal call included, enters Terminated (FMI 3.0 §2.3.1,
//!   super state FMU State Settable): getters (for debugging), the FMU-state functions,
//!   fmi3Reset and fmi3FreeInstance remain; the slave keeps its phase, so an FMU state saved
//!   then is the one before the error. fmi3Discard of fmi3DoStep keeps the state of the start
//!   of the step and stays in StepMode, so the importer can retry with a smaller step (FMI 3
//!   has no StepFailed). A caught panic is fmi3Fatal; then only fmi3FreeInstance is accepted.
//! - Types: Float64 (the table's Real), Int32 (Integer), Boolean, Enumeration through
//!   fmi3Get/SetInt64 (FMI 3.0 §2.2.6.2), and UInt64 for the structural parameters (those
//!   that size an array output, `ModelTable::is_structural`); every other type has no
//!   variable, so any value reference is refused with a message and (NULL, 0) is fine.
//!   `time` (the independent variable, value reference [`capabilities::TIME_VALUE_REFERENCE`])
//!   reads as the instance's time and cannot be set.
//! - Arrays (a table's `arrays`, value references after its rows; FlexPlate's `deflection_u3`,
//!   u3 at the corners of every element): row-major. nValues must be the sum of one per
//!   scalar and the product of the dimensions per array. Configuration Mode (from Instantiated)
//!   takes the structural parameters; so does Instantiated, for importers that set all start
//!   values there ([`Instance::settable`]).
//! - Messages go through the slave's logger: warnings, errors and fatal errors always (as the
//!   Reference FMUs do: an error nobody sees helps nobody), events and discards as loggingOn
//!   and fmi3SetDebugLogging say. The slave words its own messages with FMI 3's names
//!   ([`Names`]).
//! - Not provided, refused with fmi3Error and a message: Model Exchange, Scheduled Execution,
//!   Event Mode (and what only it allows: fmi3EnterStepMode, fmi3UpdateDiscreteStates,
//!   fmi3EvaluateDiscreteStates, clocks), Reconfiguration Mode (no tunable structural
//!   parameter) and output derivatives (`maxOutputDerivativeOrder = 0`); see
//!   [`capabilities`].

#[allow(unsafe_code)]
pub mod ffi;

pub mod capabilities;

use crate::slave::log::{Logger, Severity};
use crate::slave::{self, AnySlave, CallResult, Failure, Fault, Names, Outcome, registry};
use crate::variables::{ArrayVariable, Causality, Dependence, ModelTable, VarType, Variable};
use capabilities::TIME_VALUE_REFERENCE;

/// fmi3Status. FMI 3 has no fmi2Pending.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
#[repr(i32)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
}

impl From<Outcome> for Status {
    fn from(o: Outcome) -> Self {
        match o {
            Outcome::Ok => Status::Ok,
            Outcome::Warning => Status::Warning,
        }
    }
}

/// How the slave's messages name FMI 3's functions.
static NAMES: Names = Names {
    instantiate: "fmi3InstantiateCoSimulation",
    setup_experiment: "fmi3EnterInitializationMode",
    exit_initialization_mode: "fmi3ExitInitializationMode",
    do_step: "fmi3DoStep",
    free_instance: "fmi3FreeInstance",
    get_fmu_state: "fmi3GetFMUState",
    serialized_fmu_state_size: "fmi3SerializedFMUStateSize",
    reset: "fmi3Reset",
    last_successful_time: "lastSuccessfulTime",
    fmu_state: "FMUState",
};

/// fmi3DependencyKind.
pub const FMI3_DEPENDENT: i32 = 5;

/// The states of the Co-Simulation state machine this FMU can be in (no Event, Reconfiguration,
/// Intermediate Update or Clock Activation Mode).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    Instantiated,
    /// Entered from Instantiated to set the structural parameters (left to Instantiated).
    ConfigurationMode,
    InitializationMode,
    StepMode,
    Terminated,
}

impl Phase {
    const fn bit(self) -> u32 {
        1 << self as u32
    }

    /// The FMI 3 state of the slave's phase (after fmi3SetFMUState).
    fn of(p: slave::Phase) -> Phase {
        match p {
            slave::Phase::Instantiated => Phase::Instantiated,
            slave::Phase::Initialization => Phase::InitializationMode,
            slave::Phase::Stepping | slave::Phase::StepFailed => Phase::StepMode,
            slave::Phase::Terminated => Phase::Terminated,
        }
    }
}

const INSTANTIATED: u32 = Phase::Instantiated.bit();
const CONFIGURATION: u32 = Phase::ConfigurationMode.bit();
const INIT: u32 = Phase::InitializationMode.bit();
const STEP: u32 = Phase::StepMode.bit();
const TERMINATED: u32 = Phase::Terminated.bit();
const ANY: u32 = INSTANTIATED | CONFIGURATION | INIT | STEP | TERMINATED;

/// Every fmi3 function that takes an instance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    EnterConfigurationMode,
    ExitConfigurationMode,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    /// fmi3Get{type}; the type name as in the function name.
    Get(&'static str),
    /// fmi3Set{type}.
    Set(&'static str),
    GetNumberOfVariableDependencies,
    GetVariableDependencies,
    GetFMUState,
    SetFMUState,
    FreeFMUState,
    SerializedFMUStateSize,
    SerializeFMUState,
    DeserializeFMUState,
    GetDirectionalDerivative,
    GetAdjointDerivative,
    GetOutputDerivatives,
    DoStep,
    /// A function this FMU does not provide (its name without "fmi3"), refused in every state
    /// with a message saying why.
    Refused(&'static str),
}

impl Call {
    /// The states in which the call is allowed (FMI 3.0 §2.3 and §4.2.1, Co-Simulation).
    pub const fn mask(self) -> u32 {
        use Call::*;
        match self {
            SetDebugLogging | Reset => ANY,
            // The structural parameters are fixed (none is tunable): from Instantiated only.
            EnterConfigurationMode => INSTANTIATED,
            ExitConfigurationMode => CONFIGURATION,
            EnterInitializationMode => INSTANTIATED,
            ExitInitializationMode => INIT,
            Terminate => STEP,
            Get(_) => ANY,
            // In Configuration Mode only the structural parameters ([`Instance::settable`]).
            Set(_) => INSTANTIATED | CONFIGURATION | INIT | STEP,
            GetNumberOfVariableDependencies | GetVariableDependencies => ANY,
            GetFMUState
            | SetFMUState
            | FreeFMUState
            | SerializedFMUStateSize
            | SerializeFMUState
            | DeserializeFMUState => ANY,
            GetDirectionalDerivative | GetAdjointDerivative => INIT | STEP | TERMINATED,
            GetOutputDerivatives => STEP | TERMINATED,
            DoStep => STEP,
            Refused(_) => ANY,
        }
    }

    pub const fn allowed(self, phase: Phase) -> bool {
        self.mask() & phase.bit() != 0
    }

    pub fn name(self) -> String {
        match self {
            Call::Get(ty) => format!("fmi3Get{ty}"),
            Call::Set(ty) => format!("fmi3Set{ty}"),
            Call::Refused(name) => format!("fmi3{name}"),
            other => format!("fmi3{other:?}"),
        }
    }
}

fn fail<T>(msg: impl Into<String>) -> CallResult<T> {
    Err(Fault::error(msg))
}

/// The FMI 3 type a variable is accessed with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Type {
    Float32,
    Float64,
    Int8,
    UInt8,
    Int16,
    UInt16,
    Int32,
    UInt32,
    /// Also the access type of Enumeration variables.
    Int64,
    UInt64,
    Boolean,
    String,
    Binary,
    Clock,
}

/// A value reference: the independent variable, a row of the table or an array output.
#[derive(Clone, Copy, Debug)]
enum Var {
    Time,
    Row(u32, &'static Variable),
    /// Index in the table's arrays.
    Array(usize, &'static ArrayVariable),
}

fn lookup(t: &ModelTable, vr: u32) -> CallResult<Var> {
    if vr == TIME_VALUE_REFERENCE {
        return Ok(Var::Time);
    }
    if let Some(v) = t.variables.get(vr as usize) {
        return Ok(Var::Row(vr, v));
    }
    let index = vr.checked_sub(t.array_value_reference(0));
    match index.and_then(|i| t.arrays.get(i as usize).map(|a| (i as usize, a))) {
        Some((index, a)) => Ok(Var::Array(index, a)),
        None => fail(format!(
            "unknown value reference {vr} (this FMU has 0..{}, and {TIME_VALUE_REFERENCE} for time)",
            t.variables.len() + t.arrays.len() - 1
        )),
    }
}

/// The type name of a variable in the FMI 3 description and the type it is accessed with.
fn type_of(t: &ModelTable, var: Var) -> (&'static str, Type) {
    match var {
        Var::Time | Var::Array(..) => ("Float64", Type::Float64),
        // A structural parameter sizes an array: FMI 3.0 makes it UInt64.
        Var::Row(_, v) if t.is_structural(v.name) => ("UInt64", Type::UInt64),
        Var::Row(_, v) => match v.ty {
            VarType::Real => ("Float64", Type::Float64),
            VarType::Integer => ("Int32", Type::Int32),
            VarType::Boolean => ("Boolean", Type::Boolean),
            VarType::Enumeration(..) => ("Enumeration", Type::Int64),
        },
    }
}

fn name_of(var: Var) -> &'static str {
    match var {
        Var::Time => "time",
        Var::Row(_, v) => v.name,
        Var::Array(_, a) => a.name,
    }
}

/// Checks that every value reference exists and is accessed with `want`; the variables.
fn typed(t: &ModelTable, vrs: &[u32], want: Type) -> CallResult<Vec<Var>> {
    vrs.iter()
        .map(|&vr| {
            let var = lookup(t, vr)?;
            let (declared, access) = type_of(t, var);
            if access != want {
                let with = match access {
                    Type::Int64 => "fmi3GetInt64/fmi3SetInt64".to_string(),
                    other => format!("fmi3Get{other:?}/fmi3Set{other:?}"),
                };
                return fail(format!(
                    "{} (value reference {vr}) is {declared}: access it with {with}, not as {want:?}",
                    name_of(var)
                ));
            }
            Ok(var)
        })
        .collect()
}

/// For scalars nValues must equal nValueReferences (FMI 3.0 §2.2.6.2); see
/// [`Instance::check_values`] for arrays.
fn check_counts(n_vrs: usize, n_values: usize) -> CallResult<()> {
    if n_vrs != n_values {
        return fail(format!(
            "nValues = {n_values}, but the {n_vrs} value references are scalars and need \
             {n_vrs} values"
        ));
    }
    Ok(())
}

/// The refusal of `function`, an instantiation of an interface type this FMU does not have
/// (`element`: its element in the description), naming the model the token names.
pub fn co_simulation_only(function: &str, token: Option<&str>, element: &str) -> String {
    let model = token
        .and_then(|t| registry::by_token(t).ok())
        .map_or("this FMU", |e| e.identity.model_identifier);
    format!(
        "{function}: {model} is a Co-Simulation FMU only (no <{element}> element); use \
         fmi3InstantiateCoSimulation"
    )
}

/// One FMI 3 Co-Simulation instance: the slave (of the model its token names) and FMI 3's
/// state machine over it.
pub struct Instance {
    slave: AnySlave,
    phase: Phase,
}

/// What fmi3InstantiateCoSimulation was asked for, beyond name, token and resources.
#[derive(Clone, Copy, Debug, Default)]
pub struct Requests {
    pub event_mode_used: bool,
    pub early_return_allowed: bool,
    pub n_required_intermediate_variables: usize,
}

impl Instance {
    /// fmi3InstantiateCoSimulation: checks the name, the token and what the importer requests.
    /// On refusal the reason is logged (always, as an error) and returned.
    pub fn new(
        name: Option<&str>,
        token: Option<&str>,
        resource_path: Option<&str>,
        requests: Requests,
        logger: Logger,
    ) -> Result<Instance, String> {
        let refuse = |msg: String| {
            let msg = format!("fmi3InstantiateCoSimulation: {msg}");
            logger.log(Severity::Error, &msg);
            Err(msg)
        };
        let Some(name) = name.filter(|n| !n.trim().is_empty()) else {
            return refuse("instanceName is NULL or blank (FMI 3.0 §2.3.1)".into());
        };
        let token = token.unwrap_or("(NULL)");
        let entry = match registry::by_token(token) {
            Ok(entry) => entry,
            Err(refusal) => return refuse(refusal),
        };
        let model = entry.identity.model_identifier;
        if requests.event_mode_used {
            return refuse(format!(
                "eventModeUsed = true, but {model} has no Event Mode (hasEventMode=\"false\")"
            ));
        }
        if requests.n_required_intermediate_variables > 0 {
            return refuse(format!(
                "{} requiredIntermediateVariables, but {model} provides no intermediate update \
                 (no variable has intermediateUpdate=\"true\")",
                requests.n_required_intermediate_variables
            ));
        }
        let slave = entry.instantiate(&NAMES, name, resource_path, logger);
        slave.event(|| {
            format!(
                "fmi3InstantiateCoSimulation: FMI 3.0 Co-Simulation, instantiationToken \
                 {token}, earlyReturnAllowed = {} (fmi3DoStep never returns early)",
                requests.early_return_allowed
            )
        });
        Ok(Instance {
            slave,
            phase: Phase::Instantiated,
        })
    }

    pub fn phase(&self) -> Phase {
        self.phase
    }

    pub fn time(&self) -> f64 {
        self.slave.time()
    }

    /// The one guard ([`slave::guard`]: unusable after a panic, `catch_unwind`, fault →
    /// log) with FMI 3's rules: the state must allow the call, and an fmi3Error, an illegal
    /// call included, enters Terminated. The slave keeps its phase (it is not frozen), so an
    /// FMU state saved then is the one before the error.
    pub fn call<S: Into<Status>>(
        &mut self,
        call: Call,
        body: impl FnOnce(&mut Instance) -> CallResult<S>,
    ) -> Status {
        let illegal = (!call.allowed(self.phase)).then(|| {
            format!(
                "illegal call sequence (the instance is in {:?})",
                self.phase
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
                if self.phase != Phase::Terminated {
                    self.phase = Phase::Terminated;
                    self.slave.event(|| {
                        "the instance is in Terminated after an fmi3Error (fmi3SetFMUState or \
                         fmi3Reset leave it)"
                            .into()
                    });
                }
                Status::Error
            }
            Err(Failure::Fatal) => Status::Fatal,
            Err(Failure::Unusable) => Status::Error,
        }
    }

    // ---- common functions ---------------------------------------------------------------

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> CallResult {
        self.slave.set_debug_logging(on, categories)
    }

    pub fn enter_initialization_mode(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> CallResult {
        self.slave
            .setup_experiment(tolerance, start_time, stop_time)?;
        self.slave.enter_initialization_mode()?;
        self.phase = Phase::InitializationMode;
        Ok(Outcome::Ok)
    }

    pub fn exit_initialization_mode(&mut self) -> CallResult {
        let outcome = self.slave.exit_initialization_mode()?;
        // eventModeUsed = false: straight into Step Mode.
        self.phase = Phase::StepMode;
        Ok(outcome)
    }

    pub fn terminate(&mut self) -> CallResult {
        self.slave.terminate()?;
        self.phase = Phase::Terminated;
        Ok(Outcome::Ok)
    }

    pub fn reset(&mut self) -> CallResult {
        self.slave.reset()?;
        self.phase = Phase::Instantiated;
        Ok(Outcome::Ok)
    }

    /// fmi3EnterConfigurationMode: the structural parameters (the mesh, which sizes
    /// deflection_u3) can be set until fmi3ExitConfigurationMode.
    pub fn enter_configuration_mode(&mut self) -> CallResult {
        self.phase = Phase::ConfigurationMode;
        Ok(Outcome::Ok)
    }

    /// fmi3ExitConfigurationMode: back to Instantiated; the model and the arrays take the new
    /// sizes when the model is built (initialization).
    pub fn exit_configuration_mode(&mut self) -> CallResult {
        self.phase = Phase::Instantiated;
        Ok(Outcome::Ok)
    }

    // ---- get and set ----------------------------------------------------------------------

    /// [`typed`] has checked FMI 3's type rule for the whole call before the slave reads or
    /// writes anything.
    fn checked(_: &Variable) -> CallResult<()> {
        Ok(())
    }

    /// The values the variables need: one per scalar, the product of its dimensions per array
    /// (at the current structural parameters).
    fn check_values(&self, vars: &[Var], n_values: usize) -> CallResult<()> {
        if !vars.iter().any(|v| matches!(v, Var::Array(..))) {
            return check_counts(vars.len(), n_values);
        }
        let needed: usize = vars
            .iter()
            .map(|v| match v {
                Var::Array(index, _) => self.slave.array_len(*index),
                _ => 1,
            })
            .sum();
        if needed != n_values {
            let arrays: Vec<String> = vars
                .iter()
                .filter_map(|v| match v {
                    Var::Array(index, a) => {
                        Some(format!("{} has {}", a.name, self.slave.array_len(*index)))
                    }
                    _ => None,
                })
                .collect();
            return fail(format!(
                "nValues = {n_values}, but the value references need {needed} values ({}; \
                 scalars one each)",
                arrays.join(", ")
            ));
        }
        Ok(())
    }

    pub fn get_float64(&mut self, vrs: &[u32], values: &mut [f64]) -> CallResult {
        let vars = typed(self.slave.table(), vrs, Type::Float64)?;
        self.check_values(&vars, values.len())?;
        if vars.iter().all(|v| matches!(v, Var::Row(..))) {
            return self
                .slave
                .get_values(vrs, Self::checked, |k, v| values[k] = v);
        }
        // One slave call for every row (the outputs are computed once), then time and the
        // arrays filled in, in the order of the value references.
        let rows: Vec<u32> = vars
            .iter()
            .filter_map(|v| match v {
                Var::Row(vr, _) => Some(*vr),
                _ => None,
            })
            .collect();
        let mut row_values = vec![0.0; rows.len()];
        let outcome = self
            .slave
            .get_values(&rows, Self::checked, |k, v| row_values[k] = v)?;
        let mut from_rows = row_values.into_iter();
        let mut array = Vec::new();
        let mut at = 0;
        for var in &vars {
            match var {
                Var::Time => values[at] = self.slave.time(),
                Var::Row(..) => values[at] = from_rows.next().expect("one value per row"),
                Var::Array(index, _) => {
                    self.slave.get_array(*index, &mut array)?;
                    values[at..at + array.len()].copy_from_slice(&array);
                    at += array.len();
                    continue;
                }
            }
            at += 1;
        }
        Ok(outcome)
    }

    /// What may be set now: in Configuration Mode only the structural parameters; those only
    /// there and in Instantiated (FMI 3.0 §2.3.4: they size arrays, so not once initialization
    /// has begun). Instantiated also takes them because importers set every start value
    /// right after instantiation (fmpy 0.3's simulate_fmu does, and never enters
    /// Configuration Mode); the arrays are resized when the model is built.
    fn settable(&self, vars: &[Var]) -> CallResult<()> {
        let t = self.slave.table();
        for var in vars {
            let structural = matches!(var, Var::Row(_, v) if t.is_structural(v.name));
            if let Var::Array(_, a) = var {
                return fail(format!("{} is an output and cannot be set", a.name));
            }
            if self.phase == Phase::ConfigurationMode && !structural {
                return fail(format!(
                    "{} is not a structural parameter: in Configuration Mode only the structural \
                     parameters can be set (fmi3ExitConfigurationMode first)",
                    name_of(*var)
                ));
            }
            if structural && !matches!(self.phase, Phase::Instantiated | Phase::ConfigurationMode) {
                return fail(format!(
                    "{} is a structural parameter: set it in Configuration Mode or Instantiated, \
                     before fmi3EnterInitializationMode (or fmi3Reset first)",
                    name_of(*var)
                ));
            }
        }
        Ok(())
    }

    pub fn set_float64(&mut self, vrs: &[u32], values: &[f64]) -> CallResult {
        let vars = typed(self.slave.table(), vrs, Type::Float64)?;
        if vars.iter().any(|v| matches!(v, Var::Time)) {
            return fail("time is the independent variable and cannot be set (FMI 3.0 §2.4.7.4)");
        }
        self.settable(&vars)?;
        check_counts(vrs.len(), values.len())?;
        self.slave.set_values(vrs, values, Self::checked)
    }

    pub fn get_int32(&mut self, vrs: &[u32], values: &mut [i32]) -> CallResult {
        check_counts(vrs.len(), values.len())?;
        typed(self.slave.table(), vrs, Type::Int32)?;
        self.slave
            .get_values(vrs, Self::checked, |k, v| values[k] = v as i32)
    }

    pub fn set_int32(&mut self, vrs: &[u32], values: &[i32]) -> CallResult {
        check_counts(vrs.len(), values.len())?;
        self.settable(&typed(self.slave.table(), vrs, Type::Int32)?)?;
        let values: Vec<f64> = values.iter().map(|&v| v as f64).collect();
        self.slave.set_values(vrs, &values, Self::checked)
    }

    /// The structural parameters (FMI 3.0 declares them UInt64).
    pub fn get_uint64(&mut self, vrs: &[u32], values: &mut [u64]) -> CallResult {
        check_counts(vrs.len(), values.len())?;
        typed(self.slave.table(), vrs, Type::UInt64)?;
        self.slave
            .get_values(vrs, Self::checked, |k, v| values[k] = v as u64)
    }

    /// A value beyond the table's bounds is refused here (it would not fit the parameter's
    /// integer); within them the model's validation at fmi3ExitInitializationMode applies.
    pub fn set_uint64(&mut self, vrs: &[u32], values: &[u64]) -> CallResult {
        check_counts(vrs.len(), values.len())?;
        let vars = typed(self.slave.table(), vrs, Type::UInt64)?;
        self.settable(&vars)?;
        let mut wide = Vec::with_capacity(values.len());
        for (&v, var) in values.iter().zip(&vars) {
            let Var::Row(_, row) = var else {
                unreachable!("UInt64 variables are rows")
            };
            let (min, max) = (row.min.unwrap_or(0.0), row.max.unwrap_or(f64::MAX));
            if (v as f64) < min || (v as f64) > max {
                return fail(format!(
                    "invalid parameter {} = {v}: must be in [{min}, {max}]",
                    row.name
                ));
            }
            wide.push(v as f64);
        }
        self.slave.set_values(vrs, &wide, Self::checked)
    }

    /// Enumerations (FMI 3 accesses them with fmi3GetInt64).
    pub fn get_int64(&mut self, vrs: &[u32], values: &mut [i64]) -> CallResult {
        check_counts(vrs.len(), values.len())?;
        typed(self.slave.table(), vrs, Type::Int64)?;
        self.slave
            .get_values(vrs, Self::checked, |k, v| values[k] = v as i32 as i64)
    }

    pub fn set_int64(&mut self, vrs: &[u32], values: &[i64]) -> CallResult {
        check_counts(vrs.len(), values.len())?;
        let vars = typed(self.slave.table(), vrs, Type::Int64)?;
        self.settable(&vars)?;
        let mut narrow = Vec::with_capacity(values.len());
        for (&v, var) in values.iter().zip(&vars) {
            match i32::try_from(v) {
                Ok(n) => narrow.push(n as f64),
                Err(_) => {
                    return fail(format!(
                        "{} = {v}: not an item of its enumeration",
                        name_of(*var)
                    ));
                }
            }
        }
        self.slave.set_values(vrs, &narrow, Self::checked)
    }

    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> CallResult {
        check_counts(vrs.len(), values.len())?;
        typed(self.slave.table(), vrs, Type::Boolean)?;
        self.slave
            .get_values(vrs, Self::checked, |k, v| values[k] = v != 0.0)
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> CallResult {
        check_counts(vrs.len(), values.len())?;
        self.settable(&typed(self.slave.table(), vrs, Type::Boolean)?)?;
        let values: Vec<f64> = values.iter().map(|&b| b as i32 as f64).collect();
        self.slave.set_values(vrs, &values, Self::checked)
    }

    /// A type without variables (Float32, the other integers, String, Binary, Clock): only the
    /// empty call succeeds; any value reference is refused, naming its type.
    pub fn no_variables_of(&mut self, vrs: &[u32], ty: Type) -> CallResult {
        typed(self.slave.table(), vrs, ty)?;
        Ok(Outcome::Ok)
    }

    // ---- variable dependencies ------------------------------------------------------------

    /// The dependencies of an output as the description declares them: `<InitialUnknown>`'s
    /// before fmi3ExitInitializationMode, `<Output>`'s after.
    fn dependencies(&self, vr: u32) -> CallResult<Vec<u32>> {
        let t = self.slave.table();
        let dependence = match lookup(t, vr)? {
            Var::Row(_, v) if v.causality != Causality::Output => {
                return fail(format!(
                    "{} is not an output; only unknowns have dependencies",
                    v.name
                ));
            }
            Var::Row(_, v) => {
                let Some(dependence) = t.dependence_of(v.name) else {
                    unreachable!("every output is classified (build.rs checks it)")
                };
                dependence
            }
            // As the description declares it: the table's, or a function of the state alone.
            Var::Array(_, a) => t.array_dependence(a),
            Var::Time => return fail("time is the independent variable; it has no dependencies"),
        };
        let rows = |pred: &dyn Fn(&Variable) -> bool| -> Vec<u32> {
            (0..t.variables.len() as u32)
                .filter(|&i| pred(&t.variables[i as usize]))
                .collect()
        };
        let initializing = matches!(self.phase, Phase::Instantiated | Phase::InitializationMode);
        Ok(match dependence {
            Dependence::StateParametersAtInit if initializing => {
                rows(&|w| w.causality == Causality::Parameter)
            }
            d if initializing => rows(&|w| d.on_known_at_init(w)),
            d => rows(&|w| d.on_input(w)),
        })
    }

    pub fn number_of_variable_dependencies(&mut self, vr: u32) -> CallResult<usize> {
        Ok(self.dependencies(vr)?.len())
    }

    /// Fills the four arrays (each of the length the number of dependencies); scalars have
    /// element index 0, every kind is fmi3Dependent.
    pub fn variable_dependencies(
        &mut self,
        vr: u32,
        element_of_dependent: &mut [usize],
        independents: &mut [u32],
        element_of_independents: &mut [usize],
        kinds: &mut [i32],
    ) -> CallResult {
        let deps = self.dependencies(vr)?;
        if independents.len() != deps.len() {
            return fail(format!(
                "nDependencies = {}, but the variable has {} (fmi3GetNumberOfVariableDependencies)",
                independents.len(),
                deps.len()
            ));
        }
        element_of_dependent.fill(0);
        independents.copy_from_slice(&deps);
        element_of_independents.fill(0);
        kinds.fill(FMI3_DEPENDENT);
        Ok(Outcome::Ok)
    }

    // ---- FMU state ---------------------------------------------------------------------------

    /// Takes the state's parameters and its state machine state (a state saved while stepping,
    /// set into a just instantiated or terminated instance, continues stepping).
    pub fn set_fmu_state(&mut self, handle: usize) -> CallResult {
        let outcome = self.slave.set_state(handle)?;
        self.phase = Phase::of(self.slave.phase());
        Ok(outcome)
    }

    // ---- derivatives --------------------------------------------------------------------------

    /// The unknowns must be outputs and the knowns inputs (FMI 3's `time` is neither).
    fn check_derivative_variables(&self, unknowns: &[u32], knowns: &[u32]) -> CallResult<()> {
        let t = self.slave.table();
        for &vr in unknowns {
            match lookup(t, vr)? {
                Var::Row(_, v) if v.causality == Causality::Output => {}
                Var::Array(_, a) if t.array_dependence(a) == Dependence::Feedthrough => {
                    return fail(format!(
                        "unknown {vr} is the array {}: directional derivatives are provided for \
                         the scalar outputs only (its largest value, of the scalar outputs, \
                         has them)",
                        a.name
                    ));
                }
                Var::Array(_, a) => {
                    return fail(format!(
                        "unknown {vr} is the array {}, a function of the state alone \
                         (dependencies=\"\"): its derivatives with respect to the inputs are zero; \
                         directional derivatives are provided for the scalar outputs",
                        a.name
                    ));
                }
                _ => return fail(format!("unknown {vr} is not an output")),
            }
        }
        for &vr in knowns {
            if !matches!(lookup(t, vr)?, Var::Row(_, v) if v.causality == Causality::Input) {
                return fail(format!("known {vr} is not an input"));
            }
        }
        Ok(())
    }

    /// The Jacobian ∂unknowns/∂knowns (row-major, unknowns × knowns) at the current state:
    /// one column per known from the slave's exact directional derivative with a unit seed.
    fn jacobian(&mut self, unknowns: &[u32], knowns: &[u32]) -> CallResult<Vec<f64>> {
        self.check_derivative_variables(unknowns, knowns)?;
        let mut jacobian = vec![0.0; unknowns.len() * knowns.len()];
        let mut column = vec![0.0; unknowns.len()];
        for (c, &known) in knowns.iter().enumerate() {
            self.slave
                .directional_derivative(unknowns, &[known], &[1.0], &mut column)?;
            for (r, &value) in column.iter().enumerate() {
                jacobian[r * knowns.len() + c] = value;
            }
        }
        Ok(jacobian)
    }

    /// fmi3GetDirectionalDerivative: sensitivity = J seed, one directional derivative of the
    /// slave along the seed (no Jacobian needed).
    pub fn get_directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> CallResult {
        if !self.slave.table().provides_directional_derivatives {
            return fail(format!(
                "{} does not provide directional derivatives \
                 (providesDirectionalDerivatives=\"false\")",
                self.slave.table().model_identifier
            ));
        }
        if seed.len() != knowns.len() || sensitivity.len() != unknowns.len() {
            return fail(format!(
                "nSeed = {} and nSensitivity = {} must equal nKnowns = {} and nUnknowns = {}",
                seed.len(),
                sensitivity.len(),
                knowns.len(),
                unknowns.len()
            ));
        }
        self.check_derivative_variables(unknowns, knowns)?;
        self.slave
            .directional_derivative(unknowns, knowns, seed, sensitivity)
    }

    /// fmi3GetAdjointDerivative: sensitivity = Jᵀ seed.
    pub fn get_adjoint_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> CallResult {
        if !self.slave.table().provides_directional_derivatives {
            return fail(format!(
                "{} does not provide adjoint derivatives (providesAdjointDerivatives=\"false\")",
                self.slave.table().model_identifier
            ));
        }
        if seed.len() != unknowns.len() || sensitivity.len() != knowns.len() {
            return fail(format!(
                "nSeed = {} and nSensitivity = {} must equal nUnknowns = {} and nKnowns = {}",
                seed.len(),
                sensitivity.len(),
                unknowns.len(),
                knowns.len()
            ));
        }
        let j = self.jacobian(unknowns, knowns)?;
        for (k, s) in sensitivity.iter_mut().enumerate() {
            *s = (0..unknowns.len())
                .map(|i| j[i * knowns.len() + k] * seed[i])
                .sum();
        }
        Ok(Outcome::Ok)
    }

    pub fn get_output_derivatives(&mut self) -> CallResult {
        fail("output derivatives are not provided (maxOutputDerivativeOrder=\"0\")")
    }

    /// The reason a function this FMU does not provide is refused.
    pub fn refuse(&mut self, why: Refusal) -> CallResult {
        let model = self.slave.table().model_identifier;
        fail(match why {
            Refusal::ModelExchange => format!(
                "{model} is a Co-Simulation FMU; Model Exchange functions are not supported"
            ),
            Refusal::EventMode => format!(
                "{model} has no Event Mode (hasEventMode=\"false\"; instantiate with \
                 eventModeUsed = false): after fmi3ExitInitializationMode it is in Step Mode"
            ),
            Refusal::Clocks => format!("{model} has no clocks"),
            Refusal::ScheduledExecution => {
                format!("{model} is not a Scheduled Execution FMU; it has no model partitions")
            }
        })
    }
}

/// Why a function is refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Refusal {
    ModelExchange,
    EventMode,
    Clocks,
    ScheduledExecution,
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
        let inst = Instance::new(
            Some("t"),
            Some(crate::slave::flexplate::IDENTITY.instantiation_token),
            None,
            Requests::default(),
            logger,
        )
        .unwrap();
        (inst, log)
    }

    #[test]
    fn the_slave_speaks_fmi3() {
        let (mut inst, log) = instance();
        assert_eq!(
            inst.call(Call::SetDebugLogging, |i| i.set_debug_logging(true, &[])),
            Status::Ok
        );
        assert_eq!(
            inst.call(Call::EnterInitializationMode, |i| i
                .enter_initialization_mode(None, 0.0, None)),
            Status::Ok
        );
        assert_eq!(
            inst.call(
                Call::ExitInitializationMode,
                Instance::exit_initialization_mode
            ),
            Status::Ok
        );
        // More than 10^9 internal steps: discarded, still in Step Mode.
        let status = inst.call(Call::DoStep, |i| i.slave.do_step(0.0, 1e12));
        assert_eq!((status, inst.phase()), (Status::Discard, Phase::StepMode));
        let length = crate::variables::flexplate::index_of("length").unwrap() as u32;
        let status = inst.call(Call::Set("Float64"), |i| i.set_float64(&[length], &[2.0]));
        assert_eq!(status, Status::Error);
        assert_eq!(
            inst.call(Call::SetFMUState, |i| i.set_fmu_state(0xdead)),
            Status::Error
        );
        let log = log.borrow();
        let has = |text: &str| log.iter().any(|m| m.contains(text));
        assert!(
            has("Discard logStatusDiscard fmi3DoStep: invalid step"),
            "{log:?}"
        );
        assert!(has("(fmi3GetFMUState retrieves it)") && has("(lastSuccessfulTime = 0 s)"));
        assert!(has(
            "set it before fmi3ExitInitializationMode (or fmi3Reset first)"
        ));
        assert!(has(
            "fmi3SetFMUState: FMUState 0xdead does not belong to this instance"
        ));
        assert!(has(
            "Info logEvents fmi3ExitInitializationMode: plate ready at t = 0 s"
        ));
        assert!(
            !log.iter()
                .any(|m| m.contains("fmi2") || m.contains("FMUstate")),
            "{log:?}"
        );
    }

    #[test]
    fn a_panic_is_fatal_and_poisons_the_instance() {
        let (mut inst, log) = instance();
        let status = inst.call(Call::DoStep, |_| -> CallResult { panic!("boom 100%") });
        assert_eq!(
            status,
            Status::Error,
            "illegal in Instantiated: refused before the body"
        );
        assert_eq!(inst.call(Call::Reset, Instance::reset), Status::Ok);
        let status = inst.call(Call::Reset, |_| -> CallResult { panic!("boom 100%") });
        assert_eq!(status, Status::Fatal);
        assert_eq!(inst.call(Call::Reset, Instance::reset), Status::Error);
        let log = log.borrow();
        let n = log.len();
        assert!(log[n - 2].contains("Fatal logStatusFatal fmi3Reset: internal error: boom 100%"));
        assert!(log[n - 1].contains(
            "fmi3Reset: the instance is unusable after a fatal error; only fmi3FreeInstance is \
             allowed"
        ));
    }

    #[test]
    fn masks_follow_fmi3() {
        assert!(Call::DoStep.allowed(Phase::StepMode));
        assert!(!Call::DoStep.allowed(Phase::InitializationMode));
        assert!(Call::Get("Float64").allowed(Phase::Terminated));
        assert!(!Call::Set("Float64").allowed(Phase::Terminated));
        assert!(!Call::Terminate.allowed(Phase::Instantiated));
        assert_eq!(Call::Get("Int64").name(), "fmi3GetInt64");
        assert_eq!(Call::GetFMUState.name(), "fmi3GetFMUState");
        assert_eq!(Call::Refused("EnterEventMode").name(), "fmi3EnterEventMode");
    }

    #[test]
    fn an_error_terminates_and_reset_leaves_it() {
        let (mut inst, log) = instance();
        let status = inst.call(Call::DoStep, |i| i.slave.do_step(0.0, 0.1));
        assert_eq!(status, Status::Error);
        assert_eq!(inst.phase(), Phase::Terminated);
        assert!(
            log.borrow().iter().any(|m| m
                .contains("fmi3DoStep: illegal call sequence (the instance is in Instantiated)")),
            "{log:?}"
        );
        assert_eq!(inst.call(Call::Reset, Instance::reset), Status::Ok);
        assert_eq!(inst.phase(), Phase::Instantiated);
    }

    #[test]
    fn types_are_checked_with_fmi3_names() {
        let (mut inst, _) = instance();
        let disc = crate::variables::flexplate::index_of("discretization").unwrap() as u32;
        let n = crate::variables::flexplate::index_of("n_elements_length").unwrap() as u32;
        let err = inst.get_int32(&[disc], &mut [0]).unwrap_err();
        assert!(
            err.message.contains("Enumeration") && err.message.contains("fmi3GetInt64"),
            "{err:?}"
        );
        let mut v = [0i64];
        inst.get_int64(&[disc], &mut v).unwrap();
        assert_eq!(v[0], 1);
        assert!(inst.set_int64(&[disc], &[1 << 40]).is_err());
        let err = inst.get_int32(&[n], &mut [0]).unwrap_err();
        assert!(
            err.message.contains("is UInt64") && err.message.contains("fmi3GetUInt64"),
            "{err:?}"
        );
        let mut v = [0u64];
        inst.get_uint64(&[n], &mut v).unwrap();
        assert_eq!(v[0], 8);
        assert!(inst.no_variables_of(&[], Type::Float32).is_ok());
        assert!(inst.no_variables_of(&[n], Type::Float32).is_err());
        assert!(inst.get_float64(&[0, 1], &mut [0.0]).is_err(), "nValues");
        let mut t = [f64::NAN, f64::NAN];
        inst.get_float64(&[TIME_VALUE_REFERENCE, 0], &mut t)
            .unwrap();
        assert_eq!(t, [0.0, 0.0]);
        assert!(inst.set_float64(&[TIME_VALUE_REFERENCE], &[1.0]).is_err());
    }
}
