//! The integrands shared by both discretizations.
//!
//! A [`Basis`] gives, at a point (x, y) of the plate, the rows N1 (for s), N2 (for r) and N3
//! (for u3) of the interpolation q ↦ (s, r, u3) and their derivatives. The finite element
//! (one element's 20 DOFs) and the assumed modes (global functions) are both bases, so every
//! matrix of the model is integrated by the same code:
//!
//! - K = ∫ β1 (s,x² + r,y² + 2ν s,x r,y) + β2 (s,y + r,x)² + D (bending, Kirchhoff) dA
//! - M_ij = ∫ ρ N_iᵀ N_j,  Z_i = ∫ ρ N_iᵀ,  X_i = ∫ ρ x N_iᵀ,  Y_i = ∫ ρ y N_iᵀ
//! - Kd = ∫ w(x, y) N3,xᵀ N3,x dA (Kd1, Kd1X, Kd1Y) or ∫ w N3,yᵀ N3,y dA (Kd2, Kd2X, Kd2Y),
//!   with the weights of [`kd_weights`] (docs/DERIVATION.md).

use nalgebra::{DMatrix, DVector};

/// Plate constants entering the integrands.
#[derive(Clone, Copy, Debug)]
pub struct Material {
    /// Membrane stiffness β1 = E h / (1 - ν²).
    pub beta1: f64,
    /// Shear membrane stiffness β2 = G h.
    pub beta2: f64,
    /// Bending stiffness D.
    pub d: f64,
    pub nu: f64,
    /// Mass per unit area ρ.
    pub rho: f64,
    /// Tip coordinate x_t = R + L.
    pub x_tip: f64,
    /// Half width c = W / 2.
    pub half_width: f64,
    /// Thickness h (Q11 = A11 / h).
    pub thickness: f64,
}

impl Material {
    pub fn from_params(p: &crate::plate::params::Params) -> Self {
        let (e, nu, h) = (p.youngs_modulus, p.poisson_ratio, p.thickness);
        Material {
            beta1: e * h / (1.0 - nu * nu),
            beta2: e * h / (2.0 * (1.0 + nu)),
            d: p.bending_stiffness(),
            nu,
            rho: p.areal_density,
            x_tip: p.tip_x(),
            half_width: 0.5 * p.width,
            thickness: h,
        }
    }

    /// A11: n_x = A11 ε_x where ε_y = 0 (the clamped edge).
    pub fn a11(&self) -> f64 {
        self.beta1
    }

    /// D11: m_x = D11 κ_x where κ_y = 0.
    pub fn d11(&self) -> f64 {
        self.d
    }

    /// Q11: σ_x = Q11 ε_x where ε_y = 0.
    pub fn q11(&self) -> f64 {
        self.beta1 / self.thickness
    }
}

/// Values of the basis rows at one point; each field has `len` entries.
#[derive(Clone, Debug)]
pub struct ShapeValues {
    pub n1: Vec<f64>,
    pub n1x: Vec<f64>,
    pub n1y: Vec<f64>,
    pub n2: Vec<f64>,
    pub n2x: Vec<f64>,
    pub n2y: Vec<f64>,
    pub n3: Vec<f64>,
    pub n3x: Vec<f64>,
    pub n3y: Vec<f64>,
    pub n3xx: Vec<f64>,
    pub n3yy: Vec<f64>,
    pub n3xy: Vec<f64>,
}

impl ShapeValues {
    pub fn zeros(len: usize) -> Self {
        let z = || vec![0.0; len];
        ShapeValues {
            n1: z(),
            n1x: z(),
            n1y: z(),
            n2: z(),
            n2x: z(),
            n2y: z(),
            n3: z(),
            n3x: z(),
            n3y: z(),
            n3xx: z(),
            n3yy: z(),
            n3xy: z(),
        }
    }

    pub fn len(&self) -> usize {
        self.n1.len()
    }

    pub fn is_empty(&self) -> bool {
        self.n1.is_empty()
    }

    /// Resets every entry to zero (bases fill only their non-zero entries).
    pub fn clear(&mut self) {
        for v in [
            &mut self.n1,
            &mut self.n1x,
            &mut self.n1y,
            &mut self.n2,
            &mut self.n2x,
            &mut self.n2y,
            &mut self.n3,
            &mut self.n3x,
            &mut self.n3y,
            &mut self.n3xx,
            &mut self.n3yy,
            &mut self.n3xy,
        ] {
            v.fill(0.0);
        }
    }
}

/// A set of interpolation functions for (s, r, u3).
pub trait Basis {
    /// Number of generalized coordinates.
    fn len(&self) -> usize;
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// Which displacement coordinate `dof` interpolates: 0 for s, 1 for r, 2 for u3. Each
    /// coordinate of both discretizations moves exactly one of them, which lets the
    /// integrands skip the blocks that are structurally zero.
    fn component(&self, dof: usize) -> usize;
    /// Fills `out` (of length `len()`) at the plate point (x, y).
    fn eval(&self, x: f64, y: f64, out: &mut ShapeValues);
}

/// Index of each dynamic-stiffness matrix in [`Integrals::kd`] and in
/// [`crate::plate::hub::HubMotion::kd_coefficients`].
pub const KD_NAMES: [&str; 6] = ["Kd1", "Kd1X", "Kd1Y", "Kd2", "Kd2X", "Kd2Y"];

