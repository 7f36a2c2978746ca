//! Generalized-α integration (Chung & Hulbert 1993) of m q̈ + c(t) q̇ + k(t) q = f(t): implicit,
//! second order and unconditionally stable for every spectral radius ρ∞ ∈ [0, 1]; ρ∞ = 1 is
//! the trapezoidal rule (Newmark γ = 1/2, β = 1/4, no numerical damping), ρ∞ < 1 damps the
//! modes the step does not resolve towards ρ∞ per step while the resolved ones keep their
//! amplitude to third order in ωh.
//!
//! Why: a master holds its inputs over a communication step, so the hub motion jumps at
//! communication points and excites the plate's in-plane modes (about 1e4 rad/s, ωh ≫ 1). The
//! trapezoidal rule keeps them at full amplitude, aliased to an alternation at the Nyquist rate
//! of the sampled outputs; with ρ∞ < 1 they decay like ρ∞ⁿ.
//!
//! The scheme. With the Newmark updates of the acceleration-like variable a (Chung & Hulbert's
//! a: it tracks q̈ at t + (α_m - α_f) h, not at t), d₊ = d + h v + h²[(1/2 - β) a + β a₊],
//! v₊ = v + h[(1 - γ) a + γ a₊], the equation of motion is imposed in between the steps:
//! m[(1 - α_m) a₊ + α_m a] = (1 - α_f) F₊ + α_f F, with F = f - c q̇ - k q each at its own time
//! (the hub terms are evaluated at t and at t + h, not at an intermediate hub motion). F at
//! the start of the step is m q̈ with q̈ the consistent acceleration, which the state keeps
//! beside a (q̈ in `State::a`, a in `State::a_alpha`). Solving for Δ = a₊ - a:
//!
//!   S Δ = f₊ - c₊ v* - k₊ d* - m b,   S = μ m + γ h c + β h² k,
//!   v* = v + h a,  d* = d + h v + h²/2 a,  b = (a - α_f q̈)/(1 - α_f),  μ = (1 - α_m)/(1 - α_f),
//!
//! and the consistent acceleration at t + h follows from the same equation with no solve:
//! q̈₊ = b + μ Δ (plus the gyroscopic term below). So the root loads, which need q̈, stay
//! consistent with the state at every communication point. At ρ∞ = 1 (α_m = α_f = 1/2) and
//! a = q̈ this is the trapezoidal rule S = m + h/2 c + h²/4 k, term for term. At an input jump
//! both q̈ and a change by the jump m Δq̈ = Δf - Δc q̇ - Δk q, so a held input is integrated
//! exactly as held over the step and ρ∞ = 1 stays today's trapezoidal rule.
//!
//! The gyroscopic force is taken on displacement differences, so that its impulse is that of
//! the displacement change. A held input jump excites the in-plane modes far beyond the
//! step's resolution (ωh ≈ 100), and their stretch Δs, through the Coriolis coupling 2ω × ṡ,
//! kicks the bending modes by the impulse G Δs whatever the path. The trapezoidal rule's
//! damping term sums exactly to that (h (v + v₊)/2 = d₊ − d); generalized-α's,
//! h [(1 − α_f) v₊ + α_f v], differs from d₊ − d by h²(β − γ/2)Δ, huge for those modes (at
//! ρ∞ = 0.7 and 10 ms the bending amplitude after a spin jump came out 46× the converged
//! one). So the balance takes the gyroscopic part G of c (not the Rayleigh part) on
//!
//!   v_g = w₁ (d₊ − d)/h + w₀ (d − d₋)/h₋      ([`Scheme::gyroscopic`]),
//!
//! the two displacement differences extrapolated linearly from their centres t + h/2 and
//! t − h₋/2 to the balance's time t + (1 − α_f)h: second order, and its impulse telescopes to
//! G Δd for any transient that settles. With d₊ = d* + βh²Δ this adds g G to S,
//! g = h (w₁β − (1 − α_f)γ)/(1 − α_f), and −G₊ e* to the right-hand side, e* the predictor's
//! part of (v_g − v_f)/(1 − α_f); the consistent acceleration gains m⁻¹ G₊ (e* + g Δ). The
//! state keeps d₋ and h₋ for it. At ρ∞ = 1, w₁ = 1 and w₀ = 0: v_g = v_f, nothing changes.
//!
//! S changes with the hub motion only through γh c + g G and βh² k. So S is factored at a
//! reference hub motion and reused: the step solves with the reference factors and refines,
//! x ← x + S_ref⁻¹ (b - S x), until the error left is below [`SOLVE_TOL`] of Δ, a small
//! fraction of the step's truncation error. The factors are renewed when that is cheaper on
//! average than refining on them, when a held hub motion has cost a refactorization in sweeps,
//! or when the refinement stalls. A step h that differs from the reference's by round-off
//! ([`STEP_ROUNDOFF`]: masters compute h as a difference of communication points) uses the
//! reference factors as they are; one that differs by up to [`STEP_REFINED`] is refined like a
//! changed hub motion. At a hub motion held since its factorization S equals the reference
//! exactly and a step is one solve. With a modal damping that has a low-rank part (the finite elements',
//! `crate::plate::modal_damping`), S is that part plus the sparse rest: the sparse rest is
//! factored and the solves take the low-rank part by the Woodbury identity (`woodbury.rs`). The reference and the counts that decide the next
//! refactorization are part of the saved state, so a restored run takes the same path and
//! replays bit for bit.

mod retarget;
mod woodbury;

pub use retarget::StepEnd;
use woodbury::EffectiveFactors;

use crate::error::{Error, Result};
use crate::linalg::dot;
use crate::linalg::{EffectiveLu, MassFactor};
use crate::plate::hub::HubMotion;
use crate::plate::system::{Coefficients, Combination, MODAL_DAMPING, System};
use serde::{Deserialize, Serialize};

