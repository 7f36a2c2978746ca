//! [`AnySlave`]'s calls: each forwards to the [`Slave`](super::Slave) of the model it holds (`each!`, from
//! [`super::registry`]).

use super::fault::CallResult;
use super::log::Severity;
use super::registry::AnySlave;
use super::{Names, Phase};
use crate::variables::{ModelTable, Variable};

impl AnySlave {
    /// The variable table of the model.
    pub fn table(&self) -> &'static ModelTable {
        each!(self, s => s.table())
    }

    pub(super) fn poisoned(&self) -> bool {
        each!(self, s => s.poisoned)
    }

    pub(super) fn poison(&mut self) {
        each!(self, s => s.poisoned = true)
    }

    pub(super) fn names(&self) -> &'static Names {
        each!(self, s => s.names)
    }

    pub fn name(&self) -> &str {
        each!(self, s => s.name())
    }

    pub fn phase(&self) -> Phase {
        each!(self, s => s.phase())
    }

    pub fn frozen(&self) -> bool {
        each!(self, s => s.frozen())
    }

    pub fn freeze(&mut self) {
        each!(self, s => s.freeze())
    }

    pub fn time(&self) -> f64 {
        each!(self, s => s.time())
    }

    pub fn log(&self, severity: Severity, message: &str) {
        each!(self, s => s.log(severity, message))
    }

    pub fn event(&self, message: impl FnOnce() -> String) {
        each!(self, s => s.event(message))
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> CallResult {
        each!(self, s => s.set_debug_logging(on, categories))
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> CallResult {
        each!(self, s => s.setup_experiment(tolerance, start_time, stop_time))
    }

    pub fn enter_initialization_mode(&mut self) -> CallResult {
        each!(self, s => s.enter_initialization_mode())
    }

    pub fn exit_initialization_mode(&mut self) -> CallResult {
        each!(self, s => s.exit_initialization_mode())
    }

    pub fn terminate(&mut self) -> CallResult {
        each!(self, s => s.terminate())
    }

    pub fn reset(&mut self) -> CallResult {
        each!(self, s => s.reset())
    }

    pub fn do_step(&mut self, current: f64, h: f64) -> CallResult {
        each!(self, s => s.do_step(current, h))
    }

    pub fn get_values(
        &mut self,
        vrs: &[u32],
        check: impl Fn(&Variable) -> CallResult<()>,
        put: impl FnMut(usize, f64),
    ) -> CallResult {
        each!(self, s => s.get_values(vrs, check, put))
    }

    pub fn array_len(&self, index: usize) -> usize {
        each!(self, s => s.array_len(index))
    }

    pub fn get_array(&mut self, index: usize, out: &mut Vec<f64>) -> CallResult {
        each!(self, s => s.get_array(index, out))
    }

    pub fn set_values(
        &mut self,
        vrs: &[u32],
        values: &[f64],
        check: impl Fn(&Variable) -> CallResult<()>,
    ) -> CallResult {
        each!(self, s => s.set_values(vrs, values, check))
    }

    pub fn set_input_rates(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> CallResult<Vec<String>> {
        each!(self, s => s.set_input_rates(vrs, orders, values))
    }

    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        derivative: &mut [f64],
    ) -> CallResult {
        each!(self, s => s.directional_derivative(unknowns, knowns, seed, derivative))
    }

    pub fn get_state(&mut self, reuse: usize) -> CallResult<usize> {
        each!(self, s => s.get_state(reuse))
    }

    pub fn set_state(&mut self, handle: usize) -> CallResult {
        each!(self, s => s.set_state(handle))
    }

    pub fn free_state(&mut self, handle: usize) -> CallResult {
        each!(self, s => s.free_state(handle))
    }

    pub fn serialized_state_size(&mut self, handle: usize) -> CallResult<usize> {
        each!(self, s => s.serialized_state_size(handle))
    }

    pub fn serialize_state(&mut self, handle: usize, buffer: &mut [u8]) -> CallResult {
        each!(self, s => s.serialize_state(handle, buffer))
    }

    pub fn deserialize_state(&mut self, bytes: &[u8], reuse: usize) -> CallResult<usize> {
        each!(self, s => s.deserialize_state(bytes, reuse))
    }
}
