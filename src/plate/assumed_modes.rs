//! Assumed-modes discretization (the paper's comparison model, after Yoo & Chung 2001): global
//! functions over the whole plate instead of finite elements, with the same integrands
//! ([`crate::plate::basis::Integrals`]) and therefore the same dynamic-stiffness terms.
//!
//! Coordinates: ξ = (x - R)/L ∈ [0, 1] along the length (ξ = 0 the clamped root) and
//! η = (y + W/2)/W ∈ [0, 1] across the width.
//!
//! Out of plane (`n_modes_length` = n_l, `n_modes_width` = n_w, each 1..=6):
//!
//!   u3 = Σ_{i=1..n_l} Σ_{j=1..n_w} φ_i(ξ) ψ_j(η) q_ij
//!
//! - φ_i: clamped-free beam functions, cosh βξ - cos βξ - σ (sinh βξ - sin βξ) with
//!   cos β cosh β = -1 (β = 1.8751, 4.6941, 7.8548, ...) and σ = (cosh β + cos β)/(sinh β + sin β);
//!   with a tip body on the free edge, the modes of the beam that carries it ([`TipLoad`]: its
//!   mass and J2 per unit of the beam's, the same form with the roots of the loaded beam's
//!   frequency determinant), so that the basis holds the moment and the shear the body puts
//!   on the edge, which every clamped-free function lacks (normalized by quadrature);
//! - ψ_1 = 1 and ψ_2 = √3 (2η - 1) (the rigid translation and rotation of a free-free beam),
//!   then ψ_{j+2} the elastic free-free beam functions cosh βη + cos βη - σ (sinh βη + sin βη)
//!   with cos β cosh β = 1 (β = 4.7300, 7.8532, ...) and σ = (cosh β - cos β)/(sinh β - sin β).
//!
//! All are normalized to ∫₀¹ f² = 1 (the closed forms above already are), so φ_i(1) = ±2 and
//! M33 = ρ L W I without a tip body (the tip-loaded functions are orthogonal in the loaded
//! beam's mass, not in ∫ f g). The roots are found by bisection on cos β ± sech β, and the
//! hyperbolic parts are evaluated as ((1-σ)/2) e^{z} + ((1+σ)/2) e^{-z} with (1-σ) e^{β}
//! computed in closed form, so no term grows like e^β and cancels: at the sixth root
//! (β ≈ 17.3, cosh β ≈ 1.6e7, where the textbook form would lose 7 digits) the functions are
//! still orthonormal to 1e-12 and meet their end conditions to 1e-12 of β³.
//!
//! Default counts (the variable table's 4 × 3). The paper's comparison model is beam functions
//! with 3 × 3 to 4 × 3 terms (docs/VERIFICATION.md): 4 × 3 gives a first frequency of 12.716 rad/s at rest
//! (3 × 3: 12.724; the converged Kirchhoff plate 12.570), and 4 length functions keep the rotating
//! beam within 0.06 % up to γ = 10 (3 give 0.17 %). Three width functions hold the first
//! symmetric elastic one, the plate's anticlastic bending; the fourth is antisymmetric and is not
//! excited by a spin about a2 (4 × 4 and 4 × 3 agree to all printed digits, at rest and in the
//! spin-up). More terms converge slowly (6 × 6: 12.664 rad/s), because products of free-free
//! beam functions represent the restraint of the anticlastic curvature at the clamp poorly:
//! that, not the spin, is the whole AM-FE difference (about 2.4 % in the spin-up tip deflection
//! at both Ω = 10 and 20 rad/s, `tests/plate/assumed_modes.rs`).
//!
//! In plane: s and r are clamped at the root and expanded in
//!
//!   s = Σ_{k=1..N_AXIAL} Σ_{l=1,2} a_k(ξ) b_l(η) q^s_kl,   r likewise with q^r_kl,
//!   a_k = √2 sin((2k-1) π ξ / 2),   b_1 = 1,  b_2 = √3 (2η - 1),
//!
//! the axial modes of a clamped-free bar times the two lowest Legendre polynomials, again
//! orthonormal (M11 = M22 = ρ L W I). (s, 1) carries the centrifugal stretch of a spin about a2
//! or a3, (r, y) its Poisson contraction and the stretch of a spin about a1 or a3, (r, 1) and
//! (s, y) the in-plane bending of a spin about a3. [`N_AXIAL`] = 4, chosen on two measured
//! counts (the `am_study_*` tests of `tests/plate/assumed_modes.rs` print them):
//! - the centrifugal stretch itself (it carries the root force and the elastic part of the root
//!   loads): for the ν = 0 strip spun about a2 the tip stretch s(L) is within 3.1e-4 of the exact
//!   bar solution -L + tan(kL)/k, k = Ω sqrt(ρ/β1) (1 term 1.4e-2, 2 terms 2.3e-3, 8 terms
//!   4.0e-5: the series error falls like N⁻³; the root strain like N⁻³ too, 9e-4 at 4 terms);
//! - the out-of-plane response, which sees the in-plane one only through the Coriolis coupling
//!   2ω2 (M13 - M31) and the dω2 (M13 - M31) stiffness. The in-plane motion is quasi-static (its
//!   lowest frequency, the in-plane bending, is ≈ 2450 rad/s for the paper plate, two orders
//!   above the first bending one), so this coupling is weak: the spin-up tip deflection
//!   (Ω = 20 rad/s) changes by 6e-7 of itself from 1 to 8 axial terms, and by 1.7e-8 from 4 to 8.
//!
//! A Legendre y² term would add the shear-lag detail of the Poisson contraction near the root;
//! it does not enter u3 at first order and is left out.
//!
//! DOF order (n = n_l n_w + 4 N_AXIAL): first u3, index (i-1) n_w + (j-1); then s, index
//! n_l n_w + 2 (k-1) + (l-1); then r, index n_l n_w + 2 N_AXIAL + 2 (k-1) + (l-1).
//!
//! Integration: [`Integrals::add_rectangle`] (5 × 5 Gauss) on a grid of cells, uniform in ξ and
//! η, with an even number across the width so that no cell straddles y = 0 (the Kd2 and Kd2X
//! weights jump there), and cells small enough for the highest wavenumber (see
//! [`quadrature_cells`], [`RADIANS_PER_CELL`]): doubling the cells changes no integral by more
//! than 1e-10 of its matrix's largest entry.
//!
//! The functions are global, so every coordinate couples with every other: the [`Discrete`] has a
//! full dense pattern, no clamped DOFs (the clamp is built into the functions, `clamp = None`)
//! and the root loads come from the inertial integrals only.

