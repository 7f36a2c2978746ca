// The types of the variable tables (one per model: `flexplate.rs`, `flexspacecraft.rs`). Data
// only: build.rs `include!`s this file and the tables to render the model descriptions, and the
// crate uses them for value references, start values and the valid ranges that parameter
// validation reports. Rows are in ModelVariables order; value references are the row indices,
// so inserting a row can never make the XML and the code disagree.

/// FMI causality of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
}

/// FMI base type of a variable. Enumerations carry their items (name, description), numbered
/// from 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    Enumeration(&'static str, &'static [(&'static str, &'static str)]),
}

/// One scalar variable. `start` is the start value (for Integer, Boolean and Enumeration the
/// value as f64: 0/1 for Boolean). `min`/`max` bound the valid range (inclusive unless the
/// parameter validation says otherwise); `None` means unbounded.
#[derive(Clone, Copy, Debug)]
pub struct Variable {
    pub name: &'static str,
    pub causality: Causality,
    pub ty: VarType,
    pub unit: &'static str,
    pub start: f64,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub description: &'static str,
}

pub const fn real(
    name: &'static str,
    causality: Causality,
    unit: &'static str,
    start: f64,
    description: &'static str,
) -> Variable {
    Variable {
        name,
        causality,
        ty: VarType::Real,
        unit,
        start,
        min: None,
        max: None,
        description,
    }
}

pub const fn bounded(v: Variable, min: Option<f64>, max: Option<f64>) -> Variable {
    Variable { min, max, ..v }
}

/// The size of one dimension of an array variable (FMI 3.0 `<Dimension>`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dimension {
    /// The value of a parameter of the table (by name), which FMI 3.0 then declares a
    /// structural parameter (UInt64, set in Configuration Mode).
    Parameter(&'static str),
    Fixed(u64),
}

/// An array output: FMI 3.0 only (FMI 2.0 has no arrays). Its value reference follows the
/// table's rows: `VARIABLES.len() + index in ARRAYS`.
#[derive(Clone, Copy, Debug)]
pub struct ArrayVariable {
    pub name: &'static str,
    pub unit: &'static str,
    pub dimensions: &'static [Dimension],
    pub description: &'static str,
}

/// Which inputs an output depends on at a communication point (FMI `<Outputs>`), and which
/// knowns before the end of initialization (`<InitialUnknowns>`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dependence {
    /// Direct feedthrough: every input (and at initialization every input and parameter).
    Feedthrough,
    /// Direct feedthrough of the named inputs only (and at initialization of them and every
    /// parameter): the state and those inputs.
    FeedthroughOf(&'static [&'static str]),
    /// A function of the state alone; at initialization of no known either.
    State,
    /// A function of the state alone; its initial value depends on the parameters (FMI 3.0's
    /// InitialUnknowns say so; FMI 2.0's list no known for it, as FlexPlate always did).
    StateParametersAtInit,
}

impl Dependence {
    /// Whether an output of this dependence depends at once on the input `input` at a
    /// communication point (false for a row that is not an input).
    pub fn on_input(&self, input: &Variable) -> bool {
        input.causality == Causality::Input
            && match self {
                Dependence::Feedthrough => true,
                Dependence::FeedthroughOf(names) => names.contains(&input.name),
                Dependence::State | Dependence::StateParametersAtInit => false,
            }
    }

    /// Whether an output of this dependence depends on the known `known` (an input or a
    /// parameter) at initialization. `StateParametersAtInit`'s parameters are left to the
    /// caller (FMI 2's descriptions list none of them, FMI 3's all).
    pub fn on_known_at_init(&self, known: &Variable) -> bool {
        match self {
            Dependence::Feedthrough | Dependence::FeedthroughOf(_) => {
                known.causality == Causality::Parameter || self.on_input(known)
            }
            Dependence::State | Dependence::StateParametersAtInit => false,
        }
    }
}

/// One model: its variable table and what its descriptions declare beyond the rows.
#[derive(Clone, Copy, Debug)]
pub struct ModelTable {
    /// `modelName` and `modelIdentifier` (the shared library's name).
    pub model_identifier: &'static str,
    /// `description` of `<fmiModelDescription>`.
    pub description: &'static str,
    pub variables: &'static [Variable],
    /// FMI 3.0 only: value references `variables.len() + index`.
    pub arrays: &'static [ArrayVariable],
    /// The dependence of every output (by name); every output must be listed.
    pub dependence: &'static [(&'static str, Dependence)],
    /// `providesDirectionalDerivative(s)` (and FMI 3's adjoint, built from them).
    pub provides_directional_derivatives: bool,
}

impl ModelTable {
    /// Row index of a variable by name (its value reference); `None` when there is none.
    pub const fn index_of(&self, name: &str) -> Option<usize> {
        index_in(self.variables, name)
    }

    /// Value reference of the array `arrays[index]`.
    pub const fn array_value_reference(&self, index: usize) -> u32 {
        (self.variables.len() + index) as u32
    }

    /// Whether the parameter `name` sizes an array (FMI 3.0: a structural parameter).
    pub const fn is_structural(&self, name: &str) -> bool {
        structural_in(self.arrays, name)
    }

    /// The dependence of the output `name`; `None` when it is not classified.
    pub fn dependence_of(&self, name: &str) -> Option<Dependence> {
        self.dependence
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, d)| *d)
    }

    /// The dependence of an array output: as its table lists it, or a function of the state
    /// alone when it is not listed.
    pub fn array_dependence(&self, array: &ArrayVariable) -> Dependence {
        self.dependence_of(array.name).unwrap_or(Dependence::State)
    }
}

/// Row index of `name` in `variables`.
pub const fn index_in(variables: &[Variable], name: &str) -> Option<usize> {
    let mut i = 0;
    while i < variables.len() {
        if const_str_eq(variables[i].name, name) {
            return Some(i);
        }
        i += 1;
    }
    None
}

/// Whether the parameter `name` sizes one of `arrays`.
pub const fn structural_in(arrays: &[ArrayVariable], name: &str) -> bool {
    let mut a = 0;
    while a < arrays.len() {
        let dims = arrays[a].dimensions;
        let mut d = 0;
        while d < dims.len() {
            if let Dimension::Parameter(p) = dims[d]
                && const_str_eq(p, name)
            {
                return true;
            }
            d += 1;
        }
        a += 1;
    }
    false
}

/// The rows of `parts` one after the other (N their total count; a compile error otherwise).
pub const fn concat<const N: usize>(parts: &[&[Variable]]) -> [Variable; N] {
    let mut out = [parts[0][0]; N];
    let (mut at, mut p) = (0, 0);
    while p < parts.len() {
        let mut i = 0;
        while i < parts[p].len() {
            out[at] = parts[p][i];
            at += 1;
            i += 1;
        }
        p += 1;
    }
    if at != N {
        panic!("concat: N is not the number of rows");
    }
    out
}

const fn const_str_eq(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}
