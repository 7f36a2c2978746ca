//! Arbitrary bytes into FlexPlate's fmi2DeSerializeFMUstate (see deserialize.rs).
#![no_main]

#[path = "harness.rs"]
mod harness;
#[path = "models.rs"]
mod models;
use models::flexplate as model;

#[path = "deserialize.rs"]
mod body;

libfuzzer_sys::fuzz_target!(|data: &[u8]| body::run(data));
