//! FlexSpacecraft's physics: invariants, limits, the prescribed model inside, the kinetics by
//! quadrature, the linear model, the reaction wheels. One test crate for all of them.

#[path = "../common/mod.rs"]
mod common;

mod modal_damping;
mod one_correction;
mod per_plate;
mod spacecraft;
mod spacecraft_linear;
mod tip_body;
mod wheels;
