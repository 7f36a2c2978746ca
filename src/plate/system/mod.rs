//! The equation of motion m q̈ + c q̇ + k q = f of a [`Discrete`] plate, combined from its
//! constant matrices with the hub-motion coefficients of [`crate::plate::hub`] each time it is needed.
//!
//! Each constant matrix is kept as a [`Term`]: its structurally non-zero entries, with their
//! positions in the shared pattern (for combining values before a factorization) and their row
//! and column (for products). A term whose coefficient is zero costs nothing, so a spin about
//! one axis touches only the handful of matrices that axis excites. The mass is not a term of
//! its own: it is the sum of the diagonal blocks M_ii, which are hub terms anyway, so a product
//! with m and the hub terms passes over those entries once. The modal damping
//! (`crate::plate::modal_damping`) is one more constant term of the damping: a dense term for
//! the modal variants, a low-rank operator off the pattern for the finite elements (its
//! stiffness-proportional part joins the Rayleigh β on K).

use crate::linalg::{Pattern, dot};
use crate::plate::discrete::{Discrete, Moments};
use crate::plate::hub::{HubMotion, HubTerms};
use crate::plate::modal_damping::{LowRank, ModalDamping, Shape};

mod term;

pub use term::Term;
/// The operator a_m m + a_c c(hub) + a_k k(hub).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Combination {
    pub m: f64,
    pub c: f64,
    pub k: f64,
}

impl Combination {
    pub const MASS: Self = Combination {
        m: 1.0,
        c: 0.0,
        k: 0.0,
    };
    pub const DAMPING: Self = Combination {
        m: 0.0,
        c: 1.0,
        k: 0.0,
    };
    pub const STIFFNESS: Self = Combination {
        m: 0.0,
        c: 0.0,
        k: 1.0,
    };

    pub fn scaled(self, s: f64) -> Self {
        Combination {
            m: s * self.m,
            c: s * self.c,
            k: s * self.k,
        }
    }
}

/// Relative size below which an entry of the summed mass matrix is round-off.
const MASS_ROUND_OFF: f64 = 1e-13;

/// Number of constant terms: K, the nine M_ij (m = M_11 + M_22 + M_33), the six Kd, the tip
/// body's four rotary products Θ_aᵀ Θ_b ([`ROTOR`]; empty without one) and the modal damping
/// matrix C_ζ ([`MODAL_DAMPING`]).
pub const TERMS: usize = 21;

/// The terms on the pattern that every plate has: K, M_ij, Kd_l.
const PLATE_TERMS: usize = 16;

/// Index of the first rotary term (Θ_aᵀ Θ_b at ROTOR + 2a + b, `crate::plate::tip_body`).
const ROTOR: usize = PLATE_TERMS;

/// The index of the modal damping matrix (`crate::plate::modal_damping`) among the terms: a
/// dense term for the modal variants, a low-rank operator off the pattern for the finite
/// elements (its coefficient is 0 without modal damping).
pub const MODAL_DAMPING: usize = ROTOR + 4;

/// One coefficient per constant term.
pub type Coefficients = [f64; TERMS];

/// The upper triangle of the symmetric matrix with `values` on `pattern`, its off-diagonal
/// entries doubled (the lower triangle zero): the same quadratic form.
fn upper_doubled(pattern: &Pattern, values: &[f64]) -> Vec<f64> {
    let mut upper = vec![0.0; values.len()];
    for j in 0..pattern.n {
        for p in pattern.col_ptr[j]..pattern.col_ptr[j + 1] {
            let i = pattern.row_idx[p];
            upper[p] = if i < j {
                2.0 * values[p]
            } else if i == j {
                values[p]
            } else {
                0.0
            };
        }
    }
    upper
}

