//! Hub motion and the coefficients it gives the constant matrices.
//!
//! With W = skew(ω) and Q = skew(dω/dt) + skew(ω)² (docs/DERIVATION.md), the equation of motion is
//!
//!   m q̈ + c q̇ + k q = f,   m = M11 + M22 + M33,
//!   c = 2 Σ_ij W_ij M_ij,
//!   k = K + Σ_ij Q_ij M_ij + K_dyn,
//!   K_dyn = -α1 Kd1 - Q11 Kd1X - Q12 Kd1Y - α2 Kd2 - Q21 Kd2X - Q22 Kd2Y,
//!   f = -Σ_i (α_i Z_i + Q_i1 X_i + Q_i2 Y_i),
//!
//! where α = a0 is the acceleration of the hub point O. Every hub-motion term of c, k and f
//! comes from W, Q and α, so no term is typed by hand.

use crate::error::{Error, Result};
use crate::linalg::skew;
use serde::{Deserialize, Serialize};

/// Prescribed hub motion at one instant, body components.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct HubMotion {
    /// Angular velocity ω [rad/s].
    pub omega: [f64; 3],
    /// Angular acceleration dω/dt [rad/s²].
    pub domega: [f64; 3],
    /// Acceleration a0 of the hub point O [m/s²] (a0 − g to include gravity).
    pub accel: [f64; 3],
}

impl HubMotion {
    /// Spin at constant rate about body axis `axis` (0, 1, 2).
    pub fn spin(axis: usize, rate: f64) -> Self {
        let mut h = HubMotion::default();
        h.omega[axis] = rate;
        h
    }

    /// The paper's spin-up about a2: ω2(t) = (Ω/T)(t - (T/2π) sin(2πt/T)) for
    /// t ≤ T and Ω after, with dω2/dt its derivative.
    pub fn paper_spin_up(t: f64, period: f64, omega: f64) -> Self {
        use std::f64::consts::TAU;
        let (w, dw) = if t <= period {
            let phase = TAU * t / period;
            (
                omega / period * (t - period / TAU * phase.sin()),
                omega / period * (1.0 - phase.cos()),
            )
        } else {
            (omega, 0.0)
        };
        HubMotion {
            omega: [0.0, w, 0.0],
            domega: [0.0, dw, 0.0],
            accel: [0.0; 3],
        }
    }

    /// Time derivative of [`HubMotion::paper_spin_up`], as the rates of
    /// [`crate::Plate::set_rates`] (fmi2SetRealInputDerivatives): d/dt of ω and of dω/dt.
    pub fn paper_spin_up_rates(t: f64, period: f64, omega: f64) -> Self {
        use std::f64::consts::TAU;
        let now = Self::paper_spin_up(t, period, omega);
        let ddw = if t <= period {
            omega / period * TAU / period * (TAU * t / period).sin()
        } else {
            0.0
        };
        HubMotion {
            omega: now.domega,
            domega: [0.0, ddw, 0.0],
            accel: [0.0; 3],
        }
    }

    /// The nine input values in variable-table order (omega, domega, accel).
    pub fn as_array(&self) -> [f64; 9] {
        let mut a = [0.0; 9];
        a[..3].copy_from_slice(&self.omega);
        a[3..6].copy_from_slice(&self.domega);
        a[6..].copy_from_slice(&self.accel);
        a
    }

    /// Inverse of [`HubMotion::as_array`].
    pub fn from_array(a: &[f64; 9]) -> Self {
        HubMotion {
            omega: [a[0], a[1], a[2]],
            domega: [a[3], a[4], a[5]],
            accel: [a[6], a[7], a[8]],
        }
    }

    /// `self + rate · dt`, component-wise (linear input interpolation).
    pub fn advanced(&self, rate: &HubMotion, dt: f64) -> Self {
        let (a, r) = (self.as_array(), rate.as_array());
        let mut out = [0.0; 9];
        for i in 0..9 {
            out[i] = a[i] + r[i] * dt;
        }
        HubMotion::from_array(&out)
    }

