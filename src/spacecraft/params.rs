//! FlexSpacecraft's parameters: every FlexPlate plate parameter, with its name and default,
//! plus the hub's mass properties, the number of plates and the initial spin.

use crate::error::{Error, Result};
use crate::plate::params::Params;
use serde::{Deserialize, Serialize};

/// Largest number of plates on the hub.
pub const MAX_PLATES: i32 = 4;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SpacecraftParams {
    /// The plate (all plates are this one, plate k turned about a3 by 2π(k−1)/n_plates).
    pub plate: Params,
    /// Hub mass [kg]; its centre of mass is O.
    pub hub_mass: f64,
    /// Hub inertia tensor about O, a components [kg·m²] (off-diagonal J12 = −∫xy dm).
    pub hub_inertia: [[f64; 3]; 3],
    /// Plates on the hub, 1 to [`MAX_PLATES`].
    pub n_plates: i32,
    /// Hub angular velocity at the start [rad/s], a components.
    pub omega_start: [f64; 3],
}

impl Default for SpacecraftParams {
    /// Two of the paper's plates as wings along ±a1 on a 50 kg hub with 5 kg·m² about each
    /// axis (four times one wing's 1.25 kg·m² about its root), at rest.
    fn default() -> Self {
        SpacecraftParams {
            plate: Params::default(),
            hub_mass: 50.0,
            hub_inertia: [[5.0, 0.0, 0.0], [0.0, 5.0, 0.0], [0.0, 0.0, 5.0]],
            n_plates: 2,
            omega_start: [0.0; 3],
        }
    }
}

/// The names of the hub-inertia parameters by tensor entry.
pub const INERTIA_NAMES: [[&str; 3]; 3] = [
    ["hub_inertia_11", "hub_inertia_12", "hub_inertia_13"],
    ["hub_inertia_12", "hub_inertia_22", "hub_inertia_23"],
    ["hub_inertia_13", "hub_inertia_23", "hub_inertia_33"],
];

impl SpacecraftParams {
    /// Checks every parameter; the error names the first bad variable and its valid range.
    pub fn validate(&self) -> Result<()> {
        self.plate.validate()?;
        let bad = |name: &'static str, value: f64, valid: &str| Error::InvalidParameter {
            name,
            value,
            valid: valid.into(),
        };
        if !(self.hub_mass > 0.0 && self.hub_mass.is_finite()) {
            return Err(bad("hub_mass", self.hub_mass, "(0, inf) kg"));
        }
        if !(1..=MAX_PLATES).contains(&self.n_plates) {
            return Err(bad(
                "n_plates",
                self.n_plates as f64,
                "an integer in [1, 4]",
            ));
        }
        for (k, name) in ["omega_start_1", "omega_start_2", "omega_start_3"]
            .into_iter()
            .enumerate()
        {
            if !self.omega_start[k].is_finite() {
                return Err(bad(name, self.omega_start[k], "a finite number (rad/s)"));
            }
        }
        let j = &self.hub_inertia;
        for i in 0..3 {
            for k in i..3 {
                if !j[i][k].is_finite() {
                    return Err(bad(INERTIA_NAMES[i][k], j[i][k], "a finite number (kg m2)"));
                }
            }
        }
        // Positive definite: the leading minors (Sylvester), each naming the entry that
        // completes it.
        let m1 = j[0][0];
        let m2 = j[0][0] * j[1][1] - j[0][1] * j[0][1];
        let m3 = m2 * j[2][2] - j[0][0] * j[1][2] * j[1][2] - j[1][1] * j[0][2] * j[0][2]
            + 2.0 * j[0][1] * j[1][2] * j[0][2];
        for (minor, (name, value)) in [m1, m2, m3].into_iter().zip([
            ("hub_inertia_11", j[0][0]),
            ("hub_inertia_22", j[1][1]),
            ("hub_inertia_33", j[2][2]),
        ]) {
            if minor <= 0.0 {
                return Err(bad(
                    name,
                    value,
                    "a value that makes the hub inertia tensor positive definite \
                     (hub_inertia_11..33 with its products hub_inertia_12, _13, _23)",
                ));
            }
        }
        Ok(())
    }

    /// Plate k's parameters (k = 0..n_plates): the mount turned about a3 by 2πk/n.
    pub fn plate_k(&self, k: usize) -> Params {
        let phi = std::f64::consts::TAU * k as f64 / self.n_plates as f64;
        let (s, c) = phi.sin_cos();
        let p = &self.plate;
        Params {
            mount_position_1: c * p.mount_position_1 - s * p.mount_position_2,
            mount_position_2: s * p.mount_position_1 + c * p.mount_position_2,
            mount_yaw: p.mount_yaw + phi,
            ..p.clone()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_hub_inertia_that_is_not_positive_definite_is_refused_by_name() {
        let mut p = SpacecraftParams::default();
        p.hub_inertia[0][1] = 6.0;
        p.hub_inertia[1][0] = 6.0;
        let e = p.validate().unwrap_err().to_string();
        assert!(
            e.contains("hub_inertia_22") && e.contains("positive definite"),
            "{e}"
        );
        let p = SpacecraftParams {
            n_plates: 5,
            ..Default::default()
        };
        assert!(p.validate().unwrap_err().to_string().contains("n_plates"));
    }
}
