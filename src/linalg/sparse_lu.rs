//! faer's sparse LU on a fixed pattern: the symbolic analysis (COLAMD ordering, elimination
//! structure) once, numeric refactorizations and solves in buffers owned here.

use super::*;
use crate::error::{Error, Result};
use crate::linalg::Pattern;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::lu::partial_pivoting::factor::PartialPivLuParams;
use faer::sparse::SparseColMatRef;
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::linalg::lu::{LuSymbolicParams, NumericLu, SymbolicLu, factorize_symbolic_lu};
use faer::{Conj, MatMut, Par, Spec};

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
    /// banded patterns it is faster than the simplicial one faer picks by default
    /// (docs/DECISIONS.md).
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
