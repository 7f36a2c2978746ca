//! FlexSpacecraft: a free rigid hub carrying `n_plates` FlexPlate plates, driven by external
//! torques and forces, hub and plates integrated together (SPEC §6, docs/SPACECRAFT.md).
//!
//! Unknowns: the hub's velocity v of O and angular velocity ω (a components), each plate's q.
//! One kinetic energy, kept to second order in the deformation, gives both: the plates'
//! equations are FlexPlate's with (ω, dω, a0) now unknowns (a0 = v̇ + ω × v), and the hub's are
//! the momentum balances of the whole body in quasi-velocities,
//!
//!   m_hub a0 = F_ext + Σ_k F_k,   J_hub dω + ω × (J_hub ω) = τ_ext + Σ_k M_k,
//!
//! with F_k, M_k the second-order loads of plate k on the hub ([`kinetics`]). So the system's
//! momenta and, without damping, its energy are invariants of the model.
//!
//! Time stepping: each internal step is one implicit step of the whole system. The plates take
//! their generalized-α step (FlexPlate's [`GeneralizedAlpha`], its factor reuse and the
//! gyroscopic velocity on displacement differences) towards the hub motion at the step's end;
//! the hub's velocities take the same generalized-α step (Newmark updates of its own
//! acceleration variable, balance (1 − α_m) ã₊ + α_m ã = (1 − α_f) ξ̇₊ + α_f ξ̇ with
//! ξ = (v, ω)), and the hub's accelerations at the step's end ξ̇₊ are found by Newton's method
//! such that the hub equations hold there with the plates' consistent accelerations.
//!
//! What makes the iteration cheap:
//! - Only its first evaluation takes the plates' step; the others move that step's end to the
//!   new hub motion ([`GeneralizedAlpha::retarget`]: one pass over the hub terms and a solve
//!   on the kept factors, refined to the step's own tolerance).
//! - The predictor is the last step's change of the accelerations (an input jump at the
//!   step's start is not extrapolated), and an iterate is kept once the correction it asks
//!   for is below [`NEWTON_TOL`] of the step's change, so no evaluation only confirms.
//! - The Jacobian (6 × 6) is made by differences, kept and Broyden-updated while it converges
//!   fast; an input jump (the accelerations of hub and plates jump together, the same balance
//!   at the instant) has its own, since there the plates respond through m⁻¹, not S⁻¹. A
//!   jump's first residual is the one left less the loads' change: no evaluation.
//! - The kinetics' quadratic forms come from left factors (M_ijᵀq, Kd q, Kd q̇) and dot
//!   products; over a jump, which changes q̈ only, the factors are kept.
//!
//! The attitude and position follow by kinematics ([`attitude`]).

pub mod attitude;
pub mod kinetics;
pub mod linear;
mod outputs;
pub mod params;

use crate::discrete::dot;
use crate::error::{Error, Result};
use crate::hub::{HubMotion, cross};
use crate::model::{DIVERGED_DEFLECTION, VALIDITY_DEFLECTION, build_system, internal_steps};
use crate::mount::Mount;
use crate::solver::linear::SparseLu;
use crate::solver::{FactorMemo, GeneralizedAlpha, Scheme, State, StepEnd};
use crate::system::{Combination, System};
use attitude::{Pose, RateSample};
use kinetics::{Factors, FrameMotion, Kinetics, PlateInertia, mat_vec};
use nalgebra::{Matrix6, Vector6};
pub use params::SpacecraftParams;
use serde::{Deserialize, Serialize};

/// External loads on the hub: torque about O and force at O, a components.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ExternalLoads {
    pub torque: [f64; 3],
    pub force: [f64; 3],
}

impl ExternalLoads {
    fn advanced(&self, rate: &ExternalLoads, dt: f64) -> ExternalLoads {
        ExternalLoads {
            torque: std::array::from_fn(|i| self.torque[i] + rate.torque[i] * dt),
            force: std::array::from_fn(|i| self.force[i] + rate.force[i] * dt),
        }
    }

    pub fn validate(&self) -> Result<()> {
        const NAMES: [&str; 6] = [
            "torque_1", "torque_2", "torque_3", "force_1", "force_2", "force_3",
        ];
        for (name, v) in NAMES.iter().zip(self.torque.iter().chain(&self.force)) {
            if !v.is_finite() {
                return Err(Error::InvalidInput { name, value: *v });
            }
        }
        Ok(())
    }
}

