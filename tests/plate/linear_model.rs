//! The linear models of `flexplate::plate::linear_model` against independent computations:
//! - the parts rebuild the plate's own operators and outputs at a random input and state
//!   (System::assemble_into, System::load_into, Plate::outputs_of): the polynomial structure
//!   the LPV form claims;
//! - the eigenvalues of A (built from the parts) against `modal::modes_at` (assembled at the
//!   spin), present and traditional, about a2 and a3;
//! - D against the plate's exact directional derivatives (`Plate::output_jacobian`) at the
//!   steady state;
//! - the response to a small smooth hub-acceleration pulse at steady spin against the plate's
//!   own nonlinear time response (generalized-α, the FMU's code), within 1 %.

#![allow(clippy::needless_range_loop)] // matrix entries by (row, column)

use flexplate::plate::integrator::{FactorMemo, State};
use flexplate::plate::linear_model::{LinearModel, OUTPUTS, Parts};
use flexplate::plate::system::Combination;
use flexplate::{HubMotion, Params, Plate, Snapshot, plate::modal};
use nalgebra::DMatrix;

fn mounted() -> Params {
    Params {
        mount_position_1: 0.2,
        mount_position_2: -0.1,
        mount_position_3: 0.05,
        mount_yaw: 0.3,
        mount_pitch: -0.4,
        mount_roll: 0.7,
        rayleigh_alpha: 0.1,
        rayleigh_beta: 1e-4,
        n_elements_length: 4,
        n_elements_width: 2,
        // A tip body off the centreline, inside an element: its rotary terms are hub-motion
        // polynomials of the same form as the plate's.
        tip_mass: 0.3,
        tip_inertia_1: 0.002,
        tip_inertia_2: 0.004,
        tip_inertia_3: 0.005,
        tip_x: 0.9,
        tip_y: 0.1,
        ..Default::default()
    }
}

fn max_abs(m: &DMatrix<f64>) -> f64 {
    m.iter().fold(0.0f64, |a, v| a.max(v.abs()))
}

fn relative(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
    max_abs(&(a - b)) / max_abs(b).max(f64::MIN_POSITIVE)
}

fn pseudo_random(n: usize, seed: usize, scale: f64) -> Vec<f64> {
    (0..n)
        .map(|i| scale * ((((i + 3) * (seed + 7) * 7919) % 1000) as f64 / 500.0 - 1.0))
        .collect()
}

#[test]
fn the_parts_rebuild_the_operators_and_outputs_at_any_input_and_state() {
    for dynamic_stiffening in [true, false] {
        let p = Params {
            dynamic_stiffening,
            ..mounted()
        };
        let plate = Plate::try_new(&p).unwrap();
        let parts = Parts::of(&plate);
        let sys = plate.system();
        let n = sys.n();
        let u = HubMotion::from_array(&[0.8, -1.5, 2.1, 0.6, -0.9, 1.3, 0.4, -2.0, 1.1]);
        let u_b = plate.mount().to_plate(&u);
        let dense = |op| {
            let mut values = vec![0.0; sys.pattern().nnz()];
            sys.assemble_into(&u_b, op, &mut values);
            sys.pattern().to_dense(&values)
        };
        let mut f = vec![0.0; n];
        sys.load_into(&u_b, &mut f);
        let f = DMatrix::from_column_slice(n, 1, &f);
        let checks = [
            (
                "c",
                relative(&parts.damping.at(&u), &dense(Combination::DAMPING)),
            ),
            (
                "k",
                relative(&parts.stiffness.at(&u), &dense(Combination::STIFFNESS)),
            ),
            ("m", relative(&parts.mass, &dense(Combination::MASS))),
            ("f", relative(&parts.load.at(&u), &f)),
        ];
        // y at a random state through the plate's own outputs.
        let (q, v, a) = (
            pseudo_random(n, 1, 1e-3),
            pseudo_random(n, 2, 1e-2),
            pseudo_random(n, 3, 1e-1),
        );
        let st = State {
            t: 0.0,
            d: q.clone(),
            v: v.clone(),
            a: a.clone(),
            a_alpha: a.clone(),
            hub: u_b,
            d_prev: q.clone(),
            h_prev: 0.0,
        };
        let o = plate.outputs_of(&st);
        let want = DMatrix::from_column_slice(
            12,
            1,
            &[
                o.tip_u3,
                o.tip_u3_corner_pos,
                o.tip_u3_corner_neg,
                o.root.force[0],
                o.root.force[1],
                o.root.force[2],
                o.root.moment[0],
                o.root.moment[1],
                o.root.moment[2],
                o.tip_position[0],
                o.tip_position[1],
                o.tip_position[2],
            ],
        );
        let col = |x: &[f64]| DMatrix::from_column_slice(n, 1, x);
        let got = parts.output.at(&u)
            + parts.output_q.at(&u) * col(&q)
            + parts.output_v.at(&u) * col(&v)
            + &parts.output_a * col(&a);
        let mut worst = 0.0f64;
        for r in 0..12 {
            let e = (got[r] - want[r]).abs() / want[r].abs().max(1e-12);
            assert!(e < 1e-10, "{}: {} vs {}", OUTPUTS[r], got[r], want[r]);
            worst = worst.max(e);
        }
        for (name, e) in checks {
            assert!(
                e < 1e-12,
                "stiffening {dynamic_stiffening}: {name} off by {e:e}"
            );
        }
        println!(
            "stiffening {dynamic_stiffening}: parts rebuild c, k, m, f to {:.1e}, y to {worst:.1e}",
            checks.iter().fold(0.0f64, |m, c| m.max(c.1))
        );
    }
}

