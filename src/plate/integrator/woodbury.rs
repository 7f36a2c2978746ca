//! Solves with the effective matrix when the modal damping has a low-rank part (the finite
//! elements', `crate::plate::modal_damping`): S = S_p + s U W Uᵀ, S_p on the sparse pattern
//! (factored), s the damping's weight in S (γh), U = M Φ_p, W = diag(w). By the Woodbury
//! identity, with Z = S_p⁻¹ U and the p × p capacitance matrix I + s W Uᵀ Z,
//!
//!   S⁻¹ b = x₀ − Y Uᵀ x₀,   x₀ = S_p⁻¹ b,   Y = Z (I + s W Uᵀ Z)⁻¹ s W,
//!
//! so a solve costs the sparse one and 2np multiply-adds, and a factorization p more sparse
//! solves (for Z) and a p × p inverse. The capacitance matrix is I plus γh w_k/(μ + …) ≪ 1 on
//! the damped modes, as well conditioned as it gets.

use crate::error::{Error, Result};
use crate::linalg::{EffectiveLu, dot};
use crate::plate::modal_damping::{LowRank, columns_dot_into, columns_mul_add_into};
use crate::plate::system::System;
use nalgebra::DMatrix;

#[derive(Clone, Debug)]
pub(super) struct Woodbury {
    /// Y by columns.
    y: Vec<Vec<f64>>,
    /// Scratch: Uᵀ x₀.
    t: Vec<f64>,
}

impl Woodbury {
    /// Y for the factors `lu` of S_p and the weight `s` of the damping in S.
    pub(super) fn new(low: &LowRank, s: f64, lu: &mut EffectiveLu) -> Result<Self> {
        let p = low.rank();
        let z: Vec<Vec<f64>> = low
            .columns
            .iter()
            .map(|u| {
                let mut x = u.clone();
                lu.solve_in_place(&mut x);
                x
            })
            .collect();
        let capacitance = DMatrix::from_fn(p, p, |i, j| {
            let identity = if i == j { 1.0 } else { 0.0 };
            identity + s * low.weights[i] * dot(&low.columns[i], &z[j])
        });
        let inverse = capacitance.try_inverse().ok_or_else(|| {
            Error::Singular("the effective matrix with the modal damping is singular".into())
        })?;
        let n = low.columns.first().map_or(0, Vec::len);
        let y = (0..p)
            .map(|j| {
                let mut column = vec![0.0; n];
                for (i, zi) in z.iter().enumerate() {
                    let g = inverse[(i, j)] * s * low.weights[j];
                    for (c, v) in column.iter_mut().zip(zi) {
                        *c += g * v;
                    }
                }
                column
            })
            .collect();
        Ok(Woodbury { y, t: vec![0.0; p] })
    }

    /// x₀ = S_p⁻¹ b in `x` becomes S⁻¹ b.
    pub(super) fn correct(&mut self, low: &LowRank, x: &mut [f64]) {
        columns_dot_into(&low.columns, x, &mut self.t);
        self.t.iter_mut().for_each(|t| *t = -*t);
        columns_mul_add_into(&self.y, &self.t, x);
    }
}

/// The factors of the effective matrix: the LU of its part on the pattern and, with a
/// low-rank modal damping, the Woodbury correction for the rest.
#[derive(Clone, Debug)]
pub(super) struct EffectiveFactors {
    lu: EffectiveLu,
    woodbury: Option<Woodbury>,
}

impl EffectiveFactors {
    pub(super) fn new(lu: EffectiveLu) -> Self {
        EffectiveFactors { lu, woodbury: None }
    }

    /// Factors S_p with the values `values` on the pattern, and the low-rank damping of `sys`
    /// with the weight `s` in S.
    pub(super) fn refactor(&mut self, sys: &System, values: &[f64], s: f64) -> Result<()> {
        self.woodbury = None;
        self.lu.refactor(values)?;
        if let Some(low) = sys.low_rank_damping() {
            self.woodbury = Some(Woodbury::new(low, s, &mut self.lu)?);
        }
        Ok(())
    }

    /// x = S⁻¹ x.
    pub(super) fn solve_in_place(&mut self, sys: &System, x: &mut [f64]) {
        self.lu.solve_in_place(x);
        if let (Some(w), Some(low)) = (&mut self.woodbury, sys.low_rank_damping()) {
            w.correct(low, x);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::damped_system;
    use super::*;
    use crate::plate::hub::HubMotion;
    use crate::plate::integrator::Scheme;
    use crate::plate::system::MODAL_DAMPING;
    use nalgebra::DVector;

    #[test]
    fn the_woodbury_solve_is_a_dense_solve_of_the_whole_effective_matrix() {
        // S at a spinning, accelerating hub for h = 10 ms and 1 ms, against the dense LU of
        // the whole S (its low-rank part included) of nalgebra.
        let sys = damped_system();
        let hub = HubMotion {
            omega: [0.4, 3.0, -0.7],
            domega: [0.2, 1.5, 0.1],
            accel: [0.3, -0.2, 0.5],
        };
        for h in [0.01, 0.001] {
            let op = Scheme::new(0.7).effective_op(h);
            let c = sys.coefficients(&hub, op);
            let mut values = vec![0.0; sys.pattern().nnz()];
            sys.assemble_coefficients_into(&c, &mut values);
            let mut factors =
                EffectiveFactors::new(EffectiveLu::for_pattern(sys.pattern()).unwrap());
            factors.refactor(&sys, &values, c[MODAL_DAMPING]).unwrap();
            let n = sys.n();
            let b: Vec<f64> = (0..n).map(|i| ((i * 7) % 13) as f64 - 6.0).collect();
            let mut x = b.clone();
            factors.solve_in_place(&sys, &mut x);
            let dense = sys.dense_operator(&hub, op);
            let expected = dense.lu().solve(&DVector::from_vec(b)).unwrap();
            let error = (DVector::from_vec(x) - &expected).amax() / expected.amax();
            println!("h = {h}: Woodbury against dense {error:.1e}");
            assert!(error < 1e-11, "{error:e}");
        }
    }
}