    /// Refuses non-finite components, naming the input variable.
    pub fn validate(&self) -> Result<()> {
        const NAMES: [&str; 9] = [
            "omega_1", "omega_2", "omega_3", "domega_1", "domega_2", "domega_3", "accel_1",
            "accel_2", "accel_3",
        ];
        for (name, v) in NAMES.iter().zip(self.as_array()) {
            if !v.is_finite() {
                return Err(Error::InvalidInput { name, value: v });
            }
        }
        Ok(())
    }

    /// skew(ω): W x = ω × x.
    pub fn w(&self) -> [[f64; 3]; 3] {
        skew(&self.omega)
    }

    /// Q = skew(dω/dt) + skew(ω)²: the rigid acceleration field is a0(p) = α + Q p.
    pub fn q(&self) -> [[f64; 3]; 3] {
        let w = skew(&self.omega);
        let mut q = skew(&self.domega);
        for i in 0..3 {
            for j in 0..3 {
                q[i][j] += (0..3).map(|k| w[i][k] * w[k][j]).sum::<f64>();
            }
        }
        q
    }

    /// Coefficients of the six dynamic-stiffness matrices [Kd1, Kd1X, Kd1Y, Kd2, Kd2X, Kd2Y].
    pub fn kd_coefficients(&self) -> [f64; 6] {
        self.terms().kd_coefficients()
    }

    /// W, Q and α: every hub term of c, k and f is linear in them.
    pub fn terms(&self) -> HubTerms {
        HubTerms {
            w: self.w(),
            q: self.q(),
            alpha: self.accel,
        }
    }

    /// The derivative of [`HubMotion::terms`] at `self` along the change `d` of the motion:
    /// δW = skew(δω), δQ = skew(δdω) + skew(δω) skew(ω) + skew(ω) skew(δω), δα = δa0. Exact
    /// (W and α are linear in the motion, Q quadratic).
    pub fn terms_tangent(&self, d: &HubMotion) -> HubTerms {
        let (w, dw) = (skew(&self.omega), skew(&d.omega));
        let mut q = skew(&d.domega);
        for i in 0..3 {
            for j in 0..3 {
                q[i][j] += (0..3)
                    .map(|k| dw[i][k] * w[k][j] + w[i][k] * dw[k][j])
                    .sum::<f64>();
            }
        }
        HubTerms {
            w: dw,
            q,
            alpha: d.accel,
        }
    }
}

/// The coefficients the hub motion gives the constant matrices (module docs): W = skew(ω),
/// Q = skew(dω) + skew(ω)², α = a0. c, k − K − m and f are linear in (W, Q, α), so the same
/// formulas applied to a [`HubMotion::terms_tangent`] give their exact derivatives.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct HubTerms {
    pub w: [[f64; 3]; 3],
    pub q: [[f64; 3]; 3],
    pub alpha: [f64; 3],
}

impl HubTerms {
    /// self − other: the change of the terms (the operators are linear in them, so their
    /// change is the operators of the change).
    pub fn minus(&self, other: &HubTerms) -> HubTerms {
        let sub3 = |a: [f64; 3], b: [f64; 3]| std::array::from_fn(|i| a[i] - b[i]);
        HubTerms {
            w: std::array::from_fn(|i| sub3(self.w[i], other.w[i])),
            q: std::array::from_fn(|i| sub3(self.q[i], other.q[i])),
            alpha: sub3(self.alpha, other.alpha),
        }
    }