/// The hub's state: velocities, their consistent accelerations (a-frame derivatives v̇, dω),
/// the generalized-α acceleration variable of (v, ω), and the pose.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct HubState {
    pub t: f64,
    pub velocity: [f64; 3],
    pub omega: [f64; 3],
    pub dvelocity: [f64; 3],
    pub domega: [f64; 3],
    pub alpha_variable: [f64; 6],
    pub pose: Pose,
}

impl HubState {
    fn accelerations(&self) -> Vector6<f64> {
        Vector6::from_iterator(self.dvelocity.iter().chain(&self.domega).copied())
    }

    /// The hub motion (FlexPlate's input, a components at O).
    fn motion(&self) -> HubMotion {
        let w_v = cross(&self.omega, &self.velocity);
        HubMotion {
            omega: self.omega,
            domega: self.domega,
            accel: std::array::from_fn(|i| self.dvelocity[i] + w_v[i]),
        }
    }

    fn rates(&self) -> RateSample {
        RateSample {
            omega: self.omega,
            domega: self.domega,
            velocity: self.velocity,
            dvelocity: self.dvelocity,
        }
    }
}

/// One plate on the hub: its pose, equation of motion, integrator and state.
struct Wing {
    mount: Mount,
    sys: System,
    solver: GeneralizedAlpha,
    inertia: PlateInertia,
    /// Scratch of the kinetics' forms.
    factors: Factors,
    /// Whether `factors` hold those of `state`'s (q, q̇) (those of a jump's trial).
    factors_of_state: bool,
    /// Whether `factors` hold those of `trial`'s (q, q̇): the state's once it is accepted.
    factors_of_trial: bool,
    state: State,
    /// The kinetics (energy left out) of `state`, when known: the last Newton evaluation's,
    /// which the outputs reuse.
    kinetics: Option<Kinetics>,
    /// The state a trial of the current step reached, and its kinetics once evaluated.
    trial: State,
    trial_kinetics: Option<Kinetics>,
    /// The step length whose end `trial` is, with what retargeting it needs (`None`: the
    /// trial is not a step's end from `state`).
    trial_step: Option<f64>,
    end: StepEnd,
    backup: State,
}

impl Wing {
    fn frame(&self, hub: &HubState, motion_b: &HubMotion) -> FrameMotion {
        FrameMotion {
            velocity: self.mount.velocity_to_plate(&hub.omega, &hub.velocity),
            omega: motion_b.omega,
            domega: motion_b.domega,
            accel: motion_b.accel,
        }
    }

    /// The kinetics of the current state, ½ q̇ᵀ m q̇ only `with_energy`: the last evaluation's
    /// when it is the state's (bit for bit what a fresh evaluation gives), else evaluated.
    fn kinetics_of(&self, with_energy: bool) -> Kinetics {
        let st = &self.state;
        let mut kinetics = self.kinetics.unwrap_or_else(|| {
            // A scratch of its own (outputs take &self; `factors` stays the iteration's).
            let mut factors = self.inertia.scratch(self.sys.n());
            self.inertia
                .kinetics(&self.sys, &mut factors, [&st.d, &st.v, &st.a], false)
        });
        if with_energy {
            kinetics.relative_energy = self.inertia.relative_energy(&st.v);
        }
        kinetics
    }

    /// Loads on the hub (a components, about O) of the trial state at hub state `hub`; `jump`:
    /// the trial has the state's q and q̇.
    fn trial_loads(&mut self, hub: &HubState, jump: bool) -> ([f64; 3], [f64; 3]) {
        let motion_b = self.trial.hub;
        let frame = self.frame(hub, &motion_b);
        let st = &self.trial;
        let reuse = jump && self.factors_of_state;
        let kinetics =
            self.inertia
                .kinetics(&self.sys, &mut self.factors, [&st.d, &st.v, &st.a], reuse);
        // A jump's trial has the state's (q, q̇): the factors are the state's too.
        self.factors_of_state = jump;
        self.factors_of_trial = true;
        self.trial_kinetics = Some(kinetics);
        let (f, m) = kinetics.loads(&frame);
        self.mount.wrench_to_hub(&f, &m)
    }

    /// The trial at the end of `trial` with the hub motion `motion_b` there: a step's end
    /// moved there when the trial already is one, else a fresh step or jump from the state.
    fn advance_trial(&mut self, trial: &Trial, motion_b: &HubMotion) -> Result<()> {
        self.trial_kinetics = None;
        self.factors_of_trial = false;
        match trial {
            Trial::Step { dt, .. } if self.trial_step == Some(*dt) => self.solver.retarget(
                &self.sys,
                &self.state,
                &mut self.trial,
                &mut self.end,
                motion_b,
            ),
            Trial::Step { dt, .. } => {
                self.trial.clone_from(&self.state);
                self.trial_step = None;
                self.solver
                    .step(&self.sys, &mut self.trial, *dt, motion_b)?;
                self.solver.keep_end(&mut self.end);
                self.trial_step = Some(*dt);
                Ok(())
            }
            Trial::Jump { .. } => {
                self.trial.clone_from(&self.state);
                self.trial_step = None;
                self.solver.change_hub(&self.sys, &mut self.trial, motion_b)
            }
        }
    }