use crate::linalg::Pattern;
use crate::plate::basis::{Basis, GAUSS_5, Integrals, Material, ShapeValues};
use crate::plate::discrete::{Discrete, RigidBody};
use crate::plate::params::Params;
use crate::plate::root_stress::RootRows;
use crate::plate::tip_body::{Rotor, TipBody};
use std::f64::consts::{FRAC_PI_2, PI};

/// Axial functions a_k(ξ) along the length for each of s and r (times 1 and y across the width).
pub const N_AXIAL: usize = 4;
/// Width functions of s and r: b_1 = 1, b_2 = √3 (2η - 1).
pub const N_AXIAL_WIDTH: usize = 2;
/// Largest number of beam functions in either direction (the parameter range).
pub const MAX_BEAM_FUNCTIONS: usize = 6;

const SQRT_2: f64 = std::f64::consts::SQRT_2;
const SQRT_3: f64 = 1.732_050_807_568_877_2;

/// Boundary conditions of a beam function.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BeamKind {
    /// Clamped at ξ = 0, free at ξ = 1: cos β cosh β = -1.
    ClampedFree,
    /// Free at both ends (elastic modes only): cos β cosh β = 1.
    FreeFree,
}

/// The `k`-th root (k ≥ 1) of the frequency equation of `kind`: of cos β cosh β = -1 in
/// ((k-1)π, kπ), or of cos β cosh β = 1 (β = 0 excluded) in (kπ, (k+1)π). On each of these
/// intervals cos β ± sech β changes sign exactly once; bisection to the last bit.
pub fn beam_root(kind: BeamKind, k: usize) -> f64 {
    assert!(k >= 1, "beam roots are numbered from 1");
    let (sign, lo, hi) = match kind {
        BeamKind::ClampedFree => (1.0, (k - 1) as f64 * PI, k as f64 * PI),
        BeamKind::FreeFree => (-1.0, k as f64 * PI, (k + 1) as f64 * PI),
    };
    // g(β) = cos β + sign sech β, with sech β = 2 e^{-β} / (1 + e^{-2β}) (no overflow).
    let g = |b: f64| {
        let e = (-b).exp();
        b.cos() + sign * 2.0 * e / (1.0 + e * e)
    };
    debug_assert!(g(lo) * g(hi) < 0.0, "root bracket");
    bisect(g, lo, hi)
}

/// The root of `g` in [lo, hi], where it changes sign once, by bisection to the last bit.
fn bisect(g: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let positive_lo = g(lo) > 0.0;
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if (g(mid) > 0.0) == positive_lo {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// One beam function f(ξ) = A e^{βξ-β} + B e^{-βξ} + C cos βξ + S sin βξ on ξ ∈ [0, 1],
/// normalized to ∫₀¹ f² dξ = 1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BeamFunction {
    pub kind: BeamKind,
    /// Root of the frequency equation; ∫₀¹ f''² dξ = β⁴.
    pub beta: f64,
    /// The mode-shape constant σ of f ∝ cosh βξ − cos βξ − σ (sinh βξ − sin βξ).
    pub sigma: f64,
    a: f64,
    b: f64,
    c: f64,
    s: f64,
}

impl BeamFunction {
    /// The `k`-th (k ≥ 1) beam function of `kind` (for `FreeFree`, the k-th elastic one).
    pub fn new(kind: BeamKind, k: usize) -> Self {
        let beta = beam_root(kind, k);
        let (sn, cs, e) = (beta.sin(), beta.cos(), (-beta).exp());
        // A = (1-σ) e^β / 2, written without cancellation:
        // clamped-free 1 - σ = (sin β - cos β - e^{-β}) / (sinh β + sin β),
        // free-free    1 - σ = (cos β - sin β - e^{-β}) / (sinh β - sin β).
        let (sigma, a, c) = match kind {
            BeamKind::ClampedFree => (
                (beta.cosh() + cs) / (beta.sinh() + sn),
                (sn - cs - e) / (1.0 - e * e + 2.0 * sn * e),
                -1.0,
            ),
            BeamKind::FreeFree => (
                (beta.cosh() - cs) / (beta.sinh() - sn),
                (cs - sn - e) / (1.0 - e * e - 2.0 * sn * e),
                1.0,
            ),
        };
        BeamFunction {
            kind,
            beta,
            sigma,
            a,
            b: 0.5 * (1.0 + sigma),
            c,
            s: if kind == BeamKind::ClampedFree {
                sigma
            } else {
                -sigma
            },
        }
    }

    /// [f, f', f'', f'''] at ξ (derivatives with respect to ξ).
    pub fn eval(&self, xi: f64) -> [f64; 4] {
        let z = self.beta * xi;
        let (ep, em) = (self.a * (z - self.beta).exp(), self.b * (-z).exp());
        let (cz, sz) = (self.c * z.cos(), self.s * z.sin());
        let (cz1, sz1) = (self.c * z.sin(), self.s * z.cos());
        let b = self.beta;
        [
            ep + em + cz + sz,
            b * (ep - em - cz1 + sz1),
            b * b * (ep + em - cz - sz),
            b * b * b * (ep - em + cz1 - sz1),
        ]
    }
}

/// A tip body on the free edge as the length functions see it, per unit of the beam's mass:
/// μ = m / (ρWL) and j = J2 / (ρWL³) (J2 the inertia about b2, which the slope u3,x turns).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TipLoad {
    pub mu: f64,
    pub j: f64,
}

