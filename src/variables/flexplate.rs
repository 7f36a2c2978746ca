// THE variable table of the FlexPlate FMU (the types: `types.rs`). Data only: build.rs
// `include!`s this file to render modelDescription/flexplate/{fmi2,fmi3}/modelDescription.xml.
// FlexSpacecraft's table (`flexspacecraft.rs`) takes the plate parameters from here.

use super::Causality::{Input, Output, Parameter};
use super::*;

/// Enumeration items of `discretization`.
pub const DISCRETIZATION_ITEMS: &[(&str, &str)] = &[
    (
        "finite_elements",
        "ACM plate elements with bilinear membrane elements",
    ),
    (
        "assumed_modes",
        "products of beam functions (Yoo & Chung 2001)",
    ),
    (
        "fe_modes",
        "the finite elements projected on their lowest n_modes modes plus the static correction",
    ),
];

/// Enumeration items of `material`.
pub const MATERIAL_ITEMS: &[(&str, &str)] = &[
    (
        "isotropic",
        "homogeneous isotropic layer: youngs_modulus, poisson_ratio",
    ),
    (
        "orthotropic",
        "homogeneous orthotropic layer, material axes along b1, b2: modulus_1, modulus_2, \
         shear_modulus_12, poisson_ratio_12",
    ),
];

/// The default plate's Young's modulus and Poisson's ratio: the orthotropic constants default
/// to the same layer (E1 = E2 = E, G12 = E / (2 (1 + nu)), nu12 = nu).
const YOUNGS_MODULUS_DEFAULT: f64 = 7.0e10;
const POISSON_RATIO_DEFAULT: f64 = 0.3;

/// Default generalized-alpha spectral radius rho_inf (see the integrator's module docs for
/// how it was chosen).
pub const SPECTRAL_RADIUS_DEFAULT: f64 = 0.7;

/// Hub motion (inputs), body components.
const INPUTS: &[Variable] = &[
    real(
        "omega_1",
        Input,
        "rad/s",
        0.0,
        "hub angular velocity about a1 (along the length at the default mount)",
    ),
    real(
        "omega_2",
        Input,
        "rad/s",
        0.0,
        "hub angular velocity about a2 (along the clamped edge at the default mount)",
    ),
    real(
        "omega_3",
        Input,
        "rad/s",
        0.0,
        "hub angular velocity about a3 (the plate normal at the default mount)",
    ),
    real(
        "domega_1",
        Input,
        "rad/s2",
        0.0,
        "hub angular acceleration about a1",
    ),
    real(
        "domega_2",
        Input,
        "rad/s2",
        0.0,
        "hub angular acceleration about a2",
    ),
    real(
        "domega_3",
        Input,
        "rad/s2",
        0.0,
        "hub angular acceleration about a3",
    ),
    real(
        "accel_1",
        Input,
        "m/s2",
        0.0,
        "acceleration a0 of the hub point O along a1 (pass a0 - g to include gravity)",
    ),
    real(
        "accel_2",
        Input,
        "m/s2",
        0.0,
        "acceleration a0 of the hub point O along a2",
    ),
    real(
        "accel_3",
        Input,
        "m/s2",
        0.0,
        "acceleration a0 of the hub point O along a3",
    ),
];

