//! Mounting (docs/DERIVATION.md, Mounting): a plate at any pose on the hub. Every check compares
//! with an independent number: the canonical plate driven by a transformation coded here
//! (nalgebra's Euler angles, not `src/mount.rs`), the symmetry of two opposite wings, the
//! closed-form loads of a rigid plate from its geometry, and the frequencies of the canonical plate
//! spun about the corresponding plate axis.
#![allow(clippy::needless_range_loop)]

use crate::capi;

use flexplate::{HubMotion, Outputs, Params, Plate, plate::modal};
use nalgebra::{Matrix3, Rotation3, Vector3};
use std::f64::consts::{FRAC_PI_2, PI};

/// A pose coded independently of the library: C from nalgebra's Euler angles.
#[derive(Clone)]
struct Pose {
    r: Vector3<f64>,
    c: Matrix3<f64>,
    angles: [f64; 3], // yaw, pitch, roll
}

impl Pose {
    fn new(r: [f64; 3], yaw: f64, pitch: f64, roll: f64) -> Self {
        Pose {
            r: Vector3::from(r),
            c: Rotation3::from_euler_angles(roll, pitch, yaw).into_inner(),
            angles: [yaw, pitch, roll],
        }
    }

    /// `base` with this pose as its mount parameters.
    fn params(&self, base: &Params) -> Params {
        Params {
            mount_position_1: self.r[0],
            mount_position_2: self.r[1],
            mount_position_3: self.r[2],
            mount_yaw: self.angles[0],
            mount_pitch: self.angles[1],
            mount_roll: self.angles[2],
            ..base.clone()
        }
    }

    /// Motion of O_p in plate components: Cᵀω, Cᵀdω, Cᵀ(a0 + dω×r + ω×(ω×r)).
    fn to_plate(&self, hub: &HubMotion) -> HubMotion {
        let (w, dw, a0) = (
            Vector3::from(hub.omega),
            Vector3::from(hub.domega),
            Vector3::from(hub.accel),
        );
        let a_op = a0 + dw.cross(&self.r) + w.cross(&w.cross(&self.r));
        let ct = self.c.transpose();
        HubMotion {
            omega: (ct * w).into(),
            domega: (ct * dw).into(),
            accel: (ct * a_op).into(),
        }
    }

    /// (F, M_O) in hub components of a wrench (F_b, M_b about O_p) in plate components.
    fn wrench(&self, f_b: &[f64; 3], m_b: &[f64; 3]) -> ([f64; 3], [f64; 3]) {
        let f = self.c * Vector3::from(*f_b);
        let m = self.c * Vector3::from(*m_b) + self.r.cross(&f);
        (f.into(), m.into())
    }

    /// A point of the plate frame (from O_p, plate components) from O in hub components.
    fn point(&self, p_b: &[f64; 3]) -> [f64; 3] {
        (self.r + self.c * Vector3::from(*p_b)).into()
    }
}

/// The pose of the equivalence tests: all six mount parameters non-zero.
fn general_pose() -> Pose {
    Pose::new([0.3, -0.2, 0.15], 0.7, -0.4, 1.1)
}

/// A general 3-axis hub motion with a translating hub point; dω is the derivative of ω.
fn general_motion(t: f64) -> HubMotion {
    HubMotion {
        omega: [
            0.3 + 0.8 * (1.3 * t).sin(),
            2.0 + 0.5 * t,
            -0.6 * (0.9 * t).cos(),
        ],
        domega: [1.04 * (1.3 * t).cos(), 0.5, 0.54 * (0.9 * t).sin()],
        accel: [0.5 + 0.2 * (2.0 * t).sin(), -0.3 + 0.4 * t, 1.0 * t.cos()],
    }
}

/// d/dt of [`general_motion`], as input rates.
fn general_rates(t: f64) -> HubMotion {
    HubMotion {
        omega: general_motion(t).domega,
        domega: [-1.352 * (1.3 * t).sin(), 0.0, 0.486 * (0.9 * t).cos()],
        accel: [0.4 * (2.0 * t).cos(), 0.4, -t.sin()],
    }
}

