//! The hub's equations at the end of a step (or at an input jump), solved for the hub's
//! accelerations by Newton's method with a kept, Broyden-updated Jacobian (module docs of
//! [`super`]).

use super::kinetics::mat_vec;
use super::wing::Wing;
use super::{ExternalLoads, HubState, Spacecraft};
use crate::error::{Error, Result};
use crate::linalg::cross;
use crate::plate::integrator::SOLVE_TOL;
use nalgebra::{Matrix6, Vector6};

/// Newton's tolerance on the hub accelerations, relative to their change over the step (or
/// the input jump): an error δ of the accelerations moves the velocities by γhδ, a small
/// fraction of the step's truncation error; looser, an error floor shows in the free
/// system's energy drift before 1 ms (docs/DECISIONS.md). Never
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
/// The error a move by the tangents may leave in a plate's q̈, relative to the step's change of
/// it: a tenth of the plates' solve tolerance. A refined solve ends far below its tolerance, a
/// move's estimate is nearer its error; at the full tolerance the moves left a floor in the
/// free system's energy drift with tip bodies (order 1.0 from 2 to 1 ms at 0.3 of it).
const MOVE_TOL: f64 = 0.1 * SOLVE_TOL;
/// Moves of the plates by their tangents a step may take before its Newton iteration goes on
/// with their steps retargeted.
const MAX_MOVES: usize = 3;
/// A Newton iteration that shrinks the correction by less than this renews the Jacobian.
const SLOW_CONTRACTION: f64 = 0.2;

/// What a Newton evaluation advances: a step of length `dt` to the loads `loads` at its end,
/// or a jump of the accelerations at the current instant.
#[derive(Clone, Copy, Debug)]
pub(super) enum Trial {
    Step { dt: f64, loads: ExternalLoads },
    Jump { loads: ExternalLoads },
}

impl Trial {
    /// Which Newton Jacobian this trial uses.
    pub(super) fn kind(&self) -> usize {
        match self {
            Trial::Step { .. } => 0,
            Trial::Jump { .. } => 1,
        }
    }
}

