//! FlexSpacecraft through the FMI 2.0 C API (the same library as FlexPlate; the GUID picks
//! the model): instantiation, parameter errors naming the variable, feedthrough, FMU states
//! that restore into a fresh instance and replay bit for bit, reset, interleaved instances,
//! divergence and warnings, the hub's Euler equation from the outputs, directional
//! derivatives against central differences.

use crate::capi;

use capi::{DISCARD, ERROR, Fmu, NAME, OK, WARNING};
use flexplate::HubMotion;
use flexplate::fmi2::FMI2_CO_SIMULATION;
use flexplate::fmi2::ffi::*;
use flexplate::slave::flexplate::IDENTITY as PLATE;
use flexplate::slave::flexspacecraft::IDENTITY as SPACECRAFT;

const GUID: &str = PLATE.guid;
const SPACECRAFT_GUID: &str = SPACECRAFT.guid;

/// A small, fast spacecraft: two 4x2 plates.
const SMALL: &[(&str, i32)] = &[("n_elements_length", 4), ("n_elements_width", 2)];

const OUTPUTS: &[&str] = &[
    "omega_1",
    "omega_2",
    "omega_3",
    "domega_2",
    "accel_1",
    "attitude_q0",
    "attitude_q3",
    "position_1",
    "velocity_2",
    "tip_u3_1",
    "tip_u3_2",
    "plates_force_1",
    "plates_moment_2",
    "angular_momentum_2",
    "linear_momentum_1",
    "kinetic_energy",
    "strain_energy",
    "total_energy",
];

fn spacecraft(reals: &[(&str, f64)], ints: &[(&str, i32)], bools: &[(&str, bool)]) -> Fmu {
    let f = Fmu::spacecraft(false);
    assert_eq!(f.init(reals, ints, bools), OK, "{:?}", f.messages());
    f
}

/// torque_2 = `torque` and torque_3 = 1, the wheels' momentum about a1 at 0.2 `torque` and
/// ramping about a3 at 0.5 N m.
fn drive(f: &Fmu, torque: f64) {
    assert_eq!(f.set_real("torque_2", torque), OK);
    assert_eq!(f.set_real("torque_3", 1.0), OK);
    assert_eq!(f.set_real("wheel_momentum_1", 0.2 * torque), OK);
    assert_eq!(f.set_input_derivatives(&[("wheel_momentum_3", 1, 0.5)]), OK);
}

/// Steps of 10 ms from `t0` under [`drive`]'s inputs; the outputs after each.
fn run(f: &Fmu, t0: f64, steps: usize, torque: f64) -> Vec<Vec<f64>> {
    drive(f, torque);
    (0..steps)
        .map(|k| {
            assert_eq!(f.step(t0 + 0.01 * k as f64, 0.01), OK, "{:?}", f.messages());
            f.get_reals(OUTPUTS)
        })
        .collect()
}

fn bits(v: &[Vec<f64>]) -> Vec<Vec<u64>> {
    v.iter()
        .map(|r| r.iter().map(|x| x.to_bits()).collect())
        .collect()
}

#[test]
fn the_guid_picks_the_model_and_a_wrong_one_names_both() {
    let (c, log) = Fmu::instantiate(NAME, FMI2_CO_SIMULATION, "{nope}", false);
    assert!(c.is_null());
    let msg = &log.lock().unwrap()[0].2;
    assert!(
        msg.contains("wrong GUID {nope}") && msg.contains(GUID) && msg.contains(SPACECRAFT_GUID),
        "{msg}"
    );
    assert!(
        msg.contains("(FlexPlate)") && msg.contains("(FlexSpacecraft)"),
        "{msg}"
    );
    // Each model answers to its own names: torque_3 is no FlexPlate variable.
    let f = Fmu::spacecraft(false);
    assert_eq!(f.set_real("torque_3", 1.0), OK);
    let p = Fmu::new(false);
    assert_eq!(p.set_real("omega_1", 1.0), OK);
}

