//! Root strain and stress: the bending moment per unit width m_x(y) at the root nodes and the
//! mean membrane force n̄_x along the clamped edge x = R, and from them the largest strain and
//! stress on the surfaces z = ±h/2 (docs/DERIVATION.md, "Root strain and stress"). On the clamped edge
//! ε_y = κ_y = 0, so ε_x = n_x / A11 and κ_x = m_x / D11, and on the two surfaces
//! ε_x = n̄_x / A11 ± (h/2) m_x / D11, σ_x = Q11 ε_x.
//!
//! Finite elements: the reactions of the clamped DOFs, row c of m q̈ + c q̇ + k q − f made of
//! the clamped rows of the constant matrices (what the root loads' second computation,
//! [`crate::plate::loads::clamp_reactions`], projects on the rigid motions), per root node
//! and unprojected. The θy reaction of node j is the edge moment weighted by the trace of its
//! shape function, R_j = −∫ m_x φ_j dy (φ_j = −w,x along x = R), so m_x(y_j) = −R_j / ∫ φ_j dy;
//! the s reactions sum to −∫ n_x dy. That recovery uses q̈ (and the hub terms): the outputs
//! feed through from the inputs. fe_modes: the same rows on the basis (q = Φ q_r).
//! Assumed modes (no clamped DOF): m_x = −D11 w,xx and n_x = A11 s,x at x = R from the basis
//! functions (w and r vanish along the edge), functions of q alone.

use crate::linalg::{SparseRow, sparse_dot, sparse_row};
use crate::plate::basis::{Basis, GAUSS_5, Integrals, Material, ShapeValues};
use crate::plate::fem::element::{AcmElement, ELEMENT_DOFS, NODE_DOFS};
use crate::plate::fem::mesh::Mesh;
use crate::plate::hub::{HubMotion, HubTerms};
use crate::plate::integrator::State;
use crate::plate::system::{Coefficients, Combination, System, TERMS};

/// Element DOF component of s and of θy at a node ([s, r, u3, θx, θy]).
const S: usize = 0;
const THETA_Y: usize = 4;

/// A clamped DOF's reaction (or a combination of them) as rows over the coordinates:
/// Σ_t (c_m,t r_t · q̈ + c_c,t r_t · q̇ + c_k,t r_t · q) + Σ_i (α_i z_i + Q_i1 x_i + Q_i2 y_i),
/// c_t the coefficients of the System's terms (K, M_ij, Kd_l) and −f_c the last sum.
#[derive(Clone, Debug, PartialEq)]
struct ReactionRow {
    /// One row per term, in the order of [`System::coefficients`].
    terms: Vec<SparseRow>,
    /// The clamped entries of the load vectors Z_i, X_i, Y_i.
    loads: [[f64; 3]; 3],
}

/// A recovered quantity as a linear function of the state.
#[derive(Clone, Debug, PartialEq)]
enum Recovery {
    /// From the clamp's reaction (finite elements, fe_modes).
    Reaction(ReactionRow),
    /// row · q (assumed modes).
    Elastic(SparseRow),
}

impl Default for Recovery {
    fn default() -> Self {
        Recovery::Elastic(SparseRow::new())
    }
}

/// The coefficients a recovery is evaluated with: the System's at a hub motion and the state
/// (a value), or their tangents along a change of the hub motion and the acceleration's
/// (a derivative at a fixed q, q̇).
struct Weights {
    mass: Coefficients,
    damping: Coefficients,
    stiffness: Coefficients,
    terms: HubTerms,
    /// 1 for a value, 0 for a derivative (an elastic recovery does not move with the inputs).
    elastic: f64,
}

impl Weights {
    fn value(sys: &System, hub: &HubMotion) -> Self {
        Weights {
            mass: sys.coefficients(hub, Combination::MASS),
            damping: sys.coefficients(hub, Combination::DAMPING),
            stiffness: sys.coefficients(hub, Combination::STIFFNESS),
            terms: hub.terms(),
            elastic: 1.0,
        }
    }

