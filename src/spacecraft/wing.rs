//! One plate on the hub as the hub's Newton iteration sees it: the plate core, its inertia on
//! the hub (the kinetics' forms), and the trial state an evaluation advances from the core's.

use super::HubState;
use super::kinetics::{Factors, FrameMotion, Kinetics, PlateInertia};
use super::newton::Trial;
use crate::error::Result;
use crate::plate::HubMotion;
use crate::plate::integrator::{State, StepEnd};
use crate::plate::plate_core::PlateCore;

/// One plate on the hub: the plate core (pose, equation of motion, integrator, state), its
/// inertia on the hub, and the trial of the hub's Newton iteration.
pub(super) struct Wing {
    pub(super) core: PlateCore,
    pub(super) inertia: PlateInertia,
    /// Scratch of the kinetics' forms.
    pub(super) factors: Factors,
    /// Whether `factors` hold those of `state`'s (q, q̇) (those of a jump's trial).
    pub(super) factors_of_state: bool,
    /// Whether `factors` hold those of `trial`'s (q, q̇): the state's once it is accepted.
    pub(super) factors_of_trial: bool,
    /// The kinetics (energy left out) of the core's state, when known: the last Newton evaluation's,
    /// which the outputs reuse.
    pub(super) kinetics: Option<Kinetics>,
    /// The state a trial of the current step reached, and its kinetics once evaluated.
    pub(super) trial: State,
    pub(super) trial_kinetics: Option<Kinetics>,
    /// The step length whose end `trial` is, with what retargeting it needs (`None`: the
    /// trial is not a step's end from `state`).
    pub(super) trial_step: Option<f64>,
    pub(super) end: StepEnd,
}

impl Wing {
    pub(super) fn frame(&self, hub: &HubState, motion_b: &HubMotion) -> FrameMotion {
        FrameMotion {
            velocity: self
                .core
                .mount()
                .velocity_to_plate(&hub.omega, &hub.velocity),
            omega: motion_b.omega,
            domega: motion_b.domega,
            accel: motion_b.accel,
        }
    }

    /// The kinetics of the current state, ½ q̇ᵀ m q̇ only `with_energy`: the last evaluation's
    /// when it is the state's (bit for bit what a fresh evaluation gives), else evaluated.
    pub(super) fn kinetics_of(&self, with_energy: bool) -> Kinetics {
        let (sys, st) = (self.core.system(), self.core.state());
        let mut kinetics = self.kinetics.unwrap_or_else(|| {
            // A scratch of its own (outputs take &self; `factors` stays the iteration's).
            let mut factors = self.inertia.scratch(sys.n());
            self.inertia
                .kinetics(sys, &mut factors, [&st.d, &st.v, &st.a], false)
        });
        if with_energy {
            kinetics.relative_energy = self.inertia.relative_energy(&st.v);
        }
        kinetics
    }

    /// Loads on the hub (a components, about O) of the trial state at hub state `hub`; `jump`:
    /// the trial has the state's q and q̇.
    pub(super) fn trial_loads(&mut self, hub: &HubState, jump: bool) -> ([f64; 3], [f64; 3]) {
        let motion_b = self.trial.hub;
        let frame = self.frame(hub, &motion_b);
        let st = &self.trial;
        let reuse = jump && self.factors_of_state;
        let kinetics = self.inertia.kinetics(
            self.core.system(),
            &mut self.factors,
            [&st.d, &st.v, &st.a],
            reuse,
        );
        // A jump's trial has the state's (q, q̇): the factors are the state's too.
        self.factors_of_state = jump;
        self.factors_of_trial = true;
        self.trial_kinetics = Some(kinetics);
        let (f, m) = kinetics.loads(&frame);
        self.core.mount().wrench_to_hub(&f, &m)
    }

    /// The trial at the end of `trial` with the hub motion `motion_b` there: a step's end
    /// moved there when the trial already is one, else a fresh step or jump from the state.
    pub(super) fn advance_trial(&mut self, trial: &Trial, motion_b: &HubMotion) -> Result<()> {
        self.trial_kinetics = None;
        self.factors_of_trial = false;
        match trial {
            Trial::Step { dt, .. } if self.trial_step == Some(*dt) => {
                self.core
                    .retarget_trial(&mut self.trial, &mut self.end, motion_b)
            }
            Trial::Step { dt, .. } => {
                self.trial_step = None;
                self.core
                    .step_trial(&mut self.trial, &mut self.end, *dt, motion_b)?;
                self.trial_step = Some(*dt);
                Ok(())
            }
            Trial::Jump { .. } => {
                self.trial_step = None;
                self.core.jump_trial(&mut self.trial, motion_b)
            }
        }
    }

    pub(super) fn trial_copy(&self) -> TrialCopy {
        TrialCopy {
            trial: self.trial.clone(),
            kinetics: self.trial_kinetics,
            step: self.trial_step,
            end: self.end.clone(),
            factors_of_state: self.factors_of_state,
        }
    }

    /// Back to `copy`'s trial; the factors are the last evaluation's (or the state's).
    pub(super) fn restore_trial(&mut self, copy: &TrialCopy) {
        self.trial.clone_from(&copy.trial);
        self.trial_kinetics = copy.kinetics;
        self.trial_step = copy.step;
        self.end.clone_from(&copy.end);
        self.factors_of_state = copy.factors_of_state;
        self.factors_of_trial = false;
    }

    /// The trial becomes the state, with its kinetics and factors.
    pub(super) fn accept_trial(&mut self) {
        self.core.accept_trial(&mut self.trial);
        self.trial_step = None;
        self.kinetics = self.trial_kinetics.take();
        self.factors_of_state = self.factors_of_trial;
        self.factors_of_trial = false;
    }

    /// The state changed otherwise (a restore, a start, a failed step undone): nothing known
    /// of it is kept.
    pub(super) fn state_changed(&mut self) {
        self.trial_step = None;
        self.kinetics = None;
        self.trial_kinetics = None;
        self.factors_of_state = false;
        self.factors_of_trial = false;
    }
}

/// A wing's trial and what it rests on, kept over a Jacobian's evaluations.
pub(super) struct TrialCopy {
    trial: State,
    kinetics: Option<Kinetics>,
    step: Option<f64>,
    end: StepEnd,
    factors_of_state: bool,
}

impl TrialCopy {
    /// The trial state kept.
    pub(super) fn state(&self) -> &State {
        &self.trial
    }
}