/// Integrator state: time, displacements, velocities and accelerations of the generalized
/// coordinates, the generalized-α acceleration variable, and the hub motion at `t` with which
/// `a` is consistent.
#[derive(Debug, PartialEq, Serialize, Deserialize)]
pub struct State {
    pub t: f64,
    pub d: Vec<f64>,
    pub v: Vec<f64>,
    /// The consistent acceleration q̈ at `t` (m q̈ = f - c q̇ - k q): what the root loads read.
    pub a: Vec<f64>,
    /// Chung & Hulbert's acceleration-like variable, which the Newmark updates carry; it equals
    /// `a` at ρ∞ = 1 and at the start of a run.
    pub a_alpha: Vec<f64>,
    pub hub: HubMotion,
    /// The displacements one step back and that step's length (0: no step yet), for the
    /// gyroscopic velocity v_g (module docs).
    pub d_prev: Vec<f64>,
    pub h_prev: f64,
}

/// By hand for `clone_from`, which copies into the vectors already there: the step's backup
/// of the state is then no allocation (the derived `clone_from` allocates four vectors).
impl Clone for State {
    fn clone(&self) -> Self {
        State {
            t: self.t,
            d: self.d.clone(),
            v: self.v.clone(),
            a: self.a.clone(),
            a_alpha: self.a_alpha.clone(),
            hub: self.hub,
            d_prev: self.d_prev.clone(),
            h_prev: self.h_prev,
        }
    }

    fn clone_from(&mut self, source: &Self) {
        self.t = source.t;
        self.d.clone_from(&source.d);
        self.v.clone_from(&source.v);
        self.a.clone_from(&source.a);
        self.a_alpha.clone_from(&source.a_alpha);
        self.hub = source.hub;
        self.d_prev.clone_from(&source.d_prev);
        self.h_prev = source.h_prev;
    }
}

impl State {
    pub fn at_rest(n: usize, t: f64, hub: HubMotion) -> Self {
        State {
            t,
            d: vec![0.0; n],
            v: vec![0.0; n],
            a: vec![0.0; n],
            a_alpha: vec![0.0; n],
            hub,
            d_prev: vec![0.0; n],
            h_prev: 0.0,
        }
    }
}

/// Chung & Hulbert's parameters for the spectral radius ρ∞ at infinite frequency:
/// α_m = (2ρ∞ - 1)/(ρ∞ + 1), α_f = ρ∞/(ρ∞ + 1), γ = 1/2 - α_m + α_f, β = (1 - α_m + α_f)²/4
/// (second order, unconditionally stable, the high-frequency dissipation maximal for the given
/// low-frequency one).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scheme {
    pub spectral_radius: f64,
    pub alpha_m: f64,
    pub alpha_f: f64,
    pub gamma: f64,
    pub beta: f64,
}

impl Scheme {
    /// `rho` in [0, 1] (validated with the parameters).
    pub fn new(rho: f64) -> Self {
        let alpha_m = (2.0 * rho - 1.0) / (rho + 1.0);
        let alpha_f = rho / (rho + 1.0);
        let shift = 1.0 - alpha_m + alpha_f;
        Scheme {
            spectral_radius: rho,
            alpha_m,
            alpha_f,
            gamma: 0.5 - alpha_m + alpha_f,
            beta: 0.25 * shift * shift,
        }
    }

    /// The trapezoidal rule (ρ∞ = 1).
    pub fn trapezoidal() -> Self {
        Scheme::new(1.0)
    }

    /// μ = (1 - α_m)/(1 - α_f), the mass coefficient of S (1 for the trapezoidal rule).
    fn mass_weight(&self) -> f64 {
        (1.0 - self.alpha_m) / (1.0 - self.alpha_f)
    }

    /// S = μ m + γ h c + β h² k, before the gyroscopic weight of [`Scheme::gyroscopic`].
    pub fn effective_op(&self, h: f64) -> Combination {
        Combination {
            m: self.mass_weight(),
            c: self.gamma * h,
            k: self.beta * h * h,
        }
    }

    /// The weights (w₁, w₀) of the displacement differences (d₊ − d)/h and (d − d₋)/h₋ in
    /// the gyroscopic velocity v_g = w₁ (d₊ − d)/h + w₀ (d − d₋)/h₋: their centres t + h/2
    /// and t − h₋/2 extrapolated linearly to the balance's time t + (1 − α_f) h. `h_prev` 0:
    /// no step before (a start at rest), taken as one of length h. (1, 0) at ρ∞ = 1.
    pub fn gyroscopic(&self, h: f64, h_prev: f64) -> (f64, f64) {
        let h_prev = if h_prev > 0.0 { h_prev } else { h };
        let w1 = ((1.0 - self.alpha_f) * h + 0.5 * h_prev) / (0.5 * (h + h_prev));
        (w1, 1.0 - w1)
    }

    /// The trapezoidal rule, for which the gyroscopic velocity is generalized-α's own.
    fn is_trapezoidal(&self) -> bool {
        self.spectral_radius == 1.0
    }
}

/// The (hub motion, step, gyroscopic weight) at which the effective matrix was last
/// factored.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Reference {
    pub hub: HubMotion,
    pub h: f64,
    /// The weight g of the gyroscopic operator in S (0 for the trapezoidal rule).
    pub gyro: f64,
}

/// The gyroscopic operator at the end of a step and its weight g in S.
struct Gyroscopic {
    coefficients: Coefficients,
    weight: f64,
}

/// What the solver remembers about its factorization; part of the saved state so that a
/// restored run takes the same refinement path and replays bit for bit.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct FactorMemo {
    pub reference: Option<Reference>,
    /// Steps solved on the reference factors, and the refinement sweeps they took.
    pub steps: u32,
    pub sweeps: u32,
    /// Sweeps of the last step.
    pub last_sweeps: u32,
    /// Sweeps spent since the hub motion last changed (over a step or by an input jump).
    pub held_sweeps: u32,
}

/// Counters for benchmarks and the closing notes.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Stats {
    pub steps: u64,
    pub refactorizations: u64,
    pub refinement_iterations: u64,
}

