// THE variable table of the FlexSpacecraft FMU (docs/SPACECRAFT.md; the types: `types.rs`): a free hub
// driven by external loads, carrying n_plates of FlexPlate's plates. Data only: build.rs
// `include!`s this file to render modelDescription/flexspacecraft/{fmi2,fmi3}/
// modelDescription.xml. The plate parameters are FlexPlate's rows (names, defaults, ranges).

use super::Causality::{Input, Output, Parameter};
use super::flexplate::PLATE_PARAMETERS;
use super::*;

/// External loads on the hub and the reaction wheels' momentum (inputs), hub (a) components.
const INPUTS: &[Variable] = &[
    real(
        "torque_1",
        Input,
        "N.m",
        0.0,
        "external torque on the hub about O, a1 component",
    ),
    real(
        "torque_2",
        Input,
        "N.m",
        0.0,
        "external torque on the hub about O, a2 component",
    ),
    real(
        "torque_3",
        Input,
        "N.m",
        0.0,
        "external torque on the hub about O, a3 component",
    ),
    real(
        "force_1",
        Input,
        "N",
        0.0,
        "external force on the hub at O, a1 component",
    ),
    real(
        "force_2",
        Input,
        "N",
        0.0,
        "external force on the hub at O, a2 component",
    ),
    real(
        "force_3",
        Input,
        "N",
        0.0,
        "external force on the hub at O, a3 component",
    ),
    real(
        "wheel_momentum_1",
        Input,
        "N.m.s",
        0.0,
        "angular momentum of the reaction wheels relative to the hub, a1 component (their \
         gyroscopic term enters the hub's equation; their motor's reaction -dh/dt is the \
         user's, through torque_1..3)",
    ),
    real(
        "wheel_momentum_2",
        Input,
        "N.m.s",
        0.0,
        "angular momentum of the reaction wheels relative to the hub, a2 component",
    ),
    real(
        "wheel_momentum_3",
        Input,
        "N.m.s",
        0.0,
        "angular momentum of the reaction wheels relative to the hub, a3 component",
    ),
];

/// The hub's parameters; the plate parameters follow them.
const HUB_PARAMETERS: &[Variable] = &[
    bounded(
        real(
            "hub_mass",
            Parameter,
            "kg",
            50.0,
            "hub mass (its centre of mass is O), > 0",
        ),
        Some(0.0),
        None,
    ),
    bounded(
        real(
            "hub_inertia_11",
            Parameter,
            "kg.m2",
            5.0,
            "hub inertia tensor about O, J11",
        ),
        Some(0.0),
        None,
    ),
    bounded(
        real(
            "hub_inertia_22",
            Parameter,
            "kg.m2",
            5.0,
            "hub inertia tensor about O, J22",
        ),
        Some(0.0),
        None,
    ),
    bounded(
        real(
            "hub_inertia_33",
            Parameter,
            "kg.m2",
            5.0,
            "hub inertia tensor about O, J33",
        ),
        Some(0.0),
        None,
    ),
    real(
        "hub_inertia_12",
        Parameter,
        "kg.m2",
        0.0,
        "hub inertia tensor about O, J12 = -integral of x y dm (the tensor must be positive \
         definite)",
    ),
    real(
        "hub_inertia_13",
        Parameter,
        "kg.m2",
        0.0,
        "hub inertia tensor about O, J13 = -integral of x z dm",
    ),
    real(
        "hub_inertia_23",
        Parameter,
        "kg.m2",
        0.0,
        "hub inertia tensor about O, J23 = -integral of y z dm",
    ),
    Variable {
        name: "n_plates",
        causality: Parameter,
        ty: VarType::Integer,
        unit: "",
        start: 2.0,
        min: Some(1.0),
        max: Some(4.0),
        description: "plates on the hub; plate k is the mounted plate turned about a3 by \
                      2 pi (k - 1) / n_plates",
    },
    real(
        "omega_start_1",
        Parameter,
        "rad/s",
        0.0,
        "hub angular velocity at the start, a1 component (the plates start in their steady \
         deflection at that spin)",
    ),
    real(
        "omega_start_2",
        Parameter,
        "rad/s",
        0.0,
        "hub angular velocity at the start, a2 component",
    ),
    real(
        "omega_start_3",
        Parameter,
        "rad/s",
        0.0,
        "hub angular velocity at the start, a3 component",
    ),
];