    /// m is constant: δr = m-rows · δq̈ + δc-rows · q̇ + δk-rows · q − δf_c.
    fn tangent(sys: &System, hub: &HubMotion, direction: &HubMotion) -> Self {
        Weights {
            mass: sys.coefficients(hub, Combination::MASS),
            damping: sys.coefficient_tangent(hub, direction, Combination::DAMPING),
            stiffness: sys.coefficient_tangent(hub, direction, Combination::STIFFNESS),
            terms: hub.terms_tangent(direction),
            elastic: 0.0,
        }
    }
}

impl Recovery {
    /// The value for (q̈, q̇, q) = `[a, v, d]`.
    fn eval(&self, w: &Weights, [a, v, d]: [&[f64]; 3]) -> f64 {
        match self {
            Recovery::Elastic(row) => w.elastic * sparse_dot(row, d),
            Recovery::Reaction(r) => {
                let mut sum = 0.0;
                for (t, row) in r.terms.iter().enumerate() {
                    if row.is_empty() {
                        continue;
                    }
                    for (c, x) in [(w.mass[t], a), (w.damping[t], v), (w.stiffness[t], d)] {
                        if c != 0.0 {
                            sum += c * sparse_dot(row, x);
                        }
                    }
                }
                let (alpha, q) = (w.terms.alpha, w.terms.q);
                let [z, x, y] = r.loads;
                for i in 0..3 {
                    sum += alpha[i] * z[i] + q[i][0] * x[i] + q[i][1] * y[i];
                }
                sum
            }
        }
    }

    /// The same functional on the coordinates q_r of the basis Φ (q = Φ q_r): each row r → Φᵀ r.
    fn project(&self, basis: &[Vec<f64>]) -> Recovery {
        let row = |r: &SparseRow| -> SparseRow {
            let projected: Vec<f64> = basis.iter().map(|b| sparse_dot(r, b)).collect();
            sparse_row(&projected)
        };
        match self {
            Recovery::Elastic(r) => Recovery::Elastic(row(r)),
            Recovery::Reaction(r) => Recovery::Reaction(ReactionRow {
                terms: r.terms.iter().map(row).collect(),
                loads: r.loads,
            }),
        }
    }
}

/// The root outputs of one plate (the FMU's names without their `root_` prefix).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RootStress {
    /// The largest |m_x(y)| over the root nodes [N·m/m].
    pub edge_moment_max: f64,
    /// n_x averaged over the edge [N/m].
    pub edge_force_mean: f64,
    /// The largest |ε_x| on z = ±h/2: |n̄_x| / A11 + (h/2) max |m_x| / D11.
    pub strain_max: f64,
    /// Q11 · strain_max [Pa].
    pub stress_max: f64,
}

/// The root recoveries of a discretized plate (part of [`crate::plate::discrete::Discrete`]).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RootRows {
    /// m_x at each root node, from y = −W/2 (the mesh's nodes).
    moment: Vec<Recovery>,
    /// n̄_x.
    force: Recovery,
    a11: f64,
    d11: f64,
    q11: f64,
    half_thickness: f64,
}

/// -1, 0 or 1: the derivative of |x| (0 at 0, the symmetric difference's value there).
fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

impl RootRows {
    fn with_material(mat: &Material) -> Self {
        RootRows {
            a11: mat.a11(),
            d11: mat.d11(),
            q11: mat.q11(),
            // A homogeneous layer: A11 = Q11 h.
            half_thickness: 0.5 * mat.a11() / mat.q11(),
            ..Default::default()
        }
    }

    /// The number of root nodes (n_elements_width + 1).
    pub fn nodes(&self) -> usize {
        self.moment.len()
    }

    /// m_x at every root node in the state `st` (its hub motion in the plate frame) into `out`.
    pub fn moments_into(&self, sys: &System, st: &State, out: &mut Vec<f64>) {
        let w = Weights::value(sys, &st.hub);
        out.clear();
        out.extend(
            self.moment
                .iter()
                .map(|m| m.eval(&w, [&st.a, &st.v, &st.d])),
        );
    }

    /// The root outputs in the state `st`.
    pub fn stress(&self, sys: &System, st: &State) -> RootStress {
        let w = Weights::value(sys, &st.hub);
        let x = [st.a.as_slice(), &st.v, &st.d];
        let (_, moment) = self.largest_moment(&w, x);
        self.combine(moment.abs(), self.force.eval(&w, x))
    }