impl TipLoad {
    /// The tip body of `p` when it sits on the free edge (tip_x = L) and has a mass or a J2;
    /// `None` otherwise (the clamped-free functions then serve).
    pub fn of(p: &Params) -> Option<TipLoad> {
        let beam_mass = p.areal_density * p.width * p.length;
        let load = TipLoad {
            mu: p.tip_mass / beam_mass,
            j: p.tip_inertia_2 / (beam_mass * p.length * p.length),
        };
        (p.tip_x == p.length && (load.mu > 0.0 || load.j > 0.0)).then_some(load)
    }

    /// The moment condition at ξ = 1, f'' = j β⁴ f', as a row on (a, b) of
    /// f = a (cos βξ − cosh βξ) + b (sin βξ − sinh βξ), times 2 e^{−β} (bounded).
    fn moment_row(self, beta: f64) -> [f64; 2] {
        let (c, s, e) = (beta.cos(), beta.sin(), (-beta).exp());
        let (c2, s2) = (2.0 * e * c, 2.0 * e * s);
        // 2 e^{−β} cosh β and 2 e^{−β} sinh β.
        let (ch, sh) = (1.0 + e * e, 1.0 - e * e);
        let l3 = self.j * beta.powi(3);
        [(-c2 - ch) - l3 * (-s2 - sh), (-s2 - sh) - l3 * (c2 - ch)]
    }

    /// The frequency determinant of the moment and the shear (f''' = −μ β⁴ f) conditions
    /// (Blevins' form), times e^{−β}: 1 + cos β cosh β + μβ (cos β sinh β − sin β cosh β)
    /// − jβ³ (sin β cosh β + cos β sinh β) + μjβ⁴ (1 − cos β cosh β), expanded so that its
    /// roots keep every bit (the product of the two rows loses e^β of them).
    fn determinant(self, beta: f64) -> f64 {
        let (c, s, e) = (beta.cos(), beta.sin(), (-beta).exp());
        // 2 e^{−β} cosh β and 2 e^{−β} sinh β.
        let (ch, sh) = (1.0 + e * e, 1.0 - e * e);
        let (l3, ml) = (self.j * beta.powi(3), self.mu * beta);
        2.0 * e + c * ch + ml * (c * sh - s * ch) - l3 * (s * ch + c * sh)
            + l3 * ml * (2.0 * e - c * ch)
    }

    /// The first `count` roots of the frequency determinant, by a scan (steps of 0.005, far
    /// below the roots' spacing of about π) and bisection to the last bit.
    fn roots(self, count: usize) -> Vec<f64> {
        let f = |b: f64| self.determinant(b);
        let mut roots = Vec::with_capacity(count);
        let (step, mut a) = (0.005, 0.005);
        while roots.len() < count {
            let b = a + step;
            if (f(a) > 0.0) != (f(b) > 0.0) {
                roots.push(bisect(f, a, b));
            }
            a = b;
        }
        roots
    }
}

impl BeamFunction {
    /// The first `count` modes of the clamped beam that carries `load` at ξ = 1: the
    /// clamped-free form with the roots of the tip-loaded frequency determinant and the
    /// moment condition's (a, b), normalized to ∫₀¹ f² = 1 by quadrature. They meet the
    /// body's natural end conditions, which the clamped-free functions (no moment and no
    /// shear at ξ = 1) cannot.
    pub fn tip_loaded(load: TipLoad, count: usize) -> Vec<BeamFunction> {
        load.roots(count)
            .into_iter()
            .map(|beta| {
                let (c, s, e) = (beta.cos(), beta.sin(), (-beta).exp());
                let l3 = load.j * beta.powi(3);
                let moment = load.moment_row(beta);
                let (a, b) = (moment[1], -moment[0]);
                // The e^{βξ} coefficient −(a + b) e^β / 2, without the cancellation of a + b:
                // a + b = 2 e^{−β} ((c − s) − l3 (c + s) + (1 + l3) e^{−β}).
                let grow = -((c - s) - l3 * (c + s) + (1.0 + l3) * e);
                let mut f = BeamFunction {
                    kind: BeamKind::ClampedFree,
                    beta,
                    sigma: f64::NAN,
                    a: grow,
                    b: 0.5 * (b - a),
                    c: a,
                    s: b,
                };
                // Unit norm, and f'' > 0 at the root as the clamped-free functions have.
                let scale = f.eval(0.0)[2].signum() / gauss_norm(&f);
                for v in [&mut f.a, &mut f.b, &mut f.c, &mut f.s] {
                    *v *= scale;
                }
                f.sigma = -f.s / f.c;
                f
            })
            .collect()
    }
}

/// sqrt(∫₀¹ f²) by 5-point Gauss on 64 cells (β ≤ 20: a third of a radian per cell).
fn gauss_norm(f: &BeamFunction) -> f64 {
    const CELLS: usize = 64;
    let half = 0.5 / CELLS as f64;
    let mut sum = 0.0;
    for cell in 0..CELLS {
        let centre = (2 * cell + 1) as f64 * half;
        for (g, w) in GAUSS_5 {
            sum += w * half * f.eval(centre + half * g)[0].powi(2);
        }
    }
    sum.sqrt()
}

/// A function ψ(η) across the width.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum WidthFunction {
    /// ψ = 1.
    Translation,
    /// ψ = √3 (2η - 1).
    Rotation,
    /// An elastic free-free beam function.
    Elastic(BeamFunction),
}

impl WidthFunction {
    /// ψ_j, j ≥ 1: 1, √3 (2η - 1), then the elastic free-free functions.
    pub fn new(j: usize) -> Self {
        match j {
            1 => WidthFunction::Translation,
            2 => WidthFunction::Rotation,
            _ => WidthFunction::Elastic(BeamFunction::new(BeamKind::FreeFree, j - 2)),
        }
    }

    /// [ψ, ψ', ψ''] at η (derivatives with respect to η).
    pub fn eval(&self, eta: f64) -> [f64; 3] {
        match self {
            WidthFunction::Translation => [1.0, 0.0, 0.0],
            WidthFunction::Rotation => [SQRT_3 * (2.0 * eta - 1.0), 2.0 * SQRT_3, 0.0],
            WidthFunction::Elastic(f) => {
                let [v, d1, d2, _] = f.eval(eta);
                [v, d1, d2]
            }
        }
    }