impl Spacecraft {
    /// The hub state at the end of a trial: for a step, the generalized-α update of (v, ω)
    /// with ξ̇₊ = `y`; for a jump, the same velocities with the accelerations `y`.
    pub(super) fn trial_hub(&self, trial: &Trial, y: &Vector6<f64>) -> HubState {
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
    pub(super) fn residual(
        &mut self,
        trial: &Trial,
        y: &Vector6<f64>,
    ) -> Result<(Vector6<f64>, f64)> {
        self.stats.residuals[trial.kind()] += 1;
        let hub = self.trial_hub(trial, y);
        let motion = hub.motion();
        for wing in &mut self.wings {
            let motion_b = wing.core.mount().to_plate(&motion);
            wing.advance_trial(trial, &motion_b)?;
        }
        Ok(self.balance(trial, &hub))
    }

    /// The hub's residual at the trial hub state `hub` with the plates' trials as they are,
    /// and the size of the terms it sums.
    fn balance(&mut self, trial: &Trial, hub: &HubState) -> (Vector6<f64>, f64) {
        let motion = hub.motion();
        let (mut force, mut moment) = ([0.0; 3], [0.0; 3]);
        // The plates' loads one by one: their sum may cancel (symmetric plates), their sizes
        // set the round-off.
        let mut plates_size: f64 = 0.0;
        let jump = matches!(trial, Trial::Jump { .. });
        for wing in &mut self.wings {
            let (f, m) = wing.trial_loads(hub, jump);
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
        // The wheels' momentum joins the hub's: its gyroscopic term (dh_w/dt is in the torque).
        let w_hw = cross(&hub.omega, &ext.wheel_momentum);
        let mut r = Vector6::zeros();
        let mut scale: f64 = 0.0;
        for i in 0..3 {
            let terms = [
                self.params.hub_mass * motion.accel[i],
                ext.force[i],
                force[i],
            ];
            r[i] = terms[0] - terms[1] - terms[2];
            let moments = [j_dw[i], w_jw[i], w_hw[i], ext.torque[i], moment[i]];
            r[i + 3] = moments[0] + moments[1] + moments[2] - moments[3] - moments[4];
            let size = |t: &[f64]| t.iter().map(|v| v.abs()).sum::<f64>();
            scale = scale.max(size(&terms)).max(size(&moments)).max(plates_size);
        }
        (r, scale)
    }

    /// The Jacobian ∂R/∂y at `y`, inverted: a jump's exactly (it is the same at every `y`:
    /// [`Spacecraft::jump_jacobian_inverse`]), a step's by forward differences. The plates'
    /// trials are left as they were (the state at `y`, if they held it).
    pub(super) fn jacobian_at(
        &mut self,
        trial: &Trial,
        y: &Vector6<f64>,
        r: &Vector6<f64>,
    ) -> Result<Matrix6<f64>> {
        self.stats.jacobians += 1;
        if let Trial::Jump { .. } = trial {
            return self.jump_jacobian_inverse();
        }
        let kept: Vec<_> = self.wings.iter().map(Wing::trial_copy).collect();
        let mut jac = Matrix6::zeros();
        let scale = 1e-3 * (1.0 + y.amax());
        for k in 0..6 {
            let mut yk = *y;
            yk[k] += scale;
            let (rk, _) = self.residual(trial, &yk)?;
            jac.set_column(k, &((rk - r) / scale));
            // Each column from the same trial, so that no solve error accumulates; the
            // plates' moves are their tangents' columns.
            let n_plates = self.wings.len();
            for (p, (wing, copy)) in self.wings.iter_mut().zip(&kept).enumerate() {
                (self.tangents).record_column(n_plates, p, k, &wing.trial, copy.state(), scale);
                wing.restore_trial(copy);
            }
        }
        self.tangents.renew();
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
    pub(super) fn newton(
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
            if iteration == 0 && kind == 0 && self.one_correction && self.tangents.due() {
                // The tangents are renewed with the step's Jacobian, at the step's first state.
                self.jacobian_inverse[kind] = None;
            }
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
            if size <= tolerance(&inverse, &y, &reference, scale) {
                return accept(self, y, r, scale, moved);
            }
            // A step's first correction: moving the plates by their tangents may be enough.
            if iteration == 0
                && kind == 0
                && self.one_correction
                && let Some((y1, r1, scale1)) =
                    self.one_correction(&trial, &y, &correction, &reference, &r)
            {
                return accept(self, y1, r1, scale1, true);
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
            self.broyden(kind, &inverse, &correction, &(r - before), scale);
            last_correction = size;
        }
        Err(Error::Singular(format!(
            "the hub's equations did not converge in {MAX_ITERATIONS} Newton iterations at t = \
             {} s (last correction {last_correction:.3e})",
            self.hub.t
        )))
    }

    /// Broyden's update of the inverse Jacobian `inverse` of `kind` (the "good" one): the
    /// secant condition on the step `correction` that changed the residual by `change`, so
    /// the kept Jacobian follows the slowly changing system and the iteration converges
    /// superlinearly instead of at the old Jacobian's rate. Skipped where the change is down
    /// at the solves' round-off (`scale`: the size of the residual's terms).
    fn broyden(
        &mut self,
        kind: usize,
        inverse: &Matrix6<f64>,
        correction: &Vector6<f64>,
        change: &Vector6<f64>,
        scale: f64,
    ) {
        let h_change = inverse * change;
        let denominator = correction.dot(&h_change);
        if change.amax() > BROYDEN_FLOOR * scale && denominator.abs() > 0.0 {
            let update = (correction - h_change) * (correction.transpose() * inverse) / denominator;
            self.jacobian_inverse[kind] = Some(inverse + update);
        }
    }

    /// The step's end after the first correction `correction` of the accelerations `y`,
    /// without a second step solve: each plate moved by its kept tangents, and moved again by
    /// the correction the hub's equations ask for there, up to [`MAX_MOVES`] times (each move
    /// costs the plates' kinetics only). Accepted when the tangents' drift leaves the plates'
    /// steps within [`MOVE_TOL`] and the hub's equations ask for a correction below Newton's
    /// tolerance (the test an iterate passes). Returns the accelerations, the hub
    /// residual there and its size, the plates' trials left there; `None` with the trials as
    /// they were: the Newton iteration goes on from `y + correction`.
    fn one_correction(
        &mut self,
        trial: &Trial,
        y: &Vector6<f64>,
        correction: &Vector6<f64>,
        reference: &Vector6<f64>,
        r: &Vector6<f64>,
    ) -> Option<(Vector6<f64>, Vector6<f64>, f64)> {
        let changes: Vec<f64> = (self.wings.iter())
            .map(|w| {
                let (moved, start) = (&w.trial.a, &w.core.state().a);
                (moved.iter().zip(start)).fold(0.0, |m: f64, (a, b)| m.max((a - b).abs()))
            })
            .collect();
        // The trials to go back to, copied once a move is allowed.
        let mut kept: Option<Vec<_>> = None;
        let (mut total, mut step, mut before) = (Vector6::zeros(), *correction, *r);
        for _ in 0..MAX_MOVES {
            total += step;
            if !self.tangents.move_is_within(&total, &changes, MOVE_TOL) {
                break;
            }
            if kept.is_none() {
                kept = Some(self.wings.iter().map(Wing::trial_copy).collect());
            }
            let y1 = y + total;
            let hub = self.trial_hub(trial, &y1);
            let motion = hub.motion();
            for (p, wing) in self.wings.iter_mut().enumerate() {
                self.tangents.apply(p, &mut wing.trial, &step);
                wing.trial.hub = wing.core.mount().to_plate(&motion);
            }
            self.stats.tangent_evaluations += 1;
            let (r, scale) = self.balance(trial, &hub);
            let inverse = self.jacobian_inverse[0].expect("a step's Newton Jacobian");
            let next = -(inverse * r);
            if next.amax() <= tolerance(&inverse, &y1, reference, scale) {
                self.stats.tangent_moves += 1;
                return Some((y1, r, scale));
            }
            self.broyden(0, &inverse, &step, &(r - before), scale);
            before = r;
            step = -(self.jacobian_inverse[0].expect("kept above") * r);
        }
        self.stats.fallbacks += 1;
        for (wing, copy) in self.wings.iter_mut().zip(kept.iter().flatten()) {
            wing.restore_trial(copy);
        }
        None
    }
}

/// Newton's tolerance on a correction at the accelerations `y`: [`NEWTON_TOL`] of their change
/// from `reference`, never below [`NEWTON_FLOOR`] of the accelerations or of those the
/// residual's terms (of size `scale`) would drive (at rest and balanced both are zero, and only
/// round-off is left).
fn tolerance(
    inverse: &Matrix6<f64>,
    y: &Vector6<f64>,
    reference: &Vector6<f64>,
    scale: f64,
) -> f64 {
    let driven = (inverse.abs() * Vector6::repeat(scale)).amax();
    (NEWTON_TOL * (y - reference).amax()).max(NEWTON_FLOOR * y.amax().max(driven))
}