    /// The derivative of [`RootRows::stress`] at `st` (q, q̇ fixed) along the change
    /// `direction` of its hub motion, `accel_tangent` the derivative of q̈ along it. The
    /// largest |m_x| moves with the node where it is (at a tie, the first of them).
    pub fn stress_tangent(
        &self,
        sys: &System,
        st: &State,
        direction: &HubMotion,
        accel_tangent: &[f64],
    ) -> RootStress {
        let value = Weights::value(sys, &st.hub);
        let x = [st.a.as_slice(), &st.v, &st.d];
        let (node, moment) = self.largest_moment(&value, x);
        let force = self.force.eval(&value, x);
        let tangent = Weights::tangent(sys, &st.hub, direction);
        let dx = [accel_tangent, &st.v, &st.d];
        let d_moment = node.map_or(0.0, |j| sign(moment) * self.moment[j].eval(&tangent, dx));
        let d_force = self.force.eval(&tangent, dx);
        let strain = sign(force) * d_force / self.a11 + self.half_thickness * d_moment / self.d11;
        RootStress {
            edge_moment_max: d_moment,
            edge_force_mean: d_force,
            strain_max: strain,
            stress_max: self.q11 * strain,
        }
    }

    /// The node of the largest |m_x| (none without nodes) and m_x there.
    fn largest_moment(&self, w: &Weights, x: [&[f64]; 3]) -> (Option<usize>, f64) {
        let mut best = (None, 0.0f64);
        for (j, m) in self.moment.iter().enumerate() {
            let value = m.eval(w, x);
            if best.0.is_none() || value.abs() > best.1.abs() {
                best = (Some(j), value);
            }
        }
        best
    }

    fn combine(&self, moment_max: f64, force_mean: f64) -> RootStress {
        let strain = force_mean.abs() / self.a11 + self.half_thickness * moment_max / self.d11;
        RootStress {
            edge_moment_max: moment_max,
            edge_force_mean: force_mean,
            strain_max: strain,
            stress_max: self.q11 * strain,
        }
    }

    /// The rows on the coordinates of the basis Φ (fe_modes: q = Φ q_r, Φ's columns `basis`).
    pub fn project(&self, basis: &[Vec<f64>]) -> RootRows {
        RootRows {
            moment: self.moment.iter().map(|m| m.project(basis)).collect(),
            force: self.force.project(basis),
            a11: self.a11,
            d11: self.d11,
            q11: self.q11,
            half_thickness: self.half_thickness,
        }
    }

    /// A global basis without clamped DOFs (assumed modes): m_x(y_j) = −D11 w,xx at the
    /// root nodes y_j of `mesh`, n̄_x = A11 / W ∫ s,x dy by 5-point Gauss on each of its
    /// intervals.
    pub fn of_basis(basis: &impl Basis, mat: &Material, mesh: &Mesh) -> RootRows {
        let root = mesh.x[0];
        let mut s = ShapeValues::zeros(basis.len());
        let mut rows = RootRows::with_material(mat);
        rows.moment = mesh
            .y
            .iter()
            .map(|&y| {
                basis.eval(root, y, &mut s);
                let row: Vec<f64> = s.n3xx.iter().map(|v| -mat.d11() * v).collect();
                Recovery::Elastic(sparse_row(&row))
            })
            .collect();
        let width = mesh.y[mesh.ny] - mesh.y[0];
        let mut force = vec![0.0; basis.len()];
        for pair in mesh.y.windows(2) {
            let (half, centre) = (0.5 * (pair[1] - pair[0]), 0.5 * (pair[1] + pair[0]));
            for (g, wg) in GAUSS_5 {
                basis.eval(root, centre + half * g, &mut s);
                let weight = wg * half * mat.a11() / width;
                for (f, v) in force.iter_mut().zip(&s.n1x) {
                    *f += weight * v;
                }
            }
        }
        rows.force = Recovery::Elastic(sparse_row(&force));
        rows
    }
}

/// The finite elements' root rows, gathered from the root elements' integrals during the
/// assembly ([`FiniteElementRoot::add_element`]), then [`FiniteElementRoot::finish`]ed.
pub struct FiniteElementRoot {
    rows: RootRows,
    /// Free DOFs of the first node column (i = 1), the only ones a root element couples to.
    band: usize,
    /// The θy and the s reaction of each root node.
    theta: Vec<DenseReaction>,
    s: Vec<DenseReaction>,
    /// ∫ φ_j dy of each root node.
    trace: Vec<f64>,
    width: f64,
}

