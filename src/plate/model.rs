//! The plate as a co-simulation slave, without any FMI type: `Plate::try_new(params)`, set the
//! hub motion, `do_step(h)`, read `outputs()`. The co-simulation core of `slave/` (under the
//! FMI 2 and FMI 3 layers) drives it.
//!
//! The plate keeps the input as it is given, in hub components at O (what `hub()` returns and
//! the FMU reads back), and its rates; the solver's state holds the motion in the plate frame,
//! which [`Mount::to_plate`] makes of the input at every internal step's end point
//! (hub_b(τ) = to_plate(hub + rates τ)). Root loads and the tip position go back to the hub
//! through the same [`Mount`]; the tip deflections stay along the plate normal b3.

use crate::error::{Error, Result};
use crate::groups::Groups;
use crate::linalg::{SparseLu, dot, sparse_dot};
use crate::plate::fem;
use crate::plate::hub::HubMotion;
use crate::plate::integrator::{FactorMemo, Scheme, State};
use crate::plate::loads::{self, RootLoads};
use crate::plate::mount::Mount;
use crate::plate::params::{Discretization, Params};
use crate::plate::plate_core::{PlateCore, check_deflection, for_each_internal_step};
use crate::plate::root_stress::RootStress;
use crate::plate::system::{Combination, System};
use serde::{Deserialize, Serialize};

/// What the plate reports after each step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Outputs {
    /// u3 at (R+L, 0), (R+L, +W/2), (R+L, -W/2) [m].
    pub tip_u3: f64,
    pub tip_u3_corner_pos: f64,
    pub tip_u3_corner_neg: f64,
    /// The deformed free-edge midpoint relative to O, hub components [m]:
    /// O_p + C (p_tip + u_tip), p_tip = (R+L, 0, 0), u_tip = (s, r, u3) there.
    pub tip_position: [f64; 3],
    /// Loads of the plate on the hub about O, hub components (rigid part included) and their
    /// rigid parts.
    pub root: RootLoads,
    /// Strain energy ½ qᵀ K q [J].
    pub strain_energy: f64,
    /// The root's bending moment, membrane force, strain and stress (plate frame).
    pub root_stress: RootStress,
}

/// The groups of outputs [`Plate::outputs_into`] computes: each one pass over the state.
impl Outputs {
    /// tip_u3, tip_u3_corner_pos, tip_u3_corner_neg: three products with q.
    pub const TIPS: Groups = Groups::one(0);
    /// tip_position: the tip's in-plane displacement and deflection, to the hub frame.
    pub const TIP_POSITION: Groups = Groups::one(1);
    /// root (total and rigid loads): the moments of q, q̇ and q̈; q̈ jumps with the inputs.
    pub const ROOT_LOADS: Groups = Groups::one(2);
    /// strain_energy: ½ qᵀ K q.
    pub const STRAIN_ENERGY: Groups = Groups::one(3);
    /// root_stress: the clamped rows' reactions at the root nodes; they read q̈, which jumps
    /// with the inputs.
    pub const ROOT_STRESS: Groups = Groups::one(4);
    pub const ALL: Groups = Groups::first(5);
}

/// Everything needed to continue a run exactly: it round-trips through serde.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Snapshot {
    pub params: Params,
    /// The solver state; its hub motion is in the plate frame.
    pub state: State,
    /// The input (hub components at O) the state was reached with.
    pub hub: HubMotion,
    /// Input rates, hub components (for interpolation inside a step).
    pub rates: HubMotion,
    /// The hub motion at which the effective matrix was factored (bit-identical replay).
    pub factor: FactorMemo,
    pub warned_deflection: bool,
}

pub struct Plate {
    params: Params,
    /// Its state's hub motion is the plate-frame one, `mount.to_plate(&hub)`.
    core: PlateCore,
    /// The input, hub components at O, and its rates.
    hub: HubMotion,
    rates: HubMotion,
    warned_deflection: bool,
    /// First natural frequency at rest [rad/s] (inverse iteration at construction).
    omega1: f64,
    warned_spin: bool,
    warnings: Vec<String>,
}