/// Results (outputs).
const OUTPUTS: &[Variable] = &[
    real(
        "omega_1",
        Output,
        "rad/s",
        0.0,
        "hub angular velocity, a1 component",
    ),
    real(
        "omega_2",
        Output,
        "rad/s",
        0.0,
        "hub angular velocity, a2 component",
    ),
    real(
        "omega_3",
        Output,
        "rad/s",
        0.0,
        "hub angular velocity, a3 component",
    ),
    real(
        "domega_1",
        Output,
        "rad/s2",
        0.0,
        "hub angular acceleration, a1 component",
    ),
    real(
        "domega_2",
        Output,
        "rad/s2",
        0.0,
        "hub angular acceleration, a2 component",
    ),
    real(
        "domega_3",
        Output,
        "rad/s2",
        0.0,
        "hub angular acceleration, a3 component",
    ),
    real(
        "accel_1",
        Output,
        "m/s2",
        0.0,
        "acceleration of O, a1 component (FlexPlate's a0)",
    ),
    real(
        "accel_2",
        Output,
        "m/s2",
        0.0,
        "acceleration of O, a2 component",
    ),
    real(
        "accel_3",
        Output,
        "m/s2",
        0.0,
        "acceleration of O, a3 component",
    ),
    real(
        "attitude_q0",
        Output,
        "1",
        0.0,
        "unit quaternion (scalar first) of the rotation taking a components to inertial e \
         components, scalar part (a = e at t = 0)",
    ),
    real(
        "attitude_q1",
        Output,
        "1",
        0.0,
        "attitude quaternion, first vector component",
    ),
    real(
        "attitude_q2",
        Output,
        "1",
        0.0,
        "attitude quaternion, second vector component",
    ),
    real(
        "attitude_q3",
        Output,
        "1",
        0.0,
        "attitude quaternion, third vector component",
    ),
    real(
        "position_1",
        Output,
        "m",
        0.0,
        "position of O, e1 component (0 at t = 0)",
    ),
    real(
        "position_2",
        Output,
        "m",
        0.0,
        "position of O, e2 component",
    ),
    real(
        "position_3",
        Output,
        "m",
        0.0,
        "position of O, e3 component",
    ),
    real(
        "velocity_1",
        Output,
        "m/s",
        0.0,
        "velocity of O, e1 component",
    ),
    real(
        "velocity_2",
        Output,
        "m/s",
        0.0,
        "velocity of O, e2 component",
    ),
    real(
        "velocity_3",
        Output,
        "m/s",
        0.0,
        "velocity of O, e3 component",
    ),
    real(
        "tip_u3_1",
        Output,
        "m",
        0.0,
        "tip_u3 of plate 1 (u3 at its free-edge midpoint)",
    ),
    real(
        "tip_u3_2",
        Output,
        "m",
        0.0,
        "tip_u3 of plate 2 (0 when n_plates < 2)",
    ),
    real(
        "tip_u3_3",
        Output,
        "m",
        0.0,
        "tip_u3 of plate 3 (0 when n_plates < 3)",
    ),
    real(
        "tip_u3_4",
        Output,
        "m",
        0.0,
        "tip_u3 of plate 4 (0 when n_plates < 4)",
    ),
    real(
        "plates_force_1",
        Output,
        "N",
        0.0,
        "force of the plates on the hub, a1 component",
    ),
    real(
        "plates_force_2",
        Output,
        "N",
        0.0,
        "force of the plates on the hub, a2 component",
    ),
    real(
        "plates_force_3",
        Output,
        "N",
        0.0,
        "force of the plates on the hub, a3 component",
    ),
    real(
        "plates_moment_1",
        Output,
        "N.m",
        0.0,
        "moment of the plates on the hub about O, a1 component",
    ),
    real(
        "plates_moment_2",
        Output,
        "N.m",
        0.0,
        "moment of the plates on the hub about O, a2 component",
    ),
    real(
        "plates_moment_3",
        Output,
        "N.m",
        0.0,
        "moment of the plates on the hub about O, a3 component",
    ),
    real(
        "angular_momentum_1",
        Output,
        "N.m.s",
        0.0,
        "the whole system's angular momentum about the inertial origin, e1 component",
    ),
    real(
        "angular_momentum_2",
        Output,
        "N.m.s",
        0.0,
        "the whole system's angular momentum, e2 component",
    ),
    real(
        "angular_momentum_3",
        Output,
        "N.m.s",
        0.0,
        "the whole system's angular momentum, e3 component",
    ),
    real(
        "linear_momentum_1",
        Output,
        "N.s",
        0.0,
        "the whole system's linear momentum, e1 component",
    ),
    real(
        "linear_momentum_2",
        Output,
        "N.s",
        0.0,
        "the whole system's linear momentum, e2 component",
    ),
    real(
        "linear_momentum_3",
        Output,
        "N.s",
        0.0,
        "the whole system's linear momentum, e3 component",
    ),
    real(
        "kinetic_energy",
        Output,
        "J",
        0.0,
        "the whole system's kinetic energy",
    ),
    real(
        "strain_energy",
        Output,
        "J",
        0.0,
        "the plates' elastic strain energy",
    ),
    real(
        "total_energy",
        Output,
        "J",
        0.0,
        "kinetic plus strain energy (conserved without damping and external loads)",
    ),
];

