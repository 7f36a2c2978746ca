//! Model parameters, their defaults (the start values of the variable table) and validation.

use crate::error::{Error, Result};
use crate::variables::flexplate::{VARIABLES, index_of};
use serde::{Deserialize, Serialize};

/// How the deformation is discretized.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Discretization {
    /// ACM bending + bilinear membrane rectangles on an `n_elements_length × n_elements_width` mesh.
    FiniteElements,
    /// Products of beam functions (Yoo & Chung 2001), `n_modes_length × n_modes_width` for u3.
    AssumedModes,
    /// The finite elements projected on their lowest `n_modes` modes at rest plus the static
    /// correction (`crate::plate::fe_modes`).
    FeModes,
}

impl Discretization {
    /// The enumeration value of the variable table (1-based item index).
    pub fn index(self) -> i32 {
        match self {
            Discretization::FiniteElements => 1,
            Discretization::AssumedModes => 2,
            Discretization::FeModes => 3,
        }
    }

    /// Inverse of [`Discretization::index`].
    pub fn from_index(index: i32) -> Option<Self> {
        [
            Discretization::FiniteElements,
            Discretization::AssumedModes,
            Discretization::FeModes,
        ]
        .into_iter()
        .find(|d| d.index() == index)
    }
}

/// All parameters of a plate model. Field names are the FMU variable names.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Params {
    /// Plate length L along a1 [m].
    pub length: f64,
    /// Plate width W along a2 [m]; the clamped edge spans y in [-W/2, W/2].
    pub width: f64,
    /// Plate thickness h [m].
    pub thickness: f64,
    /// Young's modulus E [Pa].
    pub youngs_modulus: f64,
    /// Poisson's ratio ν, in (-1, 0.5).
    pub poisson_ratio: f64,
    /// Mass per unit area ρ [kg/m²].
    pub areal_density: f64,
    /// Distance R from the plate-frame origin O_p to the clamped edge, along b1 [m].
    pub hub_radius: f64,
    /// Plate-frame origin O_p − O in hub components [m] (0: O_p = O).
    pub mount_position_1: f64,
    pub mount_position_2: f64,
    pub mount_position_3: f64,
    /// Plate-frame orientation C = Rz(yaw) Ry(pitch) Rx(roll) [rad]; columns of C are b1, b2,
    /// b3 in hub components (all 0: the plate frame is the hub frame).
    pub mount_yaw: f64,
    pub mount_pitch: f64,
    pub mount_roll: f64,
    /// Elements along the length.
    pub n_elements_length: i32,
    /// Elements across the width; even, so that a node line lies on the centreline y = 0.
    pub n_elements_width: i32,
    /// `true`: present model (dynamic-stiffness terms); `false`: traditional model.
    pub dynamic_stiffening: bool,
    /// Finite elements or assumed modes.
    pub discretization: Discretization,
    /// Assumed modes: clamped-free beam functions along the length.
    pub n_modes_length: i32,
    /// Assumed modes: free-free beam functions across the width (rigid 1 and y included).
    pub n_modes_width: i32,
    /// fe_modes: free-vibration modes of the FE plate kept (the static correction is added).
    pub n_modes: i32,
    /// Rayleigh damping C_R = α M + β K.
    pub rayleigh_alpha: f64,
    /// Rayleigh damping C_R = α M + β K.
    pub rayleigh_beta: f64,
    /// Modal damping ratio ζ of every mode at rest (`crate::plate::modal_damping`), in [0, 1).
    pub damping_ratio: f64,
    /// The lowest three modes' own ratios where > 0 (0: `damping_ratio`).
    pub damping_ratio_1: f64,
    pub damping_ratio_2: f64,
    pub damping_ratio_3: f64,
    /// Largest internal (generalized-α) step [s]; a communication step is split into equal substeps.
    pub max_internal_step: f64,
    /// Generalized-α spectral radius ρ∞ ∈ [0, 1] (1: the trapezoidal rule, no numerical damping).
    pub spectral_radius: f64,
}

fn start(name: &str) -> f64 {
    VARIABLES[index_of(name).expect("parameter in the variable table")].start
}

