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

/// How the plate's layer responds to strain (`material`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum MaterialKind {
    /// `youngs_modulus`, `poisson_ratio`.
    Isotropic,
    /// `modulus_1`, `modulus_2`, `shear_modulus_12`, `poisson_ratio_12`, material axes along
    /// b1, b2.
    Orthotropic,
}

impl MaterialKind {
    /// The enumeration value of the variable table (1-based item index).
    pub fn index(self) -> i32 {
        match self {
            MaterialKind::Isotropic => 1,
            MaterialKind::Orthotropic => 2,
        }
    }

    /// Inverse of [`MaterialKind::index`].
    pub fn from_index(index: i32) -> Option<Self> {
        [MaterialKind::Isotropic, MaterialKind::Orthotropic]
            .into_iter()
            .find(|m| m.index() == index)
    }
}

/// The engineering constants of the layer in its material axes (b1, b2): an isotropic layer is
/// the case E1 = E2 = E, G12 = E / (2 (1 + ν)), ν12 = ν.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ElasticConstants {
    /// E1, E2 [Pa].
    pub modulus_1: f64,
    pub modulus_2: f64,
    /// G12 [Pa].
    pub shear_modulus_12: f64,
    /// ν12 (ν21 = ν12 E2 / E1).
    pub poisson_ratio_12: f64,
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
    /// Isotropic (`youngs_modulus`, `poisson_ratio`) or orthotropic (the four below).
    pub material: MaterialKind,
    /// Orthotropic: Young's moduli E1 along b1 and E2 along b2 [Pa].
    pub modulus_1: f64,
    pub modulus_2: f64,
    /// Orthotropic: in-plane shear modulus G12 [Pa].
    pub shear_modulus_12: f64,
    /// Orthotropic: major Poisson's ratio ν12, |ν12| < sqrt(E1 / E2).
    pub poisson_ratio_12: f64,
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
    /// Tip body (`crate::plate::tip_body`): mass [kg], 0 for none.
    pub tip_mass: f64,
    /// Tip body: principal moments of inertia about its centre of mass, along b1, b2, b3 [kg·m²].
    pub tip_inertia_1: f64,
    pub tip_inertia_2: f64,
    pub tip_inertia_3: f64,
    /// Tip body: its attachment point, x from the root (0 < tip_x ≤ L) and y (|tip_y| ≤ W/2) [m].
    pub tip_x: f64,
    pub tip_y: f64,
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
            material: MaterialKind::from_index(start("material") as i32)
                .expect("the table's default is an item"),
            modulus_1: start("modulus_1"),
            modulus_2: start("modulus_2"),
            shear_modulus_12: start("shear_modulus_12"),
            poisson_ratio_12: start("poisson_ratio_12"),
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
            tip_mass: start("tip_mass"),
            tip_inertia_1: start("tip_inertia_1"),
            tip_inertia_2: start("tip_inertia_2"),
            tip_inertia_3: start("tip_inertia_3"),
            tip_x: start("tip_x"),
            tip_y: start("tip_y"),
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
        self.validate_orthotropic()?;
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
        for (name, v) in [
            ("tip_mass", self.tip_mass),
            ("tip_inertia_1", self.tip_inertia_1),
            ("tip_inertia_2", self.tip_inertia_2),
            ("tip_inertia_3", self.tip_inertia_3),
        ] {
            check(name, v, Closed, Closed)?;
        }
        if self.has_tip_body() {
            // The attachment point matters only with a body there, so a user who changes the
            // plate's size without one is not asked to move it.
            let half = 0.5 * self.width;
            let on_plate = self.tip_x > 0.0 && self.tip_x <= self.length; // false for NaN
            if !on_plate {
                return Err(Error::InvalidParameter {
                    name: "tip_x",
                    value: self.tip_x,
                    valid: format!("(0, {}] m (0 < tip_x <= length)", self.length),
                });
            }
            let across = self.tip_y.abs() <= half; // false for NaN
            if !across {
                return Err(Error::InvalidParameter {
                    name: "tip_y",
                    value: self.tip_y,
                    valid: format!("[{}, {}] m (|tip_y| <= width/2)", -half, half),
                });
            }
        }
        if self.n_elements_width % 2 != 0 {
            return Err(Error::InvalidParameter {
                name: "n_elements_width",
                value: self.n_elements_width as f64,
                valid: "an even number in [2, 100] (a node line on the centreline y = 0)".into(),
            });
        }
        Ok(())
    }

    /// The orthotropic constants: each in its table range whatever the material (the
    /// description declares the ranges); the layer's condition ν12² E2/E1 < 1 (1 - ν12 ν21 > 0,
    /// a positive-definite stiffness) only when the layer is orthotropic, the one it concerns.
    fn validate_orthotropic(&self) -> Result<()> {
        use Bound::{Closed, Open};
        for (name, v) in [
            ("modulus_1", self.modulus_1),
            ("modulus_2", self.modulus_2),
            ("shear_modulus_12", self.shear_modulus_12),
        ] {
            check(name, v, Open, Closed)?;
        }
        check("poisson_ratio_12", self.poisson_ratio_12, Closed, Closed)?; // finite
        let (e1, e2, nu12) = (self.modulus_1, self.modulus_2, self.poisson_ratio_12);
        if self.material == MaterialKind::Orthotropic && nu12 * nu12 * e2 / e1 >= 1.0 {
            let bound = (e1 / e2).sqrt();
            return Err(Error::InvalidParameter {
                name: "poisson_ratio_12",
                value: nu12,
                valid: format!(
                    "(-{bound}, {bound}), |poisson_ratio_12| < sqrt(modulus_1 / modulus_2)"
                ),
            });
        }
        Ok(())
    }

    /// The layer's engineering constants in its material axes (the isotropic ones when
    /// `material` is isotropic).
    pub fn elastic_constants(&self) -> ElasticConstants {
        match self.material {
            MaterialKind::Isotropic => {
                let (e, nu) = (self.youngs_modulus, self.poisson_ratio);
                ElasticConstants {
                    modulus_1: e,
                    modulus_2: e,
                    shear_modulus_12: e / (2.0 * (1.0 + nu)),
                    poisson_ratio_12: nu,
                }
            }
            MaterialKind::Orthotropic => ElasticConstants {
                modulus_1: self.modulus_1,
                modulus_2: self.modulus_2,
                shear_modulus_12: self.shear_modulus_12,
                poisson_ratio_12: self.poisson_ratio_12,
            },
        }
    }

    /// Bending stiffness along b1, D11 = Q11 h³ / 12 [N·m] (isotropic: D = E h³ / (12 (1 - ν²))),
    /// the one a beam along the length has.
    pub fn bending_stiffness(&self) -> f64 {
        crate::plate::basis::Material::from_params(self).d11()
    }

    /// The free edge's x coordinate x_t = R + L.
    pub fn free_edge_x(&self) -> f64 {
        self.hub_radius + self.length
    }

    /// The tip body's principal moments of inertia [kg·m²].
    pub fn tip_inertia(&self) -> [f64; 3] {
        [self.tip_inertia_1, self.tip_inertia_2, self.tip_inertia_3]
    }

    /// Whether a tip body is attached (a mass or an inertia > 0).
    pub fn has_tip_body(&self) -> bool {
        [
            self.tip_mass,
            self.tip_inertia_1,
            self.tip_inertia_2,
            self.tip_inertia_3,
        ]
        .iter()
        .any(|&v| v > 0.0)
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
    fn a_tip_body_off_the_plate_is_refused_and_without_one_its_point_is_not_checked() {
        let body = |tip_x: f64, tip_y: f64| Params {
            tip_mass: 1.0,
            tip_x,
            tip_y,
            ..Default::default()
        };
        for (p, name) in [
            (body(1.2, 0.0), "tip_x"),
            (body(0.0, 0.0), "tip_x"),
            (body(f64::NAN, 0.0), "tip_x"),
            (body(1.0, 0.26), "tip_y"),
            (body(1.0, f64::NAN), "tip_y"),
        ] {
            let msg = p.validate().unwrap_err().to_string();
            assert!(msg.contains(name) && msg.contains("valid range"), "{msg}");
        }
        let shorter = Params {
            length: 0.8,
            ..Default::default()
        };
        shorter.validate().unwrap(); // tip_x = 1 > L, but no body
        let msg = Params {
            tip_inertia_2: -1.0,
            ..Default::default()
        }
        .validate()
        .unwrap_err()
        .to_string();
        assert!(msg.contains("tip_inertia_2"), "{msg}");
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

    fn orthotropic(e1: f64, e2: f64, g12: f64, nu12: f64) -> Params {
        Params {
            material: MaterialKind::Orthotropic,
            modulus_1: e1,
            modulus_2: e2,
            shear_modulus_12: g12,
            poisson_ratio_12: nu12,
            ..Default::default()
        }
    }

    fn refusal(p: &Params) -> String {
        p.validate().unwrap_err().to_string()
    }

    #[test]
    fn orthotropic_defaults_are_the_isotropic_plate_and_the_material_round_trips() {
        let p = Params::default();
        assert_eq!(p.material, MaterialKind::Isotropic);
        let q = Params {
            material: MaterialKind::Orthotropic,
            ..p.clone()
        };
        q.validate().unwrap();
        assert_eq!(q.elastic_constants(), p.elastic_constants());
        for m in [MaterialKind::Isotropic, MaterialKind::Orthotropic] {
            assert_eq!(MaterialKind::from_index(m.index()), Some(m));
        }
        assert_eq!(MaterialKind::from_index(0), None);
        assert_eq!(MaterialKind::from_index(3), None);
    }

    #[test]
    fn orthotropic_refusals_name_the_variable_and_its_range() {
        for (p, name) in [
            (orthotropic(0.0, 7e9, 5e9, 0.3), "modulus_1"),
            (orthotropic(7e10, -7e9, 5e9, 0.3), "modulus_2"),
            (orthotropic(7e10, 7e9, 0.0, 0.3), "shear_modulus_12"),
        ] {
            let msg = refusal(&p);
            assert!(
                msg.contains(&format!("parameter {name} ")) && msg.contains("(0, inf) Pa"),
                "{msg}"
            );
        }
        assert!(refusal(&orthotropic(7e10, 7e9, 5e9, f64::NAN)).contains("poisson_ratio_12"));
        // ν12² E2/E1 < 1: with E1/E2 = 1/10, |ν12| < sqrt(0.1) = 0.3162...
        orthotropic(7e9, 7e10, 5e9, 0.316).validate().unwrap();
        for nu12 in [0.3163, -0.5, 1.0] {
            let msg = refusal(&orthotropic(7e9, 7e10, 5e9, nu12));
            let bound = 0.1f64.sqrt();
            assert!(
                msg.contains(&format!("poisson_ratio_12 = {nu12}"))
                    && msg.contains(&format!("(-{bound}, {bound})"))
                    && msg.contains("|poisson_ratio_12| < sqrt(modulus_1 / modulus_2)"),
                "{msg}"
            );
        }
        // The other way round ν12 may exceed 1 (E1/E2 = 10: |ν12| < 3.162...).
        orthotropic(7e10, 7e9, 5e9, 3.0).validate().unwrap();
        assert!(refusal(&orthotropic(7e10, 7e9, 5e9, 3.17)).contains("poisson_ratio_12"));
        // An isotropic plate does not use the layer's ν12 (its range is still checked above).
        Params {
            material: MaterialKind::Isotropic,
            ..orthotropic(7e9, 7e10, 5e9, 0.5)
        }
        .validate()
        .unwrap();
    }
}
