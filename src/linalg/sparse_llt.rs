//! faer's sparse Cholesky factorization of a symmetric positive definite matrix on a fixed
//! pattern (the mass matrix of the larger meshes).

use super::*;
use crate::error::{Error, Result};
use crate::linalg::Pattern;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::sparse::SparseColMatRef;
use faer::sparse::linalg::cholesky::{
    CholeskySymbolicParams, LltRef, SymbolicCholesky, SymmetricOrdering,
    factorize_symbolic_cholesky,
};
use faer::{Conj, MatMut, Par, Side};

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
