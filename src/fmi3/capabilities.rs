// What the model descriptions declare and the runtime honours. Data only: build.rs
// `include!`s this file to render modelDescription/fmi3/modelDescription.xml, and `src/fmi3/`
// reads the same constants, so the XML and the code cannot disagree.

/// `providesDirectionalDerivatives`: fmi3GetDirectionalDerivative, from the plate's exact
/// output-by-input derivatives (the same as fmi2GetDirectionalDerivative's).
pub const PROVIDES_DIRECTIONAL_DERIVATIVES: bool = true;

/// `providesAdjointDerivatives`: fmi3GetAdjointDerivative (the transposed Jacobian times a seed).
pub const PROVIDES_ADJOINT_DERIVATIVES: bool = true;

/// Value reference of the independent variable `time`, which FMI 3 requires and FMI 2 leaves
/// implicit. Outside the table's row indices (the FMI 2 value references), so adding rows to the
/// table never moves it or lets a row take it.
pub const TIME_VALUE_REFERENCE: u32 = 1_000_000;

/// Outputs that are functions of the displacement state alone: no direct feedthrough.
pub const STATE_ONLY_OUTPUTS: &[&str] = &[
    "tip_u3",
    "tip_u3_corner_pos",
    "tip_u3_corner_neg",
    "tip_position_1",
    "tip_position_2",
    "tip_position_3",
    "strain_energy",
];

/// Outputs built from the plate's acceleration field: they feed through from every input.
pub const FEEDTHROUGH_PREFIX: &str = "root_";

/// Outputs whose initial value depends on the parameters although not on the inputs (the plate
/// starts at rest): the tip position is the geometry and the mount.
pub const PARAMETER_ONLY_AT_INIT_PREFIX: &str = "tip_position_";
