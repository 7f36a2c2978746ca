//! The version-neutral co-simulation slave: everything FMI 2 and FMI 3 share, with no FMI
//! type, no C type and no unsafe code. `fmi2/` and `fmi3/` are thin layers over it: each owns
//! its standard's state machine, types, statuses and the C ABI, and names no model.
//!
//! - [`Model`] ([`models`]): what the slave needs of a model; each model's adapter implements
//!   it ([`flexplate`], [`flexspacecraft`]). [`registry`] lists the models once: the ABI
//!   layers find the one an importer names there (by GUID or token) and hold an [`AnySlave`]
//!   ([`any`] forwards its calls to the [`Slave`] of its model).
//! - [`Phase`]: what the slave is doing (instantiated, initializing, stepping, after a failed
//!   step, terminated). Which call is allowed when is the ABI layer's rule; the slave only
//!   needs the phase to know whether parameters may change and how inputs reach the model.
//!   After an error the ABI layer may [freeze](Slave::freeze) it (FMI 2.0 §4.2.4's error
//!   state): its values then read as they are, for debugging, and nothing is recomputed
//!   until an FMU state is set or the slave is reset.
//! - [`lifecycle`]: the [`Slave`] of one model, from instantiation through the experiment,
//!   initialization and the steps to reset. The model is built from the parameters when
//!   first needed while initializing (an output is read) and at the end of initialization;
//!   outputs are valid from then on. Inputs over a step: held, or ramped with their rates
//!   (order 1; they stay in force until set again); after a step they read back as the ramped
//!   values at the new time, which is where the model is. A step that a smaller step could
//!   complete (singular effective matrix, too many internal steps) is a discard [`Fault`] and
//!   moves to StepFailed; a blown-up solution is an error. Either way the model keeps the
//!   state at the start of the step, readable and retrievable as a stepping state.
//! - [`access`]: values by value reference = row of the model's table ([`Model::TABLE`]),
//!   through its slots ([`values`], [`Model::SLOTS`]). Parameters can be set while
//!   instantiated or initializing, where they are validated; inputs while instantiated,
//!   initializing and stepping, never non-finite. A multi-value set is checked whole before
//!   anything changes. The ABI layer passes its own type rule (`check`) for every variable.
//!   Outputs are computed when read, by group ([`crate::groups`], [`Model::group`]), and
//!   cached until the slave changes its model (applying parameters, inputs or rates, a step,
//!   a restored state), so reading a few outputs costs what they cost and reading them again
//!   costs nothing.
//! - [`fmu_states`] and [`state`]: FMU states are owned by the slave and handed out as opaque
//!   handles unique in the process, so a stale or another instance's handle is refused with a
//!   message instead of being dereferenced. A state carries its parameters: setting it
//!   rebuilds the model when they differ, and puts the slave in the phase the state was saved
//!   in (a state saved while stepping, set into a just instantiated instance, continues
//!   stepping, as fmpy's simulate_fmu(fmu_state=...) does). Serialized states: [`state::blob`].
//! - [`fault`]: how a call fails, and the one guard of both ABI layers ([`guard`]).
//! - Messages ([`log`]) that name a function of the standard take its name from the ABI
//!   layer's [`Names`], so each API words them in its own terms.

// First: the `each!` of its list is used by the modules after it.
#[macro_use]
pub mod registry;

pub mod access;
mod any;
mod fault;
pub mod flexplate;
pub mod flexspacecraft;
mod fmu_states;
mod lifecycle;
pub mod log;
pub mod models;
pub mod state;
pub mod values;

pub use fault::{CallResult, Failure, Fault, FaultKind, Outcome, guard, guarded, panic_message};
pub use lifecycle::Slave;
pub use models::{Identity, Model};
pub use registry::{AnySlave, Entry};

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
    /// After a step that could not complete (the model is at the step's start).
    StepFailed,
    Terminated,
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::Plate;
    use log::Logger;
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
    pub(crate) fn slave() -> (Slave<Plate>, Rc<RefCell<Vec<String>>>) {
        let log = Rc::new(RefCell::new(Vec::new()));
        let sink = log.clone();
        let logger = Logger::new(
            Box::new(move |s, c, m| sink.borrow_mut().push(format!("{s:?} {c} {m}"))),
            false,
        );
        (Slave::new(&TEST_NAMES, "t", None, logger), log)
    }
}
