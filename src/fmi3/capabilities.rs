// What the FMI 3.0 description declares and the FMI 3 runtime honours. Data only: build.rs
// `include!`s this file to render modelDescription/fmi3/modelDescription.xml, and `src/fmi3/`
// reads the same constants, so the XML and the code cannot disagree.

/// `providesDirectionalDerivatives`: fmi3GetDirectionalDerivative. Off until the exact
/// output-by-input Jacobian of the plate lands; the runtime refuses with a message meanwhile.
pub const PROVIDES_DIRECTIONAL_DERIVATIVES: bool = false;

/// `providesAdjointDerivatives`: fmi3GetAdjointDerivative (the transposed Jacobian times a seed).
pub const PROVIDES_ADJOINT_DERIVATIVES: bool = false;

/// Value reference of the independent variable `time`, which FMI 3 requires and FMI 2 leaves
/// implicit. Outside the table's row indices (the FMI 2 value references), so adding rows to the
/// table never moves it or lets a row take it.
pub const TIME_VALUE_REFERENCE: u32 = 1_000_000;
