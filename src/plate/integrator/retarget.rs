//! Moving the end of a step just taken to another hub motion, without taking it again.
//!
//! FlexSpacecraft's Newton iteration asks for the same step of a plate towards several hub
//! motions at its end (the hub's accelerations are the unknowns). The step's equation
//! S(u₊) Δ = b(u₊) changes with the end motion u₊ only through the hub terms, so from the
//! solution Δ₀ at u₀ the one at u₁ is Δ₀ + δ with
//!
//!   S(u₁) δ = b(u₁) − S(u₁) Δ₀ = Δf − Δc v₊ − Δk d₊ − ΔG ê,
//!
//! (v₊, d₊ the end state at u₀, ê = e* + g Δ₀ the gyroscopic excess, Δ the changes from u₀ to
//! u₁; the base solve's own residual, below the refinement tolerance, is left as it was). The
//! right-hand side takes one pass over the hub terms, as an input jump does, and δ is solved
//! on the kept factors and refined to [`SOLVE_TOL`] of Δ (not of δ): the accuracy a full step
//! would have, at the cost of one or two solves instead of a step.

use super::{GeneralizedAlpha, SOLVE_TOL, Scheme, State, norm_inf};
use crate::error::{Error, Result};
use crate::plate::hub::HubMotion;
use crate::plate::system::{Combination, System};

/// What a step leaves for [`GeneralizedAlpha::retarget`]: its length, the gyroscopic weight
/// g of its S, its Δ and the gyroscopic excess ê = e* + g Δ.
#[derive(Clone, Debug, Default)]
pub struct StepEnd {
    h: f64,
    weight: f64,
    delta: Vec<f64>,
    excess: Vec<f64>,
    /// Whether `excess` holds ê (the step had no gyroscopic term: trapezoidal or no spin).
    excess_known: bool,
}

impl GeneralizedAlpha {
    /// Records in `end` what [`GeneralizedAlpha::retarget`] needs of the step just taken.
    pub fn keep_end(&self, end: &mut StepEnd) {
        end.h = self.last_h;
        end.weight = self.gyroscopic_weight(self.last_h, self.last_h_prev);
        end.delta.clone_from(&self.change);
        end.excess_known = self.last_gyroscopic;
        if end.excess_known {
            end.excess.clone_from(&self.gyro_excess);
        }
    }

    /// g = h (w₁β − (1 − α_f)γ)/(1 − α_f), the gyroscopic weight in S (0 at ρ∞ = 1).
    pub(super) fn gyroscopic_weight(&self, h: f64, h_prev: f64) -> f64 {
        let Scheme {
            alpha_f,
            gamma,
            beta,
            ..
        } = self.scheme;
        if self.scheme.is_trapezoidal() {
            return 0.0;
        }
        let (w1, _) = self.scheme.gyroscopic(h, h_prev);
        h * (w1 * beta - (1.0 - alpha_f) * gamma) / (1.0 - alpha_f)
    }

