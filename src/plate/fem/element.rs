//! One 4-node rectangular plate element: bilinear membrane functions for s and r, the 12-DOF
//! ACM (Adini-Clough-Melosh) bending element for u3.
//!
//! Element DOF order: node n = 0..4 (corners (-,-), (+,-), (+,+), (-,+)), then per node
//! [s, r, u3, θx, θy] with θx = u3,y and θy = -u3,x: index 5 n + k.
//!
//! ACM: u3 = P(ξ, η) · C q_b with the 12-term polynomial
//! P = {1, ξ, η, ξ², ξη, η², ξ³, ξ²η, ξη², η³, ξ³η, ξη³} in the normalized coordinates
//! ξ = (x - x_c)/a, η = (y - y_c)/b (a, b the half sizes) and C the inverse of the nodal
//! interpolation matrix; working in ξ, η keeps that matrix well conditioned for any size.

use crate::plate::basis::{Basis, Integrals, Material, ShapeValues};
use nalgebra::{SMatrix, SVector};

/// DOFs per node and per element.
pub const NODE_DOFS: usize = 5;
pub const ELEMENT_DOFS: usize = 4 * NODE_DOFS;
/// Local corner signs (ξ_n, η_n).
pub const CORNERS: [(f64, f64); 4] = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)];

/// The element's shape functions, a [`Basis`] of 20 functions on its rectangle.
#[derive(Clone, Debug)]
pub struct AcmElement {
    center: (f64, f64),
    half: (f64, f64),
    /// Polynomial coefficients of the 12 bending functions: column j is function j.
    coeffs: SMatrix<f64, 12, 12>,
}

/// P and its ξ, η derivatives (first and second) at (ξ, η).
fn polynomial(xi: f64, eta: f64) -> [SVector<f64, 12>; 6] {
    let (x, y) = (xi, eta);
    let p = [
        1.0,
        x,
        y,
        x * x,
        x * y,
        y * y,
        x * x * x,
        x * x * y,
        x * y * y,
        y * y * y,
        x * x * x * y,
        x * y * y * y,
    ];
    let px = [
        0.0,
        1.0,
        0.0,
        2.0 * x,
        y,
        0.0,
        3.0 * x * x,
        2.0 * x * y,
        y * y,
        0.0,
        3.0 * x * x * y,
        y * y * y,
    ];
    let py = [
        0.0,
        0.0,
        1.0,
        0.0,
        x,
        2.0 * y,
        0.0,
        x * x,
        2.0 * x * y,
        3.0 * y * y,
        x * x * x,
        3.0 * x * y * y,
    ];
    let pxx = [
        0.0,
        0.0,
        0.0,
        2.0,
        0.0,
        0.0,
        6.0 * x,
        2.0 * y,
        0.0,
        0.0,
        6.0 * x * y,
        0.0,
    ];
    let pyy = [
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        2.0,
        0.0,
        0.0,
        2.0 * x,
        6.0 * y,
        0.0,
        6.0 * x * y,
    ];
    let pxy = [
        0.0,
        0.0,
        0.0,
        0.0,
        1.0,
        0.0,
        0.0,
        2.0 * x,
        2.0 * y,
        0.0,
        3.0 * x * x,
        3.0 * y * y,
    ];
    [p, px, py, pxx, pyy, pxy].map(SVector::from)
}

impl AcmElement {
    /// The element on [x0, x1] × [y0, y1].
    pub fn new(x: [f64; 2], y: [f64; 2]) -> Self {
        let half = (0.5 * (x[1] - x[0]), 0.5 * (y[1] - y[0]));
        let center = (0.5 * (x[0] + x[1]), 0.5 * (y[0] + y[1]));
        // Rows: the nodal values (w, θx = w,y, θy = -w,x) of each polynomial term.
        let mut a = SMatrix::<f64, 12, 12>::zeros();
        for (n, &(xi, eta)) in CORNERS.iter().enumerate() {
            let [p, px, py, ..] = polynomial(xi, eta);
            a.set_row(3 * n, &p.transpose());
            a.set_row(3 * n + 1, &(py / half.1).transpose());
            a.set_row(3 * n + 2, &(-px / half.0).transpose());
        }
        let coeffs = a
            .try_inverse()
            .expect("the ACM interpolation matrix is regular");
        AcmElement {
            center,
            half,
            coeffs,
        }
    }

    /// The element's integrals (20 × 20 matrices, 20-vectors), exact by 5 × 5 Gauss.
    pub fn integrals(&self, mat: &Material) -> Integrals {
        let mut out = Integrals::zeros(ELEMENT_DOFS);
        let mut scratch = ShapeValues::zeros(ELEMENT_DOFS);
        let (cx, cy) = self.center;
        let (a, b) = self.half;
        out.add_rectangle(self, mat, [cx - a, cx + a], [cy - b, cy + b], &mut scratch);
        out
    }
}

impl Basis for AcmElement {
    fn len(&self) -> usize {
        ELEMENT_DOFS
    }

    fn component(&self, dof: usize) -> usize {
        (dof % NODE_DOFS).min(2)
    }

