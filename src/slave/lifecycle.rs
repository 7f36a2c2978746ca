//! The slave of one model ([`Slave`]): what it holds, and its life from instantiation through
//! the experiment, initialization and the steps to reset. Values: [`super::access`]; FMU
//! states: [`super::fmu_states`].

use super::fault::{CallResult, Fault, Outcome, fail};
use super::log::{Logger, Severity};
use super::models::Model;
use super::state::States;
use super::values::Slot;
use super::{Names, Phase};
use crate::error::Error;
use crate::groups::Groups;
use crate::variables::ModelTable;

/// One co-simulation slave of the model `M`: parameters, inputs, the model, time, FMU states
/// and the logger.
pub struct Slave<M: Model> {
    pub(super) names: &'static Names,
    pub(super) name: String,
    pub(super) logger: Logger,
    pub(super) phase: Phase,
    /// After an error: values read as they are, nothing is recomputed (see the module docs).
    pub(super) frozen: bool,
    /// After a caught panic: every call is refused ([`super::guard`]).
    pub(super) poisoned: bool,
    pub(super) params: M::Params,
    pub(super) inputs: M::Inputs,
    pub(super) rates: M::Inputs,
    /// Inputs, rates, parameters or the start time changed since the model last saw them.
    pub(super) dirty: bool,
    pub(super) start_time: f64,
    pub(super) stop_time: Option<f64>,
    pub(super) time: f64,
    pub(super) model: Option<M>,
    /// The outputs of the model as it is, for the groups `cached_groups`; emptied wherever
    /// the slave changes the model.
    pub(super) cached: M::Outputs,
    pub(super) cached_groups: Groups,
    pub(super) states: States<M>,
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
                M::IDENTITY.guid,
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
            model: None,
            cached: M::Outputs::default(),
            cached_groups: Groups::NONE,
            states: States::default(),
        }
    }

    pub fn name(&self) -> &str {
        &self.name
    }

    /// The variable table of the model.
    pub fn table(&self) -> &'static ModelTable {
        M::TABLE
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
        let ready = self.model.as_ref().map(|p| p.ready(self.start_time));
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
    /// allocated FMU states are kept). The model is kept too: initialization rebuilds it only
    /// if the parameters then differ from its own, else it restarts it at rest, which replays
    /// a new model bit for bit ([`Model::start_at`]). A sweep that resets one instance between
    /// runs of the same parameters so skips building the model (FlexPlate's assembly and
    /// modal analysis).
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

    pub(super) fn initializing(&self) -> bool {
        matches!(self.phase, Phase::Instantiated | Phase::Initialization)
    }

    // ---- the model --------------------------------------------------------------------

    /// Drops the cached outputs: the model is about to change.
    pub(super) fn forget_outputs(&mut self) {
        self.cached_groups = Groups::NONE;
    }

    /// Brings the model up to date with the parameters, inputs and rates: before and during
    /// initialization it is (re)built when the parameters changed and put at rest at the
    /// start time; afterwards the new inputs are applied (consistent acceleration).
    pub(super) fn sync(&mut self) -> CallResult<&mut M> {
        let initializing = self.initializing();
        if initializing
            && self
                .model
                .as_ref()
                .is_none_or(|p| p.params() != &self.params)
        {
            M::validate(&self.params)?;
            self.model = None;
            self.model = Some(M::try_new(&self.params)?);
            self.dirty = true; // started below, which forgets the old model's outputs
        }
        if self.model.is_none() {
            return fail(format!(
                "the {} has not been built (internal error)",
                M::NOUN
            ));
        }
        if self.dirty {
            self.forget_outputs(); // before the model changes: applying may fail half-way
            let model = self.model.as_mut().expect("checked above");
            if initializing {
                model.start_at(self.start_time, &self.inputs)?;
            } else {
                model.set_inputs(&self.inputs)?;
            }
            model.set_rates(&self.rates)?;
            self.dirty = false;
        }
        Ok(self.model.as_mut().expect("checked above"))
    }

    /// The model to read: brought up to date, or when frozen as it is (`what` names what
    /// could not be read before the model was built).
    pub(super) fn model_to_read(&mut self, what: &str) -> CallResult<&mut M> {
        if !self.frozen {
            return self.sync();
        }
        match self.model.as_mut() {
            Some(model) => Ok(model),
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
        let model = self.sync()?;
        let result = model.do_step(h);
        self.forget_outputs(); // also after a failure: the model's state was rewound
        // Validity warnings raised by the new inputs are passed on even when the step fails.
        let warned = self.forward_warnings(self.names.do_step);
        if let Err(e) = result {
            return Err(self.step_fault(e));
        }
        if let Some(model) = self.model.as_ref() {
            self.inputs = model.inputs();
        }
        self.time = t_end;
        Ok(Outcome::warned(warned))
    }

    /// The fault of a failed step, whose start state the model has kept. A blown-up solution
    /// is an error: a smaller step would blow up too. A singular effective matrix (S = m +
    /// h/2 c + h²/4 k depends on the step) or a step too long for the internal steps is
    /// discarded: a smaller step can succeed, so the master may retry from the state of the
    /// last successful time (an FMU state saved in StepFailed holds it).
    pub(super) fn step_fault(&mut self, e: Error) -> Fault {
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

    /// Logs the model's pending validity warnings as "`function`: warning"; true if any.
    pub(super) fn forward_warnings(&mut self, function: &str) -> bool {
        let warnings = self
            .model
            .as_mut()
            .map(M::take_warnings)
            .unwrap_or_default();
        for w in &warnings {
            self.logger
                .log(Severity::Warning, &format!("{function}: {w}"));
        }
        !warnings.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::slave::fault::FaultKind;
    use crate::slave::tests::slave;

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
}
