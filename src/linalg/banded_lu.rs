//! Banded LU with partial pivoting for the effective matrices of the medium meshes.

use super::*;
use crate::error::{Error, Result};
use crate::linalg::Pattern;

/// Banded LU with partial pivoting (the elimination of LAPACK's dgbtrf, by rows): the plate's
/// DOFs are numbered across the width first, so every coupling of the effective matrix lies
/// within `kl` = `ku` of the diagonal (34 on 8×4, 54 on 16×8: about 5 (n_y + 2)). Row i is
/// stored from column i - kl to i + ku + kl, the extra kl for the fill of the row exchanges;
/// the multipliers of column k go to a contiguous row of their own, so the forward solve reads
/// them in order. A solve is n (2 kl + ku) multiply-adds over contiguous slices, with none of
/// a sparse solver's per-supernode set-up.
#[derive(Clone, Debug)]
pub struct BandedLu {
    pattern: Pattern,
    kl: usize,
    ku: usize,
    /// Row width, 2 kl + ku + 1; entry (i, j) at `rows[i * width + j + kl - i]`.
    width: usize,
    rows: Vec<f64>,
    /// Column k's multipliers l_ik, i = k+1..=k+kl, at `multipliers[k * kl + i - k - 1]`.
    multipliers: Vec<f64>,
    pivots: Vec<usize>,
    factored: bool,
}

impl BandedLu {
    pub fn new(pattern: &Pattern) -> Self {
        let (kl, ku) = bandwidths(pattern);
        let n = pattern.n;
        let width = 2 * kl + ku + 1;
        BandedLu {
            pattern: pattern.clone(),
            kl,
            ku,
            width,
            rows: vec![0.0; n * width],
            multipliers: vec![0.0; n * kl],
            pivots: vec![0; n],
            factored: false,
        }
    }

    /// (lower, upper) bandwidths of the pattern.
    pub fn bandwidths(&self) -> (usize, usize) {
        (self.kl, self.ku)
    }

    /// Where entry (i, j), i - kl ≤ j ≤ i + ku + kl, is stored; the row runs on contiguously.
    fn position(&self, i: usize, j: usize) -> usize {
        i * self.width + j + self.kl - i
    }

    pub fn refactor(&mut self, values: &[f64]) -> Result<()> {
        self.factored = false;
        refuse_non_finite(values)?;
        let (n, kl, w) = (self.pattern.n, self.kl, self.width);
        self.rows.fill(0.0);
        let p = &self.pattern;
        for j in 0..n {
            for q in p.col_ptr[j]..p.col_ptr[j + 1] {
                let i = p.row_idx[q];
                let at = self.position(i, j);
                self.rows[at] = values[q];
            }
        }
        for k in 0..n {
            let last = (k + kl).min(n - 1);
            let at = |i: usize| self.position(i, k);
            let pivot = (k..=last)
                .max_by(|&a, &b| self.rows[at(a)].abs().total_cmp(&self.rows[at(b)].abs()))
                .expect("a non-empty range");
            let diag = self.rows[at(pivot)];
            if diag == 0.0 {
                return Err(Error::Singular("banded LU: zero pivot".into()));
            }
            self.pivots[k] = pivot;
            // Columns k..=k+ku+kl of rows k and pivot, both stored there.
            let len = (w - kl).min(n - k);
            if pivot != k {
                let (a, b) = (self.position(k, k), self.position(pivot, k));
                let (head, tail) = self.rows.split_at_mut(b);
                head[a..a + len].swap_with_slice(&mut tail[..len]);
            }
            let pivot_row = self.position(k, k);
            for i in k + 1..=last {
                let row = self.position(i, k);
                let l = self.rows[row] / diag;
                self.multipliers[k * kl + i - k - 1] = l;
                if l != 0.0 {
                    let (head, tail) = self.rows.split_at_mut(row);
                    let source = &head[pivot_row + 1..pivot_row + len];
                    for (x, u) in tail[1..len].iter_mut().zip(source) {
                        *x -= l * u;
                    }
                }
            }
        }
        self.factored = true;
        Ok(())
    }

    /// x ← A⁻¹ x.
    pub fn solve_in_place(&mut self, x: &mut [f64]) {
        assert!(self.factored, "solve before factorization");
        #[cfg(target_arch = "x86_64")]
        if has_avx2() {
            // SAFETY: the CPU has AVX2.
            #[allow(unsafe_code)]
            return unsafe { self.solve_by_rows_avx2(x) };
        }
        self.solve_by_rows(x)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn solve_by_rows_avx2(&self, x: &mut [f64]) {
        self.solve_by_rows(x)
    }

    #[inline(always)]
    fn solve_by_rows(&self, x: &mut [f64]) {
        let (n, kl, w) = (self.pattern.n, self.kl, self.width);
        for k in 0..n {
            x.swap(k, self.pivots[k]);
            let xk = x[k];
            let last = (k + kl).min(n - 1);
            let l = &self.multipliers[k * kl..k * kl + last - k];
            for (xi, l) in x[k + 1..=last].iter_mut().zip(l) {
                *xi -= l * xk;
            }
        }
        for i in (0..n).rev() {
            let len = (w - kl).min(n - i);
            let row = self.position(i, i);
            let u = &self.rows[row..row + len];
            let sum = dot4(&u[1..], &x[i + 1..i + len]);
            x[i] = (x[i] - sum) / u[0];
        }
    }
}

/// (lower, upper) bandwidths: the largest i - j and j - i of an entry (i, j).
fn bandwidths(pattern: &Pattern) -> (usize, usize) {
    let (mut kl, mut ku) = (0, 0);
    for j in 0..pattern.n {
        for &i in &pattern.row_idx[pattern.col_ptr[j]..pattern.col_ptr[j + 1]] {
            kl = kl.max(i.saturating_sub(j));
            ku = ku.max(j.saturating_sub(i));
        }
    }
    (kl, ku)
}