    /// The wavenumber of the function (0 for the rigid ones).
    pub fn beta(&self) -> f64 {
        match self {
            WidthFunction::Elastic(f) => f.beta,
            _ => 0.0,
        }
    }
}

/// a_k(ξ) = √2 sin((2k-1) π ξ / 2), k ≥ 1: [a, a'] with respect to ξ.
pub fn axial_function(k: usize, xi: f64) -> [f64; 2] {
    let w = (2 * k - 1) as f64 * FRAC_PI_2;
    [SQRT_2 * (w * xi).sin(), SQRT_2 * w * (w * xi).cos()]
}

/// b_l(η), l = 1, 2: [b, b'] with respect to η.
fn axial_width_function(l: usize, eta: f64) -> [f64; 2] {
    if l == 1 {
        [1.0, 0.0]
    } else {
        [SQRT_3 * (2.0 * eta - 1.0), 2.0 * SQRT_3]
    }
}

/// The assumed-modes basis of one plate: a [`Basis`] of global functions (DOF order in the
/// module docs).
#[derive(Clone, Debug)]
pub struct AssumedModes {
    /// Root x = R, length L, lower edge y = -W/2, width W.
    x0: f64,
    length: f64,
    y0: f64,
    width: f64,
    pub length_functions: Vec<BeamFunction>,
    pub width_functions: Vec<WidthFunction>,
    /// Axial functions a_k for each of s and r ([`N_AXIAL`] unless chosen otherwise).
    pub n_axial: usize,
}

impl AssumedModes {
    /// The basis of `p` with `p.n_modes_length` × `p.n_modes_width` bending functions
    /// (each clamped to 1..=6) and 2 [`N_AXIAL`] functions for each of s and r.
    pub fn new(p: &Params) -> Self {
        Self::with_axial(p, N_AXIAL)
    }

    /// As [`AssumedModes::new`] with `n_axial` ≥ 1 axial functions (convergence studies).
    pub fn with_axial(p: &Params, n_axial: usize) -> Self {
        assert!(n_axial >= 1, "at least one axial function");
        let nl = (p.n_modes_length.max(1) as usize).min(MAX_BEAM_FUNCTIONS);
        let nw = (p.n_modes_width.max(1) as usize).min(MAX_BEAM_FUNCTIONS);
        AssumedModes {
            x0: p.hub_radius,
            length: p.length,
            y0: -0.5 * p.width,
            width: p.width,
            length_functions: match TipLoad::of(p) {
                Some(load) => BeamFunction::tip_loaded(load, nl),
                None => (1..=nl)
                    .map(|i| BeamFunction::new(BeamKind::ClampedFree, i))
                    .collect(),
            },
            width_functions: (1..=nw).map(WidthFunction::new).collect(),
            n_axial,
        }
    }

    pub fn n_length(&self) -> usize {
        self.length_functions.len()
    }

    pub fn n_width(&self) -> usize {
        self.width_functions.len()
    }

    /// Index of q_ij (u3), i, j ≥ 1.
    pub fn dof_u3(&self, i: usize, j: usize) -> usize {
        (i - 1) * self.n_width() + (j - 1)
    }

    /// Index of q^s_kl, k ≥ 1, l ∈ {1, 2}.
    pub fn dof_s(&self, k: usize, l: usize) -> usize {
        self.n_length() * self.n_width() + N_AXIAL_WIDTH * (k - 1) + (l - 1)
    }

    /// Index of q^r_kl, k ≥ 1, l ∈ {1, 2}.
    pub fn dof_r(&self, k: usize, l: usize) -> usize {
        self.dof_s(k, l) + N_AXIAL_WIDTH * self.n_axial
    }
}

impl Basis for AssumedModes {
    fn len(&self) -> usize {
        self.n_length() * self.n_width() + 2 * N_AXIAL_WIDTH * self.n_axial
    }

    fn component(&self, dof: usize) -> usize {
        let bending = self.n_length() * self.n_width();
        match dof {
            d if d < bending => 2,
            d if d < bending + N_AXIAL_WIDTH * self.n_axial => 0,
            _ => 1,
        }
    }

    fn eval(&self, x: f64, y: f64, out: &mut ShapeValues) {
        out.clear();
        let (lx, ly) = (1.0 / self.length, 1.0 / self.width);
        let xi = (x - self.x0) * lx;
        let eta = (y - self.y0) * ly;
        let mut phi = [[0.0; 4]; MAX_BEAM_FUNCTIONS];
        let mut psi = [[0.0; 3]; MAX_BEAM_FUNCTIONS];
        for (v, f) in phi.iter_mut().zip(&self.length_functions) {
            *v = f.eval(xi);
        }
        for (v, f) in psi.iter_mut().zip(&self.width_functions) {
            *v = f.eval(eta);
        }
        for (i, &[f, fx, fxx, _]) in phi[..self.n_length()].iter().enumerate() {
            let (fx, fxx) = (fx * lx, fxx * lx * lx);
            for (j, &[g, gy, gyy]) in psi[..self.n_width()].iter().enumerate() {
                let (gy, gyy) = (gy * ly, gyy * ly * ly);
                let a = self.dof_u3(i + 1, j + 1);
                out.n3[a] = f * g;
                out.n3x[a] = fx * g;
                out.n3y[a] = f * gy;
                out.n3xx[a] = fxx * g;
                out.n3yy[a] = f * gyy;
                out.n3xy[a] = fx * gy;
            }
        }
        for k in 1..=self.n_axial {
            let [f, fx] = axial_function(k, xi);
            let fx = fx * lx;
            for l in 1..=N_AXIAL_WIDTH {
                let [g, gy] = axial_width_function(l, eta);
                let gy = gy * ly;
                let (s, r) = (self.dof_s(k, l), self.dof_r(k, l));
                out.n1[s] = f * g;
                out.n1x[s] = fx * g;
                out.n1y[s] = f * gy;
                out.n2[r] = f * g;
                out.n2x[r] = fx * g;
                out.n2y[r] = f * gy;
            }
        }
    }
}

