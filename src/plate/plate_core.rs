//! The plate core that FlexPlate's [`Plate`](super::Plate) and each of FlexSpacecraft's wings
//! are built on: the plate's pose on the hub, its equation of motion (assembled once), the
//! generalized-α integrator with its state and the backup of a step's start, and what both
//! models ask of them: the internal steps of a communication step, the blow-up and validity
//! check, the validation of a saved state before it is restored, and the steady deflection
//! under a constant hub motion.
//!
//! Hub motions handed to the core are in the plate frame ([`Mount::to_plate`] of the hub's).

use super::integrator::{FactorMemo, GeneralizedAlpha, Scheme, State, StepEnd};
use super::modal_damping::{EXACT_MODES, ModalDamping, Ratios};
use super::params::{Discretization, Params};
use super::system::{Combination, System};
use super::{HubMotion, Mount, assumed_modes, fe_modes, fem};
use crate::error::{Error, Result};
use crate::linalg::{SparseLu, dot};

/// Deflection, relative to the length, past which first-order coupling is no longer accurate.
pub const VALIDITY_DEFLECTION: f64 = 0.05;
/// Deflection, relative to the length, past which the solution is treated as blown up.
pub const DIVERGED_DEFLECTION: f64 = 1.0;

pub struct PlateCore {
    mount: Mount,
    sys: System,
    solver: GeneralizedAlpha,
    state: State,
    /// The state at the start of the current communication step, restored when it fails.
    backup: State,
    length: f64,
}

/// The plate's discretization (`params.discretization`) and its equation of motion, assembled
/// once; `params` validated by the caller.
fn build_system(params: &Params) -> Result<System> {
    let disc = match params.discretization {
        Discretization::FiniteElements => fem::assemble(params),
        Discretization::AssumedModes => assumed_modes::assemble(params),
        Discretization::FeModes => {
            fe_modes::project(&fem::assemble(params), params.n_modes as usize)?.0
        }
    };
    let ratios = Ratios::of(params);
    let modal = match params.discretization {
        Discretization::FiniteElements => ModalDamping::lowest_modes(&disc, ratios, EXACT_MODES)?,
        Discretization::AssumedModes | Discretization::FeModes => {
            ModalDamping::every_mode(&disc, ratios)?
        }
    };
    Ok(System::new(
        disc,
        params.dynamic_stiffening,
        (params.rayleigh_alpha, params.rayleigh_beta),
    )
    .with_modal_damping(modal))
}

impl PlateCore {
    /// Assembles the plate of `params` (validated by the caller) once, at rest at t = 0.
    pub fn new(params: &Params, scheme: Scheme) -> Result<Self> {
        let sys = build_system(params)?;
        let solver = GeneralizedAlpha::new(&sys, scheme)?;
        let state = State::at_rest(sys.n(), 0.0, HubMotion::default());
        Ok(PlateCore {
            mount: Mount::of_params(params),
            backup: state.clone(),
            state,
            sys,
            solver,
            length: params.length,
        })
    }

    pub fn mount(&self) -> &Mount {
        &self.mount
    }

    pub fn system(&self) -> &System {
        &self.sys
    }

    /// The integrator's state (its hub motion in the plate frame).
    pub fn state(&self) -> &State {
        &self.state
    }

    pub fn solver_stats(&self) -> super::integrator::Stats {
        self.solver.stats
    }

    /// The factorization the next steps reuse, for a saved state.
    pub fn memo(&self) -> FactorMemo {
        self.solver.memo()
    }

    /// Undeformed (or, `steady`, in the steady deflection under `hub_b`) at time `t0`, with
    /// the acceleration consistent with `hub_b` and no factors kept: the run that follows is
    /// that of a new plate, bit for bit.
    pub fn start_at(&mut self, t0: f64, hub_b: HubMotion, steady: bool) -> Result<()> {
        let mut state = State::at_rest(self.sys.n(), t0, hub_b);
        if steady {
            self.steady_deflection_into(&hub_b, &mut state.d)?;
        }
        self.solver.consistent_acceleration(&self.sys, &mut state)?;
        self.solver.forget_factors();
        self.state = state;
        Ok(())
    }

    /// One internal step of length `dt` to the hub motion `hub_b` at its end.
    pub fn step(&mut self, dt: f64, hub_b: &HubMotion) -> Result<()> {
        self.solver.step(&self.sys, &mut self.state, dt, hub_b)
    }