#[test]
fn bad_parameters_are_refused_naming_the_variable_with_logging_off() {
    type Case<'a> = (&'a [(&'a str, f64)], &'a [(&'a str, i32)], &'a str);
    let cases: &[Case] = &[
        // J12 = 6 with J11 = J22 = 5: not positive definite.
        (&[("hub_inertia_12", 6.0)], &[], "hub_inertia_22"),
        (&[("hub_inertia_11", -1.0)], &[], "hub_inertia_11"),
        (&[("hub_mass", 0.0)], &[], "hub_mass"),
        (&[], &[("n_plates", 5)], "n_plates"),
        (&[], &[("n_plates", 0)], "n_plates"),
        (&[("thickness", -1.0)], &[], "thickness"),
    ];
    for (reals, ints, name) in cases {
        let f = Fmu::spacecraft(false);
        assert_eq!(f.init(reals, ints, &[]), ERROR, "{name}");
        let errors = f.with_status(ERROR);
        assert!(
            errors
                .iter()
                .any(|(_, m)| m.contains(name) && m.starts_with("fmi2ExitInitializationMode: ")),
            "{name}: {errors:?}"
        );
        f.assert_in_error_state();
        // fmi2Reset leaves the error state; the defaults initialize.
        assert_eq!(f.reset(), OK);
        assert_eq!(f.init(&[], SMALL, &[]), OK, "{:?}", f.messages());
    }
}

#[test]
fn the_feedthrough_outputs_jump_with_the_torque_and_the_rates_do_not() {
    let f = spacecraft(&[], SMALL, &[]);
    let before = f.get_reals(&["omega_3", "domega_3", "attitude_q0", "tip_u3_1"]);
    assert_eq!(before, [0.0, 0.0, 1.0, 0.0]);
    assert_eq!(f.set_real("torque_3", 2.0), OK);
    let after = f.get_reals(&[
        "omega_3",
        "domega_3",
        "attitude_q0",
        "tip_u3_1",
        "plates_moment_3",
    ]);
    assert_eq!(&after[..1], &before[..1]);
    assert!(after[1] > 0.0, "{after:?}");
    assert_eq!(after[2..4], before[2..]);
    assert!(after[4] != 0.0, "{after:?}");
    // Driven about a3, the rate grows and the total angular momentum is the torque's impulse.
    for k in 0..10 {
        assert_eq!(f.step(0.01 * k as f64, 0.01), OK);
    }
    let [w3, h3] = f.get_reals(&["omega_3", "angular_momentum_3"])[..] else {
        unreachable!()
    };
    assert!(w3 > 0.0);
    assert!((h3 - 2.0 * 0.1).abs() < 1e-9 * 0.2, "{h3}");
}

#[test]
fn a_state_holding_the_plates_tangents_replays_bit_for_bit_in_a_fresh_instance() {
    // fe_modes plates at 1 ms steps under a torque of 5 N m s² times the paper's spin-up
    // acceleration, set every step: the run of tests/spacecraft/one_correction.rs, where by
    // 0.7 s steps are accepted with the plates moved by their kept tangents. Those travel in
    // the serialized state with the rest.
    let h = 0.001;
    let f = spacecraft(&[("max_internal_step", h)], &[("discretization", 3)], &[]);
    let run = |f: &Fmu, from: usize, steps: usize| -> Vec<Vec<f64>> {
        (from..from + steps)
            .map(|k| {
                let t = k as f64 * h;
                let torque = 5.0 * HubMotion::paper_spin_up(t, 5.0, 20.0).domega[1];
                assert_eq!(f.set_real("torque_2", torque), OK);
                assert_eq!(f.step(t, h), OK, "{:?}", f.messages());
                f.get_reals(OUTPUTS)
            })
            .collect()
    };
    run(&f, 0, 700);
    let bytes = f.serialize(f.get_state());
    let first = run(&f, 700, 300);
    let b = Fmu::spacecraft(false);
    b.set_serialized_state(&bytes);
    assert_eq!(bits(&run(&b, 700, 300)), bits(&first));
}

#[test]
fn fmu_states_restore_into_a_fresh_instance_and_replay_bit_for_bit() {
    let reals = [("omega_start_3", 0.5), ("hub_inertia_13", 0.2)];
    let a = spacecraft(&reals, SMALL, &[]);
    run(&a, 0.0, 5, 3.0);
    let s = a.get_state();
    let bytes = a.serialize(s);
    let first = run(&a, 0.05, 8, -2.0);
    // The same instance, from the state.
    assert_eq!(a.set_state(s), OK);
    assert_eq!(bits(&run(&a, 0.05, 8, -2.0)), bits(&first));
    // A fresh instance with default parameters, from the serialized state.
    let b = Fmu::spacecraft(false);
    b.set_serialized_state(&bytes);
    assert_eq!(bits(&run(&b, 0.05, 8, -2.0)), bits(&first));
    // FlexPlate refuses it (another model's magic).
    let p = Fmu::new(false);
    let (status, _) = p.deserialize(&bytes);
    assert_eq!(status, ERROR);
    assert!(
        p.last_message()
            .contains("not a serialized FlexPlate FMU state"),
        "{}",
        p.last_message()
    );
    // And the spacecraft refuses FlexPlate's.
    let ps = p.get_state();
    let plate_bytes = p.serialize(ps);
    let (status, _) = b.deserialize(&plate_bytes);
    assert_eq!(status, ERROR);
    assert!(
        b.last_message()
            .contains("not a serialized FlexSpacecraft FMU state"),
        "{}",
        b.last_message()
    );
}

#[test]
fn a_state_with_a_bad_plate_and_a_valid_checksum_is_refused_and_the_instance_stays_usable() {
    let reals = [("omega_start_3", 0.5)];
    let a = spacecraft(&reals, SMALL, &[]);
    run(&a, 0.0, 5, 3.0);
    let good = a.get_state();
    let bytes = a.serialize(good);
    let expected = bits(&run(&a, 0.05, 4, -2.0));
    // The instance that saved it (the same parameters) and a fresh one (which rebuilds).
    let b = Fmu::spacecraft(false);
    for (what, bad) in capi::bad_spacecraft_states(&bytes) {
        for f in [&a, &b] {
            let (status, s) = f.deserialize(&bad);
            let status = if status == OK { f.set_state(s) } else { status };
            assert_eq!(status, ERROR, "{what}: {:?}", f.messages());
            let msg = f.last_message();
            assert!(
                (msg.starts_with("fmi2SetFMUstate: ")
                    || msg.starts_with("fmi2DeSerializeFMUstate: "))
                    && msg.contains("unusable FMU state"),
                "{what}: {msg}"
            );
            // Usable: the good state restores and replays bit for bit.
            assert_eq!(
                f.set_state(f.deserialize(&bytes).1),
                OK,
                "{what}: {:?}",
                f.messages()
            );
            assert_eq!(bits(&run(f, 0.05, 4, -2.0)), expected, "{what}");
        }
    }
}

#[test]
fn reset_replays_a_fresh_instance() {
    let f = spacecraft(&[], SMALL, &[]);
    let first = run(&f, 0.0, 6, 4.0);
    assert_eq!(f.reset(), OK);
    assert_eq!(f.init(&[], SMALL, &[]), OK);
    assert_eq!(bits(&run(&f, 0.0, 6, 4.0)), bits(&first));
}

#[test]
fn interleaved_instances_of_both_models_do_not_interfere() {
    let alone = run(&spacecraft(&[], SMALL, &[]), 0.0, 5, 2.0);
    let a = spacecraft(&[], SMALL, &[]);
    let b = spacecraft(&[("hub_mass", 10.0)], SMALL, &[]);
    let p = Fmu::initialized(&[("omega_2", 1.0)], &[], &[]);
    for (k, want) in alone.iter().enumerate() {
        let t = 0.01 * k as f64;
        assert_eq!(b.set_real("torque_2", 7.0), OK);
        assert_eq!(b.step(t, 0.01), OK);
        assert_eq!(p.step(t, 0.01), OK);
        drive(&a, 2.0);
        assert_eq!(a.step(t, 0.01), OK);
        let got = a.get_reals(OUTPUTS);
        assert_eq!(
            got.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            want.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
        );
    }
}

#[test]
fn divergence_is_an_error_that_keeps_the_data() {
    // The traditional model on a small hub under a constant torque about the clamped edges'
    // axis: the hub stalls near the first frequency (12.57 rad/s) and the tips grow past the
    // plate length. On the way the hub's Newton iteration fails at 10 ms steps (fmi2Discard);
    // the master retries from the step's start with half the step, as masters do.
    let f = Fmu::spacecraft(false);
    let reals = [
        ("hub_inertia_11", 1.0),
        ("hub_inertia_22", 1.0),
        ("hub_inertia_33", 1.0),
    ];
    assert_eq!(f.init(&reals, SMALL, &[("dynamic_stiffening", false)]), OK);
    assert_eq!(f.set_real("torque_2", DIVERGENCE_TORQUE), OK);
    let (mut t, mut h) = (0.0, 0.01);
    let mut last = f.get_reals(OUTPUTS);
    let status = loop {
        let start = f.get_state();
        let status = f.step(t, h);
        if status == DISCARD {
            assert_eq!(f.set_state(start), OK);
            h /= 2.0;
            assert!(h > 1e-6, "discarded down to h = {h} at t = {t}");
            continue;
        }
        assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut { start }) }, OK);
        if status != OK && status != WARNING {
            break status;
        }
        last = f.get_reals(OUTPUTS);
        t += h;
        assert!(t < 3.0, "no divergence within 3 s: {last:?}");
    };
    assert_eq!(status, ERROR, "t = {t}: {:?}", f.messages());
    let msg = f.last_message();
    assert!(
        msg.starts_with("fmi2DoStep: ") && msg.contains("exceeds the plate length"),
        "{msg}"
    );
    assert!(
        msg.contains("is kept (fmi2GetFMUstate retrieves it)"),
        "{msg}"
    );
    // The hub stalls: measured 14.08 rad/s at the refusal at 0.68 s, past the first
    // frequency (12.57 rad/s: below it the traditional plate is stable) but far below the
    // rigid system's line (100 N m / 3.5 kg m² · t = 19.4 rad/s there).
    println!("refused at t = {t:.4} s, omega_2 = {:.4} rad/s", last[1]);
    let rigid = DIVERGENCE_TORQUE / (1.0 + 2.0 * 7.5 * 0.5 / 3.0) * t;
    assert!(
        last[1] > 12.57 && last[1] < 0.8 * rigid,
        "the hub stalls: omega_2 = {}, rigid {rigid}",
        last[1]
    );
    // Near the measurement: 1 % and 3 % (two steps). A 20 % stiffer plate moves it by +2.4 %,
    // the deflection's inertia left out of the hub's (tr Π I − Π) by −2.2 % and −9 % in time.
    assert!(
        (last[1] / 14.08 - 1.0).abs() < 0.01 && (t / 0.68 - 1.0).abs() < 0.03,
        "measured 14.08 rad/s at 0.68 s: {} at {t}",
        last[1]
    );
    // The data of the last good step are kept, readable in the error state.
    assert_eq!(bits(&[f.get_reals(OUTPUTS)]), bits(&[last.clone()]));
    f.assert_in_error_state();
    let s = f.get_state();
    let g = Fmu::spacecraft(false);
    g.set_serialized_state(&f.serialize(s));
    assert_eq!(bits(&[g.get_reals(OUTPUTS)]), bits(&[last]));
    // The validity warning came first, logged with logging off.
    let warnings = f.with_status(WARNING);
    assert!(
        warnings
            .iter()
            .any(|(c, m)| c == "logStatusWarning" && m.contains("% of the length")),
        "{warnings:?}"
    );
}