fn norm(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

fn diff(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    norm(&[a[0] - b[0], a[1] - b[1], a[2] - b[2]])
}

/// Largest errors, each relative to the largest magnitude of its quantity over the run.
#[derive(Default, Debug)]
struct Errors {
    err: [f64; 6],
    scale: [f64; 6],
}

const QUANTITIES: [&str; 6] = [
    "force",
    "moment",
    "force_rigid",
    "moment_rigid",
    "tip_position",
    "tip_u3 (3)",
];

impl Errors {
    fn add(&mut self, k: usize, got: &[f64; 3], want: &[f64; 3]) {
        self.err[k] = self.err[k].max(diff(got, want));
        self.scale[k] = self.scale[k].max(norm(want));
    }

    /// The mounted plate's outputs against the canonical plate's, transformed here.
    fn compare(&mut self, pose: &Pose, mounted: &Outputs, canonical: &Outputs) {
        let (f, m) = pose.wrench(&canonical.root.force, &canonical.root.moment);
        let (fr, mr) = pose.wrench(&canonical.root.force_rigid, &canonical.root.moment_rigid);
        self.add(0, &mounted.root.force, &f);
        self.add(1, &mounted.root.moment, &m);
        self.add(2, &mounted.root.force_rigid, &fr);
        self.add(3, &mounted.root.moment_rigid, &mr);
        // The canonical tip position is p_tip + u_tip in plate components.
        self.add(
            4,
            &mounted.tip_position,
            &pose.point(&canonical.tip_position),
        );
        let tips = |o: &Outputs| [o.tip_u3, o.tip_u3_corner_pos, o.tip_u3_corner_neg];
        self.add(5, &tips(mounted), &tips(canonical));
    }

    fn relative(&self) -> [f64; 6] {
        std::array::from_fn(|k| self.err[k] / self.scale[k])
    }

    fn assert_below(&self, what: &str, tol: f64) {
        let rel = self.relative();
        for k in 0..6 {
            println!(
                "{what}: {:<13} relative error {:.2e} (scale {:.3e})",
                QUANTITIES[k], rel[k], self.scale[k]
            );
        }
        for k in 0..6 {
            assert!(self.scale[k] > 0.0, "{what}: {} is zero", QUANTITIES[k]);
            assert!(
                rel[k] < tol,
                "{what}: {} off by {:.2e}",
                QUANTITIES[k],
                rel[k]
            );
        }
    }
}

fn variants() -> Vec<(&'static str, Params)> {
    let base = Params {
        hub_radius: 0.1,
        ..Default::default()
    };
    vec![
        ("finite elements, present", base.clone()),
        (
            "finite elements, traditional",
            Params {
                dynamic_stiffening: false,
                ..base.clone()
            },
        ),
        (
            "assumed modes",
            Params {
                hub_radius: 0.1,
                ..Params::assumed_modes(4, 3)
            },
        ),
    ]
}

#[test]
fn nalgebra_euler_angles_are_rz_ry_rx() {
    // The test's C must be the mounting's C = Rz(yaw) Ry(pitch) Rx(roll) (docs/DERIVATION.md),
    // written out here.
    let (yaw, pitch, roll) = (0.7f64, -0.4f64, 1.1f64);
    let (cz, sz, cy, sy, cx, sx) = (
        yaw.cos(),
        yaw.sin(),
        pitch.cos(),
        pitch.sin(),
        roll.cos(),
        roll.sin(),
    );
    let rz = Matrix3::new(cz, -sz, 0.0, sz, cz, 0.0, 0.0, 0.0, 1.0);
    let ry = Matrix3::new(cy, 0.0, sy, 0.0, 1.0, 0.0, -sy, 0.0, cy);
    let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, cx, -sx, 0.0, sx, cx);
    let c = Pose::new([0.0; 3], yaw, pitch, roll).c;
    assert!((c - rz * ry * rx).abs().max() < 1e-15);
    // And the library's C agrees with it (columns b1, b2, b3 in hub components).
    let lib = flexplate::Mount::new([0.0; 3], yaw, pitch, roll).rotation();
    for i in 0..3 {
        for j in 0..3 {
            assert!((lib[i][j] - c[(i, j)]).abs() < 1e-15);
        }
    }
}

