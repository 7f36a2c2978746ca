//! The version-neutral co-simulation slave: everything FMI 2 and FMI 3 share, with no FMI
//! type, no C type and no unsafe code. `fmi2/` and `fmi3/` are thin layers over [`Slave`]:
//! each owns its standard's state machine, types, statuses and the C ABI.
//!
//! - [`Phase`]: what the slave is doing (instantiated, initializing, stepping, after a failed
//!   step, terminated). Which call is allowed when is the ABI layer's rule; the slave only
//!   needs the phase to know whether parameters may change and how inputs reach the plate.
//!   After an error the ABI layer may [freeze](Slave::freeze) it (FMI 2.0 §4.2.4's error
//!   state): its values then read as they are, for debugging, and nothing is recomputed
//!   until an FMU state is set or the slave is reset.
//! - One slave for either model ([`Model`]: FlexPlate's [`Plate`], FlexSpacecraft's
//!   [`Spacecraft`]); the ABI layers hold an [`AnySlave`], picked by the GUID or token.
//! - Variables are addressed by value reference = row of the model's table ([`Model::TABLE`]),
//!   through its slot table ([`values`], [`Model::SLOTS`]). Parameters can be set while instantiated or
//!   initializing, where they are validated; inputs while instantiated, initializing and
//!   stepping, never non-finite. A multi-value set is checked whole before anything changes.
//!   The ABI layer passes its own type rule (`check`) for every variable.
//! - Inputs over a step: held, or ramped with their rates (order 1; they stay in force until
//!   set again). After a step the inputs read back as the ramped values at the new time,
//!   which is where the plate's hub motion is.
//! - The plate is built from the parameters when first needed while initializing (an output
//!   is read) and at the end of initialization; outputs are valid from then on.
//! - Outputs are computed when read, by group ([`crate::groups`], [`Model::group`]): a get
//!   computes the groups of the outputs it asks for that are not cached, and the cache lasts
//!   until the slave changes its model ([`Slave::sync`] applying parameters, inputs or rates,
//!   [`Slave::do_step`], [`Slave::restore_plate`]), so reading a few outputs costs what they
//!   cost and reading them again costs nothing.
//! - A step that a smaller step could complete (singular effective matrix, too many internal
//!   steps) is a discard [`Fault`] and moves to StepFailed; a blown-up solution is an error.
//!   Either way the plate keeps the state at the start of the step, readable and retrievable
//!   as a stepping state.
//! - FMU states ([`state`]) are owned by the slave and handed out as opaque handles unique in
//!   the process, so a stale or another instance's handle is refused with a message instead
//!   of being dereferenced. A state carries its parameters: setting it rebuilds the plate when
//!   they differ, and puts the slave in the phase the state was saved in (a state saved while
//!   stepping, set into a just instantiated instance, continues stepping, as fmpy's
//!   simulate_fmu(fmu_state=...) does). Serialized states: [`state::blob`].
//! - Messages ([`log`]) that name a function of the standard take its name from the ABI
//!   layer's [`Names`], so each API words them in its own terms.

pub mod flexplate;
pub mod flexspacecraft;
pub mod log;
pub mod models;
pub mod state;
pub mod values;

use crate::Plate;
use crate::error::Error;
use crate::groups::Groups;
use crate::spacecraft::Spacecraft;
use crate::variables::{ModelTable, Variable};
use log::{Logger, Severity};
pub use models::Model;
use state::{FmuState, SavedPhase, States, blob};
use std::panic::{AssertUnwindSafe, catch_unwind};
use values::{Slot, lookup_in};

/// How a failed call failed; the ABI layer logs the message (prefixed with the function name)
/// and returns its status of the same name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FaultKind {
    /// The call did nothing (or its step did not complete); it may be retried differently.
    Discard,
    /// The call was refused or failed; the standard's error handling follows.
    Error,
    /// A bug (a caught panic): the instance is unusable.
    Fatal,
}

/// Why a call failed.
#[derive(Clone, Debug, PartialEq)]
pub struct Fault {
    pub kind: FaultKind,
    pub message: String,
}

impl Fault {
    pub fn error(message: impl Into<String>) -> Fault {
        Fault {
            kind: FaultKind::Error,
            message: message.into(),
        }
    }

    pub fn discard(message: impl Into<String>) -> Fault {
        Fault {
            kind: FaultKind::Discard,
            message: message.into(),
        }
    }

    pub fn fatal(message: impl Into<String>) -> Fault {
        Fault {
            kind: FaultKind::Fatal,
            message: message.into(),
        }
    }

    /// The severity its message is logged with.
    pub fn severity(&self) -> Severity {
        match self.kind {
            FaultKind::Discard => Severity::Discard,
            FaultKind::Error => Severity::Error,
            FaultKind::Fatal => Severity::Fatal,
        }
    }
}

impl From<Error> for Fault {
    fn from(e: Error) -> Self {
        Fault::error(e.to_string())
    }
}

/// How a call that did not fail went: cleanly, or with a warning already logged.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Outcome {
    Ok,
    Warning,
}

