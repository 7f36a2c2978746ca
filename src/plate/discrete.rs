//! A discretized plate: the constant matrices on one sparse pattern, the load vectors, and the
//! rows that turn generalized coordinates into outputs. Produced once by either discretization
//! (`fem`, `modes`); everything downstream (combination, integration, loads, modal analysis)
//! works on this type only.

use crate::linalg::{Pattern, SparseRow};
use crate::plate::basis::Integrals;
use crate::plate::params::Params;
use crate::plate::root_stress::RootRows;
use crate::plate::tip_body::{Rotor, TipBody};

/// Rigid-plate mass properties about O (exact, from the geometry).
#[derive(Clone, Debug, PartialEq)]
pub struct RigidBody {
    pub mass: f64,
    /// First moment S = ∫ρ p dA.
    pub first_moment: [f64; 3],
    /// Inertia tensor J = ∫ρ (|p|² I - p pᵀ) dA about O.
    pub inertia: [[f64; 3]; 3],
}

impl RigidBody {
    /// The plate's and its tip body's.
    pub fn of_plate(p: &Params) -> Self {
        let mut body = Self::of_bare_plate(p);
        if let Some(tip) = TipBody::of_params(p) {
            let (m, px, py) = (tip.mass, tip.x, tip.y);
            body.mass += m;
            body.first_moment[0] += m * px;
            body.first_moment[1] += m * py;
            // m (|p|² I − p pᵀ) + A, p = (x_b, y_b, 0).
            let added = [
                [m * py * py + tip.inertia[0], -m * px * py, 0.0],
                [-m * px * py, m * px * px + tip.inertia[1], 0.0],
                [0.0, 0.0, m * (px * px + py * py) + tip.inertia[2]],
            ];
            for (row, add) in body.inertia.iter_mut().zip(added) {
                for (v, a) in row.iter_mut().zip(add) {
                    *v += a;
                }
            }
        }
        body
    }

    fn of_bare_plate(p: &Params) -> Self {
        let (rho, w, r, xt) = (p.areal_density, p.width, p.hub_radius, p.free_edge_x());
        let l = p.length;
        let mass = rho * l * w;
        let sx = rho * w * (xt * xt - r * r) / 2.0;
        let jxx = rho * l * w * w * w / 12.0; // ∫ρ y²
        let jyy = rho * w * (xt.powi(3) - r.powi(3)) / 3.0; // ∫ρ x²
        RigidBody {
            mass,
            first_moment: [sx, 0.0, 0.0],
            inertia: [[jxx, 0.0, 0.0], [0.0, jyy, 0.0], [0.0, 0.0, jxx + jyy]],
        }
    }
}

/// The six rigid motions of the clamp, as (translation e_k) for k < 3 and (rotation e_{k-3} × p)
/// for k ≥ 3, and the projections onto them of the clamped rows of every constant matrix:
/// the reaction of the hub on the plate along rigid motion k is Tₖᵀ r_c with
/// r_c = M_cf q̈ + C_cf q̇ + k_cf q - f_c (docs/DERIVATION.md, root loads by clamp reactions).
#[derive(Clone, Debug, Default)]
pub struct ClampProjections {
    /// Tₖᵀ K_cf, Tₖᵀ (M_ij)_cf, Tₖᵀ (Kd_l)_cf: [k][free dof].
    pub k: Vec<Vec<f64>>,
    pub m: Vec<Vec<Vec<Vec<f64>>>>,
    pub kd: Vec<Vec<Vec<f64>>>,
    /// Tₖᵀ (Z_i)_c, Tₖᵀ (X_i)_c, Tₖᵀ (Y_i)_c: [i][k].
    pub z: [[f64; 6]; 3],
    pub x: [[f64; 6]; 3],
    pub y: [[f64; 6]; 3],
}

/// The discretized plate.
#[derive(Clone, Debug)]
pub struct Discrete {
    pub pattern: Pattern,
    /// Elastic stiffness K.
    pub k: Vec<f64>,
    /// Mass blocks M_ij.
    pub m: [[Vec<f64>; 3]; 3],
    /// Dynamic-stiffness matrices in the order of [`crate::plate::basis::KD_NAMES`].
    pub kd: [Vec<f64>; 6],
    /// Load vectors.
    pub z: [Vec<f64>; 3],
    pub x: [Vec<f64>; 3],
    pub y: [Vec<f64>; 3],
    /// u3 at the tip midpoint, the +W/2 corner and the -W/2 corner: row · q.
    pub tip_rows: [Vec<f64>; 3],
    /// s and r (the in-plane displacements along b1, b2, to first order) at the tip midpoint.
    pub tip_in_plane_rows: [Vec<f64>; 2],
    /// u3 at every node (i, j) of the mesh of `n_elements_length × n_elements_width`, in the
    /// order of [`crate::plate::fem::mesh::Mesh::node`]: row · q, each row by its non-zeros (one
    /// entry for the finite elements, none on the clamped root; every coordinate for the
    /// modal discretizations).
    pub node_rows: Vec<SparseRow>,
    pub rigid: RigidBody,
    /// Present for the finite elements (which have clamped DOFs).
    pub clamp: Option<ClampProjections>,
    /// The tip body's rotary inertia (its translation is in the matrices above).
    pub rotor: Rotor,
    /// The root strain and stress recoveries.
    pub root: RootRows,
}

