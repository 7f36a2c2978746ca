//! Both models through the FMI 2 and FMI 3 C APIs: call sequences, FMU states, descriptions,
//! concurrency, outputs computed when read. One test crate for all of them.

#[path = "../capi/mod.rs"]
mod capi;
#[path = "../capi3/mod.rs"]
mod capi3;

mod concurrency;
mod fmi3_api;
mod fmi_api;
mod lazy_outputs;
mod model_description;
mod spacecraft_fmi3_api;
mod spacecraft_fmi_api;