    fn trial_copy(&self) -> TrialCopy {
        TrialCopy {
            trial: self.trial.clone(),
            kinetics: self.trial_kinetics,
            step: self.trial_step,
            end: self.end.clone(),
            factors_of_state: self.factors_of_state,
        }
    }

    /// Back to `copy`'s trial; the factors are the last evaluation's (or the state's).
    fn restore_trial(&mut self, copy: &TrialCopy) {
        self.trial.clone_from(&copy.trial);
        self.trial_kinetics = copy.kinetics;
        self.trial_step = copy.step;
        self.end.clone_from(&copy.end);
        self.factors_of_state = copy.factors_of_state;
        self.factors_of_trial = false;
    }

    /// The trial becomes the state, with its kinetics and factors.
    fn accept_trial(&mut self) {
        std::mem::swap(&mut self.state, &mut self.trial);
        self.trial_step = None;
        self.kinetics = self.trial_kinetics.take();
        self.factors_of_state = self.factors_of_trial;
        self.factors_of_trial = false;
    }

    /// The state changed otherwise (a restore, a start, a failed step undone): nothing known
    /// of it is kept.
    fn state_changed(&mut self) {
        self.trial_step = None;
        self.kinetics = None;
        self.trial_kinetics = None;
        self.factors_of_state = false;
        self.factors_of_trial = false;
    }
}

/// A wing's trial and what it rests on, kept over a Jacobian's evaluations.
struct TrialCopy {
    trial: State,
    kinetics: Option<Kinetics>,
    step: Option<f64>,
    end: StepEnd,
    factors_of_state: bool,
}

/// What a Newton evaluation advances: a step of length `dt` to the loads `loads` at its end,
/// or a jump of the accelerations at the current instant.
#[derive(Clone, Copy, Debug)]
enum Trial {
    Step { dt: f64, loads: ExternalLoads },
    Jump { loads: ExternalLoads },
}

impl Trial {
    /// Which Newton Jacobian this trial uses.
    fn kind(&self) -> usize {
        match self {
            Trial::Step { .. } => 0,
            Trial::Jump { .. } => 1,
        }
    }
}

/// Counters for benchmarks and notes.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Stats {
    pub steps: u64,
    pub newton_iterations: u64,
    pub jacobians: u64,
    /// Evaluations of the hub's residual, of steps and of jumps.
    pub residuals: [u64; 2],
}

/// Everything the spacecraft reports.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SpacecraftOutputs {
    pub omega: [f64; 3],
    pub domega: [f64; 3],
    pub accel: [f64; 3],
    pub quaternion: [f64; 4],
    pub position: [f64; 3],
    /// Velocity of O, e components.
    pub velocity: [f64; 3],
    pub tip_u3: [f64; 4],
    pub plates_force: [f64; 3],
    pub plates_moment: [f64; 3],
    /// About the inertial origin, e components.
    pub angular_momentum: [f64; 3],
    pub linear_momentum: [f64; 3],
    pub kinetic_energy: f64,
    pub strain_energy: f64,
    pub total_energy: f64,
}

/// Everything needed to continue a run exactly; it round-trips through serde.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SpacecraftSnapshot {
    pub params: SpacecraftParams,
    pub hub: HubState,
    /// Each plate's solver state (plate frame) and factorization memo.
    pub plates: Vec<(State, FactorMemo)>,
    pub loads: ExternalLoads,
    pub rates: ExternalLoads,
    /// The Newton Jacobians' inverses (steps, jumps; column-major), kept so that a restored
    /// run replays bit for bit.
    pub jacobian_inverse: [Option<Vec<f64>>; 2],
    /// The predictor's slope: the accelerations' change over the last internal step and
    /// its length.
    pub previous_change: Option<([f64; 6], f64)>,
    /// The hub residual left at the accepted state and the size of its terms.
    pub residual_left: Option<([f64; 6], f64)>,
    pub warned_deflection: bool,
}

