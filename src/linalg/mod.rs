//! Sparse LU on the fixed pattern of the plate (faer): the symbolic analysis (COLAMD ordering,
//! elimination structure) is done once; numeric refactorizations and solves reuse it and work
//! in buffers owned here, so neither allocates after construction. The constant, symmetric
//! positive definite mass matrix gets a Cholesky factorization instead: by envelope up to
//! [`BANDED_MAX`] unknowns ([`EnvelopeLlt`]), sparse beyond ([`SparseLlt`]). The band and
//! envelope solves are also compiled for AVX2, used when the CPU has it.
//! Small systems (the reduced-order variant, the coarsest meshes) are factored dense
//! ([`DenseLu`]): below [`DENSE_MAX`] unknowns a dense solve costs less than the sparse
//! solver's bookkeeping; up to [`BANDED_MAX`] banded ([`BandedLu`]); [`EffectiveLu`] picks.

mod banded_lu;
mod dense_lu;
mod effective;
mod envelope_llt;
mod mass_factor;
mod pattern;
mod sparse_llt;
mod sparse_lu;
mod vector;

pub use banded_lu::BandedLu;
pub use dense_lu::DenseLu;
pub use effective::{BANDED_MAX, DENSE_MAX, EffectiveLu};
pub use envelope_llt::EnvelopeLlt;
pub use mass_factor::MassFactor;
pub use pattern::Pattern;
pub use sparse_llt::SparseLlt;
pub use sparse_lu::SparseLu;
pub use vector::{SparseRow, cross, dot, skew, sparse_dot, sparse_row};

use crate::error::{Error, Result};
use faer::sparse::SymbolicSparseColMatRef;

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
mod tests;
