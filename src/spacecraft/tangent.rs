//! The plates' kept response to the hub's accelerations over a step, which lets a step be
//! accepted after one evaluation of the plates (docs/SPACECRAFT.md, "The time step").
//!
//! Each plate's step end (d, v, q̈, a) at the hub accelerations ξ̇₊ = y moves with y through
//! its hub terms; the columns ∂(d, v, q̈, a)/∂y are made, by the same differences as the hub's
//! Newton Jacobian and at the same time, and kept. After the step's first evaluation at the
//! predictor y₀ and its correction δ, each plate is moved to y₀ + δ by these columns instead
//! of a second step solve. They drift as the spin and the deflection change, so they are
//! renewed every `interval` steps; their drift per step, measured at each renewal, estimates
//! the error a move leaves in a plate's step (an extrapolation, not a bound).

use crate::error::{Error, Result};
use crate::plate::integrator::State;
use nalgebra::Vector6;
use serde::{Deserialize, Serialize};

/// Steps between the renewals of the tangents at first (and at least), and at most.
const FIRST_INTERVAL: u64 = 20;
/// The evaluations a renewal costs (the Jacobian's columns).
const RENEWAL_COST: u64 = 6;
const MAX_INTERVAL: u64 = 2560;

/// The plates' tangents ∂(d, v, q̈, a)/∂ξ̇₊ (plate frame, 4n per column, six columns a plate).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Tangents {
    /// Per plate, its six columns, each d, v, q̈ and a one after the other.
    columns: Vec<Vec<Vec<f64>>>,
    /// Steps since they were made.
    age: u64,
    /// Per plate and column, the change of its q̈ part per step, measured at the last renewal
    /// (empty: made once).
    drift_rates: Vec<Vec<Vec<f64>>>,
    /// The same measured at the renewal before (empty: none): the drift may turn within an
    /// interval (the tangents follow the plates' vibration), so the estimate takes the larger.
    previous_rates: Vec<Vec<Vec<f64>>>,
    /// Steps between renewals, adapted at each renewal ([`Tangents::renew`]).
    interval: u64,
    /// Since the last renewal: the steps accepted after one evaluation, those the drift
    /// refused, and the largest error estimate of a move, relative to the plates' tolerance.
    used: u64,
    refused: u64,
    worst: f64,
    /// The columns being made by the Jacobian's differences (not kept in a state).
    #[serde(skip)]
    fresh: Vec<Vec<Vec<f64>>>,
}

impl Default for Tangents {
    fn default() -> Self {
        Tangents {
            columns: Vec::new(),
            age: 0,
            drift_rates: Vec::new(),
            previous_rates: Vec::new(),
            interval: FIRST_INTERVAL,
            used: 0,
            refused: 0,
            worst: 0.0,
            fresh: Vec::new(),
        }
    }
}

/// d, v, q̈ and a of `st`, one after the other.
fn fields(st: &State) -> impl Iterator<Item = &f64> {
    st.d.iter().chain(&st.v).chain(&st.a).chain(&st.a_alpha)
}

impl Tangents {
    /// Whether a step's Jacobian is due for renewal so that the tangents are made with it.
    pub(super) fn due(&self) -> bool {
        self.columns.is_empty() || self.age >= self.interval
    }

    /// Column `k` of plate `plate`: its trial `moved` at y + `scale` e_k against `base` at y.
    pub(super) fn record_column(
        &mut self,
        n_plates: usize,
        plate: usize,
        k: usize,
        moved: &State,
        base: &State,
        scale: f64,
    ) {
        self.fresh.resize_with(n_plates, || vec![Vec::new(); 6]);
        let column = &mut self.fresh[plate][k];
        column.clear();
        column.extend(
            fields(moved)
                .zip(fields(base))
                .map(|(a, b)| (a - b) / scale),
        );
    }