impl Outcome {
    fn warned(warned: bool) -> Outcome {
        if warned {
            Outcome::Warning
        } else {
            Outcome::Ok
        }
    }
}

pub type CallResult<T = Outcome> = Result<T, Fault>;

fn fail<T>(msg: impl Into<String>) -> CallResult<T> {
    Err(Fault::error(msg))
}

/// The message of a caught panic.
pub fn panic_message(panic: &(dyn std::any::Any + Send)) -> String {
    panic
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| panic.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// Runs `body` on `target` behind `catch_unwind`: a panic becomes a fatal [`Fault`]
/// (`internal error: <panic message>`).
pub fn guarded<I, T>(target: &mut I, body: impl FnOnce(&mut I) -> CallResult<T>) -> CallResult<T> {
    match catch_unwind(AssertUnwindSafe(|| body(target))) {
        Ok(result) => result,
        Err(panic) => Err(Fault::fatal(format!(
            "internal error: {}",
            panic_message(&*panic)
        ))),
    }
}

/// How a call through [`guard`] failed; its message has been logged.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Failure {
    /// Discarded (logged as a discard).
    Discard,
    /// Refused or failed (logged as an error): the ABI layer enters its error state.
    Error,
    /// A panic (logged as fatal): the slave is unusable from now on.
    Fatal,
    /// The slave was already unusable after a fatal error (logged as an error); nothing
    /// changes.
    Unusable,
}

/// The one guard of both ABI layers, the rules they share: a slave made unusable by a panic
/// refuses every call; `body` runs behind `catch_unwind` ([`guarded`]); a fault is logged as
/// "`function`: message" with its severity, and a fatal one makes the slave unusable. What an
/// error does to the state machine is the layer's (the [`Failure`] tells it). `slave` finds
/// the slave in the layer's instance; `function` names the call (only evaluated to log).
pub fn guard<I, T>(
    instance: &mut I,
    slave: fn(&mut I) -> &mut AnySlave,
    function: impl Fn() -> String,
    body: impl FnOnce(&mut I) -> CallResult<T>,
) -> Result<T, Failure> {
    if slave(instance).poisoned() {
        let s = slave(instance);
        s.log(
            Severity::Error,
            &format!(
                "{}: the instance is unusable after a fatal error; only {} is allowed",
                function(),
                s.names().free_instance
            ),
        );
        return Err(Failure::Unusable);
    }
    let fault = match guarded(instance, body) {
        Ok(value) => return Ok(value),
        Err(fault) => fault,
    };
    let s = slave(instance);
    s.log(
        fault.severity(),
        &format!("{}: {}", function(), fault.message),
    );
    Err(match fault.kind {
        FaultKind::Discard => Failure::Discard,
        FaultKind::Error => Failure::Error,
        FaultKind::Fatal => {
            s.poison();
            Failure::Fatal
        }
    })
}

/// The names of the standard's functions and terms that the slave's messages use.
#[derive(Debug)]
pub struct Names {
    /// The function that creates an instance.
    pub instantiate: &'static str,
    /// The function that takes the experiment (tolerance, start and stop time).
    pub setup_experiment: &'static str,
    pub exit_initialization_mode: &'static str,
    pub do_step: &'static str,
    pub free_instance: &'static str,
    pub get_fmu_state: &'static str,
    pub serialized_fmu_state_size: &'static str,
    pub reset: &'static str,
    /// The time a failed step's state is at.
    pub last_successful_time: &'static str,
    /// How the standard spells an FMU state handle.
    pub fmu_state: &'static str,
}

/// The slave's phase (the ABI layers map it to their states).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    Instantiated,
    Initialization,
    Stepping,
    /// After a step that could not complete (the plate is at the step's start).
    StepFailed,
    Terminated,
}

/// One co-simulation slave of the model `M`: parameters, inputs, the model, time, FMU states
/// and the logger.
pub struct Slave<M: Model = Plate> {
    names: &'static Names,
    name: String,
    logger: Logger,
    phase: Phase,
    /// After an error: values read as they are, nothing is recomputed (see the module docs).
    frozen: bool,
    /// After a caught panic: every call is refused ([`guard`]).
    poisoned: bool,
    params: M::Params,
    inputs: M::Inputs,
    rates: M::Inputs,
    /// Inputs, rates, parameters or the start time changed since the model last saw them.
    dirty: bool,
    start_time: f64,
    stop_time: Option<f64>,
    time: f64,
    plate: Option<M>,
    /// The outputs of the plate as it is, for the groups `cached_groups`; emptied wherever
    /// the slave changes the plate.
    cached: M::Outputs,
    cached_groups: Groups,
    states: States<M>,
}

/// The start values of `M`'s inputs.
fn start_inputs<M: Model>() -> M::Inputs {
    let mut inputs = M::Inputs::default();
    for (v, slot) in M::TABLE.variables.iter().zip(M::SLOTS) {
        if let Slot::Input(i) = slot {
            inputs.as_mut()[*i] = v.start;
        }
    }
    inputs
}

