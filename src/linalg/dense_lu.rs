//! Dense LU with partial pivoting, kept as its inverse for the small systems (the reduced
//! model, the coarsest meshes).

use super::*;
use crate::error::{Error, Result};
use crate::linalg::Pattern;
use nalgebra::DMatrix;

/// Dense LU with partial pivoting of a matrix given on a [`Pattern`], for systems small enough
/// that the factors' fill does not matter, kept as the inverse it gives. nalgebra's elimination
/// steps (`gauss_step`, the pivot search and row swaps of its `LU::new`) applied in place to a
/// matrix allocated once, then the n solves with the unit vectors: a refactorization costs
/// n³ multiply-adds instead of n³/3, and a solve is one product with contiguous rows instead of
/// two chains of triangular sweeps, and refactorizations are rare beside solves. faer's dense
/// LU's set-up per solve costs more than the whole solve of a 15 × 15 system
/// (docs/DECISIONS.md). The residual of a solve by the inverse is within a
/// small multiple of the LU's (cond(A)·ε either way); the refinement sweeps that use it
/// measure their own contraction.
#[derive(Clone, Debug)]
pub struct DenseLu {
    pattern: Pattern,
    factors: DMatrix<f64>,
    /// The row swaps (i, pivot row) of the elimination, in order.
    swaps: Vec<(usize, usize)>,
    /// A⁻¹ by rows.
    inverse: Vec<f64>,
    /// The right-hand side while its solution is formed.
    rhs: Vec<f64>,
    factored: bool,
}

impl DenseLu {
    pub fn new(pattern: &Pattern) -> Self {
        let n = pattern.n;
        DenseLu {
            pattern: pattern.clone(),
            factors: DMatrix::zeros(n, n),
            swaps: Vec::with_capacity(n),
            inverse: vec![0.0; n * n],
            rhs: vec![0.0; n],
            factored: false,
        }
    }

    /// Factors the matrix with `values` on the pattern; refuses a singular or non-finite one.
    pub fn refactor(&mut self, values: &[f64]) -> Result<()> {
        self.factored = false;
        refuse_non_finite(values)?;
        let (p, a) = (&self.pattern, &mut self.factors);
        a.fill(0.0);
        for j in 0..p.n {
            for q in p.col_ptr[j]..p.col_ptr[j + 1] {
                a[(p.row_idx[q], j)] = values[q];
            }
        }
        self.swaps.clear();
        for i in 0..p.n {
            let pivot = a.view_range(i.., i).icamax() + i;
            let diag = a[(pivot, i)];
            if diag == 0.0 {
                return Err(Error::Singular("dense LU: zero pivot".into()));
            }
            if pivot != i {
                self.swaps.push((i, pivot));
                a.columns_range_mut(..i).swap_rows(i, pivot);
                nalgebra::linalg::gauss_step_swap(a, diag, i, pivot);
            } else {
                nalgebra::linalg::gauss_step(a, diag, i);
            }
        }
        let n = p.n;
        let mut column = vec![0.0; n];
        for j in 0..n {
            column.fill(0.0);
            column[j] = 1.0;
            self.solve_by_factors(&mut column);
            for (i, &c) in column.iter().enumerate() {
                self.inverse[i * n + j] = c;
            }
        }
        self.factored = true;
        Ok(())
    }

    /// x ← A⁻¹ x by the factors: the row swaps, L y = x (unit diagonal), U z = y, as column
    /// sweeps over the column-major factors.
    fn solve_by_factors(&self, x: &mut [f64]) {
        for &(i, pivot) in &self.swaps {
            x.swap(i, pivot);
        }
        let n = x.len();
        let a = self.factors.as_slice();
        for j in 0..n {
            let (head, tail) = x.split_at_mut(j + 1);
            let xj = head[j];
            for (xi, l) in tail.iter_mut().zip(&a[j * n + j + 1..(j + 1) * n]) {
                *xi -= l * xj;
            }
        }
        for j in (0..n).rev() {
            let (head, tail) = x.split_at_mut(j);
            let xj = tail[0] / a[j * n + j];
            tail[0] = xj;
            for (xi, u) in head.iter_mut().zip(&a[j * n..j * n + j]) {
                *xi -= u * xj;
            }
        }
    }

    /// x ← A⁻¹ x.
    pub fn solve_in_place(&mut self, x: &mut [f64]) {
        assert!(self.factored, "solve before factorization");
        self.rhs.copy_from_slice(x);
        let n = x.len();
        for (xi, row) in x.iter_mut().zip(self.inverse.chunks_exact(n)) {
            *xi = dot4(row, &self.rhs);
        }
    }
}