/// Newton's tolerance on the hub accelerations, relative to their change over the step (or
/// the input jump): an error δ of the accelerations moves the velocities by γhδ, a small
/// fraction of the step's truncation error. 1e-6 (the plates' SOLVE_TOL) left an error floor
/// in the free system's energy at 5 ms (the drift's order 1.60 from 10 to 5 ms instead of
/// 2.3); 1e-7 keeps the second order down to 1 ms at 25 % more evaluations than 1e-6. Never
/// below `NEWTON_FLOOR` of the accelerations, or of those the residual's terms would drive
/// where the accelerations are zero (a held steady motion does not change them).
const NEWTON_TOL: f64 = 1e-7;
const NEWTON_FLOOR: f64 = 1e-12;
/// Broyden updates only from residual changes above this fraction of the residual's terms
/// (below it the plates' refinement tolerance, 1e-6 of a step's change, is what changed).
const BROYDEN_FLOOR: f64 = 1e-9;
/// A residual this small relative to the terms it sums is round-off.
const ROUND_OFF: f64 = 1e-14;
/// Iterations before the Jacobian is renewed, and in all.
const MAX_ITERATIONS: usize = 12;
/// A Newton iteration that shrinks the correction by less than this renews the Jacobian.
const SLOW_CONTRACTION: f64 = 0.2;

pub struct Spacecraft {
    params: SpacecraftParams,
    scheme: Scheme,
    hub: HubState,
    backup: HubState,
    wings: Vec<Wing>,
    loads: ExternalLoads,
    rates: ExternalLoads,
    /// The inverses of the Newton Jacobians ∂R/∂ξ̇₊ of a step and of a jump (they differ:
    /// the plates respond to the hub over a step through S⁻¹, at a jump through m⁻¹), kept
    /// between calls.
    jacobian_inverse: [Option<Matrix6<f64>>; 2],
    /// The accelerations' change over the last internal step (input jumps excluded) and its
    /// length: the predictor's slope (`None` before the first step).
    previous_change: Option<(Vector6<f64>, f64)>,
    /// The hub residual at the accepted state, within Newton's tolerance of zero, and the
    /// size of its terms: an input jump's residual before anything moves is this less the
    /// change of the loads, so it costs no evaluation (`None` after a start).
    residual_left: Option<(Vector6<f64>, f64)>,
    warned_deflection: bool,
    warnings: Vec<String>,
    pub stats: Stats,
}

impl Spacecraft {
    /// Validates, assembles every plate once and starts at t = 0 in the steady spin
    /// `omega_start` with the plates in their steady deflection under it.
    pub fn try_new(params: &SpacecraftParams) -> Result<Self> {
        params.validate()?;
        let scheme = Scheme::new(params.plate.spectral_radius);
        let mut wings = Vec::new();
        for k in 0..params.n_plates as usize {
            let plate = params.plate_k(k);
            let sys = build_system(&plate)?;
            let solver = GeneralizedAlpha::new(&sys, scheme)?;
            let inertia = PlateInertia::new(&sys);
            let factors = inertia.scratch(sys.n());
            let state = State::at_rest(sys.n(), 0.0, HubMotion::default());
            wings.push(Wing {
                mount: Mount::of_params(&plate),
                sys,
                solver,
                inertia,
                factors,
                factors_of_state: false,
                factors_of_trial: false,
                kinetics: None,
                trial: state.clone(),
                trial_kinetics: None,
                trial_step: None,
                end: StepEnd::default(),
                backup: state.clone(),
                state,
            });
        }
        let mut sc = Spacecraft {
            params: params.clone(),
            scheme,
            hub: HubState::default(),
            backup: HubState::default(),
            wings,
            loads: ExternalLoads::default(),
            rates: ExternalLoads::default(),
            jacobian_inverse: [None; 2],
            previous_change: None,
            residual_left: None,
            warned_deflection: false,
            warnings: Vec::new(),
            stats: Stats::default(),
        };
        sc.start_at(0.0, ExternalLoads::default())?;
        Ok(sc)
    }

    pub fn params(&self) -> &SpacecraftParams {
        &self.params
    }

    pub fn time(&self) -> f64 {
        self.hub.t
    }

    pub fn hub(&self) -> &HubState {
        &self.hub
    }

    pub fn loads(&self) -> &ExternalLoads {
        &self.loads
    }

    pub fn n_plates(&self) -> usize {
        self.wings.len()
    }

    /// Plate k's solver state (plate frame).
    pub fn plate_state(&self, k: usize) -> &State {
        &self.wings[k].state
    }

    pub fn plate_system(&self, k: usize) -> &System {
        &self.wings[k].sys
    }