/// `value`, the output `vr` of `M`, unless it is not finite: finite inputs and parameters can
/// still overflow (ω = 1e190 squares to inf), and a silent NaN or inf is never handed out.
fn finite_output<M: Model>(vr: u32, value: f64) -> CallResult<f64> {
    if value.is_finite() {
        return Ok(value);
    }
    fail(format!(
        "output {} = {value} is not finite: the inputs or parameters are too large for the \
         model (they overflow double precision)",
        M::TABLE.variables[vr as usize].name
    ))
}

impl<M: Model> Slave<M> {
    /// A new instance named `name` (the ABI layer has checked its arguments).
    pub fn new(
        names: &'static Names,
        name: &str,
        resource_location: Option<&str>,
        logger: Logger,
    ) -> Self {
        logger.event(|| {
            format!(
                "{}: instance \"{name}\" of {} {} (guid {}), resources {}",
                names.instantiate,
                M::TABLE.model_identifier,
                env!("CARGO_PKG_VERSION"),
                M::GUID,
                resource_location.unwrap_or("(none)")
            )
        });
        Slave {
            names,
            name: name.to_string(),
            logger,
            phase: Phase::Instantiated,
            frozen: false,
            poisoned: false,
            params: M::Params::default(),
            inputs: start_inputs::<M>(),
            rates: M::Inputs::default(),
            dirty: true,
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            plate: None,
            cached: M::Outputs::default(),
            cached_groups: Groups::NONE,
            states: States::default(),
        }
    }

    pub fn name(&self) -> &str {
        &self.name
    }

    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// Whether an error froze the slave (see [`Slave::freeze`]).
    pub fn frozen(&self) -> bool {
        self.frozen
    }

