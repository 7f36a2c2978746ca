//! Cholesky factorization by envelope (profile) of a symmetric positive definite matrix whose
//! unknowns come in interleaved components (the mass matrix up to `BANDED_MAX` unknowns).

use super::*;
use crate::error::{Error, Result};
use crate::linalg::Pattern;

/// Envelope (profile) Cholesky LLᵀ of a symmetric positive definite matrix: the unknowns are
/// grouped by the connected components of the matrix's graph (the plate's mass has three, the
/// s, r and bending DOFs), keeping their order within a component, and row i of L is stored
/// contiguously from its first non-zero column to the diagonal (the envelope, which the factor
/// fills). A solve is a dot product per row forward and an axpy per row backward over
/// contiguous slices, with none of a sparse solver's per-column set-up (docs/DECISIONS.md).
#[derive(Clone, Debug)]
pub struct EnvelopeLlt {
    /// `order[k]`: the original index of the k-th unknown of the grouped order.
    order: Vec<usize>,
    /// Row k of L covers columns `first[k]..=k`, stored from `start[k]` on.
    first: Vec<usize>,
    start: Vec<usize>,
    pub(super) factor: Vec<f64>,
    /// The right-hand side in the grouped order.
    work: Vec<f64>,
}

impl EnvelopeLlt {
    /// Factors the matrix with `values` on `pattern` (both triangles stored; the lower is read).
    pub fn new(pattern: &Pattern, values: &[f64]) -> Result<Self> {
        let n = pattern.n;
        let order = grouped_by_components(pattern);
        let mut rank = vec![0; n];
        for (k, &i) in order.iter().enumerate() {
            rank[i] = k;
        }
        let mut first: Vec<usize> = (0..n).collect();
        for j in 0..n {
            for &i in &pattern.row_idx[pattern.col_ptr[j]..pattern.col_ptr[j + 1]] {
                let (r, c) = (rank[i].max(rank[j]), rank[i].min(rank[j]));
                first[r] = first[r].min(c);
            }
        }
        let mut start = Vec::with_capacity(n + 1);
        start.push(0);
        for k in 0..n {
            start.push(start[k] + k + 1 - first[k]);
        }
        let mut lu = EnvelopeLlt {
            order,
            factor: vec![0.0; start[n]],
            first,
            start,
            work: vec![0.0; n],
        };
        for j in 0..n {
            for q in pattern.col_ptr[j]..pattern.col_ptr[j + 1] {
                let (r, c) = (rank[pattern.row_idx[q]], rank[j]);
                if c <= r {
                    let at = lu.start[r] + c - lu.first[r];
                    lu.factor[at] = values[q];
                }
            }
        }
        lu.factorize()?;
        Ok(lu)
    }

    /// Row k of L, columns `first[k]..=k`.
    fn row(&self, k: usize) -> &[f64] {
        &self.factor[self.start[k]..self.start[k + 1]]
    }

    /// In place, row by row: l_kj = (a_kj − Σ l_ki l_ji) / l_jj over the rows' common
    /// envelope, l_kk = sqrt(a_kk − Σ l_ki²).
    fn factorize(&mut self) -> Result<()> {
        for k in 0..self.first.len() {
            let fk = self.first[k];
            let (before, rest) = self.factor.split_at_mut(self.start[k]);
            let row_k = &mut rest[..k + 1 - fk];
            for j in fk..=k {
                let (fj, lo) = (self.first[j], self.first[j].max(fk));
                let sum = if j < k {
                    let row_j = &before[self.start[j]..self.start[j + 1]];
                    dot4(&row_k[lo - fk..j - fk], &row_j[lo - fj..j - fj])
                } else {
                    dot4(&row_k[..k - fk], &row_k[..k - fk])
                };
                let a = row_k[j - fk] - sum;
                row_k[j - fk] = if j < k {
                    a / before[self.start[j + 1] - 1]
                } else if a > 0.0 && a.is_finite() {
                    a.sqrt()
                } else {
                    return Err(Error::Singular(
                        "envelope Cholesky: the matrix is not positive definite".into(),
                    ));
                };
            }
        }
        Ok(())
    }

    /// x ← A⁻¹ x.
    pub fn solve_in_place(&mut self, x: &mut [f64]) {
        let mut y = std::mem::take(&mut self.work);
        #[cfg(target_arch = "x86_64")]
        if has_avx2() {
            // SAFETY: the CPU has AVX2.
            #[allow(unsafe_code)]
            unsafe {
                self.solve_grouped_avx2(x, &mut y)
            };
            self.work = y;
            return;
        }
        self.solve_grouped(x, &mut y);
        self.work = y;
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn solve_grouped_avx2(&self, x: &mut [f64], y: &mut [f64]) {
        self.solve_grouped(x, y)
    }

    /// x ← A⁻¹ x with `y` as the grouped right-hand side.
    #[inline(always)]
    fn solve_grouped(&self, x: &mut [f64], y: &mut [f64]) {
        let n = x.len();
        for (yk, &i) in y.iter_mut().zip(&self.order) {
            *yk = x[i];
        }
        for k in 0..n {
            let (row, f) = (self.row(k), self.first[k]);
            let (off, diag) = row.split_at(row.len() - 1);
            y[k] = (y[k] - dot4(off, &y[f..k])) / diag[0];
        }
        for k in (0..n).rev() {
            let (row, f) = (self.row(k), self.first[k]);
            let (off, diag) = row.split_at(row.len() - 1);
            let yk = y[k] / diag[0];
            y[k] = yk;
            for (yj, l) in y[f..k].iter_mut().zip(off) {
                *yj -= l * yk;
            }
        }
        for (yk, &i) in y.iter().zip(&self.order) {
            x[i] = *yk;
        }
    }
}

/// The unknowns ordered by the connected component of the pattern's graph they belong to
/// (components by their smallest unknown), in their own order within a component.
fn grouped_by_components(pattern: &Pattern) -> Vec<usize> {
    let n = pattern.n;
    let mut component = vec![usize::MAX; n];
    let mut stack = Vec::new();
    for seed in 0..n {
        if component[seed] != usize::MAX {
            continue;
        }
        component[seed] = seed;
        stack.push(seed);
        while let Some(j) = stack.pop() {
            for &i in &pattern.row_idx[pattern.col_ptr[j]..pattern.col_ptr[j + 1]] {
                if component[i] == usize::MAX {
                    component[i] = seed;
                    stack.push(i);
                }
            }
        }
    }
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by_key(|&i| (component[i], i));
    order
}