/// torque_2 [N m] that makes the traditional model on a 1 kg m2 hub diverge within a second
/// (t = 0.68 s; 20 N m takes 3.3 s).
const DIVERGENCE_TORQUE: f64 = 100.0;

/// A tumbling hub with a non-diagonal inertia, pitched plates off O, a hub radius and tip
/// bodies: a state where no term of the hub's equations vanishes.
const TUMBLING_INERTIA: [[f64; 3]; 3] = [[5.0, -0.3, 0.2], [-0.3, 4.0, 0.1], [0.2, 0.1, 6.0]];
const TUMBLING_MASS: f64 = 40.0;

fn tumbling() -> Fmu {
    let j = TUMBLING_INERTIA;
    let reals = [
        ("hub_inertia_11", j[0][0]),
        ("hub_inertia_22", j[1][1]),
        ("hub_inertia_33", j[2][2]),
        ("hub_inertia_12", j[0][1]),
        ("hub_inertia_13", j[0][2]),
        ("hub_inertia_23", j[1][2]),
        ("hub_mass", TUMBLING_MASS),
        ("omega_start_1", 0.3),
        ("omega_start_2", -0.5),
        ("omega_start_3", 1.2),
        ("hub_radius", 0.2),
        ("mount_position_1", 0.4),
        ("mount_pitch", 0.2),
        // A tip body off the centreline with all three rotary inertias.
        ("tip_mass", 0.05),
        ("tip_inertia_1", 2e-4),
        ("tip_inertia_2", 3e-4),
        ("tip_inertia_3", 4e-4),
        ("tip_y", 0.1),
    ];
    spacecraft(&reals, SMALL, &[])
}

