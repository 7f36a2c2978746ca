//! Modal damping: every mode of the plate at rest (clamped, hub at rest) decays with its own
//! damping ratio ζ_k, on top of the Rayleigh damping; the damping matrix is built once on the
//! modes at rest and kept as it is under spin (docs/DERIVATION.md, "Modal damping").
//!
//! With Φ the M-orthonormal modes at rest (K φ_k = ω_k² M φ_k), a damping matrix that gives
//! mode k the ratio ζ_k and leaves the modes uncoupled is C_ζ = M Φ diag(2 ζ_k ω_k) Φᵀ M.
//! - The modal variants (assumed modes, fe_modes: a few dozen coordinates, dense matrices)
//!   take it exactly for every mode: a dense matrix on their full pattern ([`Shape::Dense`]).
//! - The finite elements (200-2720 coordinates, a sparse step) take the lowest p modes exactly
//!   and the rest by a stiffness-proportional term matched at the highest of them:
//!
//!     C_ζ = U diag(w_k) Uᵀ + β_ζ K,   U = M Φ_p,   β_ζ = 2ζ/ω_p,   w_k = 2ω_k (ζ_k − ζ ω_k/ω_p),
//!
//!   so mode k ≤ p gets w_k + β_ζ ω_k² = 2 ζ_k ω_k exactly, and a mode beyond p, M-orthogonal
//!   to U, β_ζ ω_k²: the ratio ζ ω_k/ω_p, growing with its frequency (the in-plane modes and
//!   the mesh's highest bending modes, quasi-static or unresolved anyway, are overdamped). The
//!   low-rank part stays off the sparse pattern ([`Shape::LowRank`]); the integrator solves with
//!   it by the Woodbury identity on the sparse factors.

use crate::error::{Error, Result};
use crate::linalg::{SparseLu, dot};
use crate::plate::discrete::Discrete;
use crate::plate::fe_modes::{self, mul};
use crate::plate::params::Params;
use faer::Mat;

/// Modes the full finite-element model damps exactly: the lowest [`EXACT_MODES`] (fewer on a
/// mesh with fewer coordinates). Chosen on the measured cost (docs/PERFORMANCE.md): each mode
/// adds 4n multiply-adds to a step.
pub const EXACT_MODES: usize = 16;

/// The damping ratios of the parameters: `all` for every mode, `lowest` the first three modes'
/// own where > 0.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Ratios {
    pub all: f64,
    pub lowest: [f64; 3],
}

impl Ratios {
    pub fn of(p: &Params) -> Self {
        Ratios {
            all: p.damping_ratio,
            lowest: [p.damping_ratio_1, p.damping_ratio_2, p.damping_ratio_3],
        }
    }

    /// No modal damping at all.
    pub fn is_zero(&self) -> bool {
        self.all == 0.0 && self.lowest == [0.0; 3]
    }

    /// ζ of mode `k` (0-based, by frequency at rest).
    pub fn of_mode(&self, k: usize) -> f64 {
        match self.lowest.get(k) {
            Some(&z) if z > 0.0 => z,
            _ => self.all,
        }
    }
}

/// The modal damping operator of one plate.
#[derive(Clone, Debug)]
pub struct ModalDamping {
    /// β_ζ, the stiffness-proportional part (0 for the modal variants).
    pub beta: f64,
    pub shape: Shape,
    /// ω_k [rad/s] and ζ_k of the modes damped exactly, lowest first.
    pub frequencies: Vec<f64>,
    pub ratios: Vec<f64>,
}

#[derive(Clone, Debug)]
pub enum Shape {
    /// The values of M Ψ diag(2 ζ_k ω_k) Ψᵀ M on the plate's (full) pattern.
    Dense(Vec<f64>),
    LowRank(LowRank),
}

/// U diag(w) Uᵀ, U = M Φ_p (columns with w_k = 0 dropped).
#[derive(Clone, Debug)]
pub struct LowRank {
    /// The columns u_k = M φ_k.
    pub columns: Vec<Vec<f64>>,
    pub weights: Vec<f64>,
    /// Per column, the generalized forces u_k exerts along the six rigid motions T of the
    /// clamp, restricted to the free coordinates (T_fᵀ u_k, [`LowRank::clamp_reaction`]);
    /// empty without clamped coordinates.
    rigid: Vec<[f64; 6]>,
}