/// The lowest eigenvalue of K x = λ M x at rest, as sqrt(λ) [rad/s], by inverse iteration
/// with the sparse LU of K (a few solves: the first plate modes are well separated).
/// NaN if K cannot be factored (the warning is then never raised).
fn first_frequency_at_rest(sys: &System) -> f64 {
    let n = sys.n();
    let rest = HubMotion::default();
    let mut values = vec![0.0; sys.pattern().nnz()];
    sys.assemble_into(&rest, Combination::STIFFNESS, &mut values);
    let Ok(mut lu) = SparseLu::new(sys.pattern()) else {
        return f64::NAN;
    };
    if lu.refactor(&values).is_err() || n == 0 {
        return f64::NAN;
    }
    let mul = |op, x: &[f64]| {
        let mut y = vec![0.0; n];
        sys.mul_add_into(&rest, op, x, &mut y);
        y
    };
    let mut x = vec![1.0; n];
    let mut lambda = f64::NAN;
    for _ in 0..30 {
        let mut y = mul(Combination::MASS, &x);
        lu.solve_in_place(&mut y);
        let ky = mul(Combination::STIFFNESS, &y);
        let my = mul(Combination::MASS, &y);
        let (num, den) = (dot(&y, &ky), dot(&y, &my));
        if !(den > 0.0 && num.is_finite()) {
            return f64::NAN;
        }
        let next = num / den;
        let scale = den.sqrt();
        x = y.iter().map(|v| v / scale).collect();
        let converged = (next - lambda).abs() <= 1e-12 * next.abs();
        lambda = next;
        if converged {
            break;
        }
    }
    if lambda > 0.0 {
        lambda.sqrt()
    } else {
        f64::NAN
    }
}

impl Plate {
    /// Validates `params`, assembles the constant matrices once and starts at rest at t = 0
    /// with the hub at rest.
    pub fn try_new(params: &Params) -> Result<Self> {
        params.validate()?;
        let core = PlateCore::new(params, Scheme::new(params.spectral_radius))?;
        let omega1 = if params.dynamic_stiffening {
            f64::NAN // only the traditional model loses stability by spinning
        } else {
            first_frequency_at_rest(core.system())
        };
        Ok(Plate {
            params: params.clone(),
            core,
            hub: HubMotion::default(),
            rates: HubMotion::default(),
            warned_deflection: false,
            omega1,
            warned_spin: false,
            warnings: Vec::new(),
        })
    }

    pub fn params(&self) -> &Params {
        &self.params
    }

    pub fn system(&self) -> &System {
        self.core.system()
    }

    /// The solver state (its hub motion in the plate frame).
    pub fn state(&self) -> &State {
        self.core.state()
    }

    pub fn mount(&self) -> &Mount {
        self.core.mount()
    }

    /// The input (hub components) as the plate frame sees it, validated.
    fn plate_frame(&self, hub: &HubMotion) -> Result<HubMotion> {
        hub.validate()?;
        let hub_b = self.core.mount().to_plate(hub);
        hub_b.validate()?; // finite inputs whose transform overflows
        Ok(hub_b)
    }

    pub fn solver_stats(&self) -> crate::plate::integrator::Stats {
        self.core.solver_stats()
    }

    pub fn time(&self) -> f64 {
        self.core.state().t
    }

    /// Undeformed and at rest at time `t0` under hub motion `hub` (initial conditions). The run
    /// that follows is the same, bit for bit, as that of a new plate.
    pub fn start_at(&mut self, t0: f64, hub: HubMotion) -> Result<()> {
        self.start_with(t0, hub, false)
    }

    /// As [`Plate::start_at`], but in the steady deflection under the held hub motion `hub`
    /// (k q = f, at rest relative to the hub): a settled plate without a long damped run.
    pub fn start_steady_at(&mut self, t0: f64, hub: HubMotion) -> Result<()> {
        self.start_with(t0, hub, true)
    }

    fn start_with(&mut self, t0: f64, hub: HubMotion, steady: bool) -> Result<()> {
        let hub_b = self.plate_frame(&hub)?;
        if !t0.is_finite() {
            return Err(Error::InvalidStep(format!("start time {t0} is not finite")));
        }
        self.core.start_at(t0, hub_b, steady)?;
        self.hub = hub;
        self.rates = HubMotion::default();
        self.warned_deflection = false;
        self.warned_spin = false;
        self.check_spin();
        Ok(())
    }

    /// First natural frequency at rest [rad/s]; NaN for the present model (not computed).
    pub fn first_frequency_at_rest(&self) -> f64 {
        self.omega1
    }

