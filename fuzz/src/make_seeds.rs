//! Seed corpora for the fuzz targets (a plain binary: `cargo run --bin make_seeds` from fuzz/),
//! generated from real FMU states and call sequences by seeds.rs, once per model:
//! FlexPlate's under corpus/<target>, FlexSpacecraft's under corpus/spacecraft_<target>.
//!
//! `make_seeds [target...]` writes the corpora of the targets named (deserialize_state,
//! call_sequence, fmi3_call_sequence and their spacecraft_ twins), all of them without an
//! argument.

#[path = "../fuzz_targets/models.rs"]
mod models;

/// FlexPlate's seeds (the path: the directory of the files below).
#[path = "../fuzz_targets"]
mod plate {
    pub use super::models::flexplate as model;
    #[path = "fmi3_ops.rs"]
    pub mod fmi3_ops;
    #[path = "harness.rs"]
    pub mod harness;
    #[path = "../src/seeds.rs"]
    pub mod seeds;
}

/// FlexSpacecraft's seeds.
#[path = "../fuzz_targets"]
mod spacecraft {
    pub use super::models::flexspacecraft as model;
    #[path = "fmi3_ops.rs"]
    pub mod fmi3_ops;
    #[path = "harness.rs"]
    pub mod harness;
    #[path = "../src/seeds.rs"]
    pub mod seeds;
}

fn main() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("corpus");
    let wanted: Vec<String> = std::env::args().skip(1).collect();
    plate::seeds::write_all(&dir, "", &wanted);
    spacecraft::seeds::write_all(&dir, "spacecraft_", &wanted);
    println!("seeds written to {}", dir.display());
}