/// Plate and model (parameters): FlexPlate's, and every plate of FlexSpacecraft's.
pub const PLATE_PARAMETERS: &[Variable] = &[
    bounded(
        real(
            "length",
            Parameter,
            "m",
            1.0,
            "plate length along b1 (root to free edge)",
        ),
        Some(0.0),
        None,
    ),
    bounded(
        real(
            "width",
            Parameter,
            "m",
            0.5,
            "plate width along b2 (clamped edge)",
        ),
        Some(0.0),
        None,
    ),
    bounded(
        real("thickness", Parameter, "m", 0.0025, "plate thickness"),
        Some(0.0),
        None,
    ),
    bounded(
        real(
            "youngs_modulus",
            Parameter,
            "Pa",
            YOUNGS_MODULUS_DEFAULT,
            "Young's modulus",
        ),
        Some(0.0),
        None,
    ),
    bounded(
        real(
            "poisson_ratio",
            Parameter,
            "1",
            POISSON_RATIO_DEFAULT,
            "Poisson's ratio, -1 < nu < 0.5",
        ),
        Some(-1.0),
        Some(0.5),
    ),
    Variable {
        name: "material",
        causality: Parameter,
        ty: VarType::Enumeration("Material", MATERIAL_ITEMS),
        unit: "",
        start: 1.0,
        min: Some(1.0),
        max: Some(2.0),
        description: "isotropic (1: youngs_modulus, poisson_ratio) or orthotropic (2: modulus_1, \
                      modulus_2, shear_modulus_12, poisson_ratio_12, material axes along b1, b2)",
    },
    bounded(
        real(
            "modulus_1",
            Parameter,
            "Pa",
            YOUNGS_MODULUS_DEFAULT,
            "orthotropic: Young's modulus E1 along b1 (with the four orthotropic defaults, \
             material = orthotropic is the default isotropic plate: E1 = E2 = E, \
             G12 = E/(2(1+nu)), nu12 = nu)",
        ),
        Some(0.0),
        None,
    ),
    bounded(
        real(
            "modulus_2",
            Parameter,
            "Pa",
            YOUNGS_MODULUS_DEFAULT,
            "orthotropic: Young's modulus E2 along b2 (default E: see modulus_1)",
        ),
        Some(0.0),
        None,
    ),
    bounded(
        real(
            "shear_modulus_12",
            Parameter,
            "Pa",
            YOUNGS_MODULUS_DEFAULT / (2.0 * (1.0 + POISSON_RATIO_DEFAULT)),
            "orthotropic: in-plane shear modulus G12 (default E/(2(1+nu)): see modulus_1)",
        ),
        Some(0.0),
        None,
    ),
    real(
        "poisson_ratio_12",
        Parameter,
        "1",
        POISSON_RATIO_DEFAULT,
        "orthotropic: major Poisson's ratio nu12 (nu21 = nu12 E2/E1), |nu12| < \
         sqrt(modulus_1/modulus_2) (default nu: see modulus_1)",
    ),
    bounded(
        real(
            "areal_density",
            Parameter,
            "kg/m2",
            7.5,
            "mass per unit area of the plate",
        ),
        Some(0.0),
        None,
    ),
    bounded(
        real(
            "hub_radius",
            Parameter,
            "m",
            0.0,
            "distance R from the plate-frame origin O_p to the clamped edge along b1",
        ),
        Some(0.0),
        None,
    ),
    real(
        "mount_position_1",
        Parameter,
        "m",
        0.0,
        "plate-frame origin O_p relative to O, a1 component",
    ),
    real(
        "mount_position_2",
        Parameter,
        "m",
        0.0,
        "plate-frame origin O_p relative to O, a2 component",
    ),
    real(
        "mount_position_3",
        Parameter,
        "m",
        0.0,
        "plate-frame origin O_p relative to O, a3 component",
    ),
    real(
        "mount_yaw",
        Parameter,
        "rad",
        0.0,
        "plate-frame orientation C = Rz(yaw) Ry(pitch) Rx(roll): first angle, about z",
    ),
    real(
        "mount_pitch",
        Parameter,
        "rad",
        0.0,
        "plate-frame orientation C = Rz(yaw) Ry(pitch) Rx(roll): second angle, about y'",
    ),
    real(
        "mount_roll",
        Parameter,
        "rad",
        0.0,
        "plate-frame orientation C = Rz(yaw) Ry(pitch) Rx(roll): third angle, about x''",
    ),
    Variable {
        name: "n_elements_length",
        causality: Parameter,
        ty: VarType::Integer,
        unit: "",
        start: 8.0,
        min: Some(1.0),
        max: Some(200.0),
        description: "finite elements along the length",
    },
    Variable {
        name: "n_elements_width",
        causality: Parameter,
        ty: VarType::Integer,
        unit: "",
        start: 4.0,
        min: Some(2.0),
        max: Some(100.0),
        description: "finite elements across the width (even: a node line on the centreline)",
    },
    Variable {
        name: "dynamic_stiffening",
        causality: Parameter,
        ty: VarType::Boolean,
        unit: "",
        start: 1.0,
        min: None,
        max: None,
        description: "true: present model with the dynamic-stiffness terms; false: traditional model",
    },
    Variable {
        name: "discretization",
        causality: Parameter,
        ty: VarType::Enumeration("Discretization", DISCRETIZATION_ITEMS),
        unit: "",
        start: 1.0,
        min: Some(1.0),
        max: Some(3.0),
        description: "finite_elements (1), assumed_modes (2) or fe_modes (3, reduced order)",
    },
    Variable {
        name: "n_modes_length",
        causality: Parameter,
        ty: VarType::Integer,
        unit: "",
        start: 4.0,
        min: Some(1.0),
        max: Some(6.0),
        description: "assumed modes: clamped-free beam functions along the length",
    },
    Variable {
        name: "n_modes_width",
        causality: Parameter,
        ty: VarType::Integer,
        unit: "",
        start: 3.0,
        min: Some(1.0),
        max: Some(6.0),
        description: "assumed modes: free-free beam functions across the width (1 and y included)",
    },
    Variable {
        name: "n_modes",
        causality: Parameter,
        ty: VarType::Integer,
        unit: "",
        start: 6.0,
        min: Some(1.0),
        max: Some(60.0),
        description: "fe_modes: free-vibration modes kept (plus the static correction of the hub loads)",
    },
    bounded(
        real(
            "rayleigh_alpha",
            Parameter,
            "1/s",
            0.0,
            "mass-proportional Rayleigh damping",
        ),
        Some(0.0),
        None,
    ),
    bounded(
        real(
            "rayleigh_beta",
            Parameter,
            "s",
            0.0,
            "stiffness-proportional Rayleigh damping",
        ),
        Some(0.0),
        None,
    ),
    bounded(
        real(
            "tip_mass",
            Parameter,
            "kg",
            0.0,
            "tip body: mass, a rigid body attached at (tip_x, tip_y) on the mid-plane (0: none)",
        ),
        Some(0.0),
        None,
    ),
    bounded(
        real(
            "tip_inertia_1",
            Parameter,
            "kg.m2",
            0.0,
            "tip body: principal moment of inertia about its centre of mass, along b1",
        ),
        Some(0.0),
        None,
    ),
    bounded(
        real(
            "tip_inertia_2",
            Parameter,
            "kg.m2",
            0.0,
            "tip body: principal moment of inertia about its centre of mass, along b2",
        ),
        Some(0.0),
        None,
    ),
    bounded(
        real(
            "tip_inertia_3",
            Parameter,
            "kg.m2",
            0.0,
            "tip body: principal moment of inertia about its centre of mass, along b3",
        ),
        Some(0.0),
        None,
    ),
    real(
        "tip_x",
        Parameter,
        "m",
        1.0,
        "tip body: attachment point's distance from the root along b1, 0 < tip_x <= length \
         (checked only with a tip body; the default is the default length)",
    ),
    real(
        "tip_y",
        Parameter,
        "m",
        0.0,
        "tip body: attachment point's y, |tip_y| <= width/2 (checked only with a tip body)",
    ),
    bounded(
        real(
            "damping_ratio",
            Parameter,
            "1",
            0.0,
            "modal damping ratio of every mode of the plate at rest (clamped, hub at rest), \
             kept as it is under spin; on top of the Rayleigh damping",
        ),
        Some(0.0),
        Some(1.0),
    ),
    bounded(
        real(
            "damping_ratio_1",
            Parameter,
            "1",
            0.0,
            "modal damping ratio of the lowest mode at rest where > 0 (0: damping_ratio)",
        ),
        Some(0.0),
        Some(1.0),
    ),
    bounded(
        real(
            "damping_ratio_2",
            Parameter,
            "1",
            0.0,
            "modal damping ratio of the second mode at rest where > 0 (0: damping_ratio)",
        ),
        Some(0.0),
        Some(1.0),
    ),
    bounded(
        real(
            "damping_ratio_3",
            Parameter,
            "1",
            0.0,
            "modal damping ratio of the third mode at rest where > 0 (0: damping_ratio)",
        ),
        Some(0.0),
        Some(1.0),
    ),
    bounded(
        real(
            "max_internal_step",
            Parameter,
            "s",
            0.01,
            "largest internal (generalized-alpha) time step",
        ),
        Some(0.0),
        Some(1.0),
    ),
    bounded(
        real(
            "spectral_radius",
            Parameter,
            "",
            SPECTRAL_RADIUS_DEFAULT,
            "generalized-alpha spectral radius at infinite frequency: 1 = trapezoidal rule \
             (no numerical damping), smaller values damp the unresolved in-plane modes that \
             held inputs excite",
        ),
        Some(0.0),
        Some(1.0),
    ),
];