    /// The columns just recorded replace the kept ones; their change measures the drift.
    pub(super) fn renew(&mut self) {
        let fresh = std::mem::take(&mut self.fresh);
        let complete = fresh.iter().all(|p| p.iter().all(|c| !c.is_empty()));
        if fresh.is_empty() || !complete {
            return;
        }
        let n = fresh[0][0].len() / 4;
        if self.columns.len() == fresh.len() {
            let steps = self.age.max(1) as f64;
            self.previous_rates = std::mem::take(&mut self.drift_rates);
            self.drift_rates = (fresh.iter().zip(&self.columns))
                .map(|(new, old)| {
                    (new.iter().zip(old))
                        .map(|(a, b)| {
                            let (a, b) = (&a[2 * n..3 * n], &b[2 * n..3 * n]);
                            a.iter().zip(b).map(|(x, y)| (x - y) / steps).collect()
                        })
                        .collect()
                })
                .collect();
            // A renewal costs the Jacobian's six evaluations and a step moved by the
            // tangents saves one. Longer when the last interval did not pay for its renewal
            // (the tangents drift too fast for the steps to use them, or there was nothing to
            // move) or when every move stayed well within the tolerance (the error estimate
            // grows with the age); shorter when the drift refused more moves than it let
            // through.
            if self.used <= RENEWAL_COST || (self.refused == 0 && self.worst < 0.25) {
                self.interval = (2 * self.interval).min(MAX_INTERVAL);
            } else if self.refused > self.used {
                self.interval = (self.interval / 2).max(FIRST_INTERVAL);
            }
        }
        self.columns = fresh;
        self.age = 0;
        self.used = 0;
        self.refused = 0;
        self.worst = 0.0;
    }

    /// Whether the move by `delta` leaves every plate's q̈ within `tolerance` of its step's
    /// change (`step_changes`, a plate each): the drift since the tangents were made, at the
    /// rate the last renewal measured, times the move. False without a measured drift.
    pub(super) fn move_is_within(
        &mut self,
        delta: &Vector6<f64>,
        step_changes: &[f64],
        tolerance: f64,
    ) -> bool {
        if self.drift_rates.len() != step_changes.len() {
            return false;
        }
        let age = (self.age + 1) as f64;
        let drift_of = |rates: &[Vec<f64>]| {
            (0..rates[0].len())
                .map(|i| (0..6).map(|k| delta[k] * rates[k][i]).sum::<f64>().abs())
                .fold(0.0, f64::max)
        };
        let mut worst: f64 = 0.0;
        for (p, change) in step_changes.iter().enumerate() {
            let mut drift = drift_of(&self.drift_rates[p]);
            if let Some(before) = self.previous_rates.get(p) {
                drift = drift.max(drift_of(before));
            }
            worst = worst.max(drift * age / (change * tolerance));
        }
        if worst <= 1.0 {
            self.worst = self.worst.max(worst);
            true
        } else {
            self.refused += 1;
            false
        }
    }

    /// Moves plate `plate`'s step end `st` by the hub's correction `delta`.
    pub(super) fn apply(&self, plate: usize, st: &mut State, delta: &Vector6<f64>) {
        let n = st.d.len();
        let fields = [&mut st.d, &mut st.v, &mut st.a, &mut st.a_alpha];
        for (f, field) in fields.into_iter().enumerate() {
            for (k, column) in self.columns[plate].iter().enumerate() {
                let part = &column[f * n..(f + 1) * n];
                for (x, t) in field.iter_mut().zip(part) {
                    *x += t * delta[k];
                }
            }
        }
    }

    /// An internal step was accepted; `one_correction`: after one evaluation.
    pub(super) fn step_taken(&mut self, one_correction: bool) {
        self.age += 1;
        self.used += u64::from(one_correction);
    }

    /// Refuses tangents that do not fit `n_plates` plates of `n` coordinates.
    pub(super) fn check(&self, n_plates: usize, n: usize) -> Result<()> {
        let fits = (self.columns.is_empty() || self.columns.len() == n_plates)
            && (self.drift_rates.is_empty() || self.drift_rates.len() == self.columns.len())
            && self.drift_rates.iter().flatten().all(|c| c.len() == n)
            && self.drift_rates.iter().all(|p| p.len() == 6)
            && (self.previous_rates.is_empty() || self.previous_rates.len() == self.columns.len())
            && self.previous_rates.iter().flatten().all(|c| c.len() == n)
            && self.previous_rates.iter().all(|p| p.len() == 6)
            && self.columns.iter().flatten().all(|c| c.len() == 4 * n)
            && self.columns.iter().all(|p| p.len() == 6)
            && self.interval > 0;
        let finite = self
            .columns
            .iter()
            .flatten()
            .flatten()
            .all(|v| v.is_finite());
        if fits && finite {
            Ok(())
        } else {
            Err(Error::BadState(
                "the plates' tangents in the state do not fit the spacecraft".into(),
            ))
        }
    }
}
