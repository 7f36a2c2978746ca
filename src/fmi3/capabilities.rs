// What the FMI 3 model descriptions declare and the runtime honours, beyond each model's table.
// Data only: build.rs `include!`s this file to render the FMI 3 descriptions, and `src/fmi3/`
// reads the same constants, so the XML and the code cannot disagree. (Which outputs feed through
// and whether directional derivatives are provided are per model: `variables::ModelTable`.)

/// Value reference of the independent variable `time`, which FMI 3 requires and FMI 2 leaves
/// implicit. Outside the table's row indices (the FMI 2 value references), so adding rows to the
/// table never moves it or lets a row take it.
pub const TIME_VALUE_REFERENCE: u32 = 1_000_000;