/// Results (outputs).
const OUTPUTS: &[Variable] = &[
    real(
        "tip_u3",
        Output,
        "m",
        0.0,
        "u3 (along the plate normal b3) at the free-edge midpoint (x = R+L, y = 0)",
    ),
    real(
        "tip_u3_corner_pos",
        Output,
        "m",
        0.0,
        "u3 at the free corner y = +W/2",
    ),
    real(
        "tip_u3_corner_neg",
        Output,
        "m",
        0.0,
        "u3 at the free corner y = -W/2",
    ),
    real(
        "tip_position_1",
        Output,
        "m",
        0.0,
        "deformed free-edge midpoint relative to O, a1 component",
    ),
    real(
        "tip_position_2",
        Output,
        "m",
        0.0,
        "deformed free-edge midpoint relative to O, a2 component",
    ),
    real(
        "tip_position_3",
        Output,
        "m",
        0.0,
        "deformed free-edge midpoint relative to O, a3 component",
    ),
    real(
        "root_force_1",
        Output,
        "N",
        0.0,
        "force of the plate on the hub along a1, rigid part included",
    ),
    real(
        "root_force_2",
        Output,
        "N",
        0.0,
        "force of the plate on the hub along a2, rigid part included",
    ),
    real(
        "root_force_3",
        Output,
        "N",
        0.0,
        "force of the plate on the hub along a3, rigid part included",
    ),
    real(
        "root_moment_1",
        Output,
        "N.m",
        0.0,
        "moment about O of the plate on the hub, a1 component, rigid part included",
    ),
    real(
        "root_moment_2",
        Output,
        "N.m",
        0.0,
        "moment about O of the plate on the hub, a2 component, rigid part included",
    ),
    real(
        "root_moment_3",
        Output,
        "N.m",
        0.0,
        "moment about O of the plate on the hub, a3 component, rigid part included",
    ),
    real(
        "root_force_elastic_1",
        Output,
        "N",
        0.0,
        "elastic part of root_force_1 (total minus rigid plate)",
    ),
    real(
        "root_force_elastic_2",
        Output,
        "N",
        0.0,
        "elastic part of root_force_2",
    ),
    real(
        "root_force_elastic_3",
        Output,
        "N",
        0.0,
        "elastic part of root_force_3",
    ),
    real(
        "root_moment_elastic_1",
        Output,
        "N.m",
        0.0,
        "elastic part of root_moment_1",
    ),
    real(
        "root_moment_elastic_2",
        Output,
        "N.m",
        0.0,
        "elastic part of root_moment_2",
    ),
    real(
        "root_moment_elastic_3",
        Output,
        "N.m",
        0.0,
        "elastic part of root_moment_3",
    ),
    real(
        "strain_energy",
        Output,
        "J",
        0.0,
        "elastic strain energy (membrane + bending)",
    ),
    real(
        "root_edge_moment_max",
        Output,
        "N.m/m",
        0.0,
        "largest |m_x| along the clamped edge: the bending moment per unit width at the root \
         nodes, from the clamp's reactions",
    ),
    real(
        "root_edge_force_mean",
        Output,
        "N/m",
        0.0,
        "membrane force n_x averaged over the clamped edge (tension positive; n_x itself is \
         singular at the clamped-free corners)",
    ),
    real(
        "root_strain_max",
        Output,
        "1",
        0.0,
        "largest |strain_x| at the root on the surfaces z = +-h/2: |n_x mean|/A11 + (h/2) \
         root_edge_moment_max/D11",
    ),
    real(
        "root_stress_max",
        Output,
        "Pa",
        0.0,
        "largest |stress_x| at the root on the surfaces z = +-h/2: Q11 root_strain_max",
    ),
];

