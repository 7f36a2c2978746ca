//! The reduced-order variant (`discretization` = fe_modes): the finite-element plate projected
//! on a small basis Φ (n × r), every constant matrix A → Φᵀ A Φ and every load vector and
//! output row v → Φᵀ v, so that the same hub coefficients, integrator, outputs and FMU state
//! serve it. The dynamic-stiffness matrices Kd are projected like the others, so the
//! stiffening by the hub motion is kept exactly within the basis (the modal bodies of
//! multibody codes, SID-style, usually drop it).
//!
//! The basis (M-orthonormal):
//! - the lowest `n_modes` free-vibration modes at rest, K φ = λ M φ (M = Σ M_ii), by subspace
//!   iteration on the sparse LU of K (Bathe): block inverse iteration with a Rayleigh-Ritz step,
//!   so the cost grows like n, not n³;
//! - static correction: K⁻¹ v for each of the nine load vectors v = Z_i, X_i, Y_i, made
//!   M-orthogonal to the modes and to each other (dropped when nearly dependent). The hub
//!   loads are f = -Σ (α_i Z_i + Q_i1 X_i + Q_i2 Y_i), so the quasi-static response to any hub
//!   motion at rest lies in the basis: the in-plane stretching under centrifugal load (the
//!   in-plane modes are at about 1e4 rad/s, far above any mode a basis of a few dozen would
//!   reach) and the bending shape of a uniform or linearly varying load.
//!
//! The projected matrices are dense (r ≤ a few dozen); they are stored on a full pattern so
//! that `System` combines them as it combines the sparse ones.

use crate::error::{Error, Result};
use crate::linalg::SparseLu;
use crate::linalg::{Pattern, dot, sparse_dot, sparse_row};
use crate::plate::discrete::Discrete;
use crate::plate::tip_body::Rotor;
use faer::{Mat, Side};

/// Largest n_modes (the variable table's bound).
pub const MAX_MODES: usize = 60;
/// Relative change of the wanted eigenvalues at which subspace iteration stops.
const EIGEN_TOL: f64 = 1e-10;
const MAX_ITERATIONS: usize = 200;
/// A static correction vector whose M-norm after orthogonalization is below this fraction of
/// its norm before adds nothing the basis does not already hold.
const DEPENDENT: f64 = 1e-8;
/// Projected entries below this fraction of their matrix's largest are round-off.
const ROUND_OFF: f64 = 1e-12;

/// The full FE plate `full` projected on its lowest `n_modes` modes plus the static
/// correction; also the natural frequencies [rad/s] of the modes at rest.
pub fn project(full: &Discrete, n_modes: usize) -> Result<(Discrete, Vec<f64>)> {
    let n = full.n();
    if n_modes == 0 || n_modes > MAX_MODES.min(n) {
        return Err(Error::InvalidParameter {
            name: "n_modes",
            value: n_modes as f64,
            valid: format!("[1, {}] on this mesh", MAX_MODES.min(n)),
        });
    }
    let mass = mass_values(full);
    let mut stiffness = SparseLu::new(&full.pattern)?;
    stiffness.refactor(&full.k)?;
    let (mut basis, lambdas) = lowest_modes(full, &mass, &mut stiffness, n_modes)?;
    add_static_correction(full, &mass, &mut stiffness, &mut basis);
    let frequencies = lambdas.iter().map(|l| l.max(0.0).sqrt()).collect();
    Ok((project_on(full, &basis), frequencies))
}

/// The values of M = Σ M_ii plus the tip body's rotary mass on the plate's pattern.
pub(crate) fn mass_values(d: &Discrete) -> Vec<f64> {
    let rotary = d.rotor.mass_values(&d.pattern);
    (0..d.pattern.nnz())
        .map(|p| d.m[0][0][p] + d.m[1][1][p] + d.m[2][2][p] + rotary[p])
        .collect()
}

/// A · x for a matrix on the plate's pattern.
pub(crate) fn mul(pattern: &Pattern, values: &[f64], x: &[f64]) -> Vec<f64> {
    let mut y = vec![0.0; x.len()];
    pattern.mul_add_into(values, x, &mut y);
    y
}