/// Integration cells (along the length, across the width) for `basis`, for cells spanning at
/// most `radians` of the highest wavenumber of the integrands. The integrands are products of
/// two functions, so that wavenumber is twice the largest β (in ξ: of the beam and the axial
/// functions; in η: of the width functions). At least 4 cells along the length and 2 across
/// (the Kd weights are polynomials, which 5-point Gauss integrates exactly), always an even
/// number across so that y = 0 is a cell boundary.
pub fn quadrature_cells(basis: &AssumedModes, radians: f64) -> (usize, usize) {
    let beta_x = basis
        .length_functions
        .iter()
        .map(|f| f.beta)
        .fold((2 * basis.n_axial - 1) as f64 * FRAC_PI_2, f64::max);
    let beta_y = basis
        .width_functions
        .iter()
        .map(WidthFunction::beta)
        .fold(0.0, f64::max);
    let nx = ((2.0 * beta_x / radians).ceil() as usize).max(4);
    let ny = ((2.0 * beta_y / radians).ceil() as usize).max(2);
    (nx, ny + ny % 2)
}

/// Radians of the highest integrand wavenumber per cell used by [`integrals`]: 5-point Gauss
/// then integrates every matrix to about 1e-10 of its largest entry (doubling the cells changes
/// them by 9e-11 at 4 × 3 functions, 5e-11 at 6 × 6; 1.5 rad costs 1.7 times as much for 5e-12),
/// at a cost of cells × 25 points × n² integrand products.
pub const RADIANS_PER_CELL: f64 = 2.0;

/// The dense integrals (n × n matrices, n-vectors, DOF order of the module docs) of `basis`
/// over the plate of `p`, on `cells` = (along the length, across the width, even) uniform cells.
pub fn integrals_on(p: &Params, basis: &AssumedModes, cells: (usize, usize)) -> Integrals {
    let (nx, ny) = cells;
    assert!(ny % 2 == 0, "cells must not straddle y = 0");
    let mat = Material::from_params(p);
    let n = basis.len();
    let mut out = Integrals::zeros(n);
    let mut scratch = ShapeValues::zeros(n);
    let tip = TipBody::of_params(p);
    let xs = |i: usize| p.hub_radius + p.length * i as f64 / nx as f64;
    // Symmetric about y = 0, with y = 0 exactly a cell boundary.
    let ys = |j: usize| 0.5 * p.width * (2.0 * j as f64 - ny as f64) / ny as f64;
    for i in 0..nx {
        for j in 0..ny {
            let (x, y) = ([xs(i), xs(i + 1)], [ys(j), ys(j + 1)]);
            out.add_rectangle(basis, &mat, x, y, &mut scratch);
            if let Some(tip) = &tip {
                tip.add_cell(&mut out, basis, x, y, &mut scratch);
            }
        }
    }
    out
}

/// The basis of `p` and its integrals on the cells of [`quadrature_cells`] at
/// [`RADIANS_PER_CELL`].
pub fn integrals(p: &Params) -> (AssumedModes, Integrals) {
    let basis = AssumedModes::new(p);
    let cells = quadrature_cells(&basis, RADIANS_PER_CELL);
    let out = integrals_on(p, &basis, cells);
    (basis, out)
}

/// The assumed-modes plate of `p` (validated): n = n_l n_w + 4 [`N_AXIAL`] coordinates on a
/// full dense pattern; tip rows N3 at (R+L, 0), (R+L, +W/2), (R+L, -W/2); the exact rigid-plate
/// mass properties; no clamped DOFs.
pub fn assemble(p: &Params) -> Discrete {
    discretize(p, &AssumedModes::new(p))
}