    fn eval(&self, x: f64, y: f64, out: &mut ShapeValues) {
        let (a, b) = self.half;
        let xi = (x - self.center.0) / a;
        let eta = (y - self.center.1) / b;
        // Bilinear membrane functions.
        for (n, &(xn, yn)) in CORNERS.iter().enumerate() {
            let (fx, fy) = (1.0 + xn * xi, 1.0 + yn * eta);
            let (val, dx, dy) = (0.25 * fx * fy, 0.25 * xn * fy / a, 0.25 * yn * fx / b);
            let (s, r) = (NODE_DOFS * n, NODE_DOFS * n + 1);
            out.n1[s] = val;
            out.n1x[s] = dx;
            out.n1y[s] = dy;
            out.n2[r] = val;
            out.n2x[r] = dx;
            out.n2y[r] = dy;
        }
        // ACM bending functions: function j = coeffs column j, element DOF 5 n + 2 + k.
        let [p, px, py, pxx, pyy, pxy] = polynomial(xi, eta);
        let row = |v: &SVector<f64, 12>| v.transpose() * self.coeffs;
        let (w, wx, wy) = (row(&p), row(&px) / a, row(&py) / b);
        let (wxx, wyy, wxy) = (
            row(&pxx) / (a * a),
            row(&pyy) / (b * b),
            row(&pxy) / (a * b),
        );
        for j in 0..12 {
            let dof = NODE_DOFS * (j / 3) + 2 + j % 3;
            out.n3[dof] = w[j];
            out.n3x[dof] = wx[j];
            out.n3y[dof] = wy[j];
            out.n3xx[dof] = wxx[j];
            out.n3yy[dof] = wyy[j];
            out.n3xy[dof] = wxy[j];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plate::params::Params;

    fn element() -> (AcmElement, Material) {
        (
            AcmElement::new([0.25, 0.5], [0.0, 0.125]),
            Material::from_params(&Params::default()),
        )
    }

    /// Element DOF vector of a field given by its nodal values.
    fn nodal(e: &AcmElement, f: impl Fn(f64, f64) -> [f64; 5]) -> nalgebra::DVector<f64> {
        let mut q = nalgebra::DVector::zeros(ELEMENT_DOFS);
        for (n, &(xi, eta)) in CORNERS.iter().enumerate() {
            let v = f(e.center.0 + xi * e.half.0, e.center.1 + eta * e.half.1);
            for k in 0..5 {
                q[5 * n + k] = v[k];
            }
        }
        q
    }

    #[test]
    fn shape_functions_interpolate_their_nodal_values() {
        let (e, _) = element();
        let mut s = ShapeValues::zeros(ELEMENT_DOFS);
        // A cubic w = x³ + 2 x y - y² is in the ACM space, so it is reproduced everywhere.
        let w = |x: f64, y: f64| x * x * x + 2.0 * x * y - y * y;
        let q = nodal(&e, |x, y| {
            [
                0.0,
                0.0,
                w(x, y),
                2.0 * x - 2.0 * y,
                -(3.0 * x * x + 2.0 * y),
            ]
        });
        for &(x, y) in &[(0.3, 0.02), (0.41, 0.1), (0.25, 0.125)] {
            e.eval(x, y, &mut s);
            let val: f64 = s.n3.iter().zip(q.iter()).map(|(a, b)| a * b).sum();
            let wxx: f64 = s.n3xx.iter().zip(q.iter()).map(|(a, b)| a * b).sum();
            assert!((val - w(x, y)).abs() < 1e-13, "{val} vs {}", w(x, y));
            assert!((wxx - 6.0 * x).abs() < 1e-10);
        }
    }

    #[test]
    fn element_matrices_are_symmetric_with_rigid_null_space() {
        let (e, mat) = element();
        let i = e.integrals(&mat);
        let k = &i.k;
        let scale = k.amax();
        assert!((k - k.transpose()).amax() < 1e-12 * scale);
        for kd in &i.kd {
            assert!((kd - kd.transpose()).amax() < 1e-12 * kd.amax().max(1e-300));
        }
        // Rigid motions: membrane translations, in-plane rotation, out-of-plane translation
        // and the two out-of-plane rotations.
        type Field = Box<dyn Fn(f64, f64) -> [f64; 5]>;
        let rigid: [Field; 6] = [
            Box::new(|_, _| [1.0, 0.0, 0.0, 0.0, 0.0]),
            Box::new(|_, _| [0.0, 1.0, 0.0, 0.0, 0.0]),
            Box::new(|x, y| [-y, x, 0.0, 0.0, 0.0]),
            Box::new(|_, _| [0.0, 0.0, 1.0, 0.0, 0.0]),
            Box::new(|_, y| [0.0, 0.0, y, 1.0, 0.0]),
            Box::new(|x, _| [0.0, 0.0, -x, 0.0, 1.0]),
        ];
        for f in rigid.iter() {
            let q = nodal(&e, f);
            assert!(
                (k * &q).amax() < 1e-9 * scale * q.amax(),
                "rigid mode strains the element"
            );
        }
        // Mass of each displacement component sums to ρ × area (partition of unity).
        let area = 0.25 * 0.125;
        for c in [0usize, 1] {
            let t = nodal(&e, |_, _| {
                let mut v = [0.0; 5];
                v[c] = 1.0;
                v
            });
            assert!(((&t.transpose() * &i.m[c][c] * &t)[0] - mat.rho * area).abs() < 1e-12);
        }
        let t3 = nodal(&e, |_, _| [0.0, 0.0, 1.0, 0.0, 0.0]);
        assert!(((&t3.transpose() * &i.m[2][2] * &t3)[0] - mat.rho * area).abs() < 1e-12);
        // M_ji = M_ijᵀ.
        for a in 0..3 {
            for b in 0..3 {
                assert!((&i.m[a][b] - i.m[b][a].transpose()).amax() < 1e-15);
            }
        }
    }
}
