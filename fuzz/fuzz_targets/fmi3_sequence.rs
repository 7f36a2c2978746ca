//! Arbitrary sequences of fmi3 calls on up to two instances, the FMI 3.0 Co-Simulation
//! counterpart of call_sequence: fmi3InstantiateCoSimulation (right or wrong token, NULL or
//! blank name, eventModeUsed, required intermediate variables, logging on or off), enter/exit
//! Configuration Mode and initialization mode, get/set Float64 (time included), Int32, Int64
//! (the enumeration), Boolean and UInt64 (the structural parameters n_elements_length and
//! n_elements_width, with values in and out of their range) with random value references and
//! counts, fmi3GetFloat64 of the array output deflection_u3 with the right and wrong nValues,
//! the types without variables, fmi3DoStep with random communication points and step sizes
//! (0, negative, NaN, huge), get/set/free/serialize/deserialize FMU state (mutated and
//! truncated blobs, handles of the other instance, freed handles), directional and adjoint
//! derivatives with random knowns and unknowns (the array among them), variable dependencies
//! (the array's too), reset, terminate, free, the refused functions (Event Mode, clocks, Model
//! Exchange, output derivatives) and NULL arguments. Every instance gets the small mesh
//! (harness::SMALL_MESH) after fmi3InstantiateCoSimulation and fmi3Reset, by fmi3SetUInt64
//! in Configuration Mode or in Instantiated.
//!
//! After every call: the status is an fmi3Status other than fmi3Fatal (a panic, even a caught
//! one, aborts: libfuzzer-sys's panic hook), and the instance is in the state a model of the
//! FMI 3.0 state machine (written here from the standard and the model description, not taken
//! from src/) predicts:
//! - a call in a state that does not allow it, a refused function or a handle that is not the
//!   instance's returns fmi3Error; every fmi3Error enters Terminated;
//! - fmi3EnterConfigurationMode is allowed in Instantiated only and enters Configuration Mode,
//!   fmi3ExitConfigurationMode in Configuration Mode only and returns to Instantiated (both
//!   must succeed there). In Configuration Mode fmi3Set{T} takes only structural parameters;
//!   structural parameters are set in Instantiated or Configuration Mode only;
//! - types (FMI 3.0 §2.2.6.2): a value reference of another type than the function's is
//!   fmi3Error. Float64: the Real rows, time and the array; Int32: Integer; Int64: the
//!   enumeration; Boolean; UInt64: the structural parameters (so Int32 access of them is an
//!   error). time and the array cannot be set;
//! - nValues must be one per scalar plus 4 · n_elements_length · n_elements_width for the
//!   array (row-major [length][width][corner]), else fmi3Error. The model keeps the mesh it set
//!   (fmi3SetUInt64, fmi3Reset, FMU states carry it; a failed set or a mutated blob makes it
//!   unknown, and then the array's count is not judged);
//! - fmi3SetUInt64 of structural parameters with values in the description's [min, max] succeeds
//!   where allowed, out of it is fmi3Error; fmi3GetUInt64 of them succeeds and reads the values
//!   set;
//! - in Step Mode fmi3GetFloat64 of Float64 variables with the right nValues succeeds with finite
//!   values (unless the instance was given wild inputs or parameters: finite ones may overflow,
//!   and the FMU refuses to hand out inf), time reading as the instance's time; any successful
//!   fmi3GetFloat64 returns finite values;
//! - fmi3GetNumberOfVariableDependencies of the array (a function of the state alone) gives 0;
//!   directional and adjoint derivatives with it as an unknown are fmi3Error;
//! - fmi3GetBoolean writes 0 or 1, fmi3DoStep raises no event, early return or termination
//!   request, reports a finite lastSuccessfulTime and keeps the start time on fmi3Discard; an
//!   unmutated serialized state deserializes into either instance.
//!
//! The instance's actual state is read through the `fmi3Instance` (a `Box<fmi3::Instance>`,
//! see src/fmi3/ffi.rs) and compared with the model after every operation.
//!
//! Of the model the crate root names `model` (models.rs): fmi3_call_sequence (FlexPlate),
//! spacecraft_fmi3_call_sequence (FlexSpacecraft). FlexSpacecraft has no array and no
//! structural parameter: its mesh is Int32, set in Instantiated (after an empty Configuration
//! Mode when `configure`), and what the array's value reference gets is refused as an unknown
//! reference; it provides no directional derivatives, so every derivative call is fmi3Error.

use super::{harness, model, ops};
use flexplate::fmi3::Phase;
use flexplate::fmi3::ffi::*;
use flexplate::variables::{Causality, Dependence, Dimension, VarType, Variable};
use std::ffi::{CStr, CString, c_void};
use std::ptr::{null, null_mut};

use ops::{ARRAY, N_LENGTH, N_WIDTH, Op, Refs, TIME, is_array};

const VARIABLES: &[Variable] = model::TABLE.variables;
const INSTANTIATION_TOKEN: &str = model::TOKEN;

fn is_structural(name: &str) -> bool {
    model::TABLE.is_structural(name)
}

/// The FMI 3.0 Co-Simulation state machine without Event Mode, as the standard has it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    /// fmi3SetDebugLogging, fmi3Reset, fmi3Get{T}, the FMU-state functions, dependencies.
    Anywhere,
    Enter,
    Exit,
    EnterConfiguration,
    ExitConfiguration,
    Terminate,
    Reset,
    /// fmi3Set{T}: not in Terminated (in Configuration Mode only for structural parameters:
    /// `set_refusal`).
    Set,
    /// Directional and adjoint derivatives: not before initialization (Instantiated,
    /// Configuration Mode).
    Derivative,
    DoStep,
    /// Not provided: fmi3Error in every state.
    Refused,
}

fn allowed(kind: Kind, p: Phase) -> bool {
    match kind {
        Kind::Anywhere | Kind::Reset => true,
        Kind::Enter | Kind::EnterConfiguration => p == Phase::Instantiated,
        Kind::Exit => p == Phase::InitializationMode,
        Kind::ExitConfiguration => p == Phase::ConfigurationMode,
        Kind::Terminate | Kind::DoStep => p == Phase::StepMode,
        Kind::Set => p != Phase::Terminated,
        Kind::Derivative => !matches!(p, Phase::Instantiated | Phase::ConfigurationMode),
        Kind::Refused => false,
    }
}

const OK: i32 = 0;
const DISCARD: i32 = 2;
const ERROR: i32 = 3;

/// The environment every instance is created with; the logger checks it comes back.
static ENV: u8 = 0;

fn env() -> *mut c_void {
    (&raw const ENV).cast_mut().cast()
}

thread_local! {
    /// The last fmi3Error message logged.
    static LAST_ERROR: std::cell::RefCell<String> = const { std::cell::RefCell::new(String::new()) };
}

fn last_error() -> String {
    LAST_ERROR.with(|e| e.borrow().clone())
}