impl LowRank {
    pub fn rank(&self) -> usize {
        self.columns.len()
    }

    /// y += s U diag(w) Uᵀ x.
    pub fn mul_add_into(&self, s: f64, x: &[f64], y: &mut [f64]) {
        // At most EXACT_MODES columns: the projection on the stack.
        let mut t = [0.0; EXACT_MODES];
        let t = &mut t[..self.rank()];
        columns_dot_into(&self.columns, x, t);
        for (tk, w) in t.iter_mut().zip(&self.weights) {
            *tk *= s * w;
        }
        columns_mul_add_into(&self.columns, t, y);
    }

    /// The low-rank part's term in the clamp's reactions along its six rigid motions,
    /// T_cᵀ C_cf q̇: the damping is internal (it exerts no net force or moment on the plate,
    /// Tᵀ C = 0 over all coordinates), so its clamped rows carry −T_fᵀ U diag(w) Uᵀ q̇.
    pub fn clamp_reaction(&self, v: &[f64]) -> [f64; 6] {
        let mut r = [0.0; 6];
        for ((u, w), t) in self.columns.iter().zip(&self.weights).zip(&self.rigid) {
            let c = w * dot(u, v);
            for (rk, tk) in r.iter_mut().zip(t) {
                *rk -= c * tk;
            }
        }
        r
    }
}

/// t_k = c_k · x for the columns c_k (of x's length), each with four partial sums, so the
/// additions do not wait on each other.
pub(crate) fn columns_dot_into(columns: &[Vec<f64>], x: &[f64], t: &mut [f64]) {
    #[cfg(target_arch = "x86_64")]
    if crate::linalg::has_avx2() {
        // SAFETY: the CPU has AVX2.
        #[allow(unsafe_code)]
        return unsafe { columns_dot_into_avx2(columns, x, t) };
    }
    columns_dot_into_in(columns, x, t)
}

/// [`columns_dot_into`] compiled for AVX2 (the same operations in the same order).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn columns_dot_into_avx2(columns: &[Vec<f64>], x: &[f64], t: &mut [f64]) {
    columns_dot_into_in(columns, x, t)
}

#[inline(always)]
fn columns_dot_into_in(columns: &[Vec<f64>], x: &[f64], t: &mut [f64]) {
    let n = x.len();
    let split = n - n % 4;
    for (column, out) in columns.iter().zip(t) {
        let column = &column[..n];
        let mut acc = [0.0; 4];
        for (u, xs) in column[..split]
            .chunks_exact(4)
            .zip(x[..split].chunks_exact(4))
        {
            for l in 0..4 {
                acc[l] += u[l] * xs[l];
            }
        }
        let tail: f64 = (column[split..].iter().zip(&x[split..]))
            .map(|(u, xi)| u * xi)
            .sum();
        *out = (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail;
    }
}

/// y += Σ_k t_k c_k for the columns c_k (of y's length), four columns a pass over y.
pub(crate) fn columns_mul_add_into(columns: &[Vec<f64>], t: &[f64], y: &mut [f64]) {
    #[cfg(target_arch = "x86_64")]
    if crate::linalg::has_avx2() {
        // SAFETY: the CPU has AVX2.
        #[allow(unsafe_code)]
        return unsafe { columns_mul_add_into_avx2(columns, t, y) };
    }
    columns_mul_add_into_in(columns, t, y)
}

/// [`columns_mul_add_into`] compiled for AVX2 (the same operations in the same order).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn columns_mul_add_into_avx2(columns: &[Vec<f64>], t: &[f64], y: &mut [f64]) {
    columns_mul_add_into_in(columns, t, y)
}

