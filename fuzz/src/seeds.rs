//! The seed corpora of one model (the module that includes this names it `model`): see
//! make_seeds.rs. FlexSpacecraft's corpora are those of FlexPlate's targets prefixed
//! `spacecraft_`.

use super::{fmi3_ops, harness, model};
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
        let c = harness::instantiate(model::GUID, 1, false);
        harness::small_mesh(c);
        keep("instantiated", c);
        assert_eq!(fmi2EnterInitializationMode(c), 0);
        keep("initializing", c);
        fmi2FreeInstance(c);

        // The live instance's plate after one step, then spinning up (ω2 ramped by its input
        // derivative): factors at an earlier hub motion, refinement sweeps, a refactorization.
        let c = harness::running();
        keep("running", c);
        let (name, rate) = model::RAMP;
        let base = model::RUN_REALS.iter().find(|r| r.0 == name).map_or(0.0, |r| r.1);
        let (vr, order) = (harness::vr(name), 1);
        assert_eq!(fmi2SetRealInputDerivatives(c, &vr, 1, &order, &rate), 0);
        for k in 1..30 {
            let w = base + rate * 0.01 * k as f64;
            assert_eq!(fmi2SetReal(c, &vr, 1, &w), 0);
            assert!(fmi2DoStep(c, k as f64 * 0.01, 0.01, 1) <= 1);
        }
        keep("spinning_up", c);
        assert_eq!(fmi2Terminate(c), 0);
        keep("terminated", c);
        fmi2FreeInstance(c);

        // Other parameters than the live instance's: another mesh and thickness (FlexSpacecraft:
        // and three plates on a heavier hub), and the assumed-modes discretization without
        // dynamic stiffening.
        let spacecraft = !model::HAS_ARRAY;
        let (other_ints, other_reals) = if spacecraft {
            (
                &[("n_elements_length", 3), ("n_plates", 3)][..],
                &[("thickness", 0.003), ("hub_mass", 80.0), ("hub_inertia_12", 0.5)][..],
            )
        } else {
            (&[("n_elements_length", 3)][..], &[("thickness", 0.003)][..])
        };
        for (name, ints, reals) in [
            ("other_mesh", other_ints, other_reals),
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
            let c = harness::instantiate(model::GUID, 1, false);
            harness::small_mesh(c);
            for (n, v) in ints {
                assert_eq!(fmi2SetInteger(c, &harness::vr(n), 1, v), 0, "{n}");
            }
            for (n, v) in reals {
                assert_eq!(fmi2SetReal(c, &harness::vr(n), 1, v), 0, "{n}");
            }
            for &(n, v) in model::RUN_REALS {
                assert_eq!(fmi2SetReal(c, &harness::vr(n), 1, &(v * 5.0 / 3.0)), 0, "{n}");
            }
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

/// Writes the corpora of the targets named (all without a name) under `dir`, their names
/// prefixed by `prefix`.
pub fn write_all(dir: &Path, prefix: &str, wanted: &[String]) {
    let want = |t: &str| wanted.is_empty() || wanted.iter().any(|w| *w == format!("{prefix}{t}"));
    if want("fmi3_call_sequence") {
        fmi3_seeds(&dir.join(format!("{prefix}fmi3_call_sequence")));
    }
    if want("deserialize_state") || want("call_sequence") {
        fmi2_seeds(&dir.join(format!("{prefix}deserialize_state")), &dir.join(format!("{prefix}call_sequence")));
    }
}

/// The corpora of deserialize_state and call_sequence.
fn fmi2_seeds(ds: &Path, cs: &Path) {
    for d in [ds, cs] {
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
}

/// Writes the bytes of a fmi3_call_sequence input (see fuzz_targets/fmi3_ops.rs).
#[derive(Default)]
struct Enc(Vec<u8>);

/// The variants of `fmi3_ops::Op`, in order.
const OPS: &[&str] = &[
    "Instantiate", "InstantiateOther", "Free", "Enter", "Exit", "Terminate", "Reset",
    "EnterConfiguration", "ExitConfiguration", "DebugLogging", "SetFloat64", "GetFloat64",
    "SetInt32", "GetInt32", "SetInt64", "GetInt64", "SetUInt64", "GetUInt64", "SetBoolean",
    "GetBoolean", "NoVariables", "DoStep", "GetState", "SetState", "FreeState", "Serialize",
    "Derivative", "Dependencies", "Refused", "NullArgs",
];

impl Enc {
    fn op(&mut self, name: &str) -> &mut Self {
        let n = OPS.len() as u64;
        let k = OPS.iter().position(|&o| o == name).expect(name) as u64;
        let tag = ((k << 32) + n - 1) / n;
        assert_eq!(tag * n >> 32, k);
        // The target takes Vec<Op> from the rest of the input: a true byte before each op.
        self.0.push(1);
        self.0.extend_from_slice(&(tag as u32).to_le_bytes());
        self
    }
    fn b(&mut self, v: bool) -> &mut Self {
        self.0.push(v as u8);
        self
    }
    fn u8(&mut self, v: u8) -> &mut Self {
        self.0.push(v);
        self
    }
    fn f64(&mut self, v: f64) -> &mut Self {
        self.0.extend_from_slice(&v.to_le_bytes());
        self
    }
    fn u64(&mut self, v: u64) -> &mut Self {
        self.0.extend_from_slice(&v.to_le_bytes());
        self
    }
    fn none(&mut self) -> &mut Self {
        self.b(false)
    }
    /// Up to four value references, by name ("time" for the independent variable,
    /// "deflection_u3" for the array output; see `fmi3_ops::Refs`).
    fn refs(&mut self, names: &[&str]) -> &mut Self {
        let mut raw = [0u8; 4];
        for (r, n) in raw.iter_mut().zip(names) {
            *r = match *n {
                "time" => 254,
                "deflection_u3" => 251,
                _ => harness::vr(n) as u8,
            };
        }
        self.u8(names.len() as u8);
        self.0.extend_from_slice(&raw);
        self
    }
    fn slot(&mut self, name: &str, slot: bool) -> &mut Self {
        self.op(name).b(slot)
    }
    /// A good instantiation: name, token, eventModeUsed, earlyReturnAllowed,
    /// requiredIntermediate, logging, resources, the small mesh in Configuration Mode.
    fn instantiate(&mut self, slot: bool, logging: bool, configure: bool) -> &mut Self {
        self.slot("Instantiate", slot).u8(0).u8(0).b(false).b(false).b(false).b(logging).b(false).b(configure)
    }
    fn reset(&mut self, slot: bool, configure: bool) -> &mut Self {
        self.slot("Reset", slot).b(configure)
    }
    /// fmi3SetUInt64 of the mesh (n_elements_length, n_elements_width); fmi3SetInt32 where
    /// they are not structural (FlexSpacecraft).
    fn set_mesh(&mut self, slot: bool, length: u64, width: u64) -> &mut Self {
        let mesh = ["n_elements_length", "n_elements_width"];
        if model::HAS_ARRAY {
            self.slot("SetUInt64", slot).refs(&mesh);
            self.u64(length).u64(width).u64(0).u64(0).b(false)
        } else {
            self.slot("SetInt32", slot).refs(&mesh);
            for v in [length as i32, width as i32, 0, 0] {
                self.0.extend_from_slice(&v.to_le_bytes());
            }
            self.b(false)
        }
    }
    /// The mesh read back with its type.
    fn get_mesh(&mut self, slot: bool) -> &mut Self {
        let op = if model::HAS_ARRAY { "GetUInt64" } else { "GetInt32" };
        self.slot(op, slot).refs(&["n_elements_length", "n_elements_width"]).b(false)
    }
    /// Enter (no tolerance, start 0, no stop), set the model's seed input, exit.
    fn initialize(&mut self, slot: bool, omega: f64) -> &mut Self {
        self.slot("Enter", slot).none().f64(0.0).none();
        self.slot("SetFloat64", slot).refs(&[model::SEED_INPUT]).f64(omega).f64(0.0).f64(0.0).f64(0.0).b(false);
        self.slot("Exit", slot)
    }
    fn step(&mut self, slot: bool, h: f64) -> &mut Self {
        self.slot("DoStep", slot).b(true).f64(0.0).f64(h).b(true)
    }
    fn get_outputs(&mut self, slot: bool) -> &mut Self {
        self.slot("GetFloat64", slot).refs(&model::READS).u8(0)
    }
    fn serialize(&mut self, slot: bool, state: u8, flip: Option<(u16, u8)>, to_other: bool) -> &mut Self {
        self.slot("Serialize", slot).u8(state).b(false);
        match flip {
            Some((at, x)) => {
                self.b(true);
                self.0.extend_from_slice(&at.to_le_bytes());
                self.u8(x)
            }
            None => self.none(),
        };
        self.none().b(to_other).none()
    }
    fn derivative(&mut self, slot: bool, adjoint: bool) -> &mut Self {
        self.slot("Derivative", slot).b(adjoint);
        self.refs(&model::READS[..2]).refs(&model::KNOWNS);
        self.f64(1.0).f64(0.5).f64(0.0).f64(0.0).b(false)
    }
}

fn fmi3_seeds(dir: &Path) {
    let _ = std::fs::remove_dir_all(dir);
    std::fs::create_dir_all(dir).unwrap();
    let mut seeds: Vec<(&str, Enc)> = Vec::new();

    // One instance through its life: steps, getters of every type, states, derivatives.
    let mut e = Enc::default();
    e.instantiate(false, false, false).initialize(false, 3.0);
    for _ in 0..3 {
        e.step(false, 0.01);
    }
    e.get_outputs(false);
    e.get_mesh(false);
    e.slot("GetFloat64", false).refs(&["deflection_u3", "time"]).u8(0);
    e.slot("GetInt64", false).refs(&["discretization"]).b(false);
    e.slot("GetBoolean", false).refs(&["dynamic_stiffening"]).b(false);
    e.slot("GetState", false).none();
    e.step(false, 0.01);
    e.slot("SetState", false).u8(0);
    e.serialize(false, 0, None, false);
    e.slot("SetState", false).u8(1);
    e.derivative(false, false).derivative(false, true);
    e.slot("Dependencies", false).u8(harness::vr(model::READS[1]) as u8);
    e.step(false, 0.01);
    e.slot("FreeState", false).u8(0);
    e.slot("Terminate", false);
    e.get_outputs(false);
    e.reset(false, true);
    e.initialize(false, 1.0).step(false, 0.02);
    e.slot("Free", false);
    seeds.push(("lifecycle", e));

    // Two instances: states across them (handles refused, blobs accepted, a corrupt blob).
    let mut e = Enc::default();
    e.instantiate(false, true, true).instantiate(true, false, false);
    e.initialize(false, 2.0).initialize(true, 5.0);
    e.step(false, 0.01).step(true, 0.01);
    e.slot("GetState", false).none();
    e.slot("GetState", true).none();
    e.serialize(false, 0, None, true);
    e.slot("SetState", true).u8(2);
    e.slot("SetState", true).u8(0);
    e.serialize(true, 1, Some((100, 0x55)), false);
    e.step(false, 0.01).step(true, 0.01);
    e.get_outputs(true);
    e.slot("Free", true);
    e.slot("SetState", false).u8(0);
    e.step(false, 0.01);
    seeds.push(("two_instances", e));

    // Error paths: refused functions, types without variables, bad steps, NULL arguments;
    // each fmi3Error enters Terminated, left by fmi3Reset or fmi3SetFMUState.
    let mut e = Enc::default();
    e.instantiate(false, true, false);
    e.slot("Refused", false).u8(0);
    e.reset(false, false);
    e.slot("NoVariables", false).u8(0).b(false).refs(&[model::SEED_INPUT]);
    e.reset(false, false);
    e.slot("NoVariables", false).u8(6).b(true).refs(&[]);
    e.initialize(false, 3.0).step(false, 0.01);
    e.slot("GetState", false).none();
    e.step(false, f64::NAN);
    e.slot("SetState", false).u8(0);
    e.step(false, -1.0);
    e.slot("SetState", false).u8(0);
    e.step(false, 1e8);
    e.step(false, 0.0);
    e.slot("NullArgs", false);
    e.reset(false, false);
    e.slot("Exit", false);
    seeds.push(("error_paths", e));

    // Configuration Mode and the array: the mesh set there (and in Instantiated), the array
    // read with the right count and a wrong one, then what each mode refuses: a Float64 in
    // Configuration Mode, fmi3EnterInitializationMode from it, the mesh out of range, as
    // Int32, and after initialization; the array's dependencies and derivatives.
    let mut e = Enc::default();
    e.instantiate(false, true, true);
    e.slot("EnterConfiguration", false);
    e.set_mesh(false, 3, 2);
    e.get_mesh(false);
    e.slot("ExitConfiguration", false);
    e.initialize(false, 3.0).step(false, 0.01).step(false, 0.01);
    e.slot("GetFloat64", false).refs(&["deflection_u3", model::READS[0], "time"]).u8(0);
    e.slot("Dependencies", false).u8(251);
    e.slot("Derivative", false).b(false).refs(&["deflection_u3"]).refs(&[model::SEED_INPUT]);
    e.f64(1.0).f64(0.0).f64(0.0).f64(0.0).b(false);
    e.reset(false, false);
    e.set_mesh(false, 2, 4).initialize(false, 2.0).step(false, 0.01);
    e.slot("GetFloat64", false).refs(&["deflection_u3"]).u8(3);
    e.reset(false, true);
    e.slot("EnterConfiguration", false);
    e.slot("SetFloat64", false).refs(&[model::SEED_INPUT]).f64(1.0).f64(0.0).f64(0.0).f64(0.0).b(false);
    e.reset(false, false);
    e.slot("EnterConfiguration", false);
    e.slot("Enter", false).none().f64(0.0).none();
    e.reset(false, false);
    e.set_mesh(false, u64::MAX, 2);
    e.reset(false, false);
    e.slot("GetInt32", false).refs(&["n_elements_length"]).b(false);
    e.reset(false, false);
    e.initialize(false, 1.0);
    e.set_mesh(false, 2, 2);
    e.slot("GetFloat64", false).refs(&["deflection_u3"]).u8(0);
    seeds.push(("configuration", e));

    // Refused instantiations.
    let mut e = Enc::default();
    e.slot("Instantiate", false).u8(0).u8(1).b(false).b(false).b(false).b(true).b(false).b(false);
    e.slot("Instantiate", false).u8(0).u8(0).b(true).b(false).b(false).b(true).b(false).b(false);
    e.slot("Instantiate", false).u8(2).u8(0).b(false).b(false).b(true).b(true).b(true).b(false);
    e.op("InstantiateOther").b(true);
    e.instantiate(true, true, false).step(true, 0.01);
    seeds.push(("instantiate", e));

    for (name, e) in seeds {
        std::fs::write(dir.join(name), &e.0).unwrap();
        // Decode as the target does and show it, so that a seed that no longer means what
        // it says is seen.
        use arbitrary::Arbitrary;
        let ops = Vec::<fmi3_ops::Op>::arbitrary_take_rest(arbitrary::Unstructured::new(&e.0)).unwrap();
        println!("fmi3_call_sequence/{name}: {} ops", ops.len());
        for op in &ops {
            println!("  {op:?}");
        }
    }
}