/// Reads every message (so a bad pointer would be caught by the sanitizer), keeps nothing.
unsafe extern "C" fn log_message(
    environment: *mut c_void,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    assert_eq!(environment, env(), "logMessage got another instanceEnvironment");
    assert!((0..=4).contains(&status), "logMessage status {status}");
    unsafe {
        let (category, message) = (CStr::from_ptr(category), CStr::from_ptr(message));
        if trace() {
            eprintln!("      [{status} {}] {}", category.to_string_lossy(), message.to_string_lossy());
        }
        std::hint::black_box(category.to_bytes().len() + message.to_bytes().len());
        if status == ERROR {
            LAST_ERROR.with(|e| *e.borrow_mut() = message.to_string_lossy().into_owned());
        }
    }
}

/// An FMU-state handle handed out, whose it is and whether it is still valid.
#[derive(Clone, Copy, Debug)]
struct Handle {
    h: fmi3FMUState,
    owner: u64,
    live: bool,
    /// The instance's values the state carries (see `Inst`).
    mesh: Mesh,
    wild: bool,
}

/// n_elements_length and n_elements_width as the model knows them (None: unknown).
type Mesh = [Option<u64>; 2];

const SMALL_MESH: [u64; 2] = [harness::SMALL_MESH[0] as u64, harness::SMALL_MESH[1] as u64];

#[derive(Clone, Copy)]
struct Inst {
    c: fmi3Instance,
    /// Unique per instantiation (handles are the instance's, not the slot's).
    id: u64,
    /// What the model expects.
    phase: Phase,
    /// The structural parameters' values.
    mesh: Mesh,
    /// A Float64 value was set that may make the outputs overflow (`wild`): then a read in
    /// Step Mode may be refused.
    wild: bool,
}

struct World {
    slots: [Option<Inst>; 2],
    next_id: u64,
    handles: Vec<Handle>,
}

fn name_of(vr: u32) -> Option<&'static str> {
    VARIABLES.get(vr as usize).map(|v| v.name)
}

/// The types of fmi3Get/Set{T} that have variables.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Ty {
    Float64,
    Int32,
    Int64,
    Boolean,
    UInt64,
}

/// The type a value reference is accessed with (None: no such variable), from the model
/// description: Float64 for time, the Real rows and the array outputs; UInt64 for the
/// structural parameters (they size the arrays); Int64 for enumerations (FMI 3.0 §2.2.6.2).
fn ty(vr: u32) -> Option<Ty> {
    if vr == TIME || is_array(vr) {
        return Some(Ty::Float64);
    }
    let v = VARIABLES.get(vr as usize)?;
    Some(match v.ty {
        _ if is_structural(v.name) => Ty::UInt64,
        VarType::Real => Ty::Float64,
        VarType::Integer => Ty::Int32,
        VarType::Boolean => Ty::Boolean,
        VarType::Enumeration(..) => Ty::Int64,
    })
}

fn structural(vr: u32) -> bool {
    name_of(vr).is_some_and(is_structural)
}

/// Which of the mesh's entries a structural parameter is.
fn mesh_index(vr: u32) -> Option<usize> {
    match vr {
        N_LENGTH => Some(0),
        N_WIDTH => Some(1),
        _ => None,
    }
}

/// The values the array output `vr` has with `mesh`: the product of its dimensions, the
/// structural parameters' (n_elements_length, n_elements_width) taken from the mesh.
fn array_size(vr: u32, mesh: Mesh) -> Option<usize> {
    let array = &model::TABLE.arrays[(vr - ARRAY) as usize];
    array.dimensions.iter().try_fold(1usize, |size, d| {
        let n = match *d {
            Dimension::Fixed(n) => n as usize,
            Dimension::Parameter("n_elements_length") => mesh[0]? as usize,
            Dimension::Parameter("n_elements_width") => mesh[1]? as usize,
            Dimension::Parameter(other) => unreachable!("an array sized by {other}"),
        };
        Some(size * n)
    })
}

/// Why the standard makes an fmi3Set{T} of `vrs` with nValues `n` in `phase` an fmi3Error
/// (None: it may go through; a state that forbids every fmi3Set{T} is `Kind::Set`'s).
fn set_refusal(t: Ty, vrs: &[u32], n: usize, phase: Phase) -> Option<&'static str> {
    if n != vrs.len() {
        Some("count mismatch (nothing settable is an array)")
    } else if vrs.iter().any(|&r| ty(r) != Some(t)) {
        Some("a value reference of another type")
    } else if vrs.contains(&TIME) {
        Some("time, the independent variable")
    } else if vrs.iter().any(|&r| is_array(r)) {
        Some("an array output")
    } else if phase == Phase::ConfigurationMode && vrs.iter().any(|&r| !structural(r)) {
        Some("not a structural parameter, in Configuration Mode")
    } else if vrs.iter().any(|&r| structural(r))
        && !matches!(phase, Phase::Instantiated | Phase::ConfigurationMode)
    {
        Some("a structural parameter, after Instantiated")
    } else {
        None
    }
}

/// What the standard says of an fmi3Get{T} of `vrs` with nValues `n`.
#[derive(Debug, PartialEq, Eq)]
enum Verdict {
    Refused(&'static str),
    /// The arguments are right.
    Fine,
    /// The array's count is not known (the mesh is not).
    Unknown,
}

fn get_verdict(t: Ty, vrs: &[u32], n: usize, mesh: Mesh) -> Verdict {
    if vrs.iter().any(|&r| ty(r) != Some(t)) {
        return Verdict::Refused("a value reference of another type");
    }
    let needed: Option<usize> = vrs
        .iter()
        .map(|&r| if is_array(r) { array_size(r, mesh) } else { Some(1) })
        .sum();
    match needed {
        Some(k) if k == n => Verdict::Fine,
        Some(_) => Verdict::Refused("count mismatch"),
        None => Verdict::Unknown,
    }
}

/// Whether the description bounds admit `v` for `vr`.
fn in_range(vr: u32, v: u64) -> bool {
    let row = &VARIABLES[vr as usize];
    row.min.is_none_or(|m| v as f64 >= m) && row.max.is_none_or(|m| v as f64 <= m)
}

/// A Float64 value far off the variable's start (or not finite): the outputs may then
/// overflow double precision, which the FMU refuses to hand out.
fn wild(vr: u32, v: f64) -> bool {
    let Some(row) = VARIABLES.get(vr as usize) else {
        return false;
    };
    let scale = row.start.abs();
    !v.is_finite()
        || v.abs() > 1e6 * scale.max(1.0)
        || (row.causality == Causality::Parameter && v.abs() < 1e-6 * scale)
}

/// Keeps a fuzz input fast, as call_sequence does: no mesh finer than 6 elements, internal
/// step not below 1 ms, finite step sizes of at most 0.5 s (non-positive, NaN, inf and huge
/// — past 1e9 internal steps, refused — are passed unchanged).
fn tame_int(vr: u32, v: i64) -> i64 {
    match name_of(vr) {
        Some("n_elements_length" | "n_elements_width" | "n_modes_length" | "n_modes_width") => {
            v % 7
        }
        _ => v,
    }
}

fn tame_real(vr: u32, v: f64) -> f64 {
    match name_of(vr) {
        Some("max_internal_step") if v.is_finite() && v > 0.0 => v.max(1e-3),
        Some("n_elements_length" | "n_elements_width" | "n_modes_length" | "n_modes_width") => {
            v % 7.0
        }
        _ => v,
    }
}

/// The structural parameters (sizes: at most 6 within the range, as `tame_int`): the top two
/// bits of the input pick in range or below it (`v` % 7), just past the maximum, or `v` as it
/// is (huge, refused).
fn tame_uint(vr: u32, v: u64) -> u64 {
    if !structural(vr) {
        return v;
    }
    let max = VARIABLES[vr as usize].max.map_or(u64::MAX - 4, |m| m as u64);
    match v >> 62 {
        3 => v,
        2 => max + 1 + (v & 3),
        _ => v % 7,
    }
}

fn tame_h(h: f64) -> f64 {
    if h.is_finite() && h > 0.5 && h < 1e12 {
        0.5 * h / (1.0 + h)
    } else {
        h
    }
}

fn is(vr: u32, causality: Causality) -> bool {
    VARIABLES
        .get(vr as usize)
        .is_some_and(|v| v.causality == causality)
}

/// nValues: one per reference, or one short (which must be refused).
fn count(n: usize, short: bool) -> usize {
    if short && n > 0 { n - 1 } else { n }
}

fn actual(c: fmi3Instance) -> (Phase, f64) {
    // SAFETY: a non-NULL fmi3Instance is a live Box<flexplate::fmi3::Instance> (src/fmi3/ffi.rs),
    // not in use by any call now.
    let i = unsafe { &*c.cast::<flexplate::fmi3::Instance>() };
    (i.phase(), i.time())
}

impl World {
    fn c(&self, slot: bool) -> fmi3Instance {
        self.slots[slot as usize].map_or(null_mut(), |i| i.c)
    }