#[inline(always)]
fn columns_mul_add_into_in(columns: &[Vec<f64>], t: &[f64], y: &mut [f64]) {
    let n = y.len();
    for (group, s) in columns.chunks(4).zip(t.chunks(4)) {
        match (group, s) {
            ([a, b, c, d], &[sa, sb, sc, sd]) => {
                let (a, b, c, d) = (&a[..n], &b[..n], &c[..n], &d[..n]);
                for i in 0..n {
                    y[i] += (sa * a[i] + sb * b[i]) + (sc * c[i] + sd * d[i]);
                }
            }
            _ => {
                for (column, &sk) in group.iter().zip(s) {
                    for (yi, ci) in y.iter_mut().zip(column) {
                        *yi += sk * ci;
                    }
                }
            }
        }
    }
}

/// Entries below this fraction of the largest are the round-off of the products (the bending
/// and the in-plane coordinates of the modal variants are uncoupled at rest).
const ROUND_OFF: f64 = 1e-13;

impl ModalDamping {
    /// Every mode of the modal variants' `disc` (a full pattern) damped exactly; `None`
    /// without modal damping.
    pub fn every_mode(disc: &Discrete, ratios: Ratios) -> Result<Option<Self>> {
        if ratios.is_zero() {
            return Ok(None);
        }
        let n = disc.n();
        if disc.pattern.nnz() != n * n {
            return Err(Error::Singular(
                "modal damping of every mode needs a full pattern".into(),
            ));
        }
        let pattern = &disc.pattern;
        let dense = |values: &dyn Fn(usize) -> f64| {
            let mut a = Mat::<f64>::zeros(n, n);
            for j in 0..n {
                for p in pattern.col_ptr[j]..pattern.col_ptr[j + 1] {
                    a[(pattern.row_idx[p], j)] = values(p);
                }
            }
            a
        };
        // The mass of the modes: the plate's and the tip body's rotary inertia.
        let mass = fe_modes::mass_values(disc);
        let m = dense(&|p| mass[p]);
        let k = dense(&|p| disc.k[p]);
        let (lambdas, m_psi) = dense_modes(&m, &k)?;
        let frequencies: Vec<f64> = lambdas.iter().map(|l| l.max(0.0).sqrt()).collect();
        let ratios: Vec<f64> = (0..n).map(|k| ratios.of_mode(k)).collect();
        let weights: Vec<f64> = (0..n).map(|k| 2.0 * ratios[k] * frequencies[k]).collect();
        // M Ψ diag(w) Ψᵀ M, entry by entry of the pattern.
        let mut values: Vec<f64> = (0..pattern.nnz()).map(|_| 0.0).collect();
        for j in 0..n {
            for p in pattern.col_ptr[j]..pattern.col_ptr[j + 1] {
                let i = pattern.row_idx[p];
                values[p] = (0..n)
                    .map(|c| m_psi[(i, c)] * weights[c] * m_psi[(j, c)])
                    .sum();
            }
        }
        let largest = values.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        for v in values.iter_mut() {
            if v.abs() <= ROUND_OFF * largest {
                *v = 0.0;
            }
        }
        Ok(Some(ModalDamping {
            beta: 0.0,
            shape: Shape::Dense(values),
            frequencies,
            ratios,
        }))
    }