    /// Coefficients of the six dynamic-stiffness matrices [Kd1, Kd1X, Kd1Y, Kd2, Kd2X, Kd2Y]:
    /// [-α1, -Q11, -Q12, -α2, -Q21, -Q22].
    pub fn kd_coefficients(&self) -> [f64; 6] {
        let (q, a) = (self.q, self.alpha);
        [-a[0], -q[0][0], -q[0][1], -a[1], -q[1][0], -q[1][1]]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::cross;

    #[test]
    fn q_is_the_rigid_acceleration_operator() {
        // a0(p) = dω×p + ω×(ω×p) for a general motion.
        let h = HubMotion {
            omega: [0.3, -1.2, 2.0],
            domega: [0.7, 0.1, -0.4],
            accel: [0.0; 3],
        };
        let p = [0.4, -0.25, 0.1];
        let q = h.q();
        let qp: Vec<f64> = (0..3)
            .map(|i| (0..3).map(|j| q[i][j] * p[j]).sum())
            .collect();
        let expected = {
            let a = cross(&h.domega, &p);
            let b = cross(&h.omega, &cross(&h.omega, &p));
            [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
        };
        for i in 0..3 {
            assert!((qp[i] - expected[i]).abs() < 1e-14);
        }
        // The coefficients as docs/DERIVATION.md gives them: Q12 = -dω3 + ω1ω2, Q21 = dω3 + ω1ω2.
        let (w, dw) = (h.omega, h.domega);
        assert!((q[0][1] - (-dw[2] + w[0] * w[1])).abs() < 1e-14);
        assert!((q[1][0] - (dw[2] + w[0] * w[1])).abs() < 1e-14);
        assert!((q[1][1] + (w[0] * w[0] + w[2] * w[2])).abs() < 1e-14);
    }

    #[test]
    fn paper_spin_up_is_smooth_and_reaches_omega() {
        // dω2 is the derivative of ω2 (central difference), ω2(T) = Ω, both continuous at T.
        let (period, omega) = (5.0, 20.0);
        for &t in &[0.3, 1.7, 2.5, 4.9] {
            let e = 1e-6;
            let (a, b) = (
                HubMotion::paper_spin_up(t - e, period, omega),
                HubMotion::paper_spin_up(t + e, period, omega),
            );
            let fd = (b.omega[1] - a.omega[1]) / (2.0 * e);
            assert!((fd - HubMotion::paper_spin_up(t, period, omega).domega[1]).abs() < 1e-6);
        }
        for &t in &[0.3, 1.7, 2.5, 4.9, 6.0] {
            let e = 1e-6;
            let (a, b) = (
                HubMotion::paper_spin_up(t - e, period, omega),
                HubMotion::paper_spin_up(t + e, period, omega),
            );
            let rate = HubMotion::paper_spin_up_rates(t, period, omega);
            let fd = (b.domega[1] - a.domega[1]) / (2.0 * e);
            assert!(
                (fd - rate.domega[1]).abs() < 1e-6,
                "t = {t}: {fd} vs {rate:?}"
            );
            assert_eq!(
                rate.omega,
                HubMotion::paper_spin_up(t, period, omega).domega
            );
        }
        let at_t = HubMotion::paper_spin_up(period, period, omega);
        assert!((at_t.omega[1] - omega).abs() < 1e-12 && at_t.domega[1].abs() < 1e-12);
        assert_eq!(HubMotion::paper_spin_up(7.0, period, omega).omega[1], omega);
    }

    #[test]
    fn the_terms_tangent_is_the_derivative_of_the_terms() {
        // Q is quadratic in the motion, so a central difference is exact up to round-off.
        let h = HubMotion {
            omega: [0.3, -1.2, 2.0],
            domega: [0.7, 0.1, -0.4],
            accel: [0.2, -0.5, 0.9],
        };
        let d = HubMotion {
            omega: [-0.4, 0.25, 0.6],
            domega: [0.3, -0.8, 0.5],
            accel: [1.1, 0.4, -0.3],
        };
        let e = 1e-3;
        let (plus, minus) = (h.advanced(&d, e).terms(), h.advanced(&d, -e).terms());
        let t = h.terms_tangent(&d);
        for i in 0..3 {
            for j in 0..3 {
                let fd = (plus.q[i][j] - minus.q[i][j]) / (2.0 * e);
                assert!(
                    (t.q[i][j] - fd).abs() < 1e-12,
                    "Q{i}{j}: {} vs {fd}",
                    t.q[i][j]
                );
                let fd = (plus.w[i][j] - minus.w[i][j]) / (2.0 * e);
                assert!((t.w[i][j] - fd).abs() < 1e-12);
            }
            assert!((t.alpha[i] - (plus.alpha[i] - minus.alpha[i]) / (2.0 * e)).abs() < 1e-12);
        }
    }

    #[test]
    fn non_finite_inputs_are_named() {
        let mut h = HubMotion::default();
        h.domega[1] = f64::NAN;
        assert!(h.validate().unwrap_err().to_string().contains("domega_2"));
    }
}
