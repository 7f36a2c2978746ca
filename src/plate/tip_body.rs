//! The tip body: a rigid body of mass m_b and principal moments of inertia A = diag(J1, J2, J3)
//! about its centre of mass (along b1, b2, b3), attached at the plate point p_b = (x_b, y_b, 0)
//! (docs/DERIVATION.md, "The tip body").
//!
//! Its centre of mass moves with the plate point, foreshortening included, so as far as its
//! translation goes it is a point mass in every integral of the plate: its share of M_ij, Z_i,
//! X_i, Y_i is the integrand at p_b times m_b, and its share of the Kd matrices the slope
//! products integrated along the foreshortening's paths to p_b (from the root along y = y_b,
//! from the centreline along x = x_b) with the weights m_b, m_b x_b, m_b y_b
//! ([`TipBody::add_cell`]).
//!
//! It turns with the plate's small rotation there, θ = (u3,y, −u3,x, 0) = Θ q, R = exp([θ×]);
//! its kinetic energy ½ (ω + ω_r)ᵀ R A Rᵀ (ω + ω_r), ω_r = θ̇ + ½ θ × θ̇, kept to second order
//! in θ, adds to the plate's equations
//!
//!   m += Θᵀ A Θ,   c += Θᵀ G Θ,   k += Θᵀ K Θ,   f −= Θᵀ g,
//!   G = A[ω] + [ω]A − [Aω],   K = A[ω̇] − ½[Aω̇] − ½([ω][Aω] + [Aω][ω] − 2[ω]A[ω]),
//!   g = A ω̇ + ω × A ω
//!
//! ([`Rotor`]: each operator is linear in the hub terms W, Q, so that their tangents and
//! changes are the same formulas), and to the hub its angular momentum B (ω + ω_r),
//! B = R A Rᵀ ([`Rotor::momentum`]).

use crate::linalg::{Pattern, SparseRow, cross, skew, sparse_dot, sparse_row};
use crate::plate::basis::{Basis, GAUSS_5, Integrals, ShapeValues};
use crate::plate::hub::HubTerms;
use crate::plate::params::Params;

type M3 = [[f64; 3]; 3];

/// The tip body in plate coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TipBody {
    pub mass: f64,
    /// Principal moments of inertia along b1, b2, b3.
    pub inertia: [f64; 3],
    /// The attachment point p_b (x measured from O_p, as every plate coordinate).
    pub x: f64,
    pub y: f64,
    /// The plate's half width c (the point on y = c belongs to the cells below it).
    half_width: f64,
}

impl TipBody {
    /// The body of `p` (validated), `None` without one.
    pub fn of_params(p: &Params) -> Option<Self> {
        p.has_tip_body().then(|| TipBody {
            mass: p.tip_mass,
            inertia: p.tip_inertia(),
            x: p.hub_radius + p.tip_x,
            y: p.tip_y,
            half_width: 0.5 * p.width,
        })
    }

    /// Whether the cell [x0, x1] (x0 ≥ R) holds x_b: each point of the plate belongs to one cell.
    pub fn in_x(&self, x: [f64; 2]) -> bool {
        x[0] < self.x && self.x <= x[1]
    }

    pub fn in_y(&self, y: [f64; 2]) -> bool {
        y[0] <= self.y && (self.y < y[1] || (self.y == y[1] && y[1] >= self.half_width))
    }