#[test]
fn pose_equivalence_with_held_inputs() {
    let pose = general_pose();
    let h = 0.01;
    for (name, base) in variants() {
        let mut mounted = Plate::try_new(&pose.params(&base)).unwrap();
        let mut canonical = Plate::try_new(&base).unwrap();
        mounted.start_at(0.0, general_motion(0.0)).unwrap();
        canonical
            .start_at(0.0, pose.to_plate(&general_motion(0.0)))
            .unwrap();
        let mut errors = Errors::default();
        errors.compare(&pose, &mounted.outputs(), &canonical.outputs());
        for k in 0..100 {
            let hub = general_motion(k as f64 * h);
            mounted.set_hub(hub).unwrap();
            canonical.set_hub(pose.to_plate(&hub)).unwrap();
            // The feedthrough right after setting the input, then the step.
            errors.compare(&pose, &mounted.outputs(), &canonical.outputs());
            mounted.do_step(h).unwrap();
            canonical.do_step(h).unwrap();
            errors.compare(&pose, &mounted.outputs(), &canonical.outputs());
            assert_eq!(mounted.hub(), &hub, "the input is kept in hub components");
        }
        errors.assert_below(&format!("held, {name}"), 1e-9);
    }
}

#[test]
fn pose_equivalence_with_input_rates() {
    // The mounted plate ramps its input in hub components and transforms each internal step's
    // end point; the canonical plate gets those transformed end points and the slope between
    // them, one internal step at a time.
    let pose = general_pose();
    let (h, substeps) = (0.05, 5);
    for (name, base) in variants() {
        let base = Params {
            max_internal_step: 0.01,
            ..base
        };
        let mut mounted = Plate::try_new(&pose.params(&base)).unwrap();
        let mut canonical = Plate::try_new(&base).unwrap();
        mounted.start_at(0.0, general_motion(0.0)).unwrap();
        canonical
            .start_at(0.0, pose.to_plate(&general_motion(0.0)))
            .unwrap();
        let mut errors = Errors::default();
        for k in 0..20 {
            let t = k as f64 * h;
            let (hub, rates) = (general_motion(t), general_rates(t));
            mounted.set_hub(hub).unwrap();
            mounted.set_rates(rates).unwrap();
            mounted.do_step(h).unwrap();
            let dt = h / substeps as f64;
            let mut start = pose.to_plate(&hub);
            for j in 1..=substeps {
                let tau = if j == substeps { h } else { dt * j as f64 };
                let end = pose.to_plate(&hub.advanced(&rates, tau));
                let (a, b) = (start.as_array(), end.as_array());
                let slope = HubMotion::from_array(&std::array::from_fn(|i| (b[i] - a[i]) / dt));
                canonical.set_hub(start).unwrap();
                canonical.set_rates(slope).unwrap();
                canonical.do_step(dt).unwrap();
                start = end;
            }
            errors.compare(&pose, &mounted.outputs(), &canonical.outputs());
            assert_eq!(mounted.hub(), &hub.advanced(&rates, h));
        }
        errors.assert_below(&format!("rates, {name}"), 1e-9);
    }
}

