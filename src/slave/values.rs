//! Value references → what they address, once for a whole table.
//!
//! A value reference is a row of a model's table ([`super::Model::TABLE`]). The model's
//! [`super::Model::SLOTS`] map every row to a [`Slot`]: one of its inputs, a parameter field or an
//! output, so a get or set is an index and a `match`, never a comparison of names. The slots
//! are built at compile time by [`build_slots`] from the names a model wires: a row left
//! unwired, wired twice, or wired to a slot of another causality is a compile error, as is a
//! name the table lacks. Each model wires its own in its adapter; the lookups by value
//! reference are [`super::access`]'s. No model is named here.

use crate::variables::{Causality, Variable, index_in};

/// What a value reference addresses: an input (index into the model's inputs), a parameter
/// `P` or an output `O` of the model.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Slot<P, O> {
    Input(usize),
    Parameter(P),
    Output(O),
}

/// The row of `name`; a compile error (in [`build_slots`]) when the table has none.
const fn row(variables: &[Variable], name: &str) -> usize {
    match index_in(variables, name) {
        Some(row) => row,
        None => panic!("a model's slots wire a name its variable table does not have"),
    }
}

const fn wire<P: Copy, O: Copy, const ROWS: usize>(
    variables: &[Variable],
    slots: &mut [Option<Slot<P, O>>; ROWS],
    name: &str,
    slot: Slot<P, O>,
) {
    let r = row(variables, name);
    if slots[r].is_some() {
        panic!("a model's slots wire a row of its variable table twice");
    }
    let fits = matches!(
        (slot, variables[r].causality),
        (Slot::Input(_), Causality::Input)
            | (Slot::Parameter(_), Causality::Parameter)
            | (Slot::Output(_), Causality::Output)
    );
    if !fits {
        panic!("a model's slots wire a row to a slot of another causality");
    }
    slots[r] = Some(slot);
}

/// The slot of every row of `variables` (ROWS of them): input i is `inputs[i]`, and every
/// parameter and output is wired by name. Evaluated at compile time, so any miswiring is a
/// compile error.
pub const fn build_slots<P: Copy, O: Copy, const ROWS: usize>(
    variables: &[Variable],
    inputs: &[&str],
    parameters: &[(&str, P)],
    outputs: &[(&str, O)],
) -> [Slot<P, O>; ROWS] {
    if variables.len() != ROWS {
        panic!("build_slots: ROWS is not the number of rows of the table");
    }
    let mut wired: [Option<Slot<P, O>>; ROWS] = [None; ROWS];
    let mut i = 0;
    while i < inputs.len() {
        wire(variables, &mut wired, inputs[i], Slot::Input(i));
        i += 1;
    }
    let mut i = 0;
    while i < parameters.len() {
        wire(
            variables,
            &mut wired,
            parameters[i].0,
            Slot::Parameter(parameters[i].1),
        );
        i += 1;
    }
    let mut i = 0;
    while i < outputs.len() {
        wire(
            variables,
            &mut wired,
            outputs[i].0,
            Slot::Output(outputs[i].1),
        );
        i += 1;
    }
    let mut slots = [Slot::Input(0); ROWS];
    let mut r = 0;
    while r < ROWS {
        match wired[r] {
            Some(slot) => slots[r] = slot,
            None => panic!("a row of a model's variable table is not wired to a slot"),
        }
        r += 1;
    }
    slots
}

/// The start values of the inputs `inputs` (by name) of `variables`, in [`Slot::Input`] order.
pub const fn start_values<const N: usize>(variables: &[Variable], inputs: &[&str; N]) -> [f64; N] {
    let mut a = [0.0; N];
    let mut i = 0;
    while i < N {
        a[i] = variables[row(variables, inputs[i])].start;
        i += 1;
    }
    a
}