/// xᵀ A y for a matrix on the plate's pattern.
fn form(pattern: &Pattern, values: &[f64], x: &[f64], y: &[f64]) -> f64 {
    dot(x, &mul(pattern, values, y))
}

/// A deterministic start block for subspace iteration: pseudo-random columns from a fixed
/// linear congruential sequence, so the basis and every result that depends on it are the
/// same on every run.
fn start_block(n: usize, p: usize) -> Vec<Vec<f64>> {
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    (0..p)
        .map(|_| {
            (0..n)
                .map(|_| {
                    state = state
                        .wrapping_mul(6_364_136_223_846_793_005)
                        .wrapping_add(1_442_695_040_888_963_407);
                    (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
                })
                .collect()
        })
        .collect()
}

/// Rayleigh-Ritz on the span of `block` (Y), `ky` its columns times K: the eigenpairs of
/// (Yᵀ K Y) z = λ (Yᵀ M Y) z, sorted, as M-orthonormal vectors Y z and their eigenvalues.
fn rayleigh_ritz(
    d: &Discrete,
    mass: &[f64],
    block: &[Vec<f64>],
    ky: &[Vec<f64>],
) -> Result<(Vec<Vec<f64>>, Vec<f64>)> {
    let p = block.len();
    let fail = |what: &str| Error::Singular(format!("fe_modes modal analysis: {what}"));
    let my: Vec<Vec<f64>> = block.iter().map(|y| mul(&d.pattern, mass, y)).collect();
    let kr = Mat::<f64>::from_fn(p, p, |i, j| {
        0.5 * (dot(&block[i], &ky[j]) + dot(&block[j], &ky[i]))
    });
    let mr = Mat::<f64>::from_fn(p, p, |i, j| dot(&block[i], &my[j]));
    let (values, l, mut z) = pencil_eigen(&kr, &mr, fail, "the subspace lost its rank")?;
    // The pencil's eigenvectors L⁻ᵀ Z.
    faer::linalg::triangular_solve::solve_upper_triangular_in_place(
        l.transpose(),
        z.as_mut(),
        faer::Par::Seq,
    );
    let n = d.n();
    let vectors = (0..p)
        .map(|c| {
            let mut v = vec![0.0; n];
            for (k, y) in block.iter().enumerate() {
                let s = z[(k, c)];
                for (vi, yi) in v.iter_mut().zip(y) {
                    *vi += s * yi;
                }
            }
            v
        })
        .collect();
    Ok((vectors, values))
}

/// The dense symmetric-definite pencil K z = λ M z: with M = L Lᵀ, the eigenpairs of
/// L⁻¹ K L⁻ᵀ = Z Λ Zᵀ (ascending); returns λ, L and Z. `fail` words the errors, `not_definite`
/// the one of an M that is not positive definite.
pub(crate) fn pencil_eigen(
    k: &Mat<f64>,
    m: &Mat<f64>,
    fail: impl Fn(&str) -> Error,
    not_definite: &str,
) -> Result<(Vec<f64>, Mat<f64>, Mat<f64>)> {
    let llt = m.llt(Side::Lower).map_err(|_| fail(not_definite))?;
    let l = llt.L().to_owned();
    let mut a = k.clone();
    let solve = faer::linalg::triangular_solve::solve_lower_triangular_in_place;
    solve(l.as_ref(), a.as_mut(), faer::Par::Seq);
    let mut at = a.transpose().to_owned();
    solve(l.as_ref(), at.as_mut(), faer::Par::Seq);
    let eig = at
        .self_adjoint_eigen(Side::Lower)
        .map_err(|_| fail("the eigensolver failed"))?;
    let values = (0..m.nrows()).map(|c| eig.S()[c]).collect();
    Ok((values, l, eig.U().to_owned()))
}

/// The lowest `count` eigenpairs of K φ = λ M φ by subspace iteration (block size
/// min(2 count, count + 8), capped by n), M-orthonormal.
pub(crate) fn lowest_modes(
    d: &Discrete,
    mass: &[f64],
    stiffness: &mut SparseLu,
    count: usize,
) -> Result<(Vec<Vec<f64>>, Vec<f64>)> {
    let n = d.n();
    let p = (2 * count).min(count + 8).min(n);
    let mut block = start_block(n, p);
    let mut previous = vec![f64::INFINITY; count];
    let mut ky = vec![Vec::new(); p];
    for _ in 0..MAX_ITERATIONS {
        // Y = K⁻¹ M X, so K Y is M X itself (Bathe): a product with K would bring back
        // ‖K‖ ‖y‖² of round-off, which on a slender strip (in-plane stiffness 1e5 times the
        // lowest λ and more) is the lowest λ's last eight digits.
        for (x, kx) in block.iter_mut().zip(&mut ky) {
            let mx = mul(&d.pattern, mass, x);
            let mut y = mx.clone();
            stiffness.solve_in_place(&mut y);
            // K⁻¹ M x ≈ x / λ: unit columns keep Yᵀ M Y near the identity.
            let scale = 1.0 / dot(&y, &y).sqrt();
            y.iter_mut().for_each(|v| *v *= scale);
            *kx = mx.into_iter().map(|v| v * scale).collect();
            *x = y;
        }
        let (vectors, values) = rayleigh_ritz(d, mass, &block, &ky)?;
        let converged = values[..count]
            .iter()
            .zip(&previous)
            .all(|(v, w)| (v - w).abs() <= EIGEN_TOL * v.abs());
        previous.copy_from_slice(&values[..count]);
        block = vectors;
        if converged {
            block.truncate(count);
            return Ok((block, previous));
        }
    }
    Err(Error::Singular(format!(
        "fe_modes modal analysis: subspace iteration did not converge in {MAX_ITERATIONS} \
         iterations"
    )))
}

/// Appends K⁻¹ v for the nine load vectors, each made M-orthonormal to the basis (modified
/// Gram-Schmidt, twice), unless it is nearly dependent on it.
fn add_static_correction(
    d: &Discrete,
    mass: &[f64],
    stiffness: &mut SparseLu,
    basis: &mut Vec<Vec<f64>>,
) {
    // The tip body's rotary loads Θ_aᵀ g_a join the nine hub loads.
    let rotary = if d.rotor.is_empty() {
        &d.rotor.rows[..0]
    } else {
        &d.rotor.rows[..]
    };
    for load in d.z.iter().chain(&d.x).chain(&d.y).chain(rotary) {
        let mut psi = load.clone();
        stiffness.solve_in_place(&mut psi);
        let before = form(&d.pattern, mass, &psi, &psi).sqrt();
        if before == 0.0 {
            continue;
        }
        for _ in 0..2 {
            for b in basis.iter() {
                let c = form(&d.pattern, mass, b, &psi);
                for (x, bi) in psi.iter_mut().zip(b) {
                    *x -= c * bi;
                }
            }
        }
        let after = form(&d.pattern, mass, &psi, &psi).sqrt();
        if after > DEPENDENT * before {
            psi.iter_mut().for_each(|x| *x /= after);
            basis.push(psi);
        }
    }
}

/// The r × r pattern with every entry.
fn full_pattern(r: usize) -> Pattern {
    Pattern {
        n: r,
        col_ptr: (0..=r).map(|j| j * r).collect(),
        row_idx: (0..r).flat_map(|_| 0..r).collect(),
    }
}

/// Φᵀ A Φ in column-major order (the full pattern's value order), with the entries at
/// round-off level (below [`ROUND_OFF`] of the largest) set to zero: the bending and in-plane
/// basis vectors are uncoupled in K and in each M_ii, and M is the identity, to round-off. The
/// zeros are exact then, so the products skip them (`System`'s terms keep non-zeros only) and
/// the mass solve is diagonal.
fn project_matrix(d: &Discrete, basis: &[Vec<f64>], values: &[f64]) -> Vec<f64> {
    let a_phi: Vec<Vec<f64>> = basis.iter().map(|b| mul(&d.pattern, values, b)).collect();
    let mut projected: Vec<f64> = a_phi
        .iter()
        .flat_map(|col| basis.iter().map(move |row| dot(row, col)))
        .collect();
    let largest = projected.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    for v in projected.iter_mut() {
        if v.abs() <= ROUND_OFF * largest {
            *v = 0.0;
        }
    }
    projected
}

fn project_vector(basis: &[Vec<f64>], v: &[f64]) -> Vec<f64> {
    basis.iter().map(|b| dot(b, v)).collect()
}

fn project_on(d: &Discrete, basis: &[Vec<f64>]) -> Discrete {
    let matrix = |values: &[f64]| project_matrix(d, basis, values);
    let vector = |v: &[f64]| project_vector(basis, v);
    let mut reduced = Discrete::zeros(full_pattern(basis.len()), d.rigid.clone());
    reduced.k = matrix(&d.k);
    reduced.m = std::array::from_fn(|i| std::array::from_fn(|j| matrix(&d.m[i][j])));
    reduced.kd = std::array::from_fn(|l| matrix(&d.kd[l]));
    reduced.z = std::array::from_fn(|i| vector(&d.z[i]));
    reduced.x = std::array::from_fn(|i| vector(&d.x[i]));
    reduced.y = std::array::from_fn(|i| vector(&d.y[i]));
    reduced.tip_rows = std::array::from_fn(|i| vector(&d.tip_rows[i]));
    reduced.tip_in_plane_rows = std::array::from_fn(|i| vector(&d.tip_in_plane_rows[i]));
    reduced.node_rows = d
        .node_rows
        .iter()
        .map(|row| {
            let projected: Vec<f64> = basis.iter().map(|b| sparse_dot(row, b)).collect();
            sparse_row(&projected)
        })
        .collect();
    reduced.rotor = Rotor::new(
        d.rotor.inertia,
        if d.rotor.is_empty() {
            Default::default()
        } else {
            std::array::from_fn(|a| vector(&d.rotor.rows[a]))
        },
    );
    // No clamped DOFs in modal coordinates: the root loads come from the inertial integral.
    reduced.clamp = None;
    reduced.root = d.root.project(basis);
    reduced
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plate::params::Params;

    fn paper_fe() -> Discrete {
        crate::plate::fem::assemble(&Params::default())
    }

    #[test]
    fn the_basis_is_mass_orthonormal_and_the_modes_diagonalize_k() {
        let full = paper_fe();
        let (reduced, frequencies) = project(&full, 6).unwrap();
        let r = reduced.n();
        assert!(r > 6, "static correction added {} vectors", r - 6);
        let m: Vec<f64> = (0..r * r)
            .map(|p| reduced.m[0][0][p] + reduced.m[1][1][p] + reduced.m[2][2][p])
            .collect();
        for i in 0..r {
            for j in 0..r {
                let expected = if i == j { 1.0 } else { 0.0 };
                assert!(
                    (m[j * r + i] - expected).abs() < 1e-9,
                    "M[{i},{j}] = {}",
                    m[j * r + i]
                );
                if i < 6 && j < 6 {
                    let k = reduced.k[j * r + i];
                    let expected = if i == j { frequencies[i].powi(2) } else { 0.0 };
                    assert!((k - expected).abs() < 1e-8 * frequencies[5].powi(2));
                }
            }
        }
        // The subspace iteration's frequencies are the full model's, from the dense eigensolver
        // of `modal` (12.57 rad/s itself is checked to 2e-4 in tests/plate/verification.rs, which this
        // test used to repeat at 2e-3). It stops at 1e-10 relative change of the eigenvalues;
        // measured 5.9e-11 (the first six), bound 5e-10.
        let sys = crate::plate::system::System::new(full, true, (0.0, 0.0));
        let dense = crate::plate::modal::frequencies(&sys, [0.0; 3], false, 6).unwrap();
        let worst = frequencies
            .iter()
            .zip(&dense)
            .fold(0.0f64, |m, (a, b)| m.max((a / b - 1.0).abs()));
        println!("subspace iteration against the dense eigensolver: {worst:.1e}");
        assert!(worst < 5e-10, "{frequencies:?} vs {dense:?}");
    }

    #[test]
    fn too_many_modes_are_refused_with_the_range() {
        let err = project(&paper_fe(), MAX_MODES + 1).unwrap_err().to_string();
        assert!(err.contains("n_modes") && err.contains("[1, "), "{err}");
    }
}