#[test]
fn two_opposite_wings_on_one_hub() {
    // Wing A at yaw 0 (along +a1), wing B at yaw π (b1 = −a1, b2 = −a2, b3 = a3), the paper's
    // spin-up about a2. The pair is symmetric under the half turn about a2, (x, y, z) →
    // (−x, y, −z), which maps A onto B and leaves the motion alone. So B's loads are A's turned:
    // F_B = (−F1, F2, −F3), M_B = (−M1, M2, −M3): the forces along a1 cancel, the moments about
    // a2 double. B's tip lags the other way in space: its u3 (along b3 = a3) is −u3_A, and its
    // tip is A's turned, (−x, y, −z) = −tip_A, since A's tip stays on a2 = 0.
    let base = Params::default();
    let a_pose = Pose::new([0.0; 3], 0.0, 0.0, 0.0);
    let b_pose = Pose::new([0.0; 3], PI, 0.0, 0.0);
    let mut a = Plate::try_new(&a_pose.params(&base)).unwrap();
    let mut b = Plate::try_new(&b_pose.params(&base)).unwrap();
    let h = 0.01;
    let hub = |t| HubMotion::paper_spin_up(t, 5.0, 10.0);
    a.start_at(0.0, hub(0.0)).unwrap();
    b.start_at(0.0, hub(0.0)).unwrap();
    let (mut cancel, mut double, mut tips, mut lateral) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let (mut f1, mut m2, mut u3) = (0.0f64, 0.0f64, 0.0f64);
    for k in 0..300 {
        let t = k as f64 * h;
        a.set_hub(hub(t)).unwrap();
        b.set_hub(hub(t)).unwrap();
        a.do_step(h).unwrap();
        b.do_step(h).unwrap();
        let (oa, ob) = (a.outputs(), b.outputs());
        let (fa, ma, fb, mb) = (oa.root.force, oa.root.moment, ob.root.force, ob.root.moment);
        f1 = f1.max(fa[0].abs());
        m2 = m2.max(ma[1].abs());
        u3 = u3.max(oa.tip_u3.abs());
        cancel = cancel.max(norm(&[
            fa[0] + fb[0],
            fa[2] + fb[2],
            ma[0] + mb[0],
            ma[2] + mb[2],
        ]));
        double = double.max(
            (ma[1] + mb[1] - 2.0 * ma[1])
                .abs()
                .max((fb[1] - fa[1]).abs()),
        );
        let corners = [
            ob.tip_u3 + oa.tip_u3,
            ob.tip_u3_corner_neg + oa.tip_u3_corner_pos,
            ob.tip_u3_corner_pos + oa.tip_u3_corner_neg,
        ];
        tips = tips.max(norm(&corners));
        let p = oa.tip_position;
        lateral = lateral.max(p[1].abs());
        tips = tips.max(diff(&ob.tip_position, &[-p[0], -p[1], -p[2]]));
    }
    println!(
        "two wings: |F1_A| up to {f1:.4} N, |M2_A| up to {m2:.4} N m, |u3_A| up to {u3:.4e} m; \
         F1, F3, M1, M3 sums {:.2e}, M2 sum - 2 M2_A {:.2e} (relative), tips {:.2e} m, \
         tip_position_2 of A {lateral:.1e} m",
        cancel / f1,
        double / m2,
        tips
    );
    assert!(f1 > 1.0 && m2 > 0.1 && u3 > 1e-3, "a real load case");
    // Round-off: sin π = 1.2e-16 in C, accumulated over 300 steps.
    assert!(cancel < 1e-10 * f1, "{cancel}");
    assert!(double < 1e-10 * m2, "{double}");
    assert!(tips < 1e-10 * u3, "{tips}");
    assert!(lateral < 1e-12);
    // The sense: A's tip lags, towards +a3 (u3 > 0, the sign convention: the tip lags); B, on the
    // other side of the axis, moves towards +a3 and lags towards −a3: its u3 along b3 = a3 is
    // negative.
    assert!(a.outputs().tip_u3 > 0.0 && b.outputs().tip_u3 < 0.0);
}