/// Largest refinement sweeps before refactoring, and the slowest acceptable contraction.
const MAX_REFINEMENTS: u32 = 8;
const MAX_CONTRACTION: f64 = 0.1;
/// Refinement stops when the correction is below `SOLVE_TOL` of the step's change of
/// acceleration Δ. The solve error δ moves d₊ by βh² δ, while the local truncation error is of
/// order h² |Δ|/12 (Zienkiewicz & Xie's estimate for the trapezoidal rule; generalized-α's
/// error constant is larger), so the solve adds a few SOLVE_TOL of the truncation error: the
/// integrator keeps its order and its error constant. Refinement also stops when the
/// correction has stopped shrinking below `FLOOR_TOL` of the acceleration: the round-off floor
/// of a direct solve is about ε·cond(S), and cond(S) reaches 1e5-1e6 here (stiff membrane
/// modes).
pub const SOLVE_TOL: f64 = 1e-6;
const FLOOR_TOL: f64 = 1e-10;
/// The error estimate θ/(1-θ) of the last correction is a model of the alternating
/// contraction, not a bound: over the paper's spin-up at ρ∞ = 0.8 the true error of the worst
/// step was 1.2 times the estimate (a unit test compares every step with a direct solve), so
/// refinement stops at half the tolerance (5 % more sweeps).
const ESTIMATE_SAFETY: f64 = 2.0;
/// A step whose length differs from the reference's by at most this fraction solves with the
/// reference factors as they are. The c and k parts of S scale with h and h², and S⁻¹(γh c +
/// βh² k) = 1 - μ S⁻¹ m has norm below one, so the solve error this leaves is below
/// 2 STEP_ROUNDOFF |Δ|, 1/500 of SOLVE_TOL. Masters compute h as a difference of communication
/// points, t_k+1 - t_k, which differs from the nominal step by round-off of t: 1e-13 of h at
/// t = 10 s and 1e-9 at t = 1e5 s for h = 10 ms.
pub const STEP_ROUNDOFF: f64 = 1e-9;
/// A step whose length differs from the reference's by at most this fraction is refined on
/// the reference factors (each sweep then multiplies by every term, K and m included, since
/// their coefficients in S changed); a larger change refactors.
pub const STEP_REFINED: f64 = 1e-2;
/// Cost of a numeric refactorization in refinement sweeps (one product with ΔS and one
/// solve): measured 13, 24 and 33 on the 8×4, 16×8 and 32×16 meshes (benches/plate.rs).
const REFACTOR_COST_IN_SWEEPS: u32 = 20;

#[derive(Clone, Debug)]
pub struct GeneralizedAlpha {
    scheme: Scheme,
    effective: EffectiveFactors,
    mass: MassFactor,
    memo: FactorMemo,
    values: Vec<f64>,
    rhs: Vec<f64>,
    d_pred: Vec<f64>,
    v_pred: Vec<f64>,
    /// b = (a - α_f q̈)/(1 - α_f), the acceleration the mass term of the step's equation sees.
    a_mass: Vec<f64>,
    change: Vec<f64>,
    correction: Vec<f64>,
    product: Vec<f64>,
    /// Scratch of the fused products (the combination of their vectors).
    combined: Vec<f64>,
    /// e* of the gyroscopic correction, then e* + g Δ.
    gyro_excess: Vec<f64>,
    /// The displacements at the start of the step (the next step's d₋).
    d_start: Vec<f64>,
    /// The last step's h and h₋, and whether it had a gyroscopic term ([`StepEnd`]).
    last_h: f64,
    last_h_prev: f64,
    last_gyroscopic: bool,
    /// Scratch of [`GeneralizedAlpha::retarget`].
    correction_total: Vec<f64>,
    pub stats: Stats,
}

/// An acceleration with a non-finite entry: the hub motion `hub` is too large.
fn refuse_overflow(acceleration: &[f64], hub: &HubMotion) -> Result<()> {
    if acceleration.iter().all(|v| v.is_finite()) {
        return Ok(());
    }
    Err(Error::Overflow(format!(
        "the hub motion (plate frame) omega = {:?} rad/s, domega = {:?} rad/s2, accel = {:?} \
         m/s2 is too large for the model: the accelerations it implies are not finite in \
         double precision",
        hub.omega, hub.domega, hub.accel
    )))
}

fn norm_inf(x: &[f64]) -> f64 {
    x.iter().fold(0.0, |m, v| m.max(v.abs()))
}

impl GeneralizedAlpha {
    /// Symbolic analysis once, and the Cholesky factorization of the (constant) mass matrix on
    /// its own pattern (it has no couplings between the displacement components).
    pub fn new(sys: &System, scheme: Scheme) -> Result<Self> {
        let n = sys.n();
        let (mass_pattern, mass_values) = sys.mass_matrix();
        let mass = MassFactor::new(&mass_pattern, &mass_values)?;
        Ok(GeneralizedAlpha {
            scheme,
            effective: EffectiveFactors::new(EffectiveLu::for_pattern(sys.pattern())?),
            mass,
            memo: FactorMemo::default(),
            values: vec![0.0; sys.pattern().nnz()],
            rhs: vec![0.0; n],
            d_pred: vec![0.0; n],
            v_pred: vec![0.0; n],
            a_mass: vec![0.0; n],
            change: vec![0.0; n],
            correction: vec![0.0; n],
            product: vec![0.0; n],
            combined: vec![0.0; n],
            gyro_excess: vec![0.0; n],
            d_start: vec![0.0; n],
            last_h: 0.0,
            last_h_prev: 0.0,
            last_gyroscopic: false,
            correction_total: vec![0.0; n],
            stats: Stats::default(),
        })
    }

    pub fn scheme(&self) -> Scheme {
        self.scheme
    }

    pub fn memo(&self) -> FactorMemo {
        self.memo
    }

    /// Forgets the factorization's reference, so that the next step factors at its own hub
    /// motion as a new solver would: a run from new initial conditions does not depend on
    /// what the solver did before.
    pub fn forget_factors(&mut self) {
        self.memo = FactorMemo::default();
    }