    /// The state, to continue from with [`Spacecraft::restore`] (in this or another instance).
    pub fn snapshot(&self) -> SpacecraftSnapshot {
        SpacecraftSnapshot {
            params: self.params.clone(),
            hub: self.hub,
            plates: self
                .wings
                .iter()
                .map(|w| (w.state.clone(), w.solver.memo()))
                .collect(),
            loads: self.loads,
            rates: self.rates,
            jacobian_inverse: self
                .jacobian_inverse
                .map(|j| j.map(|j| j.as_slice().to_vec())),
            previous_change: self
                .previous_change
                .map(|(y, h)| (std::array::from_fn(|i| y[i]), h)),
            residual_left: self
                .residual_left
                .map(|(r, scale)| (std::array::from_fn(|i| r[i]), scale)),
            warned_deflection: self.warned_deflection,
        }
    }

    /// Continues from `snap`, which must have been taken with this spacecraft's parameters
    /// (build a new one from `snap.params` otherwise).
    pub fn restore(&mut self, snap: &SpacecraftSnapshot) -> Result<()> {
        let bad = |why: String| Err(Error::BadState(why));
        if snap.params != self.params {
            return bad("the state was saved with other parameters".into());
        }
        if snap.plates.len() != self.wings.len() {
            return bad(format!(
                "{} plates in the state, {} in the spacecraft",
                snap.plates.len(),
                self.wings.len()
            ));
        }
        for ((st, _), wing) in snap.plates.iter().zip(&self.wings) {
            let n = wing.sys.n();
            if [
                st.d.len(),
                st.v.len(),
                st.a.len(),
                st.a_alpha.len(),
                st.d_prev.len(),
            ] != [n; 5]
            {
                return bad(format!(
                    "a plate state does not have {n} generalized coordinates"
                ));
            }
        }
        let mut jacobian = [None; 2];
        for (j, saved) in jacobian.iter_mut().zip(&snap.jacobian_inverse) {
            *j = match saved {
                Some(values) if values.len() == 36 => Some(Matrix6::from_column_slice(values)),
                Some(_) => return bad("a Newton Jacobian does not have 36 entries".into()),
                None => None,
            };
        }
        for ((st, memo), wing) in snap.plates.iter().zip(&mut self.wings) {
            wing.solver.restore_memo(&wing.sys, memo)?;
            wing.state.clone_from(st);
            wing.state_changed();
        }
        self.hub = snap.hub;
        self.loads = snap.loads;
        self.rates = snap.rates;
        self.jacobian_inverse = jacobian;
        self.previous_change = snap
            .previous_change
            .map(|(y, h)| (Vector6::from_column_slice(&y), h));
        self.residual_left = snap
            .residual_left
            .map(|(r, scale)| (Vector6::from_column_slice(&r), scale));
        self.warned_deflection = snap.warned_deflection;
        Ok(())
    }

    /// Back to t = 0 (see [`Spacecraft::start_at`]).
    pub fn start(&mut self) -> Result<()> {
        let loads = self.loads;
        self.start_at(0.0, loads)
    }

    /// Back to time `t0` under the external loads `loads`: the spin `omega_start`, O at rest at the origin, a = e, the plates in
    /// their steady deflection under the spin, the accelerations consistent with the loads.
    pub fn start_at(&mut self, t0: f64, loads: ExternalLoads) -> Result<()> {
        loads.validate()?;
        if !t0.is_finite() {
            return Err(Error::InvalidStep(format!("start time {t0} is not finite")));
        }
        self.hub = HubState {
            t: t0,
            omega: self.params.omega_start,
            ..Default::default()
        };
        let motion = self.hub.motion();
        for wing in &mut self.wings {
            let motion_b = wing.mount.to_plate(&motion);
            let mut st = State::at_rest(wing.sys.n(), t0, motion_b);
            steady_deflection_into(&wing.sys, &motion_b, &mut st.d)?;
            wing.solver.consistent_acceleration(&wing.sys, &mut st)?;
            wing.solver.forget_factors();
            wing.state = st;
            wing.state_changed();
        }
        self.jacobian_inverse = [None; 2];
        self.previous_change = None;
        self.residual_left = None;
        self.warned_deflection = false;
        self.rates = ExternalLoads::default();
        self.loads = ExternalLoads::default();
        self.jump_to(&loads)
    }

    /// The external loads from now on (held; or ramped with [`Spacecraft::set_rates`]). The
    /// accelerations of hub and plates jump with them, so the outputs that feed through
    /// (accelerations, plate loads) reflect them at once.
    pub fn set_loads(&mut self, loads: ExternalLoads) -> Result<()> {
        loads.validate()?;
        if loads != self.loads {
            self.jump_to(&loads)?;
        }
        Ok(())
    }