    /// The lowest `count` modes of the finite elements' `disc` damped exactly, the rest by
    /// β_ζ K (module docs); `None` without modal damping.
    pub fn lowest_modes(disc: &Discrete, ratios: Ratios, count: usize) -> Result<Option<Self>> {
        if ratios.is_zero() {
            return Ok(None);
        }
        // The products keep the projection on the stack.
        assert!(count <= EXACT_MODES, "at most {EXACT_MODES} exact modes");
        // Without a ratio for every mode, the three lowest modes' own are all there is.
        let count = if ratios.all == 0.0 { 3 } else { count }.min(disc.n());
        let mass = fe_modes::mass_values(disc);
        let mut stiffness = SparseLu::new(&disc.pattern)?;
        stiffness.refactor(&disc.k)?;
        let (modes, lambdas) = fe_modes::lowest_modes(disc, &mass, &mut stiffness, count)?;
        let frequencies: Vec<f64> = lambdas.iter().map(|l| l.max(0.0).sqrt()).collect();
        let omega_p = frequencies[count - 1];
        let beta = 2.0 * ratios.all / omega_p;
        let zetas: Vec<f64> = (0..count).map(|k| ratios.of_mode(k)).collect();
        let mut low = LowRank {
            columns: Vec::new(),
            weights: Vec::new(),
            rigid: Vec::new(),
        };
        for (k, phi) in modes.iter().enumerate() {
            let omega = frequencies[k];
            // 2ζ_k ω_k − β_ζ ω_k², written so that it is exactly 0 for ζ_k = ζ at ω_p.
            let w = 2.0 * omega * (zetas[k] - ratios.all * (omega / omega_p));
            if w == 0.0 {
                continue;
            }
            let u = mul(&disc.pattern, &mass, phi);
            if disc.clamp.is_some() {
                low.rigid.push(rigid_forces(disc, phi));
            }
            low.columns.push(u);
            low.weights.push(w);
        }
        Ok(Some(ModalDamping {
            beta,
            shape: Shape::LowRank(low),
            frequencies,
            ratios: zetas,
        }))
    }

    /// The low-rank part, if the damping has one.
    pub fn low_rank(&self) -> Option<&LowRank> {
        match &self.shape {
            Shape::LowRank(l) => Some(l),
            Shape::Dense(_) => None,
        }
    }
}

/// T_fᵀ M_ff φ: the generalized forces of the field M φ along the clamp's six rigid motions
/// (translations along a_k, rotations about a_k through O), on the free coordinates only.
/// Over all coordinates Tᵀ M [0; φ] = ∫ρ t_k · u(φ) dA (the elements reproduce rigid motions),
/// from the load vectors; the clamped rows' part T_cᵀ M_cf φ is the clamp projection's.
fn rigid_forces(disc: &Discrete, phi: &[f64]) -> [f64; 6] {
    let cp = disc.clamp.as_ref().expect("clamped coordinates");
    let (z, x, y) = (
        disc.z.each_ref().map(|v| dot(v, phi)),
        disc.x.each_ref().map(|v| dot(v, phi)),
        disc.y.each_ref().map(|v| dot(v, phi)),
    );
    // ∫ρ t_k · u: the three components of ∫ρ u and of ∫ρ p × u, p = (x, y, 0).
    let whole = [z[0], z[1], z[2], y[2], -x[2], x[1] - y[0]];
    std::array::from_fn(|k| {
        let clamped: f64 = (0..3).map(|i| dot(&cp.m[i][i][k], phi)).sum();
        whole[k] - clamped
    })
}