    /// Factors at the memo's reference (used when a saved state is restored).
    pub fn restore_memo(&mut self, sys: &System, memo: &FactorMemo) -> Result<()> {
        if let Some(r) = memo.reference
            && self.memo.reference != Some(r)
        {
            self.factor_at(sys, r)?;
        }
        self.memo = *memo;
        Ok(())
    }

    fn factor_at(&mut self, sys: &System, r: Reference) -> Result<()> {
        let coefficients = self.effective_coefficients(sys, &r);
        sys.assemble_coefficients_into(&coefficients, &mut self.values);
        self.memo = FactorMemo::default();
        self.effective
            .refactor(sys, &self.values, coefficients[MODAL_DAMPING])?;
        self.memo.reference = Some(r);
        self.stats.refactorizations += 1;
        Ok(())
    }

    /// Refactor when the last step's sweeps exceed the average cost per step on the current
    /// factors, the refactorization included: the rule that minimizes the long-run cost when
    /// the sweeps grow as the hub motion drifts from the reference. While the hub motion is
    /// held (`held`: the step ends at the motion it starts from), the sweeps stay the same
    /// and factors at the held motion would make every further step exact: refactor once the
    /// sweeps spent at it reach the cost of a refactorization (rent or buy: at most twice the
    /// cost of the better choice, however long the hold lasts).
    fn refactor_is_cheaper(&self, held: bool) -> bool {
        let m = &self.memo;
        let (steps, sweeps) = (u64::from(m.steps), u64::from(m.sweeps));
        let drifting = steps > 0
            && u64::from(m.last_sweeps) * steps > u64::from(REFACTOR_COST_IN_SWEEPS) + sweeps;
        drifting || (held && m.held_sweeps >= REFACTOR_COST_IN_SWEEPS)
    }

    /// Replaces `st.a` by the acceleration consistent with the equation of motion at
    /// `st.hub`, m q̈ = f - c q̇ - k q (m is constant, factored once), and starts the
    /// generalized-α variable there. Refuses (`st.a` then garbage) a hub motion whose
    /// acceleration overflows: finite but huge inputs (ω = 1e176 squares to inf).
    pub fn consistent_acceleration(&mut self, sys: &System, st: &mut State) -> Result<()> {
        sys.load_into(&st.hub, &mut st.a);
        let minus = |op: Combination| op.scaled(-1.0);
        sys.mul_add_ops_into(
            &st.hub,
            [
                (minus(Combination::DAMPING), &st.v),
                (minus(Combination::STIFFNESS), &st.d),
            ],
            &mut st.a,
            &mut self.combined,
        );
        self.mass.solve_in_place(&mut st.a);
        refuse_overflow(&st.a, &st.hub)?;
        st.a_alpha.clone_from(&st.a);
        Ok(())
    }

    /// Changes the hub motion of `st` to `hub` at the same instant: the acceleration jumps
    /// with the inputs, m Δq̈ = Δf - Δc q̇ - Δk q, and the generalized-α variable with it. Only
    /// the hub terms change (K, m and the Rayleigh damping cancel), so this touches a fraction
    /// of the matrices. A jump that overflows is refused and `st` left as it was.
    pub fn change_hub(&mut self, sys: &System, st: &mut State, hub: &HubMotion) -> Result<()> {
        // f, c and k are linear in the hub terms: Δf, Δc and Δk are the operators of the
        // terms' change, each formed once.
        let (new, old) = (hub.terms(), st.hub.terms());
        let back = old.minus(&new);
        let (dc, dk) = (
            sys.coefficient_change(&back, Combination::DAMPING), // -Δc
            sys.coefficient_change(&back, Combination::STIFFNESS), // -Δk
        );
        sys.load_of_into(&new.minus(&old), &mut self.change);
        sys.mul_add_sums_into(
            &[dc, dk],
            [&st.v, &st.d],
            &mut self.change,
            &mut self.combined,
        );
        self.mass.solve_in_place(&mut self.change);
        refuse_overflow(&self.change, hub)?;
        for ((a, a_alpha), c) in st.a.iter_mut().zip(&mut st.a_alpha).zip(&self.change) {
            *a += c;
            *a_alpha += c;
        }
        st.hub = *hub;
        self.memo.held_sweeps = 0;
        Ok(())
    }

    /// The derivative of the consistent acceleration of `st` along the change `direction` of
    /// its hub motion, into `out`: the jump of [`GeneralizedAlpha::change_hub`] is
    /// m Δq̈ = Δf − Δc q̇ − Δk q, and f, c − C_R and k − K are linear in the hub terms
    /// (W, Q, α), so ∂q̈ = m⁻¹ (δf − δc q̇ − δk q) with the terms' tangent, exactly.
    pub fn acceleration_tangent_into(
        &mut self,
        sys: &System,
        st: &State,
        direction: &HubMotion,
        out: &mut [f64],
    ) {
        let minus = |op: Combination| sys.coefficient_tangent(&st.hub, direction, op).map(|c| -c);
        sys.load_tangent_into(&st.hub, direction, out);
        sys.mul_add_sums_into(
            &[minus(Combination::DAMPING), minus(Combination::STIFFNESS)],
            [&st.v, &st.d],
            out,
            &mut self.combined,
        );
        self.mass.solve_in_place(out);
    }

