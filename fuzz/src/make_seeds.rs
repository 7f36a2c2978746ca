//! Seed corpora for the fuzz targets, generated from real FMU states (so they follow the blob
//! format, the serde structs of the state, wherever it goes: after a format change rerun
//! `fuzz/target/x86_64-unknown-linux-gnu/release/make_seeds`, which `cargo fuzz build -O`
//! (scripts/fuzz.sh) leaves, and commit the corpus), and a few call sequences
//! for `call_sequence` (their bytes are read by `arbitrary`, so any bytes are a valid input;
//! these just start somewhere useful).
//!
//! `deserialize_state` seeds are named `<state>_<mode>`, the mode being the target's first
//! byte (see fuzz_targets/deserialize_state.rs): `raw` the whole blob into the live instance,
//! `payload` the payload alone, `fresh` into the reset instance with the small mesh,
//! `default` into the reset instance with the default parameters.

#[path = "../fuzz_targets/harness.rs"]
mod harness;

use flexplate::fmi2::ffi::*;
use std::path::Path;

/// The states to start from, as (name, serialized blob).
fn states() -> Vec<(&'static str, Vec<u8>)> {
    let mut out = Vec::new();
    let mut keep = |name, c| {
        let s = harness::get_state(c);
        out.push((name, harness::serialize(c, s)));
        let mut s = s;
        unsafe { assert_eq!(fmi2FreeFMUstate(c, &mut s), 0) };
    };
    unsafe {
        // Before the plate exists: instantiated, and in initialization mode.
        let c = harness::instantiate(flexplate::fmi2::GUID, 1, false);
        harness::small_mesh(c);
        keep("instantiated", c);
        assert_eq!(fmi2EnterInitializationMode(c), 0);
        keep("initializing", c);
        fmi2FreeInstance(c);

        // The live instance's plate after one step, then spinning up (ω2 ramped by its input
        // derivative): factors at an earlier hub motion, refinement sweeps, a refactorization.
        let c = harness::running();
        keep("running", c);
        let (vr, order, rate) = (harness::vr("omega_2"), 1, 8.0);
        assert_eq!(fmi2SetRealInputDerivatives(c, &vr, 1, &order, &rate), 0);
        for k in 1..30 {
            let w = 3.0 + 8.0 * 0.01 * k as f64;
            assert_eq!(fmi2SetReal(c, &vr, 1, &w), 0);
            assert!(fmi2DoStep(c, k as f64 * 0.01, 0.01, 1) <= 1);
        }
        keep("spinning_up", c);
        assert_eq!(fmi2Terminate(c), 0);
        keep("terminated", c);
        fmi2FreeInstance(c);

        // Other parameters than the live instance's: another mesh and thickness, and the
        // assumed-modes discretization without dynamic stiffening.
        for (name, ints, reals) in [
            (
                "other_mesh",
                &[("n_elements_length", 3)][..],
                &[("thickness", 0.003)][..],
            ),
            (
                "assumed_modes",
                &[
                    ("discretization", 2),
                    ("n_modes_length", 2),
                    ("n_modes_width", 1),
                ][..],
                &[][..],
            ),
        ] {
            let c = harness::instantiate(flexplate::fmi2::GUID, 1, false);
            harness::small_mesh(c);
            for (n, v) in ints {
                assert_eq!(fmi2SetInteger(c, &harness::vr(n), 1, v), 0, "{n}");
            }
            for (n, v) in reals {
                assert_eq!(fmi2SetReal(c, &harness::vr(n), 1, v), 0, "{n}");
            }
            let w = 5.0;
            assert_eq!(fmi2SetReal(c, &harness::vr("omega_2"), 1, &w), 0);
            assert_eq!(fmi2EnterInitializationMode(c), 0);
            assert_eq!(fmi2ExitInitializationMode(c), 0);
            for k in 0..3 {
                assert!(fmi2DoStep(c, k as f64 * 0.01, 0.01, 1) <= 1);
            }
            keep(name, c);
            fmi2FreeInstance(c);
        }
    }
    out
}

fn main() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("corpus");
    let ds = dir.join("deserialize_state");
    let cs = dir.join("call_sequence");
    for d in [&ds, &cs] {
        // Regenerated from scratch: no seed of an old format stays behind.
        let _ = std::fs::remove_dir_all(d);
        std::fs::create_dir_all(d).unwrap();
    }
    let h = harness::header_len();
    let write = |name: String, mode: u8, bytes: &[u8]| {
        let mut seed = vec![mode];
        seed.extend_from_slice(bytes);
        std::fs::write(ds.join(name), seed).unwrap();
    };
    for (name, blob) in states() {
        let payload = &blob[h..blob.len() - 8];
        write(format!("{name}_payload"), 1, payload);
        match name {
            "running" | "spinning_up" => {
                write(format!("{name}_raw"), 0, &blob);
                write(format!("{name}_fresh"), 1 | 2 | 4, payload);
                write(format!("{name}_default"), 1 | 2, payload);
            }
            "instantiated" => write(format!("{name}_fresh"), 1 | 2 | 4, payload),
            _ => {}
        }
        if name == "running" {
            // Past the magic: a truncated blob, and one of another format version.
            write("truncated_raw".into(), 0, &blob[..blob.len() / 2]);
            let mut other = blob.clone();
            other[8] ^= 0x80;
            write("other_version_raw".into(), 0, &other);
        }
    }
    // Call sequences: arbitrary's enum tag is a u32 read from the front; a few byte
    // patterns that decode to instantiate → setup → enter → exit → steps → state calls.
    let mut x: u64 = 0x2545_f491_4f6c_dd1d;
    for i in 0..8 {
        let mut bytes = Vec::new();
        for _ in 0..(64 + 64 * i) {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            bytes.push(x as u8);
        }
        std::fs::write(cs.join(format!("random_{i}")), &bytes).unwrap();
    }
    println!("seeds written to {}", dir.display());
}
