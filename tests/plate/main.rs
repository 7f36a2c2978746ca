//! FlexPlate's physics and behaviour: verification against closed forms and published values,
//! the assumed modes and fe_modes, the masters' step patterns, mounting, derivatives and linear
//! models. One test crate (one link) for all of them.

#[path = "../capi/mod.rs"]
mod capi;
#[path = "../common/mod.rs"]
mod common;

mod assumed_modes;
mod coriolis_kick;
mod derivatives;
mod linear_model;
mod longrun;
mod masters;
mod modal_damping;
mod mounting;
mod orthotropic;
mod reduced_order;
mod root_stress;
mod tip_body;
mod validity_warnings;
mod verification;
