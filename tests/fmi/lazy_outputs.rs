//! Outputs are computed when read, group by group, and cached until the model changes
//! (src/slave: `Slave::get_values`). Through the FMI 2 C API, for both models: after every
//! kind of change (exit of initialization, a parameter set while initializing, fmi2DoStep,
//! fmi2SetReal of an input that feeds through, input derivatives, fmi2SetFMUstate of a state and
//! of a deserialized one, a discarded step, fmi2Reset and a new initialization), an instance
//! that has cached every output reads subsets in shuffled orders and then all of them, and
//! each value must equal, bit for bit,
//! - a fresh evaluation: a new instance set to the same FMU state, whose cache is empty, and
//! - a second instance driven by the same calls that reads every output at every point.
//!
//! Without one of the slave's invalidations the first comparison fails (tried for each: the
//! stale values of the change's predecessor are read).

use crate::capi;

use capi::{DISCARD, Fmu, OK};
use flexplate::variables::{Causality, ModelTable};

/// A xorshift generator: reproducible shuffles.
struct Shuffle(u64);

impl Shuffle {
    fn next(&mut self, n: usize) -> usize {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 % n as u64) as usize
    }

    /// `k` of `items` in a random order (repeats allowed).
    fn pick<'a>(&mut self, items: &[&'a str], k: usize) -> Vec<&'a str> {
        (0..k).map(|_| items[self.next(items.len())]).collect()
    }

    /// All of `items` in a random order.
    fn permuted<'a>(&mut self, items: &[&'a str]) -> Vec<&'a str> {
        let mut v = items.to_vec();
        for i in (1..v.len()).rev() {
            v.swap(i, self.next(i + 1));
        }
        v
    }
}

fn outputs_of(table: &'static ModelTable) -> Vec<&'static str> {
    table
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| v.name)
        .collect()
}

/// The lazy instance, its twin that reads everything, and how to make a fresh instance.
struct Pair {
    lazy: Fmu,
    eager: Fmu,
    fresh: fn() -> Fmu,
    outputs: Vec<&'static str>,
    shuffle: Shuffle,
    /// Where the last check was, for the messages.
    point: String,
    /// The values of the last check: each change must change some output (else the
    /// comparisons could pass on values that are stale everywhere).
    last: Option<Vec<f64>>,
}

impl Pair {
    fn new(fresh: fn() -> Fmu, table: &'static ModelTable) -> Pair {
        Pair {
            lazy: fresh(),
            eager: fresh(),
            fresh,
            outputs: outputs_of(table),
            shuffle: Shuffle(0x9E37_79B9_7F4A_7C15),
            point: String::new(),
            last: None,
        }
    }

    /// The same call on both instances; their statuses must agree.
    fn both(&self, call: impl Fn(&Fmu) -> i32) -> i32 {
        let (a, b) = (call(&self.lazy), call(&self.eager));
        assert_eq!(a, b, "{}: the twins disagree", self.point);
        a
    }

    /// Every output of a new instance set to the lazy instance's FMU state: evaluated with
    /// nothing cached.
    fn fresh_values(&self) -> Vec<f64> {
        let s = self.lazy.get_state();
        let bytes = self.lazy.serialize(s);
        let f = (self.fresh)();
        f.set_serialized_state(&bytes);
        f.get_reals(&self.outputs)
    }

    /// After the change named `point`: the lazy instance reads subsets in shuffled orders, then
    /// everything shuffled, each value checked against a fresh evaluation and against the
    /// twin; then it has every output cached for the next change.
    fn check(&mut self, point: &str) {
        self.check_values(point, true);
    }

    /// [`Pair::check`] after a change that changes no output at the instant (the exit of
    /// initialization at the parameters read while initializing; input derivatives, which
    /// act over the next step only): every value must be the last check's.
    fn check_unchanged(&mut self, point: &str) {
        self.check_values(point, false);
    }

    fn check_values(&mut self, point: &str, changes: bool) {
        self.point = point.to_string();
        let mut reads: Vec<Vec<&str>> = (1..=3)
            .map(|k| self.shuffle.pick(&self.outputs, k))
            .collect();
        reads.push(self.shuffle.permuted(&self.outputs));
        let read: Vec<(Vec<&str>, Vec<f64>)> = reads
            .into_iter()
            .map(|names| {
                let values = self.lazy.get_reals(&names);
                (names, values)
            })
            .collect();
        let expected = self.fresh_values();
        let eager = self.eager.get_reals(&self.outputs);
        assert_eq!(bits(&eager), bits(&expected), "{point}: the eager twin");
        if let Some(last) = self.last.replace(expected.clone()) {
            let changed: Vec<&str> = self
                .outputs
                .iter()
                .zip(last.iter().zip(&expected))
                .filter(|(_, (a, b))| a.to_bits() != b.to_bits())
                .map(|(name, _)| *name)
                .collect();
            if changes {
                assert!(!changed.is_empty(), "{point}: no output changed");
            } else {
                assert!(changed.is_empty(), "{point}: {changed:?} changed");
            }
        }
        for (names, values) in &read {
            for (name, value) in names.iter().zip(values) {
                let want = expected[self.outputs.iter().position(|o| o == name).unwrap()];
                assert_eq!(
                    value.to_bits(),
                    want.to_bits(),
                    "{point}: {name} read {value}, a fresh evaluation gives {want} (read {names:?})"
                );
            }
        }
    }

    /// One step of `h` from `t` on both, fmi2OK expected.
    fn step(&mut self, t: f64, h: f64) {
        assert_eq!(self.both(|f| f.step(t, h)), OK, "{}", self.point);
    }

