//! Natural frequencies at constant spin (the data of a Campbell diagram).
//!
//! At a steady hub motion in the plate frame (ω and a0 constant, dω = 0) k(ω, a0) is symmetric
//! and c(ω) skew-symmetric; the frequencies are those of the vibration about the steady
//! deflection (f does not enter). A mounted plate spun at constant ω about any hub axis sees
//! such a motion: ω_b = Cᵀω and the centripetal acceleration of its origin
//! a0_b = Cᵀ ω × (ω × r), which enters k through the dynamic-stiffness terms
//! (`Mount::to_plate` of the spin gives both; [`modes_at`] takes it).
//! - Without the gyroscopic term: k x = λ m x, solved as L⁻¹ k L⁻ᵀ y = λ y with m = L Lᵀ.
//!   λ < 0 is a divergent mode; it is reported as -sqrt(-λ), its growth rate, never as NaN.
//! - With it: (s² m + s c + k) x = 0 as the first-order eigenproblem of
//!   [[0, I], [-m⁻¹k, -m⁻¹c]]. A conjugate pair ±iω gives ω; a real pair ±σ (divergence)
//!   gives -σ. Flutter (complex with Re s > 0) is reported by its frequency in [`Mode`].
//!
//! Dense (faer) on the free DOFs: fine up to a few thousand DOFs, which covers the meshes
//! the frequency checks and Campbell diagrams use.

use crate::error::{Error, Result};
use crate::plate::hub::HubMotion;
use crate::plate::system::{Combination, System};
use faer::{Mat, Side};

/// One mode: `frequency` [rad/s] (negative: a divergent mode, its value the growth rate) and,
/// with the gyroscopic term, the real part of the eigenvalue (`growth` > 0: unstable).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mode {
    pub frequency: f64,
    pub growth: f64,
}

/// The operator, modal damping included.
fn dense(sys: &System, hub: &HubMotion, op: Combination) -> Mat<f64> {
    let n = sys.n();
    let a = sys.dense_operator(hub, op);
    Mat::<f64>::from_fn(n, n, |i, j| a[(i, j)])
}

/// The lowest `count` modes at constant spin `omega` (plate components, a0 = 0), sorted by
/// frequency (divergent modes, negative, first).
pub fn modes(sys: &System, omega: [f64; 3], gyroscopic: bool, count: usize) -> Result<Vec<Mode>> {
    let hub = HubMotion {
        omega,
        ..Default::default()
    };
    modes_at(sys, &hub, gyroscopic, count)
}

/// The lowest `count` modes at the steady hub motion `hub` (plate components; dω must be 0),
/// sorted by frequency (divergent modes, negative, first).
pub fn modes_at(
    sys: &System,
    hub: &HubMotion,
    gyroscopic: bool,
    count: usize,
) -> Result<Vec<Mode>> {
    hub.validate()?;
    if hub.domega != [0.0; 3] {
        return Err(Error::InvalidParameter {
            name: "domega",
            value: hub.domega.iter().fold(0.0f64, |m, v| m.max(v.abs())),
            valid: "0 (a modal analysis needs a steady hub motion)".into(),
        });
    }
    let hub = *hub;
    let n = sys.n();
    let m = dense(sys, &hub, Combination::MASS);
    let k = dense(sys, &hub, Combination::STIFFNESS);
    let fail = |what: &str| Error::Singular(format!("modal analysis: {what}"));
    let mut out: Vec<Mode> = if !gyroscopic {
        let llt = m
            .llt(Side::Lower)
            .map_err(|_| fail("mass matrix not positive definite"))?;
        let l = llt.L();
        // A = L⁻¹ k L⁻ᵀ.
        let mut a = k.clone();
        faer::linalg::triangular_solve::solve_lower_triangular_in_place(
            l,
            a.as_mut(),
            faer::Par::Seq,
        );
        let mut at = a.transpose().to_owned();
        faer::linalg::triangular_solve::solve_lower_triangular_in_place(
            l,
            at.as_mut(),
            faer::Par::Seq,
        );
        let lambdas = at
            .self_adjoint_eigenvalues(Side::Lower)
            .map_err(|_| fail("eigensolver failed"))?;
        lambdas
            .iter()
            .map(|&l| Mode {
                frequency: signed_sqrt(l),
                growth: 0.0,
            })
            .collect()
    } else {
        let c = dense(sys, &hub, Combination::DAMPING);
        let lu = m.partial_piv_lu();
        use faer::linalg::solvers::Solve;
        let minv_k = lu.solve(&k);
        let minv_c = lu.solve(&c);
        let mut a = Mat::<f64>::zeros(2 * n, 2 * n);
        for i in 0..n {
            a[(i, n + i)] = 1.0;
            for j in 0..n {
                a[(n + i, j)] = -minv_k[(i, j)];
                a[(n + i, n + j)] = -minv_c[(i, j)];
            }
        }
        let eig = a.eigenvalues().map_err(|_| fail("eigensolver failed"))?;
        let scale = eig
            .iter()
            .fold(0.0f64, |s, z| s.max(z.re.abs().max(z.im.abs())));
        let tol = 1e-9 * scale.max(1.0);
        let mut modes = Vec::with_capacity(n);
        for z in &eig {
            if z.im > tol {
                modes.push(Mode {
                    frequency: z.im,
                    growth: z.re,
                });
            } else if z.im.abs() <= tol && z.re > 0.0 {
                modes.push(Mode {
                    frequency: -z.re,
                    growth: z.re,
                });
            }
        }
        modes
    };
    out.sort_by(|a, b| a.frequency.total_cmp(&b.frequency));
    out.truncate(count);
    Ok(out)
}

/// Frequencies only (rad/s; negative = divergence growth rate) at constant spin `omega`
/// (plate components, a0 = 0).
pub fn frequencies(
    sys: &System,
    omega: [f64; 3],
    gyroscopic: bool,
    count: usize,
) -> Result<Vec<f64>> {
    Ok(modes(sys, omega, gyroscopic, count)?
        .into_iter()
        .map(|m| m.frequency)
        .collect())
}

/// Frequencies only at the steady hub motion `hub` (plate components, see [`modes_at`]).
pub fn frequencies_at(
    sys: &System,
    hub: &HubMotion,
    gyroscopic: bool,
    count: usize,
) -> Result<Vec<f64>> {
    Ok(modes_at(sys, hub, gyroscopic, count)?
        .into_iter()
        .map(|m| m.frequency)
        .collect())
}

fn signed_sqrt(l: f64) -> f64 {
    if l >= 0.0 { l.sqrt() } else { -(-l).sqrt() }
}