    /// Once per run: the traditional model spun about an in-plane axis of the plate (b1, b2,
    /// whatever the mount) faster than its first natural frequency at rest is unstable
    /// (centrifugal softening without the dynamic-stiffness terms).
    fn check_spin(&mut self) {
        if self.warned_spin || !self.omega1.is_finite() {
            return;
        }
        let [w1, w2, _] = self.core.state().hub.omega; // plate frame
        let in_plane = w1.hypot(w2);
        if in_plane > self.omega1 {
            self.warned_spin = true;
            let components = if self.core.mount().is_identity() {
                "sqrt(omega_1^2 + omega_2^2)"
            } else {
                "about the plate axes b1, b2 (mount_yaw/pitch/roll applied)"
            };
            self.warnings.push(format!(
                "t = {:.6} s: in-plane spin rate {components} = {in_plane:.4} rad/s \
                 exceeds the first natural frequency at rest {:.4} rad/s; the traditional model \
                 (dynamic_stiffening = false) is unstable there and will diverge (set \
                 dynamic_stiffening = true)",
                self.core.state().t,
                self.omega1
            ));
        }
    }

    /// The hub motion now. The acceleration is made consistent with it, so outputs that feed
    /// through (root loads) reflect the new inputs at once.
    pub fn set_hub(&mut self, hub: HubMotion) -> Result<()> {
        let hub_b = self.plate_frame(&hub)?;
        if hub_b != self.core.state().hub {
            self.core.change_hub(&hub_b)?;
        }
        self.hub = hub;
        self.check_spin();
        Ok(())
    }

    /// The input, hub components at O, as it was set (and advanced by the rates).
    pub fn hub(&self) -> &HubMotion {
        &self.hub
    }

    /// Rates of the inputs (hub components): during the next steps the input is
    /// hub + rates · (τ - t).
    pub fn set_rates(&mut self, rates: HubMotion) -> Result<()> {
        rates.validate()?;
        self.rates = rates;
        Ok(())
    }

    /// Advances by `h` > 0 in equal internal steps no longer than `max_internal_step`.
    /// On failure the state of the start of the step is restored and an error returned.
    pub fn do_step(&mut self, h: f64) -> Result<()> {
        self.core.save();
        let (t0, hub0) = (self.core.state().t, self.hub);
        let result = for_each_internal_step(h, self.params.max_internal_step, |dt, tau| {
            // The end point transformed (a0_b is quadratic in ω: never transform a rate).
            let hub_b = self.plate_frame(&hub0.advanced(&self.rates, tau))?;
            self.core.step(dt, &hub_b)?;
            check_deflection(
                self.core.largest_tip(),
                self.core.length(),
                self.core.state().t,
                "generalized coordinates",
                &mut self.warned_deflection,
                &mut self.warnings,
            )
        });
        if let Err(e) = result {
            self.core.undo();
            return Err(e);
        }
        self.hub = hub0.advanced(&self.rates, h);
        self.core.set_time(t0 + h); // no accumulated round-off in the communication time
        self.check_spin(); // the hub may have been ramped past the limit
        Ok(())
    }

    /// Validity warnings raised since the last call (each raised once per run).
    pub fn take_warnings(&mut self) -> Vec<String> {
        std::mem::take(&mut self.warnings)
    }

    /// The deflection u3 at every node of the `n_elements_length × n_elements_width` mesh, as
    /// (x, y, u3) in the plate frame, nodes across the width first (the clamped root included,
    /// u3 = 0 there): the deformed plate to draw. For the modal discretizations (assumed modes,
    /// fe_modes) the nodes are points where their shapes are evaluated.
    pub fn nodal_deflection(&self) -> Vec<[f64; 3]> {
        let mesh = fem::mesh::Mesh::new(&self.params);
        let rows = &self.core.system().disc.node_rows;
        (0..=mesh.nx)
            .flat_map(|i| (0..=mesh.ny).map(move |j| (i, j)))
            .map(|(i, j)| {
                let u3 = sparse_dot(&rows[mesh.node(i, j)], &self.core.state().d);
                [mesh.x[i], mesh.y[j], u3]
            })
            .collect()
    }