    /// After an error: keep the values as they are for debugging (FMI 2.0 §4.2.4's error
    /// state) until [`Slave::set_state`] or [`Slave::reset`].
    pub fn freeze(&mut self) {
        self.frozen = true;
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn log(&self, severity: Severity, message: &str) {
        self.logger.log(severity, message);
    }

    /// A debug message, formatted only when `logEvents` is on.
    pub fn event(&self, message: impl FnOnce() -> String) {
        self.logger.event(message);
    }

    // ---- logging and experiment -------------------------------------------------------

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> CallResult {
        self.logger.configure(on, categories)?;
        Ok(Outcome::Ok)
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
                "{}: start {start_time} s, stop {}, tolerance {} (the generalized-alpha step is \
                 set by max_internal_step, not by the tolerance)",
                self.names.setup_experiment,
                stop_time.map_or("undefined".into(), |s| format!("{s} s")),
                tolerance.map_or("undefined".into(), |t| t.to_string())
            )
        });
        Ok(Outcome::Ok)
    }

    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.phase = Phase::Initialization;
        self.dirty = true;
        Ok(Outcome::Ok)
    }

    pub fn exit_initialization_mode(&mut self) -> CallResult {
        self.sync()?;
        let warned = self.forward_warnings(self.names.exit_initialization_mode);
        self.phase = Phase::Stepping;
        self.time = self.start_time;
        let ready = self.plate.as_ref().map(|p| p.ready(self.start_time));
        self.logger.event(|| {
            format!(
                "{}: {}",
                self.names.exit_initialization_mode,
                ready.unwrap_or_default()
            )
        });
        Ok(Outcome::warned(warned))
    }

    pub fn terminate(&mut self) -> CallResult {
        self.phase = Phase::Terminated;
        Ok(Outcome::Ok)
    }

    /// Back to the freshly instantiated state with start values (logging settings and
    /// allocated FMU states are kept). The plate is kept too: initialization rebuilds it only
    /// if the parameters then differ from its own, else it restarts it at rest, which replays
    /// a new plate bit for bit (`Plate::start_at`). A sweep that resets one instance between
    /// runs of the same plate so skips the assembly (and fe_modes' modal analysis).
    pub fn reset(&mut self) -> CallResult {
        self.phase = Phase::Instantiated;
        self.frozen = false;
        self.params = M::Params::default();
        self.inputs = start_inputs::<M>();
        self.rates = M::Inputs::default();
        self.dirty = true;
        self.start_time = 0.0;
        self.stop_time = None;
        self.time = 0.0;
        Ok(Outcome::Ok)
    }

    fn initializing(&self) -> bool {
        matches!(self.phase, Phase::Instantiated | Phase::Initialization)
    }

    // ---- the plate --------------------------------------------------------------------

    /// Drops the cached outputs: the plate is about to change.
    fn forget_outputs(&mut self) {
        self.cached_groups = Groups::NONE;
    }

    /// Brings the plate up to date with the parameters, inputs and rates: before and during
    /// initialization it is (re)built when the parameters changed and put at rest at the
    /// start time; afterwards the new inputs are applied (consistent acceleration).
    fn sync(&mut self) -> CallResult<&mut M> {
        let initializing = self.initializing();
        if initializing
            && self
                .plate
                .as_ref()
                .is_none_or(|p| p.params() != &self.params)
        {
            M::validate(&self.params)?;
            self.plate = None;
            self.plate = Some(M::try_new(&self.params)?);
            self.dirty = true; // started below, which forgets the old plate's outputs
        }
        if self.plate.is_none() {
            return fail(format!(
                "the {} has not been built (internal error)",
                M::NOUN
            ));
        }
        if self.dirty {
            self.forget_outputs(); // before the plate changes: applying may fail half-way
            let plate = self.plate.as_mut().expect("checked above");
            if initializing {
                plate.start_at(self.start_time, &self.inputs)?;
            } else {
                plate.set_inputs(&self.inputs)?;
            }
            plate.set_rates(&self.rates)?;
            self.dirty = false;
        }
        Ok(self.plate.as_mut().expect("checked above"))
    }

    /// The plate to read: brought up to date, or when frozen as it is (`what` names what
    /// could not be read before the plate was built).
    fn plate_to_read(&mut self, what: &str) -> CallResult<&mut M> {
        if !self.frozen {
            return self.sync();
        }
        match self.plate.as_mut() {
            Some(plate) => Ok(plate),
            None => fail(format!(
                "no {what}: the error happened before the {} was built",
                M::NOUN
            )),
        }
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
        let plate = self.sync()?;
        let result = plate.do_step(h);
        self.forget_outputs(); // also after a failure: the plate's state was rewound
        // Validity warnings raised by the new inputs are passed on even when the step fails.
        let warned = self.forward_warnings(self.names.do_step);
        if let Err(e) = result {
            return Err(self.step_fault(e));
        }
        if let Some(plate) = self.plate.as_ref() {
            self.inputs = plate.inputs();
        }
        self.time = t_end;
        Ok(Outcome::warned(warned))
    }

    /// The fault of a failed step, whose start state the plate has kept. A blown-up solution
    /// is an error: a smaller step would blow up too. A singular effective matrix (S = m +
    /// h/2 c + h²/4 k depends on the step) or a step too long for the internal steps is
    /// discarded: a smaller step can succeed, so the master may retry from the state of the
    /// last successful time (an FMU state saved in StepFailed holds it).
    fn step_fault(&mut self, e: Error) -> Fault {
        let kept = format!(
            "The state at t = {} s is kept ({} retrieves it)",
            self.time, self.names.get_fmu_state
        );
        match e {
            Error::Singular(_) | Error::InvalidStep(_) => {
                self.phase = Phase::StepFailed;
                Fault::discard(format!(
                    "{e}. {kept}; a smaller step may succeed ({} = {} s)",
                    self.names.last_successful_time, self.time
                ))
            }
            _ => Fault::error(format!("{e}. {kept}")),
        }
    }

    /// Logs the plate's pending validity warnings as "`function`: warning"; true if any.
    fn forward_warnings(&mut self, function: &str) -> bool {
        let warnings = self
            .plate
            .as_mut()
            .map(M::take_warnings)
            .unwrap_or_default();
        for w in &warnings {
            self.logger
                .log(Severity::Warning, &format!("{function}: {w}"));
        }
        !warnings.is_empty()
    }

    // ---- get and set ------------------------------------------------------------------

    /// Values of `vrs` as f64 (Boolean 0/1, Enumeration 1-based), each variable first passed
    /// to `check` (the ABI layer's type rule); a refused call reads nothing. `put(k, value)`
    /// receives the k-th value. The outputs' groups not cached are computed once for the call.
    pub fn get_values(
        &mut self,
        vrs: &[u32],
        check: impl Fn(&Variable) -> CallResult<()>,
        mut put: impl FnMut(usize, f64),
    ) -> CallResult {
        let wanted = Self::groups_to_read(vrs, check)?;
        if !wanted.is_empty() {
            self.compute_outputs(wanted)?;
        }
        for (k, &vr) in vrs.iter().enumerate() {
            let value = match M::SLOTS[vr as usize] {
                Slot::Input(i) => self.inputs.as_ref()[i],
                Slot::Parameter(which) => M::parameter(&self.params, which),
                Slot::Output(which) => finite_output::<M>(vr, M::output(&self.cached, which))?,
            };
            put(k, value);
        }
        Ok(Outcome::Ok)
    }

    /// Checks the value references of a get (known, and of a type `check` accepts); the groups
    /// of the outputs among them.
    fn groups_to_read(
        vrs: &[u32],
        check: impl Fn(&Variable) -> CallResult<()>,
    ) -> CallResult<Groups> {
        let mut wanted = Groups::NONE;
        for &vr in vrs {
            let (v, slot) = lookup_in::<M>(vr)?;
            check(v)?;
            if let Slot::Output(which) = slot {
                wanted = wanted | M::group(which);
            }
        }
        Ok(wanted)
    }

    /// Caches the outputs of `wanted` for the plate brought up to date (when frozen: as it
    /// is): those groups not cached since the plate last changed.
    fn compute_outputs(&mut self, wanted: Groups) -> CallResult<()> {
        self.plate_to_read("outputs")?; // forgets the cached outputs if the plate changes
        let missing = wanted.without(self.cached_groups);
        if let Some(plate) = &self.plate
            && !missing.is_empty()
        {
            plate.outputs_into(missing, &mut self.cached);
            self.cached_groups = self.cached_groups | missing;
        }
        Ok(())
    }

    /// The number of values of the array output `ARRAYS[index]` with the current parameters.
    pub fn array_len(&self, index: usize) -> usize {
        values::array_dimensions::<M>(&self.params, &M::TABLE.arrays[index])
            .iter()
            .product()
    }

    /// The values of the array output `ARRAYS[index]` (row-major, as FMI 3.0 serializes
    /// arrays) into `out`.
    pub fn get_array(&mut self, index: usize, out: &mut Vec<f64>) -> CallResult {
        self.plate_to_read("outputs")?.array_into(index, out);
        let name = M::TABLE.arrays[index].name;
        if out.len() != self.array_len(index) {
            return fail(format!(
                "{} has {} values, but its dimensions give {}",
                name,
                out.len(),
                self.array_len(index)
            ));
        }
        if let Some(bad) = out.iter().find(|v| !v.is_finite()) {
            return fail(format!(
                "output {name} has a value {bad} that is not finite"
            ));
        }
        Ok(Outcome::Ok)
    }

    /// Sets `vrs` to `values` (as f64, Boolean 0/1), each variable first passed to `check`.
    /// Checks every value before storing any, so a refused call changes nothing.
    pub fn set_values(
        &mut self,
        vrs: &[u32],
        values: &[f64],
        check: impl Fn(&Variable) -> CallResult<()>,
    ) -> CallResult {
        let initializing = self.initializing();
        let mut params = self.params.clone();
        let mut inputs = self.inputs;
        for (&vr, &value) in vrs.iter().zip(values) {
            let (v, slot) = lookup_in::<M>(vr)?;
            check(v)?;
            match slot {
                Slot::Output(_) => {
                    return fail(format!("{} is an output and cannot be set", v.name));
                }
                Slot::Parameter(_) if !initializing => {
                    return fail(format!(
                        "parameter {} has variability \"fixed\": set it before {} (or {} first)",
                        v.name, self.names.exit_initialization_mode, self.names.reset
                    ));
                }
                Slot::Parameter(which) => {
                    if !value.is_finite() {
                        return fail(format!(
                            "invalid parameter {} = {value}: must be a finite number",
                            v.name
                        ));
                    }
                    M::set_parameter(&mut params, which, value)?;
                }
                Slot::Input(i) => {
                    if !value.is_finite() {
                        return Err(Error::InvalidInput {
                            name: v.name,
                            value,
                        }
                        .into());
                    }
                    inputs.as_mut()[i] = value;
                }
            }
        }
        if params != self.params || inputs != self.inputs {
            self.params = params;
            self.inputs = inputs;
            self.dirty = true;
        }
        Ok(Outcome::Ok)
    }

    /// Rates of the inputs (order 1): the hub motion is ramped over the next steps. Higher
    /// orders are accepted and ignored (the hub motion inside a step is linear in time); they
    /// are returned, "name (order n)", for the ABI layer's warning. The whole call is checked
    /// before anything changes.
    pub fn set_input_rates(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> CallResult<Vec<String>> {
        let mut rates = self.rates;
        let mut ignored = Vec::new();
        for ((&vr, &order), &value) in vrs.iter().zip(orders).zip(values) {
            let (v, slot) = lookup_in::<M>(vr)?;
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
                rates.as_mut()[i] = value;
            } else {
                ignored.push(format!("{} (order {order})", v.name));
            }
        }
        if rates != self.rates {
            self.rates = rates;
            self.dirty = true;
        }
        Ok(ignored)
    }

    /// dvUnknown = ∂(unknowns)/∂(knowns) · dvKnown at the current state and inputs (the
    /// outputs with respect to the inputs), exact (`Plate::output_derivative`). Knowns must be
    /// inputs and unknowns outputs, in any number and order; a known listed twice adds its
    /// seeds. The whole call is checked before anything is written.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        derivative: &mut [f64],
    ) -> CallResult {
        let name = M::TABLE.model_identifier;
        let mut direction = M::Inputs::default();
        for (&vr, &dv) in knowns.iter().zip(seed) {
            let (v, slot) = lookup_in::<M>(vr)?;
            let Slot::Input(i) = slot else {
                return fail(format!(
                    "known {} is not an input: {name} provides the derivatives of its \
                     outputs with respect to its inputs",
                    v.name
                ));
            };
            if !dv.is_finite() {
                return fail(format!("dvKnown of {} = {dv}: must be finite", v.name));
            }
            direction.as_mut()[i] += dv;
        }
        for &vr in unknowns {
            let (v, slot) = lookup_in::<M>(vr)?;
            if !matches!(slot, Slot::Output(_)) {
                return fail(format!(
                    "unknown {} is not an output: {name} provides the derivatives of its \
                     outputs with respect to its inputs",
                    v.name
                ));
            }
        }
        // As for the getters: when frozen, the plate as it is, nothing recomputed.
        let d = self
            .plate_to_read("derivatives")?
            .output_derivative(&direction)?;
        for (out, &vr) in derivative.iter_mut().zip(unknowns) {
            if let Ok((_, Slot::Output(which))) = lookup_in::<M>(vr) {
                *out = M::output(&d, which);
            }
        }
        Ok(Outcome::Ok)
    }

    // ---- FMU state --------------------------------------------------------------------

    fn capture(&mut self) -> CallResult<FmuState<M>> {
        let saved = SavedPhase::of(self.phase);
        let plate = if self.initializing() {
            None
        } else if self.frozen {
            // As it is: no input set before the error is applied now (restore applies them).
            match &self.plate {
                Some(plate) => Some(plate.snapshot()),
                None => return fail(format!("no {} to save: it could not be built", M::NOUN)),
            }
        } else {
            Some(self.sync()?.snapshot())
        };
        Ok(FmuState {
            phase: saved,
            params: self.params.clone(),
            inputs: self.inputs,
            rates: self.rates,
            start_time: self.start_time,
            stop_time: self.stop_time,
            time: self.time,
            plate,
        })
    }

    /// Continues from `s`, with its parameters and in its phase, whatever this slave's
    /// parameters and phase were (fresh, reset, failed, frozen or parameterized otherwise).
    fn restore(&mut self, s: &FmuState<M>) -> CallResult {
        let phase = state::check(s)?;
        self.dirty = match &s.plate {
            Some(snap) => {
                let plate = self.restore_plate(snap)?;
                s.inputs != plate.inputs() || s.rates != M::snapshot_rates(snap)
            }
            None => true,
        };
        self.phase = phase;
        self.frozen = false;
        self.params = s.params.clone();
        self.inputs = s.inputs;
        self.rates = s.rates;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.time = s.time;
        Ok(Outcome::Ok)
    }

    /// Puts the plate at `snap`, first rebuilt from the snapshot's parameters when they are
    /// not the plate's (a state carries its parameters, FMI 2.0 §2.1.8).
    fn restore_plate(&mut self, snap: &M::Snapshot) -> CallResult<&M> {
        let params = M::snapshot_params(snap);
        if self.plate.as_ref().is_none_or(|p| p.params() != params) {
            if let Err(why) = M::fits(params, snap) {
                return fail(format!("unusable FMU state: {why}"));
            }
            self.plate = None; // the old model's memory is freed before the new one is built
            self.plate = Some(M::try_new(params)?);
        }
        self.forget_outputs();
        let plate = self.plate.as_mut().expect("built above");
        plate.restore(snap)?;
        Ok(plate)
    }

    /// A new state (`reuse` = 0) or overwrites the state `reuse`; its handle.
    pub fn get_state(&mut self, reuse: usize) -> CallResult<usize> {
        let state = self.capture()?;
        self.states.store(self.names.fmu_state, reuse, state)
    }

    pub fn set_state(&mut self, handle: usize) -> CallResult {
        let state = self.states.get(self.names.fmu_state, handle)?.clone();
        self.restore(&state)
    }

    /// Handle 0 (NULL) is a no-op.
    pub fn free_state(&mut self, handle: usize) -> CallResult {
        self.states.free(self.names.fmu_state, handle)?;
        Ok(Outcome::Ok)
    }

    pub fn serialized_state_size(&mut self, handle: usize) -> CallResult<usize> {
        Ok(blob::encode(self.states.get(self.names.fmu_state, handle)?)?.len())
    }

    /// Writes the state to the start of `buffer`, which may be larger than the state.
    pub fn serialize_state(&mut self, handle: usize, buffer: &mut [u8]) -> CallResult {
        let bytes = blob::encode(self.states.get(self.names.fmu_state, handle)?)?;
        let Some(start) = buffer.get_mut(..bytes.len()) else {
            return fail(format!(
                "size = {} bytes, but the state serializes to {} bytes ({})",
                buffer.len(),
                bytes.len(),
                self.names.serialized_fmu_state_size
            ));
        };
        start.copy_from_slice(&bytes);
        Ok(Outcome::Ok)
    }

    /// A new state (`reuse` = 0) or overwrites the state `reuse` with the serialized `bytes`.
    pub fn deserialize_state(&mut self, bytes: &[u8], reuse: usize) -> CallResult<usize> {
        let state = blob::decode_as::<M>(bytes)?;
        state::check(&state)?;
        self.states.store(self.names.fmu_state, reuse, state)
    }
}

