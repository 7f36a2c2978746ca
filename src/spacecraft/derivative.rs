//! The instant's tangent: how the hub's and the plates' accelerations, and the outputs that
//! feed through, respond to the inputs at the current state (docs/SPACECRAFT.md, "The
//! instant's tangent").
//!
//! At a given state (every plate's q, q̇, the hub's v, ω) the hub's residual is affine in its
//! accelerations y = (v̇, dω) and in the inputs: each plate's consistent acceleration solves
//! m q̈ = f − c q̇ − k q, whose hub terms are linear in (dω, a0) at a given ω, and its loads on
//! the hub are affine in (q̈, dω, α). So
//!
//!   R(y, u) = A y − (F, τ − ω × h_w) + R₀,   A = diag(m_h I, J_h) − Σ_k L_k,
//!
//! with L_k the tangent of plate k's loads on the hub (about O) along the six unit hub
//! accelerations, through its acceleration's response (one mass solve each). A is the input
//! jump's exact Newton Jacobian, and dy = A⁻¹ (dF, dτ − ω × dh_w) the exact derivative of the
//! accelerations; the plates' loads follow as Σ_k L_k dy.

use super::attitude::rotate;
use super::kinetics::{FrameMotion, Kinetics};
use super::params::MAX_PLATES;
use super::wing::Wing;
use super::{ExternalLoads, Spacecraft, SpacecraftOutputs};
use crate::error::{Error, Result};
use crate::linalg::cross;
use crate::plate::HubMotion;
use nalgebra::{Matrix3, Matrix6, Vector6};

impl Wing {
    /// L: the tangent of this plate's loads on the hub (force, then moment about O; hub
    /// components) along each unit hub acceleration (v̇_1..3, then dω_1..3) at the state, the
    /// hub's motion `hub` there (a components). Exact: the acceleration's tangent by a mass
    /// solve, the loads' by their linear part.
    fn load_tangent(&mut self, hub: &HubMotion) -> Matrix6<f64> {
        let state_kinetics = self.kinetics_of(false);
        let n = self.core.system().n();
        let mut scratch = self.inertia.scratch(n);
        let (rest, mut accel) = (vec![0.0; n], vec![0.0; n]);
        let mut tangent = Matrix6::zeros();
        for k in 0..6 {
            let mut unit = HubMotion::default();
            if k < 3 {
                unit.accel[k] = 1.0; // a0 = v̇ + ω × v: δa0 = δv̇ at a given v, ω
            } else {
                unit.domega[k - 3] = 1.0;
            }
            let unit_b = self.core.mount().tangent_to_plate(hub, &unit);
            self.core.acceleration_tangent_into(&unit_b, &mut accel);
            // Ü and ḣ are linear in q̈ at a given q, and hold no q̇ term where q̇ = 0: the
            // kinetics at (q, 0, δq̈) give their tangents (the factors of q kept after the
            // first direction).
            let st = self.core.state();
            let t = self.inertia.kinetics(
                self.core.system(),
                &mut scratch,
                [&st.d, &rest, &accel],
                k > 0,
            );
            // The loads' linear part in (q̈, dω, α): the loads of the state's mass, first
            // moment and inertia with the rates, ω and the velocity-dependent terms zero.
            let linear = Kinetics {
                mass: state_kinetics.mass,
                first_moment: state_kinetics.first_moment,
                inertia: state_kinetics.inertia,
                first_moment_accel: t.first_moment_accel,
                relative_momentum_rate: t.relative_momentum_rate,
                ..Default::default()
            };
            let frame = FrameMotion {
                domega: unit_b.domega,
                accel: unit_b.accel,
                ..Default::default()
            };
            let (f, m) = linear.loads(&frame);
            let (fa, ma) = self.core.mount().wrench_to_hub(&f, &m);
            tangent.set_column(k, &Vector6::from_iterator(fa.into_iter().chain(ma)));
        }
        tangent
    }
}