/// The plate's equation of motion.
#[derive(Clone, Debug)]
pub struct System {
    pub disc: Discrete,
    /// The load vectors by entries, for the root loads.
    pub moments: Moments,
    /// The terms on the pattern by their index: K, M_ij (row-major), Kd_l, and Θ_aᵀ Θ_b with
    /// a rotary inertia (without one the passes over the terms end before them).
    terms: Vec<Term>,
    /// The upper triangle of K, off-diagonal entries doubled: qᵀ K q from half the entries.
    stiffness_upper: Term,
    /// `true`: present model (Kd terms); `false`: traditional model.
    pub dynamic_stiffening: bool,
    /// Rayleigh damping α m + β K.
    pub rayleigh: (f64, f64),
    /// Modal damping (none: `None`), and its matrix as a term when it is dense.
    modal: Option<ModalDamping>,
    modal_term: Option<Term>,
}

impl System {
    pub fn new(disc: Discrete, dynamic_stiffening: bool, rayleigh: (f64, f64)) -> Self {
        let p = &disc.pattern;
        let rotor_terms = if disc.rotor.is_empty() { 0 } else { 4 };
        let terms = std::iter::once(Term::new(p, &disc.k))
            .chain(disc.m.iter().flatten().map(|m| Term::new(p, m)))
            .chain(disc.kd.iter().map(|kd| Term::new(p, kd)))
            .chain(
                (0..rotor_terms).map(|k| Term::new(p, &disc.rotor.outer_values(p, k / 2, k % 2))),
            )
            .collect();
        System {
            moments: Moments::new(&disc),
            terms,
            stiffness_upper: Term::new(p, &upper_doubled(p, &disc.k)),
            disc,
            dynamic_stiffening,
            rayleigh,
            modal: None,
            modal_term: None,
        }
    }

    /// The system with the modal damping `modal` added to its damping (`None`: none).
    pub fn with_modal_damping(mut self, modal: Option<ModalDamping>) -> Self {
        self.modal_term = match modal.as_ref().map(|m| &m.shape) {
            Some(Shape::Dense(values)) => Some(Term::new(self.pattern(), values)),
            _ => None,
        };
        self.modal = modal;
        self
    }

    pub fn modal_damping(&self) -> Option<&ModalDamping> {
        self.modal.as_ref()
    }

    /// The low-rank part of the modal damping (the finite elements'), which is not on the
    /// pattern: [`System::assemble_coefficients_into`] leaves it out and the integrator solves
    /// with it by the Woodbury identity.
    pub fn low_rank_damping(&self) -> Option<&LowRank> {
        self.modal.as_ref().and_then(|m| m.low_rank())
    }

    /// The damping proportional to m and K: the Rayleigh α, and β with the modal damping's
    /// stiffness-proportional part β_ζ.
    pub fn proportional_damping(&self) -> (f64, f64) {
        let beta_modal = self.modal.as_ref().map_or(0.0, |m| m.beta);
        (self.rayleigh.0, self.rayleigh.1 + beta_modal)
    }

    pub fn n(&self) -> usize {
        self.disc.n()
    }

    pub fn pattern(&self) -> &Pattern {
        &self.disc.pattern
    }

    /// Coefficient of every term of the operator, in the order [K, M_ij (row-major), Kd_l].
    pub fn coefficients(&self, hub: &HubMotion, op: Combination) -> Coefficients {
        self.coefficients_of(&hub.terms(), op, true)
    }

    /// The derivative of [`System::coefficients`] at `hub` along the change `direction` of the
    /// hub motion: the hub parts of the coefficients are linear in (W, Q, α), so they are the
    /// same formulas applied to the tangent of the terms, without the constant K, m and
    /// Rayleigh parts.
    pub fn coefficient_tangent(
        &self,
        hub: &HubMotion,
        direction: &HubMotion,
        op: Combination,
    ) -> Coefficients {
        self.coefficient_change(&hub.terms_tangent(direction), op)
    }

    /// The coefficients of the hub parts of `op` for the change `change` of the hub terms (no
    /// constant K, m and Rayleigh parts): the change of [`System::coefficients`].
    pub fn coefficient_change(&self, change: &HubTerms, op: Combination) -> Coefficients {
        self.coefficients_of(change, op, false)
    }

