//! The operations of the fmi3_call_sequence target (shared with make_seeds, which writes seed
//! inputs that decode to them). Fixed-size fields only, so that a seed is easy to write: each op
//! of the input's Vec<Op> is preceded by a byte with the low bit set (more to come), an
//! enum's variant is a u32 (little-endian) `t` with `t * variants >> 32` its index, then the
//! fields in order (bool: a byte, low bit; Option: a bool, then the value; numbers
//! little-endian).
#![allow(dead_code)]

use super::model;
use arbitrary::Arbitrary;
use flexplate::variables::Variable;

const VARIABLES: &[Variable] = model::TABLE.variables;

pub const TIME: u32 = flexplate::fmi3::capabilities::TIME_VALUE_REFERENCE;
/// The first array output, deflection_u3 (FMI 3.0 only), after the table's rows (FlexPlate;
/// root_edge_moment follows it); for a model without arrays (FlexSpacecraft) the first value
/// reference past the rows.
pub const ARRAY: u32 = model::TABLE.array_value_reference(0);
/// The number of array outputs, at ARRAY, ARRAY + 1, ...
pub const N_ARRAYS: u32 = model::TABLE.arrays.len() as u32;

/// Whether `vr` is an array output.
pub fn is_array(vr: u32) -> bool {
    (ARRAY..ARRAY + N_ARRAYS).contains(&vr)
}
/// The structural parameters (UInt64 in FMI 3.0), which size ARRAY (FlexPlate); in
/// FlexSpacecraft the same-named Int32 plate parameters.
pub const N_LENGTH: u32 = model::TABLE.index_of("n_elements_length").unwrap() as u32;
pub const N_WIDTH: u32 = model::TABLE.index_of("n_elements_width").unwrap() as u32;

/// Up to four value references (`n` % 5 of them).
#[derive(Arbitrary, Debug, Clone, Copy)]
pub struct Refs {
    pub n: u8,
    pub raw: [u8; 4],
}

impl Refs {
    pub fn vrs(self) -> Vec<u32> {
        let n = VARIABLES.len() as u32;
        self.raw[..(self.n % 5) as usize]
            .iter()
            .map(|&b| match b {
                255 => u32::MAX,
                254 | 253 => TIME,
                252 => TIME + 1,
                251 => ARRAY,
                250 => N_LENGTH,
                249 => N_WIDTH,
                // Mostly valid references (the table's rows, then the arrays), some just past
                // them.
                _ => b as u32 % (n + 3),
            })
            .collect()
    }
}

#[derive(Arbitrary, Debug)]
pub enum Op {
    Instantiate {
        slot: bool,
        /// 0: "fuzz", 1: blank, 2: NULL (others "fuzz").
        name: u8,
        /// 0: the token, 1: a wrong one, 2: NULL (others the token).
        token: u8,
        event_mode_used: bool,
        early_return_allowed: bool,
        required_intermediate: bool,
        logging: bool,
        resources: bool,
        /// The small mesh is set in Configuration Mode (else in Instantiated).
        configure: bool,
    },
    /// fmi3InstantiateModelExchange / fmi3InstantiateScheduledExecution: always NULL.
    InstantiateOther {
        scheduled: bool,
    },
    Free {
        slot: bool,
    },
    Enter {
        slot: bool,
        tol: Option<f64>,
        start: f64,
        stop: Option<f64>,
    },
    Exit {
        slot: bool,
    },
    Terminate {
        slot: bool,
    },
    Reset {
        slot: bool,
        /// As Instantiate's: how the small mesh is set again.
        configure: bool,
    },
    EnterConfiguration {
        slot: bool,
    },
    ExitConfiguration {
        slot: bool,
    },
    DebugLogging {
        slot: bool,
        on: bool,
        which: u8,
    },
    SetFloat64 {
        slot: bool,
        refs: Refs,
        values: [f64; 4],
        short: bool,
    },
    /// nValues (`count` % 4): 0 the right one (one per scalar, the array's size for ARRAY),
    /// 1 one short, 2 one more, 3 one per value reference (wrong when ARRAY is among them).
    GetFloat64 {
        slot: bool,
        refs: Refs,
        count: u8,
    },
    SetInt32 {
        slot: bool,
        refs: Refs,
        values: [i32; 4],
        short: bool,
    },
    GetInt32 {
        slot: bool,
        refs: Refs,
        short: bool,
    },
    SetInt64 {
        slot: bool,
        refs: Refs,
        values: [i64; 4],
        short: bool,
    },
    GetInt64 {
        slot: bool,
        refs: Refs,
        short: bool,
    },
    /// The structural parameters' type.
    SetUInt64 {
        slot: bool,
        refs: Refs,
        values: [u64; 4],
        short: bool,
    },
    GetUInt64 {
        slot: bool,
        refs: Refs,
        short: bool,
    },
    SetBoolean {
        slot: bool,
        refs: Refs,
        values: [u8; 4],
        short: bool,
    },
    GetBoolean {
        slot: bool,
        refs: Refs,
        short: bool,
    },
    /// fmi3Get/Set of a type without variables (Float32, Int8, UInt8, Int16, UInt16, UInt32,
    /// String, Binary, Clock): fmi3Error for any value reference, fmi3OK for none.
    NoVariables {
        slot: bool,
        ty: u8,
        set: bool,
        refs: Refs,
    },
    DoStep {
        slot: bool,
        at_time: bool,
        t: f64,
        h: f64,
        results: bool,
    },
    GetState {
        slot: bool,
        reuse: Option<u8>,
    },
    SetState {
        slot: bool,
        state: u8,
    },
    FreeState {
        slot: bool,
        state: u8,
    },
    Serialize {
        slot: bool,
        state: u8,
        short: bool,
        flip: Option<(u16, u8)>,
        cut: Option<u16>,
        to_other: bool,
        reuse: Option<u8>,
    },
    Derivative {
        slot: bool,
        adjoint: bool,
        unknowns: Refs,
        knowns: Refs,
        seed: [f64; 4],
        short: bool,
    },
    Dependencies {
        slot: bool,
        vr: u8,
    },
    Refused {
        slot: bool,
        which: u8,
    },
    NullArgs {
        slot: bool,
    },
}

