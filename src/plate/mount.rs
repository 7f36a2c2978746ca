//! Where the plate sits on the hub (docs/DERIVATION.md, "Mounting"): the hub-frame ↔ plate-frame transforms
//! of the inputs, the loads and the tip position. Nothing else.
//!
//! The plate frame b1, b2, b3 (b1 along the length, b2 along the clamped edge, b3 the normal)
//! has its origin at O_p = O + r, r = `mount_position` (hub components), and the orientation
//!
//!   C = Rz(yaw) Ry(pitch) Rx(roll)     (intrinsic z-y'-x''),
//!
//! whose columns are b1, b2, b3 in hub components: v_a = C v_b. The plate's equations hold in
//! the b frame with O_p as its hub point, so the plate needs the motion of O_p in b components.
//! The hub is rigid and C constant, so
//!
//!   ω_b = Cᵀ ω,   dω_b = Cᵀ dω,   a0_b = Cᵀ (a0 + dω × r + ω × (ω × r)).
//!
//! (ω, dω are the same vectors seen from either frame; d/dt of ω_b in b is Cᵀ dω because C
//! is constant.) The loads the plate computes, F_b and M_b about O_p in b components, go back
//! to the hub as
//!
//!   F = C F_b,   M_O = C M_b + r × (C F_b),
//!
//! so the loads of several plates on one hub add. A point p_b of the plate frame is at
//! r + C p_b from O.
//!
//! a0_b is quadratic in ω, so an input ramped linearly in hub components is not linear in b
//! components: `Plate::do_step` transforms the end point of every internal step, never a rate.
//!
//! The identity mount (all six values zero, the default) returns its arguments untouched, so
//! the default plate is the paper's plate bit for bit.

use crate::linalg::cross;
use crate::plate::hub::HubMotion;
use crate::plate::loads::RootLoads;
use crate::plate::params::Params;
use nalgebra::{Matrix3, Rotation3, Vector3};

/// A plate's pose on the hub: offset r = O_p − O and rotation C (hub components).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mount {
    position: Vector3<f64>,
    /// C: plate components to hub components.
    rotation: Matrix3<f64>,
    identity: bool,
}

impl Default for Mount {
    fn default() -> Self {
        Mount::new([0.0; 3], 0.0, 0.0, 0.0)
    }
}

impl Mount {
    /// The mount at `position` [m] with C = Rz(`yaw`) Ry(`pitch`) Rx(`roll`) [rad].
    pub fn new(position: [f64; 3], yaw: f64, pitch: f64, roll: f64) -> Self {
        let about = |axis, angle| Rotation3::from_axis_angle(&axis, angle);
        let rotation = about(Vector3::z_axis(), yaw)
            * about(Vector3::y_axis(), pitch)
            * about(Vector3::x_axis(), roll);
        Mount {
            position: Vector3::from(position),
            rotation: rotation.into_inner(),
            identity: position == [0.0; 3] && [yaw, pitch, roll] == [0.0; 3],
        }
    }

    /// The mount of the parameters `mount_position_1..3`, `mount_yaw`, `mount_pitch`,
    /// `mount_roll`.
    pub fn of_params(p: &Params) -> Self {
        Mount::new(
            [p.mount_position_1, p.mount_position_2, p.mount_position_3],
            p.mount_yaw,
            p.mount_pitch,
            p.mount_roll,
        )
    }

    /// True for the paper's placement (plate frame = hub frame).
    pub fn is_identity(&self) -> bool {
        self.identity
    }

    /// C as rows: `rotation()[i][j]` is the hub component i of b_(j+1).
    pub fn rotation(&self) -> [[f64; 3]; 3] {
        std::array::from_fn(|i| std::array::from_fn(|j| self.rotation[(i, j)]))
    }

    /// The hub motion (hub components, at O) as the plate sees it (b components, at O_p).
    pub fn to_plate(&self, hub: &HubMotion) -> HubMotion {
        if self.identity {
            return *hub;
        }
        let r = self.position.into();
        let rotating = cross(&hub.domega, &r);
        let centripetal = cross(&hub.omega, &cross(&hub.omega, &r));
        let accel_op: [f64; 3] =
            std::array::from_fn(|i| hub.accel[i] + rotating[i] + centripetal[i]);
        HubMotion {
            omega: self.in_plate_components(&hub.omega),
            domega: self.in_plate_components(&hub.domega),
            accel: self.in_plate_components(&accel_op),
        }
    }

    /// The derivative of [`Mount::to_plate`] at `hub` along the change `d` of the input:
    /// δω_b = Cᵀ δω, δdω_b = Cᵀ δdω, δa0_b = Cᵀ (δa0 + δdω × r + δω × (ω × r) + ω × (δω × r)).
    pub fn tangent_to_plate(&self, hub: &HubMotion, d: &HubMotion) -> HubMotion {
        if self.identity {
            return *d;
        }
        let r = self.position.into();
        let rotating = cross(&d.domega, &r);
        let centripetal = [
            cross(&d.omega, &cross(&hub.omega, &r)),
            cross(&hub.omega, &cross(&d.omega, &r)),
        ];
        let accel_op: [f64; 3] = std::array::from_fn(|i| {
            d.accel[i] + rotating[i] + centripetal[0][i] + centripetal[1][i]
        });
        HubMotion {
            omega: self.in_plate_components(&d.omega),
            domega: self.in_plate_components(&d.domega),
            accel: self.in_plate_components(&accel_op),
        }
    }