    /// u3 at the four corners of every element, element (i, j) (i along the length from the
    /// root, j across the width from y = -W/2) at [(i n_y + j) 4 + c], corners counter-clockwise
    /// from (x_i, y_j): (x_i, y_j), (x_i+1, y_j), (x_i+1, y_j+1), (x_i, y_j+1). A node shared by
    /// elements appears once per element: each element is a quadrilateral to draw as it is.
    /// The `deflection_u3` array output of FMI 3.0, whose dimensions are the structural
    /// parameters n_elements_length and n_elements_width (and 4).
    pub fn corner_deflections_into(&self, out: &mut Vec<f64>) {
        let mesh = fem::mesh::Mesh::new(&self.params);
        let rows = &self.core.system().disc.node_rows;
        let u3 = |(i, j)| sparse_dot(&rows[mesh.node(i, j)], &self.core.state().d);
        out.clear();
        for ex in 0..mesh.nx {
            for ey in 0..mesh.ny {
                out.extend(mesh.element_nodes(ex, ey).map(u3));
            }
        }
    }

    pub fn outputs(&self) -> Outputs {
        self.outputs_of(self.core.state())
    }

    /// The outputs of `groups` ([`Outputs::TIPS`], ...) at the current state into their fields
    /// of `out`; the other fields are left as they are. Each field is what [`Plate::outputs`]
    /// reports, bit for bit.
    pub fn outputs_into(&self, groups: Groups, out: &mut Outputs) {
        self.outputs_of_into(self.core.state(), groups, out);
    }

    /// The outputs of this plate in the state `st` (its hub motion in the plate frame), any
    /// state: what [`Plate::outputs`] reports for its own.
    pub fn outputs_of(&self, st: &State) -> Outputs {
        let mut out = Outputs::default();
        self.outputs_of_into(st, Outputs::ALL, &mut out);
        out
    }

    fn outputs_of_into(&self, st: &State, groups: Groups, out: &mut Outputs) {
        if groups.meets(Outputs::TIPS) {
            [out.tip_u3, out.tip_u3_corner_pos, out.tip_u3_corner_neg] =
                self.core.tip_deflections(st);
        }
        if groups.meets(Outputs::TIP_POSITION) {
            out.tip_position = self.tip_position(st);
        }
        if groups.meets(Outputs::ROOT_LOADS) {
            let sys = self.core.system();
            out.root = self.core.mount().loads_to_hub(&loads::inertial(sys, st));
        }
        if groups.meets(Outputs::STRAIN_ENERGY) {
            out.strain_energy = self.core.system().strain_energy(&st.d);
        }
        if groups.meets(Outputs::ROOT_STRESS) {
            let sys = self.core.system();
            out.root_stress = sys.disc.root.stress(sys, st);
        }
    }

    /// The bending moment per unit width m_x [N·m/m] at the root nodes (y from −W/2 to W/2),
    /// as the two root corners of every root element, element j across the width from
    /// y = −W/2 at [2 j] (y_j) and [2 j + 1] (y_j+1): the `root_edge_moment` array output of
    /// FMI 3.0 (dimensions n_elements_width and 2), shared nodes once per element as
    /// `deflection_u3` has them.
    pub fn root_edge_moment_into(&self, out: &mut Vec<f64>) {
        let (sys, st) = (self.core.system(), self.core.state());
        sys.disc.root.moments_into(sys, st, out);
        // The n + 1 nodes spread in place to n pairs, from the last (a pair's slots lie past
        // the nodes it reads).
        let elements = out.len().saturating_sub(1);
        out.resize(2 * elements, 0.0);
        for j in (0..elements).rev() {
            out[2 * j + 1] = out[j + 1];
            out[2 * j] = out[j];
        }
    }

    /// The deformed free-edge midpoint relative to O, hub components.
    fn tip_position(&self, st: &State) -> [f64; 3] {
        let disc = &self.core.system().disc;
        let tip_u3 = dot(&disc.tip_rows[0], &st.d);
        let [tip_s, tip_r] = disc.tip_in_plane_rows.each_ref().map(|r| dot(r, &st.d));
        let tip_b = [self.params.free_edge_x() + tip_s, tip_r, tip_u3];
        self.core.mount().point_to_hub(&tip_b)
    }