    /// The hub motion now `hub_b`: the acceleration jumps to be consistent with it.
    pub fn change_hub(&mut self, hub_b: &HubMotion) -> Result<()> {
        self.solver.change_hub(&self.sys, &mut self.state, hub_b)
    }

    /// dq̈/d(hub motion) along `direction_b` at the current state, into `out`.
    pub fn acceleration_tangent_into(&mut self, direction_b: &HubMotion, out: &mut [f64]) {
        self.solver
            .acceleration_tangent_into(&self.sys, &self.state, direction_b, out);
    }

    /// `trial` becomes the end of a step of length `dt` from the state to `hub_b`, with what
    /// [`PlateCore::retarget_trial`] needs kept in `end`.
    pub fn step_trial(
        &mut self,
        trial: &mut State,
        end: &mut StepEnd,
        dt: f64,
        hub_b: &HubMotion,
    ) -> Result<()> {
        trial.clone_from(&self.state);
        self.solver.step(&self.sys, trial, dt, hub_b)?;
        self.solver.keep_end(end);
        Ok(())
    }

    /// Moves the step's end `trial` (made by [`PlateCore::step_trial`]) to the hub motion
    /// `hub_b` at that end.
    pub fn retarget_trial(
        &mut self,
        trial: &mut State,
        end: &mut StepEnd,
        hub_b: &HubMotion,
    ) -> Result<()> {
        self.solver
            .retarget(&self.sys, &self.state, trial, end, hub_b)
    }

    /// `trial` becomes the state with its acceleration jumped to `hub_b`.
    pub fn jump_trial(&mut self, trial: &mut State, hub_b: &HubMotion) -> Result<()> {
        trial.clone_from(&self.state);
        self.solver.change_hub(&self.sys, trial, hub_b)
    }

    /// `trial` becomes the state (the old state is left in `trial`).
    pub fn accept_trial(&mut self, trial: &mut State) {
        std::mem::swap(&mut self.state, trial);
    }

    /// The communication time after a whole step, set exactly (no round-off accumulated
    /// over its internal steps).
    pub fn set_time(&mut self, t: f64) {
        self.state.t = t;
    }

    /// Keeps the state as the start of a communication step.
    pub fn save(&mut self) {
        self.backup.clone_from(&self.state);
    }

    /// Back to the state [`PlateCore::save`] kept.
    pub fn undo(&mut self) {
        self.state.clone_from(&self.backup);
    }

    /// u3 at the tip's midpoint and its two corners in the state `st`.
    pub fn tip_deflections(&self, st: &State) -> [f64; 3] {
        self.sys.disc.tip_rows.each_ref().map(|r| dot(r, &st.d))
    }

    /// u3 at the tip's midpoint now.
    pub fn tip_u3(&self) -> f64 {
        self.tip_u3_of(&self.state.d)
    }

    /// u3 at the tip's midpoint for the generalized coordinates `q`.
    pub fn tip_u3_of(&self, q: &[f64]) -> f64 {
        dot(&self.sys.disc.tip_rows[0], q)
    }

    /// The largest |u3| of the three tip points now, or `None` when the state holds a
    /// non-finite value.
    pub fn largest_tip(&self) -> Option<f64> {
        let st = &self.state;
        // x · 0 is 0 for a finite x and NaN otherwise: one sum without a branch per entry.
        let zeros = |x: &[f64]| x.iter().map(|v| v * 0.0).sum::<f64>();
        let finite = (zeros(&st.d) + zeros(&st.v) + zeros(&st.a) + zeros(&st.a_alpha)) == 0.0;
        let tips = self.tip_deflections(st);
        finite.then(|| tips.iter().fold(0.0f64, |m, v| m.max(v.abs())))
    }

    /// The plate length [m], the scale of the deflection checks.
    pub fn length(&self) -> f64 {
        self.length
    }

    /// Whether `st` and `memo`, a saved state, fit this plate and hold only usable values; the
    /// error says what is wrong.
    pub fn check_saved(&self, st: &State, memo: &FactorMemo) -> Result<()> {
        let n = self.sys.n();
        if [&st.d, &st.v, &st.a, &st.a_alpha, &st.d_prev]
            .iter()
            .any(|x| x.len() != n)
        {
            return Err(Error::BadState(format!(
                "a plate state has {} generalized coordinates, the plate {n}",
                st.d.len()
            )));
        }
        let finite =
            st.d.iter()
                .chain(&st.v)
                .chain(&st.a)
                .chain(&st.a_alpha)
                .chain(&st.d_prev)
                .all(|v| v.is_finite())
                && st.t.is_finite()
                && st.h_prev.is_finite()
                && st.h_prev >= 0.0
                && st.hub.validate().is_ok();
        if !finite {
            return Err(Error::BadState(
                "a plate state holds non-finite values".into(),
            ));
        }
        if let Some(r) = memo.reference
            && (r.hub.validate().is_err() || !(r.h > 0.0 && r.h.is_finite()))
        {
            return Err(Error::BadState(
                "a plate state holds an unusable factorization reference".into(),
            ));
        }
        Ok(())
    }

