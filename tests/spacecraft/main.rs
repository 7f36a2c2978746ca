//! FlexSpacecraft's physics: invariants, limits, the prescribed model inside, the kinetics by
//! quadrature, the linear model. One test crate for all of them.

#[path = "../common/mod.rs"]
mod common;

mod per_plate;
mod spacecraft;
mod spacecraft_linear;