impl Default for Params {
    /// The start values of the variable table: the paper's plate (Table 1).
    fn default() -> Self {
        Params {
            length: start("length"),
            width: start("width"),
            thickness: start("thickness"),
            youngs_modulus: start("youngs_modulus"),
            poisson_ratio: start("poisson_ratio"),
            areal_density: start("areal_density"),
            hub_radius: start("hub_radius"),
            mount_position_1: start("mount_position_1"),
            mount_position_2: start("mount_position_2"),
            mount_position_3: start("mount_position_3"),
            mount_yaw: start("mount_yaw"),
            mount_pitch: start("mount_pitch"),
            mount_roll: start("mount_roll"),
            n_elements_length: start("n_elements_length") as i32,
            n_elements_width: start("n_elements_width") as i32,
            dynamic_stiffening: start("dynamic_stiffening") != 0.0,
            discretization: Discretization::from_index(start("discretization") as i32)
                .expect("the table's default is an item"),
            n_modes_length: start("n_modes_length") as i32,
            n_modes_width: start("n_modes_width") as i32,
            n_modes: start("n_modes") as i32,
            rayleigh_alpha: start("rayleigh_alpha"),
            rayleigh_beta: start("rayleigh_beta"),
            damping_ratio: start("damping_ratio"),
            damping_ratio_1: start("damping_ratio_1"),
            damping_ratio_2: start("damping_ratio_2"),
            damping_ratio_3: start("damping_ratio_3"),
            max_internal_step: start("max_internal_step"),
            spectral_radius: start("spectral_radius"),
        }
    }
}

/// How a bound of the variable table is read.
#[derive(Clone, Copy)]
enum Bound {
    /// min < value (sizes, material constants: zero is not a plate).
    Open,
    /// min <= value.
    Closed,
}

fn check(name: &'static str, value: f64, lower: Bound, upper: Bound) -> Result<()> {
    let var = &VARIABLES[index_of(name).expect("parameter in the variable table")];
    let lo_ok = match (var.min, lower) {
        (None, _) => true,
        (Some(m), Bound::Open) => value > m,
        (Some(m), Bound::Closed) => value >= m,
    };
    let hi_ok = match (var.max, upper) {
        (None, _) => true,
        (Some(m), Bound::Open) => value < m,
        (Some(m), Bound::Closed) => value <= m,
    };
    if value.is_finite() && lo_ok && hi_ok {
        return Ok(());
    }
    let lo = match (var.min, lower) {
        (None, _) => "(-inf".to_string(),
        (Some(m), Bound::Open) => format!("({m}"),
        (Some(m), Bound::Closed) => format!("[{m}"),
    };
    let hi = match (var.max, upper) {
        (None, _) => "inf)".to_string(),
        (Some(m), Bound::Open) => format!("{m})"),
        (Some(m), Bound::Closed) => format!("{m}]"),
    };
    let unit = if var.unit.is_empty() || var.unit == "1" {
        String::new()
    } else {
        format!(" {}", var.unit)
    };
    Err(Error::InvalidParameter {
        name,
        value,
        valid: format!("{lo}, {hi}{unit}"),
    })
}

impl Params {
    /// The default plate discretized by `n_length × n_width` assumed modes.
    pub fn assumed_modes(n_length: i32, n_width: i32) -> Self {
        Params {
            discretization: Discretization::AssumedModes,
            n_modes_length: n_length,
            n_modes_width: n_width,
            ..Default::default()
        }
    }

    /// Checks every parameter against its range; the error names the first bad variable.
    pub fn validate(&self) -> Result<()> {
        use Bound::{Closed, Open};
        for (name, v) in [
            ("length", self.length),
            ("width", self.width),
            ("thickness", self.thickness),
            ("youngs_modulus", self.youngs_modulus),
            ("areal_density", self.areal_density),
        ] {
            check(name, v, Open, Closed)?;
        }
        check("poisson_ratio", self.poisson_ratio, Open, Open)?;
        check("hub_radius", self.hub_radius, Closed, Closed)?;
        for (name, v) in [
            ("mount_position_1", self.mount_position_1),
            ("mount_position_2", self.mount_position_2),
            ("mount_position_3", self.mount_position_3),
            ("mount_yaw", self.mount_yaw),
            ("mount_pitch", self.mount_pitch),
            ("mount_roll", self.mount_roll),
        ] {
            check(name, v, Closed, Closed)?; // unbounded, but finite
        }
        check("rayleigh_alpha", self.rayleigh_alpha, Closed, Closed)?;
        check("rayleigh_beta", self.rayleigh_beta, Closed, Closed)?;
        for (name, v) in [
            ("damping_ratio", self.damping_ratio),
            ("damping_ratio_1", self.damping_ratio_1),
            ("damping_ratio_2", self.damping_ratio_2),
            ("damping_ratio_3", self.damping_ratio_3),
        ] {
            check(name, v, Closed, Open)?;
        }
        check("max_internal_step", self.max_internal_step, Open, Closed)?;
        check("spectral_radius", self.spectral_radius, Closed, Closed)?;
        check("n_modes_length", self.n_modes_length as f64, Closed, Closed)?;
        check("n_modes_width", self.n_modes_width as f64, Closed, Closed)?;
        check("n_modes", self.n_modes as f64, Closed, Closed)?;
        check(
            "n_elements_length",
            self.n_elements_length as f64,
            Closed,
            Closed,
        )?;
        check(
            "n_elements_width",
            self.n_elements_width as f64,
            Closed,
            Closed,
        )?;
        if self.n_elements_width % 2 != 0 {
            return Err(Error::InvalidParameter {
                name: "n_elements_width",
                value: self.n_elements_width as f64,
                valid: "an even number in [2, 100] (a node line on the centreline y = 0)".into(),
            });
        }
        Ok(())
    }

