//! FMU states: what one holds ([`FmuState`]), the store that hands them out as opaque handles
//! unique in the process ([`States`]), the checks a state must pass before it replaces an
//! instance's ([`check`]), and the serialized form ([`blob`]).

use super::models::Model;
use super::{Fault, Phase};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The phase a state was saved in, as the blob stores it. Part of the serialized format
/// (postcard writes the variant's position): the names and order are those of format
/// version 4 and must not change without a new [`blob::VERSION`]. Only Instantiated,
/// InitializationMode, StepComplete and Terminated are ever saved or restored; the other
/// three can only come from a foreign or corrupt blob, which [`check`] refuses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum SavedPhase {
    StartAndEnd,
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}

impl SavedPhase {
    /// The phase saved for an instance in `phase`. A failed step has kept the state of its
    /// start, so restoring it allows stepping again.
    pub fn of(phase: Phase) -> SavedPhase {
        match phase {
            Phase::Instantiated => SavedPhase::Instantiated,
            Phase::Initialization => SavedPhase::InitializationMode,
            Phase::Stepping | Phase::StepFailed => SavedPhase::StepComplete,
            Phase::Terminated => SavedPhase::Terminated,
        }
    }

    /// The phase an instance takes when the state is restored; `None` for a phase no state
    /// is saved in.
    pub fn restored(self) -> Option<Phase> {
        match self {
            SavedPhase::Instantiated => Some(Phase::Instantiated),
            SavedPhase::InitializationMode => Some(Phase::Initialization),
            SavedPhase::StepComplete => Some(Phase::Stepping),
            SavedPhase::Terminated => Some(Phase::Terminated),
            SavedPhase::StartAndEnd | SavedPhase::StepFailed | SavedPhase::Error => None,
        }
    }
}

/// Everything an FMU state holds: the instance's phase, parameters, inputs, experiment and,
/// once the model runs, its snapshot. The field order is the payload's (format version 4).
#[derive(Serialize, Deserialize)]
#[serde(bound = "")]
pub struct FmuState<M: Model> {
    pub(super) phase: SavedPhase,
    pub(super) params: M::Params,
    pub(super) inputs: M::Inputs,
    pub(super) rates: M::Inputs,
    pub(super) start_time: f64,
    pub(super) stop_time: Option<f64>,
    pub(super) time: f64,
    pub(super) model: Option<M::Snapshot>,
}

impl<M: Model> FmuState<M> {
    /// The parameters the state carries (and restores).
    pub fn params(&self) -> &M::Params {
        &self.params
    }

    /// The model's snapshot, once the model runs.
    pub fn model(&self) -> Option<&M::Snapshot> {
        self.model.as_ref()
    }

    /// The model's snapshot to edit, for tools that repair saved states and the tests of what
    /// a restore refuses: an edited state is checked again when it is restored
    /// ([`check`], [`Model::restore`]).
    pub fn model_mut(&mut self) -> Option<&mut M::Snapshot> {
        self.model.as_mut()
    }
}

// By hand: derived impls would ask the model itself to be Clone, Debug and PartialEq.
impl<M: Model> Clone for FmuState<M> {
    fn clone(&self) -> Self {
        FmuState {
            phase: self.phase,
            params: self.params.clone(),
            inputs: self.inputs,
            rates: self.rates,
            start_time: self.start_time,
            stop_time: self.stop_time,
            time: self.time,
            model: self.model.clone(),
        }
    }
}

impl<M: Model> PartialEq for FmuState<M> {
    fn eq(&self, o: &Self) -> bool {
        (self.phase, &self.params, &self.inputs, &self.rates)
            == (o.phase, &o.params, &o.inputs, &o.rates)
            && (self.start_time, self.stop_time, self.time) == (o.start_time, o.stop_time, o.time)
            && self.model == o.model
    }
}

impl<M: Model> std::fmt::Debug for FmuState<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FmuState")
            .field("phase", &self.phase)
            .field("params", &self.params)
            .field("inputs", &self.inputs)
            .field("rates", &self.rates)
            .field("start_time", &self.start_time)
            .field("stop_time", &self.stop_time)
            .field("time", &self.time)
            .field(M::NOUN, &self.model)
            .finish()
    }
}