    pub fn set_rates(&mut self, rates: ExternalLoads) -> Result<()> {
        rates.validate()?;
        self.rates = rates;
        Ok(())
    }

    fn jump_to(&mut self, loads: &ExternalLoads) -> Result<()> {
        let before = self.hub.accelerations();
        // Before anything moves the residual is the one left less the loads' change.
        let start = self.residual_left.map(|(r, scale)| {
            let change = Vector6::from_iterator(
                (0..3)
                    .map(|i| loads.force[i] - self.loads.force[i])
                    .chain((0..3).map(|i| loads.torque[i] - self.loads.torque[i])),
            );
            let size = change.iter().map(|c| c.abs()).sum::<f64>();
            (r - change, scale + size)
        });
        let (y, moved) = self.newton(Trial::Jump { loads: *loads }, before, before, start)?;
        if !moved {
            self.loads = *loads; // the change is below the tolerance
            return Ok(());
        }
        let jump = y - before;
        for i in 0..6 {
            self.hub.alpha_variable[i] += jump[i];
        }
        self.set_accelerations(&y);
        for wing in &mut self.wings {
            wing.accept_trial();
        }
        self.loads = *loads;
        Ok(())
    }

    fn set_accelerations(&mut self, y: &Vector6<f64>) {
        self.hub.dvelocity = [y[0], y[1], y[2]];
        self.hub.domega = [y[3], y[4], y[5]];
    }

    /// The hub state at the end of a trial: for a step, the generalized-α update of (v, ω)
    /// with ξ̇₊ = `y`; for a jump, the same velocities with the accelerations `y`.
    fn trial_hub(&self, trial: &Trial, y: &Vector6<f64>) -> HubState {
        let mut hub = self.hub;
        hub.dvelocity = [y[0], y[1], y[2]];
        hub.domega = [y[3], y[4], y[5]];
        if let Trial::Step { dt, .. } = trial {
            let s = &self.scheme;
            let old = self.hub.accelerations();
            let mut velocities = [0.0; 6];
            for i in 0..6 {
                let a = self.hub.alpha_variable[i];
                let a_next = ((1.0 - s.alpha_f) * y[i] + s.alpha_f * old[i] - s.alpha_m * a)
                    / (1.0 - s.alpha_m);
                let xi = if i < 3 {
                    self.hub.velocity[i]
                } else {
                    self.hub.omega[i - 3]
                };
                velocities[i] = xi + dt * ((1.0 - s.gamma) * a + s.gamma * a_next);
                hub.alpha_variable[i] = a_next;
            }
            hub.velocity = [velocities[0], velocities[1], velocities[2]];
            hub.omega = [velocities[3], velocities[4], velocities[5]];
            hub.t += dt;
        }
        hub
    }

    /// The residual of the hub's equations at the end of `trial` with its accelerations `y`,
    /// and the size of the terms it sums (for its round-off); every plate's trial state is
    /// left at that end.
    fn residual(&mut self, trial: &Trial, y: &Vector6<f64>) -> Result<(Vector6<f64>, f64)> {
        self.stats.residuals[trial.kind()] += 1;
        let hub = self.trial_hub(trial, y);
        let motion = hub.motion();
        let (mut force, mut moment) = ([0.0; 3], [0.0; 3]);
        // The plates' loads one by one: their sum may cancel (symmetric plates), their sizes
        // set the round-off.
        let mut plates_size: f64 = 0.0;
        let jump = matches!(trial, Trial::Jump { .. });
        for wing in &mut self.wings {
            let motion_b = wing.mount.to_plate(&motion);
            wing.advance_trial(trial, &motion_b)?;
            let (f, m) = wing.trial_loads(&hub, jump);
            for i in 0..3 {
                force[i] += f[i];
                moment[i] += m[i];
                plates_size = plates_size.max(f[i].abs()).max(m[i].abs());
            }
        }
        let ext = match trial {
            Trial::Step { loads, .. } | Trial::Jump { loads } => loads,
        };
        let j = &self.params.hub_inertia;
        let j_dw = mat_vec(j, &hub.domega);
        let w_jw = cross(&hub.omega, &mat_vec(j, &hub.omega));
        let mut r = Vector6::zeros();
        let mut scale: f64 = 0.0;
        for i in 0..3 {
            let terms = [
                self.params.hub_mass * motion.accel[i],
                ext.force[i],
                force[i],
            ];
            r[i] = terms[0] - terms[1] - terms[2];
            let moments = [j_dw[i], w_jw[i], ext.torque[i], moment[i]];
            r[i + 3] = moments[0] + moments[1] - moments[2] - moments[3];
            let size = |t: &[f64]| t.iter().map(|v| v.abs()).sum::<f64>();
            scale = scale.max(size(&terms)).max(size(&moments)).max(plates_size);
        }
        Ok((r, scale))
    }