    /// Bending stiffness D = E h³ / (12 (1 - ν²)) [N·m].
    pub fn bending_stiffness(&self) -> f64 {
        let h = self.thickness;
        self.youngs_modulus * h * h * h / (12.0 * (1.0 - self.poisson_ratio * self.poisson_ratio))
    }

    /// Tip x coordinate x_t = R + L.
    pub fn tip_x(&self) -> f64 {
        self.hub_radius + self.length
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_the_paper_plate_and_valid() {
        let p = Params::default();
        assert_eq!((p.length, p.width, p.thickness), (1.0, 0.5, 0.0025));
        assert_eq!(
            (p.youngs_modulus, p.poisson_ratio, p.areal_density),
            (7.0e10, 0.3, 7.5)
        );
        p.validate().unwrap();
    }

    #[test]
    fn errors_name_the_variable_and_range() {
        let cases: Vec<(Params, &str)> = vec![
            (
                Params {
                    thickness: 0.0,
                    ..Default::default()
                },
                "thickness",
            ),
            (
                Params {
                    poisson_ratio: 0.5,
                    ..Default::default()
                },
                "poisson_ratio",
            ),
            (
                Params {
                    poisson_ratio: -1.0,
                    ..Default::default()
                },
                "poisson_ratio",
            ),
            (
                Params {
                    length: f64::NAN,
                    ..Default::default()
                },
                "length",
            ),
            (
                Params {
                    n_elements_width: 3,
                    ..Default::default()
                },
                "n_elements_width",
            ),
            (
                Params {
                    n_elements_length: 0,
                    ..Default::default()
                },
                "n_elements_length",
            ),
            (
                Params {
                    n_elements_length: 100000,
                    ..Default::default()
                },
                "n_elements_length",
            ),
            (
                Params {
                    hub_radius: -0.1,
                    ..Default::default()
                },
                "hub_radius",
            ),
            (
                Params {
                    mount_position_2: f64::INFINITY,
                    ..Default::default()
                },
                "mount_position_2",
            ),
            (
                Params {
                    mount_pitch: f64::NAN,
                    ..Default::default()
                },
                "mount_pitch",
            ),
        ];
        for (p, name) in cases {
            let e = p.validate().unwrap_err();
            let msg = e.to_string();
            assert!(msg.contains(name) && msg.contains("valid range"), "{msg}");
        }
        for (p, name) in [
            (
                Params {
                    damping_ratio: 1.0,
                    ..Default::default()
                },
                "damping_ratio",
            ),
            (
                Params {
                    damping_ratio_2: -0.01,
                    ..Default::default()
                },
                "damping_ratio_2",
            ),
        ] {
            let msg = p.validate().unwrap_err().to_string();
            assert!(msg.contains(name) && msg.contains("[0, 1)"), "{msg}");
        }
        let msg = Params {
            poisson_ratio: 0.7,
            ..Default::default()
        }
        .validate()
        .unwrap_err()
        .to_string();
        assert!(msg.contains("(-1, 0.5)"), "{msg}");
        let msg = Params {
            mount_yaw: f64::NEG_INFINITY,
            ..Default::default()
        }
        .validate()
        .unwrap_err()
        .to_string();
        assert!(
            msg.contains("mount_yaw") && msg.contains("(-inf, inf) rad"),
            "{msg}"
        );
    }
}
