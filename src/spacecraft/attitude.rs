//! The hub's attitude and position: kinematics integrated from ω and v (nothing depends on
//! them). q is the unit quaternion (scalar first) of the rotation R taking hub (a) components
//! to inertial (e) components: q̇ = ½ q ⊗ (0, ω), ẋ = R(q) v (ω, v in a components).
//!
//! Over a step the rates are the cubic Hermite interpolants of their end values and end
//! derivatives (ω̇ and v̇ = a0 − ω × v in a components), integrated by two classical RK4
//! steps and renormalized: fourth order, so the attitude's own error stays far below the
//! generalized-α error of ω and v it is integrated from.

use serde::{Deserialize, Serialize};

/// Attitude quaternion and position of O, e components.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Pose {
    pub quaternion: [f64; 4],
    pub position: [f64; 3],
}

impl Default for Pose {
    fn default() -> Self {
        Pose {
            quaternion: [1.0, 0.0, 0.0, 0.0],
            position: [0.0; 3],
        }
    }
}

/// One end of a step: ω, v and their a-frame time derivatives.
#[derive(Clone, Copy, Debug)]
pub struct RateSample {
    pub omega: [f64; 3],
    pub domega: [f64; 3],
    pub velocity: [f64; 3],
    pub dvelocity: [f64; 3],
}

/// R(q) x.
pub fn rotate(q: &[f64; 4], x: &[f64; 3]) -> [f64; 3] {
    let r = rotation_matrix(q);
    std::array::from_fn(|i| (0..3).map(|j| r[i][j] * x[j]).sum())
}

/// R(q) for a unit quaternion q = (w, x, y, z).
pub fn rotation_matrix(q: &[f64; 4]) -> [[f64; 3]; 3] {
    let [w, x, y, z] = *q;
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ]
}

/// ½ q ⊗ (0, ω).
fn quaternion_rate(q: &[f64; 4], w: &[f64; 3]) -> [f64; 4] {
    let [q0, q1, q2, q3] = *q;
    [
        0.5 * (-q1 * w[0] - q2 * w[1] - q3 * w[2]),
        0.5 * (q0 * w[0] + q2 * w[2] - q3 * w[1]),
        0.5 * (q0 * w[1] - q1 * w[2] + q3 * w[0]),
        0.5 * (q0 * w[2] + q1 * w[1] - q2 * w[0]),
    ]
}

/// The cubic Hermite interpolant at s ∈ [0, 1] of a step of length h.
fn hermite(h: f64, s: f64, y0: &[f64; 3], d0: &[f64; 3], y1: &[f64; 3], d1: &[f64; 3]) -> [f64; 3] {
    let (s2, s3) = (s * s, s * s * s);
    let (h00, h10, h01, h11) = (
        2.0 * s3 - 3.0 * s2 + 1.0,
        s3 - 2.0 * s2 + s,
        -2.0 * s3 + 3.0 * s2,
        s3 - s2,
    );
    std::array::from_fn(|i| h00 * y0[i] + h10 * h * d0[i] + h01 * y1[i] + h11 * h * d1[i])
}