impl Spacecraft {
    /// Each plate's load tangent L_k (the first `n_plates`) at the current state.
    fn load_tangents(&mut self) -> [Matrix6<f64>; MAX_PLATES as usize] {
        let motion = self.hub.motion();
        let mut tangents = [Matrix6::zeros(); MAX_PLATES as usize];
        for (t, wing) in tangents.iter_mut().zip(&mut self.wings) {
            *t = wing.load_tangent(&motion);
        }
        tangents
    }

    /// Each plate's load tangent L_k (the first `n_plates`) and A⁻¹, A = diag(m_h I, J_h) −
    /// Σ_k L_k, at the current state.
    fn instant_tangent(&mut self) -> Result<([Matrix6<f64>; MAX_PLATES as usize], Matrix6<f64>)> {
        let tangents = self.load_tangents();
        let mut a = Matrix6::zeros();
        a.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(Matrix3::identity() * self.params.hub_mass));
        let j = &self.params.hub_inertia;
        a.fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&Matrix3::from_fn(|r, c| j[r][c]));
        let a = tangents[..self.wings.len()].iter().fold(a, |a, l| a - l);
        let inverse = a
            .try_inverse()
            .ok_or_else(|| Error::Singular("the hub's jump Jacobian is singular".into()))?;
        Ok((tangents, inverse))
    }

    /// The inverse of the exact Jacobian ∂R/∂y of the hub's equations at an input jump from
    /// the current state (the module docs' A).
    pub(super) fn jump_jacobian_inverse(&mut self) -> Result<Matrix6<f64>> {
        Ok(self.instant_tangent()?.1)
    }

    /// The derivative of the outputs along the change `direction` of the inputs at the current
    /// state, exactly (module docs): the accelerations and the plates' loads jump with the
    /// inputs; the angular momentum carries the wheels' momentum (rotated to e components);
    /// the rates, attitude, position, velocity, tips, linear momentum and energies are
    /// functions of the state alone (zero). The jump Jacobian it makes is kept for the input
    /// jumps that follow (a master solving a loop sets inputs at this state next): their
    /// Newton then ends after one correction, at round-off.
    pub fn output_derivative(&mut self, direction: &ExternalLoads) -> Result<SpacecraftOutputs> {
        direction.validate()?;
        let (tangents, inverse) = self.instant_tangent()?;
        self.jacobian_inverse[1] = Some(inverse);
        let gyroscopic = cross(&self.hub.omega, &direction.wheel_momentum);
        let b = Vector6::from_iterator(
            (0..3)
                .map(|i| direction.force[i])
                .chain((0..3).map(|i| direction.torque[i] - gyroscopic[i])),
        );
        let dy = inverse * b;
        let three = |v: &Vector6<f64>, k: usize| [v[k], v[k + 1], v[k + 2]];
        let mut out = SpacecraftOutputs {
            domega: three(&dy, 3),
            accel: three(&dy, 0),
            angular_momentum: rotate(&self.hub.pose.quaternion, &direction.wheel_momentum),
            ..Default::default()
        };
        // Each plate's loads L_k dy (their sum is the plates' loads) and its root stress along
        // the hub accelerations' change dy (the clamp's reactions read q̈).
        let motion = self.hub.motion();
        let change = HubMotion {
            accel: three(&dy, 0),
            domega: three(&dy, 3),
            ..Default::default()
        };
        let mut plates = Vector6::zeros();
        for (k, (wing, l)) in self.wings.iter_mut().zip(&tangents).enumerate() {
            let loads = l * dy;
            plates += loads;
            (out.plate_force[k], out.plate_moment[k]) = (three(&loads, 0), three(&loads, 3));
            let change_b = wing.core.mount().tangent_to_plate(&motion, &change);
            let mut accel = vec![0.0; wing.core.system().n()];
            wing.core.acceleration_tangent_into(&change_b, &mut accel);
            let sys = wing.core.system();
            let stress = sys
                .disc
                .root
                .stress_tangent(sys, wing.core.state(), &change_b, &accel);
            (out.root_stress_max[k], out.root_strain_max[k]) =
                (stress.stress_max, stress.strain_max);
        }
        (out.plates_force, out.plates_moment) = (three(&plates, 0), three(&plates, 3));
        Ok(out)
    }
}