/// Mass, first moment about O and inertia about O of the mounted plate (hub components), by
/// 2 × 2 Gauss quadrature over the rectangle, which is exact for the quadratic integrands.
fn rigid_body(pose: &Pose, p: &Params) -> (f64, Vector3<f64>, Matrix3<f64>) {
    let (x0, x1) = (p.hub_radius, p.hub_radius + p.length);
    let (y0, y1) = (-0.5 * p.width, 0.5 * p.width);
    let g = 1.0 / 3.0f64.sqrt();
    let (mut m, mut s, mut j) = (0.0, Vector3::zeros(), Matrix3::zeros());
    for gx in [-g, g] {
        for gy in [-g, g] {
            let x = 0.5 * (x0 + x1) + 0.5 * (x1 - x0) * gx;
            let y = 0.5 * (y0 + y1) + 0.5 * (y1 - y0) * gy;
            let w = p.areal_density * (x1 - x0) * (y1 - y0) / 4.0;
            let q = Vector3::from(pose.point(&[x, y, 0.0]));
            m += w;
            s += w * q;
            j += w * (Matrix3::identity() * q.dot(&q) - q * q.transpose());
        }
    }
    (m, s, j)
}

/// The loads of a rigid body on the hub: F = −(m a0 + dω×S + ω×(ω×S)),
/// M = −(S×a0 + J dω + ω×(J ω)).
fn rigid_loads(
    (m, s, j): &(f64, Vector3<f64>, Matrix3<f64>),
    hub: &HubMotion,
) -> ([f64; 3], [f64; 3]) {
    let (w, dw, a0) = (
        Vector3::from(hub.omega),
        Vector3::from(hub.domega),
        Vector3::from(hub.accel),
    );
    let f = -(*m * a0 + dw.cross(s) + w.cross(&w.cross(s)));
    let mo = -(s.cross(&a0) + j * dw + w.cross(&(j * w)));
    (f.into(), mo.into())
}

#[test]
fn a_stiff_mounted_plate_carries_the_rigid_body_loads() {
    // Smooth spin-ups (the paper's profile to 3 rad/s in 2 s, then held to 3 s) about each hub
    // axis and about a general axis with a translating hub point, interpolated linearly
    // between the communication points, so that a stiff plate follows quasi-statically. (An
    // input that jumps, held or at a held start, rings the stiff modes: the plate's mass
    // cannot take a jump of acceleration at once, so the loads lag by the jump.)
    let pose = general_pose();
    let base = Params {
        hub_radius: 0.1,
        ..Default::default()
    };
    let stiff = Params {
        youngs_modulus: base.youngs_modulus * 1e6,
        ..pose.params(&base)
    };
    let body = rigid_body(&pose, &base);
    let (period, rate) = (2.0, 3.0);
    let directions = [
        ([1.0, 0.0, 0.0], [0.0; 3]),
        ([0.0, 1.0, 0.0], [0.0; 3]),
        ([0.0, 0.0, 1.0], [0.0; 3]),
        ([0.4, -1.0, 2.0], [0.2, -0.3, 0.5]),
    ];
    for (axis, accel) in directions {
        // s(t) = ω(t)/Ω of the paper's profile scales the axis and the hub acceleration.
        let scaled = |v: [f64; 3], s: f64| v.map(|x| x * s);
        let hub = |t: f64| {
            let p = HubMotion::paper_spin_up(t, period, rate);
            HubMotion {
                omega: scaled(axis, p.omega[1]),
                domega: scaled(axis, p.domega[1]),
                accel: scaled(accel, p.omega[1] / rate),
            }
        };
        let h = 0.01;
        let mut plate = Plate::try_new(&stiff).unwrap();
        plate.start_at(0.0, hub(0.0)).unwrap();
        let (mut rigid_err, mut total_err, mut scale) = (0.0f64, 0.0f64, 0.0f64);
        for k in 0..300 {
            let t = k as f64 * h;
            // The secant rates: the input is continuous at the communication points.
            let (a, b) = (hub(t).as_array(), hub(t + h).as_array());
            plate.set_hub(hub(t)).unwrap();
            plate
                .set_rates(HubMotion::from_array(&std::array::from_fn(|i| {
                    (b[i] - a[i]) / h
                })))
                .unwrap();
            plate.do_step(h).unwrap();
            let (f, m) = rigid_loads(&body, plate.hub());
            let o = plate.outputs().root;
            scale = scale.max(norm(&f)).max(norm(&m));
            rigid_err = rigid_err
                .max(diff(&o.force_rigid, &f))
                .max(diff(&o.moment_rigid, &m));
            total_err = total_err.max(diff(&o.force, &f)).max(diff(&o.moment, &m));
        }
        println!(
            "rigid limit, spin-up about {axis:?}, a0 {accel:?}: rigid parts {:.2e}, total loads \
             of the stiff plate {:.2e} (relative to {scale:.3} N, N m)",
            rigid_err / scale,
            total_err / scale
        );
        assert!(rigid_err < 1e-12 * scale, "{axis:?}: {rigid_err}");
        assert!(total_err < 1e-7 * scale, "{axis:?}: {total_err}");
    }
}

