//! FlexSpacecraft's fmi2 call sequences (see fmi2_sequence.rs): instantiated by its GUID, its
//! variable table's value references.
#![no_main]

#[path = "harness.rs"]
mod harness;
#[path = "models.rs"]
mod models;
use models::flexspacecraft as model;

#[path = "fmi2_sequence.rs"]
mod body;

libfuzzer_sys::fuzz_target!(|ops: Vec<body::Op>| body::run(ops));