    /// Continues from the saved `st` and `memo`, which [`PlateCore::check_saved`] accepted:
    /// the callers check every part of a saved state before they restore any, so that a
    /// refused state changes nothing.
    pub fn restore(&mut self, st: &State, memo: &FactorMemo) -> Result<()> {
        debug_assert!(self.check_saved(st, memo).is_ok());
        self.solver.restore_memo(&self.sys, memo)?;
        self.state.clone_from(st);
        Ok(())
    }

    /// The steady deflection under the constant hub motion `hub_b`: k q = f, into `q`.
    pub fn steady_deflection_into(&self, hub_b: &HubMotion, q: &mut [f64]) -> Result<()> {
        let sys = &self.sys;
        sys.load_into(hub_b, q);
        if q.iter().all(|v| *v == 0.0) {
            return Ok(());
        }
        let mut values = vec![0.0; sys.pattern().nnz()];
        sys.assemble_into(hub_b, Combination::STIFFNESS, &mut values);
        let mut lu = SparseLu::new(sys.pattern())?;
        lu.refactor(&values)?;
        lu.solve_in_place(q);
        if q.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(Error::Singular(format!(
                "no steady deflection at the spin {:?} rad/s (plate frame): the plate buckles \
                 or diverges there",
                hub_b.omega
            )))
        }
    }
}

/// A communication step `h` > 0 split into equal internal steps no longer than `max`: their
/// number and length.
pub fn internal_steps(h: f64, max: f64) -> Result<(u64, f64)> {
    if !(h > 0.0 && h.is_finite()) {
        return Err(Error::InvalidStep(format!(
            "communication step {h} must be positive and finite"
        )));
    }
    let substeps = (h / max * (1.0 - 1e-12)).ceil().max(1.0);
    if substeps > 1e9 {
        return Err(Error::InvalidStep(format!(
            "communication step {h} needs {substeps} internal steps"
        )));
    }
    Ok((substeps as u64, h / substeps))
}

/// Runs `step(dt, tau)` for each internal step of the communication step `h` (at most `max`
/// long), `tau` the offset of its end from the step's start (exactly `h` for the last, so no
/// round-off accumulates); stops at the first error.
pub fn for_each_internal_step(
    h: f64,
    max: f64,
    mut step: impl FnMut(f64, f64) -> Result<()>,
) -> Result<()> {
    let (substeps, dt) = internal_steps(h, max)?;
    for k in 1..=substeps {
        let tau = if k == substeps { h } else { dt * k as f64 };
        step(dt, tau)?;
    }
    Ok(())
}

/// The blow-up and validity check after an internal step, for a largest tip deflection
/// `largest_tip` (`None`: non-finite values, in `what`) of plates `length` long at time `t`:
/// an error past [`DIVERGED_DEFLECTION`], a warning (once: `warned`) past
/// [`VALIDITY_DEFLECTION`].
pub fn check_deflection(
    largest_tip: Option<f64>,
    length: f64,
    t: f64,
    what: &str,
    warned: &mut bool,
    warnings: &mut Vec<String>,
) -> Result<()> {
    let Some(max_tip) = largest_tip else {
        let reason = format!("non-finite {what}");
        return Err(Error::Diverged { time: t, reason });
    };
    if max_tip > DIVERGED_DEFLECTION * length {
        let reason = format!("tip deflection {max_tip:.3e} m exceeds the plate length {length} m");
        return Err(Error::Diverged { time: t, reason });
    }
    if !*warned && max_tip > VALIDITY_DEFLECTION * length {
        *warned = true;
        warnings.push(format!(
            "t = {t:.6} s: tip deflection {max_tip:.4} m is {:.1} % of the length; the \
             first-order coupling model is accurate only for deflections of a few percent",
            100.0 * max_tip / length
        ));
    }
    Ok(())
}
