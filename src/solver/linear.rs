//! Sparse LU on the fixed pattern of the plate (faer): the symbolic analysis (COLAMD ordering,
//! elimination structure) is done once; numeric refactorizations and solves reuse it and work
//! in buffers owned here, so neither allocates after construction. The constant, symmetric
//! positive definite mass matrix gets a Cholesky factorization instead: by envelope up to
//! [`BANDED_MAX`] unknowns ([`EnvelopeLlt`]), sparse beyond ([`SparseLlt`]). The band and
//! envelope solves are also compiled for AVX2, used when the CPU has it.
//! Small systems (the reduced-order variant, the coarsest meshes) are factored dense
//! ([`DenseLu`]): below [`DENSE_MAX`] unknowns a dense solve costs less than the sparse
//! solver's bookkeeping; up to [`BANDED_MAX`] banded ([`BandedLu`]); [`EffectiveLu`] picks.

use crate::discrete::Pattern;
use crate::error::{Error, Result};
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::lu::partial_pivoting::factor::PartialPivLuParams;
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::linalg::cholesky::{
    CholeskySymbolicParams, LltRef, SymbolicCholesky, SymmetricOrdering,
    factorize_symbolic_cholesky,
};
use faer::sparse::linalg::lu::{LuSymbolicParams, NumericLu, SymbolicLu, factorize_symbolic_lu};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Conj, MatMut, Par, Side, Spec};
use nalgebra::DMatrix;

pub struct SparseLu {
    pattern: Pattern,
    symbolic: SymbolicLu<usize>,
    numeric: NumericLu<usize, f64>,
    factor_scratch: MemBuffer,
    solve_scratch: MemBuffer,
    factored: bool,
}

impl Clone for SparseLu {
    /// A clone keeps the symbolic analysis but must be refactored before it solves.
    fn clone(&self) -> Self {
        let mut lu = SparseLu::new(&self.pattern).expect("pattern analysed before");
        lu.factored = false;
        lu
    }
}

impl std::fmt::Debug for SparseLu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SparseLu")
            .field("n", &self.pattern.n)
            .field("factored", &self.factored)
            .finish()
    }
}

impl SparseLu {
    /// Symbolic analysis of `pattern`. The supernodal factorization is forced: on the plate's
    /// banded patterns it refactors 4-6× and solves 1.3-2.5× faster than the simplicial one
    /// faer picks by default (measured on 8×4 to 32×16 meshes, see benches/).
    pub fn new(pattern: &Pattern) -> Result<Self> {
        Self::with_threshold(pattern, SupernodalThreshold::FORCE_SUPERNODAL)
    }

    /// Symbolic analysis with an explicit choice of simplicial or supernodal factorization.
    pub fn with_threshold(pattern: &Pattern, threshold: SupernodalThreshold) -> Result<Self> {
        let params = LuSymbolicParams {
            supernodal_flop_ratio_threshold: threshold,
            ..Default::default()
        };
        let symbolic = factorize_symbolic_lu(symbolic_ref(pattern), params)
            .map_err(|e| Error::Singular(format!("symbolic LU failed: {e:?}")))?;
        let params: Spec<PartialPivLuParams, f64> = Default::default();
        let factor_scratch =
            MemBuffer::new(symbolic.factorize_numeric_lu_scratch::<f64>(Par::Seq, params));
        let solve_scratch = MemBuffer::new(symbolic.solve_in_place_scratch::<f64>(1, Par::Seq));
        Ok(SparseLu {
            pattern: pattern.clone(),
            symbolic,
            numeric: NumericLu::new(),
            factor_scratch,
            solve_scratch,
            factored: false,
        })
    }

    /// Numeric factorization of the matrix with `values` on the pattern.
    pub fn refactor(&mut self, values: &[f64]) -> Result<()> {
        self.factored = false;
        refuse_non_finite(values)?;
        let a = SparseColMatRef::new(symbolic_ref(&self.pattern), values);
        self.symbolic
            .factorize_numeric_lu(
                &mut self.numeric,
                a,
                Par::Seq,
                MemStack::new(&mut self.factor_scratch),
                Default::default(),
            )
            .map_err(|e| Error::Singular(format!("numeric LU failed: {e:?}")))?;
        self.factored = true;
        Ok(())
    }