#[test]
fn campbell_of_a_wing_along_a2_is_the_canonical_plates_about_its_own_axes() {
    // The wing along a2 (yaw π/2: b1 = a2, b2 = −a1, b3 = a3) clamped at O_p = R a2 is the
    // canonical plate with hub radius R seen from another frame. Spun about a3 it is the
    // canonical plate spun about its normal; spun about a1 it is the canonical plate spun about
    // its b2 (ω_b = −ω b2). The offset gives the mounted plate a0_b = −ω² R b1, which must make
    // up for the hub radius the canonical plate has (−α1 Kd1 + ω² Kd1X on [0, L] equals
    // ω² Kd1X on [R, R+L]).
    let radius = 0.3;
    let wing = Pose::new([0.0, radius, 0.0], FRAC_PI_2, 0.0, 0.0);
    // [without, with] the gyroscopic coupling.
    let mut worst = [0.0f64; 2];
    for dynamic_stiffening in [true, false] {
        let base = Params {
            dynamic_stiffening,
            ..Default::default()
        };
        let mounted = Plate::try_new(&wing.params(&base)).unwrap();
        let canonical = Plate::try_new(&Params {
            hub_radius: radius,
            ..base.clone()
        })
        .unwrap();
        for (hub_axis, plate_axis) in [(2, 2), (0, 1)] {
            for gyroscopic in [false, true] {
                for omega in [0.0, 5.0, 10.0, 20.0] {
                    let hub_b = mounted.mount().to_plate(&HubMotion::spin(hub_axis, omega));
                    let got =
                        modal::frequencies_at(mounted.system(), &hub_b, gyroscopic, 4).unwrap();
                    let mut spin = [0.0; 3];
                    spin[plate_axis] = omega;
                    let want = modal::frequencies(canonical.system(), spin, gyroscopic, 4).unwrap();
                    assert_eq!(got.len(), 4);
                    for (g, w) in got.iter().zip(&want) {
                        let e = &mut worst[gyroscopic as usize];
                        *e = e.max(((g - w) / w).abs());
                    }
                }
            }
        }
    }
    // The dense non-symmetric eigensolver of the gyroscopic problem resolves the low modes only
    // to about ε ‖m⁻¹k‖ / ω1² (the in-plane modes reach 1e4 rad/s): its own floor is the
    // difference between the two paths at rest, where both solve the same problem.
    let canonical = Plate::try_new(&Params::default()).unwrap();
    let plain = modal::frequencies(canonical.system(), [0.0; 3], false, 4).unwrap();
    let gyro = modal::frequencies(canonical.system(), [0.0; 3], true, 4).unwrap();
    let floor = plain
        .iter()
        .zip(&gyro)
        .fold(0.0f64, |m, (a, b)| m.max(((a - b) / a).abs()));
    println!(
        "campbell, wing along a2 against the canonical plate: worst relative {:.2e} without, \
         {:.2e} with the gyroscopic coupling (that eigensolver's floor at rest: {floor:.2e})",
        worst[0], worst[1]
    );
    assert!(worst[0] < 1e-9, "{worst:?}");
    assert!(worst[1] < 1e-5 && floor < 1e-5, "{worst:?}");
}