const N_ROWS: usize = INPUTS.len() + PLATE_PARAMETERS.len() + OUTPUTS.len();

pub const VARIABLES: &[Variable] = &concat::<N_ROWS>(&[INPUTS, PLATE_PARAMETERS, OUTPUTS]);

pub const ARRAYS: &[ArrayVariable] = &[
    ArrayVariable {
        name: "deflection_u3",
        unit: "m",
        dimensions: &[
            Dimension::Parameter("n_elements_length"),
            Dimension::Parameter("n_elements_width"),
            Dimension::Fixed(4),
        ],
        description: "u3 at the four corners of every element [i][j][c]: element i along the \
                      length from the root, j across the width from y = -W/2, corners \
                      counter-clockwise from (x_i, y_j): (x_i, y_j), (x_i+1, y_j), \
                      (x_i+1, y_j+1), (x_i, y_j+1)",
    },
    ArrayVariable {
        name: "root_edge_moment",
        unit: "N.m/m",
        dimensions: &[
            Dimension::Parameter("n_elements_width"),
            Dimension::Fixed(2),
        ],
        description: "bending moment per unit width m_x at the root nodes, as the two root \
                      corners of every root element [j][c]: element j across the width from \
                      y = -W/2, c = 0 at y_j, c = 1 at y_j+1 (a shared node once per element)",
    },
];