    pub fn is_factored(&self) -> bool {
        self.factored
    }

    /// x ← A⁻¹ x.
    pub fn solve_in_place(&mut self, x: &mut [f64]) {
        assert!(self.factored, "solve before factorization");
        let lu = faer::sparse::linalg::lu::LuRef::new_unchecked(&self.symbolic, &self.numeric);
        let n = x.len();
        let rhs = MatMut::from_column_major_slice_mut(x, n, 1);
        lu.solve_in_place_with_conj(
            Conj::No,
            rhs,
            Par::Seq,
            MemStack::new(&mut self.solve_scratch),
        );
    }
}

/// Sparse Cholesky LLᵀ of a symmetric positive definite matrix, factored once (AMD ordering):
/// a solve reads L twice, and L has the fill of the matrix's own pattern, not the larger one of
/// AᵀA that a partial-pivoting LU must provide for.
pub struct SparseLlt {
    /// The matrix, kept to build a clone (faer's symbolic Cholesky is not `Clone`).
    pattern: Pattern,
    matrix: Vec<f64>,
    symbolic: SymbolicCholesky<usize>,
    values: Vec<f64>,
    solve_scratch: MemBuffer,
}

impl std::fmt::Debug for SparseLlt {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SparseLlt")
            .field("n", &self.symbolic.nrows())
            .finish()
    }
}

impl Clone for SparseLlt {
    fn clone(&self) -> Self {
        SparseLlt::new(&self.pattern, &self.matrix).expect("factored before")
    }
}

impl SparseLlt {
    /// Factors the matrix with `values` on `pattern` (both triangles stored; the lower is read).
    pub fn new(pattern: &Pattern, values: &[f64]) -> Result<Self> {
        let structure = symbolic_ref(pattern);
        let symbolic = factorize_symbolic_cholesky(
            structure,
            Side::Lower,
            SymmetricOrdering::Amd,
            CholeskySymbolicParams::default(),
        )
        .map_err(|e| Error::Singular(format!("symbolic Cholesky failed: {e:?}")))?;
        let mut factors = vec![0.0; symbolic.len_val()];
        let params = Default::default();
        let mut scratch =
            MemBuffer::new(symbolic.factorize_numeric_llt_scratch::<f64>(Par::Seq, params));
        symbolic
            .factorize_numeric_llt(
                &mut factors,
                SparseColMatRef::new(structure, values),
                Side::Lower,
                Default::default(),
                Par::Seq,
                MemStack::new(&mut scratch),
                params,
            )
            .map_err(|e| Error::Singular(format!("Cholesky factorization failed: {e:?}")))?;
        let solve_scratch = MemBuffer::new(symbolic.solve_in_place_scratch::<f64>(1, Par::Seq));
        Ok(SparseLlt {
            pattern: pattern.clone(),
            matrix: values.to_vec(),
            symbolic,
            values: factors,
            solve_scratch,
        })
    }

    /// x ← A⁻¹ x.
    pub fn solve_in_place(&mut self, x: &mut [f64]) {
        let n = x.len();
        LltRef::new(&self.symbolic, &self.values).solve_in_place_with_conj(
            Conj::No,
            MatMut::from_column_major_slice_mut(x, n, 1),
            Par::Seq,
            MemStack::new(&mut self.solve_scratch),
        );
    }
}