    /// Moves `st`, the end of a step from `start` recorded in `end`, to the end motion `hub`:
    /// the state the step from `start` to `hub` would have reached, within the solve
    /// tolerance (module docs). `end` follows.
    pub fn retarget(
        &mut self,
        sys: &System,
        start: &State,
        st: &mut State,
        end: &mut StepEnd,
        hub: &HubMotion,
    ) -> Result<()> {
        if st.hub == *hub {
            return Ok(());
        }
        let gyroscopic = !self.scheme.is_trapezoidal();
        if gyroscopic && !end.excess_known {
            // G₀ = 0 (no spin at u₀), so ê did not enter the step; it is e* + g Δ₀.
            end.excess.resize(st.d.len(), 0.0);
            self.excess_into(start, end.h, &mut end.excess);
            for (e, d) in end.excess.iter_mut().zip(&end.delta) {
                *e += end.weight * d;
            }
            end.excess_known = true;
        }
        let (new, old) = (hub.terms(), st.hub.terms());
        let back = old.minus(&new);
        // −ΔG is the hub part of −Δc: the damping change acts on v₊ + ê.
        let (dc, dk) = (
            sys.coefficient_change(&back, Combination::DAMPING),
            sys.coefficient_change(&back, Combination::STIFFNESS),
        );
        // v₊ + ê in the predictor's buffer (free once the step is taken).
        self.v_pred.clone_from(&st.v);
        if gyroscopic {
            for (v, e) in self.v_pred.iter_mut().zip(&end.excess) {
                *v += e;
            }
        }
        sys.load_of_into(&new.minus(&old), &mut self.rhs);
        sys.mul_add_sums_into(
            &[dc, dk],
            [&self.v_pred, &st.d],
            &mut self.rhs,
            &mut self.combined,
        );
        let mut delta = std::mem::take(&mut self.correction_total);
        delta.resize(st.d.len(), 0.0);
        let solved = self.solve_change(sys, hub, end, &mut delta, norm_inf(&st.a));
        self.correction_total = delta;
        solved?;
        let delta = &self.correction_total;
        let Scheme { gamma, beta, .. } = self.scheme;
        let (h_gamma, hh_beta, mu) = (
            gamma * end.h,
            beta * end.h * end.h,
            self.scheme.mass_weight(),
        );
        for i in 0..st.d.len() {
            st.d[i] += hh_beta * delta[i];
            st.v[i] += h_gamma * delta[i];
            st.a_alpha[i] += delta[i];
            st.a[i] += mu * delta[i];
            end.delta[i] += delta[i];
        }
        if gyroscopic {
            // m q̈₊ gains G₁ ê₁ − G₀ ê₀, ê₁ = ê₀ + g δ.
            let (g1, minus_g0) = (
                sys.gyroscopic_coefficients(hub),
                sys.gyroscopic_coefficients(&st.hub).map(|c| -c),
            );
            self.d_pred.clone_from(&end.excess); // ê₀, in the other predictor's buffer
            for (e, d) in end.excess.iter_mut().zip(delta) {
                *e += end.weight * d;
            }
            self.product.fill(0.0);
            sys.mul_add_sums_into(
                &[g1, minus_g0],
                [&end.excess, &self.d_pred],
                &mut self.product,
                &mut self.combined,
            );
            self.mass.solve_in_place(&mut self.product);
            for (a, p) in st.a.iter_mut().zip(&self.product) {
                *a += p;
            }
        }
        st.hub = *hub;
        if st.a.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(Error::Singular(
                "a plate's step did not stay finite under the hub's correction".into(),
            ))
        }
    }

    /// δ = S(hub, h)⁻¹ rhs on the kept factors, refined to the tolerance of the whole Δ
    /// (`floor_scale`: |q̈|, for the round-off floor).
    fn solve_change(
        &mut self,
        sys: &System,
        hub: &HubMotion,
        end: &StepEnd,
        x: &mut [f64],
        floor_scale: f64,
    ) -> Result<()> {
        let current = self.target(hub, end.h, end.weight);
        if self.memo.reference.is_none() {
            self.factor_at(sys, current)?;
        }
        x.copy_from_slice(&self.rhs);
        self.effective.solve_in_place(sys, x);
        let reference = self.memo.reference.expect("factored above");
        let absolute = SOLVE_TOL * norm_inf(&end.delta);
        if self
            .refine_to(sys, &reference, &current, x, floor_scale, absolute)
            .is_none()
        {
            self.factor_at(sys, current)?;
            x.copy_from_slice(&self.rhs);
            self.effective.solve_in_place(sys, x);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::{moving_state, system};
    use super::*;
    use crate::linalg::dot;

    /// The largest difference of (d, v, a) between `a` and `b`, relative to each field's size.
    fn worst(a: &State, b: &State) -> f64 {
        [
            (&a.d, &b.d),
            (&a.v, &b.v),
            (&a.a, &b.a),
            (&a.a_alpha, &b.a_alpha),
        ]
        .iter()
        .map(|(x, y)| {
            let diff: Vec<f64> = x.iter().zip(y.iter()).map(|(p, q)| p - q).collect();
            norm_inf(&diff) / norm_inf(y)
        })
        .fold(0.0, f64::max)
    }

    #[test]
    fn a_retargeted_step_is_the_step_taken_to_its_new_end() {
        // From a moving state, a step to u₀ moved to u₁ against a fresh solver's step to u₁,
        // for ρ∞ = 0.7 (gyroscopic excess) and 1, from a spinning end and from one without
        // spin (where the excess is formed afterwards), twice in a row. Agreement to the
        // solve tolerance, far below the change the move makes.
        let sys = system();
        let start_hub = HubMotion {
            omega: [0.2, 3.0, -0.4],
            domega: [0.1, 2.0, 0.3],
            accel: [0.5, -0.1, 0.2],
        };
        let spinning = HubMotion {
            omega: [0.25, 3.02, -0.41],
            domega: [0.12, 1.9, 0.31],
            accel: [0.52, -0.1, 0.19],
        };
        let still = HubMotion {
            omega: [0.0; 3],
            ..spinning
        };
        let targets = [
            HubMotion {
                omega: [0.26, 3.05, -0.40],
                domega: [0.15, 2.2, 0.28],
                accel: [0.5, -0.08, 0.22],
            },
            HubMotion {
                omega: [0.24, 3.04, -0.42],
                domega: [0.11, 2.1, 0.33],
                accel: [0.49, -0.11, 0.2],
            },
        ];
        for rho in [0.7, 1.0] {
            for first in [spinning, still] {
                let mut solver = GeneralizedAlpha::new(&sys, Scheme::new(rho)).unwrap();
                let mut start = moving_state(&sys, &mut solver, start_hub);
                start.h_prev = 0.01;
                start.d_prev = start.d.iter().map(|d| 0.99 * d).collect();
                let mut end = StepEnd::default();
                let mut moved = start.clone();
                solver.step(&sys, &mut moved, 0.01, &first).unwrap();
                solver.keep_end(&mut end);
                for target in &targets {
                    let before = moved.clone();
                    solver
                        .retarget(&sys, &start, &mut moved, &mut end, target)
                        .unwrap();
                    let mut fresh_solver = GeneralizedAlpha::new(&sys, Scheme::new(rho)).unwrap();
                    let mut fresh = start.clone();
                    fresh_solver.step(&sys, &mut fresh, 0.01, target).unwrap();
                    let (error, change) = (worst(&moved, &fresh), worst(&before, &fresh));
                    assert!(
                        error < 1e-6 && error < 1e-3 * change,
                        "rho {rho}, from {:?}: error {error:e}, change {change:e}",
                        first.omega
                    );
                    assert_eq!(moved.hub, *target);
                    assert!(dot(&moved.d, &moved.d) > 0.0);
                }
            }
        }
    }
}