/// The eigenvalues of K ψ = λ M ψ (ascending) and M Ψ (Ψ M-orthonormal, columns by mode), for
/// dense symmetric K and positive definite M: with M = L Lᵀ and L⁻¹ K L⁻ᵀ = Z Λ Zᵀ, Ψ = L⁻ᵀ Z
/// and M Ψ = L Z.
fn dense_modes(m: &Mat<f64>, k: &Mat<f64>) -> Result<(Vec<f64>, Mat<f64>)> {
    let fail = |what: &str| Error::Singular(format!("modal damping: {what}"));
    let (lambdas, l, z) = fe_modes::pencil_eigen(k, m, fail, "mass matrix not positive definite")?;
    Ok((lambdas, l * z))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn uniform(z: f64) -> Ratios {
        Ratios {
            all: z,
            lowest: [0.0; 3],
        }
    }

    #[test]
    fn per_mode_ratios_replace_the_common_one_where_given() {
        let r = Ratios {
            all: 0.01,
            lowest: [0.03, 0.0, 0.02],
        };
        let got: Vec<f64> = (0..5).map(|k| r.of_mode(k)).collect();
        assert_eq!(got, [0.03, 0.01, 0.02, 0.01, 0.01]);
        assert!(uniform(0.0).is_zero() && !r.is_zero());
    }

    /// φᵀ C φ / (φᵀ M φ) of a mode at rest, by the dense eigensolver of the whole FE model
    /// (independent of the subspace iteration that built C): 2 ζ_k ω_k for the exact modes,
    /// β_ζ ω_k² = 2 ζ ω_k²/ω_p beyond.
    #[test]
    fn the_lowest_modes_get_their_ratio_and_the_rest_the_stiffness_proportional_one() {
        let p = Params {
            n_elements_length: 4,
            n_elements_width: 2,
            ..Default::default()
        };
        let disc = crate::plate::fem::assemble(&p);
        let ratios = Ratios {
            all: 0.02,
            lowest: [0.005, 0.0, 0.04],
        };
        let count = 8;
        let md = ModalDamping::lowest_modes(&disc, ratios, count)
            .unwrap()
            .unwrap();
        let low = md.low_rank().unwrap();
        let n = disc.n();
        let pattern = &disc.pattern;
        let dense = |values: &[f64]| pattern.to_dense(values);
        let mass = fe_modes::mass_values(&disc);
        let (m, k) = (dense(&mass), dense(&disc.k));
        let to_faer = |a: &nalgebra::DMatrix<f64>| Mat::<f64>::from_fn(n, n, |i, j| a[(i, j)]);
        let (lambdas, m_psi) = dense_modes(&to_faer(&m), &to_faer(&k)).unwrap();
        let omega_p = lambdas[count - 1].sqrt();
        let m_inv = m.clone().try_inverse().unwrap();
        for mode in 0..n.min(40) {
            let omega = lambdas[mode].sqrt();
            // ψ = M⁻¹ (M ψ).
            let m_psi_k: Vec<f64> = (0..n).map(|i| m_psi[(i, mode)]).collect();
            let psi: Vec<f64> = (0..n)
                .map(|i| (0..n).map(|j| m_inv[(i, j)] * m_psi_k[j]).sum())
                .collect();
            let mut c_psi = mul(pattern, &disc.k, &psi);
            c_psi.iter_mut().for_each(|v| *v *= md.beta);
            low.mul_add_into(1.0, &psi, &mut c_psi);
            let got = dot(&psi, &c_psi) / (2.0 * omega);
            let expected = if mode < count {
                ratios.of_mode(mode)
            } else {
                0.02 * omega / omega_p
            };
            assert!(
                (got - expected).abs() <= 1e-7 * expected,
                "mode {mode}: ζ {got} against {expected}"
            );
        }
    }

    #[test]
    fn the_modal_variants_damp_every_mode_exactly() {
        // The last two with a tip body on the free edge whose rotary inertia is part of the
        // modes' mass.
        let tipped = Params {
            tip_mass: 0.5,
            tip_inertia_1: 0.002,
            tip_inertia_2: 0.004,
            ..Params::default()
        };
        for disc in [
            crate::plate::assumed_modes::assemble(&Params::assumed_modes(3, 2)),
            fe_modes::project(&crate::plate::fem::assemble(&Params::default()), 6)
                .unwrap()
                .0,
            crate::plate::assumed_modes::assemble(&Params {
                n_modes_length: 3,
                n_modes_width: 2,
                discretization: crate::plate::params::Discretization::AssumedModes,
                ..tipped.clone()
            }),
            fe_modes::project(&crate::plate::fem::assemble(&tipped), 6)
                .unwrap()
                .0,
        ] {
            let n = disc.n();
            let md = ModalDamping::every_mode(&disc, uniform(0.03))
                .unwrap()
                .unwrap();
            let Shape::Dense(values) = &md.shape else {
                panic!("dense")
            };
            let c = disc.pattern.to_dense(values);
            let mass = fe_modes::mass_values(&disc);
            let (m, k) = (disc.pattern.to_dense(&mass), disc.pattern.to_dense(&disc.k));
            // C = 2ζ M (M⁻¹K)^½: (M⁻¹C)² = 4ζ² M⁻¹K for uniform ζ.
            let m_inv = m.try_inverse().unwrap();
            let a = &m_inv * &c;
            let lhs = &a * &a;
            let rhs = (&m_inv * &k) * (4.0 * 0.03 * 0.03);
            let err = (&lhs - &rhs).amax() / rhs.amax();
            assert!(err < 1e-9, "{err:e} (n = {n})");
        }
    }
}