impl FiniteElementRoot {
    pub fn new(mesh: &Mesh, mat: &Material) -> Self {
        let nodes = mesh.ny + 1;
        let band = NODE_DOFS * nodes;
        FiniteElementRoot {
            rows: RootRows::with_material(mat),
            band,
            theta: (0..nodes).map(|_| DenseReaction::new(band)).collect(),
            s: (0..nodes).map(|_| DenseReaction::new(band)).collect(),
            trace: vec![0.0; nodes],
            width: mesh.y[mesh.ny] - mesh.y[0],
        }
    }

    /// Adds root element `ey` (`element`, its integrals `local`, its DOF map `dofs`): its
    /// clamped rows and the traces of its θy functions along x = R.
    pub fn add_element(
        &mut self,
        mesh: &Mesh,
        ey: usize,
        element: &AcmElement,
        local: &Integrals,
        dofs: &[Option<usize>],
    ) {
        let nodes = mesh.element_nodes(0, ey);
        let matrices: Vec<_> = std::iter::once(&local.k)
            .chain(local.m.iter().flatten())
            .chain(&local.kd)
            .collect();
        for a in (0..ELEMENT_DOFS).filter(|&a| dofs[a].is_none()) {
            let (_, j) = nodes[a / NODE_DOFS];
            let DenseReaction { rows, loads } = match a % NODE_DOFS {
                THETA_Y => &mut self.theta[j],
                S => &mut self.s[j],
                _ => continue,
            };
            for (row, matrix) in rows.iter_mut().zip(&matrices) {
                for (b, gb) in dofs.iter().enumerate() {
                    if let Some(gb) = *gb {
                        debug_assert!(gb < self.band);
                        row[gb] += matrix[(a, b)];
                    }
                }
            }
            for i in 0..3 {
                loads[0][i] += local.z[i][a];
                loads[1][i] += local.x[i][a];
                loads[2][i] += local.y[i][a];
            }
        }
        // ∫ φ_j dy over the element's root edge, φ_j = −w,x of node j's θy function.
        let (y0, y1) = (mesh.y[ey], mesh.y[ey + 1]);
        let (half, centre) = (0.5 * (y1 - y0), 0.5 * (y1 + y0));
        let mut s = ShapeValues::zeros(ELEMENT_DOFS);
        for (g, wg) in GAUSS_5 {
            element.eval(mesh.x[0], centre + half * g, &mut s);
            for (n, &(i, j)) in nodes.iter().enumerate() {
                if i == 0 {
                    self.trace[j] -= wg * half * s.n3x[NODE_DOFS * n + THETA_Y];
                }
            }
        }
    }

    /// m_x(y_j) = −R_θ,j / ∫ φ_j dy and n̄_x = −Σ_j R_s,j / W.
    pub fn finish(self) -> RootRows {
        let mut total = DenseReaction::new(self.band);
        for reaction in &self.s {
            total.add(reaction);
        }
        RootRows {
            moment: self
                .theta
                .iter()
                .zip(&self.trace)
                .map(|(reaction, trace)| reaction.scaled(-1.0 / trace))
                .collect(),
            force: total.scaled(-1.0 / self.width),
            ..self.rows
        }
    }
}

/// A reaction being assembled: each term's row dense over the first node column's DOFs, and
/// the clamped entries of Z_i, X_i, Y_i.
struct DenseReaction {
    rows: Vec<Vec<f64>>,
    loads: [[f64; 3]; 3],
}

impl DenseReaction {
    fn new(band: usize) -> Self {
        DenseReaction {
            rows: vec![vec![0.0; band]; TERMS],
            loads: [[0.0; 3]; 3],
        }
    }

    fn add(&mut self, other: &DenseReaction) {
        for (sum, row) in self.rows.iter_mut().zip(&other.rows) {
            sum.iter_mut().zip(row).for_each(|(a, b)| *a += b);
        }
        for (sum, l) in self
            .loads
            .iter_mut()
            .flatten()
            .zip(other.loads.iter().flatten())
        {
            *sum += l;
        }
    }

