//! The factorization of a constant mass matrix, chosen by its structure: diagonal, dense,
//! envelope or sparse Cholesky.

use super::*;
use crate::error::{Error, Result};
use crate::linalg::Pattern;

/// The factor of the constant mass matrix, by its structure: diagonal (the reduced-order
/// variant's basis is M-orthonormal, so its mass is the identity up to dropped round-off),
/// dense below [`DENSE_MAX`] unknowns, envelope Cholesky up to [`BANDED_MAX`], else sparse
/// Cholesky on its own pattern.
#[derive(Clone, Debug)]
pub enum MassFactor {
    /// 1 / m_ii.
    Diagonal(Vec<f64>),
    Dense(DenseLu),
    Envelope(EnvelopeLlt),
    Sparse(Box<SparseLlt>),
}

impl MassFactor {
    pub fn new(pattern: &Pattern, values: &[f64]) -> Result<Self> {
        let n = pattern.n;
        let diagonal = (0..n).all(|j| {
            pattern.col_ptr[j + 1] - pattern.col_ptr[j] == 1
                && pattern.row_idx[pattern.col_ptr[j]] == j
        });
        if diagonal {
            if values.iter().any(|&m| !(m > 0.0 && m.is_finite())) {
                return Err(Error::Singular(
                    "mass matrix: a diagonal entry is not positive".into(),
                ));
            }
            return Ok(MassFactor::Diagonal(
                values.iter().map(|m| 1.0 / m).collect(),
            ));
        }
        Ok(if n <= DENSE_MAX {
            let mut lu = DenseLu::new(pattern);
            lu.refactor(values)?;
            MassFactor::Dense(lu)
        } else if n <= BANDED_MAX {
            MassFactor::Envelope(EnvelopeLlt::new(pattern, values)?)
        } else {
            MassFactor::Sparse(Box::new(SparseLlt::new(pattern, values)?))
        })
    }

    /// x ← M⁻¹ x.
    pub fn solve_in_place(&mut self, x: &mut [f64]) {
        match self {
            MassFactor::Diagonal(inverse) => {
                for (xi, w) in x.iter_mut().zip(inverse.iter()) {
                    *xi *= w;
                }
            }
            MassFactor::Dense(lu) => lu.solve_in_place(x),
            MassFactor::Envelope(llt) => llt.solve_in_place(x),
            MassFactor::Sparse(llt) => llt.solve_in_place(x),
        }
    }
}