/// Frequencies (Im s > 0, ascending) and divergence rates (real s > 0, as −s) of A, like
/// `modal::modes_at` reports them.
fn frequencies_of(a: &DMatrix<f64>, count: usize) -> Vec<f64> {
    let m = faer::Mat::<f64>::from_fn(a.nrows(), a.ncols(), |i, j| a[(i, j)]);
    let eig = m.eigenvalues().unwrap();
    let scale = eig
        .iter()
        .fold(0.0f64, |s, z| s.max(z.re.abs().max(z.im.abs())));
    let tol = 1e-9 * scale.max(1.0);
    let mut out: Vec<f64> = eig
        .iter()
        .filter_map(|z| {
            if z.im > tol {
                Some(z.im)
            } else if z.im.abs() <= tol && z.re > 0.0 {
                Some(-z.re)
            } else {
                None
            }
        })
        .collect();
    out.sort_by(f64::total_cmp);
    out.truncate(count);
    out
}

/// Both sides go through faer's dense non-symmetric eigensolver, whose floor on these
/// matrices (membrane modes near 1e4 rad/s beside bending modes near 10 rad/s, coupled by the
/// gyroscopic terms) is 1e-7 at rest and about 1e-6 at 20 rad/s.
#[test]
fn eigenvalues_of_a_are_the_modal_analysis_present_and_traditional_about_a2_and_a3() {
    let mut worst = 0.0f64;
    for dynamic_stiffening in [true, false] {
        let p = Params {
            dynamic_stiffening,
            ..Default::default()
        };
        let plate = Plate::try_new(&p).unwrap();
        let parts = Parts::of(&plate);
        for axis in [1, 2] {
            // Traditional about a2 diverges past 12.57 rad/s: 20 rad/s gives a growth rate.
            for omega in [0.0, 5.0, 10.0, 20.0] {
                let spin = HubMotion::spin(axis, omega);
                let lm = parts.linearize(spin.omega, [0.0; 3]).unwrap();
                let got = frequencies_of(&lm.a, 4);
                let want = modal::frequencies_at(plate.system(), &spin, true, 4).unwrap();
                for (g, w) in got.iter().zip(&want) {
                    let e = (g - w).abs() / w.abs();
                    assert!(
                        e < 5e-6,
                        "stiffening {dynamic_stiffening}, a{}, {omega} rad/s: {got:?} vs {want:?}",
                        axis + 1
                    );
                    worst = worst.max(e);
                }
                if !dynamic_stiffening && axis == 1 && omega == 20.0 {
                    assert!(want[0] < 0.0, "divergent: {want:?}");
                }
            }
        }
    }
    println!("eigenvalues of A vs modal.rs: {worst:.1e} relative (4 lowest, 16 cases)");
}