/// A slave of either model, picked at instantiation by the GUID or instantiation token: what
/// the ABI layers hold. Every method forwards to the [`Slave`] of its model.
// The variants differ in size (FlexPlate's inputs, outputs and plate are inline), but an
// instance is one heap allocation of the ABI layer (`abi::boxed`): boxing a variant would only
// add an indirection to every call.
#[allow(clippy::large_enum_variant)]
pub enum AnySlave {
    FlexPlate(Slave<Plate>),
    FlexSpacecraft(Slave<Spacecraft>),
}

/// `$body` with `$s` bound to the slave of whichever model `$any` holds.
macro_rules! each {
    ($any:expr, $s:ident => $body:expr) => {
        match $any {
            AnySlave::FlexPlate($s) => $body,
            AnySlave::FlexSpacecraft($s) => $body,
        }
    };
}

impl From<Slave<Plate>> for AnySlave {
    fn from(s: Slave<Plate>) -> Self {
        AnySlave::FlexPlate(s)
    }
}

impl From<Slave<Spacecraft>> for AnySlave {
    fn from(s: Slave<Spacecraft>) -> Self {
        AnySlave::FlexSpacecraft(s)
    }
}

/// The models the library exports.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ModelKind {
    FlexPlate,
    FlexSpacecraft,
}

