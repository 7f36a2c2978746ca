//! How a call fails ([`Fault`]) or goes ([`Outcome`]), and the one guard of both ABI layers
//! ([`guard`]): panics caught, faults logged with their severity, a fatal one ending the
//! instance.

use super::AnySlave;
use super::log::Severity;
use crate::error::Error;
use std::panic::{AssertUnwindSafe, catch_unwind};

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
    pub(super) fn warned(warned: bool) -> Outcome {
        if warned {
            Outcome::Warning
        } else {
            Outcome::Ok
        }
    }
}

pub type CallResult<T = Outcome> = Result<T, Fault>;

pub(super) fn fail<T>(msg: impl Into<String>) -> CallResult<T> {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::slave::tests::slave;

    #[test]
    fn guarded_turns_a_panic_into_a_fatal_fault() {
        let (mut s, _) = slave();
        let f = guarded(&mut s, |_| -> CallResult { panic!("boom 100%") }).unwrap_err();
        assert_eq!(f.kind, FaultKind::Fatal);
        assert_eq!(f.message, "internal error: boom 100%");
        assert_eq!(f.severity(), Severity::Fatal);
    }
}
