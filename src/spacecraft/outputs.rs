//! FlexSpacecraft's outputs by group ([`crate::groups`]): the hub's state (copies), the plates'
//! tip deflections, the plates' loads on the hub, and the momenta and energies. The last two
//! are made of each plate's second-order kinetics: the last Newton evaluation's, which the
//! accepted state keeps, or (after a start or a restore) computed once when both are asked for.

use super::attitude::rotate;
use super::kinetics::{FrameMotion, Kinetics, mat_vec};
use super::params::MAX_PLATES;
use super::{Spacecraft, SpacecraftOutputs};
use crate::groups::Groups;
use crate::linalg::cross;
use crate::linalg::dot;

/// The groups of outputs [`Spacecraft::outputs_into`] computes.
impl SpacecraftOutputs {
    /// omega, domega, accel, quaternion, position, velocity: the hub's state.
    pub const MOTION: Groups = Groups::one(0);
    /// tip_u3, tip_u3_corner_pos, tip_u3_corner_neg: three products with q a plate.
    pub const TIPS: Groups = Groups::one(1);
    /// plates_force, plates_moment and each plate's: the plates' kinetics; they jump with the
    /// inputs.
    pub const PLATE_LOADS: Groups = Groups::one(2);
    /// angular_momentum, linear_momentum, kinetic_energy, strain_energy, total_energy.
    pub const MOMENTA: Groups = Groups::one(3);
    /// root_stress_max, root_strain_max of each plate: its clamp's reactions, which read q̈
    /// (it jumps with the inputs).
    pub const ROOT_STRESS: Groups = Groups::one(4);
    pub const ALL: Groups = Groups::first(5);
}

/// Each plate's frame motion and kinetics at the current state (the first `n_plates`).
type WingKinetics = [(FrameMotion, Kinetics); MAX_PLATES as usize];

impl Spacecraft {
    /// Every output at the current state.
    pub fn outputs(&self) -> SpacecraftOutputs {
        let mut out = SpacecraftOutputs::default();
        self.outputs_into(SpacecraftOutputs::ALL, &mut out);
        out
    }

    /// The outputs of `groups` ([`SpacecraftOutputs::MOTION`], ...) at the current state into
    /// their fields of `out`; the other fields are left as they are. Each field is what
    /// [`Spacecraft::outputs`] reports, bit for bit.
    pub fn outputs_into(&self, groups: Groups, out: &mut SpacecraftOutputs) {
        if groups.meets(SpacecraftOutputs::MOTION) {
            self.motion_into(out);
        }
        if groups.meets(SpacecraftOutputs::TIPS) {
            self.tips_into(out);
        }
        if groups.meets(SpacecraftOutputs::PLATE_LOADS | SpacecraftOutputs::MOMENTA) {
            let all = self.wing_kinetics(groups.meets(SpacecraftOutputs::MOMENTA));
            let kinetics = &all[..self.wings.len()];
            if groups.meets(SpacecraftOutputs::PLATE_LOADS) {
                self.plate_loads_into(kinetics, out);
            }
            if groups.meets(SpacecraftOutputs::MOMENTA) {
                self.momenta_into(kinetics, out);
            }
        }
        if groups.meets(SpacecraftOutputs::ROOT_STRESS) {
            self.root_stress_into(out);
        }
    }

    fn motion_into(&self, out: &mut SpacecraftOutputs) {
        let hub = &self.hub;
        let q = &hub.pose.quaternion;
        out.omega = hub.omega;
        out.domega = hub.domega;
        out.accel = hub.motion().accel;
        out.quaternion = *q;
        out.position = hub.pose.position;
        out.velocity = rotate(q, &hub.velocity);
    }

    /// The plates beyond `n_plates` read 0.
    fn tips_into(&self, out: &mut SpacecraftOutputs) {
        out.tip_u3 = [0.0; MAX_PLATES as usize];
        out.tip_u3_corner_pos = [0.0; MAX_PLATES as usize];
        out.tip_u3_corner_neg = [0.0; MAX_PLATES as usize];
        for (k, wing) in self.wings.iter().enumerate() {
            [
                out.tip_u3[k],
                out.tip_u3_corner_pos[k],
                out.tip_u3_corner_neg[k],
            ] = wing.core.tip_deflections(wing.core.state());
        }
    }

