//! 8 instances on 8 threads through the C API give bit-identical outputs to the same runs
//! done one after another (each run with its own spin rate, mesh and step count).

use crate::capi;
use capi::*;

const OUTPUTS: [&str; 6] = [
    "tip_u3",
    "tip_u3_corner_pos",
    "root_force_1",
    "root_moment_2",
    "root_moment_3",
    "strain_energy",
];

/// Run `k`: spin about a2 ramped to Ω_k = 2 + 1.5 k rad/s, plus a small a1 wobble; outputs
/// (as bits) after each step.
fn run(k: usize) -> Vec<u64> {
    let f = Fmu::new(false);
    let nx = 4 + 2 * (k % 3) as i32;
    assert_eq!(
        f.init(
            &[],
            &[("n_elements_length", nx), ("n_elements_width", 2)],
            &[]
        ),
        OK
    );
    let omega = 2.0 + 1.5 * k as f64;
    let (h, steps) = (0.01, 40 + 10 * k);
    let mut bits = Vec::new();
    for i in 0..steps {
        let t = i as f64 * h;
        let ramp = (t / 0.3).min(1.0);
        assert_eq!(f.set_real("omega_2", omega * ramp), OK);
        assert_eq!(f.set_real("omega_1", 0.1 * (7.0 * t).sin()), OK);
        let s = f.step(t, h);
        assert!(
            s == OK || s == WARNING,
            "run {k} step {i}: {:?}",
            f.messages()
        );
        bits.extend(f.get_reals(&OUTPUTS).iter().map(|v| v.to_bits()));
    }
    bits
}

#[test]
fn eight_threads_match_sequential_runs_bit_for_bit() {
    let sequential: Vec<Vec<u64>> = (0..8).map(run).collect();
    let threads: Vec<_> = (0..8).map(|k| std::thread::spawn(move || run(k))).collect();
    let parallel: Vec<Vec<u64>> = threads.into_iter().map(|t| t.join().unwrap()).collect();
    for k in 0..8 {
        assert!(!sequential[k].is_empty());
        assert_eq!(
            sequential[k], parallel[k],
            "run {k} differs between threads and sequence"
        );
    }
    // The runs really differ from each other (no accidental sharing).
    for k in 1..8 {
        let last = |v: &[u64]| v[v.len() - 6..].to_vec();
        assert_ne!(last(&sequential[k]), last(&sequential[0]), "run {k}");
    }
}