    /// Adds the body's translational share of the integrals that falls in the cell
    /// [x0, x1] × [y0, y1] of `basis` to `local` (a basis on that cell: a finite element, or
    /// a global basis integrated cell by cell): the point terms in the cell holding p_b, the
    /// foreshortening's line integrals on the cells their paths cross. 5-point Gauss on the
    /// paths: exact for the finite elements (their slopes along a line are quadratic).
    pub fn add_cell(
        &self,
        local: &mut Integrals,
        basis: &impl Basis,
        x: [f64; 2],
        y: [f64; 2],
        scratch: &mut ShapeValues,
    ) {
        let n = basis.len();
        let component: Vec<usize> = (0..n).map(|a| basis.component(a)).collect();
        let m = self.mass;
        if m == 0.0 {
            return;
        }
        let (in_x, in_y) = (self.in_x(x), self.in_y(y));
        if in_x && in_y {
            basis.eval(self.x, self.y, scratch);
            let rows = [&scratch.n1, &scratch.n2, &scratch.n3];
            for a in 0..n {
                let ca = component[a];
                let va = rows[ca][a];
                local.z[ca][a] += m * va;
                local.x[ca][a] += m * self.x * va;
                local.y[ca][a] += m * self.y * va;
                for b in 0..n {
                    let cb = component[b];
                    local.m[ca][cb][(a, b)] += m * va * rows[cb][b];
                }
            }
        }
        let weights = [m, m * self.x, m * self.y];
        // G1 = ½∫ from R to x_b of u3,x² along y = y_b: Kd1, Kd1X, Kd1Y.
        if in_y && x[0] < self.x {
            let to = x[1].min(self.x);
            self.add_line(local, basis, &component, [x[0], to], weights, 0, scratch);
        }
        // G2 = ½∫ from 0 to y_b of u3,y² along x = x_b (signed): Kd2, Kd2X, Kd2Y.
        if in_x && self.y != 0.0 {
            let (lo, hi) = (self.y.min(0.0).max(y[0]), self.y.max(0.0).min(y[1]));
            if lo < hi {
                let s = self.y.signum();
                let signed = weights.map(|w| s * w);
                self.add_line(local, basis, &component, [lo, hi], signed, 3, scratch);
            }
        }
    }

    /// ∫ w_l N3,dᵀ N3,d along the segment `span` of the path: d = x along y = y_b (`first` 0)
    /// or d = y along x = x_b (`first` 3), into Kd[first..first + 3].
    #[allow(clippy::too_many_arguments)]
    fn add_line(
        &self,
        local: &mut Integrals,
        basis: &impl Basis,
        component: &[usize],
        span: [f64; 2],
        weights: [f64; 3],
        first: usize,
        scratch: &mut ShapeValues,
    ) {
        let (half, mid) = (0.5 * (span[1] - span[0]), 0.5 * (span[1] + span[0]));
        let bending: Vec<usize> = (0..basis.len()).filter(|&a| component[a] == 2).collect();
        for (g, wg) in GAUSS_5 {
            let t = mid + half * g;
            let slope = if first == 0 {
                basis.eval(t, self.y, scratch);
                &scratch.n3x
            } else {
                basis.eval(self.x, t, scratch);
                &scratch.n3y
            };
            for &a in &bending {
                for &b in &bending {
                    let product = wg * half * slope[a] * slope[b];
                    for (l, w) in weights.iter().enumerate() {
                        local.kd[first + l][(a, b)] += w * product;
                    }
                }
            }
        }
    }

    /// The rotation rows (θ1 = N3,y, θ2 = −N3,x at p_b) of `basis`, in its own numbering.
    pub fn rotation_rows(&self, basis: &impl Basis, scratch: &mut ShapeValues) -> [Vec<f64>; 2] {
        basis.eval(self.x, self.y, scratch);
        [
            scratch.n3y.clone(),
            scratch.n3x.iter().map(|v| -v).collect(),
        ]
    }
}

/// The tip body's rotary inertia as the plate's equations and loads see it: A and the rows Θ
/// that give its small rotation θ = Θ q (θ3 = 0: the membrane's in-plane rotation is not
/// carried, docs/DERIVATION.md). All zero without a tip body.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Rotor {
    /// A = diag(J1, J2, J3).
    pub inertia: [f64; 3],
    /// Θ1 and Θ2, dense over the coordinates (empty without a tip body).
    pub rows: [Vec<f64>; 2],
    /// The same rows by their non-zeros, for θ = Θ q in the loads and the kinetics.
    sparse: [SparseRow; 2],
}

/// The rotor's operators at an instant: the 2 × 2 blocks (θ1, θ2) of G and K and g's first
/// two components.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RotorOperators {
    pub damping: [[f64; 2]; 2],
    pub stiffness: [[f64; 2]; 2],
    pub load: [f64; 2],
}

fn diag(a: &[f64; 3]) -> M3 {
    std::array::from_fn(|i| std::array::from_fn(|j| if i == j { a[i] } else { 0.0 }))
}