/// Checks a state before it replaces an instance's: sane values, a phase it can be restored
/// in, and for a running model a snapshot of the state's own parameters. The phase to restore.
pub fn check<M: Model>(s: &FmuState<M>) -> Result<Phase, Fault> {
    let bad = |msg: String| Err(Fault::error(format!("unusable FMU state: {msg}")));
    let Some(phase) = s.phase.restored() else {
        return bad(format!("phase {:?} cannot be restored", s.phase));
    };
    let finite = (s.inputs.as_ref().iter())
        .chain(s.rates.as_ref())
        .all(|v| v.is_finite())
        && s.start_time.is_finite()
        && s.time.is_finite()
        && s.stop_time.is_none_or(f64::is_finite);
    if !finite {
        return bad("it holds non-finite values".into());
    }
    match &s.model {
        None if !matches!(phase, Phase::Instantiated | Phase::Initialization) => {
            bad(format!("phase {:?} without a {} state", s.phase, M::NOUN))
        }
        Some(snap) => {
            if M::snapshot_params(snap) != &s.params {
                return bad(format!("its {} and parameters disagree", M::NOUN));
            }
            M::validate(&s.params)?;
            Ok(phase)
        }
        None => Ok(phase),
    }
}

/// The next FMU-state handle. Process-wide, so that handles are unique across instances: a
/// per-instance count would give two instances the same handles, and one instance would take
/// the other's handle for its own state. Only an id source; no model data is shared.
static NEXT_STATE_HANDLE: AtomicUsize = AtomicUsize::new(1);

fn new_state_handle() -> usize {
    NEXT_STATE_HANDLE.fetch_add(1, Ordering::Relaxed)
}

/// An instance's FMU states by handle. `word` in the messages is the standard's spelling
/// ("FMUstate" in FMI 2, "FMUState" in FMI 3).
pub struct States<M: Model> {
    map: BTreeMap<usize, FmuState<M>>,
}

impl<M: Model> Default for States<M> {
    fn default() -> Self {
        States {
            map: BTreeMap::new(),
        }
    }
}

fn not_ours(word: &str, handle: usize) -> Fault {
    Fault::error(format!(
        "{word} {handle:#x} does not belong to this instance (it is another instance's, or was \
         freed); it is not used"
    ))
}

impl<M: Model> States<M> {
    /// Stores a new state (`reuse` = 0) or overwrites the state `reuse`; its handle.
    pub fn store(&mut self, word: &str, reuse: usize, state: FmuState<M>) -> Result<usize, Fault> {
        if reuse != 0 {
            let slot = self
                .map
                .get_mut(&reuse)
                .ok_or_else(|| not_ours(word, reuse))?;
            *slot = state;
            return Ok(reuse);
        }
        let handle = new_state_handle();
        self.map.insert(handle, state);
        Ok(handle)
    }

    pub fn get(&self, word: &str, handle: usize) -> Result<&FmuState<M>, Fault> {
        self.map.get(&handle).ok_or_else(|| not_ours(word, handle))
    }

    /// Handle 0 (NULL) is a no-op.
    pub fn free(&mut self, word: &str, handle: usize) -> Result<(), Fault> {
        if handle != 0 && self.map.remove(&handle).is_none() {
            return Err(not_ours(word, handle));
        }
        Ok(())
    }
}

/// The serialized FMU state: pointer-free, little-endian, versioned; the magic and GUID are
/// the model's ([`Model::MAGIC`], [`Model::IDENTITY`]), so a state of one model is refused by the
/// other with a message.
///
/// ```text
/// offset  size  content
/// 0       8     magic "FLXPLATE" (FlexPlate), "FLXSPCFT" (FlexSpacecraft)
/// 8       4     format version (u32 LE)
/// 12      4     GUID length g (u32 LE)
/// 16      g     GUID of the build that wrote it (ASCII)
/// 16+g    8     payload length p (u64 LE)
/// 24+g    p     payload: postcard encoding of FmuState (f64 as IEEE-754 LE)
/// 24+g+p  8     FNV-1a 64 of all preceding bytes (u64 LE)
/// ```
pub mod blob {
    use super::{Fault, FmuState, Model};

    type Result<T> = std::result::Result<T, Fault>;

    fn fail<T>(msg: impl Into<String>) -> Result<T> {
        Err(Fault::error(msg))
    }