    /// The gyroscopic part of the damping operator at `hub`, G = 2 Σ W_ij M_ij (no Rayleigh
    /// damping).
    pub fn gyroscopic_coefficients(&self, hub: &HubMotion) -> Coefficients {
        self.coefficients_of(&hub.terms(), Combination::DAMPING, false)
    }

    /// The coefficients for the hub terms `t`; `constant`: with the parts that do not depend
    /// on the hub motion (K, m, Rayleigh and modal damping).
    fn coefficients_of(&self, t: &HubTerms, op: Combination, constant: bool) -> Coefficients {
        let mut c = [0.0; TERMS];
        self.coefficients_of_into(t, op, constant, &mut c);
        c
    }

    /// [`System::coefficients_of`] into `c`, which must be all zeros (no copies of the array
    /// in the products' hot paths).
    fn coefficients_of_into(
        &self,
        t: &HubTerms,
        op: Combination,
        constant: bool,
        c: &mut Coefficients,
    ) {
        let (alpha_r, beta_r) = self.proportional_damping();
        let mass = if constant {
            c[0] = op.k + op.c * beta_r;
            if self.modal.is_some() {
                c[MODAL_DAMPING] = op.c;
            }
            op.m + op.c * alpha_r
        } else {
            0.0
        };
        let (w, q) = (t.w, t.q);
        for i in 0..3 {
            for j in 0..3 {
                // m = Σ M_ii, c = 2 Σ W_ij M_ij, k ⊃ Σ Q_ij M_ij.
                let diagonal = if i == j { mass } else { 0.0 };
                c[1 + 3 * i + j] = diagonal + op.c * 2.0 * w[i][j] + op.k * q[i][j];
            }
        }
        if self.dynamic_stiffening {
            for (l, coef) in t.kd_coefficients().into_iter().enumerate() {
                c[10 + l] = op.k * coef;
            }
        }
        if self.has_rotor() {
            let rotor = &self.disc.rotor;
            let ops = rotor.operators(t);
            for a in 0..2 {
                for b in 0..2 {
                    let diagonal = if a == b { mass * rotor.inertia[a] } else { 0.0 };
                    c[ROTOR + 2 * a + b] =
                        diagonal + op.c * ops.damping[a][b] + op.k * ops.stiffness[a][b];
                }
            }
        }
    }

    /// Whether the tip body's rotary terms are among the terms.
    fn has_rotor(&self) -> bool {
        self.terms.len() > ROTOR
    }

    /// The diagonal mass block M_ii.
    fn mass_block(&self, i: usize) -> &Term {
        &self.terms[1 + 4 * i]
    }

    /// y += s C_ζ x (nothing without modal damping).
    fn modal_mul_add_into(&self, s: f64, x: &[f64], y: &mut [f64]) {
        if let Some(term) = &self.modal_term {
            term.mul_add_into(s, x, y);
        } else if let Some(low) = self.low_rank_damping() {
            low.mul_add_into(s, x, y);
        }
    }

    /// vᵀ C v of the damping that does not depend on the hub motion (Rayleigh and modal): the
    /// power the damping forces dissipate at the velocity v.
    pub fn damping_form(&self, v: &[f64]) -> f64 {
        let mut cv = vec![0.0; v.len()];
        self.mul_add_into(&HubMotion::default(), Combination::DAMPING, v, &mut cv);
        dot(v, &cv)
    }

    /// The operator at `hub` as a dense matrix, the low-rank part of the modal damping
    /// included (for the modal analysis and the linear models).
    pub fn dense_operator(&self, hub: &HubMotion, op: Combination) -> nalgebra::DMatrix<f64> {
        let mut values = vec![0.0; self.pattern().nnz()];
        self.assemble_coefficients_into(&self.coefficients(hub, op), &mut values);
        let mut a = self.pattern().to_dense(&values);
        if let Some(low) = self.low_rank_damping()
            && op.c != 0.0
        {
            for (u, w) in low.columns.iter().zip(&low.weights) {
                let u = nalgebra::DVector::from_column_slice(u);
                a += (&u * u.transpose()) * (op.c * w);
            }
        }
        a
    }