/// Envelope (profile) Cholesky LLᵀ of a symmetric positive definite matrix: the unknowns are
/// grouped by the connected components of the matrix's graph (the plate's mass has three, the
/// s, r and bending DOFs), keeping their order within a component, and row i of L is stored
/// contiguously from its first non-zero column to the diagonal (the envelope, which the factor
/// fills). A solve is a dot product per row forward and an axpy per row backward over
/// contiguous slices, with none of a sparse solver's per-column set-up: on the 8×4 mesh's
/// mass about a quarter of faer's simplicial solve in instructions.
#[derive(Clone, Debug)]
pub struct EnvelopeLlt {
    /// `order[k]`: the original index of the k-th unknown of the grouped order.
    order: Vec<usize>,
    /// Row k of L covers columns `first[k]..=k`, stored from `start[k]` on.
    first: Vec<usize>,
    start: Vec<usize>,
    factor: Vec<f64>,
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

/// Dense LU with partial pivoting of a matrix given on a [`Pattern`], for systems small enough
/// that the factors' fill does not matter, kept as the inverse it gives. nalgebra's elimination
/// steps (`gauss_step`, the pivot search and row swaps of its `LU::new`) applied in place to a
/// matrix allocated once, then the n solves with the unit vectors: a refactorization costs
/// n³ multiply-adds instead of n³/3, and a solve is one product with contiguous rows instead of
/// two chains of triangular sweeps (measured on the 15-DOF reduced plate: 1.8k instructions a
/// solve by sweeps, a quarter of it by the product; refactorizations are a few per thousand
/// solves). faer's dense LU has several thousand instructions of set-up per solve, more than
/// the whole solve of a 15 × 15 system. The residual of a solve by the inverse is within a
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

/// Systems up to this size are factored dense. Measured (`cargo bench --bench plate --
/// summary`, the LU kernels table: dense / sparse in the same minutes): the floor 0.73× and
/// 0.70×, a refactorization 0.61× and 0.95× at 30 and 60 DOFs (2×2, 4×2 meshes); at 200 DOFs
/// (8×4) the dense floor is 1.10× and its refactorization 4.0× the sparse one's, at 720 2.9×
/// and 28×. The reduced-order variant (15-30 DOFs) is always dense.
pub const DENSE_MAX: usize = 64;
/// Systems up to this size (16×8 is 720 DOFs) are factored banded. Measured (`cargo bench
/// --bench plate -- --kernels`, ratios to the sparse LU in the same minutes): the floor 0.95×
/// and 1.04×, a refactorization 0.58× and 0.68× on 8×4 and 16×8; on 32×16 (2720) the floor
/// 0.99× and the refactorization 0.96×, no gain for the n (2 kl + ku) fill. The whole spin-up
/// at 10 ms steps through the C API (`cargo bench --bench hil`): 1.10× faster on 8×4, 1.02× on
/// 16×8. faer's supernodal solve is vectorized (AVX2 at run time), so the band's contiguous
/// rows win only by what they save in set-up.
pub const BANDED_MAX: usize = 1000;

/// The effective matrix's LU: dense for small systems, banded for medium ones, sparse (symbolic
/// analysis once) else.
#[derive(Clone, Debug)]
pub enum EffectiveLu {
    Dense(DenseLu),
    Banded(BandedLu),
    Sparse(Box<SparseLu>),
}

impl EffectiveLu {
    /// The kernel that is cheaper for a system on `pattern` ([`DENSE_MAX`]).
    pub fn for_pattern(pattern: &Pattern) -> Result<Self> {
        Ok(if pattern.n <= DENSE_MAX {
            EffectiveLu::Dense(DenseLu::new(pattern))
        } else if pattern.n <= BANDED_MAX {
            EffectiveLu::Banded(BandedLu::new(pattern))
        } else {
            EffectiveLu::Sparse(Box::new(SparseLu::new(pattern)?))
        })
    }

    pub fn refactor(&mut self, values: &[f64]) -> Result<()> {
        match self {
            EffectiveLu::Dense(lu) => lu.refactor(values),
            EffectiveLu::Banded(lu) => lu.refactor(values),
            EffectiveLu::Sparse(lu) => lu.refactor(values),
        }
    }