/// The nine inputs, the outputs (in table order).
fn spacecraft_inputs_and_outputs() -> (Vec<&'static str>, Vec<&'static str>) {
    use flexplate::variables::Causality;
    let names = |c: Causality| {
        flexplate::variables::flexspacecraft::VARIABLES
            .iter()
            .filter(|v| v.causality == c)
            .map(|v| v.name)
            .collect::<Vec<_>>()
    };
    (names(Causality::Input), names(Causality::Output))
}

/// The inputs' values at "time" `s`: all nine non-zero and changing.
fn varied_inputs(s: f64) -> [f64; 9] {
    [
        0.5 * s.cos(),
        -1.0 + s,
        2.0 * s.sin(),
        3.0 - s,
        1.0,
        -2.0 * s.cos(),
        0.4 + 0.3 * s,
        -0.8 * s.cos(),
        1.5 * s.sin() - 0.2,
    ]
}

#[test]
fn directional_derivatives_are_central_differences_of_the_fmu() {
    // At a state after 0.2 s of all nine inputs changing (tumbling, deflected, moving) and
    // at an operating point with all nine non-zero: fmi2GetDirectionalDerivative of every
    // output along every input against central differences of fmi2SetReal/fmi2GetReal from
    // the same FMU state. At a state the outputs are affine in the inputs (the hub's and the
    // plates' accelerations solve a linear system), so the differences have no truncation
    // error; a large step (0.1 of the input) keeps their round-off low. The derivative's exact
    // jump Jacobian is kept in the state, so every probe's jump ends after one Newton
    // correction at round-off (with a Jacobian kept from an earlier state it would stop at
    // its tolerance, 1e-7 of the jump). Measured 6.4e-13 of each output's largest
    // derivative; the acceptance 1e-8, the bound 1e-10.
    let f = tumbling();
    let (inputs, outputs) = spacecraft_inputs_and_outputs();
    assert_eq!(inputs.len(), 9);
    for k in 0..20 {
        for (name, u) in inputs.iter().zip(varied_inputs(k as f64 * 0.2)) {
            assert_eq!(f.set_real(name, u), OK);
        }
        assert_eq!(f.step(k as f64 * 0.01, 0.01), OK, "{:?}", f.messages());
    }
    let u0 = varied_inputs(7.3);
    for (name, u) in inputs.iter().zip(u0) {
        assert_eq!(f.set_real(name, u), OK);
    }
    let out_vrs: Vec<u32> = outputs.iter().map(|n| f.vr(n)).collect();
    let derivative = |knowns: &[&str], seed: &[f64]| -> Vec<f64> {
        let k: Vec<u32> = knowns.iter().map(|n| f.vr(n)).collect();
        let mut d = vec![f64::NAN; out_vrs.len()];
        let status = unsafe {
            fmi2GetDirectionalDerivative(
                f.c,
                out_vrs.as_ptr(),
                out_vrs.len(),
                k.as_ptr(),
                k.len(),
                seed.as_ptr(),
                d.as_mut_ptr(),
            )
        };
        assert_eq!(status, OK, "{:?}", f.messages());
        d
    };
    let exact: Vec<Vec<f64>> = inputs.iter().map(|i| derivative(&[i], &[1.0])).collect();
    let state = f.get_state();
    let mut worst = 0.0f64;
    let table = &flexplate::variables::flexspacecraft::MODEL;
    for (k, name) in inputs.iter().enumerate() {
        let step = 0.1 * u0[k].abs().max(1.0);
        let mut ys = Vec::new();
        for sign in [1.0, -1.0] {
            assert_eq!(f.set_state(state), OK);
            assert_eq!(f.set_real(name, u0[k] + sign * step), OK);
            ys.push(f.get_reals(&outputs));
        }
        let input = &table.variables[f.vr(name) as usize];
        for (o, out) in outputs.iter().enumerate() {
            let fd = (ys[0][o] - ys[1][o]) / (2.0 * step);
            let declared = table.dependence_of(out).unwrap().on_input(input);
            if !declared {
                // The ModelStructure says it does not depend on this input: exactly zero.
                assert_eq!((exact[k][o], fd), (0.0, 0.0), "d{out}/d{name}");
                continue;
            }
            // Plates beyond n_plates (2 here) are defined as 0 whatever the inputs.
            let absent = ["_3", "_4"]
                .iter()
                .any(|k| out.starts_with("plate_") && out[..out.len() - 2].ends_with(k))
                || (out.starts_with("root_st") && (out.ends_with("_3") || out.ends_with("_4")));
            if absent {
                assert_eq!((exact[k][o], fd), (0.0, 0.0), "d{out}/d{name}");
                continue;
            }
            // Relative to the largest derivative of the output's group over the inputs.
            let row_scale = exact
                .iter()
                .map(|column| column[o].abs())
                .fold(0.0f64, f64::max);
            assert!(fd != 0.0, "d{out}/d{name} is declared but zero");
            let e = (exact[k][o] - fd).abs() / row_scale;
            worst = worst.max(e);
            assert!(
                e < 1e-10,
                "d{out}/d{name}: {} against {fd} ({e:.1e})",
                exact[k][o]
            );
        }
    }
    assert_eq!(f.set_state(state), OK);
    println!("directional derivatives against central differences: {worst:.1e}");
    // A known listed twice adds its seeds, and several knowns combine linearly.
    let knowns = ["torque_2", "wheel_momentum_3", "force_1", "torque_2"];
    let seed = [0.7, -1.3, 2.0, 0.3];
    let combined = derivative(&knowns, &seed);
    for (o, out) in outputs.iter().enumerate() {
        let column = |n: &str| exact[inputs.iter().position(|i| *i == n).unwrap()][o];
        let want = column("torque_2") + 2.0 * column("force_1") - 1.3 * column("wheel_momentum_3");
        assert!(
            (combined[o] - want).abs() <= 1e-12 * want.abs().max(1e-300) + 1e-15,
            "{out}: {} {want}",
            combined[o]
        );
    }
}

