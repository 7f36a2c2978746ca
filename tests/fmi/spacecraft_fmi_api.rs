//! FlexSpacecraft through the FMI 2.0 C API (the same library as FlexPlate; the GUID picks
//! the model): instantiation, parameter errors naming the variable, feedthrough, FMU states
//! that restore into a fresh instance and replay bit for bit, reset, interleaved instances,
//! divergence and warnings.

use crate::capi;

use capi::{DISCARD, ERROR, Fmu, NAME, OK, WARNING};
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

/// Steps of 10 ms from `t0` under torque_2 = `torque` and torque_3 = 1; the outputs after each.
fn run(f: &Fmu, t0: f64, steps: usize, torque: f64) -> Vec<Vec<f64>> {
    assert_eq!(f.set_real("torque_2", torque), OK);
    assert_eq!(f.set_real("torque_3", 1.0), OK);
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
        assert_eq!(a.set_real("torque_2", 2.0), OK);
        assert_eq!(a.set_real("torque_3", 1.0), OK);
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

#[test]
fn no_directional_derivatives_and_no_model_exchange() {
    let f = spacecraft(&[], SMALL, &[]);
    let (u, k) = (f.vr("domega_3"), f.vr("torque_3"));
    let mut d = [0.0];
    let status = unsafe { fmi2GetDirectionalDerivative(f.c, &u, 1, &k, 1, &1.0, d.as_mut_ptr()) };
    assert_eq!(status, ERROR);
    assert!(
        f.last_message()
            .contains("FlexSpacecraft does not provide directional derivatives"),
        "{}",
        f.last_message()
    );
}

/// The hub's own equations with the outputs: J_h·domega + ω × (J_h ω) − torque −
/// plates_moment and m_h·accel − force − plates_force, each relative to its largest term.
fn hub_residuals(
    f: &Fmu,
    j: &[[f64; 3]; 3],
    mass: f64,
    torque: &[f64; 3],
    force: &[f64; 3],
) -> [f64; 2] {
    let names: Vec<String> = ["omega", "domega", "accel", "plates_moment", "plates_force"]
        .iter()
        .flat_map(|g| (1..=3).map(move |i| format!("{g}_{i}")))
        .collect();
    let names: Vec<&str> = names.iter().map(String::as_str).collect();
    let v = f.get_reals(&names);
    let three = |k: usize| -> [f64; 3] { [v[k], v[k + 1], v[k + 2]] };
    let (w, dw, a0, moment, pforce) = (three(0), three(3), three(6), three(9), three(12));
    let jv = |x: &[f64; 3]| -> [f64; 3] {
        std::array::from_fn(|i| (0..3).map(|k| j[i][k] * x[k]).sum())
    };
    let jw = jv(&w);
    let gyro = [
        w[1] * jw[2] - w[2] * jw[1],
        w[2] * jw[0] - w[0] * jw[2],
        w[0] * jw[1] - w[1] * jw[0],
    ];
    let jdw = jv(&dw);
    let largest = |terms: &[[f64; 3]]| terms.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
    let rot = (0..3).fold(0.0f64, |m, i| {
        m.max((jdw[i] + gyro[i] - torque[i] - moment[i]).abs())
    }) / largest(&[jdw, gyro, *torque, moment]);
    let lin = (0..3).fold(0.0f64, |m, i| {
        m.max((mass * a0[i] - force[i] - pforce[i]).abs())
    }) / largest(&[a0.map(|x| mass * x), *force, pforce]);
    [rot, lin]
}

#[test]
fn the_hub_s_euler_equation_closes_with_the_reported_plate_loads() {
    // SPEC §6: the hub is a rigid body under the external loads and the plates' loads, so
    // J_h·domega + ω × (J_h ω) = torque + plates_moment and m_h·accel = force + plates_force,
    // from the outputs alone: at the start, right after inputs jump (feedthrough: the hub
    // accelerations and the plates' loads jump together) and after steps of a tumbling,
    // accelerating hub with a non-diagonal inertia, pitched plates off O and a hub radius.
    let j = [[5.0, -0.3, 0.2], [-0.3, 4.0, 0.1], [0.2, 0.1, 6.0]];
    let mass = 40.0;
    let reals = [
        ("hub_inertia_11", j[0][0]),
        ("hub_inertia_22", j[1][1]),
        ("hub_inertia_33", j[2][2]),
        ("hub_inertia_12", j[0][1]),
        ("hub_inertia_13", j[0][2]),
        ("hub_inertia_23", j[1][2]),
        ("hub_mass", mass),
        ("omega_start_1", 0.3),
        ("omega_start_2", -0.5),
        ("omega_start_3", 1.2),
        ("hub_radius", 0.2),
        ("mount_position_1", 0.4),
        ("mount_pitch", 0.2),
    ];
    let f = spacecraft(&reals, SMALL, &[]);
    // The largest residuals at the start, at the inputs' jumps and at the steps' ends.
    let mut worst = [[0.0f64; 2]; 3];
    let mut record = |at: usize, r: [f64; 2]| {
        worst[at] = [worst[at][0].max(r[0]), worst[at][1].max(r[1])];
    };
    record(0, hub_residuals(&f, &j, mass, &[0.0; 3], &[0.0; 3]));
    let mut t = 0.0;
    for k in 0..30 {
        let s = k as f64 * 0.2;
        let torque = [0.5 * s.cos(), -1.0 + s, 2.0 * s.sin()];
        let force = [3.0 - s, 1.0, -2.0 * s.cos()];
        for (i, name) in ["torque_1", "torque_2", "torque_3"].iter().enumerate() {
            assert_eq!(f.set_real(name, torque[i]), OK);
        }
        for (i, name) in ["force_1", "force_2", "force_3"].iter().enumerate() {
            assert_eq!(f.set_real(name, force[i]), OK);
        }
        record(1, hub_residuals(&f, &j, mass, &torque, &force));
        assert_eq!(f.step(t, 0.01), OK, "{:?}", f.messages());
        t += 0.01;
        record(2, hub_residuals(&f, &j, mass, &torque, &force));
    }
    println!(
        "hub equations (rotation, translation), of their largest terms: start {:.1e} {:.1e}, \
         jumps {:.1e} {:.1e}, steps {:.1e} {:.1e}",
        worst[0][0], worst[0][1], worst[1][0], worst[1][1], worst[2][0], worst[2][1]
    );
    // Measured: 3.5e-14 and 4.1e-12 at the start (round-off; the start's accelerations are
    // solved exactly), 4.3e-9 and 1.9e-8 at the jumps, 8.2e-8 and 5.0e-8 at the steps' ends
    // (Newton's tolerance, 1e-7 of the accelerations' change over the step). Bounds 3-10x.
    let bounds = [1e-10, 1e-7, 3e-7];
    for (w, bound) in worst.iter().zip(bounds) {
        assert!(w[0] < bound && w[1] < bound, "{worst:?}");
    }
}