fn mul(a: &M3, b: &M3) -> M3 {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

fn mv(a: &M3, x: &[f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| (0..3).map(|j| a[i][j] * x[j]).sum())
}

fn lin(terms: &[(f64, &M3)]) -> M3 {
    std::array::from_fn(|i| std::array::from_fn(|j| terms.iter().map(|(s, m)| s * m[i][j]).sum()))
}

fn add3(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| a[i] + b[i])
}

/// [θ]A − A[θ]: the first-order change of R A Rᵀ.
fn commutator(t: &[f64; 3], a: &M3) -> M3 {
    let s = skew(t);
    lin(&[(1.0, &mul(&s, a)), (-1.0, &mul(a, &s))])
}

impl Rotor {
    /// The rotor of inertias `inertia` and rotation rows `rows`.
    pub fn new(inertia: [f64; 3], rows: [Vec<f64>; 2]) -> Self {
        let sparse = rows.each_ref().map(|r| sparse_row(r));
        Rotor {
            inertia,
            rows,
            sparse,
        }
    }

    pub fn is_empty(&self) -> bool {
        self.inertia == [0.0; 3]
    }

    /// Θ_aᵀ Θ_b on `pattern` (which holds every pair of coordinates a row touches).
    pub fn outer_values(&self, pattern: &Pattern, a: usize, b: usize) -> Vec<f64> {
        let mut values = vec![0.0; pattern.nnz()];
        if self.is_empty() {
            return values;
        }
        let (ra, rb) = (&self.rows[a], &self.rows[b]);
        for j in 0..pattern.n {
            if rb[j] == 0.0 {
                continue;
            }
            for p in pattern.col_ptr[j]..pattern.col_ptr[j + 1] {
                values[p] = ra[pattern.row_idx[p]] * rb[j];
            }
        }
        values
    }

    /// The rotary mass Θᵀ A Θ on `pattern`.
    pub fn mass_values(&self, pattern: &Pattern) -> Vec<f64> {
        let mut values = vec![0.0; pattern.nnz()];
        for a in 0..2 {
            if self.is_empty() || self.inertia[a] == 0.0 {
                continue;
            }
            for (v, o) in values.iter_mut().zip(self.outer_values(pattern, a, a)) {
                *v += self.inertia[a] * o;
            }
        }
        values
    }

    /// θ = Θ · q (θ3 = 0).
    pub fn angle(&self, q: &[f64]) -> [f64; 3] {
        [
            sparse_dot(&self.sparse[0], q),
            sparse_dot(&self.sparse[1], q),
            0.0,
        ]
    }

    /// ½ θ̇ᵀ A θ̇ at the rotation rate `rate`.
    pub fn energy(&self, rate: &[f64; 3]) -> f64 {
        0.5 * (0..3)
            .map(|i| self.inertia[i] * rate[i] * rate[i])
            .sum::<f64>()
    }