    /// Advances `st` by `h` to the hub motion `hub_next` at t + h (see the module docs for the
    /// equations).
    pub fn step(
        &mut self,
        sys: &System,
        st: &mut State,
        h: f64,
        hub_next: &HubMotion,
    ) -> Result<()> {
        let Scheme {
            alpha_f,
            gamma,
            beta,
            ..
        } = self.scheme;
        let mu = self.scheme.mass_weight();
        for i in 0..st.d.len() {
            self.v_pred[i] = st.v[i] + h * st.a_alpha[i];
            self.d_pred[i] = st.d[i] + h * st.v[i] + 0.5 * h * h * st.a_alpha[i];
            self.a_mass[i] = (st.a_alpha[i] - alpha_f * st.a[i]) / (1.0 - alpha_f);
        }
        sys.load_into(hub_next, &mut self.rhs);
        let minus = |op: Combination| op.scaled(-1.0);
        sys.mul_add_ops_into(
            hub_next,
            [
                (minus(Combination::MASS), &self.a_mass),
                (minus(Combination::DAMPING), &self.v_pred),
                (minus(Combination::STIFFNESS), &self.d_pred),
            ],
            &mut self.rhs,
            &mut self.combined,
        );
        let gyroscopic = self.gyroscopic_excess(sys, st, h, hub_next);
        if let Some(gyro) = &gyroscopic {
            let minus_g = gyro.coefficients.map(|c| -c);
            sys.mul_add_coefficients_into(&minus_g, &self.gyro_excess, &mut self.rhs);
        }
        let weight = gyroscopic.as_ref().map_or(0.0, |g| g.weight);
        self.last_gyroscopic = gyroscopic.is_some();
        let held = st.hub == *hub_next;
        let mut change = std::mem::take(&mut self.change);
        let solved =
            self.solve_effective(sys, hub_next, held, h, weight, &mut change, norm_inf(&st.a));
        self.change = change;
        solved?;
        self.d_start.copy_from_slice(&st.d);
        let (h_gamma, hh_beta) = (gamma * h, beta * h * h);
        for i in 0..st.d.len() {
            let delta = self.change[i];
            st.d[i] = self.d_pred[i] + hh_beta * delta;
            st.v[i] = self.v_pred[i] + h_gamma * delta;
            st.a_alpha[i] += delta;
            st.a[i] = self.a_mass[i] + mu * delta;
        }
        if let Some(gyro) = gyroscopic {
            // m q̈₊ = m(b + μΔ) + G₊ (e* + g Δ): the balance's gyroscopic force was G₊ v_g.
            for (e, delta) in self.gyro_excess.iter_mut().zip(&self.change) {
                *e += gyro.weight * delta;
            }
            self.product.fill(0.0);
            sys.mul_add_coefficients_into(&gyro.coefficients, &self.gyro_excess, &mut self.product);
            self.mass.solve_in_place(&mut self.product);
            for (a, p) in st.a.iter_mut().zip(&self.product) {
                *a += p;
            }
        }
        (self.last_h, self.last_h_prev) = (h, st.h_prev);
        std::mem::swap(&mut st.d_prev, &mut self.d_start);
        st.h_prev = h;
        st.t += h;
        st.hub = *hub_next;
        self.stats.steps += 1;
        Ok(())
    }

    /// The reference a step of length `h` and gyroscopic weight `gyro` at `hub` solves
    /// against: `h` and `gyro` themselves, or the reference's when they differ by round-off
    /// only ([`STEP_ROUNDOFF`]).
    fn target(&self, hub: &HubMotion, h: f64, gyro: f64) -> Reference {
        let near = |a: f64, b: f64| (a - b).abs() <= STEP_ROUNDOFF * b.abs();
        let (h, gyro) = match self.memo.reference {
            Some(r) => (
                if near(h, r.h) { r.h } else { h },
                if near(gyro, r.gyro) { r.gyro } else { gyro },
            ),
            None => (h, gyro),
        };
        Reference { hub: *hub, h, gyro }
    }

    /// S at the reference `r`: μ m + γh c + βh² k + g G, with G the gyroscopic part of c.
    fn effective_coefficients(&self, sys: &System, r: &Reference) -> Coefficients {
        let mut c = sys.coefficients(&r.hub, self.scheme.effective_op(r.h));
        if r.gyro != 0.0 {
            for (c, g) in c.iter_mut().zip(sys.gyroscopic_coefficients(&r.hub)) {
                *c += r.gyro * g;
            }
        }
        c
    }

    /// The gyroscopic force's correction for a step of length `h` from `st` to `hub_next`:
    /// the balance takes it on v_g = w₁ (d₊ − d)/h + w₀ (d − d₋)/h₋ instead of generalized-α's
    /// v_f = (1 − α_f) v₊ + α_f v (module docs). With d₊ = d* + βh²Δ and v₊ = v* + γhΔ,
    /// (v_g − v_f)/(1 − α_f) = e* + g Δ; e* goes to `gyro_excess`, and g and G₊'s coefficients
    /// are returned. `None` for the trapezoidal rule (v_g = v_f) and without spin (G₊ = 0).
    fn gyroscopic_excess(
        &mut self,
        sys: &System,
        st: &State,
        h: f64,
        hub_next: &HubMotion,
    ) -> Option<Gyroscopic> {
        if self.scheme.is_trapezoidal() || hub_next.omega == [0.0; 3] {
            return None;
        }
        let mut excess = std::mem::take(&mut self.gyro_excess);
        self.excess_into(st, h, &mut excess);
        self.gyro_excess = excess;
        Some(Gyroscopic {
            coefficients: sys.gyroscopic_coefficients(hub_next),
            weight: self.gyroscopic_weight(h, st.h_prev),
        })
    }

    /// e* = (v_g − v_f)/(1 − α_f) with the predictors d*, v* of a step of length `h` from
    /// `st`, into `out`.
    fn excess_into(&self, st: &State, h: f64, out: &mut [f64]) {
        let alpha_f = self.scheme.alpha_f;
        let (w1, w0) = self.scheme.gyroscopic(h, st.h_prev);
        // Before the first step the velocity estimate is the state's own q̇.
        let start = st.h_prev == 0.0;
        for i in 0..st.d.len() {
            let v_pred = st.v[i] + h * st.a_alpha[i];
            let d_pred = st.d[i] + h * st.v[i] + 0.5 * h * h * st.a_alpha[i];
            let previous = if start {
                st.v[i]
            } else {
                (st.d[i] - st.d_prev[i]) / st.h_prev
            };
            let v_g = w1 * (d_pred - st.d[i]) / h + w0 * previous;
            let v_f = (1.0 - alpha_f) * v_pred + alpha_f * st.v[i];
            out[i] = (v_g - v_f) / (1.0 - alpha_f);
        }
    }