    /// Strain energy ½ qᵀ K q.
    pub fn strain_energy(&self, q: &[f64]) -> f64 {
        0.5 * self.stiffness_upper.quadratic_form(q)
    }

    /// The mass matrix on the pattern of its own non-zeros (no couplings between s, r and the
    /// bending DOFs, so its factors are much sparser than those of the shared pattern).
    /// Entries below [`MASS_ROUND_OFF`] of the largest are the round-off of blocks that cancel
    /// (the reduced basis is M-orthonormal: Σ M_ii is the identity, each M_ii is not) and are
    /// dropped, so that a diagonal mass is seen to be one.
    pub fn mass_matrix(&self) -> (Pattern, Vec<f64>) {
        let shared = self.pattern();
        let mut all = vec![0.0; shared.nnz()];
        for i in 0..3 {
            self.mass_block(i).add_scaled_into(1.0, &mut all);
        }
        if self.has_rotor() {
            for a in 0..2 {
                self.terms[ROTOR + 3 * a].add_scaled_into(self.disc.rotor.inertia[a], &mut all);
            }
        }
        let largest = all.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        for v in &mut all {
            if v.abs() < MASS_ROUND_OFF * largest {
                *v = 0.0;
            }
        }
        let mut pattern = Pattern {
            n: shared.n,
            col_ptr: vec![0],
            row_idx: Vec::new(),
        };
        let mut values = Vec::new();
        for j in 0..shared.n {
            for p in shared.col_ptr[j]..shared.col_ptr[j + 1] {
                if all[p] != 0.0 {
                    pattern.row_idx.push(shared.row_idx[p]);
                    values.push(all[p]);
                }
            }
            pattern.col_ptr.push(values.len());
        }
        (pattern, values)
    }

    /// Values of the operator on the shared pattern. The low-rank part of a finite-element
    /// plate's modal damping is not on it ([`System::dense_operator`] has it).
    pub fn assemble_into(&self, hub: &HubMotion, op: Combination, out: &mut [f64]) {
        debug_assert!(
            op.c == 0.0 || self.low_rank_damping().is_none(),
            "a damping operator with a low-rank part: dense_operator"
        );
        self.assemble_coefficients_into(&self.coefficients(hub, op), out);
    }

    /// Values on the shared pattern of Σ cᵢ Termᵢ, without the low-rank part of the modal
    /// damping ([`System::low_rank_damping`]).
    pub fn assemble_coefficients_into(&self, c: &Coefficients, out: &mut [f64]) {
        out.fill(0.0);
        for (term, &ci) in self.terms.iter().zip(c) {
            if ci != 0.0 {
                term.add_scaled_into(ci, out);
            }
        }
        if let Some(term) = &self.modal_term
            && c[MODAL_DAMPING] != 0.0
        {
            term.add_scaled_into(c[MODAL_DAMPING], out);
        }
    }

    /// y += (operator) x.
    pub fn mul_add_into(&self, hub: &HubMotion, op: Combination, x: &[f64], y: &mut [f64]) {
        self.mul_add_coefficients_into(&self.coefficients(hub, op), x, y);
    }

    /// y += (Σ cᵢ Termᵢ) x; terms with cᵢ = 0 cost nothing, so a difference of two operators
    /// (the refinement's S - S_ref) touches only the terms the hub motion changed.
    pub fn mul_add_coefficients_into(&self, c: &Coefficients, x: &[f64], y: &mut [f64]) {
        for (term, &ci) in self.terms.iter().zip(c) {
            if ci != 0.0 {
                term.mul_add_into(ci, x, y);
            }
        }
        if c[MODAL_DAMPING] != 0.0 {
            self.modal_mul_add_into(c[MODAL_DAMPING], x, y);
        }
    }