    /// The derivative of the outputs along the change `direction` of the input (hub
    /// components at O) at the current state, exactly: q and q̇ stay, q̈ jumps with the input
    /// as [`Plate::set_hub`] makes it (`GeneralizedAlpha::acceleration_tangent_into`). The tip
    /// deflections, the tip position and the strain energy are functions of q alone (zero).
    /// The root loads are quadratic in ω and affine in dω and a0 at a given state
    /// ([`loads::inertial_tangent`]); the mount's chain rule takes the direction to the plate
    /// frame ([`Mount::tangent_to_plate`]) and the loads back ([`Mount::loads_to_hub`] is
    /// linear in the loads). The root stress is the clamp reactions' (linear in q̈ and the hub
    /// terms) through |·| and the maximum over the root nodes
    /// ([`crate::plate::root_stress::RootRows::stress_tangent`]).
    pub fn output_derivative(&mut self, direction: &HubMotion) -> Result<Outputs> {
        direction.validate()?;
        let direction_b = self.core.mount().tangent_to_plate(&self.hub, direction);
        let mut accel = vec![0.0; self.core.system().n()];
        self.core
            .acceleration_tangent_into(&direction_b, &mut accel);
        let (sys, st) = (self.core.system(), self.core.state());
        let loads = loads::inertial_tangent(sys, st, &direction_b, &accel);
        let root_stress = sys.disc.root.stress_tangent(sys, st, &direction_b, &accel);
        Ok(Outputs {
            tip_u3: 0.0,
            tip_u3_corner_pos: 0.0,
            tip_u3_corner_neg: 0.0,
            tip_position: [0.0; 3],
            root: self.core.mount().loads_to_hub(&loads),
            strain_energy: 0.0,
            root_stress,
        })
    }

    /// ∂(outputs)/∂(inputs) at the current state: entry k is the derivative along input k
    /// (the order of [`HubMotion::as_array`]: omega_1..3, domega_1..3, accel_1..3).
    pub fn output_jacobian(&mut self) -> Result<[Outputs; 9]> {
        let mut columns = [Outputs::default(); 9];
        for (k, column) in columns.iter_mut().enumerate() {
            let mut unit = [0.0; 9];
            unit[k] = 1.0;
            *column = self.output_derivative(&HubMotion::from_array(&unit))?;
        }
        Ok(columns)
    }

    pub fn snapshot(&self) -> Snapshot {
        Snapshot {
            params: self.params.clone(),
            state: self.core.state().clone(),
            hub: self.hub,
            rates: self.rates,
            factor: self.core.memo(),
            warned_deflection: self.warned_deflection,
        }
    }

    /// Whether a plate of `params` can hold a state of `n` generalized coordinates, told
    /// without building it (a cheap guard before rebuilding a plate for a saved state: a
    /// corrupt state naming a large mesh would otherwise cost its whole assembly first).
    pub fn holds_coordinates(params: &Params, n: usize) -> bool {
        if params.validate().is_err() {
            return false; // and the mesh sizes below are not to be trusted
        }
        let mesh = || fem::mesh::Mesh::new(params).n_free();
        match params.discretization {
            Discretization::FiniteElements => n == mesh(),
            // The modes plus at most the nine static-correction vectors.
            Discretization::FeModes => {
                let modes = params.n_modes.max(0) as usize;
                (modes..=modes + 9).contains(&n) && n <= mesh()
            }
            Discretization::AssumedModes => true, // at most a few dozen: cheap to build
        }
    }