/// The plate put at the steady state (q_s, 0) of `lm` under its input.
fn at_steady_state(plate: &mut Plate, lm: &LinearModel) {
    let n = plate.system().n();
    let hub_b = plate.mount().to_plate(&lm.input);
    let snap = Snapshot {
        params: plate.params().clone(),
        state: State {
            t: 0.0,
            d: lm.q_steady.column(0).iter().copied().collect(),
            v: vec![0.0; n],
            a: vec![0.0; n],
            a_alpha: vec![0.0; n],
            hub: hub_b,
            d_prev: lm.q_steady.column(0).iter().copied().collect(),
            h_prev: 0.0,
        },
        hub: lm.input,
        rates: HubMotion::default(),
        factor: FactorMemo::default(),
        warned_deflection: false,
    };
    plate.restore(&snap).unwrap();
}

#[test]
fn d_is_the_directional_derivative_at_the_steady_state() {
    for dynamic_stiffening in [true, false] {
        let p = Params {
            dynamic_stiffening,
            ..mounted()
        };
        let mut plate = Plate::try_new(&p).unwrap();
        let parts = Parts::of(&plate);
        let lm = parts
            .linearize([0.7, 4.0, -1.2], [0.3, -0.5, 9.81])
            .unwrap();
        at_steady_state(&mut plate, &lm);
        let jac = plate.output_jacobian().unwrap();
        let mut worst = 0.0f64;
        for (r, name) in OUTPUTS.iter().enumerate() {
            let row: Vec<f64> = jac
                .iter()
                .map(|o| match *name {
                    "tip_u3" => o.tip_u3,
                    "tip_u3_corner_pos" => o.tip_u3_corner_pos,
                    "tip_u3_corner_neg" => o.tip_u3_corner_neg,
                    _ if name.starts_with("root_force_") => o.root.force[r - 3],
                    _ if name.starts_with("root_moment_") => o.root.moment[r - 6],
                    _ => o.tip_position[r - 9],
                })
                .collect();
            let scale = row.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            for k in 0..9 {
                let e = (lm.d[(r, k)] - row[k]).abs() / scale.max(1e-300);
                if scale == 0.0 {
                    assert_eq!(lm.d[(r, k)], 0.0, "{name}");
                    continue;
                }
                assert!(e < 1e-9, "{name}/{k}: D {} vs {}", lm.d[(r, k)], row[k]);
                worst = worst.max(e);
            }
        }
        println!(
            "stiffening {dynamic_stiffening}: D vs directional derivatives {worst:.1e} of each row"
        );
    }
}

/// x(h) = Φ x + Γ0 u_k + Γ1 (u_k+1 − u_k): exact for an input linear over the step
/// (first-order hold), from exp of [[A, B, 0], [0, 0, I/h], [0, 0, 0]] h.
fn first_order_hold(a: &DMatrix<f64>, b: &DMatrix<f64>, h: f64) -> [DMatrix<f64>; 3] {
    let (n, m) = (a.nrows(), b.ncols());
    let mut big = DMatrix::zeros(n + 2 * m, n + 2 * m);
    big.view_mut((0, 0), (n, n)).copy_from(&(a * h));
    big.view_mut((0, n), (n, m)).copy_from(&(b * h));
    big.view_mut((n, n + m), (m, m)).fill_with_identity();
    let e = big.exp();
    [
        e.view((0, 0), (n, n)).into_owned(),
        e.view((0, n), (n, m)).into_owned(),
        e.view((0, n + m), (n, m)).into_owned(),
    ]
}

/// The pulse's peak dω2 [rad/s²]: it leaves ω2 faster by P T/2 = 3 mrad/s. That shifts the
/// first frequency by about 0.02 % (10 rad/s, present), a phase error of 0.2 % of the
/// response over the 3 s compared: the nonlinearity the linear model leaves out.
const PULSE: f64 = 0.02;

/// The pulse in dω2: P sin²(πt/T) on [0, T], and ω2 − Ω its integral.
fn pulse(t: f64, amplitude: f64, duration: f64) -> (f64, f64) {
    use std::f64::consts::PI;
    let t = t.clamp(0.0, duration);
    let dw = amplitude * (PI * t / duration).sin().powi(2);
    let w = amplitude * (t / 2.0 - duration * (2.0 * PI * t / duration).sin() / (4.0 * PI));
    (w, dw)
}