    /// G, K and g for the hub terms `t`, linear in them: ω = vee(W), ω̇ = vee of Q's skew part,
    /// ω ωᵀ = S − ½ tr(S) I with S Q's symmetric part (S = [ω]²).
    pub fn operators(&self, t: &HubTerms) -> RotorOperators {
        let a = diag(&self.inertia);
        let (w, q) = (&t.w, &t.q);
        let omega = [w[2][1], w[0][2], w[1][0]];
        let domega = [
            0.5 * (q[2][1] - q[1][2]),
            0.5 * (q[0][2] - q[2][0]),
            0.5 * (q[1][0] - q[0][1]),
        ];
        let sym: M3 = std::array::from_fn(|i| std::array::from_fn(|j| 0.5 * (q[i][j] + q[j][i])));
        let half_trace = 0.5 * (sym[0][0] + sym[1][1] + sym[2][2]);
        let outer: M3 = std::array::from_fn(|i| {
            std::array::from_fn(|j| sym[i][j] - if i == j { half_trace } else { 0.0 })
        });
        let sw = skew(&omega);
        let damping = lin(&[
            (1.0, &mul(&a, &sw)),
            (1.0, &mul(&sw, &a)),
            (-1.0, &skew(&mv(&a, &omega))),
        ]);
        // ½([ω][Aω] + [Aω][ω] − 2[ω]A[ω]) = ½ Σ_jk (ω ωᵀ)_jk ([e_j][A e_k] + [A e_k][e_j] − 2[e_j]A[e_k]).
        let mut centrifugal = [[0.0; 3]; 3];
        let mut gyro = [0.0; 3];
        for j in 0..3 {
            for k in 0..3 {
                let p = outer[j][k];
                if p == 0.0 {
                    continue;
                }
                let (ej, ek) = (unit(j), unit(k));
                let (sj, sk, sak) = (skew(&ej), skew(&ek), skew(&mv(&a, &ek)));
                let bil = lin(&[
                    (1.0, &mul(&sj, &sak)),
                    (1.0, &mul(&sak, &sj)),
                    (-2.0, &mul(&mul(&sj, &a), &sk)),
                ]);
                centrifugal = lin(&[(1.0, &centrifugal), (0.5 * p, &bil)]);
                gyro = add3(gyro, cross(&ej, &mv(&a, &ek)).map(|v| p * v));
            }
        }
        let stiffness = lin(&[
            (1.0, &mul(&a, &skew(&domega))),
            (-0.5, &skew(&mv(&a, &domega))),
            (-1.0, &centrifugal),
        ]);
        let load = add3(mv(&a, &domega), gyro);
        let block = |m: &M3| [[m[0][0], m[0][1]], [m[1][0], m[1][1]]];
        RotorOperators {
            damping: block(&damping),
            stiffness: block(&stiffness),
            load: [load[0], load[1]],
        }
    }

    /// The body's angular momentum about its centre of mass beyond the rigid A ω, to first
    /// order: ([θ]A − A[θ]) ω + A θ̇, and its rate.
    pub fn first_order_momentum(
        &self,
        [theta, rate, accel]: [&[f64; 3]; 3],
        omega: &[f64; 3],
        domega: &[f64; 3],
    ) -> ([f64; 3], [f64; 3]) {
        let a = diag(&self.inertia);
        let h = add3(mv(&commutator(theta, &a), omega), mv(&a, rate));
        let h_rate = add3(
            add3(
                mv(&commutator(rate, &a), omega),
                mv(&commutator(theta, &a), domega),
            ),
            mv(&a, accel),
        );
        (h, h_rate)
    }

    /// To second order: B − A and dB/dt (B = R A Rᵀ), the relative momentum B ω_r and its rate,
    /// and ½ θ̇ᵀ A θ̇, from (θ, θ̇, θ̈).
    pub fn momentum(&self, [theta, rate, accel]: [&[f64; 3]; 3]) -> SecondOrder {
        let a = diag(&self.inertia);
        let (s, sd) = (skew(theta), skew(rate));
        let (c, cd) = (commutator(theta, &a), commutator(rate, &a));
        let ss = mul(&s, &s);
        let ss_rate = lin(&[(1.0, &mul(&sd, &s)), (1.0, &mul(&s, &sd))]);
        let inertia = lin(&[
            (1.0, &c),
            (0.5, &mul(&ss, &a)),
            (0.5, &mul(&a, &ss)),
            (-1.0, &mul(&mul(&s, &a), &s)),
        ]);
        let inertia_rate = lin(&[
            (1.0, &cd),
            (0.5, &mul(&ss_rate, &a)),
            (0.5, &mul(&a, &ss_rate)),
            (-1.0, &mul(&mul(&sd, &a), &s)),
            (-1.0, &mul(&mul(&s, &a), &sd)),
        ]);
        // B ω_r = A θ̇ + ½ A (θ × θ̇) + ([θ]A − A[θ]) θ̇.
        let relative = add3(
            add3(mv(&a, rate), mv(&a, &cross(theta, rate)).map(|v| 0.5 * v)),
            mv(&c, rate),
        );
        let relative_rate = add3(
            add3(mv(&a, accel), mv(&a, &cross(theta, accel)).map(|v| 0.5 * v)),
            add3(mv(&cd, rate), mv(&c, accel)),
        );
        let energy = self.energy(rate);
        SecondOrder {
            inertia,
            inertia_rate,
            relative,
            relative_rate,
            energy,
        }
    }
}