const N_ROWS: usize = INPUTS.len() + HUB_PARAMETERS.len() + PLATE_PARAMETERS.len() + OUTPUTS.len();

pub const VARIABLES: &[Variable] =
    &concat::<N_ROWS>(&[INPUTS, HUB_PARAMETERS, PLATE_PARAMETERS, OUTPUTS]);

pub const ARRAYS: &[ArrayVariable] = &[];

/// Feedthrough: the accelerations and the plates' loads depend on the inputs at the same
/// instant (they jump with the loads and with the wheels' gyroscopic term); the angular
/// momentum on the wheels' momentum alone (it adds to the hub's); rates, attitude, position,
/// tips, the linear momentum and the energies (the wheels' motion relative to the hub is not
/// in them) on none, so a controller that reads rates and attitude closes its loop without
/// an algebraic loop. At the start the spin, deflections, momenta and energies follow
/// omega_start (the parameters); attitude, position and velocity are the identity and zero.
const WHEELS: &[&str] = &["wheel_momentum_1", "wheel_momentum_2", "wheel_momentum_3"];

const DEPENDENCE: &[(&str, Dependence)] = &[
    ("omega_1", Dependence::StateParametersAtInit),
    ("omega_2", Dependence::StateParametersAtInit),
    ("omega_3", Dependence::StateParametersAtInit),
    ("domega_1", Dependence::Feedthrough),
    ("domega_2", Dependence::Feedthrough),
    ("domega_3", Dependence::Feedthrough),
    ("accel_1", Dependence::Feedthrough),
    ("accel_2", Dependence::Feedthrough),
    ("accel_3", Dependence::Feedthrough),
    ("attitude_q0", Dependence::State),
    ("attitude_q1", Dependence::State),
    ("attitude_q2", Dependence::State),
    ("attitude_q3", Dependence::State),
    ("position_1", Dependence::State),
    ("position_2", Dependence::State),
    ("position_3", Dependence::State),
    ("velocity_1", Dependence::State),
    ("velocity_2", Dependence::State),
    ("velocity_3", Dependence::State),
    ("tip_u3_1", Dependence::StateParametersAtInit),
    ("tip_u3_2", Dependence::StateParametersAtInit),
    ("tip_u3_3", Dependence::StateParametersAtInit),
    ("tip_u3_4", Dependence::StateParametersAtInit),
    ("plates_force_1", Dependence::Feedthrough),
    ("plates_force_2", Dependence::Feedthrough),
    ("plates_force_3", Dependence::Feedthrough),
    ("plates_moment_1", Dependence::Feedthrough),
    ("plates_moment_2", Dependence::Feedthrough),
    ("plates_moment_3", Dependence::Feedthrough),
    ("angular_momentum_1", Dependence::FeedthroughOf(WHEELS)),
    ("angular_momentum_2", Dependence::FeedthroughOf(WHEELS)),
    ("angular_momentum_3", Dependence::FeedthroughOf(WHEELS)),
    ("linear_momentum_1", Dependence::StateParametersAtInit),
    ("linear_momentum_2", Dependence::StateParametersAtInit),
    ("linear_momentum_3", Dependence::StateParametersAtInit),
    ("kinetic_energy", Dependence::StateParametersAtInit),
    ("strain_energy", Dependence::StateParametersAtInit),
    ("total_energy", Dependence::StateParametersAtInit),
];

pub const MODEL: ModelTable = ModelTable {
    model_identifier: "FlexSpacecraft",
    description: "Free rigid hub (spacecraft bus) carrying n_plates thin cantilever plates, \
                  driven by external torques and forces; hub and plates integrated together \
                  (FlexPlate's plate model, one Lagrangian)",
    variables: VARIABLES,
    arrays: ARRAYS,
    dependence: DEPENDENCE,
    // The exact tangent of the instant's coupled hub and plate accelerations
    // (`spacecraft::derivative`).
    provides_directional_derivatives: true,
};

/// Row index of a variable by name (its value reference); `None` when there is no such variable.
pub const fn index_of(name: &str) -> Option<usize> {
    MODEL.index_of(name)
}