#[test]
fn the_campbell_binary_mounts_the_plate() {
    // The binary's wing along a2 spun about a1 against the canonical plate (offset along b1 =
    // a1) spun about a2: the same CSV values.
    let run = |args: &[&str]| {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_campbell"))
            .args(["--points", "3", "--max-omega", "20", "--count", "2"])
            .args(args)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let text = String::from_utf8(out.stdout).unwrap();
        text.lines()
            .skip(1)
            .flat_map(|l| {
                l.split(',')
                    .map(|v| v.parse::<f64>().unwrap())
                    .collect::<Vec<_>>()
            })
            .collect::<Vec<f64>>()
    };
    let half_pi = format!("{FRAC_PI_2}");
    let wing = run(&[
        "--axis",
        "1",
        "--mount-position",
        "0",
        "0.3",
        "0",
        "--mount-angles",
        &half_pi,
        "0",
        "0",
    ]);
    let canonical = run(&["--axis", "2", "--mount-position", "0.3", "0", "0"]);
    // Rows of omega, present_gyro_1..2, present_1..2, traditional_1..2; the gyroscopic columns
    // to that eigensolver's floor (see above), the others to the CSV's 9 decimals.
    assert_eq!(wing.len(), canonical.len());
    for (k, (a, b)) in wing.iter().zip(&canonical).enumerate() {
        let tol = if matches!(k % 7, 1 | 2) { 1e-5 } else { 1e-9 };
        assert!(
            (a - b).abs() <= tol * b.abs().max(1.0),
            "column {}: {a} vs {b}",
            k % 7
        );
    }
}

#[test]
fn the_fmu_takes_the_mount_and_refuses_non_finite_poses() {
    use capi::*;
    let pose = general_pose();
    let reals = [
        ("mount_position_1", pose.r[0]),
        ("mount_position_2", pose.r[1]),
        ("mount_position_3", pose.r[2]),
        ("mount_yaw", pose.angles[0]),
        ("mount_pitch", pose.angles[1]),
        ("mount_roll", pose.angles[2]),
    ];
    let f = Fmu::initialized(&reals, &[], &[]);
    // At rest the tip is where the geometry puts it: r + C (R + L, 0, 0).
    let tip = f.get_reals(&["tip_position_1", "tip_position_2", "tip_position_3"]);
    let want = pose.point(&[1.0, 0.0, 0.0]);
    assert!(
        diff(&[tip[0], tip[1], tip[2]], &want) < 1e-15,
        "{tip:?} vs {want:?}"
    );
    // Driven through the FMI layer it is the canonical plate driven by the transformed motion.
    let mut canonical = Plate::try_new(&Params::default()).unwrap();
    canonical.start_at(0.0, HubMotion::default()).unwrap();
    let names = [
        "omega_1", "omega_2", "omega_3", "domega_1", "domega_2", "domega_3", "accel_1", "accel_2",
        "accel_3",
    ];
    let mut worst = 0.0f64;
    for k in 0..20 {
        let t = k as f64 * 0.01;
        let hub = general_motion(t);
        for (n, v) in names.iter().zip(hub.as_array()) {
            assert_eq!(f.set_real(n, v), OK);
        }
        assert_eq!(f.step(t, 0.01), OK);
        canonical.set_hub(pose.to_plate(&hub)).unwrap();
        canonical.do_step(0.01).unwrap();
        let o = canonical.outputs();
        let (force, moment) = pose.wrench(&o.root.force, &o.root.moment);
        let got = f.get_reals(&[
            "root_force_1",
            "root_force_2",
            "root_force_3",
            "root_moment_1",
            "root_moment_2",
            "root_moment_3",
            "tip_position_1",
            "tip_position_2",
            "tip_position_3",
            "tip_u3",
        ]);
        let p = pose.point(&o.tip_position);
        let want = [
            force[0], force[1], force[2], moment[0], moment[1], moment[2], p[0], p[1], p[2],
            o.tip_u3,
        ];
        for (g, w) in got.iter().zip(&want) {
            worst = worst.max((g - w).abs() / norm(&want));
        }
        // The input reads back in hub components.
        assert_eq!(f.get_real("omega_2"), hub.omega[1]);
    }
    println!("FMU at a general pose against the canonical plate: {worst:.2e}");
    assert!(worst < 1e-9, "{worst}");
    // Fixed parameters: refused after initialization.
    assert_eq!(f.set_real("mount_yaw", 0.1), ERROR);
    assert!(f.last_message().contains("fixed"), "{}", f.last_message());
    // Non-finite poses are refused at fmi2SetReal, naming the variable; validation names its
    // range.
    // Each refusal puts the instance in the error state (FMI 2.0 §4.2.4); fmi2Reset leaves it.
    let g = Fmu::new(false);
    for name in ["mount_position_2", "mount_pitch"] {
        for bad in [f64::NAN, f64::INFINITY] {
            assert_eq!(g.setup(0.0, None), OK);
            assert_eq!(g.set_real(name, bad), ERROR);
            assert!(g.last_message().contains(name), "{}", g.last_message());
            g.assert_in_error_state();
            assert_eq!(g.reset(), OK);
        }
    }
    let msg = Params {
        mount_roll: f64::NAN,
        ..Default::default()
    }
    .validate()
    .unwrap_err()
    .to_string();
    assert!(
        msg.contains("mount_roll") && msg.contains("(-inf, inf) rad"),
        "{msg}"
    );
}