impl Discrete {
    pub fn n(&self) -> usize {
        self.pattern.n
    }

    /// An empty system on `pattern` (values filled by the discretization).
    pub fn zeros(pattern: Pattern, rigid: RigidBody) -> Self {
        let (n, nnz) = (pattern.n, pattern.nnz());
        let mz = || vec![0.0; nnz];
        let vz = || vec![0.0; n];
        Discrete {
            pattern,
            k: mz(),
            m: std::array::from_fn(|_| std::array::from_fn(|_| mz())),
            kd: std::array::from_fn(|_| mz()),
            z: std::array::from_fn(|_| vz()),
            x: std::array::from_fn(|_| vz()),
            y: std::array::from_fn(|_| vz()),
            tip_rows: std::array::from_fn(|_| vz()),
            tip_in_plane_rows: std::array::from_fn(|_| vz()),
            node_rows: Vec::new(),
            rigid,
            clamp: None,
            rotor: Rotor::default(),
            root: RootRows::default(),
        }
    }

    /// Adds local integrals whose local DOF a maps to global DOF `dofs[a]` (`None`: dropped).
    pub fn scatter(&mut self, local: &Integrals, dofs: &[Option<usize>]) {
        for (a, ga) in dofs.iter().enumerate() {
            let Some(ga) = *ga else { continue };
            for i in 0..3 {
                self.z[i][ga] += local.z[i][a];
                self.x[i][ga] += local.x[i][a];
                self.y[i][ga] += local.y[i][a];
            }
            for (b, gb) in dofs.iter().enumerate() {
                let Some(gb) = *gb else { continue };
                let p = self
                    .pattern
                    .position(ga, gb)
                    .expect("element coupling in the pattern");
                self.k[p] += local.k[(a, b)];
                for i in 0..3 {
                    for j in 0..3 {
                        self.m[i][j][p] += local.m[i][j][(a, b)];
                    }
                }
                for l in 0..6 {
                    self.kd[l][p] += local.kd[l][(a, b)];
                }
            }
        }
    }
}

/// The nine load vectors Z_i, X_i, Y_i by their non-zero entries, for the moments of fields
/// (∫ρ u = Z·q and the first moments X·q, Y·q) in one pass: a coordinate moves one displacement
/// component, so at most three of its nine entries are non-zero.
#[derive(Clone, Debug)]
pub struct Moments {
    /// For each displacement component i: (coordinate, [Z_i, X_i, Y_i] there).
    by_component: [Vec<(usize, [f64; 3])>; 3],
}

impl Moments {
    pub fn new(disc: &Discrete) -> Self {
        let by_component = std::array::from_fn(|i| {
            (0..disc.n())
                .map(|j| (j, [disc.z[i][j], disc.x[i][j], disc.y[i][j]]))
                .filter(|(_, values)| *values != [0.0; 3])
                .collect()
        });
        Moments { by_component }
    }

    /// For each field q: [Z_i · q, X_i · q, Y_i · q] as [[Z·q]_i, [X·q]_i, [Y·q]_i].
    pub fn of<const K: usize>(&self, fields: [&[f64]; K]) -> [[[f64; 3]; 3]; K] {
        let mut out = [[[0.0; 3]; 3]; K];
        for (i, entries) in self.by_component.iter().enumerate() {
            // Sums in registers per component, stored once.
            let mut acc = [[0.0; 3]; K];
            for &(j, values) in entries {
                for (sums, field) in acc.iter_mut().zip(&fields) {
                    let q = field[j];
                    for (sum, value) in sums.iter_mut().zip(values) {
                        *sum += value * q;
                    }
                }
            }
            for (moments, sums) in out.iter_mut().zip(acc) {
                for (moment, sum) in moments.iter_mut().zip(sums) {
                    moment[i] = sum;
                }
            }
        }
        out
    }
}
