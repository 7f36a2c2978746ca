//! What the version-neutral slave needs of a model: the [`Model`] trait, implemented by each
//! model's adapter (the models exported: [`super::registry`]). Phases, value references,
//! FMU states and their blob, logging and the guard are the slave's, written once; a model
//! brings its identity ([`Identity`]), its variable table and the slot of every row, its
//! parameters and inputs, its step, its outputs by group (computed when read,
//! [`crate::groups`]), its snapshot (the FMU state's payload) and its warnings, and optionally
//! directional derivatives and array outputs. A model knows nothing of FMI's calls.

use super::Fault;
use super::values::Slot;
use crate::error::Error;
use crate::groups::Groups;
use crate::variables::ModelTable;
use serde::Serialize;
use serde::de::DeserializeOwned;
use std::fmt::Debug;

/// What names a model to an importer, and what its serialized states carry.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Identity {
    /// `modelIdentifier`: the shared library's name (the table's).
    pub model_identifier: &'static str,
    /// The `guid` of its FMI 2 description in this build (build.rs renders it; serialized
    /// states carry it, in FMI 3 too, so a state moves between the two APIs of one build).
    pub guid: &'static str,
    /// The `instantiationToken` of its FMI 3 description in this build.
    pub instantiation_token: &'static str,
}

pub trait Model: Sized + 'static {
    /// The parameters (all fixed: set before the end of initialization).
    type Params: Clone + PartialEq + Debug + Default + Serialize + DeserializeOwned;
    /// The inputs (or their rates), in [`Slot::Input`] order: an array of f64.
    type Inputs: Copy
        + PartialEq
        + Debug
        + Default
        + Serialize
        + DeserializeOwned
        + AsRef<[f64]>
        + AsMut<[f64]>;
    /// Everything needed to continue a run exactly (it round-trips through serde).
    type Snapshot: Clone + PartialEq + Debug + Serialize + DeserializeOwned;
    /// The outputs at one instant (or their derivatives along a direction), filled group by
    /// group ([`Model::outputs_into`]).
    type Outputs: Default;
    /// A field of [`Model::Params`].
    type Param: Copy + Debug + PartialEq + Eq + 'static;
    /// A value of [`Model::Outputs`].
    type Output: Copy + Debug + PartialEq + Eq + 'static;

    /// The variable table (value reference = row).
    const TABLE: &'static ModelTable;
    /// The slot of every row of the table, built at compile time ([`super::values::build_slots`]).
    const SLOTS: &'static [Slot<Self::Param, Self::Output>];
    const IDENTITY: Identity;
    /// The first bytes of its serialized states.
    const MAGIC: &'static [u8; 8];
    /// What the messages call the model's state ("plate", "spacecraft").
    const NOUN: &'static str;

    /// Checks every parameter; the error names the first bad variable.
    fn validate(params: &Self::Params) -> Result<(), Error>;
    /// Validates, builds and starts at rest (at t = 0, zero inputs).
    fn try_new(params: &Self::Params) -> Result<Self, Error>;
    fn params(&self) -> &Self::Params;
    /// A parameter's value as f64 (Boolean 0/1, Enumeration 1-based).
    fn parameter(params: &Self::Params, which: Self::Param) -> f64;
    /// Stores `value` (already checked for its access type and finiteness).
    fn set_parameter(
        params: &mut Self::Params,
        which: Self::Param,
        value: f64,
    ) -> Result<(), Fault>;
    fn output(outputs: &Self::Outputs, which: Self::Output) -> f64;
    /// The group `which` is computed in: the outputs one pass over the state gives together.
    fn group(which: Self::Output) -> Groups;

    /// Back to the initial conditions at `t0` under the inputs `inputs`; what follows is the
    /// run of a new model, bit for bit.
    fn start_at(&mut self, t0: f64, inputs: &Self::Inputs) -> Result<(), Error>;
    /// The inputs from now on (feedthrough outputs reflect them at once).
    fn set_inputs(&mut self, inputs: &Self::Inputs) -> Result<(), Error>;
    /// The inputs' rates (order 1) over the next steps.
    fn set_rates(&mut self, rates: &Self::Inputs) -> Result<(), Error>;
    /// The inputs now (after a step: advanced by the rates).
    fn inputs(&self) -> Self::Inputs;
    /// Advances by `h`; on failure the state of the start of the step is kept.
    fn do_step(&mut self, h: f64) -> Result<(), Error>;
    /// The outputs of `groups` at the current state into their fields of `out` (the other
    /// fields are left as they are), each as an evaluation of all of them would give it.
    fn outputs_into(&self, groups: Groups, out: &mut Self::Outputs);
    /// The validity warnings raised since the last call.
    fn take_warnings(&mut self) -> Vec<String>;
    /// The end of the "ready" event message: "plate ready at t = 0 s, 120 generalized coordinates".
    fn ready(&self, t0: f64) -> String;

    fn snapshot(&self) -> Self::Snapshot;
    /// Continues from `snap`, taken with this model's parameters.
    fn restore(&mut self, snap: &Self::Snapshot) -> Result<(), Error>;
    fn snapshot_params(snap: &Self::Snapshot) -> &Self::Params;
    fn snapshot_rates(snap: &Self::Snapshot) -> Self::Inputs;
    /// Whether a model of `params` can hold `snap`, told cheaply before building one (a corrupt
    /// state naming a large mesh would otherwise cost its assembly first); why not.
    fn fits(params: &Self::Params, snap: &Self::Snapshot) -> Result<(), String>;

    /// ∂outputs/∂inputs · `direction` at the current state, exact; only if the table declares
    /// `provides_directional_derivatives`.
    fn output_derivative(&mut self, _direction: &Self::Inputs) -> Result<Self::Outputs, Fault> {
        Err(Fault::error(format!(
            "{} does not provide directional derivatives (providesDirectionalDerivative=\"false\")",
            Self::TABLE.model_identifier
        )))
    }

    /// The values of the array output `TABLE.arrays[index]`, row-major (FMI 3.0 only).
    fn array_into(&mut self, index: usize, _out: &mut Vec<f64>) {
        unreachable!(
            "{} has no array output {index}",
            Self::TABLE.model_identifier
        )
    }
}