#[test]
fn a_mounted_plate_restores_its_hub_frame_input_and_replays_bit_for_bit() {
    let pose = general_pose();
    let mut plate = Plate::try_new(&pose.params(&Params::default())).unwrap();
    plate.start_at(0.0, general_motion(0.0)).unwrap();
    plate.set_rates(general_rates(0.0)).unwrap();
    plate.do_step(0.05).unwrap();
    let snap = plate.snapshot();
    let run = |plate: &mut Plate| {
        plate.set_rates(general_rates(0.05)).unwrap();
        plate.do_step(0.05).unwrap();
        (plate.outputs(), *plate.hub())
    };
    let first = run(&mut plate);
    plate.restore(&snap).unwrap();
    assert_eq!(
        plate.hub(),
        &general_motion(0.0).advanced(&general_rates(0.0), 0.05)
    );
    assert!(run(&mut plate) == first);
}

#[test]
fn the_spin_warning_is_about_the_plates_own_in_plane_axes() {
    // Pitch π/2 turns the plate so that its normal b3 = a1 and b1 = −a3. The traditional model
    // is unstable spun fast about an in-plane axis of the plate (b1, b2), whatever the hub calls
    // it: about a3 (= −b1) it warns, about a1 (= b3, the normal) it does not, even though ω_1 is
    // an in-plane component of the paper's (unmounted) plate.
    let pose = Pose::new([0.0; 3], 0.0, FRAC_PI_2, 0.0);
    let traditional = Params {
        dynamic_stiffening: false,
        ..Default::default()
    };
    let warned = |axis: usize, params: &Params| {
        let mut plate = Plate::try_new(params).unwrap();
        plate.start_at(0.0, HubMotion::default()).unwrap();
        plate.set_hub(HubMotion::spin(axis, 13.0)).unwrap();
        plate
            .take_warnings()
            .iter()
            .any(|m| m.contains("in-plane spin"))
    };
    assert!(warned(2, &pose.params(&traditional)));
    assert!(!warned(0, &pose.params(&traditional)));
    // The unmounted plate: the other way round.
    assert!(warned(0, &traditional) && !warned(2, &traditional));
}