    /// The Jacobian ∂R/∂y at `y` by forward differences, inverted. The plates' trials are
    /// left as they were (the state at `y`, if they held it).
    fn jacobian_at(
        &mut self,
        trial: &Trial,
        y: &Vector6<f64>,
        r: &Vector6<f64>,
    ) -> Result<Matrix6<f64>> {
        self.stats.jacobians += 1;
        let kept: Vec<_> = self.wings.iter().map(Wing::trial_copy).collect();
        let mut jac = Matrix6::zeros();
        let scale = 1e-3 * (1.0 + y.amax());
        for k in 0..6 {
            let mut yk = *y;
            yk[k] += scale;
            let (rk, _) = self.residual(trial, &yk)?;
            jac.set_column(k, &((rk - r) / scale));
            // Each column from the same trial, so that no solve error accumulates.
            for (wing, copy) in self.wings.iter_mut().zip(&kept) {
                wing.restore_trial(copy);
            }
        }
        jac.try_inverse()
            .ok_or_else(|| Error::Singular("the hub's Newton Jacobian is singular".into()))
    }

    /// Solves the hub's equations at the end of `trial` for its accelerations, from `y0`, to
    /// [`NEWTON_TOL`] of their change from `reference` (the accelerations before the jump or
    /// at the start of the step). The last state evaluated is kept once the correction it
    /// asks for is below the tolerance, so that no evaluation only confirms convergence.
    /// `start`: the residual at `y0` and its size when known without an evaluation. Returns
    /// the accelerations and whether the plates' trials hold their state (false: `y0` was
    /// accepted as it was, without an evaluation).
    fn newton(
        &mut self,
        trial: Trial,
        y0: Vector6<f64>,
        reference: Vector6<f64>,
        start: Option<(Vector6<f64>, f64)>,
    ) -> Result<(Vector6<f64>, bool)> {
        let mut y = y0;
        let mut moved = start.is_none();
        let (mut r, mut scale) = match start {
            Some(known) => known,
            None => self.residual(&trial, &y)?,
        };
        let accept = |sc: &mut Self, y, r, scale, moved| {
            sc.residual_left = Some((r, scale));
            Ok((y, moved))
        };
        let mut last_correction = f64::INFINITY;
        let mut renewed = false;
        for iteration in 0..MAX_ITERATIONS {
            if r.amax() <= ROUND_OFF * scale {
                return accept(self, y, r, scale, moved); // consistent to round-off
            }
            let kind = trial.kind();
            if self.jacobian_inverse[kind].is_none() {
                self.jacobian_inverse[kind] = Some(self.jacobian_at(&trial, &y, &r)?);
                renewed = true;
            }
            let inverse = self.jacobian_inverse[kind].expect("set above");
            let correction = -(inverse * r);
            let size = correction.amax();
            if !size.is_finite() {
                break;
            }
            // The floor's scale: the accelerations, or those the residual's terms would
            // drive (at rest and balanced both are zero, and only round-off is left).
            let driven = (inverse.abs() * Vector6::repeat(scale)).amax();
            let tolerance =
                (NEWTON_TOL * (y - reference).amax()).max(NEWTON_FLOOR * y.amax().max(driven));
            if size <= tolerance {
                return accept(self, y, r, scale, moved);
            }
            if size > SLOW_CONTRACTION * last_correction && !renewed && iteration > 0 {
                // The kept Jacobian has drifted: renew it here instead of stepping on it.
                self.jacobian_inverse[kind] = None;
                renewed = true;
                continue;
            }
            y += correction;
            let before = r;
            (r, scale) = self.residual(&trial, &y)?;
            moved = true;
            self.stats.newton_iterations += 1;
            // Broyden's update of the inverse (the "good" one): the secant condition on this
            // iteration's step, so the kept Jacobian follows the slowly changing system and
            // the iteration converges superlinearly instead of at the old Jacobian's rate.
            // Skipped where the change of the residual is down at the solves' round-off.
            let change = r - before;
            let h_change = inverse * change;
            let denominator = correction.dot(&h_change);
            if change.amax() > BROYDEN_FLOOR * scale && denominator.abs() > 0.0 {
                let update =
                    (correction - h_change) * (correction.transpose() * inverse) / denominator;
                self.jacobian_inverse[kind] = Some(inverse + update);
            }
            last_correction = size;
        }
        Err(Error::Singular(format!(
            "the hub's equations did not converge in {MAX_ITERATIONS} Newton iterations at t = \
             {} s (last correction {last_correction:.3e})",
            self.hub.t
        )))
    }