    /// The reaction times `scale`, by its non-zeros.
    fn scaled(&self, scale: f64) -> Recovery {
        Recovery::Reaction(ReactionRow {
            terms: self
                .rows
                .iter()
                .map(|r| sparse_row(&r.iter().map(|v| scale * v).collect::<Vec<f64>>()))
                .collect(),
            loads: self.loads.map(|l| l.map(|v| scale * v)),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plate::integrator::Scheme;
    use crate::plate::params::Params;
    use crate::plate::plate_core::PlateCore;

    /// n_x at the root nodes, −R_s,j over the node's width (its hat's integral along the
    /// edge), for the plate of `p` settled under `hub`, with n̄_x.
    fn membrane_force_at_the_nodes(p: &Params, hub: HubMotion) -> (Vec<f64>, f64) {
        let mut core = PlateCore::new(p, Scheme::new(0.7)).unwrap();
        core.start_at(0.0, hub, true).unwrap();
        let (sys, st) = (core.system(), core.state());
        let mesh = Mesh::new(p);
        let mut root = FiniteElementRoot::new(&mesh, &Material::from_params(p));
        for ey in 0..mesh.ny {
            let element = AcmElement::new([mesh.x[0], mesh.x[1]], [mesh.y[ey], mesh.y[ey + 1]]);
            let mesh = &mesh;
            let dofs: Vec<Option<usize>> = mesh
                .element_nodes(0, ey)
                .iter()
                .flat_map(|&(i, j)| (0..NODE_DOFS).map(move |k| mesh.free_dof(i, j, k)))
                .collect();
            let local = element.integrals(&Material::from_params(p));
            root.add_element(mesh, ey, &element, &local, &dofs);
        }
        let w = Weights::value(sys, &st.hub);
        let x = [st.a.as_slice(), &st.v, &st.d];
        let dy = mesh.y[1] - mesh.y[0];
        let nodes = root
            .s
            .iter()
            .enumerate()
            .map(|(j, r)| {
                let width = if j == 0 || j == mesh.ny { dy / 2.0 } else { dy };
                r.scaled(-1.0 / width).eval(&w, x)
            })
            .collect();
        (nodes, sys.disc.root.stress(sys, st).edge_force_mean)
    }

    /// A uniform in-plane load along b1 (a held a0_1 = −a: n̄_x = ρ a L): n_x peaks at the
    /// clamped-free corners, and the corner node's value grows as the elements shrink (the
    /// singularity of the clamped-free corner), while the mean stays the load over the width.
    #[test]
    fn the_membrane_force_is_singular_at_the_corners_its_mean_is_the_load() {
        let a = 3.0;
        let hub = HubMotion {
            accel: [-a, 0.0, 0.0],
            ..Default::default()
        };
        let mut corners = Vec::new();
        for (nx, ny) in [(8, 4), (16, 8), (32, 16), (64, 32)] {
            let p = Params {
                n_elements_length: nx,
                n_elements_width: ny,
                ..Default::default()
            };
            let mean = p.areal_density * a * p.length;
            let (nodes, force_mean) = membrane_force_at_the_nodes(&p, hub);
            let ratios: Vec<f64> = nodes.iter().map(|n| n / mean).collect();
            println!("{nx}x{ny}: n_x / (ρ a L) at the root nodes {ratios:.3?}");
            assert!((force_mean / mean - 1.0).abs() < 1e-9, "{force_mean}");
            let largest = ratios.iter().fold(0.0f64, |m, r| m.max(*r));
            assert_eq!(largest, ratios[0].max(ratios[ny as usize]));
            corners.push(ratios[0]);
        }
        let rates: Vec<f64> = corners.windows(2).map(|c| (c[1] / c[0]).log2()).collect();
        println!("corner node: {corners:.4?}, growth per halving 2^{rates:.3?}");
        // The node's value is n_x averaged over the half element next to the corner, so it
        // grows like h^-λ for n_x ~ r^-λ: measured 2^0.164, 2^0.199, 2^0.221 per halving,
        // rising towards the corner's λ = 0.24.
        assert!(corners.windows(2).all(|c| c[1] > c[0]), "{corners:?}");
        assert!(rates.windows(2).all(|r| r[1] > r[0]), "{rates:?}");
        assert!((0.2..0.26).contains(&rates[2]), "{rates:?}");
    }
}