    /// x = S(hub, h)⁻¹ rhs, by refinement on the reference factors or a refactorization.
    ///
    /// With x₀ = S_ref⁻¹ b the refinement corrections obey δ_{k+1} = -S_ref⁻¹ ΔS δ_k,
    /// ΔS = S - S_ref, so each sweep is one product with ΔS (only the terms whose coefficients
    /// changed) and one pair of triangular solves. x is the step's change of acceleration, so
    /// the tolerance relative to |x| is a tolerance relative to the local truncation error
    /// (see [`SOLVE_TOL`]); `floor_scale` (|q̈|) sets the round-off floor.
    #[allow(clippy::too_many_arguments)]
    fn solve_effective(
        &mut self,
        sys: &System,
        hub: &HubMotion,
        held: bool,
        h: f64,
        gyro: f64,
        x: &mut [f64],
        floor_scale: f64,
    ) -> Result<()> {
        let current = self.target(hub, h, gyro);
        let usable = self
            .memo
            .reference
            .is_some_and(|r| (current.h - r.h).abs() <= STEP_REFINED * r.h);
        if !usable || self.refactor_is_cheaper(held) {
            self.factor_at(sys, current)?;
        }
        x.copy_from_slice(&self.rhs);
        self.effective.solve_in_place(sys, x);
        let reference = self.memo.reference.expect("factored above");
        let sweeps = self.refine_to(sys, &reference, &current, x, floor_scale, 0.0);
        let m = &mut self.memo;
        match sweeps {
            Some(k) => {
                // Saturating: a constant-spin run may take more than 2³² steps on one factor.
                m.steps = m.steps.saturating_add(1);
                m.sweeps = m.sweeps.saturating_add(k);
                m.last_sweeps = k;
                m.held_sweeps = if held {
                    m.held_sweeps.saturating_add(k)
                } else {
                    0
                };
                Ok(())
            }
            None => {
                // Too far from the reference: refactor here and solve directly.
                self.factor_at(sys, current)?;
                x.copy_from_slice(&self.rhs);
                self.effective.solve_in_place(sys, x);
                self.memo.steps = 1;
                if x.iter().all(|v| v.is_finite()) {
                    Ok(())
                } else {
                    Err(Error::Singular(
                        "effective matrix solve produced non-finite values".into(),
                    ))
                }
            }
        }
    }

    /// Refines x = S_ref⁻¹ b towards S⁻¹ b to the error SOLVE_TOL |x|, or `absolute` where
    /// that is larger (a correction of a solution refined to SOLVE_TOL of its own size: 0 for
    /// a whole step); the number of sweeps, or `None` when the sweeps do not contract fast
    /// enough.
    fn refine_to(
        &mut self,
        sys: &System,
        reference: &Reference,
        current: &Reference,
        x: &mut [f64],
        floor_scale: f64,
        absolute: f64,
    ) -> Option<u32> {
        if reference == current {
            return Some(0);
        }
        let mut delta = self.effective_coefficients(sys, current);
        for (d, r) in delta
            .iter_mut()
            .zip(self.effective_coefficients(sys, reference))
        {
            *d = r - *d; // -(S - S_ref)
        }
        self.correction.copy_from_slice(x);
        let mut previous = norm_inf(x);
        let mut previous_theta: f64 = 0.0;
        for sweep in 1..=MAX_REFINEMENTS {
            self.product.fill(0.0);
            sys.mul_add_coefficients_into(&delta, &self.correction, &mut self.product);
            self.effective.solve_in_place(sys, &mut self.product);
            std::mem::swap(&mut self.product, &mut self.correction);
            self.stats.refinement_iterations += 1;
            let size = norm_inf(&self.correction);
            if !size.is_finite() {
                return None;
            }
            for (xi, ci) in x.iter_mut().zip(&self.correction) {
                *xi += ci;
            }
            // The error left is the sum of the corrections still to come. They contract in
            // alternation: ΔS couples the in-plane and bending DOFs (gyroscopic and dω terms),
            // so a sweep that carries an in-plane correction into bending contracts by about
            // 1e-1, one that carries it back, against the stiff membrane, by 1e-3. The next
            // contraction is therefore that of the sweep before last, and the error left is
            // below θ/(1-θ) of the last correction with θ the larger of the last two.
            let theta = size / previous;
            let bound = theta.max(previous_theta);
            let estimate = size * bound / (1.0 - bound);
            if bound < 1.0 && ESTIMATE_SAFETY * estimate <= (SOLVE_TOL * norm_inf(x)).max(absolute)
            {
                return Some(sweep);
            }
            let stalled = theta >= if sweep == 1 { 1.0 } else { MAX_CONTRACTION };
            if stalled {
                // Converged if at the round-off floor, else too far from the reference.
                return (size <= FLOOR_TOL * floor_scale.max(norm_inf(x))).then_some(sweep);
            }
            previous = size;
            previous_theta = theta;
        }
        None
    }
}

/// Quadratic energy of the rotating frame at constant hub motion (the Jacobi integral),
/// ½ q̇ᵀ m q̇ + ½ qᵀ k q - fᵀ q. With c skew-symmetric (gyroscopic, no damping) and k
/// symmetric it is conserved by the exact flow and, to round-off, by the trapezoidal rule
/// (ρ∞ = 1); ρ∞ < 1 dissipates it.
pub fn jacobi_energy(sys: &System, st: &State) -> f64 {
    let n = st.d.len();
    let (mut kd, mut f) = (vec![0.0; n], vec![0.0; n]);
    sys.mul_add_into(&st.hub, Combination::STIFFNESS, &st.d, &mut kd);
    sys.load_into(&st.hub, &mut f);
    kinetic_energy(sys, st) + 0.5 * dot(&st.d, &kd) - dot(&f, &st.d)
}

