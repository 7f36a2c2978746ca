//! FlexSpacecraft: a free rigid hub carrying `n_plates` FlexPlate plates, driven by external
//! torques and forces and carrying reaction wheels, hub and plates integrated together (docs/SPACECRAFT.md).
//!
//! Unknowns: the hub's velocity v of O and angular velocity ω (a components), each plate's q.
//! One kinetic energy, kept to second order in the deformation, gives both: the plates'
//! equations are FlexPlate's with (ω, dω, a0) now unknowns (a0 = v̇ + ω × v), and the hub's are
//! the momentum balances of the whole body in quasi-velocities,
//!
//!   m_hub a0 = F_ext + Σ_k F_k,   J_hub dω + ω × (J_hub ω + h_w) = τ_ext + Σ_k M_k,
//!
//! with F_k, M_k the second-order loads of plate k on the hub ([`kinetics`]) and h_w the
//! reaction wheels' momentum relative to the hub (an input; their motor's reaction −dh_w/dt
//! is in τ_ext). So the system's momenta and, without damping and with the wheels held, its
//! energy are invariants of the model.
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
//! - Only its first evaluation takes the plates' step. After its correction the plates' step
//!   ends are moved by their kept tangents to the hub's accelerations ([`tangent`]) and only
//!   their kinetics evaluated there: the step is accepted when the tangents' drift keeps the
//!   plates within their solve tolerance and the hub's equations within Newton's. Otherwise
//!   the later evaluations move the step's end to the new hub motion
//!   ([`GeneralizedAlpha::retarget`]: one pass over the hub terms and a solve on the kept
//!   factors, refined to the step's own tolerance).
//! - The predictor is the last step's change of the accelerations (an input jump at the
//!   step's start is not extrapolated), and an iterate is kept once the correction it asks
//!   for is below [`NEWTON_TOL`] of the step's change, so no evaluation only confirms.
//! - The Jacobian (6 × 6) is made by differences, kept and Broyden-updated while it converges
//!   fast; an input jump (the accelerations of hub and plates jump together, the same balance
//!   at the instant) has its own, since there the plates respond through m⁻¹, not S⁻¹: exact,
//!   from the plates' acceleration tangents ([`derivative`], which also gives the outputs'
//!   directional derivatives). A jump's first residual is the one left less the inputs'
//!   change: no evaluation.
//! - The kinetics' quadratic forms come from left factors (M_ijᵀq, Kd q, Kd q̇) and dot
//!   products; over a jump, which changes q̈ only, the factors are kept.
//!
//! The attitude and position follow by kinematics ([`attitude`]).

pub mod attitude;
mod derivative;
pub mod kinetics;
pub mod linear_model;
mod newton;
mod outputs;
pub mod params;
mod tangent;
mod wing;

use crate::error::{Error, Result};
use crate::linalg::cross;
use crate::plate::HubMotion;
use crate::plate::integrator::{FactorMemo, Scheme, State, StepEnd};
use crate::plate::plate_core::{PlateCore, check_deflection, for_each_internal_step};
use crate::plate::system::System;
use attitude::{Pose, RateSample};
use kinetics::PlateInertia;
use nalgebra::{Matrix6, Vector6};
use newton::Trial;
pub use params::SpacecraftParams;
use serde::{Deserialize, Serialize};
use tangent::Tangents;
use wing::Wing;

/// The hub's inputs: the external torque about O and force at O, and the reaction wheels'
/// angular momentum relative to the hub (not a load: held and ramped like the loads, it adds
/// its gyroscopic term ω × h_w to the hub's equation; the wheels' motor reaction −dh_w/dt is
/// the user's, in `torque`), a components.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ExternalLoads {
    pub torque: [f64; 3],
    pub force: [f64; 3],
    pub wheel_momentum: [f64; 3],
}

impl ExternalLoads {
    /// The inputs' names as FMU inputs, in the order of [`ExternalLoads::from_array`].
    pub const NAMES: [&str; 9] = [
        "torque_1",
        "torque_2",
        "torque_3",
        "force_1",
        "force_2",
        "force_3",
        "wheel_momentum_1",
        "wheel_momentum_2",
        "wheel_momentum_3",
    ];