    /// Each plate's root stress and strain, as FlexPlate reports them; 0 beyond `n_plates`.
    fn root_stress_into(&self, out: &mut SpacecraftOutputs) {
        out.root_stress_max = [0.0; MAX_PLATES as usize];
        out.root_strain_max = [0.0; MAX_PLATES as usize];
        for (k, wing) in self.wings.iter().enumerate() {
            let (sys, st) = (wing.core.system(), wing.core.state());
            let s = sys.disc.root.stress(sys, st);
            (out.root_stress_max[k], out.root_strain_max[k]) = (s.stress_max, s.strain_max);
        }
    }

    /// `with_energy`: with the plates' relative kinetic energy (only the momenta group
    /// reports it).
    fn wing_kinetics(&self, with_energy: bool) -> WingKinetics {
        let motion = self.hub.motion();
        let mut all = WingKinetics::default();
        for (k, wing) in all.iter_mut().zip(&self.wings) {
            let motion_b = wing.core.mount().to_plate(&motion);
            *k = (
                wing.frame(&self.hub, &motion_b),
                wing.kinetics_of(with_energy),
            );
        }
        all
    }

    fn plate_loads_into(&self, kinetics: &[(FrameMotion, Kinetics)], out: &mut SpacecraftOutputs) {
        let (mut force, mut moment) = ([0.0; 3], [0.0; 3]);
        out.plate_force = [[0.0; 3]; MAX_PLATES as usize];
        out.plate_moment = [[0.0; 3]; MAX_PLATES as usize];
        for (k, (wing, (frame, kin))) in self.wings.iter().zip(kinetics).enumerate() {
            let (f, m) = kin.loads(frame);
            let (fa, ma) = wing.core.mount().wrench_to_hub(&f, &m);
            for i in 0..3 {
                force[i] += fa[i];
                moment[i] += ma[i];
            }
            (out.plate_force[k], out.plate_moment[k]) = (fa, ma);
        }
        out.plates_force = force;
        out.plates_moment = moment;
    }

    /// Momenta about the inertial origin (e components) and energies.
    fn momenta_into(&self, kinetics: &[(FrameMotion, Kinetics)], out: &mut SpacecraftOutputs) {
        let (hub, p) = (&self.hub, &self.params);
        let jw = mat_vec(&p.hub_inertia, &hub.omega);
        // Momenta about O and kinetic energy, a components.
        let mut momentum: [f64; 3] = std::array::from_fn(|i| p.hub_mass * hub.velocity[i]);
        // The wheels' momentum relative to the hub is part of the system's; their kinetic
        // energy relative to the hub is not in `kinetic` (the wheel model's, with its motor).
        let mut angular: [f64; 3] = std::array::from_fn(|i| jw[i] + self.loads.wheel_momentum[i]);
        let mut kinetic =
            0.5 * p.hub_mass * dot(&hub.velocity, &hub.velocity) + 0.5 * dot(&hub.omega, &jw);
        let mut strain = 0.0;
        for (wing, (frame, kin)) in self.wings.iter().zip(kinetics) {
            let pk = kin.linear_momentum(frame);
            let hk = kin.angular_momentum(frame);
            // The momenta move to the hub as a wrench does: P_a = C P, H_O = C H + r × P_a.
            let (pa, ha) = wing.core.mount().wrench_to_hub(&pk, &hk);
            for i in 0..3 {
                momentum[i] += pa[i];
                angular[i] += ha[i];
            }
            kinetic += kin.kinetic_energy(frame);
            strain += wing.core.system().strain_energy(&wing.core.state().d);
        }
        let q = &hub.pose.quaternion;
        let linear_momentum = rotate(q, &momentum);
        let h_e = rotate(q, &angular);
        let x_p = cross(&hub.pose.position, &linear_momentum);
        out.angular_momentum = std::array::from_fn(|i| h_e[i] + x_p[i]);
        out.linear_momentum = linear_momentum;
        out.kinetic_energy = kinetic;
        out.strain_energy = strain;
        out.total_energy = kinetic + strain;
    }
}
