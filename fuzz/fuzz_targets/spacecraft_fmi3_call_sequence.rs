//! FlexSpacecraft's fmi3 call sequences against the FMI 3.0 state machine (see fmi3_sequence.rs):
//! instantiated by its instantiationToken, its variable table's value references.
#![no_main]

#[path = "harness.rs"]
mod harness;
#[path = "models.rs"]
mod models;
use models::flexspacecraft as model;
#[path = "fmi3_sequence.rs"]
mod body;
#[path = "fmi3_ops.rs"]
mod ops;

libfuzzer_sys::fuzz_target!(|ops: Vec<ops::Op>| body::run(ops));