    /// Loads of the plate (b components, moments about O_p) as the hub sees them (hub
    /// components, moments about O); the rigid parts likewise.
    pub fn loads_to_hub(&self, loads: &RootLoads) -> RootLoads {
        if self.identity {
            return *loads;
        }
        let (force, moment) = self.wrench_to_hub(&loads.force, &loads.moment);
        let (force_rigid, moment_rigid) =
            self.wrench_to_hub(&loads.force_rigid, &loads.moment_rigid);
        RootLoads {
            force,
            moment,
            force_rigid,
            moment_rigid,
        }
    }

    /// A point given in the plate frame (from O_p, b components) relative to O in hub
    /// components: r + C p_b.
    pub fn point_to_hub(&self, p_b: &[f64; 3]) -> [f64; 3] {
        if self.identity {
            return *p_b;
        }
        (self.position + self.rotation * Vector3::from(*p_b)).into()
    }

    /// The velocity of O_p in plate components, Cᵀ (v + ω × r), for the hub's velocity `v`
    /// of O and angular velocity `omega` (hub components).
    pub fn velocity_to_plate(&self, omega: &[f64; 3], v: &[f64; 3]) -> [f64; 3] {
        let w_r = cross(omega, &self.position.into());
        self.in_plate_components(&std::array::from_fn(|i| v[i] + w_r[i]))
    }

    fn in_plate_components(&self, v: &[f64; 3]) -> [f64; 3] {
        (self.rotation.transpose() * Vector3::from(*v)).into()
    }

    /// F = C F_b, M_O = C M_b + r × F.
    pub fn wrench_to_hub(&self, force_b: &[f64; 3], moment_b: &[f64; 3]) -> ([f64; 3], [f64; 3]) {
        let force = self.rotation * Vector3::from(*force_b);
        let moment = self.rotation * Vector3::from(*moment_b) + self.position.cross(&force);
        (force.into(), moment.into())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn yaw_half_turn_points_the_plate_along_minus_a1() {
        // yaw = π puts the plate along −a1 (b1 = −a1, b2 = −a2, b3 = a3).
        let c = Mount::new([0.0; 3], std::f64::consts::PI, 0.0, 0.0).rotation();
        let expected = [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]];
        for i in 0..3 {
            for j in 0..3 {
                assert!((c[i][j] - expected[i][j]).abs() < 1e-15, "{c:?}");
            }
        }
    }

    #[test]
    fn angles_compose_as_z_then_y_then_x() {
        // Pitch π/2 after yaw π/2: b1 = Rz Ry e1 = Rz (0, 0, -1) = (0, 0, -1); roll π/2 then
        // turns b2 = Rz Ry Rx e2 = Rz Ry e3 = Rz (1, 0, 0) = (0, 1, 0).
        use std::f64::consts::FRAC_PI_2;
        let c = Mount::new([0.0; 3], FRAC_PI_2, FRAC_PI_2, FRAC_PI_2).rotation();
        let column = |j: usize| [c[0][j], c[1][j], c[2][j]];
        for (got, want) in [(column(0), [0.0, 0.0, -1.0]), (column(1), [0.0, 1.0, 0.0])] {
            for i in 0..3 {
                assert!((got[i] - want[i]).abs() < 1e-15, "{got:?} vs {want:?}");
            }
        }
    }

    #[test]
    fn the_identity_mount_returns_its_arguments_bit_for_bit() {
        let m = Mount::default();
        assert!(m.is_identity());
        let hub = HubMotion {
            omega: [0.1, -0.0, 3.0],
            domega: [1e-300, 2.0, -4.0],
            accel: [-0.0, 9.81, 1.0],
        };
        assert_eq!(
            m.to_plate(&hub).as_array().map(f64::to_bits),
            hub.as_array().map(f64::to_bits)
        );
        assert!(!Mount::new([0.0, 0.0, 1e-9], 0.0, 0.0, 0.0).is_identity());
        assert!(!Mount::new([0.0; 3], 0.0, 0.0, 1e-9).is_identity());
    }

    #[test]
    fn the_tangent_of_the_transform_is_its_derivative() {
        // a0_b is quadratic in ω: a central difference is exact up to round-off.
        let m = Mount::new([0.3, -0.7, 0.2], 0.4, -0.9, 1.3);
        let hub = HubMotion {
            omega: [0.3, -1.2, 2.0],
            domega: [0.7, 0.1, -0.4],
            accel: [0.2, -0.5, 0.9],
        };
        let d = HubMotion {
            omega: [-0.4, 0.25, 0.6],
            domega: [0.3, -0.8, 0.5],
            accel: [1.1, 0.4, -0.3],
        };
        let e = 1e-3;
        let (plus, minus) = (
            m.to_plate(&hub.advanced(&d, e)).as_array(),
            m.to_plate(&hub.advanced(&d, -e)).as_array(),
        );
        let t = m.tangent_to_plate(&hub, &d).as_array();
        for k in 0..9 {
            let fd = (plus[k] - minus[k]) / (2.0 * e);
            assert!((t[k] - fd).abs() < 1e-12, "{k}: {} vs {fd}", t[k]);
        }
    }

    #[test]
    fn an_offset_plate_sees_the_centripetal_acceleration_of_its_origin() {
        // Spin ω about a3, offset r along a2, no rotation: a0_b = ω × (ω × r) = −ω² r.
        let m = Mount::new([0.0, 2.0, 0.0], 0.0, 0.0, 0.0);
        let b = m.to_plate(&HubMotion::spin(2, 3.0));
        assert_eq!(b.accel, [0.0, -18.0, 0.0]);
        // A force along b1 at O_p = 2 a2 has the moment r × F = 2 a2 × F a1 = −2F a3 about O.
        let loads = RootLoads {
            force: [5.0, 0.0, 0.0],
            ..Default::default()
        };
        assert_eq!(m.loads_to_hub(&loads).moment, [0.0, 0.0, -10.0]);
    }
}