/// The rotor's second-order share of a plate's kinetics ([`Rotor::momentum`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SecondOrder {
    pub inertia: M3,
    pub inertia_rate: M3,
    pub relative: [f64; 3],
    pub relative_rate: [f64; 3],
    pub energy: f64,
}

fn unit(k: usize) -> [f64; 3] {
    std::array::from_fn(|i| if i == k { 1.0 } else { 0.0 })
}

#[cfg(test)]
mod tests {
    //! The rotor's expansions against the exact rigid-body kinetic energy
    //! T = ½ Ωᵀ R A Rᵀ Ω, R = exp([θ×]) by Rodrigues' formula, Ω = ω + vee(Ṙ Rᵀ) with Ṙ by
    //! central differences along a trajectory θ(t) = ε Θ(t).
    use super::*;

    fn rodrigues(t: &[f64; 3]) -> M3 {
        let phi = (t[0] * t[0] + t[1] * t[1] + t[2] * t[2]).sqrt();
        let s = skew(t);
        let ss = mul(&s, &s);
        let (a, b) = if phi < 1e-8 {
            (1.0 - phi * phi / 6.0, 0.5 - phi * phi / 24.0)
        } else {
            (phi.sin() / phi, (1.0 - phi.cos()) / (phi * phi))
        };
        let id = diag(&[1.0; 3]);
        lin(&[(1.0, &id), (a, &s), (b, &ss)])
    }

    fn transpose(a: &M3) -> M3 {
        std::array::from_fn(|i| std::array::from_fn(|j| a[j][i]))
    }

    const A: [f64; 3] = [0.7, 1.3, 0.4];
    const OMEGA: [f64; 3] = [0.9, -1.7, 2.3];
    const DOMEGA: [f64; 3] = [-0.6, 0.8, 0.35];

    /// θ(t) = ε (a smooth planar path: θ3 = 0, as the plate's rotation), with its rates.
    fn path(eps: f64, t: f64) -> [[f64; 3]; 3] {
        let (c1, c2) = ((1.3 * t).cos(), (0.7 * t + 0.4).sin());
        let theta = [eps * c1, eps * 0.6 * c2, 0.0];
        let rate = [
            -eps * 1.3 * (1.3 * t).sin(),
            eps * 0.6 * 0.7 * (0.7 * t + 0.4).cos(),
            0.0,
        ];
        let accel = [-eps * 1.69 * c1, -eps * 0.6 * 0.49 * c2, 0.0];
        [theta, rate, accel]
    }

    /// The exact T at time t of the path (hub rate ω + t ω̇).
    fn exact_energy(eps: f64, t: f64) -> f64 {
        let dt = 1e-5;
        let r = |t: f64| rodrigues(&path(eps, t)[0]);
        let (rp, rm, r0) = (r(t + dt), r(t - dt), r(t));
        let rdot = lin(&[(0.5 / dt, &rp), (-0.5 / dt, &rm)]);
        let w = mul(&rdot, &transpose(&r0));
        let rel = [w[2][1], w[0][2], w[1][0]];
        let omega: [f64; 3] = std::array::from_fn(|i| OMEGA[i] + t * DOMEGA[i]);
        let big = add3(omega, rel);
        let b = mul(&mul(&r0, &diag(&A)), &transpose(&r0));
        0.5 * (0..3).map(|i| big[i] * mv(&b, &big)[i]).sum::<f64>()
    }

    fn rotor() -> Rotor {
        Rotor::new(A, Default::default())
    }

    /// T to second order from [`Rotor::momentum`]: ½ ωᵀ B ω + ω · B ω_r + ½ θ̇ᵀ A θ̇.
    fn expanded_energy(eps: f64, t: f64) -> f64 {
        let [theta, rate, accel] = path(eps, t);
        let r = rotor().momentum([&theta, &rate, &accel]);
        let omega: [f64; 3] = std::array::from_fn(|i| OMEGA[i] + t * DOMEGA[i]);
        let b = lin(&[(1.0, &diag(&A)), (1.0, &r.inertia)]);
        let dot = |x: &[f64; 3], y: &[f64; 3]| (0..3).map(|i| x[i] * y[i]).sum::<f64>();
        0.5 * dot(&omega, &mv(&b, &omega)) + dot(&omega, &r.relative) + r.energy
    }