/// The [`Discrete`] of `basis` (built for `p`) on the cells of [`quadrature_cells`].
pub fn discretize(p: &Params, basis: &AssumedModes) -> Discrete {
    let local = integrals_on(p, basis, quadrature_cells(basis, RADIANS_PER_CELL));
    let n = basis.len();
    let all: Vec<usize> = (0..n).collect();
    let mut disc = Discrete::zeros(
        Pattern::from_groups(n, std::slice::from_ref(&all)),
        RigidBody::of_plate(p),
    );
    let dofs: Vec<Option<usize>> = all.iter().map(|&a| Some(a)).collect();
    disc.scatter(&local, &dofs);
    let mut s = ShapeValues::zeros(n);
    if let Some(tip) = TipBody::of_params(p).filter(|t| t.inertia != [0.0; 3]) {
        disc.rotor = Rotor::new(tip.inertia, tip.rotation_rows(basis, &mut s));
    }
    let c = 0.5 * p.width;
    for (row, y) in disc.tip_rows.iter_mut().zip([0.0, c, -c]) {
        basis.eval(p.free_edge_x(), y, &mut s);
        row.copy_from_slice(&s.n3);
    }
    basis.eval(p.free_edge_x(), 0.0, &mut s);
    disc.tip_in_plane_rows[0].copy_from_slice(&s.n1);
    disc.tip_in_plane_rows[1].copy_from_slice(&s.n2);
    let mesh = crate::plate::fem::mesh::Mesh::new(p);
    disc.root = RootRows::of_basis(basis, &Material::from_params(p), &mesh);
    disc.node_rows = mesh
        .x
        .iter()
        .flat_map(|&x| mesh.y.iter().map(move |&y| (x, y)))
        .map(|(x, y)| {
            basis.eval(x, y, &mut s);
            crate::linalg::sparse_row(&s.n3)
        })
        .collect();
    disc.clamp = None;
    disc
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plate::basis::Basis;
    use crate::plate::basis::GAUSS_5;
    use crate::plate::modal;
    use crate::plate::model::Plate;

    /// ∫₀¹ f g dξ by composite Gauss on `cells` cells (independent of the plate grid).
    fn integrate(f: impl Fn(f64) -> f64, cells: usize) -> f64 {
        let h = 1.0 / cells as f64;
        (0..cells)
            .map(|c| {
                GAUSS_5
                    .iter()
                    .map(|&(g, w)| 0.5 * h * w * f(h * (c as f64 + 0.5 + 0.5 * g)))
                    .sum::<f64>()
            })
            .sum()
    }

    #[test]
    fn beam_roots_match_the_published_values() {
        // Blevins, Formulas for Natural Frequency and Mode Shape, table 8-1 (4 decimals), and
        // to 9 decimals (cantilever 1.875104069, 4.694091133, 7.854757438, 10.995540734,
        // 14.137168391, 17.278759532; free-free 4.730040745, 7.853204624, 10.995607838,
        // 14.137165492).
        let cf = [1.8751, 4.6941, 7.8548];
        let ff = [4.7300, 7.8532];
        for (k, b) in cf.iter().enumerate() {
            assert!((beam_root(BeamKind::ClampedFree, k + 1) - b).abs() < 5e-5);
        }
        for (k, b) in ff.iter().enumerate() {
            assert!((beam_root(BeamKind::FreeFree, k + 1) - b).abs() < 5e-5);
        }
        let cf9 = [
            1.875104069,
            4.694091133,
            7.854757438,
            10.995540734,
            14.137168391,
            17.278759532,
        ];
        let ff9 = [4.730040745, 7.853204624, 10.995607838, 14.137165492];
        for (k, b) in cf9.iter().enumerate() {
            assert!((beam_root(BeamKind::ClampedFree, k + 1) - b).abs() < 2e-9);
        }
        for (k, b) in ff9.iter().enumerate() {
            assert!((beam_root(BeamKind::FreeFree, k + 1) - b).abs() < 2e-9);
        }
    }

    #[test]
    fn beam_functions_are_orthonormal_and_meet_their_boundary_conditions() {
        let cf: Vec<_> = (1..=6)
            .map(|k| BeamFunction::new(BeamKind::ClampedFree, k))
            .collect();
        let ff: Vec<_> = (1..=6).map(WidthFunction::new).collect();
        for (i, fi) in cf.iter().enumerate() {
            for (j, fj) in cf.iter().enumerate() {
                let m = integrate(|x| fi.eval(x)[0] * fj.eval(x)[0], 200);
                let k = integrate(|x| fi.eval(x)[2] * fj.eval(x)[2], 200);
                let delta = if i == j { 1.0 } else { 0.0 };
                assert!((m - delta).abs() < 1e-12, "φ{i}φ{j}: {m}");
                assert!((k - delta * fi.beta.powi(4)).abs() < 1e-10 * fi.beta.powi(4));
            }
            // Clamped: f(0) = f'(0) = 0; free: f''(1) = f'''(1) = 0; tip value ±2.
            let [v0, d0, ..] = fi.eval(0.0);
            let [v1, _, m1, s1] = fi.eval(1.0);
            let b = fi.beta;
            assert!(v0.abs() < 1e-14 && d0.abs() < 1e-14 * b);
            assert!(m1.abs() < 1e-12 * b * b && s1.abs() < 1e-12 * b * b * b);
            assert!((v1.abs() - 2.0).abs() < 1e-12);
            // ∫₀¹ φ = 2σ/β (Blevins).
            let mean = integrate(|x| fi.eval(x)[0], 200);
            assert!((mean - 2.0 * fi.sigma / b).abs() < 1e-13);
        }
        for (i, fi) in ff.iter().enumerate() {
            for (j, fj) in ff.iter().enumerate() {
                let m = integrate(|x| fi.eval(x)[0] * fj.eval(x)[0], 200);
                let delta = if i == j { 1.0 } else { 0.0 };
                assert!((m - delta).abs() < 1e-12, "ψ{i}ψ{j}: {m}");
            }
            if let WidthFunction::Elastic(f) = fi {
                let b = f.beta;
                for x in [0.0, 1.0] {
                    let [v, _, m, s] = f.eval(x);
                    assert!(m.abs() < 1e-12 * b * b && s.abs() < 1e-12 * b * b * b);
                    assert!((v.abs() - 2.0).abs() < 1e-12);
                }
            }
        }
    }

    #[test]
    fn tip_loaded_functions_are_the_tip_loaded_beam_modes() {
        // No load: the clamped-free functions themselves. Measured errors are round-off (the
        // worst: shear 3.4e-14 β⁴, the loaded mass orthogonality 7.2e-14); bounds 3-30x.
        let bare = BeamFunction::tip_loaded(TipLoad { mu: 0.0, j: 0.0 }, 6);
        for (k, f) in bare.iter().enumerate() {
            let g = BeamFunction::new(BeamKind::ClampedFree, k + 1);
            assert!((f.beta - g.beta).abs() < 1e-14 * g.beta);
            for x in [0.0, 0.3, 0.7, 1.0] {
                for (a, b) in f.eval(x).iter().zip(g.eval(x)) {
                    assert!((a - b).abs() < 1e-14 * g.beta.powi(3), "mode {k} at {x}");
                }
            }
        }
        // μ = 1: β1 = 1.24792 (Blevins, table 8-1, a cantilever with a tip mass).
        assert!((TipLoad { mu: 1.0, j: 0.0 }.roots(1)[0] - 1.247_92).abs() < 1e-5);
        for load in [
            TipLoad { mu: 2.0, j: 0.0 },
            TipLoad { mu: 0.5, j: 0.002 },
            TipLoad { mu: 3.0, j: 0.05 },
        ] {
            let fs = BeamFunction::tip_loaded(load, 6);
            for (i, fi) in fs.iter().enumerate() {
                let b4 = fi.beta.powi(4);
                let [v0, d0, ..] = fi.eval(0.0);
                let [v1, d1, m1, s1] = fi.eval(1.0);
                assert!(v0.abs() < 1e-14 && d0.abs() < 1e-14 * fi.beta);
                // The body's natural conditions: f'' = j β⁴ f', f''' = −μ β⁴ f.
                assert!(
                    (m1 - load.j * b4 * d1).abs() < 1e-14 * b4,
                    "{load:?} {i}: moment"
                );
                assert!(
                    (s1 + load.mu * b4 * v1).abs() < 1e-13 * b4,
                    "{load:?} {i}: shear"
                );
                assert!((integrate(|x| fi.eval(x)[0].powi(2), 200) - 1.0).abs() < 1e-14);
                // Modes of the loaded beam: orthogonal in its mass, ∫ f g + μ f(1) g(1) +
                // j f'(1) g'(1), and in its stiffness ∫ f'' g''.
                for fk in &fs[..i] {
                    let [w1, e1, ..] = fk.eval(1.0);
                    let m = integrate(|x| fi.eval(x)[0] * fk.eval(x)[0], 200)
                        + load.mu * v1 * w1
                        + load.j * d1 * e1;
                    let k = integrate(|x| fi.eval(x)[2] * fk.eval(x)[2], 200);
                    assert!(m.abs() < 3e-13, "{load:?} {i}: mass {m:e}");
                    assert!(k.abs() < 1e-14 * b4, "{load:?} {i}: stiffness {k:e}");
                }
            }
        }
    }

    #[test]
    fn derivatives_match_finite_differences() {
        let h = 1e-5;
        for k in 1..=6 {
            for kind in [BeamKind::ClampedFree, BeamKind::FreeFree] {
                let f = BeamFunction::new(kind, k);
                let b = f.beta;
                for &x in &[0.1, 0.37, 0.62, 0.9] {
                    let (lo, hi, mid) = (f.eval(x - h), f.eval(x + h), f.eval(x));
                    for d in 0..3 {
                        let fd = (hi[d] - lo[d]) / (2.0 * h);
                        let scale = b.powi(d as i32 + 1);
                        assert!(
                            (fd - mid[d + 1]).abs() < 1e-7 * scale,
                            "{kind:?} {k} d{d}: {fd} vs {}",
                            mid[d + 1]
                        );
                    }
                }
            }
        }
        // The basis: chain rule to x, y on a plate that is not the unit square.
        let p = Params {
            hub_radius: 0.3,
            length: 1.7,
            width: 0.6,
            ..Params::assumed_modes(4, 5)
        };
        let basis = AssumedModes::new(&p);
        let n = basis.len();
        let (x, y) = (1.1, 0.13);
        let at = |x: f64, y: f64| {
            let mut s = ShapeValues::zeros(n);
            basis.eval(x, y, &mut s);
            s
        };
        let s0 = at(x, y);
        let (xm, xp, ym, yp) = (at(x - h, y), at(x + h, y), at(x, y - h), at(x, y + h));
        let cd = |m: &Vec<f64>, p: &Vec<f64>, a: usize| (p[a] - m[a]) / (2.0 * h);
        for a in 0..n {
            let checks = [
                (cd(&xm.n3, &xp.n3, a), s0.n3x[a]),
                (cd(&ym.n3, &yp.n3, a), s0.n3y[a]),
                (cd(&xm.n3x, &xp.n3x, a), s0.n3xx[a]),
                (cd(&ym.n3y, &yp.n3y, a), s0.n3yy[a]),
                (cd(&ym.n3x, &yp.n3x, a), s0.n3xy[a]),
                (cd(&xm.n1, &xp.n1, a), s0.n1x[a]),
                (cd(&ym.n1, &yp.n1, a), s0.n1y[a]),
                (cd(&xm.n2, &xp.n2, a), s0.n2x[a]),
                (cd(&ym.n2, &yp.n2, a), s0.n2y[a]),
            ];
            for (k, (fd, exact)) in checks.into_iter().enumerate() {
                assert!(
                    (fd - exact).abs() < 1e-6 * (1.0 + exact.abs()),
                    "{a} {k}: {fd} vs {exact}"
                );
            }
        }
    }

    #[test]
    fn mass_is_rho_l_w_times_identity() {
        // Orthonormal functions: every M_ii is ρLW I, so the mass of each coordinate sums to the
        // plate mass ρLW; the cross blocks are the (independent) products ∫φ_i a_k etc.
        for (nl, nw) in [(4, 3), (6, 6)] {
            let p = Params::assumed_modes(nl, nw);
            let disc = assemble(&p);
            let mass = p.areal_density * p.length * p.width;
            let n = disc.n();
            for blk in 0..3 {
                let m = disc.pattern.to_dense(&disc.m[blk][blk]);
                let basis = AssumedModes::new(&p);
                let range = match blk {
                    0 => basis.dof_s(1, 1)..basis.dof_r(1, 1),
                    1 => basis.dof_r(1, 1)..n,
                    _ => 0..basis.dof_s(1, 1),
                };
                for a in 0..n {
                    for b in 0..n {
                        let expect = if a == b && range.contains(&a) {
                            mass
                        } else {
                            0.0
                        };
                        assert!(
                            (m[(a, b)] - expect).abs() < 1e-10 * mass,
                            "M{blk}{blk} ({a},{b}) = {}",
                            m[(a, b)]
                        );
                    }
                }
            }
            // Z3 of q_i1 is ρLW ∫φ_i = ρLW 2σ_i/β_i; of q_ij, j > 1, zero.
            let basis = AssumedModes::new(&p);
            for (i, f) in basis.length_functions.iter().enumerate() {
                for j in 1..=basis.n_width() {
                    let z = disc.z[2][basis.dof_u3(i + 1, j)];
                    let expect = if j == 1 {
                        mass * 2.0 * f.sigma / f.beta
                    } else {
                        0.0
                    };
                    assert!((z - expect).abs() < 1e-10 * mass);
                }
            }
        }
    }

    /// Largest change of any integral, relative to the largest entry of its matrix or vector,
    /// between the cells of `radians` and twice as many in each direction.
    pub(crate) fn quadrature_change(p: &Params, radians: f64) -> f64 {
        let basis = AssumedModes::new(p);
        let (nx, ny) = quadrature_cells(&basis, radians);
        let coarse = integrals_on(p, &basis, (nx, ny));
        let fine = integrals_on(p, &basis, (2 * nx, 2 * ny));
        let rel = |a: &nalgebra::DMatrix<f64>, b: &nalgebra::DMatrix<f64>| {
            (a - b).amax() / b.amax().max(1e-300)
        };
        let relv = |a: &nalgebra::DVector<f64>, b: &nalgebra::DVector<f64>| {
            (a - b).amax() / b.amax().max(1e-300)
        };
        let mut worst = rel(&coarse.k, &fine.k);
        for l in 0..6 {
            worst = worst.max(rel(&coarse.kd[l], &fine.kd[l]));
        }
        for i in 0..3 {
            for j in 0..3 {
                worst = worst.max((&coarse.m[i][j] - &fine.m[i][j]).amax() / fine.m[2][2].amax());
            }
            for (c, f) in [
                (&coarse.z[i], &fine.z[i]),
                (&coarse.x[i], &fine.x[i]),
                (&coarse.y[i], &fine.y[i]),
            ] {
                worst = worst.max(relv(c, f));
            }
        }
        worst
    }

    #[test]
    fn quadrature_grid_is_converged() {
        // Doubling the cells changes no integral by more than 1e-9 of its matrix's largest
        // entry (default counts, every matrix and vector; measured 9.1e-11).
        let change = quadrature_change(&Params::assumed_modes(4, 3), RADIANS_PER_CELL);
        assert!(change < 1e-9, "{change:e}");
    }

    fn plate(p: &Params) -> Plate {
        Plate::try_new(p).expect("valid parameters")
    }

    #[test]
    fn paper_plate_first_frequency_is_the_beam_function_value() {
        // Published: converged Kirchhoff 12.57 rad/s; beam-function assumed modes (3×3 to 4×3)
        // about 12.72, so the default 4 × 3 must be above 12.57 and within 1.5 % of it.
        // Measured: 12.7157 rad/s (+1.16 %); 3 × 3 gives 12.7244, 6 × 6 12.6642.
        let w = modal::frequencies(
            plate(&Params::assumed_modes(4, 3)).system(),
            [0.0; 3],
            false,
            4,
        )
        .unwrap();
        let w1 = w[0];
        assert!(w1 > 12.57 && w1 < 12.57 * 1.015, "ω1 = {w1}");
    }

    #[test]
    fn beam_limit_first_frequency() {
        // ν = 0: ω1 = β1² sqrt(D/(ρL⁴)), β1 = 1.875104069; the plate's mode is the beam's
        // (cylindrical bending), and it lies in the span (the first length function times the
        // constant width function), so Rayleigh-Ritz returns it up to quadrature. Measured
        // 1.6e-15 (1 × 1) and 1.4e-13 (4 × 3); bound 1e-11 (it was a 5e-4 smoke bound against
        // 1.87510², itself 4.3e-6 off the root).
        for (nl, nw) in [(1, 1), (4, 3)] {
            let p = Params {
                poisson_ratio: 0.0,
                ..Params::assumed_modes(nl, nw)
            };
            let d = p.youngs_modulus * p.thickness.powi(3) / 12.0;
            let exact = crate::reference::CANTILEVER_BETA1.powi(2)
                * (d / (p.areal_density * p.length.powi(4))).sqrt();
            let w = modal::frequencies(plate(&p).system(), [0.0; 3], false, 1).unwrap()[0];
            println!("{nl}×{nw}: {w} vs {exact} ({:.1e})", w / exact - 1.0);
            assert!((w / exact - 1.0).abs() < 1e-11, "{nl}×{nw}: {w} vs {exact}");
        }
    }

    /// λ = ω sqrt(ρL⁴/D) of the ν = 0 strip spinning about a3 at γ = Ω sqrt(ρL⁴/D).
    fn rotating_beam_lambda(n_l: i32, n_w: i32, gamma: f64) -> f64 {
        let p = Params {
            poisson_ratio: 0.0,
            ..Params::assumed_modes(n_l, n_w)
        };
        let scale = (p.areal_density * p.length.powi(4) / p.bending_stiffness()).sqrt();
        let sys = plate(&p);
        let w = modal::frequencies(sys.system(), [0.0, 0.0, gamma / scale], false, 1).unwrap();
        w[0] * scale
    }

    #[test]
    fn rotating_beam_about_a3_follows_the_published_table() {
        // Rotating cantilever, hub radius 0 (Wright et al. 1982, Yoo & Shin 1998).
        // Measured largest errors (at γ = 10): 0.060 % with the default 4 × 3 functions,
        // 0.012 % with 6 × 3; below γ = 5 both are within 0.01 %.
        let table = crate::reference::ROTATING_BEAM;
        for (n_l, tol) in [(4, 1e-3), (6, 3e-4)] {
            for (gamma, lambda) in table {
                let l = rotating_beam_lambda(n_l, 3, gamma);
                assert!(
                    (l / lambda - 1.0).abs() < tol,
                    "{n_l}: γ = {gamma}: λ = {l} vs {lambda}"
                );
            }
        }
    }

    #[test]
    fn traditional_model_softens_by_the_spin_squared() {
        // Without the Kd terms and the gyroscopic coupling, a spin Ω about a2 adds -Ω² M33 to
        // the bending block and nothing else: ω1² = ω0² - Ω², a divergence past ω0.
        let p = Params {
            dynamic_stiffening: false,
            ..Params::assumed_modes(4, 3)
        };
        let sys = plate(&p);
        let w0 = modal::frequencies(sys.system(), [0.0; 3], false, 1).unwrap()[0];
        for omega in [5.0, 10.0, 12.0, 15.0, 20.0] {
            let w = modal::frequencies(sys.system(), [0.0, omega, 0.0], false, 1).unwrap()[0];
            let w2 = w * w.abs();
            assert!(
                (w2 - (w0 * w0 - omega * omega)).abs() < 1e-9 * w0 * w0,
                "Ω = {omega}: ω1 = {w}"
            );
        }
    }

    #[test]
    #[ignore = "study: quadrature accuracy against cost (cargo test --release -- --ignored)"]
    fn am_study_quadrature() {
        for (nl, nw) in [(4, 3), (6, 6)] {
            for radians in [1.0, 1.5, 2.0, 2.5, 3.0] {
                let p = Params::assumed_modes(nl, nw);
                let cells = quadrature_cells(&AssumedModes::new(&p), radians);
                let t = std::time::Instant::now();
                let _ = integrals(&p);
                let dt = t.elapsed();
                println!(
                    "{nl}x{nw} {radians} rad/cell {cells:?}: doubling changes {:.2e} (assembly {dt:?})",
                    quadrature_change(&p, radians)
                );
            }
        }
    }
}