    /// Advances by `h` in equal internal steps no longer than `max_internal_step`; on failure
    /// the state of the start of the step is restored.
    pub fn do_step(&mut self, h: f64) -> Result<()> {
        let (substeps, dt) = internal_steps(h, self.params.plate.max_internal_step)?;
        self.backup = self.hub;
        for w in &mut self.wings {
            w.backup.clone_from(&w.state);
        }
        let (t0, loads0) = (self.hub.t, self.loads);
        for k in 1..=substeps {
            let tau = if k == substeps { h } else { dt * k as f64 };
            let loads = loads0.advanced(&self.rates, tau);
            if let Err(e) = self.internal_step(dt, loads).and_then(|_| self.check()) {
                self.hub = self.backup;
                for w in &mut self.wings {
                    w.state.clone_from(&w.backup);
                    w.state_changed();
                }
                return Err(e);
            }
        }
        self.loads = loads0.advanced(&self.rates, h);
        self.hub.t = t0 + h;
        Ok(())
    }

    fn internal_step(&mut self, dt: f64, loads: ExternalLoads) -> Result<()> {
        let trial = Trial::Step { dt, loads };
        // Predictor: the last step's change of the accelerations, scaled to this step (not
        // the change between the steps' starts: the input jump there does not go on).
        let now = self.hub.accelerations();
        let predicted = match self.previous_change {
            Some((change, h_before)) if h_before > 0.0 => now + change * (dt / h_before),
            _ => now,
        };
        let (y, _) = self.newton(trial, predicted, now, None)?;
        self.previous_change = Some((y - now, dt));
        let start = self.hub.rates();
        let mut next = self.trial_hub(&trial, &y);
        next.pose = self.hub.pose.advanced(dt, &start, &next.rates());
        self.hub = next;
        for wing in &mut self.wings {
            wing.accept_trial();
        }
        self.stats.steps += 1;
        Ok(())
    }

    fn check(&mut self) -> Result<()> {
        let length = self.params.plate.length;
        let mut max_tip: f64 = 0.0;
        let mut finite = self
            .hub
            .omega
            .iter()
            .chain(&self.hub.velocity)
            .all(|v| v.is_finite());
        for wing in &self.wings {
            let st = &wing.state;
            finite &= st.d.iter().chain(&st.v).chain(&st.a).all(|v| v.is_finite());
            for row in &wing.sys.disc.tip_rows {
                max_tip = max_tip.max(dot(row, &st.d).abs());
            }
        }
        if !finite || max_tip > DIVERGED_DEFLECTION * length {
            let reason = if finite {
                format!("tip deflection {max_tip:.3e} m exceeds the plate length {length} m")
            } else {
                "non-finite hub rates or generalized coordinates".to_string()
            };
            return Err(Error::Diverged {
                time: self.hub.t,
                reason,
            });
        }
        if !self.warned_deflection && max_tip > VALIDITY_DEFLECTION * length {
            self.warned_deflection = true;
            self.warnings.push(format!(
                "t = {:.6} s: tip deflection {max_tip:.4} m is {:.1} % of the length; the \
                 first-order coupling model is accurate only for deflections of a few percent",
                self.hub.t,
                100.0 * max_tip / length
            ));
        }
        Ok(())
    }

    pub fn take_warnings(&mut self) -> Vec<String> {
        std::mem::take(&mut self.warnings)
    }
}

/// The steady deflection under the constant hub motion `motion_b` (plate frame): k q = f.
fn steady_deflection_into(sys: &System, motion_b: &HubMotion, q: &mut [f64]) -> Result<()> {
    sys.load_into(motion_b, q);
    if q.iter().all(|v| *v == 0.0) {
        return Ok(());
    }
    let mut values = vec![0.0; sys.pattern().nnz()];
    sys.assemble_into(motion_b, Combination::STIFFNESS, &mut values);
    let mut lu = SparseLu::new(sys.pattern())?;
    lu.refactor(&values)?;
    lu.solve_in_place(q);
    if q.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(Error::Singular(format!(
            "no steady deflection at the start spin omega_start = {:?} rad/s (the plate \
             buckles or diverges there)",
            motion_b.omega
        )))
    }
}