impl Pose {
    /// The pose after a step of length `h` whose rates run from `start` to `end`.
    pub fn advanced(&self, h: f64, start: &RateSample, end: &RateSample) -> Pose {
        let rates = |s: f64| {
            (
                hermite(h, s, &start.omega, &start.domega, &end.omega, &end.domega),
                hermite(
                    h,
                    s,
                    &start.velocity,
                    &start.dvelocity,
                    &end.velocity,
                    &end.dvelocity,
                ),
            )
        };
        let derivative = |pose: &Pose, s: f64| {
            let (w, v) = rates(s);
            (
                quaternion_rate(&pose.quaternion, &w),
                rotate(&pose.quaternion, &v),
            )
        };
        let mut pose = *self;
        const SUBSTEPS: usize = 2;
        let dt = h / SUBSTEPS as f64;
        for k in 0..SUBSTEPS {
            let s0 = k as f64 / SUBSTEPS as f64;
            let ds = 1.0 / SUBSTEPS as f64;
            let shifted = |p: &Pose, (dq, dx): &([f64; 4], [f64; 3]), c: f64| Pose {
                quaternion: std::array::from_fn(|i| p.quaternion[i] + c * dq[i]),
                position: std::array::from_fn(|i| p.position[i] + c * dx[i]),
            };
            let k1 = derivative(&pose, s0);
            let k2 = derivative(&shifted(&pose, &k1, 0.5 * dt), s0 + 0.5 * ds);
            let k3 = derivative(&shifted(&pose, &k2, 0.5 * dt), s0 + 0.5 * ds);
            let k4 = derivative(&shifted(&pose, &k3, dt), s0 + ds);
            pose = Pose {
                quaternion: std::array::from_fn(|i| {
                    pose.quaternion[i]
                        + dt / 6.0 * (k1.0[i] + 2.0 * k2.0[i] + 2.0 * k3.0[i] + k4.0[i])
                }),
                position: std::array::from_fn(|i| {
                    pose.position[i]
                        + dt / 6.0 * (k1.1[i] + 2.0 * k2.1[i] + 2.0 * k3.1[i] + k4.1[i])
                }),
            };
        }
        let norm = pose.quaternion.iter().map(|v| v * v).sum::<f64>().sqrt();
        pose.quaternion.iter_mut().for_each(|v| *v /= norm);
        pose
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_constant_spin_turns_the_hub_by_its_angle() {
        // ω = 0.7 rad/s about a3 for 2 s: the quaternion of a rotation by 1.4 rad about e3.
        let w = [0.0, 0.0, 0.7];
        let sample = RateSample {
            omega: w,
            domega: [0.0; 3],
            velocity: [1.0, 0.0, 0.0],
            dvelocity: [0.0; 3],
        };
        let mut pose = Pose::default();
        for _ in 0..20 {
            pose = pose.advanced(0.1, &sample, &sample);
        }
        // RK4's error: about (ω h/2)⁵ per substep, 4e-10 after the 40 substeps here.
        let q = pose.quaternion;
        let expected = [(0.7f64).cos(), 0.0, 0.0, (0.7f64).sin()];
        for i in 0..4 {
            assert!((q[i] - expected[i]).abs() < 1e-9, "{q:?}");
        }
        // O moves along the turning a1 at 1 m/s: x = (sin θ, 1 − cos θ)/0.7 (6e-9 off here).
        let th = 1.4f64;
        let x = [th.sin() / 0.7, (1.0 - th.cos()) / 0.7, 0.0];
        for i in 0..3 {
            assert!(
                (pose.position[i] - x[i]).abs() < 2e-8,
                "{:?}",
                pose.position
            );
        }
    }

    /// A rotation R = Rz(φ(t)) Rx(β(t)) about two axes at changing rates, in closed form:
    /// ω = (β̇, φ̇ sin β, φ̇ cos β) in a components (Ṙ = R skew ω) and its derivative; O moves
    /// with the inertial velocity V(t) = (cos t, t/2, −0.3 sin 2t), x = (sin t, t²/4,
    /// 0.15 (cos 2t − 1)), so v = RᵀV and v̇ = −ω × v + Rᵀ V̇ in a components.
    fn coning(t: f64) -> ([[f64; 3]; 3], [f64; 3], RateSample) {
        let (phi, dphi, ddphi) = (
            0.8 * t + 0.5 * (1.3 * t).sin(),
            0.8 + 0.65 * (1.3 * t).cos(),
            -0.845 * (1.3 * t).sin(),
        );
        let (beta, dbeta, ddbeta) = (
            0.3 + 0.4 * (0.9 * t).sin(),
            0.36 * (0.9 * t).cos(),
            -0.324 * (0.9 * t).sin(),
        );
        let (sp, cp, sb, cb) = (phi.sin(), phi.cos(), beta.sin(), beta.cos());
        let rz = [[cp, -sp, 0.0], [sp, cp, 0.0], [0.0, 0.0, 1.0]];
        let rx = [[1.0, 0.0, 0.0], [0.0, cb, -sb], [0.0, sb, cb]];
        let r: [[f64; 3]; 3] = std::array::from_fn(|i| {
            std::array::from_fn(|j| (0..3).map(|k| rz[i][k] * rx[k][j]).sum())
        });
        let omega = [dbeta, dphi * sb, dphi * cb];
        let domega = [
            ddbeta,
            ddphi * sb + dphi * dbeta * cb,
            ddphi * cb - dphi * dbeta * sb,
        ];
        let big_v = [t.cos(), 0.5 * t, -0.3 * (2.0 * t).sin()];
        let big_dv = [-t.sin(), 0.5, -0.6 * (2.0 * t).cos()];
        let transposed = |x: &[f64; 3]| -> [f64; 3] {
            std::array::from_fn(|i| (0..3).map(|k| r[k][i] * x[k]).sum())
        };
        let velocity = transposed(&big_v);
        let rdv = transposed(&big_dv);
        let w_v = [
            omega[1] * velocity[2] - omega[2] * velocity[1],
            omega[2] * velocity[0] - omega[0] * velocity[2],
            omega[0] * velocity[1] - omega[1] * velocity[0],
        ];
        let position = [t.sin(), 0.25 * t * t, 0.15 * ((2.0 * t).cos() - 1.0)];
        (
            r,
            position,
            RateSample {
                omega,
                domega,
                velocity,
                dvelocity: std::array::from_fn(|i| rdv[i] - w_v[i]),
            },
        )
    }

    /// The largest error of R and of x over 2 s of the coning motion in steps of `h`.
    fn coning_error(h: f64) -> (f64, f64) {
        // R(0) = Rx(0.3): q = (cos 0.15, sin 0.15, 0, 0).
        let (r0, x0, _) = coning(0.0);
        let start = Pose {
            quaternion: [0.15f64.cos(), 0.15f64.sin(), 0.0, 0.0],
            position: x0,
        };
        let q0 = rotation_matrix(&start.quaternion);
        assert!((0..9).all(|k| (q0[k / 3][k % 3] - r0[k / 3][k % 3]).abs() < 1e-15));
        let (mut pose, mut errors) = (start, (0.0f64, 0.0f64));
        for k in 0..(2.0 / h).round() as usize {
            let (t0, t1) = (k as f64 * h, (k + 1) as f64 * h);
            pose = pose.advanced(h, &coning(t0).2, &coning(t1).2);
            let (r, x, _) = coning(t1);
            let got = rotation_matrix(&pose.quaternion);
            for i in 0..3 {
                for j in 0..3 {
                    errors.0 = errors.0.max((got[i][j] - r[i][j]).abs());
                }
                errors.1 = errors.1.max((pose.position[i] - x[i]).abs());
            }
        }
        errors
    }

    #[test]
    fn changing_rates_about_changing_axes_turn_the_hub_to_fourth_order() {
        // The cubic Hermite interpolants of ω and v between the steps' ends (values and
        // derivatives) against the closed-form coning motion (the rotation about a turning
        // axis at a changing rate, the velocity turning and changing with it). Measured at
        // 0.1 s steps: 3.9e-7 in R and 1.3e-6 m in x, 16x smaller at 0.05 s (orders 4.00;
        // linear interpolants of the rates give second order). Bounds 3x.
        let (coarse, fine) = (coning_error(0.1), coning_error(0.05));
        let rates = ((coarse.0 / fine.0).log2(), (coarse.1 / fine.1).log2());
        println!(
            "coning: R {:.2e} and x {:.2e} at 0.1 s, {:.2e} and {:.2e} at 0.05 s, orders {rates:.2?}",
            coarse.0, coarse.1, fine.0, fine.1
        );
        assert!(coarse.0 < 1.2e-6 && coarse.1 < 4e-6, "{coarse:?}");
        assert!(rates.0 > 3.7 && rates.1 > 3.7, "orders {rates:?}");
    }
}