/// Kinetic energy of the motion relative to the hub frame, ½ q̇ᵀ m q̇.
pub fn kinetic_energy(sys: &System, st: &State) -> f64 {
    let mut mv = vec![0.0; st.v.len()];
    sys.mul_add_into(&st.hub, Combination::MASS, &st.v, &mut mv);
    0.5 * dot(&st.v, &mv)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plate::params::Params;

    fn default_scheme() -> Scheme {
        Scheme::new(crate::variables::SPECTRAL_RADIUS_DEFAULT)
    }

    pub(super) fn system() -> System {
        let p = Params {
            n_elements_length: 4,
            n_elements_width: 2,
            ..Default::default()
        };
        System::new(crate::plate::fem::assemble(&p), true, (0.3, 1e-4))
    }

    /// [`system`] with modal damping (8 modes exact, per-mode ratios on two of them).
    pub(super) fn damped_system() -> System {
        let p = Params {
            n_elements_length: 4,
            n_elements_width: 2,
            ..Default::default()
        };
        let disc = crate::plate::fem::assemble(&p);
        let ratios = crate::plate::modal_damping::Ratios {
            all: 0.02,
            lowest: [0.05, 0.0, 0.01],
        };
        let modal =
            crate::plate::modal_damping::ModalDamping::lowest_modes(&disc, ratios, 8).unwrap();
        System::new(disc, true, (0.3, 1e-4)).with_modal_damping(modal)
    }

    /// A deformed, moving state whose acceleration is consistent at `hub`.
    pub(super) fn moving_state(
        sys: &System,
        solver: &mut GeneralizedAlpha,
        hub: HubMotion,
    ) -> State {
        let n = sys.n();
        let mut st = State::at_rest(n, 0.0, hub);
        for i in 0..n {
            st.d[i] = 1e-3 * ((i * 7) % 11) as f64 - 5e-3;
            st.v[i] = 1e-2 * ((i * 5) % 13) as f64 - 6e-2;
        }
        solver.consistent_acceleration(sys, &mut st).unwrap();
        st
    }

    #[test]
    fn the_acceleration_tangent_is_the_derivative_of_the_jump() {
        // The consistent acceleration is quadratic in the hub motion at a given (q, q̇), so a
        // central difference of input jumps is exact up to round-off, whatever the step: a
        // large one keeps the cancellation against the large in-plane part of q̈ small.
        let sys = system();
        let mut solver = GeneralizedAlpha::new(&sys, default_scheme()).unwrap();
        let hub = HubMotion {
            omega: [0.2, 3.0, -0.4],
            domega: [0.1, 2.0, 0.3],
            accel: [0.5, -0.1, 0.2],
        };
        let direction = HubMotion {
            omega: [-0.3, 0.5, 0.6],
            domega: [0.4, -1.0, 0.2],
            accel: [0.7, 0.3, -0.4],
        };
        let st = moving_state(&sys, &mut solver, hub);
        let mut tangent = vec![0.0; sys.n()];
        solver.acceleration_tangent_into(&sys, &st, &direction, &mut tangent);
        let e = 0.5;
        let jumped = |solver: &mut GeneralizedAlpha, s: f64| {
            let mut moved = st.clone();
            solver
                .change_hub(&sys, &mut moved, &hub.advanced(&direction, s))
                .unwrap();
            moved.a
        };
        let (plus, minus) = (jumped(&mut solver, e), jumped(&mut solver, -e));
        let fd: Vec<f64> = plus
            .iter()
            .zip(&minus)
            .map(|(p, m)| (p - m) / (2.0 * e))
            .collect();
        let worst = tangent
            .iter()
            .zip(&fd)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        assert!(
            worst <= 1e-8 * norm_inf(&fd),
            "{worst:e} of {:e}",
            norm_inf(&fd)
        );
    }

    #[test]
    fn input_jump_through_the_hub_terms_equals_a_full_recomputation() {
        let sys = system();
        let mut solver = GeneralizedAlpha::new(&sys, default_scheme()).unwrap();
        let before = HubMotion {
            omega: [0.2, 3.0, -0.4],
            domega: [0.1, 2.0, 0.3],
            accel: [0.5, -0.1, 0.2],
        };
        let after = HubMotion {
            omega: [-0.3, 3.5, 0.6],
            domega: [0.4, -1.0, 0.2],
            accel: [0.0, 0.3, -0.4],
        };
        let mut jumped = moving_state(&sys, &mut solver, before);
        solver.change_hub(&sys, &mut jumped, &after).unwrap();
        let mut full = jumped.clone();
        solver.consistent_acceleration(&sys, &mut full).unwrap();
        let scale = norm_inf(&full.a);
        let worst = jumped
            .a
            .iter()
            .zip(&full.a)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        assert!(worst <= 1e-10 * scale, "{worst:e} of {scale:e}");
    }

    /// Takes a step of `solver` and the same step by a new solver, which factors at `next`
    /// (a direct solve); returns their difference in the solved unknown, the generalized-α
    /// acceleration a₊, relative to the step's change Δ = a₊ - a.
    fn step_against_direct(
        sys: &System,
        solver: &mut GeneralizedAlpha,
        st: &mut State,
        h: f64,
        next: &HubMotion,
    ) -> f64 {
        let mut direct = st.clone();
        GeneralizedAlpha::new(sys, solver.scheme())
            .unwrap()
            .step(sys, &mut direct, h, next)
            .unwrap();
        let a0 = st.a_alpha.clone();
        solver.step(sys, st, h, next).unwrap();
        let change: Vec<f64> = direct.a_alpha.iter().zip(&a0).map(|(a, b)| a - b).collect();
        let error: Vec<f64> = (st.a_alpha.iter().zip(&direct.a_alpha))
            .map(|(a, b)| a - b)
            .collect();
        norm_inf(&error) / norm_inf(&change)
    }

    #[test]
    fn refined_step_equals_a_direct_solve_within_the_tolerance() {
        // A step on factors of another hub motion against the same step on factors made at
        // its own hub motion (a direct solve): the accelerations differ by no more than the
        // solve tolerance allows, SOLVE_TOL |Δ|; without refinement they differ by θ |Δ|.
        let sys = system();
        let mut solver = GeneralizedAlpha::new(&sys, default_scheme()).unwrap();
        let hub = HubMotion::paper_spin_up(2.5, 5.0, 20.0);
        let h = 0.01;
        let mut st = moving_state(&sys, &mut solver, hub);
        solver.step(&sys, &mut st, h, &hub).unwrap(); // factors at `hub`
        let next = HubMotion::paper_spin_up(2.5 + 20.0 * h, 5.0, 20.0);
        let error = step_against_direct(&sys, &mut solver, &mut st, h, &next);
        assert!(solver.stats.refinement_iterations > 0, "the step refined");
        println!("refined against direct: {error:.2e} of Δ");
        assert!(error <= SOLVE_TOL, "{error:e}");
    }

    #[test]
    fn refined_steps_with_modal_damping_equal_a_direct_solve_within_the_tolerance() {
        // The low-rank damping is solved by Woodbury on the reference factors and refined with
        // the hub terms; against a fresh solver's direct solve, at 10 ms and 1 ms, over a ramp
        // of the spin-up (each step on factors of an earlier hub motion).
        let sys = damped_system();
        for h in [0.01, 0.001] {
            let mut solver = GeneralizedAlpha::new(&sys, default_scheme()).unwrap();
            let hub = |k: usize| HubMotion::paper_spin_up(2.5 + 8.0 * h * k as f64, 5.0, 20.0);
            let mut st = moving_state(&sys, &mut solver, hub(0));
            solver.step(&sys, &mut st, h, &hub(0)).unwrap();
            let mut worst: f64 = 0.0;
            for k in 1..=10 {
                worst = worst.max(step_against_direct(&sys, &mut solver, &mut st, h, &hub(k)));
            }
            println!(
                "h = {h}: damped refined against direct {worst:.2e} of Δ ({} sweeps)",
                solver.stats.refinement_iterations
            );
            assert!(solver.stats.refinement_iterations > 0, "the steps refined");
            assert!(worst <= SOLVE_TOL, "{worst:e}");
        }
    }

    #[test]
    fn a_held_hub_motion_gets_its_own_factors_once_its_sweeps_cost_a_refactorization() {
        // A ramp leaves factors of an earlier hub motion. Held at the ramp's end, every step
        // would refine as much as the one before for as long as the hold lasts; the solver
        // refactors once the sweeps at the held motion reach the cost of a refactorization,
        // and from then on the steps are exact.
        let sys = system();
        let mut solver = GeneralizedAlpha::new(&sys, default_scheme()).unwrap();
        let ramp = |k: usize| HubMotion::paper_spin_up(2.0 + 0.01 * k as f64, 5.0, 20.0);
        let mut st = moving_state(&sys, &mut solver, ramp(0));
        for k in 1..=40 {
            solver.step(&sys, &mut st, 0.01, &ramp(k)).unwrap();
        }
        let counts =
            |s: &GeneralizedAlpha| (s.stats.refinement_iterations, s.stats.refactorizations);
        let (sweeps_0, refactors_0) = counts(&solver);
        solver.step(&sys, &mut st, 0.01, &ramp(40)).unwrap();
        let per_step = counts(&solver).0 - sweeps_0;
        assert!(per_step > 0, "the first held step refines");
        assert_eq!(u64::from(solver.memo().held_sweeps), per_step);
        // An input jump (the hub starts accelerating along a3) starts a new hold.
        let held = HubMotion {
            accel: [0.0, 0.0, 0.1],
            ..ramp(40)
        };
        solver.change_hub(&sys, &mut st, &held).unwrap();
        assert_eq!(solver.memo().held_sweeps, 0, "counted from the jump");
        for _ in 0..100 {
            solver.step(&sys, &mut st, 0.01, &held).unwrap();
        }
        let (sweeps_1, refactors_1) = counts(&solver);
        for _ in 0..100 {
            solver.step(&sys, &mut st, 0.01, &held).unwrap();
        }
        let (sweeps_2, refactors_2) = counts(&solver);
        println!(
            "held: {} sweeps per step before, {} in all, {} refactorizations",
            per_step,
            sweeps_1 - sweeps_0,
            refactors_1 - refactors_0
        );
        assert_eq!(refactors_1 - refactors_0, 1, "refactored once for the hold");
        let cost = u64::from(REFACTOR_COST_IN_SWEEPS);
        assert!(
            sweeps_1 - sweeps_0 <= cost + 2 * per_step,
            "rent at most the cost"
        );
        assert_eq!(
            (sweeps_2, refactors_2),
            (sweeps_1, refactors_1),
            "exact afterwards"
        );
    }

    #[test]
    fn refinement_keeps_the_tolerance_through_the_paper_spin_up() {
        // The paper's Ω = 20 spin-up on the default mesh, undamped, driven at 1/30 s as a
        // master with input derivatives drives it (an input jump at each communication point).
        // Its refinement contracts in alternation (about 1e-1 on a sweep that carries an
        // in-plane correction into bending, 1e-3 on one that carries it back), so the error
        // after a sweep is not its own contraction times its correction. Each step against a
        // direct solve from the same state: within SOLVE_TOL |Δ| at every step.
        let sys = System::new(
            crate::plate::fem::assemble(&Params::default()),
            true,
            (0.0, 0.0),
        );
        let mut solver = GeneralizedAlpha::new(&sys, default_scheme()).unwrap();
        let (h, spin_up) = (1.0 / 30.0, |t| HubMotion::paper_spin_up(t, 5.0, 20.0));
        let mut st = State::at_rest(sys.n(), 0.0, spin_up(0.0));
        let mut worst: f64 = 0.0;
        for k in 0..105 {
            let t = k as f64 * h;
            solver.change_hub(&sys, &mut st, &spin_up(t)).unwrap();
            let next = st
                .hub
                .advanced(&HubMotion::paper_spin_up_rates(t, 5.0, 20.0), h);
            worst = worst.max(step_against_direct(&sys, &mut solver, &mut st, h, &next));
        }
        println!(
            "worst refined step against direct: {worst:.2e} of Δ ({} sweeps in {} steps)",
            solver.stats.refinement_iterations, solver.stats.steps
        );
        assert!(
            solver.stats.refinement_iterations > 100,
            "the steps refined"
        );
        assert!(worst <= SOLVE_TOL, "{worst:e}");
    }
}