    /// y += Σ opₖ(hub) xₖ for up to three operators in one pass over each term they share (a
    /// hub term appears in both c and k, a diagonal block M_ii also in m).
    pub fn mul_add_ops_into<const K: usize>(
        &self,
        hub: &HubMotion,
        ops: [(Combination, &[f64]); K],
        y: &mut [f64],
        z: &mut Vec<f64>,
    ) {
        let terms = hub.terms();
        let mut c = [[0.0; TERMS]; K];
        for (ck, (op, _)) in c.iter_mut().zip(&ops) {
            self.coefficients_of_into(&terms, *op, true, ck);
        }
        self.mul_add_sums_into(&c, ops.map(|(_, x)| x), y, z);
    }

    /// y += Σₖ (Σᵢ cₖᵢ Termᵢ) xₖ for up to three coefficient sets, one pass over each term;
    /// `z` is scratch (resized to n).
    pub fn mul_add_sums_into<const K: usize>(
        &self,
        c: &[Coefficients; K],
        x: [&[f64]; K],
        y: &mut [f64],
        z: &mut Vec<f64>,
    ) {
        const { assert!(K <= 3, "at most three operators per pass") };
        z.resize(self.n(), 0.0);
        for (i, term) in self.terms.iter().enumerate() {
            let mut used = (0..K).filter(|&k| c[k][i] != 0.0);
            match (used.next(), used.next(), used.next()) {
                (None, ..) => {}
                (Some(a), None, _) => term.mul_add_into(c[a][i], x[a], y),
                (Some(a), Some(b), None) => {
                    term.mul_add_sum_into([c[a][i], c[b][i]], [x[a], x[b]], y, z)
                }
                (Some(a), Some(b), Some(d)) => {
                    term.mul_add_sum_into([c[a][i], c[b][i], c[d][i]], [x[a], x[b], x[d]], y, z)
                }
            }
        }
        let i = MODAL_DAMPING;
        let mut used = (0..K).filter(|&k| c[k][i] != 0.0);
        match (used.next(), used.next()) {
            (None, _) => {}
            (Some(a), None) => self.modal_mul_add_into(c[a][i], x[a], y),
            (Some(_), Some(_)) => {
                // One product with the combination (z is free again after the terms).
                z.fill(0.0);
                for k in (0..K).filter(|&k| c[k][i] != 0.0) {
                    for (zj, xj) in z.iter_mut().zip(x[k]) {
                        *zj += c[k][i] * xj;
                    }
                }
                let combined = std::mem::take(z);
                self.modal_mul_add_into(1.0, &combined, y);
                *z = combined;
            }
        }
    }

    /// f = -Σ_i (α_i Z_i + Q_i1 X_i + Q_i2 Y_i).
    pub fn load_into(&self, hub: &HubMotion, f: &mut [f64]) {
        self.load_of_into(&hub.terms(), f);
    }

    /// The derivative of f at `hub` along the change `direction` of the hub motion (f is
    /// linear in Q and α).
    pub fn load_tangent_into(&self, hub: &HubMotion, direction: &HubMotion, f: &mut [f64]) {
        self.load_of_into(&hub.terms_tangent(direction), f);
    }

