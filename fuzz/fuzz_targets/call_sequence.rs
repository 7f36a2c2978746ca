//! FlexPlate's fmi2 call sequences (see fmi2_sequence.rs).
#![no_main]

#[path = "harness.rs"]
mod harness;
#[path = "models.rs"]
mod models;
use models::flexplate as model;

#[path = "fmi2_sequence.rs"]
mod body;

libfuzzer_sys::fuzz_target!(|ops: Vec<body::Op>| body::run(ops));