    fn id(&self, slot: bool) -> Option<u64> {
        self.slots[slot as usize].map(|i| i.id)
    }

    /// Applies the model to a call's status; true if the call went through (not fmi3Error).
    fn check(&mut self, slot: bool, kind: Kind, what: &str, status: fmi3Status) -> bool {
        if trace() {
            eprintln!("    {what} -> {status}");
        }
        assert!(
            (OK..=ERROR).contains(&status),
            "{what}: status {status} (fmi3Fatal or not an fmi3Status)"
        );
        let Some(inst) = self.slots[slot as usize].as_mut() else {
            assert_eq!(status, ERROR, "{what} on a NULL instance");
            return false;
        };
        if !allowed(kind, inst.phase) {
            assert_eq!(
                status, ERROR,
                "{what} in {:?} must return fmi3Error",
                inst.phase
            );
        }
        if status == ERROR {
            inst.phase = Phase::Terminated;
            return false;
        }
        match kind {
            Kind::Enter => inst.phase = Phase::InitializationMode,
            Kind::Exit => inst.phase = Phase::StepMode,
            Kind::EnterConfiguration => inst.phase = Phase::ConfigurationMode,
            Kind::ExitConfiguration => inst.phase = Phase::Instantiated,
            Kind::Terminate => inst.phase = Phase::Terminated,
            Kind::Reset => inst.phase = Phase::Instantiated,
            _ => {}
        }
        true
    }

    /// An fmi3Set{T} other than fmi3SetUInt64: the standard's refusals (`set_refusal`), else
    /// the state machine's; true if it went through.
    fn set(&mut self, slot: bool, t: Ty, name: &str, vrs: &[u32], n: usize, s: fmi3Status) -> bool {
        let Some(phase) = self.slots[slot as usize].map(|i| i.phase) else {
            return self.check(slot, Kind::Set, name, s);
        };
        match set_refusal(t, vrs, n, phase) {
            Some(why) => {
                self.refused(slot, &format!("{name} {vrs:?} (nValues {n}) in {phase:?}: {why}"), s);
                false
            }
            None => self.check(slot, Kind::Set, name, s),
        }
    }

    /// An fmi3Get{T} of scalars: the type and count rules (`get_verdict`), else the state
    /// machine's; true if it succeeded (fmi3OK or fmi3Warning).
    fn get(&mut self, slot: bool, t: Ty, name: &str, vrs: &[u32], n: usize, s: fmi3Status) -> bool {
        let mesh = self.slots[slot as usize].map_or([None; 2], |i| i.mesh);
        if let Verdict::Refused(why) = get_verdict(t, vrs, n, mesh) {
            self.refused(slot, &format!("{name} {vrs:?} (nValues {n}): {why}"), s);
            return false;
        }
        self.check(slot, Kind::Anywhere, name, s) && s <= 1
    }

    /// Requires fmi3Error (a refused argument) and applies it.
    fn refused(&mut self, slot: bool, what: &str, status: fmi3Status) {
        assert_eq!(status, ERROR, "{what} must return fmi3Error");
        self.check(slot, Kind::Anywhere, what, status);
    }

    /// The model's state against the instance's, after every operation.
    fn sync(&self) {
        for inst in self.slots.iter().flatten() {
            let (phase, _) = actual(inst.c);
            assert_eq!(phase, inst.phase, "instance {} is not in the state the model says", inst.id);
        }
    }

    /// The handle the input picks (NULL one time in len + 1), and whether it is `slot`'s.
    fn pick(&self, slot: bool, i: u8) -> (fmi3FMUState, bool) {
        let k = i as usize % (self.handles.len() + 1);
        match self.handles.get(k) {
            None => (null_mut(), false),
            Some(h) => (h.h, h.live && Some(h.owner) == self.id(slot)),
        }
    }

    /// The live handle `h` (live handles are unique).
    fn record(&mut self, h: fmi3FMUState) -> Option<&mut Handle> {
        self.handles.iter_mut().find(|k| k.live && k.h == h)
    }

    fn inst(&mut self, slot: bool) -> &mut Inst {
        self.slots[slot as usize].as_mut().expect("an instance")
    }

    fn issue(&mut self, slot: bool, h: fmi3FMUState, mesh: Mesh, wild: bool) {
        assert!(!h.is_null(), "a successful call handed out a NULL FMU state");
        assert!(
            self.handles.iter().all(|k| !(k.live && k.h == h)),
            "FMU state handle {h:?} handed out twice"
        );
        // A freed handle's address may come back: the stale entry is no longer a stale handle.
        self.handles.retain(|k| k.h != h);
        let owner = self.id(slot).expect("an instance");
        if self.handles.len() >= 32 {
            // Forget the oldest stale handle (a live one stays, to be freed with its instance).
            if let Some(k) = self.handles.iter().position(|k| !k.live) {
                self.handles.remove(k);
            }
        }
        self.handles.push(Handle {
            h,
            owner,
            live: true,
            mesh,
            wild,
        });
    }

    /// The small mesh by fmi3SetUInt64 (the structural parameters' type), in Configuration
    /// Mode or in Instantiated (as importers that set every start value there do).
    fn small_mesh(&mut self, slot: bool, configure: bool) {
        let c = self.c(slot);
        let vrs = [N_LENGTH, N_WIDTH];
        unsafe {
            if configure {
                let s = fmi3EnterConfigurationMode(c);
                assert_eq!(s, OK, "fmi3EnterConfigurationMode in Instantiated: {}", last_error());
            }
            if model::HAS_ARRAY {
                let s = fmi3SetUInt64(c, vrs.as_ptr(), 2, SMALL_MESH.as_ptr(), 2);
                assert_eq!(s, OK, "small mesh: {}", last_error());
            }
            if configure {
                let s = fmi3ExitConfigurationMode(c);
                assert_eq!(s, OK, "fmi3ExitConfigurationMode: {}", last_error());
            }
            if !model::HAS_ARRAY {
                // Not structural: an Int32 parameter, set in Instantiated.
                let s = fmi3SetInt32(c, vrs.as_ptr(), 2, harness::SMALL_MESH.as_ptr(), 2);
                assert_eq!(s, OK, "small mesh: {}", last_error());
            }
        }
        let inst = self.inst(slot);
        assert_eq!(inst.phase, Phase::Instantiated);
        inst.mesh = SMALL_MESH.map(Some);
        inst.wild = false;
    }