fn outputs_vector(plate: &Plate) -> Vec<f64> {
    let o = plate.outputs();
    let (f, m, p) = (o.root.force, o.root.moment, o.tip_position);
    vec![
        o.tip_u3,
        o.tip_u3_corner_pos,
        o.tip_u3_corner_neg,
        f[0],
        f[1],
        f[2],
        m[0],
        m[1],
        m[2],
        p[0],
        p[1],
        p[2],
    ]
}

/// The plate's outputs at the communication points of a run from `start`, with the pulse on
/// (or off): inputs set at each point and ramped to the next (fmi2SetRealInputDerivatives).
fn plate_run(plate: &mut Plate, start: &Snapshot, u0: &HubMotion, on: bool) -> Vec<Vec<f64>> {
    let (h, steps, amplitude, duration) = (0.01, 300, PULSE, 0.3);
    plate.restore(start).unwrap();
    let input = |k: usize| {
        let (w, dw) = pulse(k as f64 * h, if on { amplitude } else { 0.0 }, duration);
        let mut u = *u0;
        u.omega[1] += w;
        u.domega[1] += dw;
        u
    };
    let mut ys = Vec::new();
    for k in 0..steps {
        let (now, next) = (input(k), input(k + 1));
        plate.set_hub(now).unwrap();
        let rates = HubMotion::from_array(&std::array::from_fn(|i| {
            (next.as_array()[i] - now.as_array()[i]) / h
        }));
        plate.set_rates(rates).unwrap();
        ys.push(outputs_vector(plate));
        plate.do_step(h).unwrap();
    }
    ys
}

fn pulse_response_agrees(dynamic_stiffening: bool, omega: f64) -> f64 {
    let p = Params {
        dynamic_stiffening,
        max_internal_step: 1e-3,
        ..Default::default()
    };
    let mut plate = Plate::try_new(&p).unwrap();
    let parts = Parts::of(&plate);
    let lm = parts.linearize([0.0, omega, 0.0], [0.0; 3]).unwrap();
    // Settle at the steady spin (the in-plane start transient decays by the integrator's
    // dissipation); what is left of it is removed by subtracting a run without the pulse.
    let u0 = lm.input;
    plate.start_at(0.0, u0).unwrap();
    plate.do_step(1.0).unwrap();
    let start = plate.snapshot();
    let with = plate_run(&mut plate, &start, &u0, true);
    let without = plate_run(&mut plate, &start, &u0, false);
    // The linear model, exact for inputs linear over each step.
    let h = 0.01;
    let [phi, g0, g1] = first_order_hold(&lm.a, &lm.b, h);
    let du = |k: usize| {
        let (w, dw) = pulse(k as f64 * h, PULSE, 0.3);
        let mut u = DMatrix::zeros(9, 1);
        (u[1], u[4]) = (w, dw);
        u
    };
    let mut x = DMatrix::zeros(lm.a.nrows(), 1);
    let mut linear = Vec::new();
    for k in 0..with.len() {
        linear.push(&lm.c * &x + &lm.d * du(k));
        x = &phi * &x + &g0 * du(k) + &g1 * (du(k + 1) - du(k));
    }
    let mut worst = 0.0f64;
    for name in [
        "tip_u3",
        "tip_u3_corner_pos",
        "root_force_1",
        "root_force_3",
        "root_moment_2",
    ] {
        let r = OUTPUTS.iter().position(|o| *o == name).unwrap();
        let (mut err, mut size) = (0.0f64, 0.0f64);
        for k in 0..with.len() {
            let nonlinear = with[k][r] - without[k][r];
            err = err.max((nonlinear - linear[k][r]).abs());
            size = size.max(linear[k][r].abs());
        }
        println!(
            "stiffening {dynamic_stiffening}, {omega} rad/s: {name}: peak {size:.3e}, \
             linear vs plate {:.2e} of the peak",
            err / size
        );
        assert!(
            size > 0.0 && err < 0.01 * size,
            "{name}: {err:e} of {size:e}"
        );
        worst = worst.max(err / size);
    }
    worst
}

#[test]
fn the_linear_response_to_a_hub_acceleration_pulse_is_the_plates() {
    let worst = [(true, 10.0), (true, 20.0), (false, 5.0)]
        .iter()
        .map(|&(s, w)| pulse_response_agrees(s, w))
        .fold(0.0f64, f64::max);
    println!(
        "pulse response: linear model vs plate within {:.2} %",
        100.0 * worst
    );
}