    /// 2: FactorMemo counts steps and sweeps; 3: and held sweeps; 4: the integrator's State
    /// gains a field, and a state restores into an instance of other parameters; 5: the
    /// gyroscopic velocity's d₋ and h₋; 6: FlexSpacecraft's Newton keeps its predictor's
    /// last change and the residual it left; 7: the plate parameters gain the modal damping
    /// ratios.
    pub const VERSION: u32 = 7;

    /// Bytes before the payload of a state of `M`.
    pub const fn header_len<M: Model>() -> usize {
        8 + 4 + 4 + M::IDENTITY.guid.len() + 8
    }

    fn fnv1a(bytes: &[u8]) -> u64 {
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        for &b in bytes {
            h ^= b as u64;
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
        h
    }

    pub fn encode<M: Model>(state: &FmuState<M>) -> Result<Vec<u8>> {
        let payload = postcard::to_allocvec(state)
            .map_err(|e| Fault::error(format!("cannot serialize the FMU state: {e}")))?;
        Ok(frame_as::<M>(&payload))
    }

    /// Header, payload and checksum around a postcard payload, for the model `M` (public for
    /// the fuzz harness, which frames arbitrary payloads to reach the decoder).
    pub fn frame_as<M: Model>(payload: &[u8]) -> Vec<u8> {
        let guid = M::IDENTITY.guid;
        let mut out = Vec::with_capacity(payload.len() + guid.len() + 32);
        out.extend_from_slice(M::MAGIC);
        out.extend_from_slice(&VERSION.to_le_bytes());
        out.extend_from_slice(&(guid.len() as u32).to_le_bytes());
        out.extend_from_slice(guid.as_bytes());
        out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
        out.extend_from_slice(payload);
        let sum = fnv1a(&out);
        out.extend_from_slice(&sum.to_le_bytes());
        out
    }

    /// Reads `n` bytes at `*at`, or explains what is missing.
    fn take<'a>(bytes: &'a [u8], at: &mut usize, n: usize, what: &str) -> Result<&'a [u8]> {
        let end = at.checked_add(n).filter(|&e| e <= bytes.len());
        let Some(end) = end else {
            return fail(format!(
                "serialized FMU state of {} bytes is truncated: {what} missing",
                bytes.len()
            ));
        };
        let s = &bytes[*at..end];
        *at = end;
        Ok(s)
    }

    fn u32_at(bytes: &[u8], at: &mut usize, what: &str) -> Result<u32> {
        let s = take(bytes, at, 4, what)?;
        Ok(u32::from_le_bytes([s[0], s[1], s[2], s[3]]))
    }

    fn u64_at(bytes: &[u8], at: &mut usize, what: &str) -> Result<u64> {
        let s = take(bytes, at, 8, what)?;
        let mut a = [0u8; 8];
        a.copy_from_slice(s);
        Ok(u64::from_le_bytes(a))
    }

    /// A state of the model `M`. Never panics: every malformed input is an error with a message.
    pub fn decode_as<M: Model>(bytes: &[u8]) -> Result<FmuState<M>> {
        let (name, guid) = (M::TABLE.model_identifier, M::IDENTITY.guid);
        let mut at = 0;
        if take(bytes, &mut at, M::MAGIC.len(), "the magic")? != M::MAGIC {
            return fail(format!("not a serialized {name} FMU state (bad magic)"));
        }
        let version = u32_at(bytes, &mut at, "the format version")?;
        if version != VERSION {
            return fail(format!(
                "serialized FMU state has format version {version}; this build reads version \
                 {VERSION} only (save the state again with this build)"
            ));
        }
        let guid_len = u32_at(bytes, &mut at, "the GUID length")? as usize;
        let written = take(bytes, &mut at, guid_len, "the GUID")?;
        if written != guid.as_bytes() {
            return fail(format!(
                "serialized FMU state was written by another build of {name} (guid {}); this \
                 build has guid {guid}",
                String::from_utf8_lossy(written)
            ));
        }
        let declared = u64_at(bytes, &mut at, "the payload length")?;
        let expected = (at as u64)
            .checked_add(declared)
            .and_then(|n| n.checked_add(8));
        if expected != Some(bytes.len() as u64) {
            return fail(format!(
                "serialized FMU state has {} bytes, but its header announces {}",
                bytes.len(),
                expected.map_or("more than 2^64".into(), |n| n.to_string())
            ));
        }
        let payload = take(bytes, &mut at, declared as usize, "the payload")?;
        let sum_at = at;
        let sum = u64_at(bytes, &mut at, "the checksum")?;
        if sum != fnv1a(&bytes[..sum_at]) {
            return fail("serialized FMU state is corrupt (checksum mismatch)");
        }
        match postcard::take_from_bytes::<FmuState<M>>(payload) {
            Ok((state, [])) => Ok(state),
            Ok((_, rest)) => fail(format!(
                "serialized FMU state has {} unexpected trailing payload bytes",
                rest.len()
            )),
            Err(e) => fail(format!("serialized FMU state does not decode: {e}")),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Plate;
    use crate::slave::tests::slave;

    #[test]
    fn the_saved_phases_keep_their_format_v4_codes() {
        // postcard writes a unit variant as its position: the blob format depends on it.
        let codes = [
            (SavedPhase::StartAndEnd, 0u8),
            (SavedPhase::Instantiated, 1),
            (SavedPhase::InitializationMode, 2),
            (SavedPhase::StepComplete, 3),
            (SavedPhase::StepFailed, 4),
            (SavedPhase::Terminated, 5),
            (SavedPhase::Error, 6),
        ];
        for (phase, code) in codes {
            assert_eq!(postcard::to_allocvec(&phase).unwrap(), [code]);
        }
        assert_eq!(blob::header_len::<Plate>(), 24 + Plate::IDENTITY.guid.len());
    }

    #[test]
    fn blob_rejects_garbage_without_panicking() {
        let (mut s, _) = slave();
        let handle = s.get_state(0).unwrap();
        let stored = s.states.get("FMUstate", handle).unwrap().clone();
        let good = blob::encode(&stored).unwrap();
        assert_eq!(blob::decode_as::<Plate>(&good).unwrap(), stored);
        // Every truncation, and every single-byte corruption, is an error.
        for n in 0..good.len() {
            assert!(blob::decode_as::<Plate>(&good[..n]).is_err());
            let mut bad = good.clone();
            bad[n] ^= 0x5a;
            assert!(blob::decode_as::<Plate>(&bad).is_err(), "byte {n}");
        }
        // Pseudo-random bytes.
        let mut x: u64 = 0x1234_5678;
        for len in [0, 1, 7, 8, 16, 64, 300] {
            let bytes: Vec<u8> = (0..len)
                .map(|_| {
                    x ^= x << 13;
                    x ^= x >> 7;
                    x ^= x << 17;
                    x as u8
                })
                .collect();
            assert!(blob::decode_as::<Plate>(&bytes).is_err());
        }
    }

    #[test]
    fn well_framed_garbage_payloads_never_panic() {
        // Past the header and checksum, the payload decoder and the state checks must cope
        // with anything: mutated, truncated and random payloads of a running plate's state.
        let (mut s, _) = slave();
        s.enter_initialization_mode().unwrap();
        s.exit_initialization_mode().unwrap();
        s.set_values(&[4], &[2.0], |_| Ok(())).unwrap();
        s.do_step(0.0, 0.01).unwrap();
        let state = s.capture().unwrap();
        let payload = postcard::to_allocvec(&state).unwrap();
        let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
        let mut next = move || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x
        };
        for round in 0..2000 {
            let mut p = payload.clone();
            match round % 3 {
                0 => {
                    for _ in 0..1 + next() % 4 {
                        let i = (next() as usize) % p.len();
                        p[i] = next() as u8;
                    }
                }
                1 => p.truncate((next() as usize) % p.len()),
                _ => p = (0..next() % 512).map(|_| next() as u8).collect(),
            }
            if let Ok(decoded) = blob::decode_as::<Plate>(&blob::frame_as::<Plate>(&p)) {
                // Decoded: the state checks decide; restoring must not panic either.
                if check(&decoded).is_ok() {
                    let _ = s.restore(&decoded);
                }
            }
        }
        s.restore(&state).unwrap();
    }

    #[test]
    fn handles_are_unique_across_instances() {
        let (mut a, _) = slave();
        let (mut b, _) = slave();
        let ha = a.get_state(0).unwrap();
        let hb = b.get_state(0).unwrap();
        assert_ne!(ha, hb);
        let err = b.set_state(ha).unwrap_err();
        assert!(
            err.message.contains("does not belong to this instance"),
            "{err:?}"
        );
        assert!(b.free_state(ha).is_err());
        assert!(a.set_state(ha).is_ok());
    }
}
