//! The LU of a plate's effective matrix, dense, banded or sparse by its size.

use super::*;
use crate::error::Result;
use crate::linalg::Pattern;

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