/// How the outputs depend on the inputs: the root loads come from the plate's acceleration
/// field and feed through from every input; deflections and strain energy are functions of the
/// displacement state alone; the tip position too, but it starts at the geometry and the mount.
/// The root stress comes from the clamp's reactions, which read the acceleration: it feeds
/// through (the array root_edge_moment too; an array not listed is a function of the state).
const DEPENDENCE: &[(&str, Dependence)] = &[
    ("tip_u3", Dependence::State),
    ("tip_u3_corner_pos", Dependence::State),
    ("tip_u3_corner_neg", Dependence::State),
    ("tip_position_1", Dependence::StateParametersAtInit),
    ("tip_position_2", Dependence::StateParametersAtInit),
    ("tip_position_3", Dependence::StateParametersAtInit),
    ("root_force_1", Dependence::Feedthrough),
    ("root_force_2", Dependence::Feedthrough),
    ("root_force_3", Dependence::Feedthrough),
    ("root_moment_1", Dependence::Feedthrough),
    ("root_moment_2", Dependence::Feedthrough),
    ("root_moment_3", Dependence::Feedthrough),
    ("root_force_elastic_1", Dependence::Feedthrough),
    ("root_force_elastic_2", Dependence::Feedthrough),
    ("root_force_elastic_3", Dependence::Feedthrough),
    ("root_moment_elastic_1", Dependence::Feedthrough),
    ("root_moment_elastic_2", Dependence::Feedthrough),
    ("root_moment_elastic_3", Dependence::Feedthrough),
    ("strain_energy", Dependence::State),
    ("root_edge_moment_max", Dependence::Feedthrough),
    ("root_edge_force_mean", Dependence::Feedthrough),
    ("root_strain_max", Dependence::Feedthrough),
    ("root_stress_max", Dependence::Feedthrough),
    ("root_edge_moment", Dependence::Feedthrough),
];

pub const MODEL: ModelTable = ModelTable {
    model_identifier: "FlexPlate",
    description: "Thin rectangular cantilever plate clamped to a hub in large prescribed motion, \
                  with dynamic stiffening (Jiang & Li first-order coupling model)",
    variables: VARIABLES,
    arrays: ARRAYS,
    dependence: DEPENDENCE,
    // Exact partial derivatives of the outputs with respect to the inputs.
    provides_directional_derivatives: true,
};

/// Value reference of the array `ARRAYS[index]`.
pub const fn array_value_reference(index: usize) -> u32 {
    MODEL.array_value_reference(index)
}

/// Whether the parameter `name` sizes an array (FMI 3.0: a structural parameter).
pub const fn is_structural(name: &str) -> bool {
    MODEL.is_structural(name)
}

/// Row index of a variable by name (its value reference); `None` when there is no such variable.
pub const fn index_of(name: &str) -> Option<usize> {
    MODEL.index_of(name)
}