impl ModelKind {
    pub fn table(self) -> &'static ModelTable {
        match self {
            ModelKind::FlexPlate => <Plate as Model>::TABLE,
            ModelKind::FlexSpacecraft => <Spacecraft as Model>::TABLE,
        }
    }

    /// Its `modelIdentifier`.
    pub fn identifier(self) -> &'static str {
        self.table().model_identifier
    }
}

impl AnySlave {
    /// A new instance of the model `kind` (see [`Slave::new`]).
    pub fn new(
        kind: ModelKind,
        names: &'static Names,
        name: &str,
        resource_location: Option<&str>,
        logger: Logger,
    ) -> AnySlave {
        match kind {
            ModelKind::FlexPlate => {
                Slave::<Plate>::new(names, name, resource_location, logger).into()
            }
            ModelKind::FlexSpacecraft => {
                Slave::<Spacecraft>::new(names, name, resource_location, logger).into()
            }
        }
    }

    pub fn kind(&self) -> ModelKind {
        match self {
            AnySlave::FlexPlate(_) => ModelKind::FlexPlate,
            AnySlave::FlexSpacecraft(_) => ModelKind::FlexSpacecraft,
        }
    }

    /// The variable table of the model.
    pub fn table(&self) -> &'static ModelTable {
        self.kind().table()
    }

    fn poisoned(&self) -> bool {
        each!(self, s => s.poisoned)
    }

    fn poison(&mut self) {
        each!(self, s => s.poisoned = true)
    }

    fn names(&self) -> &'static Names {
        each!(self, s => s.names)
    }

    pub fn name(&self) -> &str {
        each!(self, s => s.name())
    }

    pub fn phase(&self) -> Phase {
        each!(self, s => s.phase())
    }

    pub fn frozen(&self) -> bool {
        each!(self, s => s.frozen())
    }

    pub fn freeze(&mut self) {
        each!(self, s => s.freeze())
    }

    pub fn time(&self) -> f64 {
        each!(self, s => s.time())
    }

    pub fn log(&self, severity: Severity, message: &str) {
        each!(self, s => s.log(severity, message))
    }

    pub fn event(&self, message: impl FnOnce() -> String) {
        each!(self, s => s.event(message))
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> CallResult {
        each!(self, s => s.set_debug_logging(on, categories))
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> CallResult {
        each!(self, s => s.setup_experiment(tolerance, start_time, stop_time))
    }

    pub fn enter_initialization_mode(&mut self) -> CallResult {
        each!(self, s => s.enter_initialization_mode())
    }

    pub fn exit_initialization_mode(&mut self) -> CallResult {
        each!(self, s => s.exit_initialization_mode())
    }

    pub fn terminate(&mut self) -> CallResult {
        each!(self, s => s.terminate())
    }

    pub fn reset(&mut self) -> CallResult {
        each!(self, s => s.reset())
    }

    pub fn do_step(&mut self, current: f64, h: f64) -> CallResult {
        each!(self, s => s.do_step(current, h))
    }

    pub fn get_values(
        &mut self,
        vrs: &[u32],
        check: impl Fn(&Variable) -> CallResult<()>,
        put: impl FnMut(usize, f64),
    ) -> CallResult {
        each!(self, s => s.get_values(vrs, check, put))
    }

    pub fn array_len(&self, index: usize) -> usize {
        each!(self, s => s.array_len(index))
    }

    pub fn get_array(&mut self, index: usize, out: &mut Vec<f64>) -> CallResult {
        each!(self, s => s.get_array(index, out))
    }

    pub fn set_values(
        &mut self,
        vrs: &[u32],
        values: &[f64],
        check: impl Fn(&Variable) -> CallResult<()>,
    ) -> CallResult {
        each!(self, s => s.set_values(vrs, values, check))
    }

    pub fn set_input_rates(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> CallResult<Vec<String>> {
        each!(self, s => s.set_input_rates(vrs, orders, values))
    }

    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        derivative: &mut [f64],
    ) -> CallResult {
        each!(self, s => s.directional_derivative(unknowns, knowns, seed, derivative))
    }

    pub fn get_state(&mut self, reuse: usize) -> CallResult<usize> {
        each!(self, s => s.get_state(reuse))
    }

    pub fn set_state(&mut self, handle: usize) -> CallResult {
        each!(self, s => s.set_state(handle))
    }

    pub fn free_state(&mut self, handle: usize) -> CallResult {
        each!(self, s => s.free_state(handle))
    }

    pub fn serialized_state_size(&mut self, handle: usize) -> CallResult<usize> {
        each!(self, s => s.serialized_state_size(handle))
    }

    pub fn serialize_state(&mut self, handle: usize, buffer: &mut [u8]) -> CallResult {
        each!(self, s => s.serialize_state(handle, buffer))
    }

    pub fn deserialize_state(&mut self, bytes: &[u8], reuse: usize) -> CallResult<usize> {
        each!(self, s => s.deserialize_state(bytes, reuse))
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use std::cell::RefCell;
    use std::rc::Rc;

    pub(crate) static TEST_NAMES: Names = Names {
        instantiate: "fmiXInstantiate",
        setup_experiment: "fmiXSetupExperiment",
        exit_initialization_mode: "fmiXExitInitializationMode",
        do_step: "fmiXDoStep",
        free_instance: "fmiXFreeInstance",
        get_fmu_state: "fmiXGetFMUstate",
        serialized_fmu_state_size: "fmiXSerializedFMUstateSize",
        reset: "fmiXReset",
        last_successful_time: "fmiXLastSuccessfulTime",
        fmu_state: "FMUstate",
    };

    /// A fresh slave and the messages it logs.
    pub(crate) fn slave() -> (Slave, Rc<RefCell<Vec<String>>>) {
        let log = Rc::new(RefCell::new(Vec::new()));
        let sink = log.clone();
        let logger = Logger::new(
            Box::new(move |s, c, m| sink.borrow_mut().push(format!("{s:?} {c} {m}"))),
            false,
        );
        (Slave::new(&TEST_NAMES, "t", None, logger), log)
    }

    fn any(_: &Variable) -> CallResult<()> {
        Ok(())
    }

    #[test]
    fn refused_multi_set_changes_nothing() {
        let (mut s, _) = slave();
        let before = s.inputs;
        let err = s.set_values(&[1, 2], &[3.0, f64::NAN], any).unwrap_err();
        assert_eq!(err.kind, FaultKind::Error);
        assert!(err.message.contains("omega_3"), "{err:?}");
        assert_eq!(s.inputs, before);
    }

    #[test]
    fn a_step_a_smaller_step_could_complete_is_discarded_a_blow_up_is_an_error() {
        let (mut s, _) = slave();
        s.phase = Phase::Stepping;
        let singular = s.step_fault(Error::Singular("pivot 0".into()));
        assert_eq!(singular.kind, FaultKind::Discard);
        assert!(singular.message.contains("a smaller step may succeed"));
        assert!(singular.message.contains("(fmiXLastSuccessfulTime = 0 s)"));
        assert_eq!(s.phase(), Phase::StepFailed);
        s.phase = Phase::Stepping;
        let too_long = s.step_fault(Error::InvalidStep("1e10 internal steps".into()));
        assert_eq!(too_long.kind, FaultKind::Discard);
        s.phase = Phase::Stepping;
        let diverged = s.step_fault(Error::Diverged {
            time: 1.0,
            reason: "tip deflection".into(),
        });
        assert_eq!(diverged.kind, FaultKind::Error);
        assert!(
            diverged
                .message
                .contains("is kept (fmiXGetFMUstate retrieves it)")
        );
        assert_eq!(s.phase(), Phase::Stepping, "the ABI layer handles errors");
    }

    #[test]
    fn a_frozen_slave_reads_its_plate_as_it_is_until_a_state_or_reset() {
        let (mut s, _) = slave();
        let tip = [crate::variables::index_of("tip_u3").unwrap() as u32];
        s.freeze();
        let err = s.get_values(&tip, any, |_, _| {}).unwrap_err();
        assert!(
            err.message
                .contains("no outputs: the error happened before the plate")
        );
        s.reset().unwrap();
        assert!(!s.frozen());
        s.enter_initialization_mode().unwrap();
        s.exit_initialization_mode().unwrap();
        let saved = s.get_state(0).unwrap();
        s.set_values(&[1], &[5.0], any).unwrap();
        s.freeze();
        // The input set before the freeze is not applied: the plate is as it was.
        let mut d = [f64::NAN];
        s.directional_derivative(&tip, &[1], &[1.0], &mut d)
            .unwrap();
        assert_eq!(d, [0.0]);
        s.set_state(saved).unwrap();
        assert!(!s.frozen());
        assert_eq!(s.phase(), Phase::Stepping);
    }

    #[test]
    fn guarded_turns_a_panic_into_a_fatal_fault() {
        let (mut s, _) = slave();
        let f = guarded(&mut s, |_| -> CallResult { panic!("boom 100%") }).unwrap_err();
        assert_eq!(f.kind, FaultKind::Fatal);
        assert_eq!(f.message, "internal error: boom 100%");
        assert_eq!(f.severity(), Severity::Fatal);
    }
}
