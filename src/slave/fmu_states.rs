//! The slave's FMU-state calls: a state captured from the slave or restored into it (with its
//! parameters and phase, whatever the slave's were), and the handles and serialized form of
//! [`super::state`].

use super::fault::{CallResult, Outcome, fail};
use super::lifecycle::Slave;
use super::models::Model;
use super::state::{self, FmuState, SavedPhase, blob};

impl<M: Model> Slave<M> {
    pub(super) fn capture(&mut self) -> CallResult<FmuState<M>> {
        let saved = SavedPhase::of(self.phase);
        let model = if self.initializing() {
            None
        } else if self.frozen {
            // As it is: no input set before the error is applied now (restore applies them).
            match &self.model {
                Some(model) => Some(model.snapshot()),
                None => return fail(format!("no {} to save: it could not be built", M::NOUN)),
            }
        } else {
            Some(self.sync()?.snapshot())
        };
        Ok(FmuState {
            phase: saved,
            params: self.params.clone(),
            inputs: self.inputs,
            rates: self.rates,
            start_time: self.start_time,
            stop_time: self.stop_time,
            time: self.time,
            model,
        })
    }

    /// Continues from `s`, with its parameters and in its phase, whatever this slave's
    /// parameters and phase were (fresh, reset, failed, frozen or parameterized otherwise).
    pub(super) fn restore(&mut self, s: &FmuState<M>) -> CallResult {
        let phase = state::check(s)?;
        self.dirty = match &s.model {
            Some(snap) => {
                let model = self.restore_model(snap)?;
                s.inputs != model.inputs() || s.rates != M::snapshot_rates(snap)
            }
            None => true,
        };
        self.phase = phase;
        self.frozen = false;
        self.params = s.params.clone();
        self.inputs = s.inputs;
        self.rates = s.rates;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.time = s.time;
        Ok(Outcome::Ok)
    }

    /// Puts the model at `snap`, first rebuilt from the snapshot's parameters when they are
    /// not the model's (a state carries its parameters, FMI 2.0 §2.1.8).
    fn restore_model(&mut self, snap: &M::Snapshot) -> CallResult<&M> {
        let params = M::snapshot_params(snap);
        if self.model.as_ref().is_none_or(|p| p.params() != params) {
            if let Err(why) = M::fits(params, snap) {
                return fail(format!("unusable FMU state: {why}"));
            }
            self.model = None; // the old model's memory is freed before the new one is built
            self.model = Some(M::try_new(params)?);
        }
        self.forget_outputs();
        let model = self.model.as_mut().expect("built above");
        model.restore(snap)?;
        Ok(model)
    }

    /// A new state (`reuse` = 0) or overwrites the state `reuse`; its handle.
    pub fn get_state(&mut self, reuse: usize) -> CallResult<usize> {
        let state = self.capture()?;
        self.states.store(self.names.fmu_state, reuse, state)
    }

    pub fn set_state(&mut self, handle: usize) -> CallResult {
        let state = self.states.get(self.names.fmu_state, handle)?.clone();
        self.restore(&state)
    }

    /// Handle 0 (NULL) is a no-op.
    pub fn free_state(&mut self, handle: usize) -> CallResult {
        self.states.free(self.names.fmu_state, handle)?;
        Ok(Outcome::Ok)
    }

    pub fn serialized_state_size(&mut self, handle: usize) -> CallResult<usize> {
        Ok(blob::encode(self.states.get(self.names.fmu_state, handle)?)?.len())
    }

    /// Writes the state to the start of `buffer`, which may be larger than the state.
    pub fn serialize_state(&mut self, handle: usize, buffer: &mut [u8]) -> CallResult {
        let bytes = blob::encode(self.states.get(self.names.fmu_state, handle)?)?;
        let Some(start) = buffer.get_mut(..bytes.len()) else {
            return fail(format!(
                "size = {} bytes, but the state serializes to {} bytes ({})",
                buffer.len(),
                bytes.len(),
                self.names.serialized_fmu_state_size
            ));
        };
        start.copy_from_slice(&bytes);
        Ok(Outcome::Ok)
    }

    /// A new state (`reuse` = 0) or overwrites the state `reuse` with the serialized `bytes`.
    pub fn deserialize_state(&mut self, bytes: &[u8], reuse: usize) -> CallResult<usize> {
        let state = blob::decode_as::<M>(bytes)?;
        state::check(&state)?;
        self.states.store(self.names.fmu_state, reuse, state)
    }
}