    fn free(&mut self, slot: bool) {
        if let Some(inst) = self.slots[slot as usize].take() {
            for h in &mut self.handles {
                if h.owner == inst.id {
                    h.live = false;
                }
            }
            unsafe { fmi3FreeInstance(inst.c) };
        }
    }

    unsafe fn run(&mut self, op: Op) {
        unsafe {
            match op {
                Op::Instantiate {
                    slot,
                    name,
                    token,
                    event_mode_used,
                    early_return_allowed,
                    required_intermediate,
                    logging,
                    resources,
                    configure,
                } => {
                    self.free(slot);
                    let name_c = match name {
                        1 => Some(c" \t"),
                        2 => None,
                        _ => Some(c"fuzz"),
                    };
                    let good = CString::new(INSTANTIATION_TOKEN).unwrap();
                    let token_c = match token {
                        1 => Some(c"{00000000-0000-0000-0000-000000000000}".to_owned()),
                        2 => None,
                        _ => Some(good),
                    };
                    let required = [0u32];
                    let c = fmi3InstantiateCoSimulation(
                        name_c.map_or(null(), |n| n.as_ptr()),
                        token_c.as_ref().map_or(null(), |t| t.as_ptr()),
                        if resources { c"file:///nonexistent/".as_ptr() } else { null() },
                        0,
                        logging as fmi3Boolean,
                        event_mode_used as fmi3Boolean,
                        early_return_allowed as fmi3Boolean,
                        required.as_ptr(),
                        required_intermediate as usize,
                        env(),
                        Some(log_message),
                        None,
                    );
                    let expect = name != 1
                        && name != 2
                        && token != 1
                        && token != 2
                        && !event_mode_used
                        && !required_intermediate;
                    assert_eq!(!c.is_null(), expect, "fmi3InstantiateCoSimulation");
                    if !c.is_null() {
                        self.next_id += 1;
                        self.slots[slot as usize] = Some(Inst {
                            c,
                            id: self.next_id,
                            phase: Phase::Instantiated,
                            mesh: [None; 2],
                            wild: false,
                        });
                        assert_eq!(actual(c), (Phase::Instantiated, 0.0));
                        self.small_mesh(slot, configure);
                    }
                }
                Op::InstantiateOther { scheduled } => {
                    let (name, token) = (c"fuzz".as_ptr(), CString::new(INSTANTIATION_TOKEN).unwrap());
                    let c = if scheduled {
                        fmi3InstantiateScheduledExecution(
                            name, token.as_ptr(), null(), 0, 1, env(), Some(log_message), None, None, None,
                        )
                    } else {
                        fmi3InstantiateModelExchange(name, token.as_ptr(), null(), 0, 1, env(), Some(log_message))
                    };
                    assert!(c.is_null(), "Model Exchange / Scheduled Execution instantiated");
                }
                Op::Free { slot } => self.free(slot),
                Op::Enter {
                    slot,
                    tol,
                    start,
                    stop,
                } => {
                    let s = fmi3EnterInitializationMode(
                        self.c(slot),
                        tol.is_some() as fmi3Boolean,
                        tol.unwrap_or(0.0),
                        start,
                        stop.is_some() as fmi3Boolean,
                        stop.unwrap_or(0.0),
                    );
                    self.check(slot, Kind::Enter, "fmi3EnterInitializationMode", s);
                }
                Op::Exit { slot } => {
                    let s = fmi3ExitInitializationMode(self.c(slot));
                    self.check(slot, Kind::Exit, "fmi3ExitInitializationMode", s);
                }
                Op::Terminate { slot } => {
                    let s = fmi3Terminate(self.c(slot));
                    self.check(slot, Kind::Terminate, "fmi3Terminate", s);
                }
                Op::Reset { slot, configure } => {
                    let s = fmi3Reset(self.c(slot));
                    if self.check(slot, Kind::Reset, "fmi3Reset", s) {
                        assert_eq!(actual(self.c(slot)).1, 0.0, "time after fmi3Reset");
                        self.small_mesh(slot, configure);
                    }
                }
                Op::EnterConfiguration { slot } => {
                    let allowed = self.slots[slot as usize].is_some_and(|i| i.phase == Phase::Instantiated);
                    let s = fmi3EnterConfigurationMode(self.c(slot));
                    if allowed {
                        assert_eq!(s, OK, "fmi3EnterConfigurationMode in Instantiated: {}", last_error());
                    }
                    self.check(slot, Kind::EnterConfiguration, "fmi3EnterConfigurationMode", s);
                }
                Op::ExitConfiguration { slot } => {
                    let allowed = self.slots[slot as usize].is_some_and(|i| i.phase == Phase::ConfigurationMode);
                    let s = fmi3ExitConfigurationMode(self.c(slot));
                    if allowed {
                        assert_eq!(s, OK, "fmi3ExitConfigurationMode in Configuration Mode: {}", last_error());
                    }
                    self.check(slot, Kind::ExitConfiguration, "fmi3ExitConfigurationMode", s);
                }
                Op::DebugLogging { slot, on, which } => {
                    let names = [c"logEvents", c"logStatusError", c"logAll", c"nonsense"];
                    let cat = names[which as usize % names.len()].as_ptr();
                    let n = (which / 4) as usize % 2;
                    let s = fmi3SetDebugLogging(self.c(slot), on as fmi3Boolean, n, &cat);
                    self.check(slot, Kind::Anywhere, "fmi3SetDebugLogging", s);
                }
                Op::SetFloat64 {
                    slot,
                    refs,
                    values,
                    short,
                } => {
                    let vrs = refs.vrs();
                    let v: Vec<f64> = vrs.iter().zip(values).map(|(&r, v)| tame_real(r, v)).collect();
                    let n = count(vrs.len(), short);
                    if let Some(inst) = self.slots[slot as usize].as_mut()
                        && vrs.iter().zip(&v).any(|(&r, &x)| wild(r, x))
                    {
                        // Whether it goes through or not (a refused call may have set some).
                        inst.wild = true;
                    }
                    let s = fmi3SetFloat64(self.c(slot), vrs.as_ptr(), vrs.len(), v.as_ptr(), n);
                    self.set(slot, Ty::Float64, "fmi3SetFloat64", &vrs, n, s);
                }
                Op::GetFloat64 { slot, refs, count } => {
                    let vrs = refs.vrs();
                    let inst = self.slots[slot as usize];
                    // A guess when the mesh is not known (then the count is not judged).
                    let each = |r: &u32| {
                        if is_array(*r) {
                            inst.and_then(|i| array_size(*r, i.mesh)).unwrap_or(16)
                        } else {
                            1
                        }
                    };
                    let right: usize = vrs.iter().map(each).sum();
                    let n = match count % 4 {
                        0 => right,
                        1 => right.saturating_sub(1),
                        2 => right + 1,
                        _ => vrs.len(),
                    };
                    // Exactly nValues: a write past them is a heap overflow the sanitizer sees.
                    let mut out = vec![f64::NAN; n];
                    let s = fmi3GetFloat64(self.c(slot), vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n);
                    let verdict = get_verdict(Ty::Float64, &vrs, n, inst.map_or([None; 2], |i| i.mesh));
                    if let Verdict::Refused(why) = verdict {
                        self.refused(slot, &format!("fmi3GetFloat64 {vrs:?}, nValues {n}: {why}"), s);
                        return;
                    }
                    let must = inst.is_some_and(|i| i.phase == Phase::StepMode && !i.wild) && verdict == Verdict::Fine;
                    if must {
                        assert!(
                            s <= 1,
                            "fmi3GetFloat64 {vrs:?} (nValues {n}) in Step Mode: {s}: {}",
                            last_error()
                        );
                    }
                    if self.check(slot, Kind::Anywhere, "fmi3GetFloat64", s) && s <= 1 {
                        assert!(out.iter().all(|v| v.is_finite()), "non-finite output {vrs:?} = {out:?}");
                        if verdict == Verdict::Fine {
                            let t = actual(self.c(slot)).1;
                            let mut at = 0;
                            for r in &vrs {
                                if *r == TIME {
                                    assert_eq!(out[at], t, "time");
                                }
                                at += each(r);
                            }
                        }
                    }
                }
                Op::SetInt32 {
                    slot,
                    refs,
                    values,
                    short,
                } => {
                    let vrs = refs.vrs();
                    let v: Vec<i32> = vrs
                        .iter()
                        .zip(values)
                        .map(|(&r, v)| tame_int(r, v as i64) as i32)
                        .collect();
                    let n = count(vrs.len(), short);
                    let s = fmi3SetInt32(self.c(slot), vrs.as_ptr(), vrs.len(), v.as_ptr(), n);
                    self.set(slot, Ty::Int32, "fmi3SetInt32", &vrs, n, s);
                }
                Op::GetInt32 { slot, refs, short } => {
                    let vrs = refs.vrs();
                    let n = count(vrs.len(), short);
                    let mut out = vec![0; vrs.len()];
                    let s = fmi3GetInt32(self.c(slot), vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n);
                    self.get(slot, Ty::Int32, "fmi3GetInt32", &vrs, n, s);
                }
                Op::SetInt64 {
                    slot,
                    refs,
                    values,
                    short,
                } => {
                    let vrs = refs.vrs();
                    let v: Vec<i64> = vrs.iter().zip(values).map(|(&r, v)| tame_int(r, v)).collect();
                    let n = count(vrs.len(), short);
                    let s = fmi3SetInt64(self.c(slot), vrs.as_ptr(), vrs.len(), v.as_ptr(), n);
                    self.set(slot, Ty::Int64, "fmi3SetInt64", &vrs, n, s);
                }
                Op::GetInt64 { slot, refs, short } => {
                    let vrs = refs.vrs();
                    let n = count(vrs.len(), short);
                    let mut out = vec![0; vrs.len()];
                    let s = fmi3GetInt64(self.c(slot), vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n);
                    self.get(slot, Ty::Int64, "fmi3GetInt64", &vrs, n, s);
                }
                Op::SetUInt64 {
                    slot,
                    refs,
                    values,
                    short,
                } => {
                    let vrs = refs.vrs();
                    let v: Vec<u64> = vrs.iter().zip(values).map(|(&r, v)| tame_uint(r, v)).collect();
                    let n = count(vrs.len(), short);
                    let phase = self.slots[slot as usize].map(|i| i.phase);
                    let s = fmi3SetUInt64(self.c(slot), vrs.as_ptr(), vrs.len(), v.as_ptr(), n);
                    let Some(phase) = phase else {
                        self.check(slot, Kind::Set, "fmi3SetUInt64", s);
                        return;
                    };
                    let refusal = set_refusal(Ty::UInt64, &vrs, n, phase).or_else(|| {
                        (!vrs.iter().zip(&v).all(|(&r, &x)| in_range(r, x))).then_some("a value out of [min, max]")
                    });
                    let what = format!("fmi3SetUInt64 {vrs:?} = {v:?} (nValues {n}) in {phase:?}");
                    let went = if let Some(why) = refusal {
                        self.refused(slot, &format!("{what}: {why}"), s);
                        false
                    } else {
                        if phase != Phase::Terminated {
                            assert_eq!(s, OK, "{what}: {}", last_error());
                        }
                        self.check(slot, Kind::Set, "fmi3SetUInt64", s)
                    };
                    let inst = self.inst(slot);
                    for (i, (&r, &x)) in vrs.iter().zip(&v).enumerate() {
                        if let Some(k) = mesh_index(r) {
                            // A refused call's values are not known (FMI 3.0: for debugging),
                            // nor are those of a parameter given two values in one call.
                            let twice = vrs[..i].iter().zip(&v).any(|(&q, &y)| q == r && y != x);
                            inst.mesh[k] = (went && !twice).then_some(x);
                        }
                    }
                }
                Op::GetUInt64 { slot, refs, short } => {
                    let vrs = refs.vrs();
                    let n = count(vrs.len(), short);
                    let mut out = vec![u64::MAX; vrs.len()];
                    let s = fmi3GetUInt64(self.c(slot), vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n);
                    if !self.c(slot).is_null() && get_verdict(Ty::UInt64, &vrs, n, [None; 2]) == Verdict::Fine {
                        assert_eq!(s, OK, "fmi3GetUInt64 {vrs:?}: {}", last_error());
                    }
                    if self.get(slot, Ty::UInt64, "fmi3GetUInt64", &vrs, n, s) {
                        let mesh = self.inst(slot).mesh;
                        for (&r, &x) in vrs.iter().zip(&out) {
                            let k = mesh_index(r).expect("a UInt64 variable is a structural parameter");
                            if let Some(m) = mesh[k] {
                                assert_eq!(x, m, "fmi3GetUInt64 of {:?}", name_of(r));
                            }
                        }
                    }
                }
                Op::SetBoolean {
                    slot,
                    refs,
                    values,
                    short,
                } => {
                    let vrs = refs.vrs();
                    let n = count(vrs.len(), short);
                    // Any byte: a malformed C bool must not be undefined behaviour.
                    let s = fmi3SetBoolean(self.c(slot), vrs.as_ptr(), vrs.len(), values.as_ptr(), n);
                    self.set(slot, Ty::Boolean, "fmi3SetBoolean", &vrs, n, s);
                }
                Op::GetBoolean { slot, refs, short } => {
                    let vrs = refs.vrs();
                    let n = count(vrs.len(), short);
                    let mut out = vec![0xAAu8; vrs.len()];
                    let s = fmi3GetBoolean(self.c(slot), vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n);
                    if self.get(slot, Ty::Boolean, "fmi3GetBoolean", &vrs, n, s) {
                        assert!(out.iter().all(|&b| b <= 1), "fmi3GetBoolean wrote {out:?}");
                    }
                }
                Op::NoVariables { slot, ty, set, refs } => {
                    let vrs = refs.vrs();
                    let n = vrs.len();
                    let c = self.c(slot);
                    let (p, k) = (vrs.as_ptr(), n);
                    let mut buf = [0u64; 4];
                    let b = buf.as_mut_ptr();
                    let strs = [c"a".as_ptr(); 4];
                    let bins = [c"a".as_ptr().cast::<u8>(); 4];
                    let mut bin_out = [null::<u8>(); 4];
                    let sizes = [1usize; 4];
                    let mut sizes_out = [0usize; 4];
                    let (name, s) = match (ty % 9, set) {
                        (0, false) => ("fmi3GetFloat32", fmi3GetFloat32(c, p, k, b.cast(), n)),
                        (0, true) => ("fmi3SetFloat32", fmi3SetFloat32(c, p, k, b.cast(), n)),
                        (1, false) => ("fmi3GetInt8", fmi3GetInt8(c, p, k, b.cast(), n)),
                        (1, true) => ("fmi3SetInt8", fmi3SetInt8(c, p, k, b.cast(), n)),
                        (2, false) => ("fmi3GetUInt8", fmi3GetUInt8(c, p, k, b.cast(), n)),
                        (2, true) => ("fmi3SetUInt8", fmi3SetUInt8(c, p, k, b.cast(), n)),
                        (3, false) => ("fmi3GetInt16", fmi3GetInt16(c, p, k, b.cast(), n)),
                        (3, true) => ("fmi3SetInt16", fmi3SetInt16(c, p, k, b.cast(), n)),
                        (4, false) => ("fmi3GetUInt16", fmi3GetUInt16(c, p, k, b.cast(), n)),
                        (4, true) => ("fmi3SetUInt16", fmi3SetUInt16(c, p, k, b.cast(), n)),
                        (5, false) => ("fmi3GetUInt32", fmi3GetUInt32(c, p, k, b.cast(), n)),
                        (5, true) => ("fmi3SetUInt32", fmi3SetUInt32(c, p, k, b.cast(), n)),
                        (6, false) => {
                            let mut out = [null(); 4];
                            ("fmi3GetString", fmi3GetString(c, p, k, out.as_mut_ptr(), n))
                        }
                        (6, true) => ("fmi3SetString", fmi3SetString(c, p, k, strs.as_ptr(), n)),
                        (7, false) => (
                            "fmi3GetBinary",
                            fmi3GetBinary(c, p, k, sizes_out.as_mut_ptr(), bin_out.as_mut_ptr(), n),
                        ),
                        (7, true) => (
                            "fmi3SetBinary",
                            fmi3SetBinary(c, p, k, sizes.as_ptr(), bins.as_ptr(), n),
                        ),
                        (_, false) => ("fmi3GetClock", fmi3GetClock(c, p, k, b.cast())),
                        (_, true) => ("fmi3SetClock", fmi3SetClock(c, p, k, b.cast())),
                    };
                    if n > 0 {
                        self.refused(slot, name, s);
                    } else {
                        let kind = if set { Kind::Set } else { Kind::Anywhere };
                        if self.check(slot, kind, name, s) {
                            assert_eq!(s, OK, "{name} of no value reference");
                        }
                    }
                }
                Op::DoStep {
                    slot,
                    at_time,
                    t,
                    h,
                    results,
                } => {
                    let c = self.c(slot);
                    let before = if c.is_null() { None } else { Some(actual(c).1) };
                    let now = match before {
                        Some(time) if at_time => time,
                        _ => t,
                    };
                    let h = tame_h(h);
                    let (mut event, mut terminate, mut early, mut last) = (7u8, 7u8, 7u8, f64::NAN);
                    let s = if results {
                        fmi3DoStep(c, now, h, 0, &mut event, &mut terminate, &mut early, &mut last)
                    } else {
                        fmi3DoStep(c, now, h, 1, null_mut(), null_mut(), null_mut(), null_mut())
                    };
                    let went = self.check(slot, Kind::DoStep, "fmi3DoStep", s);
                    if went && results {
                        assert_eq!((event, terminate, early), (0, 0, 0), "fmi3DoStep flags");
                        assert!(last.is_finite(), "lastSuccessfulTime {last}");
                        assert_eq!(last, actual(c).1, "lastSuccessfulTime is not the time reached");
                    }
                    if went && s == DISCARD {
                        assert_eq!(Some(actual(c).1), before, "fmi3Discard moved the time");
                    }
                    if went && s <= 1 {
                        let reached = actual(c).1;
                        assert!(reached >= before.unwrap(), "time went back: {before:?} -> {reached}");
                    }
                }
                Op::GetState { slot, reuse } => {
                    let (mut s_h, own) = match reuse {
                        Some(i) => self.pick(slot, i),
                        None => (null_mut(), false),
                    };
                    let given = s_h;
                    let s = fmi3GetFMUState(self.c(slot), &mut s_h);
                    if self.c(slot).is_null() {
                        self.check(slot, Kind::Anywhere, "fmi3GetFMUState", s);
                    } else if !given.is_null() && !own {
                        self.refused(slot, "fmi3GetFMUState into a handle not the instance's", s);
                    } else {
                        assert_eq!(s, OK, "fmi3GetFMUState");
                        self.check(slot, Kind::Anywhere, "fmi3GetFMUState", s);
                        let Inst { mesh, wild, .. } = *self.inst(slot);
                        if given.is_null() {
                            self.issue(slot, s_h, mesh, wild);
                        } else {
                            assert_eq!(s_h, given, "fmi3GetFMUState into a handle changed it");
                            let k = self.record(given).expect("the instance's handle");
                            (k.mesh, k.wild) = (mesh, wild);
                        }
                    }
                }
                Op::SetState { slot, state } => {
                    let (h, own) = self.pick(slot, state);
                    let s = fmi3SetFMUState(self.c(slot), h);
                    if self.c(slot).is_null() {
                        self.check(slot, Kind::Anywhere, "fmi3SetFMUState", s);
                    } else if !own {
                        self.refused(slot, "fmi3SetFMUState of a handle not the instance's", s);
                    } else {
                        // A state the instance handed out is its own: it always restores. (This
                        // target found the case where it did not: finite but huge inputs,
                        // omega_2 = 6e175, gave a plate of non-finite accelerations that
                        // fmi3GetFMUState saved and fmi3SetFMUState refused; the overflow is now
                        // refused when the input is applied.)
                        assert!(
                            s <= 1,
                            "fmi3SetFMUState of the instance's own state: {s}: {}",
                            last_error()
                        );
                        self.check(slot, Kind::Anywhere, "fmi3SetFMUState", s);
                        // The state machine state is the saved one, and so are the values.
                        let k = *self.record(h).expect("the instance's handle");
                        let inst = self.inst(slot);
                        inst.phase = actual(inst.c).0;
                        (inst.mesh, inst.wild) = (k.mesh, k.wild);
                    }
                }
                Op::FreeState { slot, state } => {
                    let (given, own) = self.pick(slot, state);
                    let mut h = given;
                    let s = fmi3FreeFMUState(self.c(slot), &mut h);
                    if self.c(slot).is_null() {
                        self.check(slot, Kind::Anywhere, "fmi3FreeFMUState", s);
                    } else if given.is_null() {
                        assert_eq!(s, OK, "fmi3FreeFMUState of NULL");
                        self.check(slot, Kind::Anywhere, "fmi3FreeFMUState", s);
                    } else if !own {
                        self.refused(slot, "fmi3FreeFMUState of a handle not the instance's", s);
                    } else {
                        assert_eq!(s, OK, "fmi3FreeFMUState");
                        assert!(h.is_null(), "fmi3FreeFMUState left the handle");
                        self.check(slot, Kind::Anywhere, "fmi3FreeFMUState", s);
                        for k in &mut self.handles {
                            if k.h == given {
                                k.live = false;
                            }
                        }
                    }
                }
                Op::Serialize {
                    slot,
                    state,
                    short,
                    flip,
                    cut,
                    to_other,
                    reuse,
                } => {
                    let c = self.c(slot);
                    let (h, own) = self.pick(slot, state);
                    let mut size = usize::MAX;
                    let s = fmi3SerializedFMUStateSize(c, h, &mut size);
                    if c.is_null() {
                        self.check(slot, Kind::Anywhere, "fmi3SerializedFMUStateSize", s);
                        return;
                    }
                    if !own {
                        self.refused(slot, "fmi3SerializedFMUStateSize of a handle not the instance's", s);
                        return;
                    }
                    assert_eq!(s, OK, "fmi3SerializedFMUStateSize");
                    self.check(slot, Kind::Anywhere, "fmi3SerializedFMUStateSize", s);
                    assert!(size > 0 && size < 1 << 24, "size {size}");
                    let mut buf = vec![0u8; size];
                    if short {
                        let s = fmi3SerializeFMUState(c, h, buf.as_mut_ptr(), size - 1);
                        self.refused(slot, "fmi3SerializeFMUState into a short buffer", s);
                        return;
                    }
                    let s = fmi3SerializeFMUState(c, h, buf.as_mut_ptr(), size);
                    assert_eq!(s, OK, "fmi3SerializeFMUState");
                    self.check(slot, Kind::Anywhere, "fmi3SerializeFMUState", s);
                    let mut mutated = false;
                    if let Some((at, x)) = flip
                        && x != 0
                    {
                        let i = at as usize % buf.len();
                        buf[i] ^= x;
                        mutated = true;
                    }
                    if let Some(n) = cut
                        && (n as usize) < buf.len()
                    {
                        buf.truncate(n as usize);
                        mutated = true;
                    }
                    let target = if to_other { !slot } else { slot };
                    let (given, reuse_own) = match reuse {
                        Some(i) => self.pick(target, i),
                        None => (null_mut(), false),
                    };
                    let mut out = given;
                    let s = fmi3DeserializeFMUState(self.c(target), buf.as_ptr(), buf.len(), &mut out);
                    if self.c(target).is_null() {
                        self.check(target, Kind::Anywhere, "fmi3DeserializeFMUState", s);
                    } else if !given.is_null() && !reuse_own {
                        self.refused(target, "fmi3DeserializeFMUState into a handle not the instance's", s);
                    } else if self.check(target, Kind::Anywhere, "fmi3DeserializeFMUState", s) {
                        // The serialized state's values; a mutated blob's are not known.
                        let from = *self.record(h).expect("the instance's handle");
                        let (mesh, wild) = if mutated { ([None; 2], true) } else { (from.mesh, from.wild) };
                        if given.is_null() {
                            self.issue(target, out, mesh, wild);
                        } else {
                            assert_eq!(out, given, "fmi3DeserializeFMUState into a handle changed it");
                            let k = self.record(given).expect("the instance's handle");
                            (k.mesh, k.wild) = (mesh, wild);
                        }
                    } else {
                        assert!(mutated, "an unmutated serialized state was refused");
                    }
                }
                Op::Derivative {
                    slot,
                    adjoint,
                    unknowns,
                    knowns,
                    seed,
                    short,
                } => {
                    let (u, k) = (unknowns.vrs(), knowns.vrs());
                    let (n_seed, n_sens) = if adjoint { (u.len(), k.len()) } else { (k.len(), u.len()) };
                    let n_seed_passed = count(n_seed, short);
                    let mut sens = vec![f64::NAN; n_sens];
                    let c = self.c(slot);
                    let (f, name): (unsafe extern "C" fn(_, _, _, _, _, _, _, _, _) -> _, _) = if adjoint {
                        (fmi3GetAdjointDerivative, "fmi3GetAdjointDerivative")
                    } else {
                        (fmi3GetDirectionalDerivative, "fmi3GetDirectionalDerivative")
                    };
                    let s = f(
                        c,
                        u.as_ptr(),
                        u.len(),
                        k.as_ptr(),
                        k.len(),
                        seed.as_ptr(),
                        n_seed_passed,
                        sens.as_mut_ptr(),
                        n_sens,
                    );
                    // The array is not among the scalar outputs: as an unknown it is refused.
                    let bad_refs = !u.iter().all(|&r| is(r, Causality::Output))
                        || !k.iter().all(|&r| is(r, Causality::Input));
                    if !c.is_null() && !model::TABLE.provides_directional_derivatives {
                        self.refused(slot, &format!("{name}: the model provides no derivatives"), s);
                    } else if !c.is_null() && (bad_refs || n_seed_passed != n_seed) {
                        self.refused(slot, &format!("{name} of non-outputs/non-inputs or a short seed"), s);
                    } else if self.check(slot, Kind::Derivative, name, s)
                        && s == OK
                        && seed[..n_seed].iter().all(|v| v.is_finite() && v.abs() < 1e6)
                    {
                        assert!(sens.iter().all(|v| v.is_finite()), "{name}: {sens:?}");
                    }
                }
                Op::Dependencies { slot, vr } => {
                    let vr = Refs { n: 1, raw: [vr, 0, 0, 0] }.vrs()[0];
                    let c = self.c(slot);
                    let mut n = usize::MAX;
                    let s = fmi3GetNumberOfVariableDependencies(c, vr, &mut n);
                    if is_array(vr)
                        && !c.is_null()
                        && model::TABLE.array_dependence(&model::TABLE.arrays[(vr - ARRAY) as usize])
                            == Dependence::State
                    {
                        // deflection_u3 depends on the state alone: dependencies="".
                        assert_eq!((s, n), (OK, 0), "dependencies of the array: {}", last_error());
                    }
                    if !self.check(slot, Kind::Anywhere, "fmi3GetNumberOfVariableDependencies", s) {
                        return;
                    }
                    assert!(
                        is(vr, Causality::Output) || is_array(vr),
                        "dependencies of a non-output {vr}"
                    );
                    assert!(n <= VARIABLES.len(), "{n} dependencies");
                    let (mut e, mut ind, mut ei, mut kinds) = (vec![9; n], vec![u32::MAX; n], vec![9; n], vec![0; n]);
                    let s = fmi3GetVariableDependencies(
                        c,
                        vr,
                        e.as_mut_ptr(),
                        ind.as_mut_ptr(),
                        ei.as_mut_ptr(),
                        kinds.as_mut_ptr(),
                        n,
                    );
                    assert_eq!(s, OK, "fmi3GetVariableDependencies");
                    self.check(slot, Kind::Anywhere, "fmi3GetVariableDependencies", s);
                    assert!(e.iter().chain(&ei).all(|&x| x == 0));
                    assert!(kinds.iter().all(|&x| x == flexplate::fmi3::FMI3_DEPENDENT));
                    assert!(ind.iter().all(|&r| is(r, Causality::Input) || is(r, Causality::Parameter)), "{ind:?}");
                }
                Op::Refused { slot, which } => {
                    let c = self.c(slot);
                    let vr = 0u32;
                    let (mut b, mut f, mut u, mut q, mut z) = ([0u8; 6], [0.0f64; 4], [0u64; 4], [0i32; 4], 0usize);
                    let bp = b.as_mut_ptr();
                    let (name, s) = match which % 24 {
                        0 => ("fmi3EnterEventMode", fmi3EnterEventMode(c)),
                        1 => ("fmi3EnterStepMode", fmi3EnterStepMode(c)),
                        2 => ("fmi3EvaluateDiscreteStates", fmi3EvaluateDiscreteStates(c)),
                        3 => (
                            "fmi3UpdateDiscreteStates",
                            fmi3UpdateDiscreteStates(c, bp, bp.add(1), bp.add(2), bp.add(3), bp.add(4), f.as_mut_ptr()),
                        ),
                        4 => (
                            "fmi3GetIntervalDecimal",
                            fmi3GetIntervalDecimal(c, &vr, 1, f.as_mut_ptr(), q.as_mut_ptr()),
                        ),
                        5 => (
                            "fmi3GetIntervalFraction",
                            fmi3GetIntervalFraction(c, &vr, 1, u.as_mut_ptr(), u.as_mut_ptr().add(1), q.as_mut_ptr()),
                        ),
                        6 => ("fmi3GetShiftDecimal", fmi3GetShiftDecimal(c, &vr, 1, f.as_mut_ptr())),
                        7 => (
                            "fmi3GetShiftFraction",
                            fmi3GetShiftFraction(c, &vr, 1, u.as_mut_ptr(), u.as_mut_ptr().add(1)),
                        ),
                        8 => ("fmi3SetIntervalDecimal", fmi3SetIntervalDecimal(c, &vr, 1, f.as_ptr())),
                        9 => (
                            "fmi3SetIntervalFraction",
                            fmi3SetIntervalFraction(c, &vr, 1, u.as_ptr(), u.as_ptr().add(1)),
                        ),
                        10 => ("fmi3SetShiftDecimal", fmi3SetShiftDecimal(c, &vr, 1, f.as_ptr())),
                        11 => (
                            "fmi3SetShiftFraction",
                            fmi3SetShiftFraction(c, &vr, 1, u.as_ptr(), u.as_ptr().add(1)),
                        ),
                        12 => ("fmi3ActivateModelPartition", fmi3ActivateModelPartition(c, 0, 0.0)),
                        13 => ("fmi3EnterContinuousTimeMode", fmi3EnterContinuousTimeMode(c)),
                        14 => (
                            "fmi3CompletedIntegratorStep",
                            fmi3CompletedIntegratorStep(c, 1, bp, bp.add(1)),
                        ),
                        15 => ("fmi3SetTime", fmi3SetTime(c, 1.0)),
                        16 => ("fmi3SetContinuousStates", fmi3SetContinuousStates(c, f.as_ptr(), 4)),
                        17 => (
                            "fmi3GetContinuousStateDerivatives",
                            fmi3GetContinuousStateDerivatives(c, f.as_mut_ptr(), 4),
                        ),
                        18 => ("fmi3GetEventIndicators", fmi3GetEventIndicators(c, f.as_mut_ptr(), 4)),
                        19 => ("fmi3GetContinuousStates", fmi3GetContinuousStates(c, f.as_mut_ptr(), 4)),
                        20 => (
                            "fmi3GetNominalsOfContinuousStates",
                            fmi3GetNominalsOfContinuousStates(c, f.as_mut_ptr(), 4),
                        ),
                        21 => ("fmi3GetNumberOfEventIndicators", fmi3GetNumberOfEventIndicators(c, &mut z)),
                        22 => ("fmi3GetNumberOfContinuousStates", fmi3GetNumberOfContinuousStates(c, &mut z)),
                        _ => {
                            let order = [1i32];
                            (
                                "fmi3GetOutputDerivatives",
                                fmi3GetOutputDerivatives(c, &vr, 1, order.as_ptr(), f.as_mut_ptr(), 1),
                            )
                        }
                    };
                    self.check(slot, Kind::Refused, name, s);
                    std::hint::black_box((&mut b, &mut f, &mut u, &mut q, &mut z));
                }
                Op::NullArgs { slot } => {
                    let c = self.c(slot);
                    let calls = [
                        ("fmi3GetFloat64 NULL", fmi3GetFloat64(c, null(), 3, null_mut(), 3)),
                        ("fmi3SetFloat64 NULL", fmi3SetFloat64(c, null(), 2, null(), 2)),
                        ("fmi3GetFMUState NULL", fmi3GetFMUState(c, null_mut())),
                        ("fmi3SerializedFMUStateSize NULL", fmi3SerializedFMUStateSize(c, null_mut(), null_mut())),
                        ("fmi3DeserializeFMUState NULL", fmi3DeserializeFMUState(c, null(), 5, null_mut())),
                        ("fmi3SetDebugLogging NULL", fmi3SetDebugLogging(c, 1, 2, null())),
                        ("fmi3GetNumberOfVariableDependencies NULL", fmi3GetNumberOfVariableDependencies(c, 0, null_mut())),
                    ];
                    for (name, s) in calls {
                        self.refused(slot, name, s);
                    }
                    // NULL with n = 0 is an empty array.
                    let s = fmi3GetFloat64(c, null(), 0, null_mut(), 0);
                    if self.check(slot, Kind::Anywhere, "fmi3GetFloat64 (NULL, 0)", s) {
                        assert_eq!(s, OK, "fmi3GetFloat64 (NULL, 0)");
                    }
                    // fmi3FreeFMUState(instance, NULL) is ignored.
                    let s = fmi3FreeFMUState(c, null_mut());
                    self.check(slot, Kind::Anywhere, "fmi3FreeFMUState(NULL)", s);
                    fmi3FreeInstance(null_mut());
                }
            }
        }
    }
}

/// FMI3_FUZZ_TRACE=1: each op and each call's status on stderr (to read a reproducer).
fn trace() -> bool {
    static TRACE: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *TRACE.get_or_init(|| std::env::var_os("FMI3_FUZZ_TRACE").is_some())
}

/// The target: the first 64 operations of `ops`, each checked against the state machine, then
/// both instances freed.
pub fn run(ops: Vec<Op>) {
    let mut w = World {
        slots: [None, None],
        next_id: 0,
        handles: Vec::new(),
    };
    for op in ops.into_iter().take(64) {
        if trace() {
            eprintln!("{op:?}");
        }
        unsafe { w.run(op) };
        w.sync();
    }
    w.free(false);
    w.free(true);
}
