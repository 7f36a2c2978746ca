//! Arbitrary bytes into FlexSpacecraft's fmi2DeSerializeFMUstate (see deserialize.rs): its
//! magic, GUID and payload (hub state, plate states, parameters).
#![no_main]

#[path = "harness.rs"]
mod harness;
#[path = "models.rs"]
mod models;
use models::flexspacecraft as model;

#[path = "deserialize.rs"]
mod body;

libfuzzer_sys::fuzz_target!(|data: &[u8]| body::run(data));