    /// Continues from `snap`, which must come from a plate with the same parameters.
    pub fn restore(&mut self, snap: &Snapshot) -> Result<()> {
        if snap.params != self.params {
            return Err(Error::BadState(
                "the state was saved with other parameters".into(),
            ));
        }
        self.core.check_saved(&snap.state, &snap.factor)?;
        if [&snap.hub, &snap.rates]
            .iter()
            .any(|h| h.validate().is_err())
        {
            return Err(Error::BadState("state holds non-finite inputs".into()));
        }
        if self.core.mount().to_plate(&snap.hub) != snap.state.hub {
            return Err(Error::BadState(
                "the state's plate-frame hub motion is not its input's".into(),
            ));
        }
        self.core.restore(&snap.state, &snap.factor)?;
        self.hub = snap.hub;
        self.rates = snap.rates;
        self.warned_deflection = snap.warned_deflection;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The final state of 1 s from rest at a spin of 20 rad/s about a2 that grows at 0.05 rad/s².
    fn slow_spin_up_from_start(plate: &mut Plate) -> State {
        plate.start_at(0.0, HubMotion::spin(1, 20.0)).unwrap();
        let rates = HubMotion {
            omega: [0.0, 0.05, 0.0],
            ..Default::default()
        };
        plate.set_rates(rates).unwrap();
        plate.do_step(1.0).unwrap();
        plate.state().clone()
    }

    /// Every discretization: the nodes at the tip hold the tip outputs (the same rows), the
    /// root nodes are clamped, and the element corners are the nodes in the documented order.
    #[test]
    fn nodal_deflections_hold_the_tip_outputs_and_a_clamped_root() {
        let fe = Params::default();
        let reduced = Params {
            discretization: Discretization::FeModes,
            ..fe.clone()
        };
        for p in [fe, reduced, Params::assumed_modes(4, 3)] {
            let mut plate = Plate::try_new(&p).unwrap();
            slow_spin_up_from_start(&mut plate);
            let nodes = plate.nodal_deflection();
            let (nx, ny) = (p.n_elements_length as usize, p.n_elements_width as usize);
            assert_eq!(nodes.len(), (nx + 1) * (ny + 1));
            let at = |x: f64, y: f64| {
                nodes
                    .iter()
                    .find(|n| (n[0] - x).abs() < 1e-12 && (n[1] - y).abs() < 1e-12)
                    .unwrap()[2]
            };
            let (tip, half) = (p.hub_radius + p.length, 0.5 * p.width);
            let o = plate.outputs();
            let close = |a: f64, b: f64| (a - b).abs() <= 1e-14 * b.abs();
            assert!(o.tip_u3.abs() > 0.0, "{:?}", p.discretization);
            assert!(close(at(tip, 0.0), o.tip_u3));
            assert!(close(at(tip, half), o.tip_u3_corner_pos));
            assert!(close(at(tip, -half), o.tip_u3_corner_neg));
            assert!(
                nodes
                    .iter()
                    .filter(|n| n[0] == p.hub_radius)
                    .all(|n| n[2].abs() <= 1e-12 * o.tip_u3.abs()),
                "{:?}: the root moved",
                p.discretization
            );
            let mut corners = Vec::new();
            plate.corner_deflections_into(&mut corners);
            assert_eq!(corners.len(), 4 * nx * ny);
            let node = |i: usize, j: usize| nodes[i * (ny + 1) + j][2];
            for (e, quad) in corners.chunks_exact(4).enumerate() {
                let (i, j) = (e / ny, e % ny);
                let expected = [
                    node(i, j),
                    node(i + 1, j),
                    node(i + 1, j + 1),
                    node(i, j + 1),
                ];
                assert_eq!(quad, expected, "element ({i}, {j})");
            }
            assert_eq!(corners[4 * (nx * ny - 1) + 2], at(tip, half));
        }
    }

    #[test]
    fn the_coordinates_a_plate_holds_are_told_without_building_it() {
        let p = Params::default();
        let n = Plate::try_new(&p).unwrap().system().n();
        assert!(Plate::holds_coordinates(&p, n));
        assert!(!Plate::holds_coordinates(&p, n + 5));
        let reduced = Params {
            discretization: Discretization::FeModes,
            ..p.clone()
        };
        let r = Plate::try_new(&reduced).unwrap().system().n();
        assert!(Plate::holds_coordinates(&reduced, r) && !Plate::holds_coordinates(&reduced, n));
        let huge = Params {
            n_elements_length: 200,
            n_elements_width: 100,
            ..p.clone()
        };
        assert!(
            !Plate::holds_coordinates(&huge, n),
            "told at once, not built"
        );
        let invalid = Params {
            n_elements_length: -3,
            ..p
        };
        assert!(!Plate::holds_coordinates(&invalid, n));
    }

    #[test]
    fn a_restart_replays_a_fresh_plate_bit_for_bit() {
        let p = Params::default();
        let fresh = slow_spin_up_from_start(&mut Plate::try_new(&p).unwrap());
        let mut reused = Plate::try_new(&p).unwrap();
        slow_spin_up_from_start(&mut reused);
        // Restarted with factors of a nearby hub motion, the end of the first run, in the solver.
        assert!(slow_spin_up_from_start(&mut reused) == fresh);
    }
}