/// The hub's own equations with the outputs: J_h·domega + ω × (J_h ω + h_w) − torque −
/// plates_moment and m_h·accel − force − plates_force, each relative to its largest term, at
/// the inputs `u` (torque, force, wheel momentum).
fn hub_residuals(f: &Fmu, u: &[f64; 9]) -> [f64; 2] {
    let (j, mass) = (&TUMBLING_INERTIA, TUMBLING_MASS);
    let names: Vec<String> = ["omega", "domega", "accel", "plates_moment", "plates_force"]
        .iter()
        .flat_map(|g| (1..=3).map(move |i| format!("{g}_{i}")))
        .collect();
    let names: Vec<&str> = names.iter().map(String::as_str).collect();
    let v = f.get_reals(&names);
    let three = |x: &[f64], k: usize| -> [f64; 3] { [x[k], x[k + 1], x[k + 2]] };
    let (w, dw, a0, moment, pforce) = (
        three(&v, 0),
        three(&v, 3),
        three(&v, 6),
        three(&v, 9),
        three(&v, 12),
    );
    let (torque, force, wheels) = (three(u, 0), three(u, 3), three(u, 6));
    let jv = |x: &[f64; 3]| -> [f64; 3] {
        std::array::from_fn(|i| (0..3).map(|k| j[i][k] * x[k]).sum())
    };
    let cross = |a: &[f64; 3], b: &[f64; 3]| -> [f64; 3] {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let gyro = cross(&w, &jv(&w));
    let wheel_gyro = cross(&w, &wheels);
    let jdw = jv(&dw);
    let largest = |terms: &[[f64; 3]]| terms.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
    let rot = (0..3).fold(0.0f64, |m, i| {
        m.max((jdw[i] + gyro[i] + wheel_gyro[i] - torque[i] - moment[i]).abs())
    }) / largest(&[jdw, gyro, wheel_gyro, torque, moment]);
    let lin = (0..3).fold(0.0f64, |m, i| {
        m.max((mass * a0[i] - force[i] - pforce[i]).abs())
    }) / largest(&[a0.map(|x| mass * x), force, pforce]);
    [rot, lin]
}

#[test]
fn the_hub_s_euler_equation_closes_with_the_reported_plate_loads() {
    // The hub is a rigid body carrying the wheels' momentum under the external loads and the
    // plates' loads, so J_h·domega + ω × (J_h ω + h_w) = torque + plates_moment and
    // m_h·accel = force + plates_force, from the outputs alone: at the start, right after
    // inputs jump (feedthrough: the hub accelerations and the plates' loads jump together)
    // and after steps of a tumbling, accelerating hub with a non-diagonal inertia, pitched
    // plates off O and a hub radius, its wheels' momentum changing.
    let f = tumbling();
    let (inputs, _) = spacecraft_inputs_and_outputs();
    // The largest residuals at the start, at the inputs' jumps and at the steps' ends.
    let mut worst = [[0.0f64; 2]; 3];
    let mut record = |at: usize, r: [f64; 2]| {
        worst[at] = [worst[at][0].max(r[0]), worst[at][1].max(r[1])];
    };
    record(0, hub_residuals(&f, &[0.0; 9]));
    let mut t = 0.0;
    for k in 0..30 {
        let u = varied_inputs(k as f64 * 0.2);
        for (name, value) in inputs.iter().zip(u) {
            assert_eq!(f.set_real(name, value), OK);
        }
        record(1, hub_residuals(&f, &u));
        assert_eq!(f.step(t, 0.01), OK, "{:?}", f.messages());
        t += 0.01;
        record(2, hub_residuals(&f, &u));
    }
    println!(
        "hub equations (rotation, translation), of their largest terms: start {:.1e} {:.1e}, \
         jumps {:.1e} {:.1e}, steps {:.1e} {:.1e}",
        worst[0][0], worst[0][1], worst[1][0], worst[1][1], worst[2][0], worst[2][1]
    );
    // Measured: 2.5e-15 and 9.0e-15 at the start (round-off; the start's accelerations are
    // solved with the exact jump Jacobian), 1.6e-9 and 4.7e-9 at the jumps, 4.6e-8 and
    // 1.7e-8 at the steps' ends (Newton's tolerance, 1e-7 of the accelerations' change over
    // the step). Bounds 3-10x.
    let bounds = [1e-10, 1e-7, 3e-7];
    for (w, bound) in worst.iter().zip(bounds) {
        assert!(w[0] < bound && w[1] < bound, "{worst:?}");
    }
}