/// The six geometric-stiffness weights at (x, y): [Kd1, Kd1X, Kd1Y] multiply N3,xᵀN3,x and
/// [Kd2, Kd2X, Kd2Y] multiply N3,yᵀN3,y. sgn(y) jumps at y = 0, so integration cells must not
/// straddle the centreline; at y = 0 exactly the weight is taken as 0 (a set of measure zero).
pub fn kd_weights(m: &Material, x: f64, y: f64) -> [f64; 6] {
    let (xt, c, rho) = (m.x_tip, m.half_width, m.rho);
    let sgn = if y > 0.0 {
        1.0
    } else if y < 0.0 {
        -1.0
    } else {
        0.0
    };
    let edge = sgn * (c - y.abs());
    [
        rho * (xt - x),
        rho * (xt * xt - x * x) / 2.0,
        rho * y * (xt - x),
        rho * edge,
        rho * x * edge,
        rho * (c * c - y * y) / 2.0,
    ]
}

/// Dense integrals of one basis over a region.
#[derive(Clone, Debug)]
pub struct Integrals {
    /// Elastic stiffness (membrane + bending).
    pub k: DMatrix<f64>,
    /// Mass blocks M_ij = ∫ρ N_iᵀ N_j, i, j ∈ {0, 1, 2} for (s, r, u3).
    pub m: [[DMatrix<f64>; 3]; 3],
    /// Dynamic-stiffness matrices in the order of [`KD_NAMES`].
    pub kd: [DMatrix<f64>; 6],
    /// Z_i = ∫ρ N_iᵀ, X_i = ∫ρ x N_iᵀ, Y_i = ∫ρ y N_iᵀ.
    pub z: [DVector<f64>; 3],
    pub x: [DVector<f64>; 3],
    pub y: [DVector<f64>; 3],
}

impl Integrals {
    pub fn zeros(n: usize) -> Self {
        let mz = || DMatrix::zeros(n, n);
        let vz = || DVector::zeros(n);
        Integrals {
            k: mz(),
            m: std::array::from_fn(|_| std::array::from_fn(|_| mz())),
            kd: std::array::from_fn(|_| mz()),
            z: std::array::from_fn(|_| vz()),
            x: std::array::from_fn(|_| vz()),
            y: std::array::from_fn(|_| vz()),
        }
    }

    /// Adds the integrand at one quadrature point of weight `w` (including the Jacobian);
    /// `component[a]` is the coordinate DOF `a` moves (see [`Basis::component`]).
    pub fn add_point(
        &mut self,
        mat: &Material,
        x: f64,
        y: f64,
        w: f64,
        s: &ShapeValues,
        component: &[usize],
    ) {
        let n = s.len();
        let rows = [&s.n1, &s.n2, &s.n3];
        let kdw = kd_weights(mat, x, y);
        let (b1, b2, d, nu, rho) = (mat.beta1, mat.beta2, mat.d, mat.nu, mat.rho);
        for a in 0..n {
            let ca = component[a];
            let va = rows[ca][a];
            self.z[ca][a] += w * rho * va;
            self.x[ca][a] += w * rho * x * va;
            self.y[ca][a] += w * rho * y * va;
            let shear_a = s.n1y[a] + s.n2x[a];
            for b in 0..n {
                let cb = component[b];
                self.m[ca][cb][(a, b)] += w * rho * va * rows[cb][b];
                if ca == 2 && cb == 2 {
                    let bending = d
                        * (s.n3xx[a] * s.n3xx[b]
                            + s.n3yy[a] * s.n3yy[b]
                            + nu * (s.n3xx[a] * s.n3yy[b] + s.n3yy[a] * s.n3xx[b])
                            + 2.0 * (1.0 - nu) * s.n3xy[a] * s.n3xy[b]);
                    self.k[(a, b)] += w * bending;
                    let gx = s.n3x[a] * s.n3x[b];
                    let gy = s.n3y[a] * s.n3y[b];
                    for (l, kd) in self.kd.iter_mut().enumerate() {
                        kd[(a, b)] += w * kdw[l] * if l < 3 { gx } else { gy };
                    }
                } else if ca != 2 && cb != 2 {
                    let shear_b = s.n1y[b] + s.n2x[b];
                    let membrane = b1
                        * (s.n1x[a] * s.n1x[b]
                            + s.n2y[a] * s.n2y[b]
                            + nu * (s.n1x[a] * s.n2y[b] + s.n2y[a] * s.n1x[b]))
                        + b2 * shear_a * shear_b;
                    self.k[(a, b)] += w * membrane;
                }
            }
        }
    }

    /// Integrates `basis` over the rectangle [x0, x1] × [y0, y1] with a `GAUSS_5` tensor rule.
    pub fn add_rectangle(
        &mut self,
        basis: &impl Basis,
        mat: &Material,
        x: [f64; 2],
        y: [f64; 2],
        scratch: &mut ShapeValues,
    ) {
        let (hx, hy) = (0.5 * (x[1] - x[0]), 0.5 * (y[1] - y[0]));
        let (cx, cy) = (0.5 * (x[1] + x[0]), 0.5 * (y[1] + y[0]));
        let component: Vec<usize> = (0..basis.len()).map(|a| basis.component(a)).collect();
        for (gi, wi) in GAUSS_5 {
            for (gj, wj) in GAUSS_5 {
                let (px, py) = (cx + hx * gi, cy + hy * gj);
                basis.eval(px, py, scratch);
                self.add_point(mat, px, py, wi * wj * hx * hy, scratch, &component);
            }
        }
    }
}

/// 5-point Gauss-Legendre rule on [-1, 1]: exact to degree 9, so exact for every ACM integrand,
/// the weighted Kd ones included.
pub const GAUSS_5: [(f64, f64); 5] = [
    (-0.906_179_845_938_664, 0.236_926_885_056_189_1),
    (-0.538_469_310_105_683, 0.478_628_670_499_366_5),
    (0.0, 0.568_888_888_888_888_9),
    (0.538_469_310_105_683, 0.478_628_670_499_366_5),
    (0.906_179_845_938_664, 0.236_926_885_056_189_1),
];