    /// The combination of the load vectors with the hub terms `t`.
    pub fn load_of_into(&self, t: &HubTerms, f: &mut [f64]) {
        let q = t.q;
        let d = &self.disc;
        f.fill(0.0);
        for i in 0..3 {
            for (vec, s) in [
                (&d.z[i], t.alpha[i]),
                (&d.x[i], q[i][0]),
                (&d.y[i], q[i][1]),
            ] {
                if s != 0.0 {
                    for (fa, va) in f.iter_mut().zip(vec) {
                        *fa -= s * va;
                    }
                }
            }
        }
        if self.has_rotor() {
            let rotor = &d.rotor;
            let g = rotor.operators(t).load;
            for (row, s) in rotor.rows.iter().zip(g) {
                for (fa, va) in f.iter_mut().zip(row) {
                    *fa -= s * va;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::term::{BLOCK_SMALL_COLS, BlockValues};
    use super::*;
    use crate::plate::params::Params;

    fn system() -> System {
        damped_system((0.0, 0.0))
    }

    fn damped_system(rayleigh: (f64, f64)) -> System {
        let p = Params {
            n_elements_length: 3,
            n_elements_width: 2,
            ..Default::default()
        };
        System::new(crate::plate::fem::assemble(&p), true, rayleigh)
    }

    #[test]
    fn an_all_zero_matrix_is_a_term_that_adds_nothing() {
        // Regression: an all-zero matrix (here M11 of a one-DOF bending system) was stored
        // as a dense block with no columns, and its product panicked ("chunk size must be
        // non-zero") whenever its coefficient was not zero, e.g. in the mass of every step.
        let pattern = Pattern::from_groups(1, &[vec![0]]);
        let zero = Term::new(&pattern, &[0.0]);
        let mut y = [1.0];
        zero.mul_add_into(2.0, &[3.0], &mut y);
        assert_eq!(y, [1.0]);
    }

    #[test]
    fn mass_matrix_on_its_own_pattern_is_the_mass() {
        let sys = system();
        let (pattern, values) = sys.mass_matrix();
        let mut total = vec![0.0; sys.pattern().nnz()];
        sys.assemble_into(&HubMotion::default(), Combination::MASS, &mut total);
        let (own, shared) = (pattern.to_dense(&values), sys.pattern().to_dense(&total));
        // Equal but for the assembly's round-off (entries of 1e-17 of the largest), dropped.
        let largest = shared.amax();
        for (a, b) in own.iter().zip(shared.iter()) {
            assert!(
                a == b || (*a == 0.0 && b.abs() < MASS_ROUND_OFF * largest),
                "the mass on its own pattern differs: {a} vs {b}"
            );
        }
        assert!(pattern.nnz() < sys.pattern().nnz() / 2);
    }

    /// Undamped, a diagonal block M_ii carries two of the three operators (m and k), an
    /// off-diagonal one two (c and k), K one; Rayleigh damping puts all three on M_ii.
    #[test]
    fn fused_products_equal_separate_ones() {
        for rayleigh in [(0.0, 0.0), (0.3, 2e-3)] {
            fused_products_equal_separate_ones_with(damped_system(rayleigh));
        }
        // The reduced variant's projected matrices are dense blocks (the bending and the
        // in-plane functions apart): with 6 modes every one fits the column form; with 40
        // (the in-plane modes come in) the others take the other paths: more than 16 rows
        // and at most 16 columns (the small gather buffer), more columns (the large one),
        // or too sparse for a block.
        let mut paths = std::collections::BTreeSet::new();
        for modes in [6, 40] {
            let reduced = reduced_system_of(modes);
            let used: Vec<_> = reduced.terms.iter().map(product_path).collect();
            assert!(
                modes != 6 || used.iter().all(|&p| p == "columns"),
                "{used:?}"
            );
            paths.extend(used);
            fused_products_equal_separate_ones_with(reduced);
        }
        for path in [
            "columns",
            "rows, small buffer",
            "rows, large buffer",
            "sparse rows",
        ] {
            assert!(paths.contains(path), "no term takes {path}: {paths:?}");
        }
    }

    /// Which of the block products `t` takes.
    fn product_path(t: &Term) -> &'static str {
        match &t.block {
            None => "sparse rows",
            Some(b) if matches!(b.values, BlockValues::Columns(_)) => "columns",
            Some(b) if b.cols.len() <= BLOCK_SMALL_COLS => "rows, small buffer",
            Some(_) => "rows, large buffer",
        }
    }

    fn reduced_system() -> System {
        reduced_system_of(6)
    }

    fn reduced_system_of(n_modes: usize) -> System {
        let p = Params::default();
        let (disc, _) =
            crate::plate::fe_modes::project(&crate::plate::fem::assemble(&p), n_modes).unwrap();
        System::new(disc, true, (0.0, 0.0))
    }

    /// The reduced basis is M-orthonormal, so its mass is the identity once the round-off of
    /// the cancelling blocks M_ii is dropped.
    #[test]
    fn the_reduced_mass_is_the_identity() {
        let (pattern, values) = reduced_system().mass_matrix();
        assert_eq!(pattern.nnz(), pattern.n, "not diagonal");
        for (j, v) in values.iter().enumerate() {
            assert_eq!(pattern.row_idx[pattern.col_ptr[j]], j);
            assert!((v - 1.0).abs() < 1e-12, "m_{j}{j} = {v}");
        }
    }

    fn fused_products_equal_separate_ones_with(sys: System) {
        fused_products_of_equal_separate_ones(
            &sys,
            [
                Combination::MASS,
                Combination::DAMPING,
                Combination::STIFFNESS,
            ],
        );
    }

    /// The fused products of the operators `ops` at a general hub motion against the dense
    /// operators one by one.
    fn fused_products_of_equal_separate_ones(sys: &System, ops: [Combination; 3]) {
        let hub = HubMotion {
            omega: [0.3, -1.2, 0.7],
            domega: [0.1, 0.4, -0.2],
            accel: [0.5, 0.0, -0.3],
        };
        let n = sys.n();
        let x: [Vec<f64>; 3] =
            std::array::from_fn(|k| (0..n).map(|i| ((i * (k + 3)) % 7) as f64 - 3.0).collect());
        let mut fused = vec![0.0; n];
        sys.mul_add_ops_into(
            &hub,
            [(ops[0], &x[0]), (ops[1], &x[1]), (ops[2], &x[2])],
            &mut fused,
            &mut Vec::new(),
        );
        let mut separate = nalgebra::DVector::zeros(n);
        for k in 0..3 {
            separate +=
                sys.dense_operator(&hub, ops[k]) * nalgebra::DVector::from_column_slice(&x[k]);
        }
        for (a, b) in fused.iter().zip(separate.iter()) {
            assert!((a - b).abs() <= 1e-12 * b.abs().max(1.0), "{a} vs {b}");
        }
    }

    /// With modal damping (the finite elements' low-rank part, the reduced variant's dense
    /// term): three operators, two of them with damping.
    #[test]
    fn fused_products_with_modal_damping_equal_the_dense_operators() {
        use crate::plate::modal_damping::{ModalDamping, Ratios};
        let ratios = Ratios {
            all: 0.02,
            lowest: [0.05, 0.0, 0.0],
        };
        let fe = crate::plate::fem::assemble(&Params {
            n_elements_length: 3,
            n_elements_width: 2,
            ..Default::default()
        });
        let low = ModalDamping::lowest_modes(&fe, ratios, 6).unwrap();
        let reduced = reduced_system().disc;
        let dense = ModalDamping::every_mode(&reduced, ratios).unwrap();
        let ops = [
            Combination::MASS,
            Combination::DAMPING,
            crate::plate::integrator::Scheme::new(0.7).effective_op(0.01),
        ];
        for sys in [
            System::new(fe, true, (0.2, 1e-4)).with_modal_damping(low),
            System::new(reduced, true, (0.0, 0.0)).with_modal_damping(dense),
        ] {
            fused_products_of_equal_separate_ones(&sys, ops);
        }
    }

    #[test]
    fn strain_energy_from_the_upper_triangle_is_half_the_full_quadratic_form() {
        let sys = system();
        let q: Vec<f64> = (0..sys.n()).map(|i| ((i * 5) % 11) as f64 - 5.0).collect();
        let mut kq = vec![0.0; sys.n()];
        sys.mul_add_into(&HubMotion::default(), Combination::STIFFNESS, &q, &mut kq);
        let full = 0.5 * crate::linalg::dot(&q, &kq);
        let energy = sys.strain_energy(&q);
        assert!(
            (energy - full).abs() <= 1e-12 * full.abs(),
            "{energy} vs {full}"
        );
    }
}