    /// The inputs of torque_1..3, force_1..3, wheel_momentum_1..3.
    pub fn from_array(u: &[f64; 9]) -> Self {
        ExternalLoads {
            torque: [u[0], u[1], u[2]],
            force: [u[3], u[4], u[5]],
            wheel_momentum: [u[6], u[7], u[8]],
        }
    }

    /// torque_1..3, force_1..3, wheel_momentum_1..3 (the inverse of
    /// [`ExternalLoads::from_array`]).
    pub fn as_array(&self) -> [f64; 9] {
        let (t, f, h) = (self.torque, self.force, self.wheel_momentum);
        [t[0], t[1], t[2], f[0], f[1], f[2], h[0], h[1], h[2]]
    }

    fn advanced(&self, rate: &ExternalLoads, dt: f64) -> ExternalLoads {
        let (u, r) = (self.as_array(), rate.as_array());
        ExternalLoads::from_array(&std::array::from_fn(|i| u[i] + r[i] * dt))
    }

    pub fn validate(&self) -> Result<()> {
        for (name, v) in Self::NAMES.iter().zip(self.as_array()) {
            if !v.is_finite() {
                return Err(Error::InvalidInput { name, value: v });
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

/// Counters for benchmarks and notes.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Stats {
    pub steps: u64,
    pub newton_iterations: u64,
    pub jacobians: u64,
    /// Evaluations of the hub's residual, of steps and of jumps.
    pub residuals: [u64; 2],
    /// Steps accepted after one evaluation of the plates: at the predictor, or moved from
    /// there by their tangents (`tangent_moves` of them).
    pub single_evaluation_steps: u64,
    pub tangent_moves: u64,
    /// The plates' kinetics evaluated at their moves by the tangents.
    pub tangent_evaluations: u64,
    /// Steps whose moves by the tangents did not meet the tolerances (Newton went on).
    pub fallbacks: u64,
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
    /// Per plate k (0 beyond n_plates): u3 at its free corners y = +W/2 and −W/2.
    pub tip_u3_corner_pos: [f64; 4],
    pub tip_u3_corner_neg: [f64; 4],
    /// Per plate: its force and moment about O on the hub, a components (their sums are
    /// plates_force and plates_moment).
    pub plate_force: [[f64; 3]; 4],
    pub plate_moment: [[f64; 3]; 4],
    /// Per plate: the largest root stress [Pa] and strain (FlexPlate's root_stress_max and
    /// root_strain_max).
    pub root_stress_max: [f64; 4],
    pub root_strain_max: [f64; 4],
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
    /// The plates' kept tangents to the hub's accelerations (one-correction steps).
    #[serde(default)]
    pub tangents: Tangents,
    pub warned_deflection: bool,
}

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
    /// The plates' step ends' tangents to the hub's accelerations, kept with the step's
    /// Jacobian, so that most steps take one evaluation ([`tangent`]).
    tangents: Tangents,
    /// Whether a step may be accepted after its first correction ([`tangent`]); off, every
    /// step's Newton iteration converges with the plates' steps retargeted.
    one_correction: bool,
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
            let core = PlateCore::new(&params.plate_k(k), scheme)?;
            let inertia = PlateInertia::new(core.system());
            let factors = inertia.scratch(core.system().n());
            let trial = core.state().clone();
            wings.push(Wing {
                core,
                inertia,
                factors,
                factors_of_state: false,
                factors_of_trial: false,
                kinetics: None,
                trial,
                trial_kinetics: None,
                trial_step: None,
                end: StepEnd::default(),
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
            tangents: Tangents::default(),
            one_correction: true,
            warned_deflection: false,
            warnings: Vec::new(),
            stats: Stats::default(),
        };
        sc.start_at(0.0, ExternalLoads::default())?;
        Ok(sc)
    }

    /// Whether steps may be accepted after one evaluation of the plates, moved by their kept
    /// tangents (the default), or only once the Newton iteration has converged on the
    /// plates' retargeted steps (for comparisons).
    pub fn set_one_correction(&mut self, on: bool) {
        self.one_correction = on;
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
        self.wings[k].core.state()
    }

    pub fn plate_system(&self, k: usize) -> &System {
        self.wings[k].core.system()
    }

    /// The state, to continue from with [`Spacecraft::restore`] (in this or another instance).
    pub fn snapshot(&self) -> SpacecraftSnapshot {
        SpacecraftSnapshot {
            params: self.params.clone(),
            hub: self.hub,
            plates: self
                .wings
                .iter()
                .map(|w| (w.core.state().clone(), w.core.memo()))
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
            tangents: self.tangents.clone(),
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
        for ((st, memo), wing) in snap.plates.iter().zip(&self.wings) {
            wing.core.check_saved(st, memo)?;
        }
        let h = &snap.hub;
        let hub_finite = [h.t]
            .iter()
            .chain(&h.velocity)
            .chain(&h.omega)
            .chain(&h.dvelocity)
            .chain(&h.domega)
            .chain(&h.alpha_variable)
            .chain(&h.pose.quaternion)
            .chain(&h.pose.position)
            .all(|v| v.is_finite());
        if !hub_finite {
            return bad("the hub state holds non-finite values".into());
        }
        snap.loads.validate()?;
        snap.rates.validate()?;
        let n = self.wings.first().map_or(0, |w| w.core.system().n());
        snap.tangents.check(self.wings.len(), n)?;
        let mut jacobian = [None; 2];
        for (j, saved) in jacobian.iter_mut().zip(&snap.jacobian_inverse) {
            *j = match saved {
                Some(values) if values.len() == 36 => Some(Matrix6::from_column_slice(values)),
                Some(_) => return bad("a Newton Jacobian does not have 36 entries".into()),
                None => None,
            };
        }
        for ((st, memo), wing) in snap.plates.iter().zip(&mut self.wings) {
            wing.core.restore(st, memo)?;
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
        self.tangents = snap.tangents.clone();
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
            let motion_b = wing.core.mount().to_plate(&motion);
            wing.core.start_at(t0, motion_b, true)?;
            wing.state_changed();
        }
        self.jacobian_inverse = [None; 2];
        self.previous_change = None;
        self.residual_left = None;
        self.tangents = Tangents::default();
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
        // Before anything moves the residual is the one left less the loads' change (and
        // plus the change of the wheels' gyroscopic term ω × h_w).
        let start = self.residual_left.map(|(r, scale)| {
            let dh: [f64; 3] =
                std::array::from_fn(|i| loads.wheel_momentum[i] - self.loads.wheel_momentum[i]);
            let gyroscopic = cross(&self.hub.omega, &dh);
            let change = Vector6::from_iterator(
                (0..3)
                    .map(|i| loads.force[i] - self.loads.force[i])
                    .chain((0..3).map(|i| loads.torque[i] - self.loads.torque[i] - gyroscopic[i])),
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

    /// Advances by `h` in equal internal steps no longer than `max_internal_step`; on failure
    /// the state of the start of the step is restored.
    pub fn do_step(&mut self, h: f64) -> Result<()> {
        self.backup = self.hub;
        for w in &mut self.wings {
            w.core.save();
        }
        let (t0, loads0) = (self.hub.t, self.loads);
        let max = self.params.plate.max_internal_step;
        let result = for_each_internal_step(h, max, |dt, tau| {
            let loads = loads0.advanced(&self.rates, tau);
            self.internal_step(dt, loads)?;
            self.check()
        });
        if let Err(e) = result {
            self.hub = self.backup;
            for w in &mut self.wings {
                w.core.undo();
                w.state_changed();
            }
            return Err(e);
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
        let (iterations, moves) = (self.stats.newton_iterations, self.stats.tangent_moves);
        let (y, _) = self.newton(trial, predicted, now, None)?;
        if self.stats.newton_iterations == iterations {
            self.stats.single_evaluation_steps += 1;
        }
        (self.tangents).step_taken(self.stats.tangent_moves > moves);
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

    /// Blow-up and validity checks after an internal step, over all plates.
    fn check(&mut self) -> Result<()> {
        let hub = &self.hub;
        let hub_finite = hub.omega.iter().chain(&hub.velocity).all(|v| v.is_finite());
        let mut largest = hub_finite.then_some(0.0f64);
        for wing in &self.wings {
            largest = largest.zip(wing.core.largest_tip()).map(|(a, b)| a.max(b));
        }
        check_deflection(
            largest,
            self.params.plate.length,
            self.hub.t,
            "hub rates or generalized coordinates",
            &mut self.warned_deflection,
            &mut self.warnings,
        )
    }

    pub fn take_warnings(&mut self) -> Vec<String> {
        std::mem::take(&mut self.warnings)
    }
}