    fn set(&mut self, name: &str, value: f64) {
        assert_eq!(self.both(|f| f.set_real(name, value)), OK, "{name}");
    }
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// Every kind of change, on a pair of instances of a model: `input` feeds through to some
/// outputs, `second` is another input, and the parameter (name, value, other value) changes
/// them at rest (while initializing).
fn every_change(pair: &mut Pair, input: &str, second: &str, parameter: (&str, f64, f64)) {
    let enter = |f: &Fmu| {
        assert_eq!(f.setup(0.0, None), OK);
        unsafe { flexplate::fmi2::ffi::fmi2EnterInitializationMode(f.c) }
    };
    let exit = |f: &Fmu| unsafe { flexplate::fmi2::ffi::fmi2ExitInitializationMode(f.c) };
    let (name, first, other) = parameter;
    assert_eq!(pair.both(enter), OK);
    pair.set(name, first);
    pair.set(input, 2.0);
    pair.check("initializing");
    pair.set(name, other);
    pair.check("a parameter set while initializing");
    assert_eq!(pair.both(exit), OK);
    pair.check_unchanged("exit initialization");

    let mut t = 0.0;
    for k in 0..3 {
        pair.step(t, 0.01);
        t += 0.01;
        pair.check(&format!("step {k}"));
    }
    pair.set(input, 3.0);
    pair.check("a feedthrough input set");
    pair.set(second, -1.5);
    pair.set(input, 3.5);
    pair.check("two inputs set");
    pair.step(t, 0.01);
    t += 0.01;
    pair.check("a step after the inputs");
    let derivative = |f: &Fmu| f.set_input_derivatives(&[(input, 1, 40.0)]);
    assert_eq!(pair.both(derivative), OK);
    pair.check_unchanged("input derivatives set");
    pair.step(t, 0.02);
    t += 0.02;
    pair.check("a step with input derivatives");

    let saved = (pair.lazy.get_state(), pair.eager.get_state());
    let (saved_t, blob) = (t, pair.lazy.serialize(saved.0));
    for _ in 0..2 {
        pair.step(t, 0.01);
        t += 0.01;
    }
    pair.check("two steps on");
    assert_eq!(pair.lazy.set_state(saved.0), OK);
    assert_eq!(pair.eager.set_state(saved.1), OK);
    t = saved_t;
    pair.check("fmi2SetFMUstate back two steps");
    pair.step(t, 0.01);
    pair.check("a step from the restored state");
    for f in [&pair.lazy, &pair.eager] {
        f.set_serialized_state(&blob);
    }
    t = saved_t;
    pair.check("a deserialized state set");

    // A step far too long for the internal steps is discarded after the new input is applied.
    pair.set(input, -4.0);
    assert_eq!(pair.both(|f| f.step(t, 1e9)), DISCARD);
    pair.check("a discarded step");

    assert_eq!(pair.both(|f| f.reset()), OK);
    assert_eq!(pair.both(enter), OK);
    pair.set(name, first);
    pair.set(input, 1.0);
    assert_eq!(pair.both(exit), OK);
    pair.check("reset and initialized again");
    pair.step(0.0, 0.01);
    pair.check("a step after the reset");
}

fn plate() -> Fmu {
    Fmu::new(false)
}

fn spacecraft() -> Fmu {
    let f = Fmu::spacecraft(false);
    assert_eq!(f.set_integer("n_elements_length", 4), OK);
    assert_eq!(f.set_integer("n_elements_width", 2), OK);
    f
}

#[test]
fn flexplate_outputs_read_lazily_are_a_fresh_evaluation_after_every_change() {
    let mut pair = Pair::new(plate, &flexplate::variables::flexplate::MODEL);
    // areal_density scales the root loads of the spin set while initializing.
    every_change(&mut pair, "omega_2", "accel_1", ("areal_density", 2.7, 3.1));
}

#[test]
fn flexplate_fe_modes_outputs_read_lazily_are_a_fresh_evaluation_after_every_change() {
    let fresh = || {
        let f = Fmu::new(false);
        assert_eq!(f.set_integer("discretization", 3), OK);
        f
    };
    let mut pair = Pair::new(fresh, &flexplate::variables::flexplate::MODEL);
    every_change(&mut pair, "domega_2", "omega_3", ("mount_yaw", 0.0, 0.3));
}

#[test]
fn flexspacecraft_outputs_read_lazily_are_a_fresh_evaluation_after_every_change() {
    let mut pair = Pair::new(spacecraft, &flexplate::variables::flexspacecraft::MODEL);
    // hub_mass changes the accelerations the force jumps the hub to.
    every_change(&mut pair, "force_1", "torque_2", ("hub_mass", 40.0, 55.0));
}

/// Fewer plates read zero tips: the cached tips of the plates taken away are not kept.
#[test]
fn flexspacecraft_tips_of_plates_taken_away_read_zero() {
    let mut pair = Pair::new(spacecraft, &flexplate::variables::flexspacecraft::MODEL);
    let enter = |f: &Fmu| {
        assert_eq!(f.setup(0.0, None), OK);
        unsafe { flexplate::fmi2::ffi::fmi2EnterInitializationMode(f.c) }
    };
    assert_eq!(pair.both(enter), OK);
    // Pitched plates spinning about a1 (omega_start_1) start deflected.
    pair.set("mount_pitch", 0.3);
    pair.set("omega_start_1", 1.0);
    assert_eq!(pair.both(|f| f.set_integer("n_plates", 3)), OK);
    pair.check("three plates");
    assert_ne!(pair.lazy.get_real("tip_u3_3"), 0.0);
    assert_eq!(pair.both(|f| f.set_integer("n_plates", 2)), OK);
    pair.check("two plates");
    assert_eq!(pair.lazy.get_real("tip_u3_3"), 0.0);
}
