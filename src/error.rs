//! The crate's one error type. `slave/` turns it into a `Fault`, and only `fmi2/` and `fmi3/`
//! map that to their statuses.

use std::fmt;

/// Everything that can go wrong in the plate model.
#[derive(Clone, Debug, PartialEq)]
pub enum Error {
    /// A parameter is outside its valid range; the message names the variable and the range.
    InvalidParameter {
        name: &'static str,
        value: f64,
        valid: String,
    },
    /// An input (hub motion) is not finite.
    InvalidInput { name: &'static str, value: f64 },
    /// A time step argument is unusable (non-positive or non-finite).
    InvalidStep(String),
    /// The solution left the range of the model: non-finite, or a deflection beyond any
    /// small-deflection validity.
    Diverged { time: f64, reason: String },
    /// A linear factorization failed (singular effective matrix).
    Singular(String),
    /// A saved state does not fit this model (other build, parameters or a corrupt blob).
    BadState(String),
    /// Finite inputs or parameters too large for double precision: the accelerations they
    /// imply overflow.
    Overflow(String),
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::InvalidParameter { name, value, valid } => {
                write!(
                    f,
                    "invalid parameter {name} = {value}: valid range is {valid}"
                )
            }
            Error::InvalidInput { name, value } => {
                write!(f, "invalid input {name} = {value}: must be a finite number")
            }
            Error::InvalidStep(msg) => write!(f, "invalid step: {msg}"),
            Error::Diverged { time, reason } => {
                write!(f, "solution diverged at t = {time} s: {reason}")
            }
            Error::Singular(msg) => write!(f, "singular system: {msg}"),
            Error::BadState(msg) => write!(f, "unusable FMU state: {msg}"),
            Error::Overflow(msg) => write!(f, "overflow: {msg}"),
        }
    }
}

impl std::error::Error for Error {}

pub type Result<T> = std::result::Result<T, Error>;