    #[test]
    fn the_second_order_energy_is_the_rigid_body_s_to_third_order() {
        // The error of the expansion is O(ε³): a ratio of about 8 per halving of ε.
        let t = 0.37;
        let errors: Vec<f64> = [0.02, 0.01, 0.005]
            .iter()
            .map(|&eps| (exact_energy(eps, t) - expanded_energy(eps, t)).abs())
            .collect();
        println!("errors {errors:?}");
        for pair in errors.windows(2) {
            let ratio = pair[0] / pair[1];
            assert!((6.0..10.0).contains(&ratio), "ratio {ratio}: {errors:?}");
        }
        assert!(errors[2] < 1e-6, "{errors:?}");
    }

    #[test]
    fn the_equations_are_lagrange_s_of_the_rigid_body_energy() {
        // d/dt ∂T/∂θ̇ − ∂T/∂θ of the exact T, by differences of its Lagrangian in (θ, θ̇) along
        // the path, against A θ̈ + G θ̇ + K θ + g at first order in ε (error O(ε²)).
        let lagrangian = |theta: [f64; 3], rate: [f64; 3], t: f64| -> f64 {
            let omega: [f64; 3] = std::array::from_fn(|i| OMEGA[i] + t * DOMEGA[i]);
            let r = rodrigues(&theta);
            // Ω = ω + J(θ) θ̇ with SO(3)'s left Jacobian
            // J = I + (1 − cos φ)/φ² [θ] + (φ − sin φ)/φ³ [θ]² (exact).
            let phi = (theta[0] * theta[0] + theta[1] * theta[1]).sqrt();
            let st = skew(&theta);
            let jac = lin(&[
                (1.0, &diag(&[1.0; 3])),
                ((1.0 - phi.cos()) / (phi * phi), &st),
                ((phi - phi.sin()) / (phi * phi * phi), &mul(&st, &st)),
            ]);
            let rel = mv(&jac, &rate);
            let big = add3(omega, rel);
            let b = mul(&mul(&r, &diag(&A)), &transpose(&r));
            0.5 * (0..3).map(|i| big[i] * mv(&b, &big)[i]).sum::<f64>()
        };
        let t = 0.52;
        let mut residuals = Vec::new();
        for eps in [0.01, 0.005, 0.0025] {
            let [theta, rate, accel] = path(eps, t);
            let h = 1e-4;
            let dl_drate = |tt: f64, k: usize| {
                let [th, ra, _] = path(eps, tt);
                let (mut p, mut m) = (ra, ra);
                p[k] += h;
                m[k] -= h;
                (lagrangian(th, p, tt) - lagrangian(th, m, tt)) / (2.0 * h)
            };
            let omega: [f64; 3] = std::array::from_fn(|i| OMEGA[i] + t * DOMEGA[i]);
            let hub = crate::plate::hub::HubMotion {
                omega,
                domega: DOMEGA,
                accel: [0.0; 3],
            }
            .terms();
            let ops = rotor().operators(&hub);
            for k in 0..2 {
                let dt = 1e-4;
                let lhs = (dl_drate(t + dt, k) - dl_drate(t - dt, k)) / (2.0 * dt) - {
                    let (mut p, mut m) = (theta, theta);
                    p[k] += h;
                    m[k] -= h;
                    (lagrangian(p, rate, t) - lagrangian(m, rate, t)) / (2.0 * h)
                };
                let model = A[k] * accel[k]
                    + (0..2)
                        .map(|b| ops.damping[k][b] * rate[b] + ops.stiffness[k][b] * theta[b])
                        .sum::<f64>()
                    + ops.load[k];
                residuals.push((lhs - model).abs() / eps);
            }
        }
        println!("residual / ε: {residuals:?}");
        // Per unit ε the residual falls like ε (it is O(ε²)): the zeroth- and first-order
        // terms are exact. A wrong g would make it grow like 1/ε, a wrong G or K leave it
        // constant.
        for k in 0..2 {
            for pair in [(k, 2 + k), (2 + k, 4 + k)] {
                let ratio = residuals[pair.0] / residuals[pair.1];
                assert!((1.8..2.2).contains(&ratio), "θ{}: {residuals:?}", k + 1);
            }
        }
    }
}
