//! Time integration and the linear algebra under it.

pub mod generalized_alpha;
pub mod linear;

pub use generalized_alpha::{FactorMemo, GeneralizedAlpha, Reference, Scheme, State, StepEnd};