    pub fn solve_in_place(&mut self, x: &mut [f64]) {
        match self {
            EffectiveLu::Dense(lu) => lu.solve_in_place(x),
            EffectiveLu::Banded(lu) => lu.solve_in_place(x),
            EffectiveLu::Sparse(lu) => lu.solve_in_place(x),
        }
    }
}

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

/// Whether the CPU has AVX2 (checked at run time, as faer does; std caches the answer). The
/// triangular solves are then compiled for it as well as for the baseline target (SSE2):
/// their four-wide loops take one 256-bit operation for two 128-bit ones. The same operations
/// in the same order (Rust does not contract to FMA), so the results are bit for bit those of
/// the baseline code.
#[cfg(target_arch = "x86_64")]
pub(crate) fn has_avx2() -> bool {
    std::arch::is_x86_feature_detected!("avx2")
}

/// a · b with four partial sums, so the additions do not wait on each other.
#[inline(always)]
fn dot4(a: &[f64], b: &[f64]) -> f64 {
    let mut acc = [0.0; 4];
    let (a4, b4) = (a.chunks_exact(4), b.chunks_exact(4));
    let tail: f64 = a4
        .remainder()
        .iter()
        .zip(b4.remainder())
        .map(|(x, y)| x * y)
        .sum();
    for (x, y) in a4.zip(b4) {
        for l in 0..4 {
            acc[l] += x[l] * y[l];
        }
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

/// A matrix with a non-finite entry is not factored (the solution would be garbage).
fn refuse_non_finite(values: &[f64]) -> Result<()> {
    if values.iter().any(|v| !v.is_finite()) {
        return Err(Error::Singular(
            "non-finite entry in the effective matrix".into(),
        ));
    }
    Ok(())
}

fn symbolic_ref(p: &Pattern) -> SymbolicSparseColMatRef<'_, usize> {
    SymbolicSparseColMatRef::new_checked(p.n, p.n, &p.col_ptr, None, &p.row_idx)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An n × n tridiagonal matrix with `diagonal`, `upper` (i < j) and `lower` entries, and
    /// the right-hand side of the solution x_true.
    fn tridiagonal(
        n: usize,
        [lower, diagonal, upper]: [f64; 3],
        x_true: &[f64],
    ) -> (Pattern, Vec<f64>, Vec<f64>) {
        let groups: Vec<Vec<usize>> = (0..n - 1).map(|i| vec![i, i + 1]).collect();
        let p = Pattern::from_groups(n, &groups);
        let mut vals = vec![0.0; p.nnz()];
        for j in 0..n {
            for q in p.col_ptr[j]..p.col_ptr[j + 1] {
                let i = p.row_idx[q];
                vals[q] = match i.cmp(&j) {
                    std::cmp::Ordering::Less => upper,
                    std::cmp::Ordering::Equal => diagonal,
                    std::cmp::Ordering::Greater => lower,
                };
            }
        }
        let mut b = vec![0.0; n];
        p.mul_add_into(&vals, x_true, &mut b);
        (p, vals, b)
    }

    #[test]
    fn solves_a_nonsymmetric_system() {
        // Unequal off-diagonals.
        let x_true: Vec<f64> = (0..6).map(|i| i as f64 - 2.5).collect();
        let (p, vals, b) = tridiagonal(6, [-2.0, 4.0, 1.0], &x_true);
        let mut sparse = EffectiveLu::Sparse(Box::new(SparseLu::new(&p).unwrap()));
        let mut dense = EffectiveLu::Dense(DenseLu::new(&p));
        let mut banded = EffectiveLu::Banded(BandedLu::new(&p));
        for lu in [&mut sparse, &mut dense, &mut banded] {
            let mut x = b.clone();
            lu.refactor(&vals).unwrap();
            lu.solve_in_place(&mut x);
            for (a, e) in x.iter().zip(&x_true) {
                assert!((a - e).abs() < 1e-13, "{lu:?}: {a} vs {e}");
            }
        }
    }

    #[test]
    fn the_mass_factor_follows_the_structure_and_solves() {
        let x_true = [1.0, -2.0, 3.0, 0.5];
        let (p, vals, b) = tridiagonal(4, [0.0, 2.0, 0.0], &x_true);
        let diagonal = Pattern {
            n: 4,
            col_ptr: (0..=4).collect(),
            row_idx: (0..4).collect(),
        };
        let diagonal_values: Vec<f64> = (0..4)
            .map(|j| {
                vals[(p.col_ptr[j]..p.col_ptr[j + 1])
                    .find(|&q| p.row_idx[q] == j)
                    .unwrap()]
            })
            .collect();
        let mut mass = MassFactor::new(&diagonal, &diagonal_values).unwrap();
        assert!(matches!(mass, MassFactor::Diagonal(_)));
        let mut x = b.clone();
        mass.solve_in_place(&mut x);
        assert_eq!(x, x_true);
        assert!(MassFactor::new(&diagonal, &[1.0, 0.0, 1.0, 1.0]).is_err());
        let (p, vals, b) = tridiagonal(4, [-1.0, 3.0, -1.0], &x_true);
        let mut mass = MassFactor::new(&p, &vals).unwrap();
        assert!(matches!(mass, MassFactor::Dense(_)));
        let mut x = b;
        mass.solve_in_place(&mut x);
        for (a, e) in x.iter().zip(&x_true) {
            assert!((a - e).abs() < 1e-13, "{a} vs {e}");
        }
    }

    #[test]
    fn dense_and_banded_lu_pivot_and_refuse_a_singular_matrix() {
        // A zero diagonal needs row exchanges (and the band their fill).
        let x_true = [1.0, -2.0, 3.0, 0.5, -1.5, 2.0, 0.25, -0.75]; // even n: not singular
        let (p, mut vals, b) = tridiagonal(8, [1.0, 0.0, 2.0], &x_true);
        let mut banded = EffectiveLu::Banded(BandedLu::new(&p));
        let mut dense = EffectiveLu::Dense(DenseLu::new(&p));
        for lu in [&mut dense, &mut banded] {
            let mut x = b.clone();
            lu.refactor(&vals).unwrap();
            lu.solve_in_place(&mut x);
            for (a, e) in x.iter().zip(&x_true) {
                assert!((a - e).abs() < 1e-13, "{lu:?}: {a} vs {e}");
            }
        }
        vals.iter_mut().for_each(|v| *v = 0.0);
        assert!(dense.refactor(&vals).is_err() && banded.refactor(&vals).is_err());
    }

    #[test]
    fn envelope_cholesky_solves_a_system_of_interleaved_components_and_refuses_an_indefinite_one() {
        // Two tridiagonal systems with their unknowns interleaved (even, odd): grouped by
        // component, each is a band of width one.
        let n = 10;
        let groups: Vec<Vec<usize>> = (0..n - 2).map(|i| vec![i, i + 2]).collect();
        let p = Pattern::from_groups(n, &groups);
        let mut vals = vec![0.0; p.nnz()];
        for j in 0..n {
            for q in p.col_ptr[j]..p.col_ptr[j + 1] {
                vals[q] = if p.row_idx[q] == j {
                    3.0 + j as f64
                } else {
                    -1.0
                };
            }
        }
        let x_true: Vec<f64> = (0..n).map(|i| (i as f64).cos()).collect();
        let mut b = vec![0.0; n];
        p.mul_add_into(&vals, &x_true, &mut b);
        let mut llt = EnvelopeLlt::new(&p, &vals).unwrap();
        assert_eq!(
            llt.factor.len(),
            2 * n - 2,
            "the envelope of the grouped order"
        );
        llt.solve_in_place(&mut b);
        for (a, e) in b.iter().zip(&x_true) {
            assert!((a - e).abs() < 1e-14, "{a} vs {e}");
        }
        vals.iter_mut().for_each(|v| *v = -*v);
        assert!(EnvelopeLlt::new(&p, &vals).is_err());
    }

    #[test]
    fn cholesky_solves_a_symmetric_positive_definite_system_and_its_clone_does_too() {
        // The 1D Laplacian plus identity: (-1, 3, -1).
        let x_true: Vec<f64> = (0..7).map(|i| (i as f64).sin()).collect();
        let (p, vals, b) = tridiagonal(7, [-1.0, 3.0, -1.0], &x_true);
        let llt = SparseLlt::new(&p, &vals).unwrap();
        for mut solver in [llt.clone(), llt] {
            let mut x = b.clone();
            solver.solve_in_place(&mut x);
            for (a, e) in x.iter().zip(&x_true) {
                assert!((a - e).abs() < 1e-14, "{a} vs {e}");
            }
        }
    }
}
